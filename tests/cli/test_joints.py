# test_joints.py: joints for thick struts in small cells (issue 17). Two small shared scans framed
# at 4 mm cells with 0.75 mm struts, where solidify joins many nodes across struts too short for
# rings: the run must go through (it was refused as "too thick for the cell"), each half must be
# one manifold part in PrusaSlicer and a valid manifold of the report's volume in Manifold, the
# clearance certified, the halves on their sides of the split plane and (Manifold, where the pair
# fits one process) not overlapping.
# A strut thinner than min_radius is refused in one line, exit status 2.
# Usage: test_joints.py GMLRUN. Exit 77 (skip) when a scan is absent or GMLRUN_SKIP_SCANS is set.
import json
import os
import struct
import sys
import tempfile

import numpy as np

import oracle

try:
    import open3d as o3d
except Exception:  # Debian's python3-open3d is for /usr/bin/python3
    o3d = None
from common import GMLRUN, ROOT, run, check, finish, skip_reason

SHARED = os.path.join(os.path.dirname(ROOT), "shared", "artefacts")
SCANS = [("mug.obj", "cm"), ("pig.stl", "mm")]
FAR = ("non_manif_hole.ply", "m")  # 32 mm across, 1.6 m from the origin
# Triangles of both halves Manifold (WASM, 4 GB) intersects in one process: the pig's pair, 6.5 M,
# took 43 s; the mug's, 14.3 M, did not finish in 15 minutes.
MANIFOLD_PAIR_TRIANGLES = 8000000


def pin_points(rep, pts, h):
    """Which of the points (h: their heights over the split plane) lie in the base's registration
    pins: within a pin's height over the plane and its circumradius (a 32-gon prism) of its axis.
    The pins stand in the summit's sockets, the pins' tolerance from them, not the clearance."""
    pins = rep.get("pins") or {}
    inpin = np.zeros(len(pts), bool)
    if not pins.get("count"):
        return inpin
    n = np.asarray(rep["split"]["normal"], float)
    n = n / np.linalg.norm(n)
    r = pins["pin_apothem_mm"] / np.cos(np.pi / pins.get("sides", 32)) + 1e-4
    for q in pins["places"]:
        d = pts - np.asarray(q, float)
        radial = np.linalg.norm(d - np.outer(d @ n, n), axis=1)
        inpin |= (radial <= r) & (h <= pins["pin_height_mm"] + 1e-4)
    return inpin


def check_sides(name, rep, files):
    """The halves lie on their sides of the split plane: every vertex of the base at or below it,
    of the summit at or above (read from the STLs, so the halves cannot overlap), but for a half's
    across struts (issue 21.4), which reach past it as far as the report says, and the base's
    registration pins: those vertices lie outside the other half (the ray caster proved on points
    just inside it) and at least the clearance from it (Open3D; the pins' tolerance for the pins).
    True when every check passed, False when one failed, None when none failed but a control did
    not hold (the verdict void)."""
    sp = rep["split"]
    n = np.asarray(sp["normal"], float)
    n = n / np.linalg.norm(n)
    halves = [oracle.read_stl(f) for f in files]
    # heights past the plane, towards the other half
    hs = [(halves[k][0] - np.asarray(sp["point"], float)) @ n * (1 if k == 0 else -1) for k in (0, 1)]
    pins = [pin_points(rep, halves[0][0], hs[0]), np.zeros(len(hs[1]), bool)]
    across = [(part.get("across") or {}).get("past_plane_mm", 0) for part in rep["parts"][:2]]
    reach = [float(h[~p].max()) if (~p).any() else 0.0 for h, p in zip(hs, pins)]
    ok = check(reach[0] <= across[0] + 1e-4 and reach[1] <= across[1] + 1e-4,
               "%s: the halves lie on their sides of the split plane but for their across struts and the base's "
               "pins (base up to %.2g mm past it, summit %.2g mm; across struts %s mm, %s mm; %d pin vertices)"
               % (name, reach[0], reach[1], across[0], across[1], pins[0].sum()))
    void = False
    for k in (0, 1):
        h, pin = hs[k] > 1e-4, pins[k]
        if not h.any():
            continue
        past, pin = halves[k][0][h], pin[h]
        ov, of = halves[1 - k]
        ctl = oracle.inward_points(ov, of, 0.05)[:2000]
        # inside: the winding number both ways along z not 0 (a ray through a vertex or edge
        # exactly can miscount one way; see test_octet's check_inside)
        rays = oracle.AxisRays(ov, of, 2)
        q = np.vstack([past, ctl])
        inn = (rays.crossings(q, +1, signed=True) != 0) & (rays.crossings(q, -1, signed=True) != 0)
        other, this = rep["parts"][1 - k]["name"], rep["parts"][k]["name"]
        if check(inn[len(past):].mean() > 0.99, "%s: oracle control: %.1f%% of points just inside the %s "
                 "are found inside it" % (name, 100 * inn[len(past):].mean(), other)):
            ok &= check(not inn[:len(past)].any(), "%s: the %s's %d vertices past the plane (across struts, pins) lie "
                        "outside the %s" % (name, this, len(past), other))
        else:
            void = True
        if o3d is None:
            void = True
            continue
        scene = o3d.t.geometry.RaycastingScene()
        scene.add_triangles(o3d.core.Tensor(ov.astype(np.float32)), o3d.core.Tensor(of.astype(np.uint32)))
        dist = scene.compute_distance(o3d.core.Tensor(past.astype(np.float32))).numpy()
        if (~pin).any():
            ok &= check(dist[~pin].min() >= rep["parameters"]["clearance"],
                        "%s: Open3D: the %s's %d across vertices lie %.2f mm from the %s at least (the clearance %.1f)"
                        % (name, this, (~pin).sum(), dist[~pin].min(), other, rep["parameters"]["clearance"]))
        if pin.any():
            tol = rep["pins"]["tolerance_mm"]
            ok &= check(dist[pin].min() >= tol - 1e-3, "%s: Open3D: the pins' %d vertices lie %.3f mm from the %s "
                        "at least (the pins' tolerance %.2f)" % (name, pin.sum(), dist[pin].min(), other, tol))
    return ok if not ok or not void else None


