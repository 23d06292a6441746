name: envelope min above max
speed: {basis: measured_max}
entry_angle_deg:
  min: 12
  max: 5
containment: {criterion: zenith}
fillets: {bend_inside_fillets: prohibited}
