#!/usr/bin/env python3
"""Write the synthetic test tracks of tests/data/tracks/ (issue 24's search checks):
S-bends of 2-8 curves with 0.5 m banks on each curve's outside and 10 cm fillets on
its inside and in the straights, deterministic (a fixed seed per track).  Illustrative
geometry, made to exercise the envelope search, not any real track.

    python3 tools/test_tracks.py tests/data/tracks
"""
import random
import sys

TRACKS = [  # name, curves, seed
    ("two-curves", 2, 1),
    ("s-bends-4", 4, 2),
    ("s-bends-6", 6, 3),
    ("eight-curves", 8, 4),
]


def track(name, n_curves, seed):
    rnd = random.Random(seed)
    grade = rnd.choice([8.0, 10.0, 12.0])
    s = 40.0
    curves, xs = [], [(0.0, (0.10, 1.2), (0.10, 1.2))]
    direction = rnd.choice(["left", "right"])
    for i in range(n_curves):
        radius = rnd.choice([30.0, 35.0, 40.0, 50.0, 60.0])
        trans = rnd.choice([10.0, 12.0, 15.0])
        length = rnd.choice([40.0, 50.0, 60.0])
        start, end = s, s + length
        curves.append((start, length, radius, direction, trans))
        bank = (0.5, rnd.choice([2.0, 2.5, 3.0]))
        fil = (0.10, 1.2)
        out_left = direction == "right"   # a right curve's outside is the left wall
        def sec(st, banked):
            if not banked:
                return (st, fil, fil)
            return (st, bank, fil) if out_left else (st, fil, bank)
        xs.append(sec(start, False))
        xs.append(sec(start + trans, True))
        xs.append(sec(end - trans, True))
        xs.append(sec(end + 10.0, False))
        s = end + rnd.choice([30.0, 40.0, 50.0])
        direction = "left" if direction == "right" else "right"
    last = s + 20.0
    xs.append((last, (0.10, 1.2), (0.10, 1.2)))
    out = [f"# {name}: synthetic test track of tools/test_tracks.py (seed {seed}), illustrative only",
           f"name: \"{name} (synthetic test track)\"",
           "state: synthetic, for the envelope search's checks (tests/test_envelope_search.c)",
           "centreline:",
           "  start_speed: 5.0",
           f"  grade: [[0.0, {grade}], [{last}, {grade}]]",
           "  curves:"]
    for (st, ln, r, d, tr) in curves:
        out.append(f"    - {{start: {st}, length: {ln}, radius: {r}, direction: {d}, transition: {tr}}}")
    out.append("  floor_width: 1.4")
    out.append("  cross_sections:")
    for (st, l, r) in xs:
        out.append(f"    - {{station: {st}, left: {{corner_radius: {l[0]}, height: {l[1]}}}, "
                   f"right: {{corner_radius: {r[0]}, height: {r[1]}}}}}")
    out += ["speed_model:",
            "  mass: 110",
            "  friction: [0.0033, 0.0051]",
            "  drag_area: [0.06, 0.12]",
            "  air_density: 1.2",
            "# no turns: the audit judges every fillet location of the surface",
            ""]
    return "\n".join(out)


def main():
    d = sys.argv[1] if len(sys.argv) > 1 else "tests/data/tracks"
    for name, n, seed in TRACKS:
        with open(f"{d}/{name}.yaml", "w") as f:
            f.write(track(name, n, seed))


if __name__ == "__main__":
    main()
