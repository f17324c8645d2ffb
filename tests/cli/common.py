# common.py: helpers shared by the whole-program tests in tests/cli/: run gmlrun, check results.
import json
import os
import subprocess
import sys
import tempfile

GMLRUN = os.path.abspath(sys.argv[1]) if len(sys.argv) > 1 else "build/gmlrun"
ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
failures = []

# The shared scans (../shared/artefacts beside the project), with units that make each a
# plausible size (the files store none).
SHARED = os.path.join(os.path.dirname(ROOT), "shared", "artefacts")
SHARED_UNITS = {
    "nefertiti_lowres.obj": "mm", "demosthenes_lowres.obj": "m", "laurana50k.ply": "mm",
    "greek_helmet.obj": "in", "mug.obj": "cm", "teapot.obj": "in", "stanford_bunny.obj": "m",
    "pig.stl": "mm", "many_small_holes.ply": "m", "non_manif_hole.ply": "m", "bad-stl-wing.stl": "mm",
}


def skip_reason(name):
    """Why a frame of the shared scan name is skipped (the scan is absent, or GMLRUN_SKIP_SCANS
    skips them all), or None (also for a name that is no shared scan, such as the amphora)."""
    if name not in SHARED_UNITS:
        return None
    if os.environ.get("GMLRUN_SKIP_SCANS"):
        return "GMLRUN_SKIP_SCANS is set (the sanitizer pass runs the amphora only)"
    path = os.path.join(SHARED, name)
    return None if os.path.exists(path) else "%s is absent" % path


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
        return True
    else:
        print("FAIL " + what + (("\n     " + detail.replace("\n", "\n     ")) if detail else ""))
        failures.append(what)
        return False


def finish():
    if failures:
        print("%d check(s) failed" % len(failures))
        sys.exit(1)
    print("all checks passed")


# The halves' overlap (issue 15): test_octet and test_fit measure base ∩ summit with Manifold and
# record each figure here; cli/test_overlap/JOB (one per test_octet job, and /fit) asserts them
# (ctest sets GMLRUN_OVERLAP_DEFERRED), so an overlap fails that case alone and the figures are
# printed together. Run by hand, without the variable, the recording test asserts it too.
OVERLAP_DIR = os.path.join(os.path.dirname(GMLRUN), "test_results", "overlap")


def overlap_tolerance(volumes):
    return max(1e-3, 1e-6 * min(volumes))


def _overlap_file(test, name):
    return os.path.join(OVERLAP_DIR, "%s--%s.json" % (test, name))


def forget_overlap(test, name):
    """Drop a figure from an earlier run, so a job that fails now leaves none."""
    try:
        os.remove(_overlap_file(test, name))
    except FileNotFoundError:
        pass


def record_overlap(test, name, mm3, volumes):
    os.makedirs(OVERLAP_DIR, exist_ok=True)
    with open(_overlap_file(test, name), "w") as f:
        json.dump({"test": test, "name": name, "overlap_mm3": mm3, "volumes_mm3": volumes,
                   "gmlrun_mtime": os.path.getmtime(GMLRUN)}, f)
    tol = overlap_tolerance(volumes)
    print("overlap %s: base ∩ summit = %.3f mm3 by Manifold (tolerance %.4f)" % (name, mm3, tol))
    if not os.environ.get("GMLRUN_OVERLAP_DEFERRED"):
        check(mm3 <= tol, "%s: the halves do not overlap (Manifold: base ∩ summit = %.3f mm3)" % (name, mm3))
