# test_octet.py: the main job end to end. scripts/octet_truss.gml frames the built-in amphora
# and, when ../shared/artefacts is present, every scan there. Each run must write both halves,
# the GLB scene and the report; every STL must load in PrusaSlicer; and outside oracles
# (tests/cli/oracle.py, each proved on its control case first) measure the clearance (Open3D),
# that no point of a half is inside a closed artefact and that the artefact lifts out (a numpy
# ray caster), and the halves' validity, volume and overlap (Manifold).
# Usage: test_octet.py GMLRUN [JOB ...]   JOB: amphora, amphora-prisms or a scan's file name:
#                                         each job framed and every check run on it
#        test_octet.py GMLRUN --frame JOB DIR         frame the job into DIR (kept for the checks)
#        test_octet.py GMLRUN --check CHECK JOB DIR   one behaviour checked on the frame in DIR
#        test_octet.py GMLRUN --table JOB DIR         the fit table's row, then DIR removed
#        test_octet.py --list | --checks | --overlaps  the jobs, the checks, the jobs whose halves'
#                                                       overlap is measured (one a line)
# CMake registers, per job, the frame as a fixture, one case per check requiring it, and the
# table as its cleanup: each behaviour fails alone, and the frame is made once.
# Exit 77 (skip) when every job asked for is a shared scan that is absent or GMLRUN_SKIP_SCANS
# is set. The halves' overlap is measured here; with GMLRUN_OVERLAP_DEFERRED set (ctest) it is
# only recorded, and cli/test_overlap/JOB asserts it, so an overlap fails that case alone.
import json
import re
import os
import shutil
import subprocess
import sys
import tempfile

from common import (GMLRUN, ROOT, SHARED, SHARED_UNITS, check, failures, finish, forget_overlap, record_overlap, run,
                    skip_reason)

# Large scans get 8 cells along their longest side, the two largest frames at the default cell
# (2-5 M triangles, two of the suite's three slowest cases) 12; the others the default 10 mm cell.
BIG = ("nefertiti_lowres.obj", "demosthenes_lowres.obj", "laurana50k.ply")
MEDIUM = ("greek_helmet.obj", "stanford_bunny.obj")
# Three scans run with an automatic parting height, which must support at least as much as the
# mid-plane (the report gives both), or bring every place within a cell where it did not: an
# open scan, an unwelded one and one with undercuts. Auto builds up to 5 planes in full, so the
# others keep the mid-plane and CI stays under 20 minutes.
AUTO_SPLIT = ("greek_helmet.obj", "bad-stl-wing.stl", "nefertiti_lowres.obj")
PRISMS = ["amphora-prisms"]  # joints=prism: overlapping prisms, so no overlap measured
JOBS = ["amphora"] + PRISMS + sorted(SHARED_UNITS)
# The behaviours checked on each frame, one ctest case each (see CHECKS below).
CHECK_NAMES = ["report", "prusa", "sending", "clearance", "inside", "removal", "manifold"]
if len(sys.argv) > 1 and sys.argv[1] in ("--list", "--checks", "--overlaps"):
    print("\n".join({"--list": JOBS, "--checks": CHECK_NAMES,
                     "--overlaps": [j for j in JOBS if j not in PRISMS]}[sys.argv[1]]))
    sys.exit(0)


# A skipped job's frame and check cases end here, before numpy and Open3D are loaded (~1.5 s);
# so does the table of a frame that was never made.
if __name__ == "__main__" and sys.argv[2:3] in (["--frame"], ["--check"]):
    why = skip_reason(sys.argv[3 if sys.argv[2] == "--frame" else 4])
    if why:
        print("skip: " + why)
        sys.exit(77)
if __name__ == "__main__" and sys.argv[2:3] == ["--table"] and not os.path.isfile(os.path.join(sys.argv[4], "job.json")):
    shutil.rmtree(sys.argv[4], ignore_errors=True)
    sys.exit(0)

import numpy as np  # noqa: E402  (--list runs without them)

import oracle  # noqa: E402
from pngread import preview_classes, read_png  # noqa: E402

