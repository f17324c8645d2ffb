// interp_regs.cpp: register frames: closures' environments, their recycling, and setting a
// register (as Lua's lfunc.c beside lvm.c).
#include "interp.h"

#include "names.h"

namespace gml {

namespace {
// Trivially destructible, so a thread_local access needs no guard. A collection frees at most
// what 16 MB of allocation made, about 60 000 frames; the list keeps up to that many.
thread_local void* freeFrames = nullptr;
thread_local size_t freeFrameCount = 0;
constexpr size_t kKeptFrames = size_t(1) << 16;
}  // namespace

void* RegFrame::operator new(size_t n) {
  if (n == sizeof(RegFrame) && freeFrames) {
    void* p = freeFrames;
    freeFrames = *static_cast<void**>(p);
    freeFrameCount--;
    return p;
  }
  return ::operator new(n);
}

void RegFrame::operator delete(void* p, size_t n) {
  if (n == sizeof(RegFrame) && freeFrameCount < kKeptFrames) {
    *static_cast<void**>(p) = freeFrames;
    freeFrames = p;
    freeFrameCount++;
    return;
  }
  ::operator delete(p);
}

// A usereg frame belongs to one activation of the procedure that opens it: a RegPop frame just
// below that procedure's frame restores the frame before when it returns (or is unwound). A
// procedure that is a closure of another frame runs in it the same way. Tail calls keep taking
// no stack: a RegPop already below the frame being reused stays, as it restores the right frame.

void Interp::pushLoopOfClosure(const Frame& f) {
  if (estack.fullFor(2)) execOverflow();
  if (f.body.ref.env != env_) enterEnv(f.body.ref.env);
  Frame g = f;
  g.body.flags &= uint8_t(~F_CLOSURE);  // env stays set, so the collector keeps the frame
  estack.push_back(g);
}

void Interp::enterEnv(Obj* env) {
  if (estack.empty() || estack.back().kind != FK::RegPop) {
    if (estack.full()) execOverflow();
    Frame& r = estack.grow();
    r.kind = FK::RegPop;
    r.owner = env_;
  }
  env_ = static_cast<RegFrame*>(env);
}

// The procedure or source on top of the execution stack goes on in frame env until it ends.
void Interp::setTopEnv(RegFrame* env) {
  size_t n = estack.size();
  if (n < 2 || estack[n - 2].kind != FK::RegPop) {
    if (estack.full()) execOverflow();
    Frame top = estack.back();
    Frame& r = estack.back();
    r.kind = FK::RegPop;
    r.owner = env_;
    estack.push_back(top);
  }
  env_ = env;
}

// ENTER's slow path (the loop), for a closure of a frame other than the current one: the frame
// the closure's procedure is to be run in, with kind Proc; a tail call reuses the top one.
Frame* Interp::enterClosure(bool tail, Obj* env, const OpDef* op) {
  if (estack.fullFor(tail ? 1 : 2)) {
    curOp_ = op;
    execOverflow();
  }
  if (tail) {
    tailArr_ = static_cast<ArrayObj*>(estack.back().owner);
    tailName_ = estack.back().name;
    setTopEnv(static_cast<RegFrame*>(env));
  } else {
    enterEnv(env);
    estack.grow().kind = FK::Proc;
  }
  return &estack.back();
}

void Interp::spareFrame(RegFrame* f) {
  if (spareFrames_.size() >= kSpareFrames) return;  // the collector frees it
  f->n = 0;
  f->more.clear();
  spareFrames_.push_back(f);
}

void Interp::openRegisters() {
  RegFrame* r;
  if (!spareFrames_.empty()) {
    r = spareFrames_.back();
    spareFrames_.pop_back();
  } else {
    r = make<RegFrame>();
  }
  // The frame is the running procedure's (or source's) unless usereg was its last element: then
  // that procedure has left the stack and the frame closes at once, as the activation is over.
  const Frame& t = estack.back();
  bool own = (t.kind == FK::Proc && curIp_ && t.ip == curIp_ + 1) || (t.kind == FK::Source && !curIp_);
  if (own)
    setTopEnv(r);
  else
    enterEnv(r);
}

void Interp::setReg(uint32_t name, const Value& v) {
  RegFrame* f = env_ ? env_ : globalRegs_;
  if (Value* r = f->find(name)) {
    *r = v;
    return;
  }
  if (f->n < RegFrame::kInline) {
    f->names[f->n] = name;
    f->vals[f->n++].v = v;
    return;
  }
  size_t cap = f->more.capacity();
  f->more.emplace_back(name, v);
  if (f->more.capacity() != cap) heap.account((f->more.capacity() - cap) * sizeof(f->more[0]));
}

}  // namespace gml
