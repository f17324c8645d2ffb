#!/usr/bin/env python3
# frames_table.py: issue 17's frame table. Frames each shared scan with scripts/octet_truss.gml at
# 4 mm cells with 0.75 mm struts and at 10 mm cells with 1.5 mm struts (the paper's 3 mm thickness),
# one frame at a time, and prints a row per scan and setting: wall time and peak memory of the
# frame, triangles per half, PrusaSlicer's parts and manifold per half, the report's clearance
# certificate and Open3D's measured minimum clearance, the halves' overlap (Manifold's
# intersection volume; past MANIFOLD_PAIR_TRIANGLES, test_joints' split-plane check) and any
# refusal. Each oracle proves itself on its control case first (tests/cli/oracle.py); a control
# that fails voids that oracle's column ("void"). Rows are appended to --table as they come.
# Scans longer than a setting's limit are scaled (-D size) to it: a frame's triangles grow with the
# volume of its box, ~15 a mm3 at 4 mm cells (the pig, 91 mm: 8.3 M; Nefertiti at its 495 mm
# would be ~700 M) and ~1 at 10 mm cells (Nefertiti at 495 mm: 47 M, 6.9 GB).
# Usage: /usr/bin/python3 bench/frames_table.py [GMLRUN] [--table FILE] [--scans a.obj,b.stl]
#                                               [--settings 4,10] [--timeout S] [--keep DIR]
# Skips (exit 0) when ../shared/artefacts is absent.
import argparse
import json
import os
import resource
import subprocess
import sys
import tempfile
import threading
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "tests", "cli"))
if len(sys.argv) < 2 or sys.argv[1].startswith("-"):  # common.py takes GMLRUN from argv[1]
    sys.argv.insert(1, os.path.join(ROOT, "build", "gmlrun"))

from common import GMLRUN, SHARED, SHARED_UNITS, check, run  # noqa: E402

# cell, radius (mm), the longest side a scan is scaled to when it is longer (mm)
SETTINGS = {"4": (4, 0.75, 130), "10": (10, 1.5, 300)}
SCALED_TO = {"4": 100, "10": 300}
CLEARANCE = 1.0
COLUMNS = ["scan", "setting", "size mm", "frame s", "peak GB", "triangles base / summit", "Prusa base / summit",
           "clearance cert. (bound)", "Open3D min clearance base / summit", "overlap", "refusal / failure"]


def longest_mm(path, units):
    """The scan's longest side in mm (Open3D's reading, as the oracles see it)."""
    import test_octet
    with tempfile.TemporaryDirectory() as d:
        a = test_octet.load_artefact(path, test_octet.FACTOR[units], d)
    import numpy as np
    return float(np.max(np.ptp(np.asarray(a.vertices), axis=0)))


def frame(scan, setting, out, timeout, mem_gb):
    """One frame run: (exit code, wall s, peak RSS bytes, stderr, size used or 0)."""
    cell, radius, limit = SETTINGS[setting]
    units = SHARED_UNITS[scan]
    path = os.path.join(SHARED, scan)
    size = SCALED_TO[setting] if longest_mm(path, units) > limit else 0
    cmd = [GMLRUN, os.path.join(ROOT, "scripts", "octet_truss.gml"), path, "-o", out, "-D", "units=" + units,
           "-D", "cell=%g" % cell, "-D", "radius=%g" % radius, "-D", "clearance=%g" % CLEARANCE] + \
        (["-D", "size=%g" % size] if size else [])

    def cap():
        lim = int(mem_gb * 2**30)
        resource.setrlimit(resource.RLIMIT_AS, (lim, lim))

    t = time.perf_counter()
    with tempfile.TemporaryFile() as err:
        p = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=err, cwd=ROOT, preexec_fn=cap)
        timer = threading.Timer(timeout, p.kill)
        timer.start()
        _, status, ru = os.wait4(p.pid, 0)  # the child's own peak RSS
        timer.cancel()
        p.returncode = os.waitstatus_to_exitcode(status)
        wall = time.perf_counter() - t
        err.seek(0)
        text = err.read().decode(errors="replace")
    if wall >= timeout:
        text += "\ntimed out after %d s" % timeout
    rc, peak = p.returncode, ru.ru_maxrss * 1024
    return rc, wall, peak, text, size


