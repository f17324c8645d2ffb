#!/usr/bin/env python3
"""test_attacks.py: issue 22, tried as a local attacker with a shell on the same machine would.
S1 symlinks planted at the temporary names, S2 a hard link to the artefact there, S3 a folder
inside -o switched to a symlink out while a script writes, S4 a mesh path switched while a script
loads it; FIFOs given to `run` and as a glTF buffer; memory bombs under --max-memory (peak RSS
measured); solidify and every geometry family under --max-steps; SIGXFSZ; a 3MF failing in the background;
temporaries of a KILLed run; two runs into one -o.
Every race loop is bounded in time and in count.

Usage: test_attacks.py GMLRUN [ONLY...] (ONLY: names of parts to run, e.g. s1 fifo)."""
import ctypes
import hashlib
import json
import os
import resource
import signal
import struct
import subprocess
import sys
import tempfile
import threading
import time
import zipfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from common import GMLRUN, check, finish, run  # noqa: E402

# run_all.sh's sanitizer pass sets ASAN_OPTIONS: its build runs ~2-4x slower and allocates more,
# so the time and memory bounds below allow for it (they are the Release build's otherwise).
SANITIZED = bool(os.environ.get("ASAN_OPTIONS"))
SLOWER = 3 if SANITIZED else 1

ONLY = set(sys.argv[2:])
CUBE = ('[ (0,0,0) (10,0,0) (10,10,0) (0,10,0) (0,0,10) (10,0,10) (10,10,10) (0,10,10) ] '
        '[ [0 2 1] [0 3 2] [4 5 6] [4 6 7] [0 1 5] [0 5 4] [1 2 6] [1 6 5] [2 3 7] [2 7 6] [3 0 4] [3 4 7] ] meshfrom')
MB = 1 << 20


def part(name):
    return not ONLY or name in ONLY


def write(path, data):
    os.makedirs(os.path.dirname(path), exist_ok=True)
    with open(path, "wb" if isinstance(data, bytes) else "w") as f:
        f.write(data)


def digest(path):
    with open(path, "rb") as f:
        return hashlib.sha256(f.read()).hexdigest()


def binary_stl(ntris, size=10.0):
    """A closed tetrahedron-ish soup of ntris triangles (distinct corners), as binary STL bytes."""
    out = bytearray(b"\0" * 80 + struct.pack("<I", ntris))
    for k in range(ntris):
        x = float(k) * size
        out += struct.pack("<12fH", 0, 0, 0, x, 0, 0, x + size, 0, 0, x, size, 0, 0)
    return bytes(out)


def spawn_delayed(args, delay, cwd=None, **kw):
    """Starts gmlrun after `delay` seconds under a shell that execs it, so its PID (the shell's)
    is known before it runs: the attacker's best case for guessing temporary names."""
    cmd = "sleep %s; exec \"$0\" \"$@\"" % delay
    return subprocess.Popen(["sh", "-c", cmd, GMLRUN] + args, cwd=cwd, stdout=subprocess.PIPE,
                            stderr=subprocess.PIPE, text=True, **kw)


