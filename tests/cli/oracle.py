# oracle.py: checks from outside the code under test, each of which proves itself on a control
# case with a known answer before a test may rely on it (prove_* below; a failed control is a
# failed check and its oracle's verdicts are not used).
#   - AxisRays: a numpy ray caster for rays along a coordinate axis. It counts the crossings of
#     a closed mesh ahead of each point: odd means inside (point-in-mesh by parity), and any
#     crossing means a pull along that axis is blocked. Edges shared by two triangles are tested
#     with one canonical edge function and a tie rule, so a ray through a shared edge counts once.
#   - manifold(): Manifold (npm manifold-3d, tests/node/) for validity, volume and the volume of
#     a boolean intersection (do the two halves of a frame overlap?).
#   - Open3D's compute_distance (clearance). Open3D 0.16's compute_occupancy and cast_rays are not
#     used: on Debian 12 they report no hit at all (a ray through a box returns inf).
import json
import os
import shutil
import struct
import subprocess
import tempfile

import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
NODE_DIR = os.path.join(ROOT, "tests", "node")


def read_stl(path):
    """Vertices (welded on exact coordinates) and triangles of a binary or ASCII STL."""
    data = open(path, "rb").read()
    if len(data) >= 84 and 84 + 50 * struct.unpack_from("<I", data, 80)[0] == len(data):
        n = struct.unpack_from("<I", data, 80)[0]
        rec = np.frombuffer(data, dtype=np.dtype([("n", "<f4", 3), ("v", "<f4", 9), ("a", "<u2")]), count=n, offset=84)
        corners = rec["v"].reshape(-1, 3)
    else:
        corners = np.array([l.split()[1:4] for l in data.decode("latin1").splitlines() if l.strip().startswith("vertex")],
                           dtype=np.float32)
    return weld(corners)


def weld(corners):
    """Vertices and triangles of a corner list, corners with bit-identical coordinates welded
    (-0.0 and 0.0 as one). The rows are sorted by their bits, not by np.unique(axis=0), which
    compares rows field by field and takes 7x as long on a 2 M-triangle half."""
    c = np.ascontiguousarray(corners, dtype=np.float32) + np.float32(0)
    if len(c) == 0:
        return np.zeros((0, 3)), np.zeros((0, 3), dtype=np.int64)
    u = c.view(np.uint32)
    xy = (u[:, 0].astype(np.uint64) << np.uint64(32)) | u[:, 1].astype(np.uint64)
    order = np.lexsort((u[:, 2], xy))
    xs, zs = xy[order], u[order, 2]
    first = np.empty(len(order), bool)
    first[0] = True
    first[1:] = (xs[1:] != xs[:-1]) | (zs[1:] != zs[:-1])
    inv = np.empty(len(order), np.int64)
    inv[order] = np.cumsum(first) - 1
    return c[order[first]].astype(np.float64), inv.reshape(-1, 3)


def write_stl(path, verts, faces):
    """Binary STL of a triangle list (for the controls)."""
    v = np.asarray(verts, dtype=np.float32)
    f = np.asarray(faces)
    rec = np.zeros(len(f), dtype=np.dtype([("n", "<f4", 3), ("v", "<f4", 9), ("a", "<u2")]))
    rec["v"] = v[f].reshape(-1, 9)
    with open(path, "wb") as out:
        out.write(b"oracle control".ljust(80, b"\0") + struct.pack("<I", len(f)) + rec.tobytes())


def box(lo, hi):
    """A closed, outward-facing box: 8 vertices, 12 triangles (each face split on a diagonal)."""
    (x0, y0, z0), (x1, y1, z1) = lo, hi
    v = [(x, y, z) for z in (z0, z1) for y in (y0, y1) for x in (x0, x1)]
    f = [(0, 2, 3), (0, 3, 1), (4, 5, 7), (4, 7, 6), (0, 1, 5), (0, 5, 4), (2, 6, 7), (2, 7, 3), (0, 4, 6), (0, 6, 2),
         (1, 3, 7), (1, 7, 5)]
    return np.array(v, float), np.array(f)


