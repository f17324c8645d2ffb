# test_coverage.py: the report's support coverage (issue 21.4) on the amphora, and on the mug
# when the shared scans are present, against an outside oracle. Open3D measures, from the place
# the report names as the worst, the distance to the nearer written half; each strut's surface
# lies within its radius of its centre line (its polygon's flats within the apothem,
# r cos(pi/sides)), so that distance plus the apothem can be no more than the report's largest
# distance to a centre line (max_mm). The oracle proves on its control first that it fails when
# the report would understate: the same place moved 40 mm off.
# Feelers make it better: on the amphora, whose farthest place lies more than a cell from every
# strut before them, they bring every place within a cell, and Open3D finds the place that was
# the farthest before them within a cell of a written half. The report's
# figures hang together: shares in [0, 1], feelers never make the largest distance larger, and
# coverage/why is given exactly when the largest distance after them is over a cell (with the
# places left, and the undercuts, the enclosed places and those across the plane among them).
# The mug lies on its side at the default plane (z at 0.5): the inner floor of its cup is enclosed
# (no strut near it would let a half come off), so the frame, given no split_axis or split_at,
# chooses the plane again as split_axis=auto split_at=auto would and keeps the better (every place
# within a cell; stderr and split/refit say so; fails with that step out: 11.46 mm). With the
# plane given (-D split_axis=z) it is kept, and the report must say why places are left, place by
# place (coverage/places: where, how far, the half, the reason; the reasons add up to the counts).
# Open3D checks that neither report understates.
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
MUG = os.path.join(ROOT, "..", "shared", "artefacts", "mug.obj")
HELMET = os.path.join(ROOT, "..", "shared", "artefacts", "greek_helmet.obj")


def frame(name, args, d, stderr=False):
    rc, so, se = run(["scripts/octet_truss.gml"] + args + ["-o", d, "-q"], cwd=ROOT, timeout=1200)
    check(rc == 0, "%s frames" % name, so + se)
    rep = json.load(open(os.path.join(d, "%s_report.json" % name))) if rc == 0 else None
    return (rep, se) if stderr else rep


def halves_scene(d, name):
    scene = o3d.t.geometry.RaycastingScene()
    for h in ("base", "summit"):
        pv, pf = oracle.read_stl(os.path.join(d, "%s_%s.stl" % (name, h)))
        scene.add_triangles(o3d.core.Tensor(np.asarray(pv, np.float32)), o3d.core.Tensor(np.asarray(pf, np.uint32)))
    return scene


def distance(scene, p):
    return float(scene.compute_distance(o3d.core.Tensor(np.asarray([p], np.float32))).numpy()[0])


def figures(name, rep):
    cov = rep["coverage"]
    cell = cov["cell_mm"]
    for when in ("before", "after"):
        for h in ("base", "summit", "both"):
            c = cov[when][h]
            check(0 <= c["share"] <= 1 and c["max_mm"] >= 0, "%s, %s feelers, %s: share %.4f, largest distance %.2f mm" % (name, when, h, c["share"], c["max_mm"]))
    check(cov["after"]["both"]["max_mm"] <= cov["before"]["both"]["max_mm"] + 1e-9,
          "%s: feelers do not make the largest distance larger (%.2f -> %.2f mm)" % (name, cov["before"]["both"]["max_mm"], cov["after"]["both"]["max_mm"]))
    over = cov["after"]["both"]["max_mm"] > cell
    left = cov["places_left"]
    check((cov["why"] is not None) == over and (not over or (0 <= cov["undercuts"] <= left and cov["enclosed"] >= 0 and cov["across"] >= 0
                                                             and cov["enclosed"] + cov["across"] <= left)),
          "%s: coverage/why is given exactly when the largest distance (%.2f mm) is over a cell (%g mm), with %d places left, %d undercuts, %d enclosed, %d across: %s"
          % (name, cov["after"]["both"]["max_mm"], cell, left, cov["undercuts"], cov["enclosed"], cov["across"], cov["why"]))
    # the places left, one by one: where, how far (past a cell, the farthest the largest
    # distance), the half on its side and why it holds it not; the reasons add up to the counts
    places = cov["places"]
    whys = [p["why"] for p in places]
    reasons = ("enclosed", "across", "undercut", "no straight feeler", "no start", "reached")
    check(len(places) == left and all(p["mm"] > cell and p["half"] in ("base", "summit") and p["why"] in reasons for p in places)
          and (not places or abs(max(p["mm"] for p in places) - cov["after"]["both"]["max_mm"]) < 1e-6)
          and whys.count("enclosed") == cov["enclosed"] and whys.count("across") == cov["across"]
          and whys.count("enclosed") + whys.count("across") + whys.count("undercut") <= cov["undercuts"] + cov["enclosed"] + cov["across"],
          "%s: each of the %d places left is listed past a cell with its half and a reason (%s)"
          % (name, left, ", ".join("%d %s" % (whys.count(w), w) for w in reasons if w in whys) or "none"))
    return cov, cell