def prove(oracle, test_octet):
    """Every oracle's control, once; a False one voids its column."""
    o = {"prusa": oracle.prove_prusa(check, run), "rays": oracle.prove_rays(check)}
    o3d = test_octet.open3d()
    o["distance"] = check(o3d is not None, "oracle: python3-open3d is importable") and oracle.prove_distance(check, o3d)
    why = oracle.manifold_missing()
    o["manifold"] = check(why is None, "oracle: Manifold is installed", why or "") and oracle.prove_manifold(check)
    return o


def measure(scan, setting, out, size, oracles, row):
    """The oracles' figures for the frame in out, into row (the table's cells)."""
    import numpy as np
    import oracle
    import test_joints
    import test_octet
    stem = os.path.splitext(scan)[0]
    rep = json.load(open(os.path.join(out, stem + "_report.json")))
    parts = rep["parts"][:2]
    files = [os.path.join(out, stem + s) for s in ("_base.stl", "_summit.stl")]
    name = "%s %s mm" % (scan, setting)
    row["triangles base / summit"] = " / ".join("{:,}".format(p["triangles"]) for p in parts)
    bad = []
    if oracles["prusa"]:
        cells = []
        for f, part in zip(files, parts):
            o = oracle.prusa_objects(f)
            one = len(o) == 1 and o[0].get("number_of_parts") == "1" and o[0].get("manifold") == "yes" \
                and abs(float(o[0].get("volume", "nan")) - part["volume_mm3"]) <= 0.005 * part["volume_mm3"]
            if not check(one, "%s %s: PrusaSlicer reads one manifold part of the report's volume" % (name, part["name"]),
                         json.dumps(o)[:600]):
                bad.append("Prusa " + part["name"])
            cells.append("%s part%s, %s" % (o[0].get("number_of_parts", "?") if o else "none",
                                            "" if o and o[0].get("number_of_parts") == "1" else "s",
                                            "manifold" if o and o[0].get("manifold") == "yes" else "NOT manifold"))
        row["Prusa base / summit"] = " / ".join(cells)
    else:
        row["Prusa base / summit"] = "void"
    sol = [p["solid"] for p in parts]
    cert = all(s["clearance_guaranteed"] for s in sol) and rep["clearance_guaranteed"] is True
    if not check(cert, "%s: the clearance is certified on both solids" % name):
        bad.append("clearance not certified")
    row["clearance cert. (bound)"] = "%s (%s mm)" % ("yes" if cert else "NO", "/".join("%g" % s["clearance_lower_bound_mm"]
                                                                                   for s in sol))
    # Open3D: test_octet's check_clearance on the artefact as framed (scaled as -D size did)
    art = test_octet.load_artefact(os.path.join(SHARED, scan), test_octet.FACTOR[SHARED_UNITS[scan]], out)
    if size:
        art.scale(size / float(np.max(np.ptp(np.asarray(art.vertices), axis=0))), center=(0, 0, 0))
    np.savez(os.path.join(out, "oracle_artefact.npz"), v=np.asarray(art.vertices), f=np.asarray(art.triangles))
    job = {"name": name, "artefact": os.path.join(SHARED, scan), "units": SHARED_UNITS[scan], "extra": [],
           "test": "frames_table", "stem": stem}
    f = test_octet.Frame(job, out)
    r = test_octet.new_row(name)
    n_fail = len(test_octet.failures)
    test_octet.check_clearance(f, {"rays": oracles["rays"], "distance": oracles["distance"]}, r)
    if len(r["o3d"]) == 2:
        row["Open3D min clearance base / summit"] = " / ".join(r["o3d"]) + " mm"
        if len(test_octet.failures) > n_fail:
            bad.append("clearance")
    else:
        row["Open3D min clearance base / summit"] = "void"
    # Overlap: Manifold (a half a process, the pair only within its limit), else the split plane
    ans = None
    if oracles["manifold"]:
        ans = [oracle.manifold([{"volume": p}])[0] for p in files]
        for a, part in zip(ans, parts):
            if not check(a["status"] == "NoError" and abs(a["volume"] - part["volume_mm3"]) <= 1e-3 * part["volume_mm3"],
                         "%s %s: Manifold finds a valid manifold of the report's volume (%s)" % (name, part["name"], a["status"])):
                bad.append("Manifold %s %s" % (part["name"], a["status"]))
    tris = sum(p["triangles"] for p in parts)
    if ans and all(a["status"] == "NoError" for a in ans) and tris <= test_joints.MANIFOLD_PAIR_TRIANGLES:
        x = oracle.manifold([{"intersect": files}])[0]
        ok = check(x["status"] == "NoError" and abs(x["volume"] or 0) < 1e-3,
                   "%s: the halves do not overlap (Manifold intersection %s mm3)" % (name, x["volume"]))
        row["overlap"] = "%.3g mm3 (Manifold)" % (x["volume"] or 0) if x["status"] == "NoError" else x["status"]
        if not ok:
            bad.append("overlap")
    else:
        v = test_joints.check_sides(name, rep, files)
        row["overlap"] = {True: "none (sides of the plane)", False: "CROSSES the plane", None: "void (sides control)"}[v]
        if v is False:
            bad.append("halves cross the split plane")
    pieces = [s.get("pieces") for s in sol]
    if pieces != [1, 1]:
        bad.append("solid pieces %s" % pieces)
    return bad


