name: ride block under stated entry angles
speed: {basis: measured_max}
entry_angle_deg: {min: 0.5, max: 12}
containment: {criterion: zenith}
fillets: {bend_inside_fillets: prohibited}
ride: {contact_window_m: 70}