def worst_place(name, rep, d, scene):
    # the place the report names as the worst: Open3D's distance from it to the nearer half is
    # no more than the report's largest distance (each centre line lies in its solid; past a
    # feeler's capped end the apothem cannot be taken off), and no less than it, with the
    # apothem, by more than the largest pad or node hull reaches past a strut (a cell)
    cov = rep["coverage"]
    cell = cov["cell_mm"]
    r = rep["parameters"]["radius"] * np.cos(np.pi / rep["parameters"]["sides"])
    top = cov["after"]["both"]["max_mm"]
    worst = np.asarray(cov["after"]["both"]["worst"], np.float32)
    near = distance(scene, worst)
    moved = distance(scene, worst + np.float32(40))
    if check(moved > top + 1, "%s: oracle control: the worst place moved 40 mm off lies %.2f mm from the halves, more than the report's %.2f" % (name, moved, top)):
        check(top - cell <= near + r and near <= top + 1e-3,
              "%s, Open3D: the report's worst place lies %.2f mm from a half's surface, no more than its %.2f mm, less by under a cell with the apothem (%.2f)" % (name, near, top, r))



with tempfile.TemporaryDirectory() as d:
    rep = frame("amphora", [], d)
    if rep is None:
        finish()
    cov, cell = figures("amphora", rep)
    before, after = cov["before"]["both"]["max_mm"], cov["after"]["both"]["max_mm"]
    # the improvement: the amphora's farthest place lies past a cell before feelers, within one after
    check(before > cell, "amphora: before feelers its farthest place lies past a cell (%.2f > %g mm), so feelers have work" % (before, cell))
    check(after <= cell and cov["feelers_added"] > 0 and cov["places_left"] == 0,
          "amphora: %d feelers bring every place within a cell (%.2f -> %.2f mm, %d places left)" % (cov["feelers_added"], before, after, cov["places_left"]))
    check(cov["after"]["both"]["share"] >= cov["before"]["both"]["share"] - 1e-9,
          "amphora: feelers do not lower the share within reach (%.4f -> %.4f)" % (cov["before"]["both"]["share"], cov["after"]["both"]["share"]))
    if dist_ok:
        scene = halves_scene(d, "amphora")
        worst_place("amphora", rep, d, scene)
        # the place that was the farthest before feelers: now within a cell of a written half
        # (Open3D), as it must be when it lies within a cell of a strut's centre line
        was = np.asarray(cov["before"]["both"]["worst"], np.float32)
        near = distance(scene, was)
        check(near <= cell + 1e-3, "amphora, Open3D: the place farthest before feelers (%.2f mm) now lies %.2f mm from a half's surface, within a cell" % (before, near))

if os.path.exists(MUG):
    # the default plane (neither split_axis nor split_at given): z at 0.5 left 64 enclosed places
    # past a cell, so the frame chooses the plane again as split_axis=auto split_at=auto would,
    # keeps the better and says so (stderr, split/refit); the default plane heads support/tried
    with tempfile.TemporaryDirectory() as d:
        rep, se = frame("mug", [MUG, "-D", "units=cm"], d, stderr=True)
        if rep is not None:
            cov, cell = figures("mug", rep)
            sp, rf, tried = rep["split"], rep["split"]["refit"], rep["support"]["tried"]
            after = cov["after"]["both"]["max_mm"]
            check(rf is not None and rf["from"]["axis"] == "z" and rf["from"]["at"] == 0.5 and rf["from"]["max_mm"] > cell
                  and rf["from"]["enclosed"] > 0 and rf["kept"] == "auto" and sp["chosen"] and (sp["axis"], sp["at"]) != ("z", 0.5)
                  and after <= cell and cov["places_left"] == 0 and abs(rf["to"]["max_mm"] - after) < 1e-9,
                  "mug: the default plane left %s enclosed places past a cell (%.2f mm), so the frame chose %s at %.2f: every place within a cell (%.2f mm)"
                  % (rf and rf["from"]["enclosed"], rf["from"]["max_mm"] if rf else -1, sp["axis"], sp["at"], after), json.dumps(rf))
            check((tried[0]["axis"], tried[0]["at"]) == ("z", 0.5) and rf is not None and abs(tried[0].get("coverage_mm", 0) - rf["from"]["max_mm"]) < 1e-9
                  and rep["support"]["reference_plane"] == {"axis": "z", "at": 0.5},
                  "mug: the default plane heads support/tried as the reference, with its largest distance after feelers (%s)" % tried[0])
            check("framed at %s %.2f instead" % (sp["axis"], sp["at"]) in se and "64 places" in se,
                  "mug: stderr says the default plane left places past a cell and which plane was used", se)
            if dist_ok:
                worst_place("mug", rep, d, halves_scene(d, "mug"))
    # the plane given (-D split_axis=z): kept, and the report says why places are left
    with tempfile.TemporaryDirectory() as d:
        rep = frame("mug", [MUG, "-D", "units=cm", "-D", "split_axis=z"], d)
        if rep is not None:
            cov, cell = figures("mug, split_axis=z", rep)
            check(rep["split"]["refit"] is None and (rep["split"]["axis"], rep["split"]["at"]) == ("z", 0.5) and cov["after"]["both"]["max_mm"] > cell,
                  "mug, split_axis=z: the plane given is kept (z at %.2f, %.2f mm)" % (rep["split"]["at"], cov["after"]["both"]["max_mm"]))
            if cov["after"]["both"]["max_mm"] > cell:
                check(cov["enclosed"] + cov["across"] > 0 and "enclosed" in cov["why"],
                      "mug: the places left past a cell are said to be enclosed or across the plane (%d, %d of %d)" % (cov["enclosed"], cov["across"], cov["places_left"]))
                # the farthest place (on the cup's inner floor, as far as the worst) is listed
                # as enclosed or across
                far = max(cov["places"], key=lambda p: p["mm"])
                check(far["why"] in ("enclosed", "across") and abs(far["mm"] - cov["after"]["both"]["max_mm"]) < 1e-6,
                      "mug: its farthest place (%.2f mm, the %s's) is listed as %s" % (far["mm"], far["half"], far["why"]))
            if dist_ok:
                worst_place("mug, split_axis=z", rep, d, halves_scene(d, "mug"))
