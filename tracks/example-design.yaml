# ILLUSTRATIVE new track design for trying trackaudit.  No real track: every
# number below is illustrative, chosen to span the ranges designers meet
# (turn radius 15-80 m, fillet radius 0-0.15 m, slopes -0.12 to 0.12 rad,
# bends and straights) so that some sections pass and some fail.
name: Example Design (illustrative)
state: pre-homologation design review, illustrative only
sources:
  - "illustrative: invented for the trackaudit examples, not a real track"
speeds:
  design_max: 31.0      # m/s; illustrative design calculation
  measured_max: 33.5    # m/s; illustrative: ~8% above design, as tracks tend to run faster
default_tolerances:     # illustrative build tolerances of a hand-maintained ice surface
  fillet_radius: 0.02   # m
  exit_wall_height: 0.05 # m
  speed: 0.5            # m/s
turns:
  - name: "1"
    sections:
      - id: t1-entry-inside
        turn_radius: 25.0        # m; illustrative
        fillet_radius: 0.0       # square corner: no launch
        slope: 0.10              # rad; illustrative downhill
        in_bend: true
        exit_wall_height: 1.5    # m; illustrative
      - id: t1-exit-inside
        turn_radius: 30.0        # m; illustrative
        fillet_radius: 0.10      # m; illustrative fillet at the inside wall of a bend
        slope: 0.08              # rad; illustrative
        in_bend: true
        exit_wall_height: 2.2    # m; illustrative
  - name: "S1"
    sections:
      - id: s1-left
        turn_radius: 80.0        # m; a near-straight transition, illustrative
        fillet_radius: 0.10      # m; the FIBT 2007 straight fillet (16.14)
        slope: 0.12              # rad; illustrative steep straight
        in_bend: false
        exit_wall_height: 2.8    # m; illustrative
      - id: s1-right
        turn_radius: 80.0        # m; illustrative
        fillet_radius: 0.15      # m; illustrative, larger than the FIBT 10 cm
        slope: 0.12              # rad; illustrative
        in_bend: false
        exit_wall_height: 1.2    # m; illustrative: too low for this speed
  - name: "2"
    sections:
      - id: t2-apex-inside
        turn_radius: 15.0        # m; illustrative tight hairpin
        fillet_radius: 0.05      # m; illustrative
        slope: -0.05             # rad; illustrative slight uphill
        in_bend: true
        exit_wall_height: 3.0    # m; illustrative
      - id: t2-exit-inside
        turn_radius: 18.0        # m; illustrative
        fillet_radius: 0.0       # square corner
        slope: -0.05             # rad; illustrative
        in_bend: true
        exit_wall_height: 1.0    # m; illustrative
  - name: "3"
    sections:
      - id: t3-exit-inside
        turn_radius: 50.0        # m; illustrative
        fillet_radius: 0.125     # m; illustrative: the Whistler fillet radius
        slope: 0.0               # rad; illustrative
        in_bend: true
        exit_wall_height: 1.0    # m; illustrative
        speed: 31.0              # m/s; illustrative local speed
  - name: "outrun"
    sections:
      - id: outrun-left
        turn_radius: 60.0        # m; illustrative
        fillet_radius: 0.10      # m; illustrative
        slope: -0.12             # rad; illustrative uphill braking stretch
        in_bend: false
        exit_wall_height: 2.5    # m; illustrative
        tolerances:
          turn_radius: 2.0       # m; illustrative survey uncertainty
          slope: 0.01            # rad; illustrative
