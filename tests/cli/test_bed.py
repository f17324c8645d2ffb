# test_bed.py: -D bed=XxYxZ (issue 21.5) on the amphora: a half larger than the bed is cut into
# pieces; measured on the STL files, every piece fits the bed (turned square to it any way), is
# one manifold part (PrusaSlicer) and a valid manifold (Manifold), the pieces of a half assembled
# do not overlap (Manifold: each pair's intersection 0), and the pins of a cut seat one way: the
# upper piece turned a half turn about the cut's normal meets the lower piece's pins. Each oracle
# proves itself on its control first. Bad beds exit 2 with one line.
import glob
import json
import os
import tempfile

import numpy as np

import oracle
from bedpieces import piece_fits
from common import ROOT, run, check, finish

why = oracle.manifold_missing()
man_ok = check(why is None, "Manifold is installed for the oracle", why or "") and oracle.prove_manifold(check)


def frame(out, bed):
    rc, so, se = run(["scripts/octet_truss.gml", "-o", out, "-q", "-D", "bed=" + bed], cwd=ROOT, timeout=1200)
    check(rc == 0 and "no joint" not in se, "the amphora frames with bed=%s, every cut joined" % bed, so + se)
    return json.load(open(os.path.join(out, "amphora_report.json"))) if rc == 0 else None


with tempfile.TemporaryDirectory() as d:
    prusa_ok = oracle.prove_prusa(check, run)
    out = os.path.join(d, "four")
    rep = frame(out, "80x80x80")
    if rep:
        bed = sorted([80.0, 80.0, 80.0], reverse=True)
        pieces = rep["bed"]["pieces"]
        files = sorted(glob.glob(os.path.join(out, "amphora_*_piece_*.stl")))
        check(len(pieces) == 8 and len(files) == 8, "8 pieces written and listed (4 a half)", "%d %d" % (len(pieces), len(files)))
        for c in rep["bed"]["cuts"]["base"] + rep["bed"]["cuts"]["summit"]:
            check(c["joints_built"] == c["joints_placed"] >= 3, "the cut at %s = %.1f mm has %d joints" % ("xyz"[c["axis"]], c["at_mm"], c["joints_built"]))
        for f in files:
            piece_fits(check, f, bed, prusa_ok)
        if man_ok:
            reqs = [{"volume": f} for f in files]
            pairs = [(a, b) for h in ("base", "summit") for i, a in enumerate(files) for b in files[i + 1:]
                     if "_%s_" % h in a and "_%s_" % h in b]
            reqs += [{"intersect": [a, b]} for a, b in pairs]
            ans = oracle.manifold(reqs)
            check(all(a["status"] == "NoError" for a in ans[:len(files)]), "Manifold: every piece is a valid manifold",
                  json.dumps(ans[:len(files)]))
            worst = max(a["volume"] for a in ans[len(files):])
            check(worst <= 1e-3, "Manifold: the pieces of each half assembled do not overlap (largest ∩ %.4f mm3)" % worst)
    # one cut, across z: the upper piece turned about z must meet the lower piece's pins
    out = os.path.join(d, "one")
    rep = frame(out, "200x200x60")
    if rep and man_ok:
        cuts = rep["bed"]["cuts"]["base"]
        files = sorted(glob.glob(os.path.join(out, "amphora_base_piece_*.stl")))
        check(len(cuts) == 1 and cuts[0]["axis"] == 2 and len(files) == 2, "the base is cut once, across z, into 2 pieces",
              "%s %s" % (cuts, files))
        if len(cuts) == 1 and len(files) == 2:
            lo, hi = cuts[0]["box"]
            centre = [0.5 * (a + b) for a, b in zip(lo, hi)]
            a, b = files
            t = os.path.join(d, "turned.stl")
            v, f = oracle.read_stl(b)
            v = np.array(v)
            v[:, 0], v[:, 1] = 2 * centre[0] - v[:, 0], 2 * centre[1] - v[:, 1]
            oracle.write_stl(t, v, f)
            ans = oracle.manifold([{"intersect": [a, b]}, {"intersect": [a, t]}])
            check(ans[0]["volume"] <= 1e-3, "Manifold: the two pieces assembled: ∩ = %.4f mm3" % ans[0]["volume"])
            check(ans[1]["volume"] > 1.0, "Manifold: the upper piece turned a half turn meets the pins (∩ = %.1f mm3): one way only" % ans[1]["volume"])
    for bad in ("bed=250x210", "bed=0x1x1", "bed=axbxc"):
        rc, so, se = run(["scripts/octet_truss.gml", "-o", os.path.join(d, "bad"), "-D", bad], cwd=ROOT, timeout=60)
        lines = [l for l in se.splitlines() if l.strip()]
        check(rc == 2 and len(lines) == 1 and "bed must be" in lines[0], "-D %s: exit 2, one line" % bad, se)

finish()
