# test_wiring.py: how CMakeLists.txt wires the ctest cases, read from the build's own listing
# (ctest --show-only). The Ghostscript differential cases (tests/run_diff.py, diff/*) run the gs
# CMake found (GHOSTSCRIPT in CMakeCache.txt): every diff case is registered with --gs=THAT, and
# run_diff.py runs the gs it is given: a fake one that prints the wrong answer makes a case fail
# where the real one (the control, in the same run) passes. Each frame job's overlap case
# (cli/test_overlap/JOB) pulls in that job's frame and manifold case alone, and test_fit's
# (cli/test_overlap/fit) test_fit alone.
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



def listing(*regex):
    """The cases ctest would run (with the fixtures they pull in) for -R regex, or all."""
    p = subprocess.run([ctest, "--show-only=json-v1"] + (["-R", regex[0]] if regex else []), cwd=BUILD,
                       capture_output=True, text=True, timeout=120)
    return json.loads(p.stdout)["tests"]


cases = [t for t in listing() if t["name"].startswith("diff/")]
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

jobs = subprocess.run([sys.executable, os.path.join(ROOT, "tests", "cli", "test_octet.py"), "--overlaps"],
                      capture_output=True, text=True, timeout=60).stdout.split()
check("amphora" in jobs, "test_octet lists the jobs whose overlap is measured, the amphora among them", str(jobs))
for job in jobs[:1] + jobs[-1:]:  # the amphora and a shared scan
    names = {t["name"] for t in listing("cli/test_overlap/%s$" % job.replace(".", "\\."))}
    frames = sorted(n for n in names if n.startswith("cli/test_octet/") or n == "cli/test_fit")
    check("cli/test_overlap/" + job in names and frames == sorted("cli/test_octet/%s/%s" % (job, c) for c in
                                                                  ("frame", "manifold", "table")),
          "cli/test_overlap/%s pulls in %s's frame, manifold case and table alone" % (job, job), str(sorted(names)))
names = {t["name"] for t in listing("cli/test_overlap/fit$")}
check(names == {"cli/test_fit", "cli/test_overlap/fit"}, "cli/test_overlap/fit pulls in cli/test_fit alone",
      str(sorted(names)))
finish()
