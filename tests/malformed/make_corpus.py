#!/usr/bin/env python3
"""make_corpus.py: writes the malformed-input corpus beside this file.

Each case is a small mesh file that gmlrun must refuse with exit status 2, a one-line message
naming the file and the problem, and nothing written. CASES pairs every file with a regular
expression that the message must match; tests/cli/test_malformed.py runs them. Run this script
again after changing CASES (the files are checked in, so the tests do not depend on it).

    python3 tests/malformed/make_corpus.py
"""
import json
import os
import random
import struct

HERE = os.path.dirname(os.path.abspath(__file__))

TRI = [(0.0, 0.0, 0.0), (10.0, 0.0, 0.0), (0.0, 10.0, 0.0)]


def stl_binary(tris, count=None, cut=None):
    """Binary STL of the given triangles; count overrides the header's count; cut truncates."""
    b = bytearray(b"binary stl from make_corpus.py".ljust(80, b" "))
    b += struct.pack("<I", len(tris) if count is None else count)
    for t in tris:
        b += struct.pack("<3f", 0, 0, 1)
        for p in t:
            b += struct.pack("<3f", *p)
        b += b"\0\0"
    return bytes(b[:cut] if cut is not None else b)


def tetra_tris(scale=10.0):
    p = [(0, 0, 0), (scale, 0, 0), (0, scale, 0), (0, 0, scale)]
    return [(p[0], p[2], p[1]), (p[0], p[1], p[3]), (p[1], p[2], p[3]), (p[0], p[3], p[2])]


def obj(verts, faces):
    s = "".join("v %s %s %s\n" % v for v in verts)
    s += "".join("f " + " ".join(str(i) for i in f) + "\n" for f in faces)
    return s.encode()


def ply_ascii(header_lines, body):
    return ("\n".join(header_lines) + "\n" + body).encode()


def gltf(buffer, accessors_count=3):
    """A one-triangle glTF whose single buffer is `buffer` (a dict)."""
    return json.dumps({
        "asset": {"version": "2.0"},
        "scene": 0, "scenes": [{"nodes": [0]}], "nodes": [{"mesh": 0}],
        "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}],
        "accessors": [{"bufferView": 0, "componentType": 5126, "count": accessors_count, "type": "VEC3",
                       "min": [0, 0, 0], "max": [10, 10, 0]}],
        "bufferViews": [{"buffer": 0, "byteOffset": 0, "byteLength": 36}],
        "buffers": [buffer],
    }, indent=1).encode()


def garbage(seed, n=512):
    r = random.Random(seed)
    return bytes(r.randrange(256) for _ in range(n))


TETRA_V = [(0, 0, 0), (10, 0, 0), (0, 10, 0), (0, 0, 10)]
PLY_HEAD = ["ply", "format ascii 1.0", "element vertex 3", "property float x", "property float y",
            "property float z", "element face 1", "property list uchar int vertex_indices", "end_header"]
PLY_BODY = "0 0 0\n10 0 0\n0 10 0\n3 0 1 2\n"

