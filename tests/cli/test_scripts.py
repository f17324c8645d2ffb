# test_scripts.py: every example script in scripts/examples/ runs to completion with status 0.
import glob
import os
import tempfile

from common import ROOT, run, check, finish

examples = sorted(glob.glob(os.path.join(ROOT, "scripts", "examples", "*.gml")))
check(len(examples) > 0, "there are example scripts")
for path in examples:
    with tempfile.TemporaryDirectory() as out:
        rc, stdout, stderr = run([path, "-o", out], timeout=300)
        check(rc == 0 and stdout.strip() != "", "scripts/examples/%s runs" % os.path.basename(path), stdout + stderr)
finish()
