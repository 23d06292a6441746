# s-bends-4: synthetic test track of tools/test_tracks.py (seed 2), illustrative only
name: "s-bends-4 (synthetic test track)"
state: synthetic, for the envelope search's checks (tests/test_envelope_search.c)
centreline:
  start_speed: 5.0
  grade: [[0.0, 8.0], [470.0, 8.0]]
  curves:
    - {start: 40.0, length: 40.0, radius: 30.0, direction: left, transition: 12.0}
    - {start: 130.0, length: 60.0, radius: 40.0, direction: right, transition: 12.0}
    - {start: 240.0, length: 60.0, radius: 30.0, direction: left, transition: 15.0}
    - {start: 340.0, length: 60.0, radius: 50.0, direction: right, transition: 15.0}
  floor_width: 1.4
  cross_sections:
    - {station: 0.0, left: {corner_radius: 0.1, height: 1.2}, right: {corner_radius: 0.1, height: 1.2}}
    - {station: 40.0, left: {corner_radius: 0.1, height: 1.2}, right: {corner_radius: 0.1, height: 1.2}}
    - {station: 52.0, left: {corner_radius: 0.1, height: 1.2}, right: {corner_radius: 0.5, height: 3.0}}
    - {station: 68.0, left: {corner_radius: 0.1, height: 1.2}, right: {corner_radius: 0.5, height: 3.0}}
    - {station: 90.0, left: {corner_radius: 0.1, height: 1.2}, right: {corner_radius: 0.1, height: 1.2}}
    - {station: 130.0, left: {corner_radius: 0.1, height: 1.2}, right: {corner_radius: 0.1, height: 1.2}}
    - {station: 142.0, left: {corner_radius: 0.5, height: 2.0}, right: {corner_radius: 0.1, height: 1.2}}
    - {station: 178.0, left: {corner_radius: 0.5, height: 2.0}, right: {corner_radius: 0.1, height: 1.2}}
    - {station: 200.0, left: {corner_radius: 0.1, height: 1.2}, right: {corner_radius: 0.1, height: 1.2}}
    - {station: 240.0, left: {corner_radius: 0.1, height: 1.2}, right: {corner_radius: 0.1, height: 1.2}}
    - {station: 255.0, left: {corner_radius: 0.1, height: 1.2}, right: {corner_radius: 0.5, height: 2.0}}
    - {station: 285.0, left: {corner_radius: 0.1, height: 1.2}, right: {corner_radius: 0.5, height: 2.0}}
    - {station: 310.0, left: {corner_radius: 0.1, height: 1.2}, right: {corner_radius: 0.1, height: 1.2}}
    - {station: 340.0, left: {corner_radius: 0.1, height: 1.2}, right: {corner_radius: 0.1, height: 1.2}}
    - {station: 355.0, left: {corner_radius: 0.5, height: 2.5}, right: {corner_radius: 0.1, height: 1.2}}
    - {station: 385.0, left: {corner_radius: 0.5, height: 2.5}, right: {corner_radius: 0.1, height: 1.2}}
    - {station: 410.0, left: {corner_radius: 0.1, height: 1.2}, right: {corner_radius: 0.1, height: 1.2}}
    - {station: 470.0, left: {corner_radius: 0.1, height: 1.2}, right: {corner_radius: 0.1, height: 1.2}}
speed_model:
  mass: 110
  friction: [0.0033, 0.0051]
  drag_area: [0.06, 0.12]
  air_density: 1.2
# no turns: the audit judges every fillet location of the surface