def uv_sphere(r, n=32):
    """A closed polyhedral sphere about the origin: every point nearer than r*cos(pi/n)^2 is
    inside it, every point farther than r is outside."""
    verts = [(0, 0, -r)]
    for i in range(1, n):
        th = np.pi * i / n - np.pi / 2
        verts += [(r * np.cos(th) * np.cos(2 * np.pi * k / n), r * np.cos(th) * np.sin(2 * np.pi * k / n), r * np.sin(th))
                  for k in range(n)]
    verts.append((0, 0, r))
    faces, top = [], len(verts) - 1
    ring = lambda i: [1 + (i - 1) * n + k for k in range(n)]
    for k in range(n):
        a = ring(1)
        faces.append((0, a[(k + 1) % n], a[k]))
        b = ring(n - 1)
        faces.append((top, b[k], b[(k + 1) % n]))
    for i in range(1, n - 1):
        a, b = ring(i), ring(i + 1)
        for k in range(n):
            faces += [(a[k], a[(k + 1) % n], b[(k + 1) % n]), (a[k], b[(k + 1) % n], b[k])]
    return np.array(verts, float), np.array(faces)


def closed(faces):
    """Every edge is shared by exactly two triangles that run it in opposite directions: inside
    is then well defined, and parity decides it."""
    f = np.asarray(faces)
    e = np.concatenate([f[:, [0, 1]], f[:, [1, 2]], f[:, [2, 0]]])
    if len(e) == 0:
        return False
    m = np.int64(f.max()) + 1  # an edge (a, b) as one integer a*m+b: 1-D unique, not row-wise
    fwd, count = np.unique(e[:, 0].astype(np.int64) * m + e[:, 1], return_counts=True)
    if count.max() > 1:
        return False
    back = np.unique(e[:, 1].astype(np.int64) * m + e[:, 0])
    return len(fwd) == len(back) and bool(np.all(fwd == back))


def inward_points(verts, faces, depth):
    """Face centres moved depth along the inward normal of an outward-facing mesh: points that
    must be inside it (a control on the very mesh a test asks about)."""
    t = np.asarray(verts, float)[np.asarray(faces)]
    n = np.cross(t[:, 1] - t[:, 0], t[:, 2] - t[:, 0])
    length = np.linalg.norm(n, axis=1)
    big = length > np.quantile(length, 0.5)  # large faces: the centre is far from other sheets
    return t[big].mean(axis=1) - depth * n[big] / length[big][:, None]