def write_row(table, row):
    line = "| " + " | ".join(str(row.get(c, "-")) for c in COLUMNS) + " |"
    print(line, flush=True)
    if table:
        with open(table, "a") as t:
            t.write(line + "\n")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("gmlrun")
    ap.add_argument("--table", help="a Markdown file the rows are appended to as they come")
    ap.add_argument("--scans", help="comma-separated scan file names (default: every shared scan)")
    ap.add_argument("--settings", default="4,10", help="4 (4 mm cells, 0.75 mm struts) and/or 10 (10 mm, 1.5 mm)")
    ap.add_argument("--timeout", type=float, default=1800, help="seconds a frame may take")
    ap.add_argument("--mem-gb", type=float, default=12, help="address-space cap of a frame run, GB")
    ap.add_argument("--nice", type=int, default=10, help="niceness added to this process and its children")
    ap.add_argument("--keep", help="keep each frame's outputs under this folder")
    args = ap.parse_args()
    os.nice(args.nice)  # the frames and the oracles (a shared host)
    if not os.path.isdir(SHARED):
        print("frames_table: %s is absent; skipped" % SHARED)
        return 0
    scans = args.scans.split(",") if args.scans else sorted(SHARED_UNITS)
    import oracle
    import test_octet
    oracles = prove(oracle, test_octet)
    print("controls: " + ", ".join("%s %s" % (k, "held" if v else "FAILED (void)") for k, v in oracles.items()))
    if args.table and "| scan |" not in (open(args.table).read() if os.path.exists(args.table) else ""):
        with open(args.table, "a") as t:
            t.write("| " + " | ".join(COLUMNS) + " |\n|" + "---|" * len(COLUMNS) + "\n")
    for setting in args.settings.split(","):
        for scan in scans:
            row = {"scan": scan, "setting": "%g / %g" % SETTINGS[setting][:2]}
            with tempfile.TemporaryDirectory(prefix="frames_table_") as tmp:
                out = os.path.join(args.keep, "%s_%s" % (os.path.splitext(scan)[0], setting)) if args.keep else tmp
                os.makedirs(out, exist_ok=True)
                rc, wall, peak, err, size = frame(scan, setting, out, args.timeout, args.mem_gb)
                row.update({"size mm": "%g" % size if size else "own", "frame s": "%.1f" % wall, "peak GB": "%.2f" % (peak / 1e9)})
                if rc != 0:
                    lines = [ln for ln in err.strip().splitlines() if ln.strip()]
                    row["refusal / failure"] = "exit %d: %s" % (rc, " ".join(lines[-2:])[:300] if lines else "(no message)")
                    check(False, "%s %s mm: framed" % (scan, setting), err[-2000:])
                else:
                    bad = measure(scan, setting, out, size, oracles, row)
                    row["refusal / failure"] = "; ".join(bad) if bad else "none"
            write_row(args.table, row)
    return 0


if __name__ == "__main__":
    sys.exit(main())
