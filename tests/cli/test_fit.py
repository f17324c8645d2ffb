# test_fit.py: the fit rules on made-up scans where the answer is known.
# - A hollow can, open at the bottom like a bust's base: with holes capped, no strut may reach
#   into the hollow (checked by a winding number against the can closed in Python, and by
#   Open3D's distance to it).
# - A single open sheet (a range scan): the job still runs, and warns that the cap decides what
#   is inside.
# - A closed box: no warning.
# - A mushroom (a wide cap on a thin stem) split below the cap: the summit's struts under the
#   cap's overhang would stop it lifting off, so demoulding removes them; both halves removable
#   (checked by axis-aligned rays both ways; pulled the wrong way, each half must be blocked).
# Every frame's halves are valid manifolds by Manifold, and their overlap is recorded for
# cli/test_overlap/fit. Each oracle (tests/cli/oracle.py) proves itself on its control first.
import json
import math
import os
import tempfile

import numpy as np

import oracle
from common import ROOT, run, check, finish, forget_overlap, record_overlap

try:
    import open3d as o3d
except Exception:  # fails the distance oracle's check below
    o3d = None
RAYS = oracle.prove_rays(check)
DISTANCE = check(o3d is not None, "oracle: python3-open3d is importable") and oracle.prove_distance(check, o3d)
why = oracle.manifold_missing()
MANIFOLD = check(why is None, "oracle: Manifold is installed (tests/run_all.sh runs npm ci)", why or "") \
    and oracle.prove_manifold(check)


def write_obj(path, verts, faces):
    with open(path, "w") as f:
        for v in verts:
            f.write("v %.6f %.6f %.6f\n" % tuple(v))
        for t in faces:
            f.write("f %d %d %d\n" % (t[0] + 1, t[1] + 1, t[2] + 1))


def lathe(profile, n=48):
    """Surface of revolution about z of the (r, z) profile; r = 0 ends become poles."""
    verts, faces, rings = [], [], []
    for r, z in profile:
        if r == 0:
            rings.append([len(verts)])
            verts.append((0, 0, z))
        else:
            rings.append(list(range(len(verts), len(verts) + n)))
            verts += [(r * math.cos(2 * math.pi * k / n), r * math.sin(2 * math.pi * k / n), z) for k in range(n)]
    for a, b in zip(rings, rings[1:]):
        for k in range(n):
            if len(a) == 1:
                faces.append((a[0], b[k], b[(k + 1) % n]))
            elif len(b) == 1:
                faces.append((a[k], b[0], a[(k + 1) % n]))
            else:
                faces.append((a[k], b[k], b[(k + 1) % n]))
                faces.append((a[k], b[(k + 1) % n], a[(k + 1) % n]))
    return verts, faces


def frame(path, out, extra=()):
    stem = os.path.splitext(os.path.basename(path))[0]
    forget_overlap("test_fit", stem)
    rc, so, se = run(["scripts/octet_truss.gml", path, "-o", out, "-D", "cell=8"] + list(extra), cwd=ROOT, timeout=300)
    rep = None
    rp = os.path.join(out, stem + "_report.json")
    if rc == 0 and os.path.exists(rp):
        rep = json.load(open(rp))
    halves = [os.path.join(out, stem + s) for s in ("_base.stl", "_summit.stl")]
    if rep and MANIFOLD:
        ans = oracle.manifold([{"volume": halves[0]}, {"volume": halves[1]}, {"intersect": halves}])
        check(all(a["status"] == "NoError" and abs(a["volume"] - p["volume_mm3"]) <= 1e-3 * p["volume_mm3"]
                  for a, p in zip(ans, rep["parts"])) and ans[2]["status"] == "NoError",
              "%s: Manifold finds both halves valid manifolds of the report's volumes" % stem, json.dumps(ans))
        if ans[2]["status"] == "NoError":
            record_overlap("test_fit", stem, ans[2]["volume"], [a["volume"] for a in ans[:2]])
    return rc, so, se, rep, halves


def pulls(name, art_v, art_f, halves, parts):
    """Each half against the artefact with axis-aligned rays: pulled along the report's direction
    nothing is crossed (artefact vertices into the half, the half's vertices into the artefact);
    pulled the opposite way, the half is blocked (the control on these very meshes)."""
    for h, p in zip(halves, parts):
        pv, pf = oracle.read_stl(h)
        move = np.asarray(p["artefact_moves"], float)
        fwd = int(oracle.blocked(pv, pf, art_v, move).sum()) + int(oracle.blocked(art_v, art_f, pv, -move).sum())
        wrong = int(oracle.blocked(pv, pf, art_v, -move).sum())
        if check(wrong > 0, "%s: oracle control: pulled the wrong way the %s is blocked (%d artefact vertices)" % (name, p["name"], wrong)):
            check(fwd == 0, "%s: rays: the artefact lifts out of the %s along %s (%d vertices blocked)"
                  % (name, p["name"], p["artefact_moves"], fwd))