# (file name, contents, regular expression the one-line message must match after the file name)
CASES = [
    # STL
    ("stl_truncated_binary.stl", stl_binary(tetra_tris(), cut=84 + 50 * 2 + 17), r"truncat|size|bytes"),
    ("stl_count_exceeds_file.stl", stl_binary(tetra_tris(), count=1000000), r"truncat|size|bytes|count"),
    ("stl_nan.stl", stl_binary([[(float("nan"), 0, 0), (10, 0, 0), (0, 10, 0)]] + tetra_tris()), r"finite|NaN|nan"),
    ("stl_infinite.stl", stl_binary([[(float("inf"), 0, 0), (10, 0, 0), (0, 10, 0)]] + tetra_tris()), r"finite|inf"),
    ("stl_1e300.stl", b"solid big\nfacet normal 0 0 1\nouter loop\nvertex 1e300 0 0\nvertex 10 0 0\n"
                      b"vertex 0 10 0\nendloop\nendfacet\nendsolid big\n", r"coordinate|large|finite|1e\+?300"),
    ("stl_no_triangles.stl", b"solid empty\nendsolid empty\n", r"no triangle|triangles"),
    ("stl_header_only.stl", stl_binary([], count=0), r"no triangle|triangles"),
    # OBJ
    ("obj_index_out_of_range.obj", obj(TETRA_V, [(1, 2, 3), (1, 2, 9)]), r"vertex 9|out of range|only 4"),
    ("obj_index_negative_past_start.obj", obj(TETRA_V, [(-1, -2, -3), (-1, -2, -9)]), r"-9|before the first|out of range"),
    ("obj_index_zero.obj", obj(TETRA_V, [(1, 2, 3), (0, 1, 2)]), r"index 0|zero|0 "),
    ("obj_nan.obj", obj([("nan", 0, 0)] + TETRA_V[1:], [(1, 2, 3), (2, 3, 4)]), r"finite|nan|NaN"),
    ("obj_infinite.obj", obj([("-inf", 0, 0)] + TETRA_V[1:], [(1, 2, 3), (2, 3, 4)]), r"finite|inf"),
    ("obj_1e300.obj", obj([("1e300", 0, 0)] + TETRA_V[1:], [(1, 2, 3), (2, 3, 4)]), r"coordinate|large|1e\+?300"),
    ("obj_no_triangles.obj", obj(TETRA_V, []), r"no triangle|triangles"),
    ("obj_degenerate_only.obj", obj(TETRA_V, [(1, 1, 2), (3, 3, 3)]), r"no triangle|triangles|degenerate"),
    # PLY
    ("ply_no_end_header.ply", ply_ascii(PLY_HEAD[:-1], PLY_BODY), r"no .end_header. before the data"),
    ("ply_bad_format.ply", ply_ascii(["ply", "format utf8 9.0"] + PLY_HEAD[2:], PLY_BODY), r"format"),
    ("ply_bad_property_type.ply", ply_ascii(PLY_HEAD[:3] + ["property quaternion x"] + PLY_HEAD[4:], PLY_BODY),
     r"type|property"),
    ("ply_no_magic.ply", ply_ascii(["plx"] + PLY_HEAD[1:], PLY_BODY), r"PLY|ply|magic"),
    ("ply_vertex_count_exceeds_file.ply", ply_ascii(PLY_HEAD[:2] + ["element vertex 1000000"] + PLY_HEAD[3:], PLY_BODY),
     r"truncat|end|vertex|expected|count"),
    ("ply_binary_truncated.ply", ("\n".join(["ply", "format binary_little_endian 1.0"] + PLY_HEAD[2:]) + "\n").encode()
     + struct.pack("<9f", 0, 0, 0, 10, 0, 0, 0, 10, 0)[:20], r"truncat|end|bytes"),
    ("ply_1e300.ply", ply_ascii(PLY_HEAD, "1e300 0 0\n10 0 0\n0 10 0\n3 0 1 2\n"), r"coordinate|large|1e\+?300"),
    ("ply_nan.ply", ply_ascii(PLY_HEAD, "nan 0 0\n10 0 0\n0 10 0\n3 0 1 2\n"), r"finite|nan|NaN|number"),
    # OFF
    ("off_inf.off", b"OFF\n3 1 0\ninf 0 0\n10 0 0\n0 10 0\n3 0 1 2\n", r"finite|inf|number"),
    ("off_index_out_of_range.off", b"OFF\n3 1 0\n0 0 0\n10 0 0\n0 10 0\n3 0 1 7\n", r"vertex 7|out of range|index"),
    ("off_counts_exceed_file.off", b"OFF\n3000 1000 0\n0 0 0\n10 0 0\n", r"truncat|end|expected|count"),
    ("off_no_triangles.off", b"OFF\n3 0 0\n0 0 0\n10 0 0\n0 10 0\n", r"no triangle|triangles"),
    # glTF / GLB
    ("gltf_bad_json.gltf", b'{"asset": {"version": "2.0"}, "meshes": [ {"primitives": [}', r"JSON|json|parse|malformed"),
    ("gltf_buffer_wrong_length.gltf",
     gltf({"byteLength": 400, "uri": "data:application/octet-stream;base64,AAAAAAAAAAAAAAAA"}),
     r"buffer|length|size"),
    ("gltf_buffer_missing_uri.gltf", gltf({"byteLength": 36}), r"buffer|uri"),
    ("gltf_buffer_bad_base64.gltf",
     gltf({"byteLength": 36, "uri": "data:application/octet-stream;base64,@@@@not base64 at all!!"}),
     r"buffer|base64|uri|decode"),
    ("gltf_uri_escapes_folder.gltf", gltf({"byteLength": 36, "uri": "../../../../../../../../etc/hostname"}),
     r"outside the glTF file's folder"),
    ("glb_truncated.glb", b"glTF" + struct.pack("<II", 2, 4000) + struct.pack("<I", 60) + b"JSON" + b"{\"asset\":", r"truncat|GLB"),
    # empty files and garbage bytes, one per extension
] + [("empty." + ext, b"", r"empty|no triangle|not a|malformed|truncat") for ext in ("stl", "obj", "ply", "off", "gltf", "glb")] + [
    ("garbage." + ext, garbage(i), r"not a|malformed|no triangle|header|truncat|magic|invalid|JSON|json|number")
    for i, ext in enumerate(("stl", "obj", "ply", "off", "gltf", "glb"))
]


def main():
    names = set()
    for name, data, _ in CASES:
        assert name not in names, name
        names.add(name)
        with open(os.path.join(HERE, name), "wb") as f:
            f.write(data)
    stale = [f for f in os.listdir(HERE) if f not in names and f not in ("make_corpus.py", "README.md", "__pycache__")]
    for f in stale:
        os.remove(os.path.join(HERE, f))
    print("wrote %d files to %s%s" % (len(CASES), HERE, (", removed " + " ".join(stale)) if stale else ""))


if __name__ == "__main__":
    main()
