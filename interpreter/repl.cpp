// repl.cpp: the interactive loop. With a terminal it uses readline (editing, history kept in
// ~/.gmlrun_history, completion of operator and defined names); piped, it reads plain lines.
// Each entry runs to completion; an error prints its report and keeps the stack. At a terminal
// Ctrl-C interrupts the running entry (or drops the one being typed) and the session goes on.
#include <pthread.h>
#include <readline/history.h>
#include <readline/readline.h>
#include <signal.h>
#include <sys/select.h>
#include <sys/time.h>
#include <unistd.h>

#include <cerrno>
#include <csignal>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <string>

#include "cli.h"
#include "names.h"

namespace gml {

bool needsMoreInput(const std::string& t) {
  int depth = 0;
  for (size_t i = 0; i < t.size(); i++) {
    char c = t[i];
    if (c == '%') {
      while (i < t.size() && t[i] != '\n') i++;
    } else if (c == '"') {
      i++;
      while (i < t.size() && t[i] != '"') {
        if (t[i] == '\\') i++;
        i++;
      }
      if (i >= t.size()) return true;  // open string
    } else if (c == '{' || c == '[') {
      depth++;
    } else if (c == '}' || c == ']') {
      depth--;
    } else if (c == '<' && i + 1 < t.size() && t[i + 1] == '<') {
      depth++;
      i++;
    } else if (c == '>' && i + 1 < t.size() && t[i + 1] == '>') {
      depth--;
      i++;
    }
  }
  return depth > 0;
}

namespace {

Interp* gInterp = nullptr;

// Completion candidates: operators, then names defined in the dictionaries on the stack.
char* completionGenerator(const char* text, int state) {
  static std::vector<std::string> matches;
  static size_t next;
  if (state == 0) {
    matches.clear();
    next = 0;
    std::string_view pre(text);
    for (auto& t : allOpTables())
      for (size_t i = 0; i < t.count; i++)
        if (std::string_view(t.ops[i].name).substr(0, pre.size()) == pre) matches.emplace_back(t.ops[i].name);
    for (DictObj* d : gInterp->dstack)
      for (auto& s : d->slots)
        if (s.key.type == T::Name) {
          std::string_view n = nameStr(s.key.name);
          if (n.substr(0, pre.size()) == pre) matches.emplace_back(n);
        }
    std::sort(matches.begin(), matches.end());
    matches.erase(std::unique(matches.begin(), matches.end()), matches.end());
  }
  if (next < matches.size()) return strdup(matches[next++].c_str());
  return nullptr;
}

char** complete(const char* text, int, int) {
  rl_attempted_completion_over = 1;  // no file-name completion
  return rl_completion_matches(text, completionGenerator);
}

std::string historyPath() {
  if (const char* h = std::getenv("GMLRUN_HISTORY")) return h;
  if (const char* home = std::getenv("HOME")) return std::string(home) + "/.gmlrun_history";
  return "";
}

void printStack(Interp& I) {
  size_t n = I.depth();
  if (n == 0) return;
  std::string s = "stack:";
  size_t from = n > 24 ? n - 24 : 0;
  if (from) s += " ... (" + std::to_string(from) + " more)";
  for (size_t k = from; k < n; k++) {
    s += ' ';
    std::string r = repr(I.stackBase()[k]);
    if (r.size() > 60) r = r.substr(0, 57) + "...";
    s += r;
  }
  s += '\n';
  I.out.put(s);
}

// `help`, `help NAME`: answered by the REPL itself rather than run.
bool helpCommand(Interp& I, const std::string& line, RunResult& r) {
  size_t b = line.find_first_not_of(" \t");
  if (b == std::string::npos || line.compare(b, 4, "help") != 0) return false;
  std::string rest = line.substr(b + 4);
  if (!rest.empty() && rest[0] != ' ' && rest[0] != '\t') return false;
  size_t nb = rest.find_first_not_of(" \t");
  if (nb == std::string::npos) {
    std::string s = helpOverview();
    s += "The stack is shown after each line. quit (or Ctrl-D) leaves.\n";
    I.out.put(s);
    return true;
  }
  size_t ne = rest.find_first_of(" \t", nb);
  std::string name = rest.substr(nb, ne == std::string::npos ? std::string::npos : ne - nb);
  if (ne != std::string::npos && rest.find_first_not_of(" \t", ne) != std::string::npos) return false;
  if (!name.empty() && name[0] == '/') name = name.substr(1);
  I.push(Value::Name(intern(name)));
  r = I.runValue(Value::Op(findOp("help")));
  return true;
}

// ---- Ctrl-C. At a terminal, SIGINT interrupts instead of ending the process: while a line
// runs, the interpreter raises interrupt at its next step (Interp::requestInterrupt); while a
// line is being typed, it is discarded. A third Ctrl-C before the first is noticed (a native
// operator still working) ends gmlrun as outside the REPL: temporaries removed, exit 130.
pthread_t gMainThread;
struct sigaction gOldSigint;  // the script-time handler (temporaries removed, then die)
volatile std::sig_atomic_t gRunning = 0, gReadInterrupted = 0, gPresses = 0;

extern "C" void onSigint(int sig) {
  const int savedErrno = errno;
  if (!pthread_equal(pthread_self(), gMainThread)) {
    pthread_kill(gMainThread, sig);  // a worker thread got it: requestInterrupt belongs to the main thread
  } else if (!gRunning) {
    gReadInterrupted = 1;
  } else if (gInterp->interruptPending() && gPresses >= 2) {
    ::sigaction(SIGINT, &gOldSigint, nullptr);
    ::raise(SIGINT);  // pending until this handler returns, then the old handler runs
  } else {
    if (gInterp->interruptPending()) {
      gPresses = 2;
      static const char note[] =
          "\ngmlrun: interrupt: waiting for the running operator to finish; Ctrl-C once more ends gmlrun\n";
      ssize_t w = ::write(2, note, sizeof note - 1);
      (void)w;
    } else {
      gPresses = 1;
    }
    gInterp->requestInterrupt();
    // The loop's fast paths load and store the step count, so a write landing between the two
    // is lost (the ifelse path holds it for ~25 instructions): the request is repeated every
    // 20 ms until the loop has taken it (Interp::stepLimit clears it) and the line has ended.
    struct itimerval tick {
      {0, 20000}, { 0, 20000 }
    };
    ::setitimer(ITIMER_REAL, &tick, nullptr);
  }
  errno = savedErrno;
}

extern "C" void onTick(int sig) {
  const int savedErrno = errno;
  if (!pthread_equal(pthread_self(), gMainThread))
    pthread_kill(gMainThread, sig);
  else if (gRunning && gInterp->interruptPending())
    gInterp->requestInterrupt();
  errno = savedErrno;
}

void stopTicks() {
  struct itimerval off {};
  ::setitimer(ITIMER_REAL, &off, nullptr);
}

void installSigint() {
  gMainThread = pthread_self();
  struct sigaction sa {};
  sa.sa_handler = onSigint;
  sigemptyset(&sa.sa_mask);
  sigaddset(&sa.sa_mask, SIGALRM);
  // SA_RESTART: an operator's read or write goes on; pselect, waiting for a key, still returns EINTR
  sa.sa_flags = SA_RESTART;
  ::sigaction(SIGINT, &sa, &gOldSigint);
  sa.sa_handler = onTick;
  sigemptyset(&sa.sa_mask);
  sigaddset(&sa.sa_mask, SIGINT);
  ::sigaction(SIGALRM, &sa, nullptr);
}

// readline's callback interface, so that a Ctrl-C while typing is seen between keys.
std::string gGot;
int gState = 0;  // 0 reading, 1 a line, 2 end of input
void onLine(char* l) {
  if (l) {
    gGot = l;
    std::free(l);
    gState = 1;
  } else {
    gState = 2;
  }
  rl_callback_handler_remove();
}

enum class Read { Line, End, Interrupted };

Read readTty(const char* prompt, std::string& line) {
  sigset_t intr, orig;
  sigemptyset(&intr);
  sigaddset(&intr, SIGINT);
  sigprocmask(SIG_BLOCK, &intr, &orig);  // SIGINT only inside pselect: none is missed
  sigdelset(&orig, SIGINT);
  gReadInterrupted = 0;
  gState = 0;
  rl_callback_handler_install(prompt, onLine);
  Read res = Read::End;
  for (;;) {
    if (gState) {
      res = gState == 1 ? Read::Line : Read::End;
      break;
    }
    if (gReadInterrupted) {  // as bash and python: the line is dropped, a fresh prompt follows
      gReadInterrupted = 0;
      rl_free_line_state();
      rl_callback_sigcleanup();
      rl_echo_signal_char(SIGINT);
      rl_callback_handler_remove();
      std::fputs("\n", stdout);
      std::fflush(stdout);
      res = Read::Interrupted;
      break;
    }
    fd_set fds;
    FD_ZERO(&fds);
    FD_SET(0, &fds);
    int r = pselect(1, &fds, nullptr, nullptr, nullptr, &orig);
    if (r < 0) {
      if (errno == EINTR) continue;
      rl_callback_handler_remove();
      break;
    }
    if (r > 0) rl_callback_read_char();
  }
  sigprocmask(SIG_UNBLOCK, &intr, nullptr);
  if (res == Read::Line) line = gGot;
  return res;
}

// Runs one entry. On interrupt the operand stack is put back as it was before the line and
// dictionaries the line began are ended; definitions it made stay.
RunResult runEntry(Interp& I, const std::string& code, bool tty) {
  const size_t base = I.roots.size();
  I.roots.insert(I.roots.end(), I.stackBase(), I.stackBase() + I.depth());  // kept alive meanwhile
  const size_t ndicts = I.dstack.size();
  gRunning = tty;
  RunResult r;
  if (!helpCommand(I, code, r)) r = I.runSource(code, "<stdin>");
  sigset_t intr;
  sigemptyset(&intr);
  sigaddset(&intr, SIGINT);
  sigprocmask(SIG_BLOCK, &intr, nullptr);
  gRunning = 0;
  gPresses = 0;
  if (tty) stopTicks();
  I.cancelInterrupt();  // a Ctrl-C as the line ended
  sigprocmask(SIG_UNBLOCK, &intr, nullptr);
  if (!r.ok && r.err == Err::interrupt) {
    I.truncate(0);
    for (size_t k = base; k < I.roots.size(); k++) I.push(I.roots[k]);
    while (I.dstack.size() > ndicts) I.endDict();
  }
  I.roots.resize(base);
  return r;
}

}  // namespace

int runRepl(Interp& I) {
  gInterp = &I;
  bool tty = isatty(0) && isatty(1);
  std::string hist = historyPath();
  if (tty) {
    rl_readline_name = "gmlrun";
    rl_attempted_completion_function = complete;
    rl_basic_word_break_characters = const_cast<char*>(" \t\n()[]{}<>/%\"!:.");
    rl_catch_signals = 0;  // SIGINT is ours (onSigint)
    using_history();
    if (!hist.empty()) read_history(hist.c_str());
    installSigint();
    std::printf("gmlrun %s. help NAME for an operator, quit or Ctrl-D to leave; Ctrl-C interrupts.\n", GMLRUN_VERSION);
  }
  // Piped input is no session to keep: Ctrl-C ends the run as it does a script (exit 130).
  auto readLine = [&](const char* prompt, std::string& line) -> Read {
    if (tty) return readTty(prompt, line);
    return std::getline(std::cin, line) ? Read::Line : Read::End;
  };

  std::string entry, line;
  for (;;) {
    I.out.flush();
    std::string prompt = I.depth() ? "gml[" + std::to_string(I.depth()) + "]> " : "gml> ";
    Read got = readLine(entry.empty() ? prompt.c_str() : "...> ", line);
    if (got == Read::Interrupted) {
      entry.clear();  // continuation lines too
      continue;
    }
    if (got == Read::Line) {
      entry += entry.empty() ? line : "\n" + line;
      if (needsMoreInput(entry)) continue;
    } else if (entry.empty()) {
      break;
    }
    if (entry.empty()) continue;
    if (tty) {
      add_history(entry.c_str());
      if (!hist.empty() && append_history(1, hist.c_str()) != 0) write_history(hist.c_str());  // first time: create
    }
    std::string code;
    code.swap(entry);
    RunResult r = runEntry(I, code, tty);
    I.out.flush();
    if (!r.ok) {
      std::fputs(r.message.c_str(), stderr);
      std::fflush(stderr);
    }
    if (r.quit) break;
    printStack(I);
    if (got != Read::Line) break;  // input ended inside an unfinished entry, now reported
  }
  I.out.flush();
  if (tty) std::printf("\n");
  return 0;
}

}  // namespace gml
