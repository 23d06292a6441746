name: unknown keys
speed: {basis: design_max}
entry_angle_deg: {min: 0.5, max: 12}
containment: {crtierion: zenith}
fillets: {bend_inside_fillets: allowed}
simulaton: {friction: 0}
