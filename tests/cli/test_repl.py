# test_repl.py: the REPL, piped (no terminal) and, when tmux is present, in a real terminal:
# stack display, errors that keep the stack, continuation lines, help, completion, history.
import os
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

finish()
