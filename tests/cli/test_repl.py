# test_repl.py: the REPL, piped (no terminal) and, when tmux is present, in a real terminal:
# stack display, errors that keep the stack, continuation lines, help, completion, history.
import os
import re
import shlex
import shutil
import subprocess
import tempfile
import time

from common import GMLRUN, run, check, finish

rc, out, err = run([], stdin="1 2\n3 add\n")
check(rc == 0 and "stack: 1 2\n" in out and "stack: 1 5\n" in out, "the stack is shown after each line", out)

rc, out, err = run([], stdin="1 2\n\"x\" add\n10\n")
check("typecheck in 'add'" in err and "stack: 1 2 \"x\" 10" in out, "an error is reported and the stack kept", out + err)

rc, out, err = run([], stdin="/sq {\n dup mul\n} def\n7 sq\n")
check("stack: 49" in out, "an unbalanced { continues on the next line", out + err)

rc, out, err = run([], stdin="[ 1 2\n3 ]\n<< /a\n1 >> /a get\n")
check("stack: [1 2 3] 1" in out, "[ and << continue too", out + err)

rc, out, err = run([], stdin="help add\n")
check("add  a b → a+b" in out and "Adds numbers" in out, "help NAME prints the operator's doc", out)

rc, out, err = run([], stdin="/double {2 mul} def\nhelp double\n")
check("double is defined as {2 mul}" in out, "help NAME describes a defined name", out)

rc, out, err = run([], stdin="1 quit\n2\n")
check(rc == 0 and "stack: 1" not in out.split("quit")[-1] and "stack: 1 2" not in out, "quit leaves the REPL", out)

rc, out, err = run([], stdin="{ 1 2\n")
check("syntaxerror" in err, "input ending inside { is reported", err)

# A real terminal, driven through tmux: editing, completion, history.
if shutil.which("tmux"):
    hist = tempfile.mktemp(prefix="gmlrun_hist_")
    sock = "gmlrun-test-%d" % os.getpid()
    t = ["tmux", "-L", sock]

    def send(*keys):
        subprocess.run(t + ["send-keys", "-t", "r"] + list(keys), check=True)
        time.sleep(0.4)

    def screen():
        return subprocess.run(t + ["capture-pane", "-p", "-t", "r"], capture_output=True, text=True).stdout

    env = "GMLRUN_HISTORY=%s" % hist
    subprocess.run(t + ["new-session", "-d", "-s", "r", "-x", "120", "-y", "30", "env", env, GMLRUN], check=True)
    try:
        time.sleep(0.8)
        send("3 4 mu", "Tab")          # completes to mul
        send("Enter")
        s = screen()
        check("stack: 12" in s, "tab completion finishes an operator name", s)
        send("/myvalue 5 def", "Enter")
        send("myv", "Tab", "Enter")    # completes a defined name
        s = screen()
        check("stack: 12 5" in s, "tab completion finishes a defined name", s)
        send("1 2 sub", "C-a", "9 ", "Enter")   # line editing: go to start, insert
        s = screen()
        check("stack: 12 5 9 -1" in s, "line editing (Ctrl-A, insert) works", s)
        send("C-d")
        time.sleep(0.5)
        h = open(hist).read() if os.path.exists(hist) else ""
        check("3 4 mul" in h and "/myvalue 5 def" in h, "history is saved between sessions", h)
        subprocess.run(t + ["new-session", "-d", "-s", "r2", "-x", "120", "-y", "30", "env", env, GMLRUN], check=True)
        time.sleep(0.8)
        subprocess.run(t + ["send-keys", "-t", "r2", "Up", "Up", "Enter"], check=True)
        time.sleep(0.5)
        s2 = subprocess.run(t + ["capture-pane", "-p", "-t", "r2"], capture_output=True, text=True).stdout
        check("gml> myvalue" in s2, "history is recalled in a new session (Up Up gives the entry before last)", s2)
    finally:
        subprocess.run(t + ["kill-server"], capture_output=True)
        if os.path.exists(hist):
            os.remove(hist)
else:
    print("skip terminal checks: tmux is not installed")

