name: bad ride block
speed: {basis: measured_max}
entry_angle_deg: {min: 0.5, max: 12}
containment: {criterion: zenith}
fillets: {bend_inside_fillets: prohibited}
entry_angles: computed
ride:
  window_m: -5
  lateral_offset_m: 3
  steering_speed_mps: .nan
  contact_window_m: 0
  windw_m: 60