FACTOR = {"mm": 1.0, "cm": 10.0, "m": 1000.0, "in": 25.4}
CLEARANCE = 1.0
_O3D = []


def open3d():
    """python3-open3d, imported on first use (~1.5 s, which the checks that need none skip), or
    None when it cannot be imported."""
    if not _O3D:
        try:
            import open3d as o3d
        except Exception:  # Debian's python3-open3d is for /usr/bin/python3
            o3d = None
        _O3D.append(o3d)
    return _O3D[0]


def cached(path, make):
    """The arrays saved in path (.npz), made by make() and saved first when absent. The frame
    step makes them, so the checks that run side by side on one frame share one artefact and one
    sample of each half, as when one process ran them all."""
    if not os.path.isfile(path):
        part = "%s.%d.npz" % (path, os.getpid())
        np.savez(part, **make())
        os.replace(part, path)
    with np.load(path) as z:
        return {k: z[k] for k in z.files}


def prusa_info(path):
    p = subprocess.run(["prusa-slicer", "--info", path], capture_output=True, text=True, timeout=300)
    return p.stdout


def load_artefact(artefact_path, factor, out):
    """The artefact in millimetres, vertices and triangles (welded on exact coordinates), read by
    Open3D (gmlrun converts what Open3D cannot read, e.g. an OBJ with polygons, to STL first)."""
    o3d = open3d()
    art = o3d.io.read_triangle_mesh(artefact_path)
    if len(art.triangles) == 0:
        conv = os.path.join(out, "artefact_for_open3d.stl")
        run(["-e", '"%s" loadmesh "%s" savemesh' % (artefact_path, conv),
             "-I", os.path.dirname(os.path.abspath(artefact_path)), "-o", out])
        art = o3d.io.read_triangle_mesh(conv)
    art.remove_duplicated_vertices()
    art.remove_unreferenced_vertices()  # Laurana's PLY has vertices no triangle uses
    art.scale(factor, center=(0, 0, 0))
    return art


class Frame:
    """What one frame run left in its folder: the job's settings, the files and the report."""

    def __init__(self, job, out):
        self.name, self.artefact, self.units, self.extra = job["name"], job["artefact"], job["units"], job["extra"]
        self.test, self.out, self.stem = job["test"], out, job["stem"]
        self.files = [os.path.join(out, self.stem + s) for s in ("_base.stl", "_summit.stl", "_frame.glb", "_report.json")]
        self.rep = json.load(open(self.files[3]))
        self.parts = self.rep["parts"]
        self.prisms = "joints=prism" in self.extra


def frame(name, artefact, units, extra, out, script="scripts/octet_truss.gml", test="test_octet"):
    """Frames the job into out; the Frame, or None (a failed check) when the run wrote too little."""
    forget_overlap(test, name)
    args = [script] + ([artefact] if artefact else []) + ["-o", out, "-D", "units=" + units,
                                                          "-D", "clearance=%g" % CLEARANCE] + extra
    rc, stdout, stderr = run(args, cwd=ROOT, timeout=600)
    stem = os.path.splitext(os.path.basename(artefact))[0] if artefact else "amphora"
    files = [os.path.join(out, stem + s) for s in ("_base.stl", "_summit.stl", "_frame.glb", "_report.json")]
    ok = rc == 0 and all(os.path.exists(f) for f in files)
    check(ok, "%s: the job runs and writes both halves, the scene and the report" % name, stdout + stderr)
    if not ok:
        return None
    job = {"name": name, "artefact": artefact, "units": units, "extra": extra, "test": test, "stem": stem}
    with open(os.path.join(out, "job.json"), "w") as f:
        json.dump(job, f)
    return Frame(job, out)