# Ctrl-C at a terminal (issue 15.4): it drops a half-typed line, or interrupts the running one
# with `interrupt`; either way the prompt comes back with the stack as it was before the line and
# the definitions kept. Ctrl-D still leaves, with exit status 0 (the pane is kept to read it).
if shutil.which("tmux"):
    sock = "gmlrun-intr-%d" % os.getpid()
    t = ["tmux", "-L", sock]
    hist = tempfile.mktemp(prefix="gmlrun_hist_")

    def keys(*k):
        subprocess.run(t + ["send-keys", "-t", "r:w"] + list(k), check=True)

    def pane():
        return subprocess.run(t + ["capture-pane", "-p", "-t", "r:w", "-S", "-100"], capture_output=True, text=True).stdout

    def wait_for(text, after=0, seconds=10):
        """The pane once `text` shows at or past position `after` (or as it is at the deadline)."""
        end = time.time() + seconds
        while True:
            s = pane()
            if s.find(text, after) >= 0 or time.time() > end:
                return s
            time.sleep(0.1)

    subprocess.run(t + ["new-session", "-d", "-s", "r", "-x", "120", "-y", "60", "sleep 600"], check=True)
    try:
        subprocess.run(t + ["set-window-option", "-g", "remain-on-exit", "on"], check=True)
        # The exit status is read from a shell around gmlrun (`trap : INT` keeps the shell alive
        # through Ctrl-C and leaves gmlrun SIGINT's default): tmux's own pane_dead_status can be
        # empty when it marks the pane dead at the terminal's close, before reaping the process.
        subprocess.run(t + ["new-window", "-t", "r", "-n", "w", "sh", "-c", "trap : INT; env GMLRUN_HISTORY=%s %s; echo gmlrun-exit=$?"
                            % (shlex.quote(hist), shlex.quote(GMLRUN))], check=True)
        wait_for("gml>")  # capture-pane drops trailing spaces
        keys("/x 7 def 1 2 3", "Enter")
        s = wait_for("stack: 1 2 3\n")
        mark = len(s.rstrip())
        keys("4 5 6")
        wait_for("4 5 6", mark)
        keys("C-c")
        s = wait_for("4 5 6^C\ngml[3]>", mark)
        check("4 5 6^C\ngml[3]>" in s[mark:], "the dropped line shows ^C, and a fresh prompt follows", s[mark:])
        keys("count", "Enter")
        s = wait_for("stack: 1 2 3 3", mark)
        check("stack: 1 2 3 3" in s[mark:] and "4 5 6 3" not in s, "Ctrl-C drops a half-typed line and gives a fresh prompt", s[mark:])
        keys("pop", "Enter")
        s = wait_for("stack: 1 2 3\n", mark + 1)
        mark = len(s.rstrip())
        keys("{ 1 2", "Enter")
        wait_for("...>", mark)
        keys("C-c")
        s = wait_for("...> ^C\ngml[3]>", mark)
        keys("count", "Enter")
        s = wait_for("stack: 1 2 3 3", mark)
        check("stack: 1 2 3 3" in s[mark:], "Ctrl-C drops an unfinished entry's continuation lines too", s[mark:])
        keys("pop", "Enter")
        s = wait_for("stack: 1 2 3\n", mark + 1)
        mark = len(s.rstrip())
        keys("/y 5 def { 1 add } loop", "Enter")   # runs until interrupted, changing the stack's top
        time.sleep(1.0)
        t0 = time.time()
        keys("C-c")
        s = wait_for("interrupt", mark)
        took = time.time() - t0
        s = wait_for("stack: 1 2 3\n", s.find("interrupt", mark))
        after = s[mark:]
        check("interrupt: Ctrl-C" in after and "in 'loop'" in after and took < 5,
              "Ctrl-C stops { 1 add } loop with an interrupt error (noticed in %.2f s)" % took, after)
        check(after.find("stack: 1 2 3\n", after.find("interrupt")) >= 0, "the stack is as it was before the interrupted line", after)
        keys("0 1 1 1e12 { add } for", "Enter")    # a loop that pushes and pops through a fast path
        time.sleep(0.5)
        keys("C-c")
        s = wait_for("in 'for' loop", mark)
        keys("x y", "Enter")
        s = wait_for("stack: 1 2 3 7 5", mark)
        check("stack: 1 2 3 7 5" in s[mark:], "definitions made before and within the interrupted lines are kept", s[mark:])
        keys("C-d")
        s = wait_for("gmlrun-exit=", mark)
        m = re.search(r"gmlrun-exit=(\d+)", s)
        check(m is not None and m.group(1) == "0", "Ctrl-D then ends the session with exit status 0",
              s[mark:].strip()[-300:])
    finally:
        subprocess.run(t + ["kill-server"], capture_output=True)
        if os.path.exists(hist):
            os.remove(hist)

finish()
