# test_diff_gs.py: the Ghostscript differential cases (tests/run_diff.py, ctest diff/*) run the gs
# CMake found (GHOSTSCRIPT in the build's CMakeCache.txt): every diff case is registered with
# --gs=THAT, and run_diff.py runs the gs it is given: a fake one that prints the wrong answer
# makes a case fail where the real one (the control, in the same run) passes.
import json
import os
import shutil
import subprocess
import sys
import tempfile

from common import GMLRUN, ROOT, check, finish

BUILD = os.path.dirname(GMLRUN)
RUNNER = os.path.join(ROOT, "tests", "run_diff.py")
PROGRAM = os.path.join(ROOT, "tests", "diff", "array_basic.gml")

cache = os.path.join(BUILD, "CMakeCache.txt")
ctest = shutil.which("ctest")
if not (os.path.isfile(cache) and ctest):
    print("skip: no CMake build folder beside %s, or no ctest" % GMLRUN)
    sys.exit(77)
gs = None
with open(cache) as f:
    for line in f:
        if line.startswith("GHOSTSCRIPT:"):
            gs = line.strip().split("=", 1)[1]
check(gs is not None, "CMakeCache.txt records GHOSTSCRIPT")

listing = subprocess.run([ctest, "--show-only=json-v1"], cwd=BUILD, capture_output=True, text=True, timeout=120)
cases = [t for t in json.loads(listing.stdout)["tests"] if t["name"].startswith("diff/")]
wrong = [t["name"] for t in cases if "--gs=%s" % gs not in t.get("command", [])]
check(len(cases) > 0 and not wrong, "all %d diff cases run the gs CMake found (--gs=%s)" % (len(cases), gs),
      "without it: %s" % wrong[:5])


def diff(with_gs):
    p = subprocess.run([sys.executable, RUNNER, "--gs=" + with_gs, GMLRUN, PROGRAM], capture_output=True, text=True,
                       timeout=120)
    return p.returncode, p.stdout


tmp = tempfile.mkdtemp(prefix="gml_diffgs_")
try:
    fake = os.path.join(tmp, "gs")
    with open(fake, "w") as f:
        f.write("#!/bin/sh\necho 12345\n")
    os.chmod(fake, 0o755)
    if gs and os.path.isfile(gs):
        rc, out = diff(gs)
        check(rc == 0, "control: %s agrees with the real gs" % os.path.basename(PROGRAM), out[-500:])
    rc, out = diff(fake)
    check(rc == 1, "a fake gs given by --gs is the one run: the outputs differ", "exit %d %s" % (rc, out[-500:]))
    rc, out = diff(os.path.join(tmp, "absent"))
    check(rc == 2 and "not installed" in out, "a gs that is not there: exit 2, saying so", "exit %d %s" % (rc, out))
finally:
    shutil.rmtree(tmp, ignore_errors=True)
finish()
