name: bad sled ride block
speed: {basis: measured_max}
entry_angle_deg: {min: 0.5, max: 12}
containment: {criterion: zenith}
fillets: {bend_inside_fillets: prohibited}
entry_angles: computed
ride:
  model: sledge
  driver:
    lag_s: 0
    anticipation_s: -0.1
    preview_s: 6
    look_ahead_min_m: 0.1
    yaw_rate_max_rad_s: 0
    line_floor_margin_m: -1
    line_top_margin_m: 6
    line_min_inclination_deg: 0
    lag: 0.2
  errors:
    late_steer_s: [0.4, 0]
    heading_kick_deg: 31
    offset_m: [0, 0.3, 1]
    kick: 2