class AxisRays:
    """Rays along one coordinate axis against one triangle mesh, binned on a 2D grid over the
    other two coordinates so each ray meets only the triangles over its cell."""

    def __init__(self, verts, faces, axis):
        self.axis = axis
        self.u, self.v = [a for a in range(3) if a != axis]
        t = np.asarray(verts, float)[np.asarray(faces)]           # (m, 3 corners, 3)
        uv = t[:, :, [self.u, self.v]]
        area = ((uv[:, 1, 0] - uv[:, 0, 0]) * (uv[:, 2, 1] - uv[:, 0, 1])
                - (uv[:, 1, 1] - uv[:, 0, 1]) * (uv[:, 2, 0] - uv[:, 0, 0]))
        keep = area != 0  # a triangle seen edge-on is crossed by no ray (its neighbours are)
        t, uv, area = t[keep], uv[keep], area[keep]
        self.h = t[:, :, axis]
        self.s = np.sign(area)
        # The sign of the normal's axis component for a projected area of sign +1: (u, v, axis)
        # is a right-handed frame for axis 1 (x, z), not for 0 and 2.
        self.front = -1.0 if axis == 1 else 1.0
        # Edge k runs from corner k to corner k+1; its canonical form runs from the smaller
        # endpoint (lexicographically in u, v) to the larger, so two triangles sharing it compute
        # bit-identical edge functions, one of them negated.
        a, b = uv, np.roll(uv, -1, axis=1)
        flip = (a[:, :, 0] > b[:, :, 0]) | ((a[:, :, 0] == b[:, :, 0]) & (a[:, :, 1] > b[:, :, 1]))
        self.p = np.where(flip[:, :, None], b, a)
        self.q = np.where(flip[:, :, None], a, b)
        self.sign = np.where(flip, -1.0, 1.0)
        m = len(t)
        self.lo = uv.min(axis=1).min(axis=0) if m else np.zeros(2)
        hi = uv.max(axis=1).max(axis=0) if m else np.ones(2)
        # Cells about the size of a typical triangle, so each one covers a few cells (a finer
        # grid multiplies the triangle-cell pairs; struts' long thin triangles would be in
        # dozens each), and no more cells than a few per triangle.
        ext = np.median(np.ptp(uv, axis=1).max(axis=1)) if m else 1.0
        span = float(np.max(hi - self.lo)) if m else 1.0
        self.g = int(np.clip(span / max(ext, 1e-12), 1, min(1024, 2 * np.sqrt(max(m, 1)))))
        self.cell = np.maximum((hi - self.lo) / self.g, 1e-12)
        c0 = self._cellof(uv.min(axis=1))
        c1 = self._cellof(uv.max(axis=1))
        nu, nv = c1[:, 0] - c0[:, 0] + 1, c1[:, 1] - c0[:, 1] + 1
        count = nu * nv
        tri = np.repeat(np.arange(m), count)
        k = np.arange(count.sum()) - np.repeat(np.cumsum(count) - count, count)
        cu = c0[tri, 0] + k % nu[tri]
        cv = c0[tri, 1] + k // nu[tri]
        ids = cu * self.g + cv
        order = np.argsort(ids, kind="stable")
        self.tri = tri[order]
        self.start = np.searchsorted(ids[order], np.arange(self.g * self.g + 1))

    def _cellof(self, uv):
        return np.clip(((uv - self.lo) / self.cell).astype(np.int64), 0, self.g - 1)

    def crossings(self, points, direction, chunk=2_000_000, signed=False):
        """How many triangles each ray from points along direction (+1 or -1 on the axis)
        crosses strictly ahead of its start; signed: the winding number instead (each crossing
        counts +1 where the ray leaves through the triangle's front, -1 where it enters)."""
        pts = np.asarray(points, float)
        out = np.zeros(len(pts), dtype=np.int64)
        if len(self.tri) == 0 or len(pts) == 0:
            return out
        puv = pts[:, [self.u, self.v]]
        inside = np.all((puv >= self.lo) & (puv <= self.lo + self.cell * self.g), axis=1)
        c = self._cellof(puv)
        cid = c[:, 0] * self.g + c[:, 1]
        n = np.where(inside, self.start[cid + 1] - self.start[cid], 0)
        i = 0
        while i < len(pts):
            j = i + 1 + int(np.searchsorted(np.cumsum(n[i:]), chunk))
            j = min(j, len(pts))
            cnt = n[i:j]
            pi = np.repeat(np.arange(i, j), cnt)
            k = np.arange(cnt.sum()) - np.repeat(np.cumsum(cnt) - cnt, cnt)
            ti = self.tri[self.start[cid[pi]] + k]
            hit = self._hit(pts[pi], puv[pi], ti, direction)
            weight = self.s[ti[hit]] * self.front * direction if signed else None
            out[i:j] += np.round(np.bincount(pi[hit] - i, weights=weight, minlength=j - i)).astype(np.int64)
            i = j
        return out

    def _hit(self, p, puv, ti, direction):
        P, Q = self.p[ti], self.q[ti]                             # (n, 3 edges, 2)
        e = ((Q[:, :, 0] - P[:, :, 0]) * (puv[:, None, 1] - P[:, :, 1])
             - (Q[:, :, 1] - P[:, :, 1]) * (puv[:, None, 0] - P[:, :, 0])) * self.sign[ti]
        s = self.s[ti][:, None]
        # Inside the projected triangle; on an edge, only the triangle that runs it canonically.
        ok = np.all((e * s > 0) | ((e == 0) & (self.sign[ti] > 0)), axis=1)
        # Height of the triangle over the point: edge k's function weights the opposite corner.
        w = e[:, [1, 2, 0]]
        with np.errstate(invalid="ignore", divide="ignore"):
            h = (w * self.h[ti]).sum(axis=1) / w.sum(axis=1)
        return ok & (direction * (h - p[:, self.axis]) > 0)