else:
    print("skip: the mug (../shared/artefacts/mug.obj) is absent")

# The greek helmet: two places under its rim lie past a cell before feelers; its base cannot hold
# them (undercuts) and no straight feeler of the summit reaches the places it could hold them
# from, but feelers with a bend do: every place within a cell after them, and Open3D finds the
# place farthest before them within a cell of a written half. With split_at=auto the plane is
# chosen by coverage after feelers: the planes with more support leave places past a cell.
if os.path.exists(HELMET):
    with tempfile.TemporaryDirectory() as d:
        rep = frame("greek_helmet", [HELMET, "-D", "units=in"], d)
        if rep is not None:
            cov, cell = figures("greek helmet", rep)
            before, after = cov["before"]["both"]["max_mm"], cov["after"]["both"]["max_mm"]
            bent = sum(x[h]["bent"] for r in cov["rounds"] for x in (r, r["other"]) for h in ("base", "summit"))
            check(before > cell and after <= cell and bent > 0 and cov["places_left"] == 0,
                  "greek helmet: %d feelers, %d of them bent, bring every place within a cell (%.2f -> %.2f mm, %d left)"
                  % (cov["feelers_added"], bent, before, after, cov["places_left"]))
            if dist_ok:
                scene = halves_scene(d, "greek_helmet")
                worst_place("greek helmet", rep, d, scene)
                near = distance(scene, np.asarray(cov["before"]["both"]["worst"], np.float32))
                check(near <= cell + 1e-3, "greek helmet, Open3D: the place farthest before feelers (%.2f mm) now lies %.2f mm from a half's surface, within a cell" % (before, near))
    # split_at=auto: the plane with the most support (0.46) leaves a place past a cell; the auto
    # plane is the one with the most support of those whose feelers bring every place within one
    with tempfile.TemporaryDirectory() as d:
        rep = frame("greek_helmet", [HELMET, "-D", "units=in", "-D", "split_at=auto"], d)
        if rep is not None:
            cov, cell = figures("greek helmet, split_at=auto", rep)
            tried = rep["support"]["tried"]
            used = rep["support"]["support_mm"]
            more = [t for t in tried if t["support_mm"] > used]
            looked = [t for t in tried if "coverage_mm" in t]
            check(cov["after"]["both"]["max_mm"] <= cell and more and all(t.get("coverage_mm", 0) > cell for t in more)
                  and all(t["support_mm"] <= used or t["coverage_mm"] > cell for t in looked),
                  "greek helmet, split_at=auto: the plane at %.2f (%.0f mm of support) brings every place within a cell (%.2f mm); "
                  "the %d planes with more support leave places past one (%s)"
                  % (rep["split"]["at"], used, cov["after"]["both"]["max_mm"], len(more),
                     ", ".join("%.2f: %.2f mm" % (t["at"], t["coverage_mm"]) for t in more if "coverage_mm" in t)))
else:
    print("skip: the greek helmet (../shared/artefacts/greek_helmet.obj) is absent")
finish()
