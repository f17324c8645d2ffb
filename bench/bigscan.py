#!/usr/bin/env python3
# bigscan.py: the main job on a big scan and its scaling in struts. Makes a ~1M-triangle mesh by
# 4:1 midpoint subdivision of a shared scan (Nefertiti 70k, twice: 1.12M) in a temporary
# directory (never in the project), runs the octet job on it at 12 cells per axis, and prints
# the time per step (the report's timings_ms) and peak memory, medians of RUNS runs, against
# the 2 s target. With --scaling it runs the original scan at 6, 12, 24 and 48 cells instead and
# prints struts, wall time, peak RSS and bytes per strut beyond the mesh and its BVH (peak RSS
# minus that of loading the mesh and building its scene alone).
# Usage: python3 bench/bigscan.py [--gmlrun build/gmlrun] [--scan FILE] [--levels 2] [--cells 12]
#                                [--runs 5] [--format obj|stl] [--scaling]
import argparse
import json
import os
import statistics
import struct
import subprocess
import sys
import tempfile
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
SHARED = os.path.join(os.path.dirname(ROOT), "shared", "artefacts")
STEPS = ["load", "bvh", "rays", "clip", "carve", "erode", "split", "loose", "struts", "measure",
         "write_volume_clearance"]


def read_obj(path):
    V, F = [], []
    with open(path) as f:
        for line in f:
            w = line.split()
            if not w:
                continue
            if w[0] == "v":
                V.append((float(w[1]), float(w[2]), float(w[3])))
            elif w[0] == "f":
                idx = [int(t.split("/")[0]) for t in w[1:]]
                idx = [i - 1 if i > 0 else len(V) + i for i in idx]
                for k in range(1, len(idx) - 1):
                    F.append((idx[0], idx[k], idx[k + 1]))
    return V, F


def subdivide(V, F):
    """4:1 midpoint subdivision: each triangle becomes four, edges shared through a dict."""
    V = list(V)
    mid = {}

    def m(a, b):
        k = (a, b) if a < b else (b, a)
        i = mid.get(k)
        if i is None:
            pa, pb = V[a], V[b]
            i = len(V)
            V.append(((pa[0] + pb[0]) / 2, (pa[1] + pb[1]) / 2, (pa[2] + pb[2]) / 2))
            mid[k] = i
        return i

    out = []
    for a, b, c in F:
        ab, bc, ca = m(a, b), m(b, c), m(c, a)
        out += [(a, ab, ca), (ab, b, bc), (ca, bc, c), (ab, bc, ca)]
    return V, out


def write_mesh(path, V, F, fmt):
    if fmt == "stl":
        with open(path, "wb") as f:
            f.write(b"bigscan".ljust(80, b" ") + struct.pack("<I", len(F)))
            for a, b, c in F:
                f.write(struct.pack("<12fH", 0, 0, 0, *V[a], *V[b], *V[c], 0))
    else:
        with open(path, "w") as f:
            f.write("".join("v %.6f %.6f %.6f\n" % p for p in V))
            f.write("".join("f %d %d %d\n" % (a + 1, b + 1, c + 1) for a, b, c in F))


def run(cmd):
    """Wall seconds and peak RSS (bytes) of one child process."""
    t = time.perf_counter()
    p = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    _, status, ru = os.wait4(p.pid, 0)
    wall = time.perf_counter() - t
    err = p.stderr.read().decode(errors="replace")
    p.stderr.close()
    if status != 0:
        sys.exit("bigscan: %s failed:\n%s" % (" ".join(cmd), err))
    return wall, ru.ru_maxrss * 1024


def job(args, mesh, cells, out):
    cmd = [args.gmlrun, os.path.join(ROOT, "scripts", "octet_truss.gml"), mesh, "-o", out, "-D", "size=%g" % args.size,
           "-D", "cells=%d" % cells]
    wall, rss = run(cmd)
    stem = os.path.splitext(os.path.basename(mesh))[0]
    with open(os.path.join(out, stem + "_report.json")) as f:
        return wall, rss, json.load(f)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--gmlrun", default=os.path.join(ROOT, "build", "gmlrun"))
    ap.add_argument("--scan", default=os.path.join(SHARED, "nefertiti_lowres.obj"))
    ap.add_argument("--levels", type=int, default=2)
    ap.add_argument("--cells", type=int, default=12)
    ap.add_argument("--size", type=float, default=60)
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument("--format", choices=["obj", "stl"], default="obj")
    ap.add_argument("--scaling", action="store_true")
    args = ap.parse_args()
    if not os.path.exists(args.scan):
        print("bigscan: no scan at %s" % args.scan)
        return 0
    with tempfile.TemporaryDirectory(prefix="gmlrun_bigscan_") as tmp:
        out = os.path.join(tmp, "out")
        os.mkdir(out)
        if args.scaling:
            mesh = args.scan
            base = [run([args.gmlrun, "-e", json.dumps(mesh) + " loadmesh meshscene pop"])[1] for _ in range(args.runs)]
            b = statistics.median(base)
            print("scan %s, size %g mm; peak RSS of loading it and building its BVH: %.1f MB" % (
                os.path.basename(mesh), args.size, b / 1e6))
            print("%6s %8s %9s %10s %12s" % ("cells", "struts", "wall s", "peak MB", "B/strut"))
            for cells in (6, 12, 24, 48):
                rs = [job(args, mesh, cells, out) for _ in range(args.runs)]
                struts = rs[0][2]["struts"]
                rss = statistics.median(r[1] for r in rs)
                print("%6d %8d %9.3f %10.1f %12.0f" % (cells, struts, statistics.median(r[0] for r in rs), rss / 1e6,
                                                      (rss - b) / max(struts, 1)))
            return 0
        t = time.perf_counter()
        V, F = read_obj(args.scan)
        for _ in range(args.levels):
            V, F = subdivide(V, F)
        mesh = os.path.join(tmp, "bigscan." + args.format)
        write_mesh(mesh, V, F, args.format)
        print("mesh: %s subdivided %d times: %d triangles, %.1f MB %s (made in %.1f s)" % (
            os.path.basename(args.scan), args.levels, len(F), os.path.getsize(mesh) / 1e6, args.format,
            time.perf_counter() - t))
        del V, F
        rs = [job(args, mesh, args.cells, out) for _ in range(args.runs)]
        rep = rs[0][2]
        wall = statistics.median(r[0] for r in rs)
        print("job: %d cells per axis, size %g mm, %d struts, %d runs (medians)" % (args.cells, args.size, rep["struts"],
                                                                                 args.runs))
        for s in STEPS:
            if s in rep["timings_ms"]:
                print("  %-24s %8.0f ms" % (s, statistics.median(r[2]["timings_ms"][s] for r in rs)))
        print("  %-24s %8.3f s   (target 2 s: %s)" % ("whole process", wall, "met" if wall < 2 else "missed"))
        print("  %-24s %8.1f MB" % ("peak RSS", statistics.median(r[1] for r in rs) / 1e6))
        print("  min clearance %.3f mm" % rep["min_clearance_mm"])
    return 0


if __name__ == "__main__":
    sys.exit(main())