def inside(verts, faces, points):
    """Points inside a closed mesh: a winding number along +z that is not 0. Unlike parity it
    also holds for scans made of overlapping closed shells (the amphora's handles run into its
    body): a point inside two of them winds twice."""
    return AxisRays(verts, faces, 2).crossings(points, +1, signed=True) != 0


def blocked(verts, faces, points, move):
    """Points whose straight path along move (an axis-aligned unit vector) crosses the mesh."""
    axis = int(np.argmax(np.abs(move)))
    if sorted(abs(float(x)) for x in move) != [0.0, 0.0, 1.0]:
        raise ValueError("pull direction %s is not along an axis" % (move,))
    return AxisRays(verts, faces, axis).crossings(points, int(np.sign(move[axis]))) > 0


def prove_rays(check):
    """The ray caster's controls: rays that must hit (also through shared edges), points that must
    be inside or outside a sphere by closed form, a blocked pull and a free one. True when all
    pass."""
    ok = []
    bv, bf = box((0, 0, 0), (20, 20, 20))
    # The centre lies under the diagonal shared by the top face's two triangles: counted once.
    n = AxisRays(bv, bf, 2).crossings([(10, 10, 10), (10, 10, 30), (10, 10, -5), (3, 7, 10)], +1)
    ok.append(check(list(n) == [1, 0, 2, 1], "oracle control: rays along +z through a box cross 1, 0, 2, 1 faces", str(n)))
    for axis in range(3):
        p = np.full((1, 3), 10.0)
        for d in (+1, -1):
            c = [AxisRays(bv, bf, axis).crossings(p, d, signed=w)[0] for w in (False, True)]
            ok.append(check(c == [1, 1], "oracle control: the box centre sees one face along %+d on axis %d, winding +1" % (d, axis),
                            str(c)))
    # Two closed boxes that overlap, not merged (as a scan's handle runs into its body): a point in
    # both is inside (winding 2, parity would say outside).
    ov, of = box((15, 5, 5), (30, 15, 15))
    twov, twof = np.concatenate([bv, ov]), np.concatenate([bf, of + len(bv)])
    got = inside(twov, twof, [(17, 10, 10.3), (5, 10, 10.3), (25, 10, 10.3), (40, 10, 10.3), (17, 10, 25)])
    ok.append(check(list(got) == [True, True, True, False, False],
                    "oracle control: inside two overlapping boxes (in both, in each, outside, above)", str(got)))
    sv, sf = uv_sphere(10.0, 32)
    rng = np.random.default_rng(15)
    pts = rng.uniform(-12, 12, (20000, 3))
    r = np.linalg.norm(pts, axis=1)
    got = inside(sv, sf, pts)
    sure_in, sure_out = r < 10 * np.cos(np.pi / 32) ** 2, r > 10
    ok.append(check(bool(np.all(got[sure_in])) and not np.any(got[sure_out]) and sure_in.sum() > 1000,
                    "oracle control: point-in-mesh agrees with the closed form on a sphere (%d in, %d out)"
                    % (sure_in.sum(), sure_out.sum()),
                    "%d inside points missed, %d outside points counted" % ((~got[sure_in]).sum(), got[sure_out].sum())))
    # A part (a slab) above an artefact (a small box): pulled up, the artefact would go through it.
    pv, pf = box((-5, -5, 12), (25, 25, 15))
    av = box((2, 2, 2), (8, 8, 8))[0]
    up = blocked(pv, pf, av, (0, 0, 1)).sum()
    down = blocked(pv, pf, av, (0, 0, -1)).sum()
    side = blocked(pv, pf, av, (1, 0, 0)).sum()
    ok.append(check(up == 8 and down == 0 and side == 0,
                    "oracle control: a pull through a slab is blocked (8 of 8 corners), pulls away from it are free",
                    "up %d, down %d, sideways %d" % (up, down, side)))
    return all(ok)