def float32_closed(path):
    """(degenerate facets, closed and oriented) of a binary STL welded on its float32 corners: a
    facet with two corners on one float32 point is degenerate; closed and oriented when, without
    those, every directed edge is used once and its reverse once."""
    import numpy as np
    with open(path, "rb") as f:
        data = f.read()
    n = struct.unpack_from("<I", data, 80)[0]
    rec = np.frombuffer(data, dtype=np.dtype([("n", "<f4", 3), ("v", "<f4", (3, 3)), ("a", "<u2")]), count=n, offset=84)
    corners = np.ascontiguousarray(rec["v"].reshape(-1, 3)) + np.float32(0)  # -0 welded to +0
    _, ids = np.unique(corners.view(np.dtype((np.void, 12))).ravel(), return_inverse=True)
    t = ids.reshape(-1, 3).astype(np.int64)
    deg = (t[:, 0] == t[:, 1]) | (t[:, 1] == t[:, 2]) | (t[:, 0] == t[:, 2])
    t = t[~deg]
    m = int(ids.max()) + 1 if len(ids) else 1
    e = np.concatenate([t[:, [0, 1]], t[:, [1, 2]], t[:, [2, 0]]])
    fwd, back = e[:, 0] * m + e[:, 1], e[:, 1] * m + e[:, 0]
    u, c = np.unique(fwd, return_counts=True)
    return int(deg.sum()), bool(len(t) and (c == 1).all() and np.isin(back, u).all())


def frame(d, name, units):
    out = os.path.join(d, name.split(".")[0])
    rc, so, se = run(["scripts/octet_truss.gml", os.path.join(SHARED, name), "-o", out, "-D", "units=" + units,
                      "-D", "cell=4", "-D", "radius=0.75"], cwd=ROOT, timeout=1500)
    if not check(rc == 0, "%s at 4 mm cells, 0.75 mm struts: framed (exit 0)" % name, (se or so)[-2000:]):
        return None
    rep = json.load(open(os.path.join(out, name.split(".")[0] + "_report.json")))
    return out, rep


