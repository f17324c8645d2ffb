#!/usr/bin/env python3
"""test_sandbox.py: the file-access sandbox. A script reads only under its own folder, the
artefact, -I folders, the installed scripts folder and the files it wrote, and writes only inside -o DIR;
../ tricks, absolute paths and symlinks out get invalidfileaccess (exit 2, one line);
--unsafe lifts it; the artefact is never overwritten, not even with --unsafe."""
import hashlib
import os
import shutil
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from common import ROOT, check, finish, run  # noqa: E402

CUBE = ('[ (0,0,0) (10,0,0) (10,10,0) (0,10,0) (0,0,10) (10,0,10) (10,10,10) (0,10,10) ] '
        '[ [0 2 1] [0 3 2] [4 5 6] [4 6 7] [0 1 5] [0 5 4] [1 2 6] [1 6 5] [2 3 7] [2 7 6] [3 0 4] [3 4 7] ] meshfrom')


def write(path, text):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "w") as f:
        f.write(text)


def digest(path):
    with open(path, "rb") as f:
        return hashlib.sha256(f.read()).hexdigest()


def denied(rc, err, op, what):
    lines = [l for l in err.splitlines() if l.strip()]
    check(rc == 2 and len(lines) == 1 and ("invalidfileaccess in '%s'" % op) in lines[0], what,
          "exit %d, stderr %r" % (rc, err))


