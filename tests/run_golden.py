#!/usr/bin/env python3
"""Golden-script runner for gmlrun.

    run_golden.py GMLRUN SCRIPT.gml          run one case (what ctest does)
    run_golden.py GMLRUN DIR_OR_SCRIPT...    run many cases, print a summary
    run_golden.py --coverage GMLRUN [DIR]    check that every operator listed by
                                             `gmlrun --ops` and every error name is used

A script carries its expectations as whole-line comments:

    % expect: TEXT              one line of stdout, in order; stdout must be exactly these
                                lines (trailing white space ignored)
    % expect error: NAME        the run fails with that PostScript error: exit status 1
                                (2 for ioerror and invalidfileaccess) and stderr's first line
                                is FILE:LINE:COL: NAME...
    % expect error: NAME in 'op'   ... and the failing operator is op
    % expect stderr: SUBSTRING  stderr contains SUBSTRING (repeatable)
    % args: ARGS                extra command-line arguments (shlex-split), before the script;
                                {here} stands for the script's folder (e.g. -I {here}/../geometry)
    % stdin: TEXT               a line of standard input (repeatable)
    % mode: repl                run `gmlrun ARGS` with the stdin lines and no script path;
                                an expected error is then looked for on any stderr line and
                                the exit status stays 0 (the REPL keeps going)
    % exit: N                   the exit status, when the above do not fix it

Stdout is always compared with the expect lines, also before an error. A script without any
expectation is refused, so that a case cannot silently assert nothing.
"""
import difflib
import os
import re
import shlex
import signal
import subprocess
import sys
import time

TIMEOUT = 20  # seconds per case

ERROR_NAMES = [
    "stackunderflow", "typecheck", "rangecheck", "undefined", "undefinedresult",
    "unmatchedmark", "invalidexit", "syntaxerror", "limitcheck", "stackoverflow",
    "execstackoverflow", "VMerror", "ioerror", "invalidfileaccess", "dictstackunderflow",
    "dictstackoverflow", "invalidaccess",
]
EXIT2_ERRORS = {"ioerror", "invalidfileaccess"}

DIRECTIVE = re.compile(r"^\s*%\s*(expect error|expect stderr|expect|args|stdin|mode|exit):(.*)$")


class Spec:
    def __init__(self):
        self.expect = []        # stdout lines
        self.error = None       # error name
        self.error_op = None    # operator named in the error line
        self.stderr = []        # substrings
        self.args = []
        self.stdin = None       # list of lines, or None
        self.mode = "script"
        self.exit = None
        self.problems = []

    def has_expectation(self):
        return bool(self.expect or self.error or self.stderr or self.exit is not None)


def _value(raw):
    """The text after 'directive:', without the one space that separates it."""
    return raw[1:] if raw.startswith(" ") else raw


def parse_spec(path):
    spec = Spec()
    try:
        with open(path, encoding="utf-8", errors="replace") as f:
            lines = f.read().splitlines()
    except OSError as e:
        spec.problems.append(f"cannot read the script: {e}")
        return spec
    for n, line in enumerate(lines, 1):
        m = DIRECTIVE.match(line)
        if not m:
            continue
        key, val = m.group(1), _value(m.group(2))
        if key == "expect":
            spec.expect.append(val.rstrip())
        elif key == "expect error":
            em = re.fullmatch(r"\s*(\w+)(?:\s+in\s+'([^']+)')?\s*", val)
            if not em:
                spec.problems.append(f"line {n}: cannot read '% expect error: {val}'")
                continue
            if spec.error:
                spec.problems.append(f"line {n}: more than one '% expect error:'")
            spec.error, spec.error_op = em.group(1), em.group(2)
        elif key == "expect stderr":
            if not val.strip():
                spec.problems.append(f"line {n}: empty '% expect stderr:'")
            spec.stderr.append(val.rstrip())
        elif key == "args":
            try:
                spec.args += shlex.split(val)
            except ValueError as e:
                spec.problems.append(f"line {n}: bad '% args:': {e}")
        elif key == "stdin":
            spec.stdin = (spec.stdin or []) + [val]
        elif key == "mode":
            mode = val.strip()
            if mode not in ("repl", "script"):
                spec.problems.append(f"line {n}: unknown mode '{mode}'")
            spec.mode = mode
        elif key == "exit":
            try:
                spec.exit = int(val.strip())
            except ValueError:
                spec.problems.append(f"line {n}: '% exit:' needs a number, got '{val.strip()}'")
    if not spec.has_expectation():
        spec.problems.append("the script has no expectations (% expect:, % expect error:, "
                             "% expect stderr: or % exit:)")
    return spec


