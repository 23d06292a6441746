name: missing sections
speed: {}
entry_angle_deg: {min: 1}
