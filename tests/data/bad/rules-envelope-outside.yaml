name: envelope outside (0, 90)
speed: {basis: measured_max}
entry_angle_deg: {min: 0, max: 90}
containment: {criterion: zenith}
fillets: {bend_inside_fillets: prohibited}
