# test_octet.py: the main job end to end. scripts/octet_truss.gml frames the built-in amphora
# and, when ../shared/artefacts is present, every scan there. Each run must write both halves,
# the GLB scene and the report; every STL must load in PrusaSlicer; and the clearance between
# strut surfaces and the artefact is measured independently with Open3D.
import json
import os
import shutil
import subprocess
import sys
import tempfile

from common import ROOT, run, check, finish

# Units that make each shared scan a plausible size (the files store none).
SHARED_UNITS = {
    "nefertiti_lowres.obj": "mm", "demosthenes_lowres.obj": "m", "laurana50k.ply": "mm",
    "greek_helmet.obj": "in", "mug.obj": "cm", "teapot.obj": "in", "stanford_bunny.obj": "m",
    "pig.stl": "mm", "many_small_holes.ply": "m", "non_manif_hole.ply": "m", "bad-stl-wing.stl": "mm",
}
FACTOR = {"mm": 1.0, "cm": 10.0, "m": 1000.0, "in": 25.4}
CLEARANCE = 1.0

try:
    import numpy as np
    import open3d as o3d
except Exception:  # Debian's python3-open3d is for /usr/bin/python3
    o3d = None


def prusa_info(path):
    if not shutil.which("prusa-slicer"):
        return None
    p = subprocess.run(["prusa-slicer", "--info", path], capture_output=True, text=True, timeout=300)
    return p.stdout


def load_artefact(artefact_path, factor, out):
    art = o3d.io.read_triangle_mesh(artefact_path)
    if len(art.triangles) == 0:
        # Open3D cannot read this file (e.g. an OBJ with polygons): let gmlrun convert it to STL.
        conv = os.path.join(out, "artefact_for_open3d.stl")
        run(["-e", '"%s" loadmesh "%s" savemesh' % (artefact_path, conv),
             "-I", os.path.dirname(os.path.abspath(artefact_path)), "-o", out])
        art = o3d.io.read_triangle_mesh(conv)
    art.scale(factor, center=(0, 0, 0))
    return art


def clearance(stl, art, pull):
    """Distance from the part to the artefact (vertices, face centres and 200k uniform samples),
    points of the part inside a watertight artefact, and the artefact's vertices whose ray along
    the pull direction (the artefact's motion relative to the part) hits the part."""
    part = o3d.io.read_triangle_mesh(stl)
    scene = o3d.t.geometry.RaycastingScene()
    scene.add_triangles(o3d.t.geometry.TriangleMesh.from_legacy(art))
    v = np.asarray(part.vertices)
    f = np.asarray(part.triangles)
    dense = np.asarray(part.sample_points_uniformly(number_of_points=200000).points)
    pts = o3d.core.Tensor(np.concatenate([v, v[f].mean(axis=1), dense]).astype(np.float32))
    d = scene.compute_distance(pts).numpy()
    inside = None
    if art.is_watertight():  # only then is inside well defined for Open3D
        inside = int(scene.compute_occupancy(pts).numpy().sum())
    pscene = o3d.t.geometry.RaycastingScene()
    pscene.add_triangles(o3d.t.geometry.TriangleMesh.from_legacy(part))
    av = np.asarray(art.vertices)
    rays = np.concatenate([av, np.tile(np.asarray(pull, dtype=float), (len(av), 1))], axis=1).astype(np.float32)
    hit = pscene.cast_rays(o3d.core.Tensor(rays))["t_hit"].numpy()
    blocked = int(np.isfinite(hit).sum())
    return float(d.min()), inside, blocked


