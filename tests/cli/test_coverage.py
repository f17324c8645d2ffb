# test_coverage.py: the report's support coverage (issue 21.4) on the amphora, against an outside
# oracle. Open3D measures, from the place the report names as the worst, the distance to the
# nearer written half; each strut's surface lies within its radius of its centre line (its
# polygon's flats within the apothem, r cos(pi/sides)), so that distance plus the apothem can be
# no more than the report's largest distance to a centre line (max_mm). The oracle proves on its
# control first that it fails when the report would understate: the same place moved 40 mm off.
# The report's figures hang together: shares in [0, 1], feelers never make the largest distance
# larger, and coverage/why is given exactly when the largest distance after them is over a cell
# (with the places left and the undercuts among them).
import json
import os
import sys
import tempfile

import numpy as np

import oracle
from common import ROOT, run, check, finish

try:
    import open3d as o3d
except Exception:
    o3d = None

dist_ok = check(o3d is not None, "oracle: python3-open3d is importable by %s" % sys.executable) and oracle.prove_distance(check, o3d)

with tempfile.TemporaryDirectory() as d:
    rc, so, se = run(["scripts/octet_truss.gml", "-o", d, "-q"], cwd=ROOT, timeout=1200)
    check(rc == 0, "the amphora frames", so + se)
    if rc != 0:
        finish()
    rep = json.load(open(os.path.join(d, "amphora_report.json")))
    cov = rep["coverage"]
    cell = cov["cell_mm"]
    for when in ("before", "after"):
        for h in ("base", "summit", "both"):
            c = cov[when][h]
            check(0 <= c["share"] <= 1 and c["max_mm"] >= 0, "%s feelers, %s: share %.4f, largest distance %.2f mm" % (when, h, c["share"], c["max_mm"]))
    check(cov["after"]["both"]["max_mm"] <= cov["before"]["both"]["max_mm"] + 1e-9,
          "feelers do not make the largest distance larger (%.2f -> %.2f mm)" % (cov["before"]["both"]["max_mm"], cov["after"]["both"]["max_mm"]))
    over = cov["after"]["both"]["max_mm"] > cell
    check((cov["why"] is not None) == over and (not over or 0 <= cov["undercuts"] <= cov["places_left"]),
          "coverage/why is given exactly when the largest distance (%.2f mm) is over a cell (%g mm): %s"
          % (cov["after"]["both"]["max_mm"], cell, cov["why"]))
    if dist_ok:
        # the place the report names as the worst: Open3D's distance from it to the nearer half,
        # plus the strut's apothem, is no more than the report's largest distance (each strut's
        # surface lies within its radius of its centre line), and no less than it by more than
        # the largest pad or node hull reaches past a strut (a cell)
        scene = o3d.t.geometry.RaycastingScene()
        for h in ("base", "summit"):
            pv, pf = oracle.read_stl(os.path.join(d, "amphora_%s.stl" % h))
            scene.add_triangles(o3d.core.Tensor(np.asarray(pv, np.float32)), o3d.core.Tensor(np.asarray(pf, np.uint32)))
        r = rep["parameters"]["radius"] * np.cos(np.pi / rep["parameters"]["sides"])
        top = cov["after"]["both"]["max_mm"]
        worst = np.asarray([cov["after"]["both"]["worst"]], np.float32)
        near = float(scene.compute_distance(o3d.core.Tensor(worst)).numpy()[0]) + r
        moved = float(scene.compute_distance(o3d.core.Tensor(worst + np.float32(40))).numpy()[0]) + r
        if check(moved > top + 1, "oracle control: the worst place moved 40 mm off lies %.2f mm from the halves, more than the report's %.2f" % (moved, top)):
            check(top - cell <= near <= top + 1e-3,
                  "Open3D: the report's worst place lies %.2f mm from a half's surface + radius, within a cell below its %.2f mm" % (near, top))
finish()