def peak_rss(args, timeout=300, cwd=None):
    """Runs gmlrun; returns (exit status, stderr, peak RSS in MB) of that process alone."""
    p = subprocess.Popen([GMLRUN] + args, cwd=cwd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    timer = threading.Timer(timeout, p.kill)
    timer.start()
    err = p.stderr.read().decode(errors="replace")
    _, status, ru = os.wait4(p.pid, 0)
    timer.cancel()
    p.returncode = os.waitstatus_to_exitcode(status)
    return p.returncode, err, ru.ru_maxrss / 1024.0


libc = ctypes.CDLL(None, use_errno=True)
RENAME_EXCHANGE = 2


def exchange(a, b):
    """Swaps two names atomically (renameat2 RENAME_EXCHANGE): a folder and a symlink trade places."""
    return libc.renameat2(-100, a.encode(), -100, b.encode(), RENAME_EXCHANGE) == 0


class Switcher(threading.Thread):
    """Swaps `name` (a real folder) with `other` (a symlink out) as fast as it can, until stopped
    or for at most `limit` seconds."""

    def __init__(self, name, other, limit=60):
        super().__init__(daemon=True)
        self.name, self.other, self.limit = name, other, limit
        self.swaps = 0
        self.halt = threading.Event()

    def run(self):
        t0 = time.time()
        while not self.halt.is_set() and time.time() - t0 < self.limit:
            if exchange(self.name, self.other):
                self.swaps += 1

    def stop(self):
        self.halt.set()
        self.join()
        if os.path.islink(self.name):  # leave the real folder at its name
            exchange(self.name, self.other)


top = tempfile.mkdtemp(prefix="gml_attacks_")
top = os.path.realpath(top)

# ---- S1: symlinks planted at the temporary names, pointing outside
if part("s1"):
    out, outside = os.path.join(top, "s1", "out"), os.path.join(top, "s1", "outside")
    os.makedirs(out)
    os.makedirs(outside)
    names = ["base.stl", "r.json"]
    p = spawn_delayed(["-o", out, "-e", CUBE + ' dup outdir "/base.stl" concat savemesh << /a 1 >> outdir "/r.json" concat writejson'], 0.5)
    victims = []
    for n in names:
        for serial in range(4):
            # the old form .NAME.tmp-PID-N, with the PID known
            v = os.path.join(outside, "victim_%s_%d" % (n, serial))
            write(v, "precious\n")
            victims.append(v)
            os.symlink(v, os.path.join(out, ".%s.tmp-%d-%d" % (n, p.pid, serial)))
    so, se = p.communicate(timeout=60)
    intact = all(open(v, "rb").read() == b"precious\n" for v in victims)
    check(p.returncode == 0, "S1: the run with planted temporaries finishes", se)
    check(intact, "S1: no file outside -o was written through a planted symlink")
    check(all(os.path.isfile(os.path.join(out, n)) and not os.path.islink(os.path.join(out, n)) for n in names),
          "S1: the outputs are regular files, not symlinks out", repr(os.listdir(out)))

# ---- S2: a hard link to the artefact planted at a temporary name
if part("s2"):
    d = os.path.join(top, "s2")
    out = os.path.join(d, "out")
    os.makedirs(out)
    art = os.path.join(d, "scan.stl")
    write(art, binary_stl(4))
    before = digest(art)
    script = os.path.join(d, "s.gml")
    write(script, 'artefact loadmesh 2 scale outdir "/base.stl" concat savemesh\n')
    p = spawn_delayed([script, art, "-o", out], 0.5)
    for serial in range(4):
        os.link(art, os.path.join(out, ".base.stl.tmp-%d-%d" % (p.pid, serial)))
    so, se = p.communicate(timeout=60)
    check(digest(art) == before, "S2: the artefact is unchanged by a hard link at a temporary name", se)
    # and an output is never renamed onto the artefact, under any name
    write(art, binary_stl(4))
    before = digest(art)
    os.link(art, os.path.join(out, "hard.stl"))
    write(script, 'artefact loadmesh 2 scale outdir "/hard.stl" concat savemesh\n')
    rc, so, se = run([script, art, "-o", out, "--unsafe"])
    check(rc == 2 and "hard.stl" in se and digest(art) == before and os.path.samefile(art, os.path.join(out, "hard.stl")),
          "S2: writing onto a hard link to the artefact is refused with exit 2 naming the file", "exit %d %r" % (rc, se))

# ---- S3: a folder inside -o switched between a real folder and a symlink out during writes
if part("s3"):
    d = os.path.join(top, "s3")
    out, outside = os.path.join(d, "out"), os.path.join(d, "outside")
    os.makedirs(os.path.join(out, "sub"))
    os.makedirs(outside)
    os.symlink(outside, os.path.join(out, "swap"))
    N = 2500
    script = os.path.join(d, "s.gml")
    write(script, '/m %s def 0 1 %d { usereg !k { m outdir "/sub/f" concat :k 10 string cvs concat ".stl" concat savemesh } '
                  'stopped { $error /errorname get == } if } for "done" =\n' % (CUBE, N - 1))
    sw = Switcher(os.path.join(out, "sub"), os.path.join(out, "swap"))
    sw.start()
    try:
        rc, so, se = run([script, "-o", out], timeout=120)
    finally:
        sw.stop()
    landed = [f for f in os.listdir(outside) if f.endswith(".stl") or ".tmp-" in f]
    temps = [f for r, _, fs in os.walk(out) for f in fs if ".tmp-" in f] + [f for f in os.listdir(outside) if ".tmp-" in f]
    check(sw.swaps > 100, "S3: the folder was switched while the script wrote (%d swaps)" % sw.swaps)
    check("done" in so, "S3: the script ran to its end", se[-500:])
    check(landed == [], "S3: no file landed outside -o (%d of %d did)" % (len(landed), N))
    check(temps == [], "S3: no temporary was left behind (%d)" % len(temps))

# ---- S4: a mesh path switched between inside and outside while a script loads it
if part("s4"):
    d = os.path.join(top, "s4")
    proj, outside, out = (os.path.join(d, n) for n in ("proj", "outside", "out"))
    os.makedirs(os.path.join(proj, "data"))
    os.makedirs(outside)
    os.makedirs(out)
    write(os.path.join(proj, "data", "m.stl"), binary_stl(4))
    write(os.path.join(outside, "m.stl"), binary_stl(7))  # the secret: 7 triangles
    os.symlink(outside, os.path.join(proj, "swap"))
    N = 6000
    script = os.path.join(proj, "s.gml")
    write(script, '0 1 %d { pop { "data/m.stl" loadmesh meshinfo /triangles get = } stopped { $error /errorname get = } if } for\n'
                  % (N - 1))
    sw = Switcher(os.path.join(proj, "data"), os.path.join(proj, "swap"))
    sw.start()
    try:
        rc, so, se = run([script, "-o", out], cwd=proj, timeout=120)
    finally:
        sw.stop()
    counts = so.split()
    check(sw.swaps > 100 and "4" in counts, "S4: the path was switched while the script read it (%d swaps, %d reads inside)"
          % (sw.swaps, counts.count("4")), se[-300:])
    check("7" not in counts, "S4: the mesh outside was never read (%d of %d reads were)" % (counts.count("7"), N))

# ---- FIFOs: `run` of one and a glTF buffer that is one give exit 2, never a hang
if part("fifo"):
    d = os.path.join(top, "fifo")
    os.makedirs(d)
    os.mkfifo(os.path.join(d, "f.gml"))
    try:
        rc, so, se = run(["-e", '"f.gml" run', "-o", d], cwd=d, timeout=20)
        check(rc == 2 and "f.gml" in se and "FIFO" in se, "a FIFO given to run is refused (exit 2)", "exit %d %r" % (rc, se))
    except subprocess.TimeoutExpired:
        check(False, "a FIFO given to run is refused (exit 2)", "it hung")
    os.mkfifo(os.path.join(d, "buf.bin"))
    gltf = {"asset": {"version": "2.0"}, "buffers": [{"uri": "buf.bin", "byteLength": 36}],
            "bufferViews": [{"buffer": 0, "byteLength": 36}],
            "accessors": [{"bufferView": 0, "componentType": 5126, "count": 3, "type": "VEC3",
                           "min": [0, 0, 0], "max": [1, 1, 0]}],
            "meshes": [{"primitives": [{"attributes": {"POSITION": 0}}]}], "nodes": [{"mesh": 0}],
            "scenes": [{"nodes": [0]}], "scene": 0}
    write(os.path.join(d, "m.gltf"), json.dumps(gltf))
    try:
        rc, so, se = run(["-e", '"m.gltf" loadmesh', "-o", d], cwd=d, timeout=20)
        check(rc == 2 and "buf.bin" in se and "FIFO" in se and len(se.strip().splitlines()) == 1,
              "a glTF whose buffer is a FIFO is refused (exit 2, one line)", "exit %d %r" % (rc, se))
    except subprocess.TimeoutExpired:
        check(False, "a glTF whose buffer is a FIFO is refused (exit 2, one line)", "it hung")
    # a FIFO as the artefact of loadmesh too
    os.mkfifo(os.path.join(d, "p.stl"))
    try:
        rc, so, se = run(["-e", '"p.stl" loadmesh', "-o", d], cwd=d, timeout=20)
        check(rc == 2 and "p.stl" in se, "a FIFO given to loadmesh is refused (exit 2)", "exit %d %r" % (rc, se))
    except subprocess.TimeoutExpired:
        check(False, "a FIFO given to loadmesh is refused (exit 2)", "it hung")

# ---- memory bombs under --max-memory: the peak stays within 10 % of the limit plus a margin
if part("memory"):
    d = os.path.join(top, "mem")
    os.makedirs(d)
    LIMIT = 500
    # Under the sanitizers (run_all.sh's second pass sets ASAN_OPTIONS) every allocation carries
    # ASan's redzones and quarantine: the bound is the Release build's, with that overhead allowed.
    MEM_BOUND = 550 * (1.25 if SANITIZED else 1)
    bombs = [
        ("prism of 400k lines", ["-e", '[ 0 1 399999 { usereg !k [ :k 1000 mod :k 1000 idiv 0 vector3 dup (0,0,1) add ] } for ] '
                                       'lines 0.3 64 prism']),
        ("a dictionary bomb", ["-e", '/d 10 dict def 0 1 50000000 { d exch 0 put } for']),
    ]
    big = os.path.join(d, "big.gml")
    with open(big, "wb") as f:
        f.truncate(3 << 30)  # sparse: takes no disk
    bombs.append(("run of a 3 GB sparse file", ["-e", '"big.gml" run']))
    stl = os.path.join(d, "big.stl")
    n = (2 << 30) // 50
    with open(stl, "wb") as f:
        f.write(b"\0" * 80 + struct.pack("<I", n))
        f.truncate(84 + 50 * n)
    bombs.append(("a sparse 2 GB STL", ["-e", '"big.stl" loadmesh']))
    for name, args in bombs:
        rc, se, peak = peak_rss(["--max-memory", str(LIMIT), "-o", d] + args, cwd=d)
        print("     %s: exit %d, peak %.0f MB under --max-memory %d" % (name, rc, peak, LIMIT))
        check(rc != 0 and "VMerror" in se and peak <= MEM_BOUND,
              "%s under --max-memory %d stops with VMerror within %.0f MB (peak %.0f MB)" % (name, LIMIT, MEM_BOUND, peak), se[-300:])
    rc, se, peak = peak_rss(["--max-memory", "100", "-o", d, "-e", '"big.stl" loadmesh'], cwd=d)
    print("     sparse 2 GB STL: exit %d, peak %.0f MB under --max-memory 100" % (rc, peak))
    check(rc != 0 and "VMerror" in se and peak <= 110 + 50,
          "a sparse 2 GB STL under --max-memory 100 is refused within 160 MB (peak %.0f MB)" % peak, se[-300:])
    os.unlink(big)
    os.unlink(stl)

# ---- solidify under --max-steps: N struts at one node stops within 2 s of a limit of 1e6 steps
# (the CPU time of the run: the machine running the suite may be shared, so its wall time is
# printed but not judged)
def run_steps_limited(code, steps=1000000):
    """gmlrun -e code under --max-steps (none when steps is None; killed after 300 s): exit code,
    stderr, CPU s, wall s."""
    t0 = time.time()
    limit = ["--max-steps", str(steps)] if steps else []
    p = subprocess.Popen([GMLRUN] + limit + ["-e", code], stdout=subprocess.DEVNULL, stderr=subprocess.PIPE,
                         cwd=tempfile.gettempdir())
    timer = threading.Timer(300, p.kill)
    timer.start()
    se = p.stderr.read().decode(errors="replace")
    _, status, ru = os.wait4(p.pid, 0)
    timer.cancel()
    return os.waitstatus_to_exitcode(status), se, ru.ru_utime + ru.ru_stime, time.time() - t0


if part("solidify"):
    for n in (10000,):
        code = ('[ 0 1 %d { usereg !k :k %s mul dup cos exch sin 0 vector3 20 mul (0,0,0) exch 2 array astore } for ] '
                'lines 0.3 8 solidify' % (n - 1, 360.0 / n))
        rc, se, cpu, dt = run_steps_limited(code)
        print("     solidify of %d struts at one node: exit %s after %.2f s CPU (%.2f s wall)" % (n, rc, cpu, dt))
        check(rc == 1 and "limitcheck" in se and cpu < 2.0 * SLOWER,
              "solidify of %d struts at one node stops with limitcheck within %.0f s under --max-steps 1e6 (%.2f s)" % (n, 2.0 * SLOWER, cpu),
              str(se)[-300:])

    # keepconnected builds the same graph: 30,000 segments through one cell (450 M pair tests)
    code = ('[ 0 1 29999 { usereg !k :k 0.012 mul dup cos exch sin 0 vector3 20 mul (0,0,0) exch 2 array astore } for ] '
            'lines (-30,-30,-1) (30,30,1) keepconnected')
    rc, se, cpu, _ = run_steps_limited(code)
    print("     keepconnected of 30000 segments through one point: exit %s after %.2f s CPU" % (rc, cpu))
    check(rc == 1 and "limitcheck" in se and cpu < 2.0 * SLOWER,
          "keepconnected of 30,000 segments through one point stops with limitcheck within %.0f s under --max-steps 1e6 (%.2f s)"
          % (2.0 * SLOWER, cpu), str(se)[-300:])

# ---- every geometry family under --max-steps (issue 22 item 5): a big input under a small limit
# stops with limitcheck in the operator doing the work, within about a second of CPU time, and
# the same script without the limit runs to its end (normal runs are unaffected). Where the whole
# takes long enough to tell, the limited run must also have stopped early, while it worked (an
# operator charged only after its work takes as long as the whole).
def star(n, r=20):
    """n segments of length r from the origin, spread round the z axis, as lines."""
    return ('[ 0 1 %d { usereg !k :k %r mul dup cos exch sin 0 vector3 %d mul (0,0,0) exch 2 array astore } for ] lines '
            % (n - 1, 360.0 / n, r))


if part("steps"):
    tmp = tempfile.mkdtemp(prefix="gml-steps-")
    BOX = '[(0,0,0) (1,0,0) (1,1,0) (0,1,0)] 0 poly2doubleface 1 0 extrude-simple pop currentbrep '
    cases = [
        # family, what, code, the operator that must stop, --max-steps, compare with the whole
        ("meshes", "mindistance of a 1M-triangle part", star(4000) + "0.3 64 prism " + star(1000) + "0.5 16 prism "
         "(45,0,0) translate mindistance pop", "mindistance", 1000000, False),
        ("lattice", "unionvolume of a 1 km strut", "[ [(0,0,0) (0,1000000,0)] ] lines 8.5 8 unionvolume pop",
         "unionvolume", 100000, True),
        ("reports", "writejson of a 1M-element array", '1000000 array "%s/big.json" writejson' % tmp, "writejson",
         550000, False),
        ("HTML reports", "htmlreport of a 1M-triangle scene", star(4000) + '0.3 64 prism /m exch def '
         '<< /scene [ [ "part" m (1,0,0) ] ] >> "%s/big.html" htmlreport' % tmp, "htmlreport", 550000, False),
        ("fit", "pullblocked of 64k vertices against 126k triangles", star(500) + "0.3 64 prism dup (0,0,1) pullblocked pop",
         "pullblocked", 1000000, True),
        ("fit", "cutballs of 20,000 lines through 2,000 balls at one point",
         star(20000) + "[ 0 1 1999 { pop [ (0,0,0) 1 ] } for ] balls 0.1 cutballs pop", "cutballs", 1000000, True),
        ("preview", "render of 3000 x 3000 pixels",
         '[[(0,0,-5) (0,0,5)]] lines 3 16 prism null 3000 "%s/big.png" render' % tmp, "render", 1000000, False),
        ("B-rep modelling", "catmullclark of a box, 6 steps", BOX + "6 catmullclark pop", "catmullclark", 60000, False),
        ("B-rep", "brep2mesh of a box subdivided 6 times", BOX + "6 catmullclark brep2mesh pop", "brep2mesh", 200000,
         False),
    ]
    for family, what, code, op, limit, compare in cases:
        at = "-e:1:%d: limitcheck" % (code.rindex(op) + 1)
        rc, se, cpu, _ = run_steps_limited(code, limit)
        print("     %s: %s under --max-steps %d: exit %s after %.2f s CPU" % (family, what, limit, rc, cpu))
        check(rc == 1 and at in se and cpu < 2.0 * SLOWER,
              "%s: %s under --max-steps %d stops with limitcheck in %s within %.0f s (%.2f s)"
              % (family, what, limit, op, 2.0 * SLOWER, cpu), se[-300:])
        left = [f for f in os.listdir(tmp)]
        check(not left, "%s: %s stopped by the limit wrote nothing" % (family, what), " ".join(left))
        rc0, se0, cpu0, _ = run_steps_limited(code, None)
        check(rc0 == 0, "%s: %s without --max-steps runs to its end (%.2f s)" % (family, what, cpu0), se0[-300:])
        if compare:
            check(cpu < 0.6 * cpu0, "%s: %s stopped while it worked: %.2f s against %.2f s for the whole"
                  % (family, what, cpu, cpu0))
        for f in os.listdir(tmp):
            os.unlink(os.path.join(tmp, f))

# ---- SIGXFSZ: a file past ulimit -f ends in exit 2 naming it, no temporary left
if part("xfsz"):
    d = os.path.join(top, "xfsz")
    os.makedirs(d)
    big = ('[ 0 1 3999 { usereg !k [ :k 100 mod :k 100 idiv 0 vector3 dup (0,0,1) add ] } for ] lines '
           '0.3 16 prism outdir "/big.stl" concat savemesh')

    def limit_fsize():
        resource.setrlimit(resource.RLIMIT_FSIZE, (1 * MB, 1 * MB))

    p = subprocess.run([GMLRUN, "-o", d, "-e", big], capture_output=True, text=True, timeout=120, preexec_fn=limit_fsize)
    left = os.listdir(d)
    check(p.returncode == 2 and "big.stl" in p.stderr and left == [],
          "a write past ulimit -f ends with exit 2 naming the file and leaves nothing",
          "exit %d %r left %r" % (p.returncode, p.stderr, left))

# ---- a 3MF is zipped in the background while the script goes on (savescene): one that fails
# (past ulimit -f) still ends the run in exit 2 naming it, leaving no part of it, though the
# script wrote its next file meanwhile; and a second write to the same path waits for the first
if part("bg3mf"):
    d = os.path.join(top, "bg3mf")
    os.makedirs(d)
    struts = '[ 0 1 3999 { usereg !k [ :k 100 mod :k 100 idiv 0 vector3 dup (0,0,1) add ] } for ] lines 0.3 32 prism'
    after = '<< /a 1 >> outdir "/after.json" concat writejson'

    def limit_fsize():
        resource.setrlimit(resource.RLIMIT_FSIZE, (1 * MB, 1 * MB))

    p = subprocess.run([GMLRUN, "-o", d, "-e", '[ [ "struts" %s ] ] outdir "/big.3mf" concat savescene %s' % (struts, after)],
                       capture_output=True, text=True, timeout=120, preexec_fn=limit_fsize)
    left = sorted(os.listdir(d))
    check(p.returncode == 2 and "big.3mf" in p.stderr and "ioerror" in p.stderr and left == ["after.json"],
          "bg3mf: a 3MF failing past ulimit -f ends in exit 2 naming it, nothing of it left, the script's next file written",
          "exit %d %r left %r" % (p.returncode, p.stderr, left))
    os.remove(os.path.join(d, "after.json"))
    p = subprocess.run([GMLRUN, "-o", d, "-e", '[ [ "struts" %s ] ] outdir "/big.3mf" concat savescene '
                        'outdir "/big.3mf" concat run' % struts],
                       capture_output=True, text=True, timeout=120, preexec_fn=limit_fsize)
    check(p.returncode == 2 and p.stderr.startswith("-e:1:") and "cannot write" in p.stderr and "big.3mf" in p.stderr
          and os.listdir(d) == [],
          "bg3mf: reading the 3MF back waits for it, and its write error is raised there, in the script",
          "exit %d %r left %r" % (p.returncode, p.stderr, os.listdir(d)))
    two = ('[ [ "first" %s ] ] outdir "/same.3mf" concat savescene [ [ "second" %s ] ] outdir "/same.3mf" concat savescene'
           % (CUBE, CUBE))
    rc, so, se = run(["-o", d, "-e", two])
    model = zipfile.ZipFile(os.path.join(d, "same.3mf")).read("3D/3dmodel.model").decode()
    check(rc == 0 and 'name="second"' in model and 'name="first"' not in model and
          not [f for f in os.listdir(d) if ".tmp-" in f],
          "bg3mf: two 3MFs to one path end with the second, no temporary left", "exit %d %s" % (rc, se))

# ---- temporaries of a KILLed run are removed by the next run into the folder
if part("stale"):
    d = os.path.join(top, "stale")
    os.makedirs(d)
    BIG = ('[ 0 1 15999 { usereg !k [ :k 100 mod :k 100 idiv 0 vector3 dup (0,0,1) add ] } for ] lines '
           '0.3 64 prism outdir "/big.obj" concat savemesh')
    p = subprocess.Popen([GMLRUN, "-o", d, "-e", BIG], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
    seen = []
    t0 = time.time()
    while time.time() - t0 < 120 and p.poll() is None and not seen:
        seen = [f for f in os.listdir(d) if ".tmp-" in f and os.path.getsize(os.path.join(d, f)) > 0]
        time.sleep(0.002)
    p.kill()
    p.wait()
    check(bool(seen), "stale: a KILLed run leaves its temporary (%s)" % seen)
    other = os.path.join(d, ".notours.tmp-file")
    write(other, "x")
    rc, so, se = run(["-o", d, "-e", CUBE + ' outdir "/small.stl" concat savemesh'])
    left = sorted(os.listdir(d))
    check(rc == 0 and left == sorted([".notours.tmp-file", "small.stl"]),
          "stale: the next run into the folder removes the KILLed run's temporary, and nothing else", "left %r %s" % (left, se))

# ---- two runs into one -o at once do not mix their files
if part("concurrent"):
    d = os.path.join(top, "conc")
    os.makedirs(d)
    script = os.path.join(top, "conc.gml")
    # four outputs, each with the run's tag in it; the tag's run is slow between its writes
    write(script, '/tag 0 default 0 1 3 { usereg !k << /tag tag /k :k >> outdir "/o" concat :k 4 string cvs concat '
                  '".json" concat writejson 0 1 200000 { pop } for } for\n')
    mixed = 0
    for round_ in range(5):
        ps = [subprocess.Popen([GMLRUN, script, "-o", d, "-D", "tag=%d" % t], stdout=subprocess.PIPE, stderr=subprocess.PIPE)
              for t in (1, 2)]
        outs = [p.communicate(timeout=120) for p in ps]
        rcs = [p.returncode for p in ps]
        tags = set()
        for k in range(4):
            with open(os.path.join(d, "o%d.json" % k)) as f:
                tags.add(json.load(f)["tag"])
        if len(tags) != 1 or any(rc not in (0, 2) for rc in rcs):
            mixed += 1
            print("     round %d: tags %r, exits %r, %r" % (round_, tags, rcs, [o[1][-200:] for o in outs]))
    check(mixed == 0, "two runs into one -o at once leave one run's whole set (%d of 5 rounds mixed)" % mixed)

import shutil  # noqa: E402
shutil.rmtree(top, ignore_errors=True)
finish()
