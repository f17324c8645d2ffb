# test_cli.py: the command line as a user meets it: options, parameters, exit statuses, messages.
import os
import tempfile

from common import ROOT, run, check, finish

with tempfile.TemporaryDirectory() as d:
    script = os.path.join(d, "s.gml")
    with open(script, "w") as f:
        f.write('/cell 10 default /name "x" default /v (1,2,3) default /flag false default\n'
                'cell == name == v == flag == artefact == outdir == args length ==\n')

    rc, out, err = run([script])
    check(rc == 0 and out.split("\n")[:7] == ["10", '"x"', "(1,2,3)", "false", "null", '"."', "0"],
          "defaults apply and artefact/outdir/args are defined", out + err)

    art = os.path.join(d, "a.obj")
    open(art, "w").write("v 0 0 0\n")
    rc, out, err = run([script, art, "-D", "cell=2.5", "-Dname=\"hello world\"", "-D", "v=(0,0,1)",
                        "-D", "flag=true", "-o", os.path.join(d, "out")])
    lines = out.split("\n")
    check(rc == 0 and lines[0] == "2.5" and lines[1] == '"hello world"' and lines[2] == "(0,0,1)" and lines[3] == "true",
          "-D sets number, string, vector and boolean parameters", out + err)
    check(lines[4] == '"%s"' % art and lines[5] == '"%s"' % os.path.join(d, "out") and lines[6] == "1",
          "artefact, outdir and args reflect the command line", out)
    check(os.path.isdir(os.path.join(d, "out")), "-o creates the output directory")

    rc, out, err = run([script, "-D", "units=cm"])
    check(rc == 2 and "unknown parameter 'units'" in err and "cell" in err,
          "an unknown -D parameter exits 2 and lists the script's parameters", err)

    rc, out, err = run([script, "-D", "cell=(1,2"])
    check(rc == 2 and "-D cell" in err, "a malformed -D value exits 2", err)

    rc, out, err = run(["-D", "cell"])
    check(rc == 2 and "name=value" in err, "-D without = exits 2", err)

    rc, out, err = run(["--frobnicate"])
    check(rc == 2 and "unknown option '--frobnicate'" in err, "an unknown option exits 2", err)

    rc, out, err = run([os.path.join(d, "missing.gml")])
    check(rc == 2 and "cannot read script" in err and "missing.gml" in err, "a missing script exits 2", err)

    rc, out, err = run([script, os.path.join(d, "missing.stl")])
    check(rc == 2 and "cannot read artefact" in err, "a missing artefact exits 2", err)

    rc, out, err = run([d])
    check(rc == 2 and "not a regular file" in err, "a directory as script exits 2", err)

    bad = os.path.join(d, "bad.gml")
    open(bad, "w").write('1 2 add ==\n/f { 1 "two" add } def\nf\n')
    rc, out, err = run([bad])
    first = err.split("\n")[0]
    check(rc == 1 and out == "3\n", "a script error exits 1 after the output before it", out + err)
    check(first == bad + ":2:14: typecheck in 'add': operand 2 must be a number or vector, got string",
          "the error line gives file:line:col, the operator, expected and found", first)
    check("in 'f' at " + bad + ":2:14" in err, "the chain of running procedures follows", err)

    rc, out, err = run(["-e", "1 2 add =", "-e", "3 4 mul ="])
    check(rc == 0 and out == "3\n12\n", "-e runs code, repeatedly, in order", out + err)

    rc, out, err = run(["-e", "/x 42 def", script])
    check(rc == 0, "-e runs before the script", err)

    rc, out, err = run(["-e", "1 2 quit 3 ="])
    check(rc == 0 and out == "", "quit ends the program with status 0", out + err)

    rc, out, err = run([script, "-i"], stdin="cell 1 add\n")
    check(rc == 0 and "stack: 11" in out, "-i drops into the REPL with the script's definitions", out + err)

    rc, out, err = run(["--max-steps", "1000", "-e", "{} loop"])
    check(rc == 1 and "limitcheck" in err, "--max-steps stops a runaway loop with limitcheck", err)

    rc, out, err = run(["--max-memory", "8", "-e", "[ 0 1 100000 { pop 1000 string } for ]"])
    check(rc == 1 and "VMerror" in err, "--max-memory stops with VMerror", err)

    rc, out, err = run(["-e", '"no/such/file.gml" run'])
    check(rc == 2 and "ioerror" in err and "no/such/file.gml" in err, "an unreadable included file exits 2", err)

