# test_bed_bust.py: -D bed=XxYxZ (issue 21.5) on a bust, when the shared scans are present:
# Nefertiti scaled to 400 mm on a 250 x 210 x 210 bed. Measured on the STL files: every piece
# fits the bed (turned square to it any way), is one manifold part (PrusaSlicer) and a valid
# manifold (Manifold), the pieces of a half assembled do not overlap (Manifold: each pair's
# intersection 0), and at every cut the upper side turned a half turn about the cut's normal meets
# the lower side's pins (the joints go together one way; assembled, the same pieces meet in 0 mm3,
# the control). Each oracle proves itself on its control first. Exit 77 (skip) without the scan.
import json
import os
import sys
import tempfile

import numpy as np

import oracle
from bedpieces import piece_fits
from common import ROOT, run, check, finish

SHARED = os.path.join(os.path.dirname(ROOT), "shared", "artefacts")
BUST = os.path.join(SHARED, "nefertiti_lowres.obj")


def frame(out, bed, artefact, extra=()):
    stem = os.path.splitext(os.path.basename(artefact))[0]
    rc, so, se = run(["scripts/octet_truss.gml", artefact, "-o", out, "-q", "-D", "bed=" + bed] + list(extra),
                     cwd=ROOT, timeout=2400)
    check(rc == 0 and "no joint" not in se, "%s frames with bed=%s, every cut joined" % (stem, bed), so + se)
    return json.load(open(os.path.join(out, stem + "_report.json"))) if rc == 0 else None


def turned_half(src, dst, axis, centre):
    """The STL at src turned a half turn about the line through centre along the axis."""
    v, f = oracle.read_stl(src)
    v = np.array(v)
    for k in range(3):
        if k != axis:
            v[:, k] = 2 * centre[k] - v[:, k]
    oracle.write_stl(dst, v, f)


def bust(d, prusa_ok):
    """Nefertiti at 400 mm on a 250 x 210 x 210 bed: the pieces fit, each one manifold part, the
    pieces of a half apart, and every cut's joints one way (see the header)."""
    out = os.path.join(d, "bust")
    rep = frame(out, "250x210x210", BUST, ["-D", "size=400", "-D", "cell=20", "-D", "radius=1.2", "-D", "margin=15"])
    if not rep:
        return
    bed = [250.0, 210.0, 210.0]
    pieces = rep["bed"]["pieces"]
    cuts = rep["bed"]["cuts"]
    check(len(pieces) >= 4 and all(p["file"] for p in pieces), "the bust: %d pieces written" % len(pieces))
    for h in ("base", "summit"):
        check(len(cuts[h]) >= 1 and all(c["joints_built"] == c["joints_placed"] >= 3 for c in cuts[h]),
              "the bust's %s: %d cuts, each with 3 joints or more" % (h, len(cuts[h])), json.dumps(cuts[h]))
    files = {h: [p["file"] for p in pieces if p["half"] == h] for h in ("base", "summit")}
    for f in files["base"] + files["summit"]:
        piece_fits(check, f, bed, prusa_ok, "bust: ")
    if not man_ok:
        return
    reqs, what = [], []
    for h in ("base", "summit"):
        for f in files[h]:
            reqs.append({"volume": f})
            what.append(("valid", f))
        for i, a in enumerate(files[h]):
            for b in files[h][i + 1:]:
                reqs.append({"intersect": [a, b]})
                what.append(("apart", (a, b)))
        for k, c in enumerate(cuts[h]):
            ax, at = c["axis"], c["at_mm"]
            lo, hi = c["box"]
            centre = [0.5 * (x + y) for x, y in zip(lo, hi)]
            side = {}
            for f in files[h]:
                v, _ = oracle.read_stl(f)
                side[f] = "upper" if v[:, ax].min() >= at - 1e-3 else "lower" if v[:, ax].max() <= at + 10 else "across"
            check(all(x != "across" for x in side.values()), "bust: every piece of the %s lies on one side of its cut %d" % (h, k), str(side))
            for u in (f for f in files[h] if side[f] == "upper"):
                t = os.path.join(d, "turned_%s_%d_%s" % (h, k, os.path.basename(u)))
                turned_half(u, t, ax, centre)
                for l in (f for f in files[h] if side[f] == "lower"):
                    reqs.append({"intersect": [l, t]})
                    what.append(("turned", (h, k)))
    ans = oracle.manifold(reqs)
    turned = {}
    for (kind, key), a in zip(what, ans):
        if kind == "valid":
            check(a["status"] == "NoError", "bust: Manifold finds %s a valid manifold" % os.path.basename(key), json.dumps(a))
        elif kind == "apart":
            check(a["status"] == "NoError" and a["volume"] <= 1e-3, "bust: Manifold: %s ∩ %s assembled = %.4f mm3"
                  % (os.path.basename(key[0]), os.path.basename(key[1]), a["volume"] if a["volume"] is not None else -1))
        else:
            turned[key] = turned.get(key, 0) + (a["volume"] or 0)
    for (h, k), v in sorted(turned.items()):
        check(v > 1.0, "bust: the %s's cut %d: the upper side turned a half turn meets the lower side's pins (∩ = %.1f mm3): one way only" % (h, k, v))



if not os.path.exists(BUST) or os.environ.get("GMLRUN_SKIP_SCANS"):
    print("skip: %s is absent or GMLRUN_SKIP_SCANS is set" % BUST)
    sys.exit(77)
why = oracle.manifold_missing()
man_ok = check(why is None, "Manifold is installed for the oracle", why or "") and oracle.prove_manifold(check)
with tempfile.TemporaryDirectory() as d:
    bust(d, oracle.prove_prusa(check, run))
finish()
