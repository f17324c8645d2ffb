# test_lattice_refusals.py: a lattice script's mistakes are refused with exit status 2, one line
# naming them, nothing written: a field that gives no positive radius, lattice_make leaving no
# lines value, lattice_cell not a lines value, -D lattice=NAME naming none of the ten. The
# control: the same script with a good field frames the amphora.
import os
import tempfile

from common import ROOT, run, check, finish

CASES = [
    ("field", '"lib/cells.gml" run /lattice_cell cell_cubic def /lattice_field { pop pop "thick" } def',
     "lattice_field must give a positive radius"),
    ("zero", '"lib/cells.gml" run /lattice_cell cell_cubic def /lattice_field { pop pop 0 } def',
     "lattice_field must give a positive radius"),
    ("make", "/lattice_make { pop 42 } def", "lattice_make must leave a lines value"),
    ("cell", "/lattice_cell [ [(0,0,0) (1,1,1)] ] def", "lattice_cell must be a lines value"),
]
with tempfile.TemporaryDirectory() as d:
    for name, body, says in CASES:
        script = os.path.join(d, name + ".gml")
        with open(script, "w") as f:
            f.write(body + '\n"lib/frame.gml" run\nframe_run\n')
        out = os.path.join(d, "out_" + name)
        rc, stdout, stderr = run([script, "-D", "cells=3", "-o", out], timeout=300)
        lines = [l for l in stderr.splitlines() if l.strip()]
        check(rc == 2 and len(lines) == 1 and says in stderr and not (os.path.isdir(out) and os.listdir(out)),
              "%s: refused with exit 2 in one line (%s), nothing written" % (name, says), stderr)
    out = os.path.join(d, "out_name")
    rc, stdout, stderr = run([os.path.join(ROOT, "scripts", "lattice.gml"), "-D", "lattice=gyroid", "-o", out], timeout=300)
    check(rc == 2 and "-D lattice=gyroid: lattice must be one of cubic" in stderr and not (os.path.isdir(out) and os.listdir(out)),
          "-D lattice=gyroid is refused with exit 2 naming the ten", stderr)
    good = os.path.join(d, "good.gml")
    with open(good, "w") as f:
        f.write('"lib/cells.gml" run /lattice_cell cell_cubic def /lattice_field { pop pop radius } def\n"lib/frame.gml" run\nframe_run\n')
    out = os.path.join(d, "out_good")
    rc, stdout, stderr = run([good, "-D", "cells=3", "-o", out], timeout=300)
    check(rc == 0 and os.path.exists(os.path.join(out, "amphora_base.stl")), "the control: a good field frames the amphora", stderr)
finish()
