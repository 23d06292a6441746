# two-curves: synthetic test track of tools/test_tracks.py (seed 1), illustrative only
name: "two-curves (synthetic test track)"
state: synthetic, for the envelope search's checks (tests/test_envelope_search.c)
centreline:
  start_speed: 5.0
  grade: [[0.0, 8.0], [220.0, 8.0]]
  curves:
    - {start: 40.0, length: 50.0, radius: 40.0, direction: left, transition: 10.0}
    - {start: 130.0, length: 40.0, radius: 50.0, direction: right, transition: 10.0}
  floor_width: 1.4
  cross_sections:
    - {station: 0.0, left: {corner_radius: 0.1, height: 1.2}, right: {corner_radius: 0.1, height: 1.2}}
    - {station: 40.0, left: {corner_radius: 0.1, height: 1.2}, right: {corner_radius: 0.1, height: 1.2}}
    - {station: 50.0, left: {corner_radius: 0.1, height: 1.2}, right: {corner_radius: 0.5, height: 2.5}}
    - {station: 80.0, left: {corner_radius: 0.1, height: 1.2}, right: {corner_radius: 0.5, height: 2.5}}
    - {station: 100.0, left: {corner_radius: 0.1, height: 1.2}, right: {corner_radius: 0.1, height: 1.2}}
    - {station: 130.0, left: {corner_radius: 0.1, height: 1.2}, right: {corner_radius: 0.1, height: 1.2}}
    - {station: 140.0, left: {corner_radius: 0.5, height: 2.5}, right: {corner_radius: 0.1, height: 1.2}}
    - {station: 160.0, left: {corner_radius: 0.5, height: 2.5}, right: {corner_radius: 0.1, height: 1.2}}
    - {station: 180.0, left: {corner_radius: 0.1, height: 1.2}, right: {corner_radius: 0.1, height: 1.2}}
    - {station: 220.0, left: {corner_radius: 0.1, height: 1.2}, right: {corner_radius: 0.1, height: 1.2}}
speed_model:
  mass: 110
  friction: [0.0033, 0.0051]
  drag_area: [0.06, 0.12]
  air_density: 1.2
# no turns: the audit judges every fillet location of the surface