def error_line_re(name, op):
    pat = r"^.*:\d+:\d+: " + re.escape(name) + r"\b"
    if op:
        pat += r" in '" + re.escape(op) + r"'"
    return re.compile(pat)


def run_case(gmlrun, script):
    """Runs one case; returns (ok, report text)."""
    spec = parse_spec(script)
    if spec.problems:
        return False, "\n".join(f"{script}: {p}" for p in spec.problems)

    here = os.path.dirname(os.path.abspath(script))
    cmd = [gmlrun] + [a.replace("{here}", here) for a in spec.args]
    if spec.mode == "script":
        cmd.append(script)
    stdin_text = "\n".join(spec.stdin) + "\n" if spec.stdin is not None else ""
    proc = None
    for attempt in range(3):
        try:
            proc = subprocess.run(cmd, input=stdin_text.encode(), stdout=subprocess.PIPE,
                                  stderr=subprocess.PIPE, timeout=TIMEOUT)
            break
        except subprocess.TimeoutExpired as e:
            out = (e.stdout or b"").decode(errors="replace")
            return False, (f"FAIL {script}: TIMEOUT after {TIMEOUT} s\ncommand: {shlex.join(cmd)}\n"
                           f"stdout so far:\n{out[:4000]}")
        except OSError as e:
            # The binary may be being relinked by a concurrent build: wait and try again.
            if attempt == 2:
                return False, f"FAIL {script}: cannot run {cmd[0]}: {e}"
            time.sleep(1.0)
    out = proc.stdout.decode(errors="replace")
    err = proc.stderr.decode(errors="replace")
    got = [l.rstrip() for l in out.splitlines()]
    # A final newline is not an extra empty line; a missing final newline is tolerated.

    failures = []
    if got != spec.expect:
        diff = difflib.unified_diff(spec.expect, got, "expected stdout", "actual stdout", lineterm="", n=3)
        failures.append("stdout differs:\n" + "\n".join(diff))

    if spec.exit is not None:
        want_exit = spec.exit
    elif spec.mode == "repl":
        want_exit = 0
    elif spec.error:
        want_exit = 2 if spec.error in EXIT2_ERRORS else 1
    else:
        want_exit = 0
    if proc.returncode < 0:
        try:
            sig = signal.Signals(-proc.returncode).name
        except ValueError:
            sig = f"signal {-proc.returncode}"
        failures.append(f"gmlrun CRASHED ({sig}); expected exit status {want_exit}")
    elif proc.returncode != want_exit:
        failures.append(f"exit status {proc.returncode}, expected {want_exit}")

    err_lines = err.splitlines()
    if spec.error:
        rx = error_line_re(spec.error, spec.error_op)
        what = f"'FILE:LINE:COL: {spec.error}" + (f" in '{spec.error_op}''" if spec.error_op else "'")
        if spec.mode == "repl":
            if not any(rx.search(l) for l in err_lines):
                failures.append(f"no stderr line looks like {what}")
        elif not err_lines or not rx.search(err_lines[0]):
            first = err_lines[0] if err_lines else "(stderr is empty)"
            failures.append(f"stderr's first line should look like {what}, got: {first}")
    for s in spec.stderr:
        if s not in err:
            failures.append(f"stderr does not contain: {s}")

    if not failures:
        return True, ""
    rep = [f"FAIL {script}", f"command: {shlex.join(cmd)}"]
    if spec.stdin is not None:
        rep.append("stdin:\n" + stdin_text.rstrip("\n"))
    rep += failures
    rep.append("expected stdout:\n" + "\n".join("  | " + l for l in spec.expect))
    rep.append("actual stdout:\n" + "\n".join("  | " + l for l in got))
    rep.append(f"exit status: {proc.returncode}")
    rep.append("stderr:\n" + "\n".join("  | " + l for l in err_lines))
    return False, "\n".join(rep)


# ------------------------------------------------------------------ coverage

