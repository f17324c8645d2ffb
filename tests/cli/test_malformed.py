#!/usr/bin/env python3
"""test_malformed.py: every file in tests/malformed/ (see make_corpus.py there), and every bad
parameter, run through `gmlrun scripts/octet_truss.gml FILE -o TMPDIR`, must give exit status 2,
ONE line on stderr naming the file (or the parameter) and the problem, and nothing in TMPDIR."""
import os
import re
import struct
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from common import ROOT, check, finish, run  # noqa: E402

sys.path.insert(0, os.path.join(ROOT, "tests", "malformed"))
from make_corpus import CASES  # noqa: E402

OCTET = os.path.join(ROOT, "scripts", "octet_truss.gml")
CORPUS = os.path.join(ROOT, "tests", "malformed")


def refused(args, names, problem, what):
    """Runs the octet script with args into a fresh folder; checks exit 2, one line naming
    `names` (each a substring) and matching `problem`, and an empty output folder."""
    with tempfile.TemporaryDirectory() as out:
        rc, so, se = run([OCTET] + args + ["-o", out], timeout=120)
        lines = [l for l in se.splitlines() if l.strip()]
        left = os.listdir(out)
        ok = (rc == 2 and len(lines) == 1 and all(n in lines[0] for n in names)
              and re.search(problem, lines[0]) is not None and not left)
        check(ok, what, "exit %d, stderr %r, written %r" % (rc, se, left))
        return ok


# ---- every malformed file, by class
files = [name for name, _, _ in CASES]
check(all(os.path.isfile(os.path.join(CORPUS, n)) for n in files),
      "the corpus has every case of make_corpus.py (re-run it after editing CASES)")
for name, _, problem in CASES:
    path = os.path.join(CORPUS, name)
    refused([path], ["'" + path + "'", "loadmesh"], problem, "malformed input %s is refused" % name)

# Every class the issue lists has at least one case.
classes = {
    "truncated binary STL": "stl_truncated_binary", "STL count past the file": "stl_count_exceeds",
    "OBJ out-of-range index": "obj_index_out_of_range", "OBJ negative index": "obj_index_negative",
    "OBJ zero index": "obj_index_zero", "NaN": "_nan.", "infinite": "_inf", "empty file": "empty.",
    "garbage bytes": "garbage.", "broken PLY header": "ply_no_end_header", "glTF bad JSON": "gltf_bad_json",
    "glTF bad buffer": "gltf_buffer_", "1e300": "_1e300.", "no triangles": "_no_triangles.",
}
for cls, key in classes.items():
    check(any(key in n for n in files), "the corpus covers: " + cls)
for ext in ("stl", "obj", "ply", "off", "gltf", "glb"):
    check("garbage." + ext in files and "empty." + ext in files, "empty and garbage files for ." + ext)

# ---- a glTF whose buffer URI climbs out of its folder to a file that exists is refused
with tempfile.TemporaryDirectory() as d:
    os.makedirs(os.path.join(d, "scan"))
    with open(os.path.join(d, "secret.bin"), "wb") as f:
        f.write(bytes(36))
    src = {n: data for n, data, _ in CASES}["gltf_uri_escapes_folder.gltf"]
    g = os.path.join(d, "scan", "climb.gltf")
    with open(g, "wb") as f:
        f.write(src.replace(b"../../../../../../../../etc/hostname", b"../secret.bin"))
    refused([g], ["'" + g + "'"], r"secret\.bin', outside the glTF file's folder", "a glTF buffer uri '../secret.bin' is refused")
    # the same buffer beside the file loads (the refusal is about the place, not the data)
    with open(os.path.join(d, "scan", "tri.bin"), "wb") as f:
        f.write(struct.pack("<9f", 0, 0, 0, 10, 0, 0, 0, 10, 0))
    with open(os.path.join(d, "scan", "ok.gltf"), "wb") as f:
        f.write(src.replace(b"../../../../../../../../etc/hostname", b"tri.bin"))
    rc, so, se = run(["-e", '"%s" loadmesh ==' % os.path.join(d, "scan", "ok.gltf"), "-I", d])
    check(rc == 0 and "-mesh:1 tris-" in so, "a glTF buffer beside the file loads", so + se)

# ---- bad parameters: refused before anything is written
PARAMS = [
    ("radius=0", "radius"), ("radius=-1", "radius"), ("sides=2", "sides"), ("sides=65", "sides"),
    ("cell=0", "cell"), ("cell=-3", "cell"), ("clearance=-1", "clearance"), ("margin=-1", "margin"),
]
for d, name in PARAMS:
    refused(["-D", d], ["-D " + name + "="], r"must be", "-D %s is refused" % d)

# A lattice over --max-struts is refused by clip before carving or meshing, saying what to change.
refused(["--max-struts", "100"], ["100", "--max-struts", "-D cell="], r"would have [0-9,]+ struts, over the limit of 100",
        "a lattice over --max-struts is refused before any work")

# Refused by frame.gml before the rays are made: an astronomically large lattice (it would
# overflow the operand stack), and a fractional number of sides.
refused(["-D", "cell=0.001"], ["-D cell="], r"would have [0-9]+ struts, over the limit", "a cell so small the lattice is astronomically large is refused")
refused(["-D", "sides=3.5"], ["-D sides="], r"whole number", "-D sides=3.5 is refused")

finish()
