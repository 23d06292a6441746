# a lone anchor, refused like aliases
name: &x Whistler
speeds: {measured_max: 42.78}
turns:
  - name: "16"
    sections:
      - {id: a, turn_radius: 38, fillet_radius: 0.125, in_bend: true, exit_wall_height: 1.0}