with tempfile.TemporaryDirectory() as out:
    # --- the hollow can: a closed top at z = 40, a wall of radius 20, open at z = 0
    can = os.path.join(out, "can.obj")
    v, f = lathe([(20, 0), (20, 40), (0, 40)])
    write_obj(can, v, f)
    rc, so, se, rep, halves = frame(can, out)
    check(rc == 0 and rep is not None, "open can: the job runs", so + se)
    if rep:
        check(rep["solid"]["hole_loops"] == 1 and not rep["solid"]["ambiguous"] and "warning: the scan is open" not in se,
              "open can: its open base is one capped loop, not ambiguous (no warning)", str(rep["solid"]) + se)
        check(all(p["removable"] for p in rep["parts"]), "open can: both halves removable")
        capped = os.path.join(out, "can_capped.ply")
        run(["-I", out, "-o", out, "-e", '"%s" loadmesh closeholes pop "%s" savemesh' % (can, capped)])
        check(o3d is not None and oracle.closed(np.asarray(o3d.io.read_triangle_mesh(capped).triangles)),
              "open can: gmlrun's capped can is closed")
        # The hollow, closed here rather than by the code under test: the can with a bottom.
        sv, sf = lathe([(0, 0), (20, 0), (20, 40), (0, 40)])
        sv, sf = np.array(sv, float), np.array(sf)
        ctl = oracle.inside(sv, sf, [(0.3, 0.2, 20), (15, 3, 1), (0.3, 0.2, 41), (21, 0, 20)])
        inside_ok = check(list(ctl) == [True, True, False, False], "open can: oracle control: points in and out of the can", str(ctl))
        scene = None
        if DISTANCE:
            mesh = o3d.geometry.TriangleMesh(o3d.utility.Vector3dVector(sv), o3d.utility.Vector3iVector(sf))
            scene = o3d.t.geometry.RaycastingScene()
            scene.add_triangles(o3d.t.geometry.TriangleMesh.from_legacy(mesh))
        for h in halves:
            pv, pf = oracle.read_stl(h)
            part = o3d.geometry.TriangleMesh(o3d.utility.Vector3dVector(pv), o3d.utility.Vector3iVector(pf)) if o3d else None
            pts = np.concatenate([pv, np.asarray(part.sample_points_uniformly(50000).points)]) if part else pv
            if RAYS and inside_ok:
                n_in = int(oracle.inside(sv, sf, pts).sum())
                check(n_in == 0, "open can: no point of %s is in the hollow (%d of %d are)" % (os.path.basename(h), n_in, len(pts)))
            if scene is not None:
                near = float(scene.compute_distance(o3d.core.Tensor(pts.astype(np.float32))).numpy().min())
                check(near >= 0.95, "open can: %s keeps %.3f mm from the capped can" % (os.path.basename(h), near))

    # --- a single open sheet: a shallow dome patch, like one range scan
    sheet = os.path.join(out, "sheet.obj")
    n = 24
    verts = [(x * 2.0, y * 2.0, 6 - 0.01 * ((x - n / 2) ** 2 + (y - n / 2) ** 2)) for y in range(n + 1) for x in range(n + 1)]
    faces = []
    for y in range(n):
        for x in range(n):
            a = y * (n + 1) + x
            faces += [(a, a + 1, a + n + 2), (a, a + n + 2, a + n + 1)]
    write_obj(sheet, verts, faces)
    rc, so, se, rep, halves = frame(sheet, out)
    check(rc == 0 and rep is not None, "range scan: the job runs", so + se)
    check("warning: the scan is open" in se and rep and rep["solid"]["ambiguous"], "range scan: it warns that the cap decides what is inside", se)

    # --- a closed box: no warning
    box = os.path.join(out, "box.obj")
    bv = [(x, y, z) for z in (0, 20) for y in (0, 20) for x in (0, 20)]
    bf = [(0, 2, 3), (0, 3, 1), (4, 5, 7), (4, 7, 6), (0, 1, 5), (0, 5, 4), (2, 6, 7), (2, 7, 3), (0, 4, 6), (0, 6, 2), (1, 3, 7), (1, 7, 5)]
    write_obj(box, bv, bf)
    rc, so, se, rep, halves = frame(box, out)
    check(rc == 0 and rep and rep["solid"]["hole_loops"] == 0 and "warning" not in se, "closed box: no holes, no warning", se)

    # --- a mushroom split below its cap: the overhang is an undercut for the summit
    mush = os.path.join(out, "mushroom.obj")
    v, f = lathe([(0, 0), (4, 0), (4, 20), (18, 20), (18, 28), (0, 28)])
    write_obj(mush, v, f)
    rc, so, se, rep, halves = frame(mush, out, ["-D", "split_at=0.4"])
    check(rc == 0 and rep is not None, "mushroom: the job runs", so + se)
    if rep:
        s = [p for p in rep["parts"] if p["name"] == "summit"][0]
        check(s["demould"]["struts_trimmed"] > 0 and s["demould"]["length_removed_mm"] > 100,
              "mushroom: demoulding trims the summit's struts under the overhang", str(s["demould"]))
        check(all(p["removable"] and p["blocked_vertices"] == 0 for p in rep["parts"]), "mushroom: both halves removable")
        if RAYS:
            pulls("mushroom", np.array(v, float), np.array(f), halves, rep["parts"])
    # --- struts fat for their cell (6 mm cells, 0.75 mm struts): solidify once merged these nodes
    # into a blob and refused the run; now the clusters are joined by unions: it frames, each half
    # (Manifold, in frame) a valid manifold, clearance certified, no fallback node or detached strut
    fat = os.path.join(out, "mushroom_fat.obj")
    write_obj(fat, v, f)
    rc, so, se, rep, halves = frame(fat, out, ["-D", "cell=6", "-D", "split_at=0.4"])
    check(rc == 0 and rep is not None and "too thick" not in se, "fat struts in small cells: the job runs", "rc %d\n%s" % (rc, se))
    if rep:
        sols = [p["solid"] for p in rep["parts"][:2]]
        check(all(s["clearance_guaranteed"] and s.get("fallback_nodes", 0) == 0 and s.get("detached_struts", 0) == 0
                  for s in sols), "fat struts in small cells: clearance certified, no fallback node, no detached strut",
              json.dumps(sols)[:800])
finish()