def job(name, artefact, units, extra):
    with tempfile.TemporaryDirectory() as out:
        args = ["scripts/octet_truss.gml"] + ([artefact] if artefact else []) + ["-o", out, "-D", "units=" + units,
                                                                                  "-D", "clearance=%g" % CLEARANCE] + extra
        rc, stdout, stderr = run(args, cwd=ROOT, timeout=600)
        stem = os.path.splitext(os.path.basename(artefact))[0] if artefact else "amphora"
        files = [os.path.join(out, stem + s) for s in ("_base.stl", "_summit.stl", "_frame.glb", "_report.json")]
        ok = rc == 0 and all(os.path.exists(f) for f in files)
        check(ok, "%s: the job runs and writes both halves, the scene and the report" % name, stdout + stderr)
        if not ok:
            return
        rep = json.load(open(files[3]))
        check(all(k in rep for k in ("artefact", "parameters", "parts", "struts", "min_clearance_mm", "seconds", "split")),
              "%s: the report has the required keys" % name, str(rep.keys()))
        parts = rep["parts"]
        check([p["name"] for p in parts] == ["base", "summit"] and all(p["struts"] > 0 and p["triangles"] > 0 for p in parts),
              "%s: both halves are non-empty" % name, str(parts))
        check(all(0 < p["fill_fraction"] < 1 and p["volume_mm3"] > 0 and abs(p["mass_g"] - p["volume_mm3"] * 1.3e-3) < 1e-6 * p["mass_g"] + 1e-9
                  for p in parts), "%s: volume, fill and mass are consistent" % name, str(parts))
        for f, part in zip(files[:2], parts):
            info = prusa_info(f)
            if info is None:
                continue
            check("size_x" in info and "volume" in info, "%s: PrusaSlicer loads %s" % (name, os.path.basename(f)), info)
            if "-D" in extra and "joints=prism" in extra:
                continue
            fields = dict(l.split("=", 1) for l in info.splitlines() if "=" in l)
            fields = {k.strip(): v.strip() for k, v in fields.items()}
            check(fields.get("manifold") == "yes" and fields.get("number_of_parts") == "1",
                  "%s: PrusaSlicer finds %s manifold and one part" % (name, os.path.basename(f)), info)
            vol = float(fields.get("volume", "nan"))
            check(abs(vol - part["volume_mm3"]) <= 0.005 * part["volume_mm3"],
                  "%s: PrusaSlicer's volume %.1f agrees with the report's %.1f within 0.5%%" % (name, vol, part["volume_mm3"]))
        check(rep["min_clearance_mm"] >= CLEARANCE - 0.05, "%s: reported clearance %.3f >= %.2f" % (name, rep["min_clearance_mm"], CLEARANCE - 0.05))
        if "joints=prism" not in extra:
            check(rep["clearance_guaranteed"] is True and all(p["solid"]["clearance_guaranteed"] for p in parts),
                  "%s: the clearance is certified on both written solids (the report's guarantee)" % name,
                  str([p["solid"].get("nodes_cut_for_clearance") for p in parts]))
        n = rep["split"]["normal"]
        check(all(p["removable"] is True and p["blocked_vertices"] == 0 for p in parts)
              and parts[0]["artefact_moves"] == n and parts[1]["artefact_moves"] == [-x for x in n],
              "%s: the report finds both halves removable (base: artefact along +n, summit: along -n)" % name,
              str([(p["name"], p["removable"], p["blocked_vertices"], p["artefact_moves"]) for p in parts]))
        sup = rep["support"]
        check(sup["support_mm"] > 0 and sup["support_mm"] >= sup["reference_plane_mm"],
              "%s: support %.0f mm at the plane used >= %.0f mm at the reference plane" % (name, sup["support_mm"], sup["reference_plane_mm"]))
        RESULTS.append((name, rep, []))
        if o3d is not None:
            src = artefact
            if not src:  # the built-in amphora, written by its own script
                run(["scripts/examples/amphora.gml", "-o", out], cwd=ROOT)
                src = os.path.join(out, "amphora.stl")
            art = load_artefact(src, FACTOR[units], out)
            for f, part in zip(files[:2], parts):
                c, inside, blocked = clearance(f, art, part["artefact_moves"])
                RESULTS[-1][2].append((c, blocked))
                check(c >= CLEARANCE - 0.05, "%s: Open3D measures %.3f mm from %s to the artefact" % (name, c, os.path.basename(f)))
                check(blocked == 0, "%s: Open3D: no artefact vertex moving along %s hits %s (%d do)" % (name, part["artefact_moves"], os.path.basename(f), blocked))
                if inside is not None:
                    check(inside == 0, "%s: no point of %s is inside the artefact (%d are)" % (name, os.path.basename(f), inside))
        else:
            print("skip independent clearance: python3-open3d is not importable by %s" % sys.executable)


AUTO_SPLIT = ("greek_helmet.obj", "bad-stl-wing.stl", "nefertiti_lowres.obj")
RESULTS = []
job("amphora", None, "mm", [])
job("amphora-prisms", None, "mm", ["-D", "joints=prism"])
shared = os.path.join(os.path.dirname(ROOT), "shared", "artefacts")
if os.environ.get("GMLRUN_SKIP_SCANS"):
    print("skip the shared scans: GMLRUN_SKIP_SCANS is set (the sanitizer pass runs the amphora only)")
elif os.path.isdir(shared):
    for fname, units in sorted(SHARED_UNITS.items()):
        path = os.path.join(shared, fname)
        if os.path.exists(path):
            # Large scans get 8 cells along their longest side; the others the default 10 mm cell.
            big = fname in ("nefertiti_lowres.obj", "demosthenes_lowres.obj", "laurana50k.ply")
            # Three scans run with an automatic parting height, which must support at least as
            # much as the mid-plane (the report gives both): an open scan, an unwelded one and
            # one with undercuts. Auto builds up to 5 planes in full, so the others keep the
            # mid-plane and CI stays well under 20 minutes.
            auto = fname in AUTO_SPLIT
            job(fname, path, units, (["-D", "cells=8"] if big else []) + (["-D", "split_at=auto"] if auto else []))
else:
    print("skip the shared scans: %s is absent" % shared)
# The fit table (for the closing notes): clearance measured, removable, support, demould trims.
print("| mesh | reported clearance | Open3D clearance base/summit | removable (report; Open3D blocked) | split | support mid / used mm | struts trimmed by demould base/summit |")
for name, rep, o3 in RESULTS:
    ps = rep["parts"]
    print("| %s | %.3f | %s | %s; %s | %s %.2f | %.0f / %.0f | %d / %d |" % (
        name, rep["min_clearance_mm"], "/".join("%.3f" % c for c, _ in o3) or "-",
        "/".join("yes" if p["removable"] else "NO" for p in ps), "/".join(str(b) for _, b in o3) or "-",
        rep["split"]["axis"], rep["split"]["at"], rep["support"]["reference_plane_mm"], rep["support"]["support_mm"],
        ps[0]["demould"]["struts_trimmed"], ps[1]["demould"]["struts_trimmed"]))
finish()
