name: negative minimum tolerances
speed: {basis: design_max}
entry_angle_deg: {min: 0.5, max: 12}
containment: {criterion: none}
fillets: {bend_inside_fillets: allowed}
min_tolerances: {fillet_radius: -0.025, turn_radius: .nan, slope: "0.01"}