with tempfile.TemporaryDirectory() as d:
    big = os.path.join(d, "amphora.stl")
    run([os.path.join(ROOT, "scripts", "examples", "amphora.gml"), "-o", d])
    tiny = os.path.join(d, "tiny.stl")
    run(["-e", '"%s" loadmesh 0.001 scale "%s" savemesh' % (big, tiny), "-o", d, "-I", d])
    rc, out, err = run([os.path.join(ROOT, "scripts", "octet_truss.gml"), tiny, "-o", d])
    check("looks like the wrong units" in err and "-D units=" in err, "a 0.12 mm artefact gets the wrong-units warning", err)
    rc, out, err = run([os.path.join(ROOT, "scripts", "octet_truss.gml"), big, "-o", d, "-D", "radius=0"])
    check(rc == 2 and "radius must be positive" in err and not os.path.exists(os.path.join(d, "amphora_base.stl")),
          "a bad parameter exits 2 and writes nothing", err)
    rc, out, err = run([os.path.join(ROOT, "scripts", "octet_truss.gml"), big, "-o", d, "-D", "split_at=1.5"])
    check(rc == 2 and "split_at must be a fraction" in err, "split_at outside 0..1 is refused", err)
    open(os.path.join(d, "garbage.stl"), "wb").write(b"\x00\x01garbage")
    rc, out, err = run([os.path.join(ROOT, "scripts", "octet_truss.gml"), os.path.join(d, "garbage.stl"), "-o", d])
    check(rc == 2 and "garbage.stl" in err and "ioerror" in err, "an unusable mesh is refused with exit status 2, naming the file", err)

rc, out, err = run(["--help"])
check(rc == 0 and "usage: gmlrun" in out and "-D name=value" in out and "--ops" in out, "--help prints usage", out)
rc, out, err = run(["--version"])
check(rc == 0 and out.startswith("gmlrun "), "--version prints the version", out)
rc, out, err = run(["--ops"])
check(rc == 0 and "  add" in out and "roll" in out and "usereg" in out and len(out.split("\n")) > 100,
      "--ops lists the operators with their docs", out[:200])

# --profile: the operators' self time, on stderr, and nothing else changes
rc, out, err = run(["--profile", "-e", "1 1 2000 { pop 100 array pop } for 42 ="])
rows = {l.split()[0]: l.split() for l in err.splitlines() if l.startswith("  ") and len(l.split()) >= 3}
check(rc == 0 and out == "42\n", "--profile leaves the output as it is", out + err)
check(err.startswith("profile: ") and "array" in rows and rows["array"][1] == "2000" and rows["for"][1] == "1",
      "--profile counts each operator's calls (2000 array, 1 for)", err)
check("(rest)" in rows, "--profile gives the rest of the run a row", err)
rc, out, err = run(["-e", "1 ="])
check("profile:" not in err, "no profile without --profile", err)

# Printing charges a step per value: a loop printing a growing stack stops at --max-steps,
# having printed no more values than the limit (found by fuzz_eval: minutes for 100 000 steps).
rc, out, err = run(["--max-steps", "100000", "-e", "0 1 0 273.0 { 0 11 10 /for stack pop } for"])
check(rc == 1 and "limitcheck" in err and "--max-steps=100000" in err, "stack in a runaway loop stops with limitcheck", err)
check(0 < out.count("\n") <= 100000, "no more values printed than the step limit (%d lines)" % out.count("\n"))

finish()
