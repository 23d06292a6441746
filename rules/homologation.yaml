# Pre-homologation review of a new track from its design alone: the audit speed
# is the speed trackaudit predicts along the centreline (doc/physics.md section 9,
# Mossner et al. 2011), not the designer's, and the track's top speed and curve
# loads are held to the published limits.  The entry angle at each fillet is the
# one the track's geometry produces (the ride of the steered sled, doc/physics.md
# section 11, over its driver-error envelope).
# Containment and the fillet policy are those of rules/containment.yaml.
# The entry envelope is the steered sled's driver-error envelope (ride.model:
# sled, ride.errors; the grip over each track's speed_model.grip): real sleds ride
# near the quasi-static line, where the passive point mass of section 10 swings
# 3-7x past it on a bank (issue 26).  rules/homologation-point-mass.yaml is the
# same review with the passive point mass, for comparison: it needs banks drawn
# for a point mass (tests/data/tracks/example-point-mass.yaml) and costs about a
# sixth of this one.
#   - 37.5 m/s (135 km/h): the maximum speed the FIL set for new luge tracks (its
#     instruction for Sochi), as doc/physics.md section 9 quotes it;
#   - 4.5 g: the largest curve load, from national luge track rules based on the
#     FIL's, as doc/physics.md section 9 quotes it;
#   - the design-speed tolerance is an assumption (below).
name: trackaudit homologation (predicted speed, steered sled)
description: >-
  Test each section at the predicted maximum speed of the track (its fastest
  case where the speed model gives ranges), hold the predicted top speed to the
  FIL's 37.5 m/s for new luge tracks and the curve loads to 4.5 g, and flag a
  design speed that is more than 5% below the prediction (at Whistler the design
  said 37.86 m/s and the track ran 42.78 m/s: 13% more).
speed:
  basis: predicted_max  # the prediction along the centreline, fastest end of the speed_model ranges
  factor: 1.0           # no extra allowance
  design_tolerance: 0.05 # assumption: 5% for the model's simplifications (a point mass, no steering losses)
limits:
  max_speed: 37.5       # m/s = 135 km/h; FIL maximum for new luge tracks (for Sochi), doc/physics.md section 9
  max_g_load: 4.5       # N/(m g); national luge track rules based on the FIL's, doc/physics.md section 9
# The entry angles come from the design itself (doc/physics.md section 11): every
# fillet location of the track surface is checked at the worst contact of the
# steered sled's rides over the driver-error envelope below, the angle and speed
# at which the track's own curves send a driver who errs that much into that
# wall.  No source gives the envelope's size: every number of the ride block is
# a judgement (section 11, "Driver errors: the entry envelope"); the grip range
# is each track's speed_model.grip (section 11's 0.3-0.5, assumed).
entry_angles: computed
ride:
  model: sled               # doc/physics.md section 11: runners that grip, a driver who follows the line
  window_m: 60              # m; judgement: the rides start 60 m before the section, about one curve and its exit
  lateral_offset_m: 0.3     # m; judgement, as rules/homologation-point-mass.yaml (under the sled: the start's offset of the reach margin)
  steering_speed_mps: 0.5   # m/s; judgement, as rules/homologation-point-mass.yaml (under the sled: the reach margin's sideways push)
  # driver: section 11's defaults (an expert: lag 0.2 s anticipated, preview 1 s, ...), assumed
  errors:
    late_steer_s: [0, 0.4]      # s; judgement (human reaction times): the feed-forward up to 0.4 s late;
                                # section 11: 0.35-0.4 s late gives Whistler's 8 deg at a Whistler-like Turn 16
    heading_kick_deg: [0, 2]    # deg; judgement: a heading kick of up to 2 deg towards the inside, anywhere
                                # from a curve's exit transition to 60 m past it (a glove on the ice, a bump)
    offset_m: [0, 0.3]          # m; judgement: the driver's aim up to 0.3 m up the outer bank (a sled's half-width)
# For sections without a station (none in the bundled tracks) the stated envelope:
entry_angle_deg:
  min: 0.5              # deg; as rules/containment.yaml (assumed envelope of steering errors)
  max: 12.0             # deg; as rules/containment.yaml
containment:
  criterion: zenith     # as rules/containment.yaml
  margin: 0.0           # m; as rules/containment.yaml
  com_fraction: 1.0     # as rules/containment.yaml
fillets:
  bend_inside_fillets: prohibited   # the paper's conclusion 2, as rules/containment.yaml
  # Assumption: a rounding of at most 5 mm between floor and wall (declared, or fitted to a
  # survey) is a square corner, not a fillet: a runner's edge is about 3 mm wide (the paper),
  # and an ice corner is never sharper than that.
  square_corner_radius: 0.005       # m
  profile_coverage_factor: 2.0      # a survey's fitted radius is known to +- 2 standard errors
simulation:
  friction: 0.0         # as rules/containment.yaml (frictionless ice on the fillet)
