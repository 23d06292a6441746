name: wrong types
description: [a, b]
speed: measured_max
entry_angle_deg: {min: "0.5", max: true}
containment: [zenith]
fillets: {bend_inside_fillets: true}
