# test_across.py: "across" feelers (issue 21.4): where a place of the artefact can be held only by
# a strut of one half reaching past the parting plane into the other half's side, the frame adds
# it, the half keeps it past the plane, and the other half's struts are cut back out of its swept
# path. The pig at the default cell and plane: under its ears two places lay past a cell (11.16
# mm) that only the base, reaching up past the plane, could hold; now every place is within a
# cell, with across struts in the report, and the halves are judged together by outside oracles,
# each proved on its control first:
#   - PrusaSlicer reads each half as one manifold part;
#   - Manifold finds each half a valid manifold of the report's volume, and the intersection of
#     base and summit 0, both as they are assembled and all the way along their opening: the
#     summit lifted off along +n step by step (0.5 mm) past the across struts' reach, each pose
#     intersecting the base in nothing; the control is the summit pushed 1 mm into the base,
#     which Manifold must find overlapping;
#   - the written base reaches past the plane as far as the report says (its STL's vertices; the
#     feature out, nothing would), the summit not at all, and the report's certified clearance
#     between the summit and the base's across struts is at least the clearance;
#   - the artefact lifts out of both halves (the report's rays).
# The mug: its cup's inner floor lies behind the cup's wall for a split through its axis (no
# place within a cell lets either half off, and the wall is thicker than a cell less the
# clearance and radius), so the report must still give it as enclosed, not across (with the plane
# given: by default the frame would choose another, test_coverage).
# Usage: test_across.py GMLRUN. Exit 77 (skip) when the scans are absent or GMLRUN_SKIP_SCANS is set.
import json
import os
import sys
import tempfile

import numpy as np

import oracle
from common import ROOT, run, check, finish, skip_reason

SHARED = os.path.join(os.path.dirname(ROOT), "shared", "artefacts")
STEP = 0.5  # mm between the summit's poses as it lifts off


def frame(name, args, d):
    rc, so, se = run(["scripts/octet_truss.gml"] + args + ["-o", d, "-q"], cwd=ROOT, timeout=1200)
    check(rc == 0, "%s frames" % name, so + se)
    return json.load(open(os.path.join(d, "%s_report.json" % name))) if rc == 0 else None


def moved(src, dst, offset):
    v, f = oracle.read_stl(src)
    oracle.write_stl(dst, v + np.asarray(offset), f)


def reach_past(path, point, normal):
    v, _ = oracle.read_stl(path)
    return float(((v - np.asarray(point)) @ np.asarray(normal)).max())


why = skip_reason("pig.stl")
if why:
    print("skip: " + why)
    sys.exit(77)
manifold_ok = oracle.prove_manifold(check)
prusa_ok = oracle.prove_prusa(check, lambda a: run(a, cwd=ROOT))

