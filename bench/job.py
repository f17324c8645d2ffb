#!/usr/bin/env python3
# job.py: times the main job per step (from the report's timings_ms) and as a whole process, on
# the shared scans at 6, 12 and 24 cells along the longest axis; medians of RUNS runs. The anchor
# is OpenSCAD 2025 with Manifold: 31.5 s for the 6-cell octet frame around Nefertiti at 60 mm.
# Usage: python3 bench/job.py [build/gmlrun] [RUNS] [scan ...]
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
GMLRUN = sys.argv[1] if len(sys.argv) > 1 else os.path.join(ROOT, "build", "gmlrun")
RUNS = int(sys.argv[2]) if len(sys.argv) > 2 else 3
SHARED = os.path.join(os.path.dirname(ROOT), "shared", "artefacts")
SCANS = sys.argv[3:] or ["nefertiti_lowres.obj", "stanford_bunny.obj", "laurana50k.ply", "mug.obj"]
UNITS = {"stanford_bunny.obj": "m", "mug.obj": "cm"}
STEPS = ["load", "bvh", "rays", "clip", "carve", "erode", "split", "struts", "write_volume_clearance"]


def one(scan, cells):
    with tempfile.TemporaryDirectory() as out:
        args = [GMLRUN, os.path.join(ROOT, "scripts", "octet_truss.gml"), os.path.join(SHARED, scan), "-o", out,
                "-D", "units=" + UNITS.get(scan, "mm"), "-D", "size=60", "-D", "margin=0", "-D", "cell=%g" % (60.0 / cells)]
        t = time.perf_counter()
        subprocess.run(args, check=True, capture_output=True)
        wall = time.perf_counter() - t
        rep = json.load(open(os.path.join(out, os.path.splitext(scan)[0] + "_report.json")))
        return wall, rep


if not os.path.isdir(SHARED):
    print("bench/job.py needs ../shared/artefacts")
    sys.exit(0)
print("%-22s %5s %7s %8s " % ("scan (60 mm)", "cells", "struts", "wall s") + " ".join("%7s" % s[:7] for s in STEPS))
for scan in SCANS:
    for cells in (6, 12, 24):
        runs = [one(scan, cells) for _ in range(RUNS)]
        wall = statistics.median(r[0] for r in runs)
        steps = [statistics.median(r[1]["timings_ms"][s] for r in runs) for s in STEPS]
        print("%-22s %5d %7d %8.3f " % (scan, cells, runs[0][1]["struts"], wall) + " ".join("%7.0f" % s for s in steps))
print("anchor: OpenSCAD 2025 (Manifold), Nefertiti at 60 mm, 6 cells, no clearance/halves/loose-piece removal: 31.5 s")
