# bedpieces.py: the checks test_bed and test_bed_bust make on every piece cut to fit a bed.
import os

import oracle


def piece_fits(check, f, bed, prusa_ok, tag=""):
    """The piece's STL at f fits the bed (its sizes sorted against the bed's, largest to largest:
    it may lie turned square to the bed) and, with PrusaSlicer proved, is one manifold part."""
    v, _ = oracle.read_stl(f)
    size = sorted(v.max(axis=0) - v.min(axis=0), reverse=True)
    check(all(a <= b + 1e-3 for a, b in zip(size, sorted(bed, reverse=True))),
          "%s%s fits the bed (%s mm)" % (tag, os.path.basename(f), " x ".join("%.1f" % x for x in size)))
    if prusa_ok:
        info = (oracle.prusa_objects(f) or [{}])[0]
        check(info.get("manifold") == "yes" and info.get("number_of_parts") == "1",
              "%sprusa-slicer: %s is one manifold part" % (tag, os.path.basename(f)), repr(info))
