#!/usr/bin/env python3
"""Generate the ILLUSTRATIVE timing splits of tracks/example-design.yaml.

The splits are the model's own prediction (trackaudit speed) at known
parameters, plus Gaussian noise of a fixed seed: they are not measurements.
tests/test_calibrate.c checks that calibration recovers these parameters
within their standard errors.  Usage, from the repository root, after make:

    python3 tools/example_splits.py > /tmp/timing.yaml
"""
import json
import random
import subprocess

TRACK = "tracks/example-design.yaml"
FRICTION = 0.0045        # the generating parameters
DRAG_AREA_M2 = 0.085
NOISE_S = 0.01           # standard deviation of the added noise
SEED = 11
STATIONS_M = [100.0, 250.0, 400.0, 560.0, 720.0, 900.0, 1080.0, 1270.0]

out = subprocess.run(["build/trackaudit", "speed", TRACK, "--friction", str(FRICTION),
                      "--drag-area", str(DRAG_AREA_M2), "--sample-interval", "10",
                      "--format", "json"], check=True, capture_output=True, text=True).stdout
times = {round(s["station_m"], 6): s["time_s"] for s in json.loads(out)["stations"]}
rng = random.Random(SEED)
print("timing:")
for st in STATIONS_M:
    t = times[st] + rng.gauss(0.0, NOISE_S)
    print(f"  - {{station: {st:.1f}, time: {t:.3f}}}")