def strip_code(text):
    """Source text with comments and strings removed, for finding operator tokens."""
    out, i, n = [], 0, len(text)
    while i < n:
        c = text[i]
        if c == "%":
            while i < n and text[i] != "\n":
                i += 1
        elif c == '"':
            i += 1
            while i < n and text[i] != '"':
                i += 2 if text[i] == "\\" else 1
            i += 1
            out.append(" ")
        else:
            out.append(c)
            i += 1
    return "".join(out)


TOKEN = re.compile(r"<<|>>|[\[\]{}()]|/{0,2}[^\s\[\]{}()<>/%\"]+")


def tokens(text):
    for t in TOKEN.findall(strip_code(text)):
        yield t


def gml_files(root):
    for d, _, files in os.walk(root):
        for f in sorted(files):
            if f.endswith(".gml") or f.endswith(".inc"):
                yield os.path.join(d, f)


def coverage(gmlrun, root):
    ops_text = subprocess.run([gmlrun, "--ops"], stdout=subprocess.PIPE, check=True).stdout.decode()
    ops = []
    for line in ops_text.splitlines():
        m = re.match(r"^  (\S+)\s", line)
        if m:
            ops.append(m.group(1))
    used, errors = {}, {}
    for path in gml_files(root):
        with open(path, encoding="utf-8", errors="replace") as f:
            text = f.read()
        rel = os.path.relpath(path, root)
        code = text
        # REPL input and -e code count as code too
        for line in text.splitlines():
            m = DIRECTIVE.match(line)
            if m and m.group(1) == "stdin":
                code += "\n" + _value(m.group(2))
            elif m and m.group(1) == "args":
                try:
                    a = shlex.split(_value(m.group(2)))
                except ValueError:
                    a = []
                code += "".join("\n" + a[k + 1] for k in range(len(a) - 1) if a[k] == "-e")
        for t in tokens(code):
            name = t.lstrip("/")
            # an executable use, or a literal name handed to help/load (e.g. /add help)
            used.setdefault(name if not t.startswith("/") else "/" + name, set()).add(rel)
        for line in text.splitlines():
            m = DIRECTIVE.match(line)
            if m and m.group(1) == "expect error":
                en = _value(m.group(2)).split()[0]
                errors.setdefault(en, set()).add(rel)
    missing_ops = [o for o in ops if o not in used]
    missing_errs = [e for e in ERROR_NAMES if e not in errors]
    print(f"operators: {len(ops) - len(missing_ops)} of {len(ops)} used")
    if missing_ops:
        print("  not used: " + " ".join(missing_ops))
    print(f"error names: {len(ERROR_NAMES) - len(missing_errs)} of {len(ERROR_NAMES)} expected uncaught")
    if missing_errs:
        print("  not covered: " + " ".join(missing_errs))
    counts = {}
    for path in gml_files(root):
        if path.endswith(".gml"):
            top = os.path.relpath(path, root).split(os.sep)[0]
            counts[top] = counts.get(top, 0) + 1
    print("cases by folder: " + ", ".join(f"{k} {v}" for k, v in sorted(counts.items())) +
          f"; total {sum(counts.values())}")
    return 0 if not missing_ops and not missing_errs else 1


# ------------------------------------------------------------------ main

def main(argv):
    if len(argv) >= 2 and argv[1] == "--coverage":
        if len(argv) < 3:
            print(__doc__)
            return 2
        root = argv[3] if len(argv) > 3 else os.path.join(os.path.dirname(os.path.abspath(__file__)), "scripts")
        return coverage(argv[2], root)
    if len(argv) < 3:
        print(__doc__)
        return 2
    gmlrun = argv[1]
    scripts = []
    for a in argv[2:]:
        if os.path.isdir(a):
            scripts += sorted(p for p in gml_files(a) if p.endswith(".gml"))
        else:
            scripts.append(a)
    if len(scripts) == 1:
        ok, rep = run_case(gmlrun, scripts[0])
        if not ok:
            print(rep)
        return 0 if ok else 1
    failed = []
    for s in scripts:
        ok, rep = run_case(gmlrun, s)
        if not ok:
            failed.append(s)
            print(rep + "\n")
    print(f"{len(scripts) - len(failed)} passed, {len(failed)} failed of {len(scripts)}")
    for s in failed:
        print("  failed: " + s)
    return 0 if not failed else 1


if __name__ == "__main__":
    sys.exit(main(sys.argv))