def main():
    why_skip = next((skip_reason(n) for n, _ in SCANS + [FAR] if skip_reason(n)), None)
    if why_skip:
        print("skip: " + why_skip)
        sys.exit(77)
    with tempfile.TemporaryDirectory() as d:
        # The refusal first (cheap): a strut thinner than min_radius.
        rc, so, se = run(["scripts/octet_truss.gml", os.path.join(SHARED, "pig.stl"), "-o", os.path.join(d, "thin"),
                          "-D", "cell=4", "-D", "radius=0.1"], cwd=ROOT, timeout=600)
        lines = [ln for ln in se.strip().splitlines() if ln.strip()]
        check(rc == 2 and len(lines) == 1 and "min_radius" in lines[0],
              "radius 0.1 mm is refused in one line naming min_radius (exit 2)", "%d: %s" % (rc, se.strip()))
        prusa = oracle.prove_prusa(check, run)
        why = oracle.manifold_missing()
        mani = why is None and oracle.prove_manifold(check)
        if why:
            print("note: no Manifold oracle: %s" % why)
        # A small scan lying 1.6 m from the origin (metres): float32 steps there are 1.2e-4 mm,
        # and union vertices kept closer than that to each other collapsed in the STL into
        # degenerate facets (46 in the base). Control: a box with one facet's corner moved by
        # 1e-5 mm onto another at that distance, and an open box, are flagged.
        ctl = os.path.join(d, "ctl")
        os.makedirs(ctl)
        bv, bf = oracle.box((0, 0, 1640), (10, 10, 1650))
        good, opened, squashed = (os.path.join(ctl, x + ".stl") for x in ("good", "open", "squashed"))
        oracle.write_stl(good, bv, bf)
        oracle.write_stl(opened, bv, bf[:-1])
        oracle.write_stl(squashed, list(bv) + [(bv[0][0], bv[0][1], bv[0][2] + 1e-5)], list(bf) + [[0, len(bv), 1]])
        check(float32_closed(good) == (0, True) and not float32_closed(opened)[1] and float32_closed(squashed)[0] == 1,
              "control: the float32 weld finds a box 1.64 m out closed, an open one not, a facet 1e-5 mm wide degenerate",
              str((float32_closed(good), float32_closed(opened), float32_closed(squashed))))
        r = frame(d, FAR[0], FAR[1])
        if r:
            for part in r[1]["parts"][:2]:
                stl = part["file"] if os.path.isabs(part["file"]) else os.path.join(ROOT, part["file"])
                deg, closed = float32_closed(stl)
                check(deg == 0 and closed, "%s %s (4 mm cells, 1.6 m from the origin): no facet degenerate in float32, "
                      "closed and oriented (%d degenerate of %d)" % (FAR[0], part["name"], deg, part["triangles"]))
        for name, units in SCANS:
            r = frame(d, name, units)
            if not r:
                continue
            out, rep = r
            files = []
            for part in rep["parts"][:2]:
                stl = part["file"]
                stl = stl if os.path.isabs(stl) else os.path.join(ROOT, stl)
                files.append(stl)
                sol = part["solid"]
                check(sol["clearance_guaranteed"], "%s %s: clearance certified (lower bound %s mm)"
                      % (name, part["name"], sol["clearance_lower_bound_mm"]))
                check(sol.get("detached_struts", 0) == 0 and sol.get("fallback_nodes", 0) == 0,
                      "%s %s: no detached struts, no fallback nodes (%s, %s; %s unions)"
                      % (name, part["name"], sol.get("detached_struts"), sol.get("fallback_nodes"), sol.get("union_clusters")))
                if prusa:
                    objs = oracle.prusa_objects(stl)
                    check(len(objs) == 1 and objs[0].get("manifold") == "yes" and objs[0].get("number_of_parts") == "1",
                          "%s %s: PrusaSlicer reads one manifold part" % (name, part["name"]), json.dumps(objs)[:800])
            if len(files) == 2:
                check_sides(name, rep, files)
            if mani and len(files) == 2:
                # One Manifold process a half: both halves of 4 mm cells in one ran past WASM's 4 GB.
                ans = [oracle.manifold([{"volume": f}])[0] for f in files]
                for a, part in zip(ans, rep["parts"][:2]):
                    check(a["status"] == "NoError" and abs(a["volume"] - part["volume_mm3"]) <= 1e-3 * part["volume_mm3"],
                          "%s %s: Manifold finds a valid manifold of the report's volume (%s, %.1f vs %.1f mm3)"
                          % (name, part["name"], a["status"], a["volume"] or 0, part["volume_mm3"]))
                tris = sum(a.get("triangles") or 0 for a in ans)
                if tris <= MANIFOLD_PAIR_TRIANGLES:
                    x = oracle.manifold([{"intersect": files}])[0]
                    check(x["status"] == "NoError" and abs(x["volume"] or 0) < 1e-3,
                          "%s: the halves do not overlap (Manifold intersection %s mm3)" % (name, x["volume"]))
                else:
                    print("note: %s: %d triangles, past %d for one Manifold pair: its intersection is left to the "
                          "split-plane check" % (name, tris, MANIFOLD_PAIR_TRIANGLES))
    finish()


if __name__ == "__main__":
    main()
