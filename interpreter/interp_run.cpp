// interp_run.cpp: running code: the entry points (run, runSource, runFile, runValue), error
// handling, and unwinding the execution stack for exit, stop and errors (as Lua's ldo.c).
#include "interp.h"

#include <fstream>
#include <sstream>

#include "names.h"

namespace gml {

void Interp::unwindTo(size_t level) {
  while (estack.size() > level) {
    Frame& f = estack.back();
    if (f.kind == FK::RegPop) restoreEnv(f.owner);
    estack.pop_back();
  }
}

void Interp::exitLoop() {
  for (size_t i = estack.size(); i-- > 0;) {
    FK k = estack[i].kind;
    if (isLoop(k)) {
      unwindTo(i);
      return;
    }
    if (k == FK::Stopped || k == FK::Barrier || k == FK::Source) break;
  }
  raise(Err::invalidexit, "'exit' is not inside a loop");
}

void Interp::stop() {
  for (size_t i = estack.size(); i-- > 0;) {
    FK k = estack[i].kind;
    if (k == FK::Stopped) {
      unwindTo(i);
      push(Value::Bool(true));
      return;
    }
    if (k == FK::Barrier) break;
  }
  raise(Err::invalidexit, "'stop' is not inside 'stopped'");
}

void Interp::setError(const Error& e) {
  errordict->put(Value::Name(intern("newerror")), Value::Bool(true));
  errordict->put(Value::Name(intern("errorname")), Value::Name(intern(errName(e.code))));
  errordict->put(Value::Name(intern("command")), curOp_ ? Value::Name(intern(curOp_->name)) : Value::Null());
  // Reporting an error must not fail itself (a VMerror is being reported): no limit checks here.
  auto text = [&](std::string s) {
    StringObj* o = make<StringObj>();
    o->s = std::move(s);
    return Value::Ref(T::String, o, 0, uint32_t(o->s.size()));
  };
  errordict->put(Value::Name(intern("message")), text(e.msg));
  errordict->put(Value::Name(intern("position")), text(posString(currentPos())));
}

bool Interp::handleError(const Error& e, size_t base, RunResult& res) {
  setError(e);
  for (size_t i = estack.size(); i-- > base;) {
    if (estack[i].kind == FK::Barrier) break;
    if (estack[i].kind == FK::Stopped && e.code != Err::interrupt) {  // Ctrl-C stops the whole line
      unwindTo(i);
      *osp_++ = Value::Bool(true);  // the slack past the limit guarantees room
      // A caught error charges kErrorSteps against --max-steps: it costs ~4 us (setting up
      // $error, the message, unwinding), ~400 plain steps, and the fuzzer's slowest inputs were
      // loops of `{ 1 0 idiv } stopped` running 100 000 steps in 0.3 s. At the limit the next
      // step raises limitcheck.
      if (limits.maxSteps && !quitting_) stepsLeft_ = stepsLeft_ > kErrorSteps + 1 ? stepsLeft_ - kErrorSteps : 1;
      return true;
    }
  }
  std::string m = posString(currentPos()) + ": " + errName(e.code);
  if (curOp_) m += std::string(" in '") + curOp_->name + "'";
  if (!e.msg.empty()) m += ": " + e.msg;
  m += '\n';  // appended: "\n" + traceback() trips GCC 12's -Wrestrict false positive (PR 105329)
  m += traceback();
  if (e.whole) m = "gmlrun: " + e.msg + "\n";
  res.ok = false;
  res.err = e.code;
  res.usage = e.usage;
  res.message = m;
  unwindTo(base);
  return false;
}

RunResult Interp::run(size_t base) {
  RunResult res;
  if (limits.maxSteps && stepsLeft_ == UINT64_MAX) setMaxSteps(limits.maxSteps);  // set directly, not armed
  // Collections at least every 1/16 of the limit: what --max-memory compares (the live bytes at
  // the last collection and what was allocated since) then overshoots it by at most ~6%.
  if (limits.maxMemory) heap.capThreshold(std::max<size_t>(limits.maxMemory / 16, 1u << 20));
  for (;;) {
    try {
      loop();
      break;
    } catch (const Error& e) {
      if (!handleError(e, base, res)) break;
    } catch (const std::bad_alloc&) {
      if (!handleError(Error{Err::VMerror, "out of memory"}, base, res)) break;
    } catch (const std::length_error&) {
      if (!handleError(Error{Err::VMerror, "out of memory"}, base, res)) break;
    }
  }
  if (quitting_) {
    res.quit = true;
    unwindTo(base);
  }
  return res;
}

SourceObj* Interp::newSource(std::string text, const std::string& fileName) {
  checkAlloc(text.size());
  SourceObj* s = make<SourceObj>();
  s->text = std::move(text);
  heap.account(s->text.size());
  s->file = fileId(fileName);
  return s;
}

RunResult Interp::runSource(std::string text, const std::string& fileName) {
  SourceObj* s = newSource(std::move(text), fileName);
  size_t base = estack.size();
  Frame b{FK::Barrier};
  pushFrame(b);
  Frame f{FK::Source};
  f.owner = s;
  pushFrame(f);
  RunResult r = run(base + 1);
  unwindTo(base);
  return r;
}

RunResult Interp::runFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    RunResult r;
    r.ok = false;
    r.err = Err::ioerror;
    r.message = "cannot read '" + path + "'";
    return r;
  }
  std::stringstream ss;
  ss << in.rdbuf();
  return runSource(ss.str(), path);
}

RunResult Interp::runValue(const Value& v) {
  size_t base = estack.size();
  Frame b{FK::Barrier};
  pushFrame(b);
  RunResult r;
  try {
    execValue(v);
  } catch (const Error& e) {
    if (!handleError(e, base + 1, r)) {
      unwindTo(base);
      return r;
    }
  }
  r = run(base + 1);
  unwindTo(base);
  return r;
}

}  // namespace gml
