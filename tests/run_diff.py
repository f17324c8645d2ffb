#!/usr/bin/env python3
"""Differential test of gmlrun against Ghostscript.

usage: run_diff.py GMLRUN PROGRAM.gml [--keep] [--show-ps] [--gs=PATH]

--gs=PATH runs that Ghostscript (CMake passes the one it found, GHOSTSCRIPT); without it, the
gs on PATH.

PROGRAM.gml is written in the common subset of GML and PostScript, in GML syntax. The only
syntactic difference handled here is string literals: GML writes "like this" (escapes \\n \\t
\\r \\" \\\\ \\0 and backslash-newline), PostScript writes (like this). The runner translates
every "..." literal to a PostScript (...) string, leaves % comments and everything else alone,
and refuses a '(' or ')' outside a string (in GML that is a vector literal, which PostScript
does not have).

It then runs `GMLRUN PROGRAM.gml` and `gs -q -dNODISPLAY -dBATCH -dNOPAUSE PROGRAM.ps` and
compares their standard output token by token:
  - integers must be integers on both sides and equal;
  - reals must be reals on both sides, equal within a relative tolerance of 1e-5 (gs computes
    in 32-bit floats, gmlrun in doubles), or within 1e-6 absolutely for values near zero;
  - strings printed by == are (abc) from gs and "abc" from gmlrun: both are decoded to their
    bytes before comparing;
  - every other token must match exactly.
Both runs must agree on success (exit status 0) versus failure. When gs fails, it writes its
error report ("Error: /name in --op--", the stacks...) to stdout: that part is cut off, since
gmlrun writes its error message to stderr.

Exit status: 0 when the outputs agree, 1 when they differ, 2 on a usage or setup problem.
"""

import os
import re
import shutil
import subprocess
import sys
import tempfile

TIMEOUT = 60          # seconds, for each of the two runs
REL_TOL = 1e-5
ABS_TOL = 1e-6


class TranslateError(Exception):
    pass


# ---------------------------------------------------------------------------------------
# GML -> PostScript translation

GML_ESCAPES = {'n': '\n', 't': '\t', 'r': '\r', '"': '"', '\\': '\\', '0': '\0'}


def ps_string(content):
    """A PostScript (...) literal holding exactly the characters of content."""
    out = ['(']
    for ch in content:
        if ch in '()\\':
            out.append('\\' + ch)
        elif ch == '\n':
            out.append('\\n')
        elif ch == '\t':
            out.append('\\t')
        elif ch == '\r':
            out.append('\\r')
        elif ord(ch) < 32 or ord(ch) == 127:
            out.append('\\%03o' % ord(ch))
        else:
            out.append(ch)
    out.append(')')
    return ''.join(out)


def translate(src):
    """Translates GML source text (latin-1 decoded) to PostScript source text."""
    out = []
    i, n = 0, len(src)
    line = 1
    while i < n:
        c = src[i]
        if c == '%':                       # comment: copied as it is, to the end of the line
            j = src.find('\n', i)
            j = n if j < 0 else j
            out.append(src[i:j])
            i = j
        elif c == '"':
            start_line = line
            i += 1
            content = []
            while True:
                if i >= n:
                    raise TranslateError('line %d: unterminated string' % start_line)
                d = src[i]
                if d == '"':
                    i += 1
                    break
                if d == '\\':
                    if i + 1 >= n:
                        raise TranslateError('line %d: unterminated string' % start_line)
                    x = src[i + 1]
                    i += 2
                    if x == '\n':          # backslash-newline: a line continuation
                        line += 1
                        continue
                    if x not in GML_ESCAPES:
                        raise TranslateError('line %d: unknown escape \\%s in string' % (line, x))
                    content.append(GML_ESCAPES[x])
                    continue
                if d == '\n':
                    line += 1
                content.append(d)
                i += 1
            out.append(ps_string(''.join(content)))
        elif c in '()':
            raise TranslateError("line %d: '%s' outside a string is a GML vector literal, which "
                                 "is not in the common subset" % (line, c))
        else:
            if c == '\n':
                line += 1
            out.append(c)
            i += 1
    return ''.join(out)


# ---------------------------------------------------------------------------------------
# Output tokens

INT_RE = re.compile(r'^[+-]?\d+$')
REAL_RE = re.compile(r'^[+-]?(\d+\.\d*|\.\d+|\d+)([eE][+-]?\d+)?$')
PS_ESCAPES = {'n': '\n', 'r': '\r', 't': '\t', 'b': '\b', 'f': '\f',
              '\\': '\\', '(': '(', ')': ')'}
