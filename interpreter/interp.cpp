// interp.cpp: name lookup and the dispatch of what the loop hands over (names not in the cache,
// tokens, paths, the step limit). The loop itself is interp_loop.cpp; beside them:
// interp_state.cpp (stacks, allocation, collection), interp_regs.cpp (register frames),
// interp_run.cpp (entry points, errors, unwinding), interp_debug.cpp (tracebacks, profiling).
#include "interp.h"

#include <cmath>
#include <cstdio>

#include "names.h"

namespace gml {

// ---------------------------------------------------------------- lookup and dispatch

Value* Interp::lookupSlow(uint32_t name) {
  Value* found = nullptr;
  for (size_t i = dstack.size(); i-- > 0 && !found;) found = dstack[i]->findName(name);
  if (name >= ncacheSize_) {
    nameCache_.resize(Names::get().size() + 256);
    ncache_ = nameCache_.data();
    ncacheSize_ = nameCache_.size();
  }
  ncache_[name] = {gDictEpoch, found};  // undefined names are cached too, as null
  return found;
}

// callgrind on 300 k rounds of `d begin /x exch def /y x 2 mul def y pop end`: 360 M
// instructions when begin and end forgot every cached lookup, 290 M forgetting only d's names.
void Interp::forgetNames(const DictObj* d) {
  if (d->nfew > DictObj::kFewNames) {
    gDictEpoch++;
    return;
  }
  for (uint8_t k = 0; k < d->nfew; k++)
    if (d->few[k] < ncacheSize_) ncache_[d->few[k]].epoch = 0;
}

void Interp::stepLimit() {
  if (quitting_) return;
  if (interruptPending_) {
    interruptPending_ = 0;
    stepsLeft_ = interruptSaved_ > 1 ? interruptSaved_ : 1;  // what --max-steps had left
    curOp_ = nullptr;
    raise(Err::interrupt, "Ctrl-C");
  }
  if (limits.maxSteps) {
    // The message names curOp_: the operator whose work (chargeSteps, a metered kernel) ran past
    // the limit. The loop clears it before it calls here for a step of its own.
    stepsLeft_ = 1;  // every further step fails too
    raise(Err::limitcheck, "the script ran more than --max-steps=" + std::to_string(limits.maxSteps) + " steps");
  }
  stepsLeft_ = UINT64_MAX;
}

void Interp::execNameSlow(uint32_t name, Value* v) {
  if (!v) {
    curOp_ = nullptr;
    raise(Err::undefined, "'" + std::string(nameStr(name)) + "' is not defined");
  }
  switch (v->type) {
    case T::Op:
      callOp(v->op);
      return;
    case T::Array:
      if (v->flags & F_EXEC) {
        curOp_ = nullptr;
        pushProc(*v, name);
        return;
      }
      push(*v);
      return;
    default:
      if (v->flags & F_EXEC) {
        Value c = *v;
        execValue(c);
        return;
      }
      push(*v);
  }
}

static void execPath(Interp& I, const Value& p) {
  const PathObj* po = static_cast<const PathObj*>(p.ref.obj);
  I.need(1);
  Value cur = I.top();
  for (uint32_t k : po->keys) {
    if (cur.type != T::Dict)
      raise(Err::typecheck, "path ." + std::string(nameStr(k)) + " needs a dictionary, got " + typeWord(cur));
    Value* v = cur.dict()->findName(k);
    if (!v) raise(Err::undefined, "key '" + std::string(nameStr(k)) + "' is not in the dictionary");
    cur = *v;
  }
  I.top() = cur;
}

void Interp::execToken(const Value& v) {
  switch (v.type) {
    case T::Name:
      if (v.flags & F_EXEC) {
        execName(v.name);
        return;
      }
      push(v);
      return;
    case T::Op:
      callOp(v.op);
      return;
    case T::RegLoad: {
      Value* r = reg(v.name);
      if (!r) {
        curOp_ = nullptr;
        raise(Err::undefined,
              std::string("register '") + (v.aux ? ';' : ':') + std::string(nameStr(v.name)) + "' is not set");
      }
      if (r->isProc() && !v.aux)
        pushProc(*r, v.name);  // :x runs a procedure, ;x pushes it
      else
        push(*r);
      return;
    }
    case T::RegStore:
      if (depth() < 1) {
        curOp_ = nullptr;
        raise(Err::stackunderflow, "'!" + std::string(nameStr(v.name)) + "' needs a value on the stack");
      }
      setReg(v.name, top());
      pop();
      return;
    case T::Path:
      curOp_ = nullptr;
      execPath(*this, v);
      return;
    case T::Array:
      push(capture(v));
      return;  // a procedure read from a source
    default:
      push(v);
  }
}

void Interp::execValue(const Value& v) {
  if (!(v.flags & F_EXEC)) {
    push(v);
    return;
  }
  switch (v.type) {
    case T::Array:
      pushProc(v);
      return;
    case T::String: {
      // The text is copied (the string may change while it runs), so it is counted like any
      // allocation: `500000 string cvx {dup exec} loop` ran past 6 GB and --max-steps before.
      SourceObj* s = newSource(std::string(v.sv()), "(string)");
      Frame f{FK::Source};
      f.owner = s;
      pushFrame(f);
      return;
    }
    default:
      execToken(v);
  }
}

}  // namespace gml
