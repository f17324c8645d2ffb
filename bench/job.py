#!/usr/bin/env python3
# job.py: runs the main job (scripts/octet_truss.gml) on the shared scans, scaled to 60 mm, and
# reads its time per step (the report's timings_ms), its wall time and the process's peak RSS.
# bench/run uses it for the Nefertiti case; run alone it prints the same for several scans.
# The anchor is OpenSCAD 2025 with Manifold: 31.5 s for the 6-cell octet frame around Nefertiti.
# Usage: python3 bench/job.py [build/gmlrun] [RUNS] [scan ...]
import json
import os
import statistics
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SHARED = os.path.join(os.path.dirname(ROOT), "shared", "artefacts")
NEFERTITI = "nefertiti_lowres.obj"
UNITS = {"stanford_bunny.obj": "m", "mug.obj": "cm"}
# The pipeline's order; steps the report has and this list lacks are printed after these.
STEPS = ["load", "bvh", "rays", "clip", "carve", "erode", "split", "loose", "struts", "measure",
         "write_volume_clearance"]


def one(gmlrun, scan, cells, size=60):
    """One run: (wall s, peak RSS KB, report dict)."""
    with tempfile.TemporaryDirectory() as out:
        args = [gmlrun, os.path.join(ROOT, "scripts", "octet_truss.gml"), os.path.join(SHARED, scan), "-o", out,
                "-D", "units=" + UNITS.get(scan, "mm"), "-D", "size=%g" % size, "-D", "cells=%d" % cells]
        t = time.perf_counter()
        p = subprocess.Popen(args, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
        err = p.stderr.read()
        _, status, ru = os.wait4(p.pid, 0)
        wall = time.perf_counter() - t
        if os.waitstatus_to_exitcode(status) != 0:
            raise RuntimeError("the job failed on %s at %d cells: %s" % (scan, cells, err.decode(errors="replace")))
        with open(os.path.join(out, os.path.splitext(scan)[0] + "_report.json")) as f:
            return wall, ru.ru_maxrss, json.load(f)


def median_job(gmlrun, scan, cells, runs, size=60):
    """Medians over runs: (wall s, peak RSS KB, struts, {step: ms}, bytes of the written halves
    as held in memory)."""
    rs = [one(gmlrun, scan, cells, size) for _ in range(max(1, runs))]
    steps = {k: statistics.median(r[2]["timings_ms"].get(k, 0) for r in rs) for k in rs[0][2].get("timings_ms", {})}
    return (statistics.median(r[0] for r in rs), statistics.median(r[1] for r in rs), struts_of(rs[0][2]), steps,
            frame_bytes(rs[0][2]))


def frame_bytes(report):
    """The written halves as gmlrun holds them: 24 bytes a vertex (double x, y, z) and 12 a
    triangle (three indices). 0 when the report does not give the vertices."""
    try:
        return sum(p["triangles"] * 12 + p["solid"]["vertices"] * 24 for p in report["parts"])
    except (KeyError, TypeError):
        return 0


def struts_of(report):
    """Node-to-node struts in the written halves (solidify's count); the report's top-level
    "struts" counts lattice lines, each spanning several cells, which grows slower than the work."""
    try:
        return sum(p["solid"]["struts"] for p in report["parts"])
    except (KeyError, TypeError):
        return report["struts"]


def ordered_steps(steps):
    return [s for s in STEPS if s in steps] + sorted(s for s in steps if s not in STEPS)


if __name__ == "__main__":
    gml = sys.argv[1] if len(sys.argv) > 1 else os.path.join(ROOT, "build", "gmlrun")
    runs = int(sys.argv[2]) if len(sys.argv) > 2 else 3
    scans = sys.argv[3:] or [NEFERTITI, "stanford_bunny.obj", "laurana50k.ply", "mug.obj"]
    if not os.path.isdir(SHARED):
        print("bench/job.py needs ../shared/artefacts; skipped")
        sys.exit(0)
    print("%-22s %5s %7s %8s %8s  steps, ms" % ("scan (60 mm)", "cells", "struts", "wall s", "peak MB"))
    for scan in scans:
        for cells in (6, 12, 24):
            wall, peak, struts, steps, _ = median_job(gml, scan, cells, runs)
            print("%-22s %5d %7d %8.3f %8.1f  " % (scan, cells, struts, wall, peak / 1024) +
                  " ".join("%s %.0f" % (s, steps[s]) for s in ordered_steps(steps)))
    print("anchor: OpenSCAD 2025 (Manifold), Nefertiti at 60 mm, 6 cells, no clearance/halves/loose-piece removal: 31.5 s")