WORD_STOP = set(' \t\r\n\f\v()[]{}"')


def string_chars(line, j, escapes, octal=False):
    """Yields (character, whether it was escaped, the index after it) of line from j on, each
    backslash escape read through escapes (and \\ddd octal when octal); (None, True, j) for a
    backslash that ends the line."""
    while j < len(line):
        c = line[j]
        if c != '\\':
            yield c, False, j + 1
            j += 1
            continue
        if j + 1 >= len(line):
            yield None, True, j
            return
        x = line[j + 1]
        k = j + 2
        if octal and x in '01234567':
            k = j + 1
            while k < len(line) and k < j + 4 and line[k] in '01234567':
                k += 1
            x = chr(int(line[j + 1:k], 8) & 0xFF)
        else:
            x = escapes.get(x, x)
        yield x, True, k
        j = k


def lex_ps_string(line, i):
    """Parses a (...) string starting at line[i]; returns (content, next index) or None."""
    depth = 0
    out = []
    for c, escaped, after in string_chars(line, i, PS_ESCAPES, octal=True):
        if c is None:
            return None
        if not escaped and c == '(':
            depth += 1
            if depth == 1:
                continue
        elif not escaped and c == ')':
            depth -= 1
            if depth == 0:
                return ''.join(out), after
        out.append(c)
    return None


def lex_gml_string(line, i):
    """Parses a "..." string starting at line[i]; returns (content, next index) or None."""
    out = []
    for c, escaped, after in string_chars(line, i + 1, GML_ESCAPES):
        if c is None:
            return None
        if not escaped and c == '"':
            return ''.join(out), after
        out.append(c)
    return None


def classify(word):
    if INT_RE.match(word):
        return ('int', int(word))
    if REAL_RE.match(word):
        return ('real', float(word))
    return ('word', word)


def tokenize(text):
    """Splits output text into (kind, value, line number, source text) tuples. The same lexer
    reads both outputs, so raw text (from print or =) lexes the same way on both sides."""
    toks = []
    for lineno, line in enumerate(text.split('\n'), 1):
        i = 0
        while i < len(line):
            c = line[i]
            if c in ' \t\r\f\v':
                i += 1
                continue
            parsed = None
            if c == '(':
                parsed = lex_ps_string(line, i)
            elif c == '"':
                parsed = lex_gml_string(line, i)
            if parsed is not None:
                content, j = parsed
                toks.append(('str', content, lineno, line[i:j]))
                i = j
                continue
            if c in '()[]{}"':
                toks.append(('word', c, lineno, c))
                i += 1
                continue
            j = i
            while j < len(line) and line[j] not in WORD_STOP:
                j += 1
            word = line[i:j]
            kind, value = classify(word)
            toks.append((kind, value, lineno, word))
            i = j
    return toks


def same(a, b):
    if a[0] != b[0]:
        return False
    if a[0] == 'real':
        x, y = a[1], b[1]
        return abs(x - y) <= max(REL_TOL * max(abs(x), abs(y)), ABS_TOL)
    return a[1] == b[1]


GS_ERROR_RE = re.compile(r'Error: /\S+ in .*\nOperand stack:')


def strip_gs_error(out):
    """gs writes an uncaught error's report to stdout ("Error: /typecheck in --add--", then
    the stacks), right after whatever was printed before, even without a newline: cut it
    off."""
    m = None
    for m in GS_ERROR_RE.finditer(out):
        pass
    return out[:m.start()] if m else out


def show(title, text, mark_line):
    print('---- %s ----' % title)
    lines = text.split('\n')
    if lines and lines[-1] == '':
        lines.pop()
    for k, l in enumerate(lines, 1):
        print('%s%4d | %s' % ('>>' if k == mark_line else '  ', k, l))
    if mark_line is not None and mark_line > len(lines):
        print('>>     (output ends here)')


def run(cmd, cwd):
    try:
        p = subprocess.run(cmd, cwd=cwd, stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                           stdin=subprocess.DEVNULL, timeout=TIMEOUT)
    except subprocess.TimeoutExpired as e:
        return None, (e.stdout or b'').decode('latin-1'), (e.stderr or b'').decode('latin-1')
    except OSError as e:
        return -1, '', 'cannot run %s: %s' % (cmd[0], e)
    return p.returncode, p.stdout.decode('latin-1'), p.stderr.decode('latin-1')


