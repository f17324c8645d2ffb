# test_label.py: -D label=TEXT (issue 21.2) on the amphora: both halves carry it, each is still
# one manifold part (PrusaSlicer, proved on its control first) and a valid manifold with its
# pins (Manifold, proved first); the label adds volume only outside the box, on the front face;
# STEM_label.png shows dark ink where the text is, far more than round it, and so does the
# preview's close-up in its bottom right corner (framed; without a label the corner is the
# whole view's, the control); text the
# font lacks, or too long, is refused with one line and exit status 2.
import json
import os
import tempfile

import numpy as np

import oracle
from common import ROOT, run, check, finish
from pngread import read_png

why = oracle.manifold_missing()
man_ok = check(why is None, "Manifold is installed for the oracle", why or "") and oracle.prove_manifold(check)

with tempfile.TemporaryDirectory() as d:
    prusa_ok = oracle.prove_prusa(check, run)
    out = os.path.join(d, "lab")
    rc, so, se = run(["scripts/octet_truss.gml", "-o", out, "-q", "-D", "label=1998.123.4"], cwd=ROOT, timeout=1200)
    check(rc == 0 and not se.strip(), "the amphora frames with a label, no warning", so + se)
    if rc != 0:
        finish()
    rep = json.load(open(os.path.join(out, "amphora_report.json")))
    lab = rep["label"]
    for h in ("base", "summit"):
        check(lab[h]["placed"] and lab[h]["text"] == "1998.123.4" and lab[h]["height_mm"] == 5 and lab[h]["posts"] >= 2,
              "the %s carries the label, 5 mm tall, on %d posts" % (h, lab[h].get("posts", 0)), json.dumps(lab[h]))
    files = [os.path.join(out, "amphora_%s.stl" % h) for h in ("base", "summit")]
    if prusa_ok:
        for f in files:
            info = (oracle.prusa_objects(f) or [{}])[0]
            check(info.get("manifold") == "yes" and info.get("number_of_parts") == "1",
                  "prusa-slicer: %s with its label is one manifold part" % os.path.basename(f), repr(info))
    if man_ok:
        ans = oracle.manifold([{"volume": f} for f in files] + [{"intersect": files}])
        check(all(a["status"] == "NoError" for a in ans) and ans[2]["volume"] <= 1e-3,
              "Manifold: both labelled halves are valid and do not overlap", json.dumps(ans))
    # the label stands out of the front face (the box's -y side), nowhere else
    v, f = oracle.read_stl(files[0])
    out0 = os.path.join(d, "nolab")
    rc0, so0, se0 = run(["scripts/octet_truss.gml", "-o", out0, "-q"], cwd=ROOT, timeout=1200)
    v0, _ = oracle.read_stl(os.path.join(out0, "amphora_base.stl"))
    lo0, hi0 = v0.min(axis=0), v0.max(axis=0)
    lo1, hi1 = v.min(axis=0), v.max(axis=0)
    proud = lab["base"]["proud_mm"] + lab["base"]["stroke_radius_mm"]
    check(np.allclose(hi0, hi1, atol=1e-4) and np.allclose(lo0[[0, 2]], lo1[[0, 2]], atol=1e-4)
          and abs((lo0[1] - lo1[1]) - (proud - 0.75)) < 0.05,
          "the label reaches %.2f mm out of the front face and changes the box nowhere else" % proud,
          "%s %s / %s %s" % (lo0, hi0, lo1, hi1))
    # the close-up: dark ink in the text's band, the lattice's colour round it
    png = os.path.join(out, "amphora_label.png")
    check(os.path.exists(png), "the run wrote amphora_label.png")
    if os.path.exists(png):
        img = np.asarray(read_png(png), dtype=float)[:, :, :3]
        h, w = img.shape[:2]
        dark = img.sum(axis=2) < 200
        band = dark[int(h * 0.4):int(h * 0.6), int(w * 0.25):int(w * 0.75)].mean()
        rest = dark[:int(h * 0.25)].mean()
        # (the lattice's shadows are dark too: the text's band must be far darker than the rest)
        check(band > 0.1 and band > 3 * rest, "the close-up has ink in the text's band (%.2f dark) against %.3f above it" % (band, rest))

    # the preview: its inset (360 x 120 px, 8 px from the bottom right corner, in a 2 px frame)
    # shows the text's ink in its middle band; the run without a label has no frame there
    def corner(path):
        img = read_png(path).astype(int)
        h, w = img.shape[:2]
        x0, y0 = w - 360 - 8, h - 120 - 8
        frame = img[y0 - 2:y0, x0:x0 + 360].reshape(-1, 3)
        inset = img[y0:y0 + 120, x0:x0 + 360]
        return (np.abs(frame - 40).max(axis=1) == 0).mean(), inset
    framed, inset = corner(os.path.join(out, "amphora_preview.png"))
    framed0, _ = corner(os.path.join(out0, "amphora_preview.png"))
    dark = inset.sum(axis=2) < 200
    band, top = dark[40:80, 60:300].mean(), dark[:25].mean()
    check(framed == 1 and framed0 < 0.5 and band > 0.1 and band > 3 * top,
          "the preview's corner shows the label close up (framed %.2f, without a label %.2f; ink %.2f in the text's band against %.3f above it)"
          % (framed, framed0, band, top))

    for bad, what in (("label=1998-12", "label must be"), ("label=" + "9" * 61, "label must be")):
        rc, so, se = run(["scripts/octet_truss.gml", "-o", os.path.join(d, "bad"), "-D", bad], cwd=ROOT, timeout=60)
        lines = [l for l in se.splitlines() if l.strip()]
        check(rc == 2 and len(lines) == 1 and what in lines[0], "-D %s: exit 2, one line" % bad[:20], "%d %r" % (rc, se))
    rc, so, se = run(["scripts/octet_truss.gml", "-o", os.path.join(d, "long"), "-q", "-D", "label=" + "W" * 40], cwd=ROOT, timeout=1200)
    check(rc == 0 and "no label: the text is" in se, "a label longer than the face is left out with a warning", se)

finish()
