# test_docs.py: the README's operator reference must be what the registry generates today.
import os
import subprocess
import sys

from common import GMLRUN, ROOT, check, finish

p = subprocess.run([sys.executable, os.path.join(ROOT, "tests", "update_docs.py"), "--check", GMLRUN,
                    os.path.join(ROOT, "README.md")], capture_output=True, text=True)
check(p.returncode == 0, "README operator reference is up to date", p.stdout + p.stderr)
finish()
