name: bad basis
speed: {basis: fastest}
entry_angle_deg: {min: 0.5, max: 12}
containment: {criterion: zenith}
fillets: {bend_inside_fillets: allowed}
