#!/usr/bin/env python3
# bench/pack.py: issue 21's figures on the shared scans: per scan, the pins placed, the coverage
# of the artefact by both halves before and after feelers (share within reach, largest distance
# to a strut's axis, against one cell), the feelers added and the time. Units and cells as
# tests/cli/test_octet.py frames them.   bench/pack.py [GMLRUN] [SCAN ...]
import json
import os
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SHARED = os.path.join(os.path.dirname(ROOT), "shared", "artefacts")
UNITS = {"nefertiti_lowres.obj": "mm", "demosthenes_lowres.obj": "m", "laurana50k.ply": "mm", "greek_helmet.obj": "in",
         "mug.obj": "cm", "teapot.obj": "in", "stanford_bunny.obj": "m", "pig.stl": "mm", "many_small_holes.ply": "m",
         "non_manif_hole.ply": "m", "bad-stl-wing.stl": "mm"}
BIG = ("nefertiti_lowres.obj", "demosthenes_lowres.obj", "laurana50k.ply")
gmlrun = sys.argv[1] if len(sys.argv) > 1 else os.path.join(ROOT, "build", "gmlrun")
scans = sys.argv[2:] or sorted(UNITS)
print("| scan | pins | share before | max before mm | share after | max after mm | cell mm | feelers | s |")
with tempfile.TemporaryDirectory() as d:
    for s in scans:
        path = os.path.join(SHARED, s)
        if not os.path.exists(path):
            continue
        args = [gmlrun, os.path.join(ROOT, "scripts", "octet_truss.gml"), path, "-D", "units=" + UNITS[s], "-o", d, "-q"]
        if s in BIG:
            args += ["-D", "cells=8"]
        p = subprocess.run(args, capture_output=True, text=True)
        if p.returncode != 0:
            print("| %s | failed: %s |" % (s, p.stderr.strip().splitlines()[-1] if p.stderr.strip() else p.returncode))
            continue
        r = json.load(open(os.path.join(d, os.path.splitext(s)[0] + "_report.json")))
        c = r["coverage"]
        b, a = c["before"]["both"], c["after"]["both"]
        print("| %s | %d | %.3f | %.2f | %.3f | %.2f | %.1f | %d | %.1f |" % (
            s, r["pins"]["count"], b["share"], b["max_mm"], a["share"], a["max_mm"], c["cell_mm"], c["feelers_added"], r["seconds"]))
        sys.stdout.flush()