def check_report(f, oracles, row):
    """The report: its keys, both halves non-empty with consistent volume, fill and mass, and the
    support at the plane used at least the reference plane's."""
    rep, parts, name = f.rep, f.parts, f.name
    check(all(k in rep for k in ("artefact", "parameters", "parts", "struts", "min_clearance_mm", "seconds", "split")),
          "%s: the report has the required keys" % name, str(rep.keys()))
    check([p["name"] for p in parts] == ["base", "summit"] and all(p["struts"] > 0 and p["triangles"] > 0 for p in parts),
          "%s: both halves are non-empty" % name, str(parts))
    check(all(0 < p["fill_fraction"] < 1 and p["volume_mm3"] > 0 and abs(p["mass_g"] - p["volume_mm3"] * 1.3e-3) < 1e-6 * p["mass_g"] + 1e-9
              for p in parts), "%s: volume, fill and mass are consistent" % name, str(parts))
    sup = rep["support"]
    # the plane used supports at least as much as the reference plane, unless the reference
    # plane's feelers leave places past a cell and the plane used brings every place within one
    cell, ref, used = rep["coverage"]["cell_mm"], sup["tried"][0].get("coverage_mm"), rep["coverage"]["after"]["both"]["max_mm"]
    covers = ref is not None and ref > cell and used <= cell
    check(sup["support_mm"] > 0 and (sup["support_mm"] >= sup["reference_plane_mm"] or covers),
          "%s: support %.0f mm at the plane used >= %.0f mm at the reference plane%s" % (name, sup["support_mm"], sup["reference_plane_mm"],
                                                                                    ", or it covers where that one did not (%.2f -> %.2f mm)" % (ref, used) if covers else ""))


def check_prusa(f, oracles, row):
    """PrusaSlicer loads each half; unless prisms, manifold, one part, the report's volume."""
    if oracles["prusa"] is not None:
        return
    for path, part in zip(f.files[:2], f.parts):
        info = prusa_info(path)
        check("size_x" in info and "volume" in info, "%s: PrusaSlicer loads %s" % (f.name, os.path.basename(path)), info)
        if f.prisms:  # overlapping prisms: neither one part nor manifold, by design
            continue
        fields = dict(l.split("=", 1) for l in info.splitlines() if "=" in l)
        fields = {k.strip(): v.strip() for k, v in fields.items()}
        check(fields.get("manifold") == "yes" and fields.get("number_of_parts") == "1",
              "%s: PrusaSlicer finds %s manifold and one part" % (f.name, os.path.basename(path)), info)
        vol = float(fields.get("volume", "nan"))
        check(abs(vol - part["volume_mm3"]) <= 0.005 * part["volume_mm3"],
              "%s: PrusaSlicer's volume %.1f agrees with the report's %.1f within 0.5%%" % (f.name, vol, part["volume_mm3"]))


def check_sending(f, oracles, row):
    """The outputs for looking and sending (issue 20), on every scan: the preview shows both halves
    and the artefact in their colours; the 3MF holds both halves, manifold, with the report's
    volumes (PrusaSlicer); the HTML report is one self-contained file that names the artefact."""
    name, stem = f.name, f.stem
    png, tmf, html = (os.path.join(f.out, stem + s) for s in ("_preview.png", "_frame.3mf", "_report.html"))
    if check(os.path.isfile(png), "%s: the preview picture is written" % name):
        o, b, i = preview_classes(read_png(png))
        check(o.mean() > 0.002 and b.mean() > 0.002 and i.mean() > 0.002,
              "%s: the preview shows the base, the summit and the artefact (orange %.3f, blue %.3f, ivory %.3f)"
              % (name, o.mean(), b.mean(), i.mean()))
    if check(os.path.isfile(tmf), "%s: the 3MF is written" % name) and oracles["prusa3mf"]:
        oracle.check_3mf(check, name, tmf, f.parts, manifold=not f.prisms)
    if check(os.path.isfile(html), "%s: the HTML report is written" % name):
        text = open(html, encoding="utf-8").read()
        check(stem in text and "<svg" in text and "data:image/png;base64," in text
              and not re.search(r"""(src|href)\s*=\s*["']?(https?:|//)""", text),
              "%s: the HTML report names the artefact, has its histogram and pictures, and loads nothing from outside" % name)


