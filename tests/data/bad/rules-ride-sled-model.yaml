name: driver without the sled
speed: {basis: measured_max}
entry_angle_deg: {min: 0.5, max: 12}
containment: {criterion: zenith}
fillets: {bend_inside_fillets: prohibited}
entry_angles: computed
ride:
  driver: {lag_s: 0.3}
  errors: {late_steer_s: [6, 0.4]}