with tempfile.TemporaryDirectory() as top:
    top = os.path.realpath(top)
    proj, outside, out = (os.path.join(top, n) for n in ("proj", "outside", "out"))
    for d in (out, outside, os.path.join(proj, "data")):
        os.makedirs(d)
    rc, _, err = run(["-o", top, "--unsafe", "-e", CUBE + ' dup "%s/outside/cube.stl" savemesh "%s/proj/data/cube.stl" savemesh'
                      % (top, top)])
    check(rc == 0 and os.path.exists(os.path.join(outside, "cube.stl")), "--unsafe writes outside -o", err)
    os.symlink(os.path.join(outside, "cube.stl"), os.path.join(proj, "data", "link.stl"))
    os.symlink(outside, os.path.join(out, "escape"))
    script = os.path.join(proj, "s.gml")

    def run_script(body, *extra):
        write(script, body + "\n")
        return run([script] + list(extra) + ["-o", out], cwd=proj)  # loadmesh paths are from the current folder

    rc, so, err = run_script('"data/cube.stl" loadmesh ==')
    check(rc == 0 and "-mesh:12 tris-" in so, "a mesh under the script's folder is read", err)
    rc, so, err = run_script('"%s/proj/data/cube.stl" loadmesh ==' % top)
    check(rc == 0 and "-mesh:12 tris-" in so, "an absolute path under the script's folder is read", err)

    rc, so, err = run_script('"../outside/cube.stl" loadmesh ==')
    denied(rc, err, "loadmesh", "../ out of the script's folder is refused")
    check("add -I DIR, or run with --unsafe" in err and "../outside/cube.stl" in err,
          "the refusal names the path and what to do", err)
    rc, so, err = run_script('"%s/outside/cube.stl" loadmesh ==' % top)
    denied(rc, err, "loadmesh", "an absolute path outside is refused")
    rc, so, err = run_script('"data/link.stl" loadmesh ==')
    denied(rc, err, "loadmesh", "a symlink inside that leads outside is refused")
    rc, so, err = run_script('"data/sub/../../../outside/cube.stl" loadmesh ==')
    denied(rc, err, "loadmesh", "a ../ detour through folders is refused")
    rc, so, err = run_script('"/etc/passwd" run')
    denied(rc, err, "run", "run of /etc/passwd is refused")
    rc, so, err = run_script('{ "/etc/passwd" run } stopped = $error /errorname get =')
    check(rc == 0 and so.split() == ["true", "invalidfileaccess"], "invalidfileaccess can be caught with stopped", so + err)

    rc, so, err = run_script('"../outside/cube.stl" loadmesh ==', "-I", outside)
    check(rc == 0 and "-mesh:12 tris-" in so, "-I DIR makes a folder readable", err)
    rc, so, err = run_script('"data/link.stl" loadmesh ==', "-I", outside)
    check(rc == 0, "-I DIR makes a symlink into it readable", err)
    rc, so, err = run_script('1 =', "-I", os.path.join(top, "nope"))
    check(rc == 2 and "-I" in err and "not a folder" in err, "-I of a missing folder is a usage error", err)
    rc, so, err = run_script('"../outside/cube.stl" loadmesh ==', "--unsafe")
    check(rc == 0 and "-mesh:12 tris-" in so, "--unsafe reads anywhere", err)

    # writes
    rc, so, err = run_script(CUBE + ' outdir "/a.stl" concat savemesh')
    check(rc == 0 and os.path.exists(os.path.join(out, "a.stl")), "writing inside -o works", err)
    rc, so, err = run_script(CUBE + ' outdir "/b.stl" concat savemesh outdir "/b.stl" concat loadmesh ==')
    check(rc == 0 and "-mesh:12 tris-" in so, "a script may read back what it wrote in -o", err)
    # but not what it did not write there (the default -o is the current folder: $HOME, say)
    shutil.copy(os.path.join(out, "a.stl"), os.path.join(out, "private.stl"))
    rc, so, err = run_script('outdir "/private.stl" concat loadmesh ==')
    denied(rc, err, "loadmesh", "a file in -o that the script did not write is not readable")
    rc, so, err = run(["-e", '"private.stl" loadmesh =='], cwd=out)
    check(rc == 0, "with -e alone the current folder is readable (it stands for the script's folder)", err)
    for what, path, op in [
        ("an absolute path outside -o", top + "/outside/w.stl", "savemesh"),
        ("../ out of -o", out + "/../w.stl", "savemesh"),
        ("the script's own folder", proj + "/w.stl", "savemesh"),
        ("a symlinked folder inside -o that leads outside", out + "/escape/w.stl", "savemesh"),
    ]:
        rc, so, err = run_script(CUBE + ' "%s" %s' % (path, op))
        denied(rc, err, op, "writing to %s is refused" % what)
    for op, value in [("writejson", "<< /a 1 >>"), ("savescene", "[ [ \"c\" %s ] ]" % CUBE)]:
        rc, so, err = run_script('%s "%s/outside/w.glb" %s' % (value, top, op))
        denied(rc, err, op, "%s outside -o is refused" % op)
    check(sorted(os.listdir(outside)) == ["cube.stl"], "nothing was written outside -o")

    # the artefact is never overwritten, not even with --unsafe or when it lies in -o
    art = os.path.join(out, "scan.stl")
    os.replace(os.path.join(out, "a.stl"), art)
    before = digest(art)
    write(script, 'artefact loadmesh 2 scale artefact savemesh\n')
    for extra in ([], ["--unsafe"]):
        rc, so, err = run([script, art, "-o", out] + extra)
        denied(rc, err, "savemesh", "the artefact is not overwritten " + " ".join(extra))
        check("never overwritten" in err, "the refusal says the artefact is never overwritten", err)
    os.link(art, os.path.join(out, "hard.stl"))
    write(script, 'artefact loadmesh 2 scale outdir "/hard.stl" concat savemesh\n')
    rc, so, err = run([script, art, "-o", out, "--unsafe"])
    denied(rc, err, "savemesh", "a hard link to the artefact is not overwritten either")
    check(digest(art) == before, "the artefact is unchanged")
    # the artefact itself is readable wherever it is
    write(script, 'artefact loadmesh ==\n')
    rc, so, err = run([script, os.path.join(outside, "cube.stl"), "-o", out])
    check(rc == 0 and "-mesh:12 tris-" in so, "the artefact is readable outside the script's folder", err)

    # -e and the REPL without a script read under the current folder
    rc, so, err = run(["-e", '"data/cube.stl" loadmesh ==', "-o", out], cwd=proj)
    check(rc == 0 and "-mesh:12 tris-" in so, "-e reads under the current folder", err)
    rc, so, err = run(["-e", '"../outside/cube.stl" loadmesh ==', "-o", out], cwd=proj)
    denied(rc, err, "loadmesh", "-e cannot read outside the current folder")
    rc, so, err = run(["-o", out], stdin='"../outside/cube.stl" loadmesh\n"data/cube.stl" loadmesh ==\n', cwd=proj)
    check("invalidfileaccess" in err and "-mesh:12 tris-" in so, "the REPL refuses outside and reads inside", so + err)

# the installed scripts (lib/frame.gml) are readable from a script anywhere
with tempfile.TemporaryDirectory() as d:
    s = os.path.join(d, "mine.gml")
    write(s, '"%s/scripts/lib/shapes.gml" run (1,2,3) =\n' % ROOT)
    rc, so, err = run([s, "-o", d])
    check(rc == 0 and "(1,2,3)" in so, "a script elsewhere may run the installed scripts/lib files", err)

finish()