def oracle_artefact(f, oracles):
    """The artefact as the oracles see it (vertices, triangles); None when the ray caster or
    Open3D failed its control, or (a failed check) when it is not the one framed: an empty or
    mis-scaled mesh would make every distance infinite and every ray miss."""
    if not (oracles["rays"] and oracles["distance"]):
        return None
    a = artefact_arrays(f)
    av, af = a["v"], a["f"]
    lo, hi = np.asarray(f.rep["artefact"]["bbox_mm"], float)
    same = len(af) > 0 and np.allclose(av.min(axis=0), lo, atol=1e-3 * np.max(hi - lo) + 1e-3) \
        and np.allclose(av.max(axis=0), hi, atol=1e-3 * np.max(hi - lo) + 1e-3)
    if not check(same, "%s: the oracles' artefact (%d triangles) has the report's bounding box" % (f.name, len(af)),
                 "%s vs %s" % ((av.min(axis=0), av.max(axis=0)) if len(av) else "empty", (lo, hi))):
        return None
    return av, af


def artefact_arrays(f):
    """The artefact read by Open3D in millimetres (load_artefact), cached in the frame's folder."""
    def make():
        with tempfile.TemporaryDirectory() as scratch:  # its own: checks may run side by side
            src = f.artefact
            if not src:  # the built-in amphora, written by its own script
                run(["scripts/examples/amphora.gml", "-o", scratch], cwd=ROOT)
                src = os.path.join(scratch, "amphora.stl")
            art = load_artefact(src, FACTOR[f.units], scratch)
        return {"v": np.asarray(art.vertices), "f": np.asarray(art.triangles)}
    return cached(os.path.join(f.out, "oracle_artefact.npz"), make)


