# test_orient.py: -D up (issue 21.3). The built-in amphora (a z-up model) turned up=x lies on its
# side, up=-z stands on its mouth: the report's artefact box is the turned one and records the
# turn, and the halves are framed round the turned artefact (their box holds it). With the
# shared scans: the teapot (a y-up file) with up=auto is stood on its base: the turn chosen is
# y, the outputs are those of up=y, and its base (the flat bottom of the file's -y side) lies
# lowest. Bad values exit 2 with one line.
import json
import os
import tempfile

import numpy as np

import oracle
from common import ROOT, run, check, finish

SHARED = os.path.join(os.path.dirname(ROOT), "shared", "artefacts")


def frame(out, *args, stem="amphora"):
    rc, so, se = run(["scripts/octet_truss.gml"] + list(args) + ["-o", out, "-q"], cwd=ROOT, timeout=1200)
    check(rc == 0, "frames with %s" % " ".join(args), so + se)
    return json.load(open(os.path.join(out, stem + "_report.json"))) if rc == 0 else None


with tempfile.TemporaryDirectory() as d:
    ref = frame(os.path.join(d, "z"), "-D", "pins=0")
    lo, hi = (np.array(v) for v in ref["artefact"]["bbox_mm"])
    size = hi - lo
    for up, want in (("x", [size[2], size[1], size[0]]), ("-z", [size[0], size[1], size[2]])):
        rep = frame(os.path.join(d, up), "-D", "up=" + up, "-D", "pins=0")
        if rep is None:
            continue
        a, b = (np.array(v) for v in rep["artefact"]["bbox_mm"])
        o = rep["orientation"]
        check(o["up"] == up and not o["chosen"] and np.allclose(b - a, want, atol=1e-6),
              "up=%s: the report records the turn and the artefact's box is the turned one" % up,
              "%s %s" % (o, b - a))
        base, _ = oracle.read_stl(os.path.join(d, up, "amphora_base.stl"))
        summit, _ = oracle.read_stl(os.path.join(d, up, "amphora_summit.stl"))
        both = np.vstack([base, summit])
        check((both.min(axis=0) <= a + 1e-3).all() and (both.max(axis=0) >= b - 1e-3).all(),
              "up=%s: the halves are framed round the turned artefact" % up)

    teapot = os.path.join(SHARED, "teapot.obj")
    if os.path.exists(teapot):
        auto = frame(os.path.join(d, "auto"), teapot, "-D", "units=in", "-D", "up=auto", "-D", "pins=0", stem="teapot")
        upy = frame(os.path.join(d, "y"), teapot, "-D", "units=in", "-D", "up=y", "-D", "pins=0", stem="teapot")
        if auto and upy:
            o = auto["orientation"]
            scores = {s["up"]: s for s in o["scores"]}
            check(o["up"] == "y" and o["chosen"] and len(scores) == 6,
                  "teapot up=auto: the turn chosen is y (its base down), every turn scored",
                  json.dumps(o["scores"]))
            best = max(s["support_mm"] for s in o["scores"])
            check(scores["y"]["support_mm"] >= 0.95 * best and
                  scores["y"]["footprint_mm2"] == max(s["footprint_mm2"] for s in o["scores"] if s["support_mm"] >= 0.95 * best),
                  "teapot: y is within 5%% of the most support (%.0f of %.0f mm) and stands on the largest footprint (%.0f mm2)"
                  % (scores["y"]["support_mm"], best, scores["y"]["footprint_mm2"]))
            check(auto["artefact"]["bbox_mm"] == upy["artefact"]["bbox_mm"] and
                  [p["volume_mm3"] for p in auto["parts"]] == [p["volume_mm3"] for p in upy["parts"]],
                  "teapot: up=auto frames exactly as up=y")
            check(abs(auto["artefact"]["bbox_mm"][1][2] - auto["artefact"]["bbox_mm"][0][2] - 3.15 * 25.4) < 0.5,
                  "teapot: turned, its height (the file's y extent, 3.15 in) is along z",
                  str(auto["artefact"]["bbox_mm"]))
    else:
        print("skip the teapot: %s is absent" % SHARED)

    for bad in ("up=w", "up=xy", "up=1"):
        rc, so, se = run(["scripts/octet_truss.gml", "-o", os.path.join(d, "bad"), "-D", bad], cwd=ROOT, timeout=60)
        lines = [l for l in se.splitlines() if l.strip()]
        check(rc == 2 and len(lines) == 1 and "up must be" in lines[0], "-D %s: exit 2, one line" % bad, se)

finish()
