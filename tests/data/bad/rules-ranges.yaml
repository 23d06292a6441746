name: values out of range
speed: {basis: section, factor: 3}
entry_angle_deg: {min: -1, max: 95}
containment: {criterion: zenith, margin: -1, com_fraction: 1.5}
fillets:
  bend_inside_fillets: allowed
  straight_radius: 1.2
  straight_radius_tolerance: -0.01
simulation: {friction: 0.3}