def prove_distance(check, o3d):
    """Open3D's compute_distance on a box: distances known in closed form."""
    bv, bf = box((0, 0, 0), (20, 20, 20))
    mesh = o3d.geometry.TriangleMesh(o3d.utility.Vector3dVector(bv), o3d.utility.Vector3iVector(bf))
    scene = o3d.t.geometry.RaycastingScene()
    scene.add_triangles(o3d.t.geometry.TriangleMesh.from_legacy(mesh))
    q = np.array([(30, 10, 10), (10, 10, 10), (23, 24, 20), (10, -0.5, 5)], np.float32)
    d = scene.compute_distance(o3d.core.Tensor(q)).numpy()
    want = [10, 10, 5, 0.5]
    return check(np.allclose(d, want, atol=1e-4), "oracle control: Open3D's compute_distance gives 10, 10, 5, 0.5 mm to a box",
                 str(d))


def manifold_missing():
    """Why the Manifold oracle cannot run here (None when it can)."""
    if not shutil.which("node"):
        return "node is not installed"
    if not os.path.isdir(os.path.join(NODE_DIR, "node_modules", "manifold-3d")):
        return "tests/node/node_modules/manifold-3d is not installed (npm ci --prefix tests/node)"
    return None


def manifold(requests, timeout=900):
    """Run tests/node/manifold_oracle.mjs on a list of requests; returns its answers."""
    p = subprocess.run(["node", os.path.join(NODE_DIR, "manifold_oracle.mjs")], input=json.dumps(requests),
                       capture_output=True, text=True, timeout=timeout, cwd=NODE_DIR)
    if p.returncode != 0:
        raise RuntimeError("manifold_oracle.mjs failed (%d): %s" % (p.returncode, p.stderr.strip()[-2000:]))
    return json.loads(p.stdout)


def prove_manifold(check):
    """Manifold's controls: two overlapping boxes (volumes and intersection in closed form), two
    boxes sharing a face (intersection 0), and a box with a face missing (not a manifold)."""
    with tempfile.TemporaryDirectory() as d:
        a, b, c, o = (os.path.join(d, n + ".stl") for n in "abco")
        write_stl(a, *box((0, 0, 0), (10, 10, 10)))
        write_stl(b, *box((5, 2, 3), (15, 12, 13)))
        write_stl(c, *box((10, 0, 0), (20, 10, 10)))
        ov, of = box((0, 0, 0), (10, 10, 10))
        write_stl(o, ov, of[:-1])
        try:
            r = manifold([{"volume": a}, {"volume": b}, {"intersect": [a, b]}, {"intersect": [a, c]}, {"volume": o}])
        except Exception as e:  # reported as the control's failure below
            r = str(e)
    good = (isinstance(r, list) and len(r) == 5 and all(x["status"] == "NoError" for x in r[:4])
            and abs(r[0]["volume"] - 1000) < 1e-6 and abs(r[1]["volume"] - 1000) < 1e-6
            and abs(r[2]["volume"] - 280) < 1e-6 and abs(r[3]["volume"]) < 1e-9 and r[4]["status"] != "NoError")
    return check(good, "oracle control: Manifold gives box volumes 1000, 1000 mm3, their intersection 280 mm3, "
                 "0 for boxes sharing a face, and rejects an open box", json.dumps(r))


def prusa_objects(path):
    """PrusaSlicer's --info for each object of a file (STL or 3MF): a list of dicts of its
    key = value lines, or None when PrusaSlicer is not installed."""
    if not shutil.which("prusa-slicer"):
        return None
    p = subprocess.run(["prusa-slicer", "--info", path], capture_output=True, text=True, timeout=600)
    objs = []
    for line in p.stdout.splitlines():
        if line.startswith("["):
            objs.append({})
        elif "=" in line and objs:
            k, v = line.split("=", 1)
            objs[-1][k.strip()] = v.strip()
    return [o for o in objs if o]  # a log line in brackets opens an empty one


