name: ride window inside the contact window
speed: {basis: measured_max}
entry_angle_deg: {min: 0.5, max: 12}
containment: {criterion: zenith}
fillets: {bend_inside_fillets: prohibited}
entry_angles: computd
ride: {window_m: 5, contact_window_m: 10}
