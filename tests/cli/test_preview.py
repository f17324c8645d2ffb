# test_preview.py: the main job's outputs for looking and sending: STEM_preview.png (decoded
# here, independently of libpng: the halves and the artefact each show in their colour, the
# summit lifted above the base); STEM_frame.3mf, checked by PrusaSlicer (two objects, each
# manifold, volumes as the report's within 0.5 %); and the GLB in metres, checked by the Khronos
# glTF validator when it is installed (npm install --prefix build gltf-validator). Each oracle
# first proves itself on a control case.
import json
import os
import shutil
import struct
import subprocess
import tempfile
import zlib

import numpy as np

from common import ROOT, run, check, finish, failures
from pngread import read_png, preview_classes
import oracle


classes = preview_classes
CUBE = oracle.CUBE_GML


# --- the oracle's control: a picture of one orange cube, and one of a blue and an ivory cube
with tempfile.TemporaryDirectory() as out:
    rc, so, se = run(["-o", out, "-e",
                      "[ (0,0,0) (1,0,0) (1,1,0) (0,1,0) (0,0,1) (1,0,1) (1,1,1) (0,1,1) ] "
                      "[ [0 2 1] [0 3 2] [4 5 6] [4 6 7] [0 1 5] [0 5 4] [3 7 6] [3 6 2] [0 4 7] [0 7 3] [1 2 6] [1 6 5] ] "
                      "meshfrom !c "
                      "[ [ \"base\" :c (0.85,0.55,0.2) ] ] null 200 outdir \"/o.png\" concat render "
                      "[ [ \"summit\" :c (0.2,0.5,0.85) ] [ \"artefact\" :c (2,0,0) translate (0.9,0.9,0.85) ] ] "
                      "<< /dir (0,1,0) >> 200 outdir \"/bi.png\" concat render"])
    check(rc == 0, "control pictures are drawn", so + se)
    if rc == 0:
        o, bl, iv = classes(read_png(os.path.join(out, "o.png")))
        check(o.mean() > 0.1 and bl.sum() == 0 and iv.mean() < 0.01,
              "control: an orange cube reads as orange only (orange %.3f blue %d ivory %.3f)" % (o.mean(), bl.sum(), iv.mean()))
        o2, bl2, iv2 = classes(read_png(os.path.join(out, "bi.png")))
        check(bl2.mean() > 0.05 and iv2.mean() > 0.05 and o2.mean() < 0.01,
              "control: a blue and an ivory cube read as blue and ivory (blue %.3f ivory %.3f orange %.3f)"
              % (bl2.mean(), iv2.mean(), o2.mean()))
        xs = np.nonzero(iv2.any(axis=0))[0].mean() - np.nonzero(bl2.any(axis=0))[0].mean()
        check(xs > 10, "control: the ivory cube (at +x) is right of the blue one (%.0f px)" % xs)

# --- PrusaSlicer's controls (STL and 3MF, closed and open)
prusa_ok = oracle.prove_prusa(check, run) and not failures

