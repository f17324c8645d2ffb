# test_overlap.py: the halves of the frames that cli/test_octet and cli/test_fit wrote lie on
# their own sides of the parting plane: the volume of base ∩ summit, measured by Manifold (an
# oracle outside the code under test, proved on its control in the recording run), is at most
# max(1e-3 mm3, 1e-6 of the smaller half). The figures are recorded by those tests
# (common.record_overlap); this asserts and prints them, so an overlap fails here alone.
# Usage: test_overlap.py GMLRUN                    every figure (test_octet's with the amphora, and test_fit's)
#        test_overlap.py GMLRUN test_octet JOB     one test_octet job's (ctest: cli/test_overlap/JOB, after
#                                                  that job's manifold case, a fixture of its own)
#        test_overlap.py GMLRUN test_fit           test_fit's (ctest: cli/test_overlap/fit, after cli/test_fit)
# A job whose shared scan is absent (or GMLRUN_SKIP_SCANS) is skipped (exit 77).
import json
import os
import sys

from common import GMLRUN, OVERLAP_DIR, check, finish, overlap_tolerance, skip_reason

want_test = sys.argv[2] if len(sys.argv) > 2 else None
want_name = sys.argv[3] if len(sys.argv) > 3 else None
if want_name and skip_reason(want_name):
    print("skip: " + skip_reason(want_name))
    sys.exit(77)

files = sorted(os.listdir(OVERLAP_DIR)) if os.path.isdir(OVERLAP_DIR) else []
binary = os.path.getmtime(GMLRUN)
figures = []
for f in files:
    r = json.load(open(os.path.join(OVERLAP_DIR, f)))
    if (want_test and r["test"] != want_test) or (want_name and r["name"] != want_name):
        continue
    if r["gmlrun_mtime"] != binary:
        print("ignored %s: recorded for an older gmlrun" % f)
        continue
    figures.append(r)
found = sorted((r["test"], r["name"]) for r in figures)
if want_test:
    wanted, again = "%s %s" % (want_test, want_name or "(any frame)"), "ctest -R 'test_overlap/%s$'" % (
        want_name or "fit")
    ok = len(figures) == 1 if want_name else len(figures) > 0
else:
    wanted, again = "test_fit and test_octet (at least the amphora)", "ctest -R 'test_octet|test_fit|test_overlap'"
    ok = {"test_octet", "test_fit"} <= {r["test"] for r in figures} and any(r["name"] == "amphora" for r in figures)
if not check(ok, "figures recorded for this gmlrun by " + wanted, "found: %s; run %s" % (found, again)):
    finish()
print("| test | frame | base mm3 | summit mm3 | base ∩ summit mm3 | tolerance |")
for r in figures:
    print("| %s | %s | %.1f | %.1f | %.3f | %.4f |" % (r["test"], r["name"], r["volumes_mm3"][0], r["volumes_mm3"][1],
                                                    r["overlap_mm3"], overlap_tolerance(r["volumes_mm3"])))
for r in figures:
    check(r["overlap_mm3"] <= overlap_tolerance(r["volumes_mm3"]),
          "%s %s: the halves do not overlap (Manifold: base ∩ summit = %.3f mm3)" % (r["test"], r["name"], r["overlap_mm3"]))
finish()