def main(argv):
    args = [a for a in argv[1:] if not a.startswith('--')]
    flags = {a for a in argv[1:] if a.startswith('--') and not a.startswith('--gs=')}
    given = [a[len('--gs='):] for a in argv[1:] if a.startswith('--gs=')]
    if len(args) != 2 or len(given) > 1:
        print(__doc__)
        return 2
    gmlrun, prog = args
    gs = given[0] if given else shutil.which('gs')
    if gs is None or not (os.path.isfile(gs) and os.access(gs, os.X_OK)):
        print('ghostscript (gs) is not installed (%s): apt-get install ghostscript, then run cmake again'
              % (gs or 'none on PATH'))
        return 2
    if not os.path.exists(gmlrun):
        print('gmlrun not found: %s' % gmlrun)
        return 2
    with open(prog, 'rb') as f:
        src = f.read().decode('latin-1')
    try:
        ps = translate(src)
    except TranslateError as e:
        print('%s: cannot translate to PostScript: %s' % (prog, e))
        return 2
    if '--show-ps' in flags:
        print(ps)

    tmp = tempfile.mkdtemp(prefix='gmldiff_')
    try:
        psfile = os.path.join(tmp, os.path.splitext(os.path.basename(prog))[0] + '.ps')
        with open(psfile, 'wb') as f:
            f.write(ps.encode('latin-1'))
        g_rc, g_out, g_err = run([os.path.abspath(gmlrun), os.path.abspath(prog)], tmp)
        p_rc, p_out, p_err = run([gs, '-q', '-dNODISPLAY', '-dBATCH', '-dNOPAUSE', psfile], tmp)
        if '--keep' in flags:
            keep = os.path.splitext(os.path.basename(prog))[0] + '.ps'
            shutil.copy(psfile, keep)
            print('PostScript kept in %s' % keep)
    finally:
        shutil.rmtree(tmp, ignore_errors=True)

    problems = []
    if g_rc is None:
        problems.append('gmlrun timed out after %ds' % TIMEOUT)
    if p_rc is None:
        problems.append('gs timed out after %ds' % TIMEOUT)
    p_cmp = strip_gs_error(p_out) if p_rc != 0 else p_out

    g_toks, p_toks = tokenize(g_out), tokenize(p_cmp)
    first = None
    for k in range(max(len(g_toks), len(p_toks))):
        if k >= len(g_toks) or k >= len(p_toks) or not same(g_toks[k], p_toks[k]):
            first = k
            break
    g_line = p_line = None
    if first is not None:
        g_line = g_toks[first][2] if first < len(g_toks) else len(g_out.split('\n')) + 1
        p_line = p_toks[first][2] if first < len(p_toks) else len(p_cmp.split('\n')) + 1
        gt = g_toks[first][3] if first < len(g_toks) else '(end of output)'
        pt = p_toks[first][3] if first < len(p_toks) else '(end of output)'
        problems.append('outputs differ at token %d: gmlrun %r (line %d) vs gs %r (line %d)'
                        % (first + 1, gt, g_line, pt, p_line))
    if not g_toks and not p_toks:
        # Two empty outputs agree whatever either program did: such a case could not fail.
        problems.append('neither run printed anything: there is nothing to compare')
    if g_rc is not None and p_rc is not None and (g_rc == 0) != (p_rc == 0):
        problems.append('exit status differs: gmlrun %d, gs %d' % (g_rc, p_rc))

    if not problems:
        print('%s: gmlrun and gs agree (%d tokens, exit %s)' % (prog, len(g_toks),
                                                               'ok' if g_rc == 0 else 'failure'))
        return 0
    print('%s: MISMATCH' % prog)
    for pr in problems:
        print('  ' + pr)
    show('gmlrun stdout (exit %s)' % g_rc, g_out, g_line)
    if g_err.strip():
        print('---- gmlrun stderr ----')
        print(g_err.rstrip())
    show('gs stdout (exit %s)%s' % (p_rc, ', error report cut' if p_cmp != p_out else ''),
         p_cmp, p_line)
    if p_cmp != p_out:
        print('---- gs error report ----')
        print(p_out[len(p_cmp):].strip('\n'))
    if p_err.strip():
        print('---- gs stderr ----')
        print(p_err.rstrip())
    return 1


if __name__ == '__main__':
    sys.exit(main(sys.argv))
