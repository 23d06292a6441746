# The 2007 FIBT bobsleigh rules the paper cites ("International Rules,
# Bobsleigh", ver. 1-1, 16 Sept 2007), as far as fillets go:
#   16.14 Straights: "In the iced state its radius must be 10 cm."
#   16.11 Bends: no fillet specification at all, so fillets in bends are allowed.
# The rules set no containment criterion for launches off a fillet.
name: FIBT International Rules, Bobsleigh (2007)
description: >-
  Fillet requirements of the 2007 FIBT rules as quoted by the paper: a 10 cm
  fillet in straights (16.14), nothing for bends (16.11), no containment check.
speed:
  basis: design_max     # the rules work from the designer's pre-calculated speeds
  factor: 1.0
entry_angle_deg:
  min: 0.5              # deg; the same assumed envelope of steering errors as containment.yaml
  max: 12.0             # deg; assumption
containment:
  criterion: none       # the rules have no launch containment check
fillets:
  bend_inside_fillets: allowed   # 16.11 Bends says nothing about fillets
  straight_radius: 0.10          # m; 16.14 Straights: "its radius must be 10 cm"
  straight_radius_tolerance: 0.0 # m; the rule gives no tolerance
