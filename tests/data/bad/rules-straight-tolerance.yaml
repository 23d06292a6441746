name: straight tolerance without radius
speed: {basis: design_max}
entry_angle_deg: {min: 0.5, max: 12}
containment: {criterion: none}
fillets:
  bend_inside_fillets: allowed
  straight_radius_tolerance: 0.01
