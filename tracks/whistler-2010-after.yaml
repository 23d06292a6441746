# Whistler Sliding Centre, Turn 16 exit, after the changes made right after the
# accident, as the paper lists them from the FIL Official Report (2010):
#   1. the outside wall raised by 2.26 m (over 18 m): 1.0 + 2.26 = 3.26 m here;
#   3. "Squaring off the curve of the ice between the base of the track and the
#      side walls of the outrun": the fillet is gone (radius 0).
# All other numbers are those of whistler-2010.yaml (the paper, Table 1).
name: Whistler Sliding Centre
state: after the February 2010 changes (outside wall raised, fillet squared off)
sources:
  - "M. Hubbard, Luge Track Safety (the paper), Table 1: R, beta, h_w before the change, d"
  - "FIL Official Report (2010), as quoted in the paper's Introduction: wall +2.26 m, fillet squared off"
  - "Coroner's report, case 2010-0269-0002, as quoted in the paper: design maximum 136.3 km/h, measured 154 km/h"
speeds:
  design_max: 37.86     # m/s; Coroner's report, quoted in the paper
  measured_max: 42.78   # m/s; Coroner's report, quoted in the paper
turns:
  - name: "16"
    sections:
      - id: exit-inside
        turn_radius: 38.0          # m; Table 1 (Googlemaps)
        fillet_radius: 0.0         # m; "squared off" (FIL report): a square corner
        slope: 0.0                 # rad; Table 1 (estimated)
        in_bend: true
        exit_wall_height: 3.26     # m; 1.0 (Table 1, estimated) + 2.26 (FIL report)
        exit_wall_distance: 23.4   # m; Table 1 (Googlemaps)
        speed: 39.81               # m/s; the accident speed (paper, Methods)