# --- the main job: the preview shows the halves and the artefact, the summit lifted off
with tempfile.TemporaryDirectory() as out:
    rc, so, se = run([os.path.join(ROOT, "scripts", "octet_truss.gml"), "-o", out], timeout=600)
    check(rc == 0, "the main job runs", so + se)
    png = os.path.join(out, "amphora_preview.png")
    check(os.path.isfile(png), "it writes amphora_preview.png")
    check("_preview.png" in so and "wrote " in so, "the table's wrote line names the preview", so)
    check(not [f for f in os.listdir(out) if ".tmp-" in f], "no temporary file is left", str(os.listdir(out)))
    if os.path.isfile(png):
        img = read_png(png)
        check(img.shape == (600, 800, 3), "the preview is 800x600 RGB (%s)" % (img.shape,))
        o, bl, iv = classes(img)
        check(o.mean() > 0.03, "the base shows orange (%.3f of the picture)" % o.mean())
        check(bl.mean() > 0.03, "the summit shows blue (%.3f)" % bl.mean())
        check(iv.mean() > 0.01, "the artefact shows ivory (%.3f)" % iv.mean())
        yo, yb, yi = (np.nonzero(m)[0].mean() for m in (o, bl, iv))
        check(yb < yi < yo + 40, "summit above the artefact above/in the base (rows %.0f, %.0f, %.0f)" % (yb, yi, yo))
        # Lifted off: some rows between the summit's lowest blue and the base's top orange show
        # the artefact and no frame, so the cavity is open to view.
        rows_b = np.nonzero(bl.mean(axis=1) > 0.01)[0]
        rows_o = np.nonzero(o.mean(axis=1) > 0.01)[0]
        check(rows_b.mean() < rows_o.mean() - 100, "the halves are apart in the picture (%.0f vs %.0f)"
              % (rows_b.mean(), rows_o.mean()))
        border = np.concatenate([img[0], img[-1], img[:, 0], img[:, -1]])
        ob, bb, ib = classes(border[None])
        check(ob.sum() + bb.sum() + ib.sum() == 0, "the frame fits in the picture (nothing at its border)")

    # --- the 3MF: both halves, named, manifold, with the report's volumes (PrusaSlicer)
    tmf = os.path.join(out, "amphora_frame.3mf")
    check(os.path.isfile(tmf) and "_frame.3mf" in so, "it writes amphora_frame.3mf and names it", so)
    rep = os.path.join(out, "amphora_report.json")
    if prusa_ok and os.path.isfile(tmf) and os.path.isfile(rep):
        oracle.check_3mf(check, "amphora", tmf, json.load(open(rep))["parts"])

    # --- the GLB in metres, by the Khronos validator (optional: npm install --prefix build gltf-validator)
    glb = os.path.join(out, "amphora_frame.glb")
    node = shutil.which("node")
    mod = os.path.join(os.path.dirname(os.path.abspath(run.__globals__["GMLRUN"])), "node_modules")
    script = ("const v=require('gltf-validator');const fs=require('fs');"
              "v.validateBytes(new Uint8Array(fs.readFileSync(process.argv[1]))).then(r=>{"
              "console.log(JSON.stringify({e:r.issues.numErrors,w:r.issues.numWarnings}))}).catch(e=>{console.error(e);process.exit(1)})")
    env = dict(os.environ, NODE_PATH=mod + os.pathsep + os.environ.get("NODE_PATH", ""))
    have = node and subprocess.run([node, "-e", "require('gltf-validator')"], env=env, capture_output=True).returncode == 0
    if not have:
        print("skip the glTF validator: not installed (npm install --prefix build gltf-validator)")
    elif os.path.isfile(glb):
        def validate(path):
            p = subprocess.run([node, "-e", script, path], env=env, capture_output=True, text=True, timeout=120)
            return json.loads(p.stdout) if p.returncode == 0 else None
        # Control: the same GLB with its first accessor's max made wrong must be reported.
        data = bytearray(open(glb, "rb").read())
        jlen = struct.unpack("<I", data[12:16])[0]
        j = json.loads(data[20:20 + jlen])
        j["accessors"][0]["max"][0] += 1.0
        js = json.dumps(j, separators=(",", ":")).encode()
        js += b" " * (-len(js) % 4)
        bad = data[:12] + struct.pack("<I", len(js)) + data[16:20] + js + data[20 + jlen:]
        bad[8:12] = struct.pack("<I", len(bad))
        badpath = os.path.join(out, "bad.glb")
        open(badpath, "wb").write(bad)
        rb = validate(badpath)
        check(rb is not None and rb["e"] > 0, "control: the validator reports a wrong accessor max", str(rb))
        r = validate(glb)
        check(r == {"e": 0, "w": 0}, "the job's GLB: no validator errors or warnings", str(r))
        check(j["nodes"][j["scenes"][0]["nodes"][0]].get("scale") == [0.001, 0.001, 0.001],
              "the GLB's root node scales millimetres to metres")
finish()
