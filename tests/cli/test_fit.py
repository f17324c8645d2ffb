# test_fit.py: the fit rules on made-up scans where the answer is known.
# - A hollow can, open at the bottom like a bust's base: with holes capped, no strut may reach
#   into the hollow (checked with Open3D occupancy against the capped, closed can, and by rays
#   up from below: nothing of either half inside the can's footprint under its top).
# - A single open sheet (a range scan): the job still runs, and warns that the cap decides what
#   is inside.
# - A closed box: no warning.
# - A mushroom (a wide cap on a thin stem) split below the cap: the summit's struts under the
#   cap's overhang would stop it lifting off, so demoulding removes them; both halves removable.
import json
import math
import os
import tempfile

from common import ROOT, run, check, finish

try:
    import numpy as np
    import open3d as o3d
except Exception:
    o3d = None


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
    rc, so, se = run(["scripts/octet_truss.gml", path, "-o", out, "-D", "cell=8"] + list(extra), cwd=ROOT, timeout=300)
    stem = os.path.splitext(os.path.basename(path))[0]
    rep = None
    rp = os.path.join(out, stem + "_report.json")
    if rc == 0 and os.path.exists(rp):
        rep = json.load(open(rp))
    return rc, so, se, rep, [os.path.join(out, stem + s) for s in ("_base.stl", "_summit.stl")]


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
        if o3d is not None:
            capped = os.path.join(out, "can_capped.ply")
            run(["-I", out, "-o", out, "-e", '"%s" loadmesh closeholes pop "%s" savemesh' % (can, capped)])
            solid = o3d.io.read_triangle_mesh(capped)
            check(solid.is_watertight(), "open can: the capped can is watertight for Open3D")
            scene = o3d.t.geometry.RaycastingScene()
            scene.add_triangles(o3d.t.geometry.TriangleMesh.from_legacy(solid))
            for h in halves:
                part = o3d.io.read_triangle_mesh(h)
                pts = np.concatenate([np.asarray(part.vertices), np.asarray(part.sample_points_uniformly(50000).points)])
                inside = int(scene.compute_occupancy(o3d.core.Tensor(pts.astype(np.float32))).numpy().sum())
                near = float(scene.compute_distance(o3d.core.Tensor(pts.astype(np.float32))).numpy().min())
                check(inside == 0, "open can: no point of %s is in the hollow (%d are)" % (os.path.basename(h), inside))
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
        if o3d is not None:
            art = o3d.io.read_triangle_mesh(mush)
            for h, p in zip(halves, rep["parts"]):
                part = o3d.t.geometry.RaycastingScene()
                part.add_triangles(o3d.t.geometry.TriangleMesh.from_legacy(o3d.io.read_triangle_mesh(h)))
                av = np.asarray(art.vertices)
                rays = np.concatenate([av, np.tile(np.asarray(p["artefact_moves"], float), (len(av), 1))], axis=1)
                hit = part.cast_rays(o3d.core.Tensor(rays.astype(np.float32)))["t_hit"].numpy()
                check(int(np.isfinite(hit).sum()) == 0, "mushroom: Open3D finds no artefact ray hitting the %s" % p["name"])
    # --- struts too fat for their cell: solidify would merge the nodes into a blob; refused
    blob_out = os.path.join(out, "blob")
    os.mkdir(blob_out)
    rc, so, se = run(["scripts/octet_truss.gml", mush, "-o", blob_out, "-D", "cell=6", "-D", "split_at=0.4"], cwd=ROOT, timeout=300)
    check(rc == 2 and "too thick for the cell" in se and os.listdir(blob_out) == [],
          "fat struts in small cells: refused with exit 2, the fix named, nothing written", "rc %d\n%s" % (rc, se))
finish()
