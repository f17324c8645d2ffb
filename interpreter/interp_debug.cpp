// interp_debug.cpp: what the interpreter tells about itself: operand-check messages, profiling
// (--profile), source positions and tracebacks (as Lua keeps ldebug.c beside lvm.c).
#include "interp.h"

#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>

#include "names.h"

namespace gml {

void Interp::opCheckFailed(const OpDef* op) {
  size_t n = size_t(op->nargs);
  if (depth() < n)
    raise(Err::stackunderflow, "needs " + std::to_string(n) + " operand" + (n == 1 ? "" : "s") + ", the stack has " +
                                   std::to_string(depth()));
  for (size_t k = 0; k < n; k++) {
    const Value& x = top(n - 1 - k);
    if (!(typeBit(x) & op->types[k]))
      raise(Err::typecheck,
            "operand " + std::to_string(k + 1) + " must be " + maskPhrase(op->types[k]) + ", got " + typeWord(x));
  }
  raise(Err::unregistered, "operand check");
}

namespace {
double processCpuSeconds() {
  timespec t;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}
}  // namespace

void Interp::profiledCall(const OpDef* op) {
  using clock = std::chrono::steady_clock;
  OpProfile& P = *profile;
  P.childTime.push_back({0, 0});
  struct Done {  // also when the body raises
    OpProfile& P;
    const OpDef* op;
    clock::time_point t0 = clock::now();
    double c0 = processCpuSeconds();
    ~Done() {
      double wall = std::chrono::duration<double>(clock::now() - t0).count(), cpu = processCpuSeconds() - c0;
      auto [cw, cc] = P.childTime.back();
      P.childTime.pop_back();
      if (!P.childTime.empty()) P.childTime.back().first += wall, P.childTime.back().second += cpu;
      auto& st = P.stats[op];
      st.calls++;
      st.self += wall - cw;
      st.cpu += cpu - cc;
    }
  } done{P, op};
#ifdef GML_CHECK_EFFECTS
  checkedCall(op);
#else
  op->fn(*this);
#endif
}

// The sanitizer build checks that each body left the number of results its entry declares.
void Interp::checkedCall(const OpDef* op) {
  size_t before = depth() - size_t(op->nargs);
  op->fn(*this);
  if (op->nres >= 0 && !quitting_ && depth() != before + size_t(op->nres)) {
    std::fprintf(stderr, "internal error: operator '%s' left %zu values, declared %d\n", op->name, depth() - before,
                 int(op->nres));
    std::abort();
  }
}

// ---------------------------------------------------------------- positions and tracebacks

uint32_t Interp::fileId(const std::string& name) {
  for (size_t i = 0; i < files_.size(); i++)
    if (files_[i] == name) return uint32_t(i);
  files_.push_back(name);
  return uint32_t(files_.size() - 1);
}

bool Interp::locateCurrent(const ArrayObj*& arr, uint32_t& name, bool& onStack) const {
  if (!curIp_) return false;
  for (size_t i = estack.size(); i-- > 0;) {
    const Frame& f = estack[i];
    if (f.kind == FK::Barrier) break;
    if (f.kind != FK::Proc) continue;
    if (f.ip == curIp_ + 1) {
      arr = static_cast<const ArrayObj*>(f.owner);
      name = f.name;
      onStack = true;
      return true;
    }
    break;
  }
  if (tailArr_ && curIp_ >= tailArr_->v.data() && curIp_ < tailArr_->v.data() + tailArr_->v.size()) {
    arr = tailArr_;
    name = tailName_;
    onStack = false;
    return true;
  }
  return false;
}

SrcPos Interp::currentPos() const {
  const ArrayObj* a;
  uint32_t name;
  bool onStack;
  if (locateCurrent(a, name, onStack) && !a->pos.empty()) return a->pos[size_t(curIp_ - a->v.data())];
  return curTokPos_;
}

std::string Interp::posString(const SrcPos& p) const {
  if (p.line == 0) return files_[p.file < files_.size() ? p.file : 0];
  return files_[p.file] + ":" + std::to_string(p.line) + ":" + std::to_string(p.col);
}

std::string Interp::currentFileDir() const {
  // The file the running token was read from, so `run` inside a library finds its neighbours.
  SrcPos p = currentPos();
  const std::string& f = files_[p.file < files_.size() ? p.file : 0];
  if (p.line == 0 || f == "-e" || f == "<stdin>" || f == "(string)") return ".";
  std::filesystem::path path(f);
  return path.has_parent_path() ? path.parent_path().string() : ".";
}

std::string Interp::traceback(size_t maxLines) const {
  std::vector<std::string> lines;
  // The procedure whose last element failed has already left the stack (a tail call): name it.
  const ArrayObj* cur;
  uint32_t curName;
  bool onStack;
  if (locateCurrent(cur, curName, onStack) && !onStack) {
    std::string line = "  in ";
    if (curName)
      line.append("'").append(nameStr(curName)).append("'");
    else
      line.append("procedure");
    if (!cur->pos.empty()) line += " at " + posString(currentPos());
    lines.push_back(line);
  }
  for (size_t i = estack.size(); i-- > 0;) {
    const Frame& f = estack[i];
    if (f.kind == FK::Proc) {
      const ArrayObj* a = static_cast<const ArrayObj*>(f.owner);
      std::string where;
      size_t k = size_t(f.ip - a->v.data());
      if (k > 0 && k - 1 < a->pos.size()) where = " at " + posString(a->pos[k - 1]);
      std::string line = "  in ";
      if (f.name)
        line.append("'").append(nameStr(f.name)).append("'");
      else
        line.append("procedure");
      lines.push_back(line + where);
    } else if (f.kind == FK::Source) {
      const SourceObj* s = static_cast<const SourceObj*>(f.owner);
      lines.push_back("  from " + files_[s->file] + ":" + std::to_string(s->line));
    } else if (isLoop(f.kind)) {
      static const char* names[] = {"", "", "for", "for", "repeat", "loop", "forall", "forall", "forall"};
      lines.push_back(std::string("  in '") + names[int(f.kind)] + "' loop");
    } else if (f.kind == FK::Barrier) {
      break;
    }
  }
  // Collapse runs of the same line (deep recursion), then cap the length.
  std::string out;
  size_t shown = 0;
  for (size_t i = 0; i < lines.size();) {
    size_t j = i;
    while (j < lines.size() && lines[j] == lines[i]) j++;
    if (shown < maxLines) {
      out += lines[i];
      if (j - i > 1) out += " (" + std::to_string(j - i) + " times)";
      out += "\n";
    }
    shown++;
    i = j;
  }
  if (shown > maxLines) out += "  ... " + std::to_string(shown - maxLines) + " more\n";
  return out;
}

}  // namespace gml
