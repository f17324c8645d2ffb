# test_scripts.py: every example script in scripts/examples/ runs to completion with status 0, and
# so does every lattice script in scripts/ (each on the built-in amphora, at a coarse cell to keep
# it short; octet_truss.gml and test_cube.gml have their own tests too); and every library in
# scripts/lib/ is run by one of those scripts (through "FILE" run, followed from file to file),
# so no script in scripts/ is left that no test runs.
import glob
import os
import re
import tempfile

from common import ROOT, run, check, finish

examples = sorted(glob.glob(os.path.join(ROOT, "scripts", "examples", "*.gml")))
check(len(examples) > 0, "there are example scripts")
for path in examples:
    with tempfile.TemporaryDirectory() as out:
        rc, stdout, stderr = run([path, "-o", out], timeout=300)
        check(rc == 0 and stdout.strip() != "", "scripts/examples/%s runs" % os.path.basename(path), stdout + stderr)
lattices = sorted(p for p in glob.glob(os.path.join(ROOT, "scripts", "*.gml")))
check(len(lattices) >= 3, "there are lattice scripts in scripts/")
for path in lattices:
    name = os.path.basename(path)
    extra = [] if name == "test_cube.gml" else ["-D", "cells=5"]
    with tempfile.TemporaryDirectory() as out:
        rc, stdout, stderr = run([path, "-o", out] + extra, timeout=600)
        wrote = sorted(os.listdir(out))
        check(rc == 0 and any(n.endswith(".stl") for n in wrote), "scripts/%s runs and writes STL (%s)" % (name, ", ".join(wrote)),
              stdout + stderr)


def reached(starts):
    """Every .gml file the scripts run, directly or through the files they run ("FILE" run, the
    path relative to the running file; comments skipped)."""
    seen, todo = set(), [os.path.realpath(p) for p in starts]
    while todo:
        p = todo.pop()
        if p in seen or not os.path.isfile(p):
            continue
        seen.add(p)
        code = "\n".join(line.split("%", 1)[0] for line in open(p, encoding="utf-8"))
        todo += [os.path.realpath(os.path.join(os.path.dirname(p), f)) for f in re.findall(r'"([^"]+\.gml)"\s+run\b', code)]
    return seen


every = {os.path.realpath(p) for p in glob.glob(os.path.join(ROOT, "scripts", "**", "*.gml"), recursive=True)}
libs = {p for p in every if os.sep + "lib" + os.sep in p}
check(len(libs) >= 3, "there are libraries in scripts/lib/ (%d)" % len(libs))
# the control: hello.gml runs no library, so from it alone every library is missed
hello = reached([os.path.join(ROOT, "scripts", "examples", "hello.gml")])
check(not (hello & libs), "control: scripts/examples/hello.gml reaches no library")
missed = every - reached(examples + lattices)
check(not missed, "every script in scripts/ is run by the scripts run here",
      "not run: " + ", ".join(sorted(os.path.relpath(p, ROOT) for p in missed)))
finish()
