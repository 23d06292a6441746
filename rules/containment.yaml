# The default rule set: no slider may be launched over the exit wall.
# Conservative choices throughout; each says where it comes from.
name: trackaudit containment
description: >-
  Test each section at the highest speed measured on the track, over the
  plausible range of steering errors; a flight whose zenith clears the exit
  wall is a violation, and so is any fillet at the base of an inside wall in a
  bend (the paper's conclusion 2).
speed:
  basis: measured_max   # the paper: the measured top speed "should be used in further safety predictions"
  factor: 1.0           # no extra allowance
entry_angle_deg:
  # Assumption: 0.5-12 deg is the plausible range of steering errors.  The paper's
  # summary sweeps 0-10 deg and estimates the slider's centre of mass is ejected
  # above about 11 deg (Discussion); 12 deg covers that with a little to spare.
  min: 0.5              # deg; assumption (illustrative lower end of steering errors)
  max: 12.0             # deg; assumption (see above)
containment:
  criterion: zenith     # zenith height (+ margin) must not exceed the exit wall height
  margin: 0.0           # m; none
  com_fraction: 1.0     # the whole launch speed: particle model, conservative
fillets:
  bend_inside_fillets: prohibited   # the paper's conclusion 2
  # Assumption: a rounding of at most 5 mm between floor and wall (declared, or fitted to a
  # survey) is a square corner, not a fillet: a runner's edge is about 3 mm wide (the paper),
  # and an ice corner is never sharper than that.
  square_corner_radius: 0.005       # m
  profile_coverage_factor: 2.0      # a survey's fitted radius is known to +- 2 standard errors
  # no straight_radius: this rule set asks nothing of fillets in straights
simulation:
  friction: 0.0         # frictionless ice, as in the paper's model
