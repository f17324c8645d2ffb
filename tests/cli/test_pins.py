# test_pins.py: registration pins (issue 21.1) on the amphora, measured by outside oracles, each
# proved on its control first: Manifold (npm manifold-3d) for validity and boolean
# intersections, Open3D for distances, PrusaSlicer for "one manifold part".
#   - the halves assembled do not overlap (base ∩ summit = 0) although the pins stand past the
#     plane, and each half is one manifold part;
#   - the gap from a pin to its socket is the tolerance (0.2 mm by default, 0.35 when set);
#   - the summit seats one way only: turned by a half turn (and a quarter when the box is square)
#     about the plane's normal it meets the base's pins (∩ > 0), while without pins the same
#     turned summit sits down (∩ = 0: the control that shows the check can fail);
#   - -D pins=0 leaves them out (nothing past the plane), bad values exit 2 with one line;
#   - with the paper's 3 mm struts (-D radius=1.5) all three pins are still built.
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


def turned_copy(src, dst, centre, axis, quarter_turns):
    """The STL at src turned by quarter_turns x 90 degrees about the line through centre along
    the coordinate axis, written to dst (exact in float32: coordinates are only swapped and
    negated about a centre on the grid)."""
    v, f = oracle.read_stl(src)
    b, d = (axis + 1) % 3, (axis + 2) % 3
    v = np.array(v, dtype=np.float64)
    x, y = v[:, b] - centre[b], v[:, d] - centre[d]
    for _ in range(quarter_turns):
        x, y = -y, x
    v[:, b], v[:, d] = centre[b] + x, centre[d] + y
    oracle.write_stl(dst, v, f)


def frame(out, *extra):
    rc, so, se = run(["scripts/octet_truss.gml", "-o", out, "-q"] + list(extra), cwd=ROOT, timeout=1200)
    check(rc == 0, "the amphora frames with %s" % (" ".join(extra) or "the defaults"), so + se)
    return json.load(open(os.path.join(out, "amphora_report.json"))) if rc == 0 else None


why = oracle.manifold_missing()
if not check(why is None, "Manifold is installed for the oracle", why or ""):
    finish()
man_ok = oracle.prove_manifold(check)
dist_ok = check(o3d is not None, "oracle: python3-open3d is importable by %s" % sys.executable) and oracle.prove_distance(check, o3d)

