# The paper's own case as a rule set, for the report tests: each section at
# its own speed (the accident speed 39.81 m/s in tracks/whistler-2010.yaml),
# otherwise as rules/containment.yaml.  Oracle: the paper, Results,
# gamma = 8 deg: h_z = 1.04 m.
name: paper case (section speed)
description: the paper's accident speed, each section's own
speed:
  basis: section
  factor: 1.0
entry_angle_deg:
  min: 0.5
  max: 12.0
containment:
  criterion: zenith
  margin: 0.0
  com_fraction: 1.0
fillets:
  bend_inside_fillets: prohibited
simulation:
  friction: 0.0
