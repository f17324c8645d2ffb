# common.py: helpers shared by the whole-program tests in tests/cli/: run gmlrun, check results.
import os
import subprocess
import sys
import tempfile

GMLRUN = os.path.abspath(sys.argv[1]) if len(sys.argv) > 1 else "build/gmlrun"
ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
failures = []


def run(args, stdin=None, cwd=None, env=None, timeout=60):
    e = dict(os.environ)
    e.setdefault("GMLRUN_HISTORY", os.path.join(tempfile.gettempdir(), "gmlrun_test_history"))
    if env:
        e.update(env)
    p = subprocess.run([GMLRUN] + args, input=stdin, capture_output=True, text=True, cwd=cwd, env=e,
                       timeout=timeout)
    return p.returncode, p.stdout, p.stderr


def check(cond, what, detail=""):
    if cond:
        print("ok   " + what)
    else:
        print("FAIL " + what + (("\n     " + detail.replace("\n", "\n     ")) if detail else ""))
        failures.append(what)


def finish():
    if failures:
        print("%d check(s) failed" % len(failures))
        sys.exit(1)
    print("all checks passed")