with tempfile.TemporaryDirectory() as d:
    prusa_ok = oracle.prove_prusa(check, run)

    results = {}
    # pins are on by default (three); -D pins=0 leaves them out
    for tag, extra in (("pins", []), ("tol35", ["-D", "pin_tolerance=0.35"]), ("nopins", ["-D", "pins=0"]),
                       ("thick", ["-D", "radius=1.5"])):
        out = os.path.join(d, tag)
        rep = frame(out, *extra)
        if rep is None:
            finish()
        results[tag] = (out, rep)

    out, rep = results["pins"]
    pins = rep["pins"]
    axis = [abs(c) for c in rep["split"]["normal"]].index(1)
    p, n = rep["split"]["point"], rep["split"]["normal"]
    check(pins["count"] == 3 and len(pins["places"]) == 3 and pins["tolerance_mm"] == 0.2,
          "the report has 3 pins at 0.2 mm tolerance", json.dumps(pins))
    check(rep["clearance_guaranteed"] and rep["min_clearance_mm"] >= 1.0 and rep["halves_overlap_mm3"] == 0,
          "with pins the clearance is still certified and the report's overlap bound is 0",
          "%s %s %s" % (rep["clearance_guaranteed"], rep["min_clearance_mm"], rep["halves_overlap_mm3"]))
    base, summit = (os.path.join(out, "amphora_%s.stl" % h) for h in ("base", "summit"))

    # the pins stand past the plane: they are there
    bv, bf = oracle.read_stl(base)
    bv = np.array(bv)
    h = (bv - np.array(p)) @ np.array(n)
    check(abs(h.max() - pins["pin_height_mm"]) < 1e-3, "the base's pins stand %.1f mm past the plane" % pins["pin_height_mm"],
          "%.4f" % h.max())

    if man_ok:
        reqs = [{"volume": base}, {"volume": summit}, {"intersect": [base, summit]}]
        square = len(pins["blockers"]) > 1
        turns = [1, 2, 3] if square else [2]
        centre = [0.5 * (a + b) for a, b in zip(*pins["box"])]
        for tag in ("pins", "nopins"):
            o, r = results[tag]
            for t in turns:
                dst = os.path.join(d, "%s_summit_turned%d.stl" % (tag, t))
                turned_copy(os.path.join(o, "amphora_summit.stl"), dst, centre, axis, t)
                reqs.append({"intersect": [os.path.join(o, "amphora_base.stl"), dst]})
        ans = oracle.manifold(reqs)
        check(ans[0]["status"] == "NoError" and ans[1]["status"] == "NoError",
              "Manifold: base and summit are valid manifolds", json.dumps(ans[:2]))
        check(ans[2]["status"] == "NoError" and ans[2]["volume"] <= 1e-3,
              "Manifold: base ∩ summit assembled = %.4f mm3 (pins in their sockets)" % (ans[2]["volume"] or -1))
        k = 3
        for tag in ("pins", "nopins"):
            for t in turns:
                v = ans[k]["volume"]
                k += 1
                if tag == "pins":
                    check(v is not None and v > 1.0, "Manifold: the summit turned %d degrees meets the base's pins (∩ = %.1f mm3): it cannot seat so" % (90 * t, v or -1))
                else:
                    check(v is not None and v <= 1e-3, "control: without pins the summit turned %d degrees sits down (∩ = %.4f mm3)" % (90 * t, v if v is not None else -1))

    if dist_ok:
        for tag in ("pins", "tol35"):
            o, r = results[tag]
            pv, pf = oracle.read_stl(os.path.join(o, "amphora_base.stl"))
            sv, sf = oracle.read_stl(os.path.join(o, "amphora_summit.stl"))
            pv = np.array(pv)
            hh = (pv - np.array(p)) @ np.array(n)
            near = np.zeros(len(pv), bool)
            for q in r["pins"]["places"]:
                near |= np.linalg.norm(pv - np.array(q), axis=1) < 2 * r["pins"]["pin_apothem_mm"] + 1
            pts = pv[(hh > 0.05) & near]
            scene = o3d.t.geometry.RaycastingScene()
            scene.add_triangles(o3d.core.Tensor(np.array(sv, np.float32)), o3d.core.Tensor(np.array(sf, np.uint32)))
            gap = float(scene.compute_distance(o3d.core.Tensor(pts.astype(np.float32))).numpy().min())
            want = min(r["pins"]["tolerance_mm"], r["pins"]["socket_depth_mm"] - r["pins"]["pin_height_mm"])
            check(abs(want - r["pins"]["tolerance_mm"]) < 1e-9, "%s: the socket is deeper than the pin by at least the tolerance" % tag)
            check(len(pts) >= 3 * 32 and abs(gap - want) < 2e-3,
                  "Open3D: pin to socket gap %.4f mm = the tolerance %.2f mm (%d pin points)" % (gap, want, len(pts)))

    if prusa_ok:
        for f in (base, summit):
            info = (oracle.prusa_objects(f) or [{}])[0]
            check(info.get("manifold") == "yes" and info.get("number_of_parts") == "1",
                  "prusa-slicer: %s is one manifold part" % os.path.basename(f), repr(info))

    # The paper's 3 mm struts: solidify joins many of them as unions (struts too short for two
    # rings); the pads stay hulls, so their faces on the plane hold the pins (solidify once made
    # every merged node of the half a union there, and all three pins were left out).
    out3, rep3 = results["thick"]
    pins3 = rep3["pins"]
    b3, s3 = (os.path.join(out3, "amphora_%s.stl" % h) for h in ("base", "summit"))
    v3, _ = oracle.read_stl(b3)
    # its own plane: thick struts leave the z plane enclosed places past a cell, and the frame
    # chooses another (split/refit)
    h3 = (np.array(v3) - np.array(rep3["split"]["point"])) @ np.array(rep3["split"]["normal"])
    unions3 = sum(q["solid"]["union_clusters"] for q in rep3["parts"][:2])
    check(pins3["count"] == 3 and pins3.get("pins_left_out") == 0 and abs(h3.max() - pins3["pin_height_mm"]) < 1e-3 and unions3 > 0,
          "-D radius=1.5: all 3 pins built, standing %.1f mm past the plane (%d unions in the halves)"
          % (pins3.get("pin_height_mm", 0), unions3), "%s %.4f" % (json.dumps(pins3)[:400], h3.max()))
    if man_ok:
        a3 = oracle.manifold([{"volume": b3}, {"volume": s3}, {"intersect": [b3, s3]}])
        check(all(x["status"] == "NoError" for x in a3) and (a3[2]["volume"] or 0) <= 1e-3,
              "-D radius=1.5: Manifold finds both halves valid, base ∩ summit = %.4f mm3 (pins in their sockets)"
              % (a3[2]["volume"] if a3[2]["volume"] is not None else -1), json.dumps(a3))

    out0, rep0 = results["nopins"]
    v0, _ = oracle.read_stl(os.path.join(out0, "amphora_base.stl"))
    h0 = (np.array(v0) - np.array(p)) @ np.array(n)
    check(rep0["pins"]["count"] == 0 and h0.max() <= 0.01, "-D pins=0: no pins, nothing of the base past the plane",
          "%s %.4f" % (rep0["pins"], h0.max()))

    for bad in ("pins=2", "pins=7", "pins=1.5", "pin_tolerance=-1", "up=w"):
        rc, so, se = run(["scripts/octet_truss.gml", "-o", os.path.join(d, "bad"), "-D", bad], cwd=ROOT, timeout=60)
        lines = [l for l in se.splitlines() if l.strip()]
        bd = os.path.join(d, "bad")
        written = os.listdir(bd) if os.path.isdir(bd) else []
        check(rc == 2 and len(lines) == 1 and bad.split("=")[0] in lines[0] and not written,
              "-D %s: exit 2, one line, nothing written" % bad, "%d %r" % (rc, se))

finish()
