# eight-curves: synthetic test track of tools/test_tracks.py (seed 4), illustrative only
name: "eight-curves (synthetic test track)"
state: synthetic, for the envelope search's checks (tests/test_envelope_search.c)
centreline:
  start_speed: 5.0
  grade: [[0.0, 8.0], [780.0, 8.0]]
  curves:
    - {start: 40.0, length: 50.0, radius: 30.0, direction: right, transition: 15.0}
    - {start: 120.0, length: 40.0, radius: 30.0, direction: left, transition: 10.0}
    - {start: 210.0, length: 40.0, radius: 40.0, direction: right, transition: 10.0}
    - {start: 300.0, length: 40.0, radius: 40.0, direction: left, transition: 12.0}
    - {start: 380.0, length: 60.0, radius: 35.0, direction: right, transition: 10.0}
    - {start: 480.0, length: 50.0, radius: 35.0, direction: left, transition: 10.0}
    - {start: 580.0, length: 60.0, radius: 40.0, direction: right, transition: 10.0}
    - {start: 690.0, length: 40.0, radius: 50.0, direction: left, transition: 15.0}
  floor_width: 1.4
  cross_sections:
    - {station: 0.0, left: {corner_radius: 0.1, height: 1.2}, right: {corner_radius: 0.1, height: 1.2}}
    - {station: 40.0, left: {corner_radius: 0.1, height: 1.2}, right: {corner_radius: 0.1, height: 1.2}}
    - {station: 55.0, left: {corner_radius: 0.5, height: 2.5}, right: {corner_radius: 0.1, height: 1.2}}
    - {station: 75.0, left: {corner_radius: 0.5, height: 2.5}, right: {corner_radius: 0.1, height: 1.2}}
    - {station: 100.0, left: {corner_radius: 0.1, height: 1.2}, right: {corner_radius: 0.1, height: 1.2}}
    - {station: 120.0, left: {corner_radius: 0.1, height: 1.2}, right: {corner_radius: 0.1, height: 1.2}}
    - {station: 130.0, left: {corner_radius: 0.1, height: 1.2}, right: {corner_radius: 0.5, height: 2.5}}
    - {station: 150.0, left: {corner_radius: 0.1, height: 1.2}, right: {corner_radius: 0.5, height: 2.5}}
    - {station: 170.0, left: {corner_radius: 0.1, height: 1.2}, right: {corner_radius: 0.1, height: 1.2}}
    - {station: 210.0, left: {corner_radius: 0.1, height: 1.2}, right: {corner_radius: 0.1, height: 1.2}}
    - {station: 220.0, left: {corner_radius: 0.5, height: 3.0}, right: {corner_radius: 0.1, height: 1.2}}
    - {station: 240.0, left: {corner_radius: 0.5, height: 3.0}, right: {corner_radius: 0.1, height: 1.2}}
    - {station: 260.0, left: {corner_radius: 0.1, height: 1.2}, right: {corner_radius: 0.1, height: 1.2}}
    - {station: 300.0, left: {corner_radius: 0.1, height: 1.2}, right: {corner_radius: 0.1, height: 1.2}}
    - {station: 312.0, left: {corner_radius: 0.1, height: 1.2}, right: {corner_radius: 0.5, height: 2.0}}
    - {station: 328.0, left: {corner_radius: 0.1, height: 1.2}, right: {corner_radius: 0.5, height: 2.0}}
    - {station: 350.0, left: {corner_radius: 0.1, height: 1.2}, right: {corner_radius: 0.1, height: 1.2}}
    - {station: 380.0, left: {corner_radius: 0.1, height: 1.2}, right: {corner_radius: 0.1, height: 1.2}}
    - {station: 390.0, left: {corner_radius: 0.5, height: 2.5}, right: {corner_radius: 0.1, height: 1.2}}
    - {station: 430.0, left: {corner_radius: 0.5, height: 2.5}, right: {corner_radius: 0.1, height: 1.2}}
    - {station: 450.0, left: {corner_radius: 0.1, height: 1.2}, right: {corner_radius: 0.1, height: 1.2}}
    - {station: 480.0, left: {corner_radius: 0.1, height: 1.2}, right: {corner_radius: 0.1, height: 1.2}}
    - {station: 490.0, left: {corner_radius: 0.1, height: 1.2}, right: {corner_radius: 0.5, height: 2.5}}
    - {station: 520.0, left: {corner_radius: 0.1, height: 1.2}, right: {corner_radius: 0.5, height: 2.5}}
    - {station: 540.0, left: {corner_radius: 0.1, height: 1.2}, right: {corner_radius: 0.1, height: 1.2}}
    - {station: 580.0, left: {corner_radius: 0.1, height: 1.2}, right: {corner_radius: 0.1, height: 1.2}}
    - {station: 590.0, left: {corner_radius: 0.5, height: 2.5}, right: {corner_radius: 0.1, height: 1.2}}
    - {station: 630.0, left: {corner_radius: 0.5, height: 2.5}, right: {corner_radius: 0.1, height: 1.2}}
    - {station: 650.0, left: {corner_radius: 0.1, height: 1.2}, right: {corner_radius: 0.1, height: 1.2}}
    - {station: 690.0, left: {corner_radius: 0.1, height: 1.2}, right: {corner_radius: 0.1, height: 1.2}}
    - {station: 705.0, left: {corner_radius: 0.1, height: 1.2}, right: {corner_radius: 0.5, height: 2.0}}
    - {station: 715.0, left: {corner_radius: 0.1, height: 1.2}, right: {corner_radius: 0.5, height: 2.0}}
    - {station: 740.0, left: {corner_radius: 0.1, height: 1.2}, right: {corner_radius: 0.1, height: 1.2}}
    - {station: 780.0, left: {corner_radius: 0.1, height: 1.2}, right: {corner_radius: 0.1, height: 1.2}}
speed_model:
  mass: 110
  friction: [0.0033, 0.0051]
  drag_area: [0.06, 0.12]
  air_density: 1.2
# no turns: the audit judges every fillet location of the surface