CUBE_GML = ("[ (0,0,0) (1,0,0) (1,1,0) (0,1,0) (0,0,1) (1,0,1) (1,1,1) (0,1,1) ] "
            "[ [0 2 1] [0 3 2] [4 5 6] [4 6 7] [0 1 5] [0 5 4] [3 7 6] [3 6 2] [0 4 7] [0 7 3] [1 2 6] [1 6 5] ] ")


def prove_prusa(check, run):
    """PrusaSlicer's controls, for STL and for 3MF: a closed box reads as one manifold part of
    its volume, an open box as not manifold; a 3MF of a 2 mm and a 1 mm cube (written by gmlrun,
    `run` being the test's runner) as two manifold objects of 8 and 1 mm3."""
    if not check(shutil.which("prusa-slicer") is not None, "oracle: PrusaSlicer is installed"):
        return False
    with tempfile.TemporaryDirectory() as d:
        good, opened = os.path.join(d, "good.stl"), os.path.join(d, "open.stl")
        write_stl(good, *box((0, 0, 0), (10, 10, 4)))
        ov, of = box((0, 0, 0), (10, 10, 10))
        write_stl(opened, ov, of[:-1])
        g, o = prusa_objects(good), prusa_objects(opened)
        ok = check(len(g) == 1 and g[0].get("manifold") == "yes" and g[0].get("number_of_parts") == "1"
                   and abs(float(g[0].get("volume", "nan")) - 400) < 1e-2 and all(x.get("manifold") != "yes" for x in o),
                   "oracle control: PrusaSlicer reads a closed STL box as one manifold part of 400 mm3, and an open one "
                   "not as manifold (it refuses to load it)", str((g, o)))
        rc, so, se = run(["-o", d, "-e", CUBE_GML + "meshfrom !c "
                          "[ [ \"big\" :c 2 scale ] [ \"small\" :c (5,0,0) translate ] ] outdir \"/ctl.3mf\" concat savescene "
                          + CUBE_GML.replace("[1 6 5] ]", "]") + "meshfrom outdir \"/open.3mf\" concat savemesh"])
        if not check(rc == 0, "oracle control: gmlrun writes the control 3MFs", so + se):
            return False
        objs, op = prusa_objects(os.path.join(d, "ctl.3mf")), prusa_objects(os.path.join(d, "open.3mf"))
        vols = sorted(float(x.get("volume", "nan")) for x in objs)
        ok &= check(len(objs) == 2 and all(x.get("manifold") == "yes" for x in objs) and abs(vols[0] - 1) < 1e-3
                    and abs(vols[1] - 8) < 1e-3 and len(op) == 1 and op[0].get("manifold") == "no",
                    "oracle control: PrusaSlicer reads a 3MF of two cubes as manifold objects of 1 and 8 mm3, an open "
                    "cube's as not manifold", str((objs, op)))
    return ok


def check_3mf(check, name, path, parts, manifold=True):
    """The frame's 3MF against the report's parts: one object per part, each manifold (unless the
    joints are overlapping prisms), with the report's volume within 0.5 % and its triangle count."""
    objs = prusa_objects(path)
    check(len(objs) == len(parts), "%s: PrusaSlicer sees %d objects in the 3MF (%d)" % (name, len(parts), len(objs)))
    if manifold:
        check(all(o.get("manifold") == "yes" for o in objs), "%s: each 3MF object is manifold" % name, str(objs))
    for o, part in zip(objs, parts):
        v, want = float(o.get("volume", "nan")), part["volume_mm3"]
        if manifold:
            check(abs(v - want) <= 0.005 * want, "%s: 3MF %s volume %.1f mm3 vs the report's %.1f (%.4f %%)"
                  % (name, part["name"], v, want, 100 * abs(v - want) / want))
        check(o.get("number_of_facets") == str(part["triangles"]), "%s: 3MF %s has the report's %s triangles"
              % (name, part["name"], part["triangles"]), str(o))
