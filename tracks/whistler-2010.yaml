# Whistler Sliding Centre, Turn 16 exit, as raced in February 2010: the section
# where Nodar Kumaritashvili's sled met the inside-wall fillet and was ejected.
# Every number comes from Hubbard, "Luge Track Safety" (the paper), Table 1,
# unless the comment says otherwise.
name: Whistler Sliding Centre
state: as raced, February 2010 (before the post-accident changes)
sources:
  - "M. Hubbard, Luge Track Safety (the paper), Table 1: R, r, beta, h_w, d"
  - "Paper, Introduction and Methods: accident speed 39.81 m/s (143.3 km/h), measured in real time"
  - "Coroner's report, case 2010-0269-0002, as quoted in the paper: design maximum 136.3 km/h, measured 154 km/h"
speeds:
  design_max: 37.86     # m/s; 136.3 km/h "maximum pre-calculated speed" (Coroner's report, quoted in the paper)
  measured_max: 42.78   # m/s; top speed reached by 2009 (Coroner's report, quoted in the paper)
turns:
  - name: "16"
    sections:
      - id: exit-inside
        turn_radius: 38.0          # m; at the collision point, "measured from Googlemaps" (Table 1)
        fillet_radius: 0.125       # m; design drawings, Fig. 3a (Table 1)
        slope: 0.0                 # rad; "estimated" (Table 1): the downgrade reverts to uphill here
        in_bend: true              # the inside wall of Turn 16
        exit_wall_height: 1.0      # m; outside exit wall, "estimated from photographs" (Table 1)
        exit_wall_distance: 23.4   # m; diagonal cross-track distance, "measured from Googlemaps" (Table 1)
        speed: 39.81               # m/s; the accident speed (paper, Methods)
