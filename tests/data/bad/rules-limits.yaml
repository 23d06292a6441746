name: bad limits
speed:
  basis: predicted_max
  design_tolerance: 1.5
limits:
  max_speed: -37.5
  max_g_load: 0
  max_load: 4.5
entry_angle_deg: {min: 0.5, max: 12.0}
containment: {criterion: zenith}
fillets: {bend_inside_fillets: prohibited}
