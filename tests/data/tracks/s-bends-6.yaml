# s-bends-6: synthetic test track of tools/test_tracks.py (seed 3), illustrative only
name: "s-bends-6 (synthetic test track)"
state: synthetic, for the envelope search's checks (tests/test_envelope_search.c)
centreline:
  start_speed: 5.0
  grade: [[0.0, 8.0], [600.0, 8.0]]
  curves:
    - {start: 40.0, length: 50.0, radius: 40.0, direction: left, transition: 15.0}
    - {start: 140.0, length: 40.0, radius: 30.0, direction: right, transition: 15.0}
    - {start: 220.0, length: 40.0, radius: 60.0, direction: left, transition: 10.0}
    - {start: 300.0, length: 50.0, radius: 60.0, direction: right, transition: 15.0}
    - {start: 400.0, length: 60.0, radius: 35.0, direction: left, transition: 10.0}
    - {start: 510.0, length: 40.0, radius: 50.0, direction: right, transition: 15.0}
  floor_width: 1.4
  cross_sections:
    - {station: 0.0, left: {corner_radius: 0.1, height: 1.2}, right: {corner_radius: 0.1, height: 1.2}}
    - {station: 40.0, left: {corner_radius: 0.1, height: 1.2}, right: {corner_radius: 0.1, height: 1.2}}
    - {station: 55.0, left: {corner_radius: 0.1, height: 1.2}, right: {corner_radius: 0.5, height: 3.0}}
    - {station: 75.0, left: {corner_radius: 0.1, height: 1.2}, right: {corner_radius: 0.5, height: 3.0}}
    - {station: 100.0, left: {corner_radius: 0.1, height: 1.2}, right: {corner_radius: 0.1, height: 1.2}}
    - {station: 140.0, left: {corner_radius: 0.1, height: 1.2}, right: {corner_radius: 0.1, height: 1.2}}
    - {station: 155.0, left: {corner_radius: 0.5, height: 2.5}, right: {corner_radius: 0.1, height: 1.2}}
    - {station: 165.0, left: {corner_radius: 0.5, height: 2.5}, right: {corner_radius: 0.1, height: 1.2}}
    - {station: 190.0, left: {corner_radius: 0.1, height: 1.2}, right: {corner_radius: 0.1, height: 1.2}}
    - {station: 220.0, left: {corner_radius: 0.1, height: 1.2}, right: {corner_radius: 0.1, height: 1.2}}
    - {station: 230.0, left: {corner_radius: 0.1, height: 1.2}, right: {corner_radius: 0.5, height: 3.0}}
    - {station: 250.0, left: {corner_radius: 0.1, height: 1.2}, right: {corner_radius: 0.5, height: 3.0}}
    - {station: 270.0, left: {corner_radius: 0.1, height: 1.2}, right: {corner_radius: 0.1, height: 1.2}}
    - {station: 300.0, left: {corner_radius: 0.1, height: 1.2}, right: {corner_radius: 0.1, height: 1.2}}
    - {station: 315.0, left: {corner_radius: 0.5, height: 2.5}, right: {corner_radius: 0.1, height: 1.2}}
    - {station: 335.0, left: {corner_radius: 0.5, height: 2.5}, right: {corner_radius: 0.1, height: 1.2}}
    - {station: 360.0, left: {corner_radius: 0.1, height: 1.2}, right: {corner_radius: 0.1, height: 1.2}}
    - {station: 400.0, left: {corner_radius: 0.1, height: 1.2}, right: {corner_radius: 0.1, height: 1.2}}
    - {station: 410.0, left: {corner_radius: 0.1, height: 1.2}, right: {corner_radius: 0.5, height: 2.0}}
    - {station: 450.0, left: {corner_radius: 0.1, height: 1.2}, right: {corner_radius: 0.5, height: 2.0}}
    - {station: 470.0, left: {corner_radius: 0.1, height: 1.2}, right: {corner_radius: 0.1, height: 1.2}}
    - {station: 510.0, left: {corner_radius: 0.1, height: 1.2}, right: {corner_radius: 0.1, height: 1.2}}
    - {station: 525.0, left: {corner_radius: 0.5, height: 3.0}, right: {corner_radius: 0.1, height: 1.2}}
    - {station: 535.0, left: {corner_radius: 0.5, height: 3.0}, right: {corner_radius: 0.1, height: 1.2}}
    - {station: 560.0, left: {corner_radius: 0.1, height: 1.2}, right: {corner_radius: 0.1, height: 1.2}}
    - {station: 600.0, left: {corner_radius: 0.1, height: 1.2}, right: {corner_radius: 0.1, height: 1.2}}
speed_model:
  mass: 110
  friction: [0.0033, 0.0051]
  drag_area: [0.06, 0.12]
  air_density: 1.2
# no turns: the audit judges every fillet location of the surface
