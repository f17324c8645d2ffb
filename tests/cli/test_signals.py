#!/usr/bin/env python3
"""test_signals.py: a run killed by SIGTERM or SIGINT (Ctrl-C) while it writes a big output
leaves neither the temporary file nor a partial output behind, and dies of that signal."""
import os
import signal
import subprocess
import sys
import tempfile
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from common import GMLRUN, check, finish  # noqa: E402

# ~4 M triangles written as OBJ (~170 MB): long enough to be caught in the middle of the write.
BIG = ('[ 0 1 15999 { usereg !k [ :k 100 mod :k 100 idiv 0 vector3 dup (0,0,1) add ] } for ] lines '
       '0.3 64 prism outdir "/big.obj" concat savemesh "finished" =')


def kill_mid_write(sig, name):
    with tempfile.TemporaryDirectory() as out:
        p = subprocess.Popen([GMLRUN, "-o", out, "-e", BIG], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                             preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL))
        seen = None
        deadline = time.time() + 120
        while time.time() < deadline and p.poll() is None:
            tmps = [f for f in os.listdir(out) if ".tmp-" in f]
            if tmps:
                size = os.path.getsize(os.path.join(out, tmps[0]))
                if size > 0:
                    seen = (tmps[0], size)
                    break
            time.sleep(0.002)
        if seen is None:
            p.kill()
            p.communicate()
            check(False, name + ": caught the run while it wrote (no temporary file was seen)")
            return
        p.send_signal(sig)
        so, se = p.communicate(timeout=60)
        left = os.listdir(out)
        check(p.returncode in (-sig, 128 + sig), name + ": the run dies of the signal",
              "exit %r, stdout %r, stderr %r" % (p.returncode, so[-300:], se[-300:]))
        check(b"finished" not in so, name + ": it was stopped before the write finished")
        check(left == [], name + ": nothing is left in the output folder (temporary %s had %d bytes)" % seen,
              "left: %r" % left)


kill_mid_write(signal.SIGTERM, "SIGTERM")
kill_mid_write(signal.SIGINT, "SIGINT")

# A run that finishes leaves exactly its output, no temporary.
with tempfile.TemporaryDirectory() as out:
    r = subprocess.run([GMLRUN, "-o", out, "-e", "[ [(0,0,0) (1,0,0)] ] lines 0.3 8 prism outdir \"/s.stl\" concat savemesh"],
                       capture_output=True, text=True, timeout=60)
    check(r.returncode == 0 and os.listdir(out) == ["s.stl"], "a finished write leaves only its file", r.stderr)

finish()