with tempfile.TemporaryDirectory() as d:
    rep = frame("pig", [os.path.join(SHARED, "pig.stl")], d)
    if rep is None:
        finish()
    cov, cell = rep["coverage"], rep["coverage"]["cell_mm"]
    before, after = cov["before"]["both"]["max_mm"], cov["after"]["both"]["max_mm"]
    xf = cov["across_feelers"]
    check(before > cell and after <= cell and cov["places_left"] == 0 and xf["base"] + xf["summit"] > 0,
          "pig: across feelers (base %d, summit %d) bring every place within a cell (%.2f -> %.2f mm, %d places left)"
          % (xf["base"], xf["summit"], before, after, cov["places_left"]))
    p, n = rep["split"]["point"], rep["split"]["normal"]
    base, summit = (os.path.join(d, "pig_%s.stl" % h) for h in ("base", "summit"))
    parts = {q["name"]: q for q in rep["parts"]}
    # the base's across struts stand past the plane, as far as the report says; the summit's
    # nothing (it has none here) and no pins of its own
    xb = parts["base"]["across"]
    rb, rs = reach_past(base, p, n), reach_past(summit, p, [-x for x in n])
    check(xb is not None and xb["struts"] == xf["base"] and xb["past_plane_mm"] > 1 and abs(rb - xb["past_plane_mm"]) < 1e-3
          and rs <= 0.01 and parts["summit"]["across"] is None,
          "pig: the base's %s across struts reach %.2f mm past the plane (the STL: %.2f mm), the summit %.3f mm"
          % (xb and xb["struts"], xb and xb["past_plane_mm"] or 0, rb, rs))
    check(xb is not None and xb["other_half_clearance_guaranteed"] and xb["other_half_clearance_mm"] >= rep["parameters"]["clearance"],
          "pig: the summit keeps %.2f mm from the base's across struts (certified at least the clearance)"
          % (xb and xb["other_half_clearance_mm"] or 0))
    check(rep["clearance_guaranteed"] and rep["halves_overlap_mm3"] == 0 and all(q["removable"] for q in rep["parts"]),
          "pig: clearance certified, nothing else past the plane, both halves removable",
          json.dumps([rep["clearance_guaranteed"], rep["halves_overlap_mm3"], [q["removable"] for q in rep["parts"]]]))
    if prusa_ok:
        for h, path in (("base", base), ("summit", summit)):
            objs = oracle.prusa_objects(path)
            check(len(objs) == 1 and objs[0].get("manifold") == "yes" and objs[0].get("number_of_parts") == "1",
                  "pig: PrusaSlicer reads the %s as one manifold part" % h, str(objs))
    if manifold_ok:
        # the summit's poses as it lifts off along +n, up to past the across struts' reach, and
        # the control, pushed 1 mm into the base
        top = (xb["past_plane_mm"] if xb else 0) + 2 * rep["parameters"]["radius"] + rep["parameters"]["clearance"]
        steps = [STEP * k for k in range(1, int(top / STEP) + 2)]
        poses = []
        for k, t in enumerate(steps + [-1.0]):
            poses.append(os.path.join(d, "lift%d.stl" % k))
            moved(summit, poses[-1], [t * x for x in n])
        ans = oracle.manifold([{"volume": base}, {"volume": summit}, {"intersect": [base, summit]}]
                              + [{"intersect": [base, q]} for q in poses])
        for a, h in zip(ans[:2], ("base", "summit")):
            check(a["status"] == "NoError" and abs(a["volume"] - parts[h]["volume_mm3"]) <= 1e-3 * parts[h]["volume_mm3"],
                  "pig: Manifold finds the %s a valid manifold of the report's volume (%s, %.1f mm3)" % (h, a["status"], a["volume"] or 0))
        ctl = ans[-1]
        if check(ctl["status"] == "NoError" and ctl["volume"] > 1,
                 "oracle control: the summit pushed 1 mm into the base overlaps it (%.1f mm3)" % (ctl["volume"] or 0)):
            lifts = ans[2:-1]
            worst = max((a["volume"] or 0) for a in lifts)
            check(all(a["status"] == "NoError" for a in lifts) and worst < 1e-6,
                  "pig: base and summit intersect in nothing, assembled and at each of %d poses as the summit lifts off "
                  "(every %.1f mm up to %.1f mm; the largest %.2g mm3)" % (len(steps), STEP, steps[-1], worst))

why = skip_reason("mug.obj")
if why:
    print("skip: " + why)
else:
    with tempfile.TemporaryDirectory() as d:
        rep = frame("mug", [os.path.join(SHARED, "mug.obj"), "-D", "units=cm", "-D", "split_axis=z"], d)
        if rep is not None:
            cov = rep["coverage"]
            whys = [q["why"] for q in cov["places"]]
            check(cov["places_left"] > 0 and whys.count("enclosed") == len(whys) and cov["across"] == 0
                  and "across feeler" in cov["why"],
                  "mug: the places left (%d, %.2f mm) are all enclosed, none across, and the report says across feelers were "
                  "tried: %s" % (cov["places_left"], cov["after"]["both"]["max_mm"], cov["why"]))
finish()
