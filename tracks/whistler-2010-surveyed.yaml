# Whistler Sliding Centre, Turn 16 exit, with the inside fillet given as a surveyed
# cross-section instead of a radius (issue 12).
#
# SYNTHETIC DATA: the points are not a survey.  They are sampled from the design
# geometry of the paper (Table 1, Fig. 3a): a level floor, a 0.125 m quarter-circle
# fillet and 1 m of vertical wall, 1 cm apart, with 1 mm of Gaussian noise (see the
# header of profiles/whistler-t16-exit.csv).  The audit of this file must agree with
# tracks/whistler-2010.yaml (same verdict, zenith height within 1 %): the check that a
# survey of the design reproduces the design.
#
# The second section is illustrative, not Whistler's: ice built up at the base of the
# wall into a fillet deeper (0.30 m) than it is high (0.12 m), as hand-maintained ice can
# become.  Same synthetic noise.
name: Whistler Sliding Centre (surveyed profile, synthetic)
state: synthetic survey of the 2010 design geometry (not a measurement)
sources:
  - "M. Hubbard, Luge Track Safety (the paper), Table 1 and Fig. 3a: R, r, beta, h_w, d"
  - "Profile points: synthetic, sampled from that design geometry with 1 mm noise (trackaudit issue 12)"
  - "Coroner's report, case 2010-0269-0002, as quoted in the paper: design maximum 136.3 km/h, measured 154 km/h"
speeds:
  design_max: 37.86     # m/s (Coroner's report, quoted in the paper)
  measured_max: 42.78   # m/s (Coroner's report, quoted in the paper)
turns:
  - name: "16"
    sections:
      - id: exit-inside
        turn_radius: 37.875        # m; plan radius of the profile's y = 0, the wall face: 38 - 0.125 (Table 1)
        profile_file: profiles/whistler-t16-exit.csv   # synthetic survey of the design (see its header)
        slope: 0.0                 # rad; "estimated" (Table 1)
        in_bend: true              # the inside wall of Turn 16
        exit_wall_height: 1.0      # m; "estimated from photographs" (Table 1)
        exit_wall_distance: 23.4   # m; "measured from Googlemaps" (Table 1)
        speed: 39.81               # m/s; the accident speed (paper, Methods)
  - name: "illustrative"
    sections:
      - id: built-up-base
        turn_radius: 37.7          # m; plan radius of the wall face (illustrative)
        slope: 0.0                 # rad
        in_bend: true
        exit_wall_height: 1.0      # m
        speed: 39.81               # m/s
        profile:                   # [y, z] in m: y towards the wall (0 at its face), z up; synthetic
          - [-0.6003, 0.0005]
          - [-0.5752, -0.0003]
          - [-0.5509, -0.0002]
          - [-0.5239, 0.0004]
          - [-0.4990, 0.0002]
          - [-0.4746, 0.0002]
          - [-0.4517, 0.0009]
          - [-0.4245, 0.0005]
          - [-0.4017, -0.0017]
          - [-0.3759, -0.0005]
          - [-0.3497, -0.0000]
          - [-0.3245, -0.0006]
          - [-0.2997, 0.0004]
          - [-0.2759, 0.0021]
          - [-0.2500, 0.0028]
          - [-0.2267, 0.0030]
          - [-0.2018, 0.0065]
          - [-0.1766, 0.0108]
          - [-0.1535, 0.0144]
          - [-0.1296, 0.0226]
          - [-0.1063, 0.0289]
          - [-0.0822, 0.0358]
          - [-0.0602, 0.0492]
          - [-0.0412, 0.0604]
          - [-0.0205, 0.0757]
          - [-0.0054, 0.0962]
          - [-0.0015, 0.1208]
          - [0.0007, 0.1459]
          - [0.0014, 0.1704]
          - [0.0001, 0.1937]
          - [0.0006, 0.2194]
          - [-0.0005, 0.2437]
          - [-0.0010, 0.2695]
          - [0.0013, 0.2930]
          - [-0.0015, 0.3202]
          - [0.0014, 0.3456]
          - [-0.0019, 0.3675]
          - [0.0004, 0.3943]
          - [-0.0011, 0.4210]
          - [0.0011, 0.4452]
          - [0.0002, 0.4704]
          - [0.0016, 0.4956]
          - [0.0005, 0.5205]
          - [-0.0016, 0.5463]
          - [0.0010, 0.5705]
          - [-0.0020, 0.5944]
          - [0.0008, 0.6182]
          - [-0.0002, 0.6460]
          - [-0.0013, 0.6716]
          - [0.0006, 0.6948]
          - [0.0003, 0.7206]
          - [0.0001, 0.7461]
          - [-0.0007, 0.7696]
          - [0.0010, 0.7950]
          - [-0.0009, 0.8209]
          - [0.0015, 0.8446]
          - [-0.0014, 0.8699]
          - [-0.0001, 0.8947]
          - [0.0014, 0.9190]
