#!/usr/bin/env python3
"""A canonical scene (planmae-scenario/1) of FRAMES frames at 10 Hz for measuring pack's memory
and time: the ego circles a 200 m ring at 10 m/s, a second car follows 15 m behind; the lanes are
the ring as 8 arcs. With FAR_X, one lane vertex is moved to (FAR_X, 0).

    scripts/ring-scene.py 1000000 /tmp/long/long.json
    scripts/ring-scene.py 91 /tmp/far/far.json 1e7
    /usr/bin/time -v target/release/planmae pack --format json --config configs/test-tiny.json \\
        --input /tmp/long --out /tmp/long-packed
"""
import json
import math
import sys

if len(sys.argv) < 3:
    sys.exit(__doc__)
N, OUT = int(sys.argv[1]), sys.argv[2]
FAR = float(sys.argv[3]) if len(sys.argv) > 3 else None
R, W = 200.0, 10.0 / 200.0


def track(tid, lag):
    xs, ys, hs, vx, vy = [], [], [], [], []
    for k in range(N):
        a = W * k * 0.1 - lag / R
        xs.append(round(R * math.cos(a), 3))
        ys.append(round(R * math.sin(a), 3))
        h = a + math.pi / 2
        hs.append(round(math.atan2(math.sin(h), math.cos(h)), 4))
        vx.append(round(10 * math.cos(h), 3))
        vy.append(round(10 * math.sin(h), 3))
    return {"id": tid, "type": "vehicle", "length": 4.5, "width": 1.9, "height": 1.5,
            "valid": [True] * N, "x": xs, "y": ys, "heading": hs, "vx": vx, "vy": vy}


lanes = []
for j in range(8):
    pts = [[R * math.cos(2 * math.pi * (j + t / 20) / 8), R * math.sin(2 * math.pi * (j + t / 20) / 8)]
           for t in range(21)]
    lanes.append({"id": f"arc{j}", "centerline": pts, "type": "surface_street",
                  "successors": [f"arc{(j + 1) % 8}"], "speed_limit": 13.9})
if FAR is not None:
    lanes[0]["centerline"][10] = [FAR, 0.0]
scene = {"format": "planmae-scenario/1", "id": OUT.rsplit("/", 1)[-1], "dt": 0.1,
         "tracks": [track("ego", 0.0), track("follow", 15.0)], "ego": 0, "lanes": lanes}
with open(OUT, "w") as f:
    json.dump(scene, f)
