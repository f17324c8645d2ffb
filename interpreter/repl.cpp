// repl.cpp: the interactive loop. With a terminal it uses readline (editing, history kept in
// ~/.gmlrun_history, completion of operator and defined names); piped, it reads plain lines.
// Each entry runs to completion; an error prints its report and keeps the stack.
#include <readline/history.h>
#include <readline/readline.h>
#include <unistd.h>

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
bool helpCommand(Interp& I, const std::string& line) {
  size_t b = line.find_first_not_of(" \t");
  if (b == std::string::npos || line.compare(b, 4, "help") != 0) return false;
  std::string rest = line.substr(b + 4);
  if (!rest.empty() && rest[0] != ' ' && rest[0] != '\t') return false;
  size_t nb = rest.find_first_not_of(" \t");
  if (nb == std::string::npos) {
    std::string s = "help NAME shows an operator's stack effect and doc. Operator families:\n";
    for (auto& t : allOpTables()) {
      s += "  " + std::string(t.family) + ":";
      for (size_t i = 0; i < t.count; i++) s += std::string(" ") + t.ops[i].name;
      s += "\n";
    }
    s += "The stack is shown after each line. quit (or Ctrl-D) leaves.\n";
    I.out.put(s);
    return true;
  }
  size_t ne = rest.find_first_of(" \t", nb);
  std::string name = rest.substr(nb, ne == std::string::npos ? std::string::npos : ne - nb);
  if (ne != std::string::npos && rest.find_first_not_of(" \t", ne) != std::string::npos) return false;
  if (!name.empty() && name[0] == '/') name = name.substr(1);
  I.push(Value::Name(intern(name)));
  I.runValue(Value::Op(findOp("help")));
  return true;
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
    using_history();
    if (!hist.empty()) read_history(hist.c_str());
    std::printf("gmlrun %s. help NAME for an operator, quit or Ctrl-D to leave.\n", GMLRUN_VERSION);
  }
  auto readLine = [&](const char* prompt, std::string& line) -> bool {
    if (tty) {
      char* l = readline(prompt);
      if (!l) return false;
      line = l;
      std::free(l);
      return true;
    }
    return bool(std::getline(std::cin, line));
  };

  std::string entry, line;
  for (;;) {
    I.out.flush();
    std::string prompt = I.depth() ? "gml[" + std::to_string(I.depth()) + "]> " : "gml> ";
    bool got = readLine(entry.empty() ? prompt.c_str() : "...> ", line);
    if (got) {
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
    if (helpCommand(I, code)) continue;
    RunResult r = I.runSource(code, "<stdin>");
    I.out.flush();
    if (!r.ok) {
      std::fputs(r.message.c_str(), stderr);
      std::fflush(stderr);
    }
    if (r.quit) break;
    printStack(I);
    if (!got) break;  // input ended inside an unfinished entry, now reported
  }
  I.out.flush();
  if (tty) std::printf("\n");
  return 0;
}

}  // namespace gml
