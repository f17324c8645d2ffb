# test_halves.py: the amphora's two halves meet at the parting plane and do not overlap
# (issue 15): the report says halves_overlap_mm3 = 0 and past_plane_mm <= 0.01, the STL files
# written agree (read here, not through gmlrun), and PrusaSlicer finds each solidified half one
# manifold part. Each outside oracle first proves itself on a control case.
import json
import os
import shutil
import struct
import subprocess
import tempfile

from common import ROOT, run, check, finish

TOL = 0.01  # mm: how far a half may reach past the plane


def read_stl(path):
    """The triangles of a binary STL as a list of 9-tuples."""
    with open(path, "rb") as f:
        data = f.read()
    n = struct.unpack_from("<I", data, 80)[0]
    return [struct.unpack_from("<12f", data, 84 + 50 * i)[3:] for i in range(n)]


def write_stl(path, tris):
    with open(path, "wb") as f:
        f.write(b"\0" * 80 + struct.pack("<I", len(tris)))
        for t in tris:
            f.write(struct.pack("<12fH", 0, 0, 0, *t, 0))


def reach(tris, point, normal):
    """The largest signed distance of a vertex past the plane, along the normal."""
    return max((t[3 * k] - point[0]) * normal[0] + (t[3 * k + 1] - point[1]) * normal[1] +
               (t[3 * k + 2] - point[2]) * normal[2] for t in tris for k in range(3))


def box(lo, hi):
    """A closed box as 12 outward triangles."""
    c = [(x, y, z) for z in (lo[2], hi[2]) for y in (lo[1], hi[1]) for x in (lo[0], hi[0])]
    faces = [(0, 2, 1), (1, 2, 3), (4, 5, 6), (5, 7, 6), (0, 1, 4), (1, 5, 4),
             (2, 6, 3), (3, 6, 7), (0, 4, 2), (2, 4, 6), (1, 3, 5), (3, 7, 5)]
    return [c[a] + c[b] + c[d] for a, b, d in faces]


def prusa_info(path):
    p = subprocess.run(["prusa-slicer", "--info", path], capture_output=True, text=True, timeout=900)
    info = {}
    for line in p.stdout.splitlines():
        if "=" in line:
            k, v = line.split("=", 1)
            info[k.strip()] = v.strip()
    return info


with tempfile.TemporaryDirectory() as d:
    # --- the STL oracle's control: a box from z = 0 to 2 reaches 1 past the plane z = 1
    ctrl = box((0, 0, 0), (1, 1, 2))
    write_stl(os.path.join(d, "ctrl.stl"), ctrl)
    back = read_stl(os.path.join(d, "ctrl.stl"))
    check(len(back) == 12 and abs(reach(back, (0, 0, 1), (0, 0, 1)) - 1) < 1e-6
          and abs(reach(back, (0, 0, 1), (0, 0, -1)) - 1) < 1e-6,
          "control: the STL reader measures a box reaching 1 mm past a plane")

    # --- PrusaSlicer's control: an open box is not manifold, two boxes are two parts
    have_prusa = shutil.which("prusa-slicer") is not None
    if have_prusa:
        write_stl(os.path.join(d, "open.stl"), ctrl[:-1])
        write_stl(os.path.join(d, "two.stl"), box((0, 0, 0), (1, 1, 1)) + box((3, 0, 0), (4, 1, 1)))
        oi, ti = prusa_info(os.path.join(d, "open.stl")), prusa_info(os.path.join(d, "two.stl"))
        prusa_ok = oi.get("manifold") == "no" and ti.get("manifold") == "yes" and ti.get("number_of_parts") == "2"
        check(prusa_ok, "control: prusa-slicer --info finds an open box non-manifold and two boxes two parts",
              repr((oi, ti)))
    else:
        print("skip prusa-slicer checks: prusa-slicer not installed")
        prusa_ok = False

    # --- the whole check's control: with the cut switched off (clipmesh a no-op), the summit's
    # in-plane struts reach one radius (0.75 mm) below the plane, and both the report and the
    # STL oracle must see it
    out = os.path.join(d, "nocut")
    rc, so, se = run(["-e", "/clipmesh { pop << /unchanged true >> } def", "scripts/octet_truss.gml", "-D", "pins=0", "-o", out],
                     cwd=ROOT, timeout=900)
    if rc == 0:
        rep = json.load(open(os.path.join(out, "amphora_report.json")))
        p, n = rep["split"]["point"], rep["split"]["normal"]
        summit = [q for q in rep["parts"] if q["name"] == "summit"][0]
        past = reach(read_stl(summit["file"]), p, [-c for c in n])
        check(rep["halves_overlap_mm3"] > 100 and abs(summit["past_plane_mm"] - 0.75) < 1e-6 and abs(past - 0.75) < 1e-3
              and "HALVES OVERLAP" in so,
              "control: without the cut the report, the table and the STL oracle all see the summit 0.75 mm past the plane",
              "%s mm3, %s mm, STL %s mm\n%s" % (rep["halves_overlap_mm3"], summit["past_plane_mm"], past, so))
    else:
        check(False, "control: the amphora frames with the cut switched off", so + se)

    for joints in ("solidify", "prism"):
        out = os.path.join(d, joints)
        # without registration pins, which stand past the plane in their sockets (test_pins)
        rc, so, se = run(["scripts/octet_truss.gml", "-D", "joints=" + joints, "-D", "pins=0", "-o", out],
                         cwd=ROOT, timeout=900)
        check(rc == 0, "the amphora frames with joints=%s" % joints, so + se)
        if rc != 0:
            continue
        rep = json.load(open(os.path.join(out, "amphora_report.json")))
        p, n = rep["split"]["point"], rep["split"]["normal"]
        check(rep.get("halves_overlap_mm3") == 0, "%s: the report's halves_overlap_mm3 is 0" % joints,
              str(rep.get("halves_overlap_mm3")))
        check(rep["clearance_guaranteed"] is True, "%s: the clearance is still certified" % joints)
        check("OVERLAP" not in so, "%s: the table says nothing of an overlap" % joints, so)
        for part in rep["parts"]:
            name = part["name"]
            out_n = n if name == "base" else [-c for c in n]  # towards the other half
            check(0 <= part.get("past_plane_mm", 1e9) <= TOL and part.get("past_plane_mm3") == 0,
                  "%s %s: the report has it reach no more than %.2f mm past the plane" % (joints, name, TOL),
                  "%s mm, %s mm3" % (part.get("past_plane_mm"), part.get("past_plane_mm3")))
            tris = read_stl(part["file"])
            past = reach(tris, p, out_n)
            # the STL stores float32: a vertex on the plane is off by up to a float's rounding
            check(past <= TOL, "%s %s: no vertex of the STL is more than %.2f mm past the plane" % (joints, name, TOL),
                  "%.6f mm" % past)
            # ... and the half still comes up to the plane (nothing was cut away above it)
            check(past >= -TOL,
                  "%s %s: the half still reaches the plane" % (joints, name))
            if prusa_ok:
                info = prusa_info(part["file"])
                check(info.get("manifold") == "yes", "%s %s: prusa-slicer finds it manifold" % (joints, name), repr(info))
                if joints == "solidify":
                    check(info.get("number_of_parts") == "1", "%s %s: prusa-slicer finds one part" % (joints, name),
                          repr(info))

finish()
