name: bad enums
speed:
  basis: measured-max
containment:
  criterion: height
entry_angle_deg: {min: 0.5, max: 12}
fillets:
  bend_inside_fillets: forbidden