def half_points(path):
    """A half's vertices and faces, its points for the distance (vertices, face centres, 200k
    uniform samples) and for the ray checks (every vertex of the artefact but a sample of the
    half's points, up to 400k: the vertices evenly thinned, and the uniform samples); cached
    beside the half."""
    def make():
        o3d = open3d()
        pv, pf = oracle.read_stl(path)
        mesh = o3d.geometry.TriangleMesh(o3d.utility.Vector3dVector(pv), o3d.utility.Vector3iVector(pf))
        dense = np.asarray(mesh.sample_points_uniformly(number_of_points=200000).points)
        return {"pv": pv, "pf": pf, "dist": np.concatenate([pv, pv[pf].mean(axis=1), dense]),
                "rays": np.concatenate([pv[::max(1, len(pv) // 200000)], dense])}
    h = cached(path + ".points.npz", make)
    return h["pv"], h["pf"], h["dist"], h["rays"]


def check_clearance(f, oracles, row):
    """The clearance: reported at least the set value, certified on both written solids (unless
    prisms), and measured by Open3D from every half's points to the artefact."""
    rep, parts, name = f.rep, f.parts, f.name
    check(rep["min_clearance_mm"] >= CLEARANCE - 0.05, "%s: reported clearance %.3f >= %.2f" % (name, rep["min_clearance_mm"], CLEARANCE - 0.05))
    if not f.prisms:
        check(rep["clearance_guaranteed"] is True and all(p["solid"]["clearance_guaranteed"] for p in parts),
              "%s: the clearance is certified on both written solids (the report's guarantee)" % name,
              str([p["solid"].get("nodes_cut_for_clearance") for p in parts]))
    a = oracle_artefact(f, oracles)
    if a is None:
        return
    o3d = open3d()
    art = o3d.geometry.TriangleMesh(o3d.utility.Vector3dVector(a[0]), o3d.utility.Vector3iVector(a[1]))
    scene = o3d.t.geometry.RaycastingScene()
    scene.add_triangles(o3d.t.geometry.TriangleMesh.from_legacy(art))
    for path in f.files[:2]:
        pts = half_points(path)[2]
        c = float(scene.compute_distance(o3d.core.Tensor(pts.astype(np.float32))).numpy().min())
        check(c >= CLEARANCE - 0.05, "%s: Open3D measures %.3f mm from %s to the artefact" % (name, c, os.path.basename(path)))
        row["o3d"].append("%.3f" % c)


def check_inside(f, oracles, row):
    """No point of a half is inside a closed artefact (the winding number both ways along the
    axis), the ray caster first proved on points just under this artefact's surface."""
    a = oracle_artefact(f, oracles)
    if a is None:
        return
    av, af = a
    row["inside"] = "open scan"
    if not oracle.closed(af):
        return
    lo, hi = np.asarray(f.rep["artefact"]["bbox_mm"], float)
    art_rays = oracle.AxisRays(av, af, 2)
    ctl = oracle.inward_points(av, af, 1e-5 * np.max(hi - lo))
    got = art_rays.crossings(ctl, +1, signed=True) != 0
    if not check(got.mean() > 0.995, "%s: oracle control: %.2f%% of %d points just inside the closed artefact are "
                 "found inside" % (f.name, 100 * got.mean(), len(ctl))):
        return
    for path in f.files[:2]:
        few = half_points(path)[3]
        # inside by the winding number both ways along the axis: a ray through a vertex or
        # edge of the artefact exactly (the Kelvin frame's node ends at (16, 4) below the
        # amphora) can miscount one way; a point inside winds both ways
        n_in = int(((art_rays.crossings(few, +1, signed=True) != 0) & (art_rays.crossings(few, -1, signed=True) != 0)).sum())
        check(n_in == 0, "%s: winding number: no point of %s is inside the artefact (%d of %d are)"
              % (f.name, os.path.basename(path), n_in, len(few)))
    row["inside"] = "checked"


def check_removal(f, oracles, row):
    """Both halves come off: by the report (base: the artefact along +n, summit: along -n), and by
    the ray caster, proved on these very meshes (pulled the wrong way, the half is blocked)."""
    parts, name = f.parts, f.name
    n = f.rep["split"]["normal"]
    check(all(p["removable"] is True and p["blocked_vertices"] == 0 for p in parts)
          and parts[0]["artefact_moves"] == n and parts[1]["artefact_moves"] == [-x for x in n],
          "%s: the report finds both halves removable (base: artefact along +n, summit: along -n)" % name,
          str([(p["name"], p["removable"], p["blocked_vertices"], p["artefact_moves"]) for p in parts]))
    a = oracle_artefact(f, oracles)
    if a is None:
        return
    av, af = a
    for path, part in zip(f.files[:2], parts):
        stl = os.path.basename(path)
        pv, pf, _, few = half_points(path)
        move = part["artefact_moves"]
        axis = int(np.argmax(np.abs(move)))
        d = int(np.sign(move[axis]))
        rays = oracle.AxisRays(pv, pf, axis)
        wrong = int((rays.crossings(av[::max(1, len(av) // 2000)], -d) > 0).sum())
        if not check(wrong > 0, "%s: oracle control: pulled the wrong way, %s blocks %d artefact vertices" % (name, stl, wrong)):
            continue
        # The artefact's vertices moving along the pull must not cross the half, nor the half's
        # points moving the other way cross the artefact.
        fwd = int((rays.crossings(av, d) > 0).sum())
        back = int(oracle.blocked(av, af, few, [-x for x in move]).sum())
        check(fwd == 0 and back == 0, "%s: rays: pulled along %s the artefact clears %s (blocked: %d artefact vertices, %d points of the half)"
              % (name, move, stl, fwd, back))
        row["blocked"].append("%d+%d" % (fwd, back))


def check_manifold(f, oracles, row):
    """Manifold: each half valid with the report's volume; the intersection of base and summit,
    recorded (and asserted unless deferred to cli/test_overlap/JOB). Not for prisms (they overlap)."""
    if not oracles["manifold"] or f.prisms:
        return
    name, files, parts = f.name, f.files[:2], f.parts
    forget_overlap(f.test, name)
    try:
        ans = oracle.manifold([{"volume": files[0]}, {"volume": files[1]}, {"intersect": files[:2]}])
    except Exception as e:
        check(False, "%s: Manifold runs on the halves" % name, str(e))
        return
    for a, part in zip(ans[:2], parts):
        check(a["status"] == "NoError" and abs(a["volume"] - part["volume_mm3"]) <= 1e-3 * part["volume_mm3"],
              "%s: Manifold finds %s a valid manifold of the report's volume (%s, %.1f vs %.1f mm3, genus %s)"
              % (name, os.path.basename(a["file"]), a["status"], a["volume"] or 0, part["volume_mm3"], a["genus"]))
    x = ans[2]
    if not check(x["status"] == "NoError", "%s: Manifold intersects the halves" % name, json.dumps(x)):
        return
    record_overlap(f.test, name, x["volume"], [a["volume"] for a in ans[:2]])
    row["overlap"] = x["volume"]


CHECKS = {"report": check_report, "prusa": check_prusa, "sending": check_sending, "clearance": check_clearance,
          "inside": check_inside, "removal": check_removal, "manifold": check_manifold}
assert list(CHECKS) == CHECK_NAMES


def new_row(name):
    return {"name": name, "o3d": [], "blocked": [], "inside": "-", "overlap": None}


def job(name, artefact, units, extra, oracles, script="scripts/octet_truss.gml", test="test_octet", more=None):
    """One frame run and every check on it; more(name, rep, files), when given, adds its own."""
    row = new_row(name)
    with tempfile.TemporaryDirectory() as out:
        f = frame(name, artefact, units, extra, out, script, test)
        if f is None:
            return None
        row["rep"] = f.rep
        for c in CHECKS.values():
            c(f, oracles, row)
        if more:
            more(name, f.rep, f.files)
    return row


# Under ctest the controls run once per run, in the case cli/oracles (a fixture every frame case
# requires, which removes the record again at the end); run by hand, each run proves them itself.
PROVEN = os.environ.get("GMLRUN_ORACLES_PROVEN")


def prove_oracles():
    """Every oracle's control, once per run; a tool that is missing fails here (CI installs all)."""
    if PROVEN and os.path.isfile(PROVEN):
        o = json.load(open(PROVEN))
        check(o.pop("all", False) is True, "oracle: the controls passed in this run's cli/oracles case (%s)" % PROVEN)
        return o
    o = {"prusa": None if shutil.which("prusa-slicer") else "prusa-slicer is not installed"}
    check(o["prusa"] is None, "oracle: PrusaSlicer is installed", o["prusa"] or "")
    o["prusa3mf"] = o["prusa"] is None and oracle.prove_prusa(check, run)
    o["rays"] = oracle.prove_rays(check)
    o["distance"] = check(open3d() is not None, "oracle: python3-open3d is importable by %s" % sys.executable) \
        and oracle.prove_distance(check, open3d())
    why = oracle.manifold_missing()
    o["manifold"] = check(why is None, "oracle: Manifold is installed (tests/run_all.sh runs npm ci)", why or "") \
        and oracle.prove_manifold(check)
    return o


def shared_job(name):
    """(name, path, units, extra) for a shared scan, or None (with the reason printed) to skip it."""
    why = skip_reason(name)
    if why:
        print("skip %s: %s" % (name, why))
        return None
    return (name, os.path.join(SHARED, name), SHARED_UNITS[name],
            (["-D", "cells=8"] if name in BIG else ["-D", "cells=12"] if name in MEDIUM else []) + (["-D", "split_at=auto"] if name in AUTO_SPLIT else []))


def print_rows(rows):
    """The fit table (for the closing notes)."""
    print("| mesh | reported clearance | Open3D clearance base/summit | removable (report; rays blocked artefact+part) "
          "| inside | overlap mm3 | split | support mid / used mm | struts trimmed by demould base/summit |")
    for r in rows:
        rep = r["rep"]
        ps = rep["parts"]
        print("| %s | %.3f | %s | %s; %s | %s | %s | %s %.2f | %.0f / %.0f | %d / %d |" % (
            r["name"], rep["min_clearance_mm"], "/".join(r["o3d"]) or "-",
            "/".join("yes" if p["removable"] else "NO" for p in ps), "/".join(r["blocked"]) or "-", r["inside"],
            "-" if r["overlap"] is None else "%.3f" % r["overlap"],
            rep["split"]["axis"], rep["split"]["at"], rep["support"]["reference_plane_mm"], rep["support"]["support_mm"],
            ps[0]["demould"]["struts_trimmed"], ps[1]["demould"]["struts_trimmed"]))


def job_args(name):
    """(name, path, units, extra) for a job, or None (with the reason printed) to skip it."""
    if name not in JOBS:
        sys.exit("test_octet.py: no job %r (see --list)" % name)
    if name in SHARED_UNITS:
        return shared_job(name)
    return (name, None, "mm", ["-D", "joints=prism"] if name in PRISMS else [])


def main(names):
    todo = [t for t in (job_args(n) for n in names) if t]
    if not todo:
        sys.exit(77)
    oracles = prove_oracles()
    rows = [r for r in (job(*t, oracles) for t in todo) if r]
    print_rows(rows)
    finish()


def frame_once(name, out):
    """--frame: the job framed into out, kept there for its checks (out emptied first)."""
    t = job_args(name)
    shutil.rmtree(out, ignore_errors=True)
    if not t:
        sys.exit(77)
    os.makedirs(out)
    f = frame(*t, out)
    if f and open3d():
        # what the oracle checks share, made once here (see cached); a failure here is theirs
        try:
            artefact_arrays(f)
            for path in f.files[:2]:
                half_points(path)
        except Exception as e:
            print("the oracles' inputs were not prepared (the checks will try again): %s" % e)
    finish()


def check_once(what, name, out):
    """--check: one behaviour on the frame --frame left in out; its figures go to out for --table."""
    if what not in CHECKS:
        sys.exit("test_octet.py: no check %r (see --checks)" % what)
    if not job_args(name):
        sys.exit(77)
    if not check(os.path.isfile(os.path.join(out, "job.json")), "%s: the frame step left its frame in %s" % (name, out)):
        finish()
    f = Frame(json.load(open(os.path.join(out, "job.json"))), out)
    oracles = prove_oracles()
    row = new_row(name)
    CHECKS[what](f, oracles, row)
    with open(os.path.join(out, "row_%s.json" % what), "w") as g:
        json.dump(row, g)
    finish()


def table_once(name, out):
    """--table: the fit table's row from what the checks measured, then the frame removed."""
    if os.path.isfile(os.path.join(out, "job.json")):
        f = Frame(json.load(open(os.path.join(out, "job.json"))), out)
        row = dict(new_row(name), rep=f.rep)
        for what, keys in (("clearance", ["o3d"]), ("removal", ["blocked"]), ("inside", ["inside"]), ("manifold", ["overlap"])):
            p = os.path.join(out, "row_%s.json" % what)
            if os.path.isfile(p):
                row.update({k: json.load(open(p))[k] for k in keys})
        print_rows([row])
    shutil.rmtree(out, ignore_errors=True)


def prove_once(record):
    """cli/oracles: the controls, their verdicts recorded for this run's frame cases; nothing is
    recorded when one fails (the cases that require them then do not run)."""
    if os.path.exists(record):
        os.remove(record)
    o = prove_oracles()
    if not failures:
        with open(record + ".part", "w") as f:
            json.dump(dict(o, all=True), f)
        os.replace(record + ".part", record)
    finish()


if __name__ == "__main__":
    if sys.argv[2:3] == ["--prove"]:
        prove_once(sys.argv[3])
    elif sys.argv[2:3] == ["--forget"]:
        if os.path.exists(sys.argv[3]):
            os.remove(sys.argv[3])
    elif sys.argv[2:3] == ["--frame"]:
        frame_once(sys.argv[3], sys.argv[4])
    elif sys.argv[2:3] == ["--check"]:
        check_once(sys.argv[3], sys.argv[4], sys.argv[5])
    elif sys.argv[2:3] == ["--table"]:
        table_once(sys.argv[3], sys.argv[4])
    else:
        main(sys.argv[2:] or JOBS)
