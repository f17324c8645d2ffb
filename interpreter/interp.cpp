// interp.cpp: the execution loop, name lookup, operator dispatch, error handling and unwinding.
// Everything a script does passes through Interp::loop; it never calls itself.
#include "interp.h"

#include <sys/mman.h>

#include <chrono>
#include <cmath>
#include <ctime>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "names.h"

namespace gml {

void Out::flush() {
  if (!buf.empty()) {
    std::fwrite(buf.data(), 1, buf.size(), stdout);
    buf.clear();
  }
  std::fflush(stdout);
}

namespace {
// The stacks are large (8 MB and 6 MB) and mostly never touched: their own zero-page mappings,
// apart from the heap that main() sets up for huge pages, keep an empty program at 7 MB RSS.
void* mapZeroed(size_t bytes) {
  void* p = mmap(nullptr, bytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS | MAP_NORESERVE, -1, 0);
  if (p == MAP_FAILED) throw std::bad_alloc();
  return p;
}
}  // namespace

FrameStack::FrameStack(size_t cap) : bytes_(cap * sizeof(Frame)) {
  buf_ = top_ = static_cast<Frame*>(mapZeroed(bytes_));
}
FrameStack::~FrameStack() { munmap(buf_, bytes_); }

// Frames are referenced while new ones are pushed; the fixed block keeps those references valid.
Interp::Interp() : estack(Limits{}.estack + 4) {
  intern("");  // name id 0: anonymous
  // A little slack past the limit lets error handling push `true` even on a full stack.
  ostoreBytes_ = (kStackGuard + limits.ostack + 16) * sizeof(Value);
  ostore_ = static_cast<Value*>(mapZeroed(ostoreBytes_));
  obase_ = osp_ = ostore_ + kStackGuard;  // the guard stays null: the loop's fast paths rely on it
  olimit_ = obase_ + limits.ostack;
  estack.setLimit(limits.estack);
  files_.push_back("?");

  systemdict = make<DictObj>(1024);
  userdict = make<DictObj>(256);
  errordict = make<DictObj>(16);
  params = make<DictObj>(16);
  globalRegs_ = make<RegFrame>();
  registerOps();
  systemdict->put(Value::Name(intern("systemdict")), Value::Ref(T::Dict, systemdict));
  systemdict->put(Value::Name(intern("userdict")), Value::Ref(T::Dict, userdict));
  systemdict->put(Value::Name(intern("$error")), Value::Ref(T::Dict, errordict));
  systemdict->put(Value::Name(intern("true")), Value::Bool(true));
  systemdict->put(Value::Name(intern("false")), Value::Bool(false));
  systemdict->put(Value::Name(intern("null")), Value::Null());
  errordict->put(Value::Name(intern("newerror")), Value::Bool(false));
  dstack = {systemdict, userdict};
}

Interp::~Interp() { munmap(ostore_, ostoreBytes_); }

void Interp::stackFull() {
  raise(Err::stackoverflow, "operand stack is full (" + std::to_string(limits.ostack) + " entries)");
}

void Interp::execOverflow() {
  raise(Err::execstackoverflow, "execution stack is full (" + std::to_string(limits.estack) + " frames): runaway recursion?");
}

void Interp::registerOps() {
  for (const OpTable& t : allOpTables())
    for (size_t k = 0; k < t.count; k++) systemdict->put(Value::Name(intern(t.ops[k].name)), Value::Op(&t.ops[k]));
}

// ---------------------------------------------------------------- allocation

static constexpr size_t kMaxElements = size_t(1) << 28;  // 268 M elements / bytes per object

static void checkSize(size_t n, const char* what) {
  if (n > kMaxElements)
    raise(Err::limitcheck, std::string(what) + " of " + std::to_string(n) + " elements is over the limit of " +
                               std::to_string(kMaxElements));
}

// Refuses an allocation that would take the heap past --max-memory, before it is made.
// Allocation charges a step per 64 bytes (Interp::chargeSteps), so --max-steps bounds the time
// spent clearing memory: `{100000 array pop} loop` took 4.7 s in 100 000 steps before.
void Interp::checkAlloc(size_t bytes) {
  chargeSteps(bytes / 64);
  checkMemory(bytes);
}

void Interp::checkMemory(size_t bytes) {
  if (limits.maxMemory && memoryInUse() + bytes > limits.maxMemory)
    raise(Err::VMerror, "allocating " + (bytes >= (1u << 20) ? std::to_string(bytes >> 20) + " MB" : std::to_string(bytes) + " bytes") +
                            " would pass --max-memory (" + std::to_string(limits.maxMemory >> 20) + " MB, " +
                            std::to_string(memoryInUse() >> 20) + " MB in use)");
}

Value Interp::newString(size_t len, char fill) {
  checkSize(len, "a string");
  checkAlloc(len);
  StringObj* s = make<StringObj>();
  s->s.assign(len, fill);
  heap.account(len);
  return Value::Ref(T::String, s, 0, uint32_t(len));
}

Value Interp::newString(std::string_view sv) {
  checkSize(sv.size(), "a string");
  checkAlloc(sv.size());
  StringObj* s = make<StringObj>();
  s->s.assign(sv);
  heap.account(sv.size());
  return Value::Ref(T::String, s, 0, uint32_t(sv.size()));
}

Value Interp::newArray(size_t n, bool exec) {
  checkSize(n, "an array");
  checkAlloc(n * sizeof(Value));
  ArrayObj* a = make<ArrayObj>();
  a->v.assign(n, Value());
  heap.account(n * sizeof(Value));
  return Value::Ref(T::Array, a, 0, uint32_t(n), exec);
}

Value Interp::newDict(uint32_t cap) {
  checkSize(cap, "a dictionary");
  chargeSteps(std::min<uint32_t>(cap, 1u << 16));  // ~2 slots of 32 bytes an entry, capped as DictObj does
  DictObj* d = make<DictObj>(cap);
  heap.account(d->slots.size() * sizeof(DictObj::Slot));
  return Value::Ref(T::Dict, d);
}

static bool isLoop(FK k) {
  return k == FK::ForI || k == FK::ForR || k == FK::Repeat || k == FK::Loop || k == FK::ForallA ||
         k == FK::ForallD || k == FK::ForallS;
}

void Interp::collectGarbage() {
  for (Value* p = obase_; p < osp_; p++) heap.mark(*p);
  for (const Frame& f : estack) {
    heap.mark(f.owner);
    if (isLoop(f.kind)) heap.mark(f.body);  // other kinds leave body unset
  }
  for (DictObj* d : dstack) heap.mark(d);
  heap.mark(systemdict);
  heap.mark(userdict);
  heap.mark(errordict);
  heap.mark(params);
  heap.mark(env_);  // RegPop frames hold the frames to go back to, as their owner
  heap.mark(globalRegs_);
  for (RegFrame* f : spareFrames_) heap.mark(f);
  for (auto& r : roots) heap.mark(r);
  heap.mark(tailArr_);
  heap.finishMarkAndSweep();
  gDictEpoch++;  // no cached lookup may point into a freed dictionary
  if (limits.maxMemory && memoryInUse() > limits.maxMemory)
    raise(Err::VMerror, "memory in use (" + std::to_string(memoryInUse() >> 20) + " MB) is over --max-memory");
}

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
    stepsLeft_ = 1;  // every further step fails too
    curOp_ = nullptr;
    raise(Err::limitcheck, "the script ran more than --max-steps=" + std::to_string(limits.maxSteps) + " steps");
  }
  stepsLeft_ = UINT64_MAX;
}

void Interp::opCheckFailed(const OpDef* op) {
  size_t n = size_t(op->nargs);
  if (depth() < n)
    raise(Err::stackunderflow, "needs " + std::to_string(n) + " operand" + (n == 1 ? "" : "s") + ", the stack has " +
                                   std::to_string(depth()));
  for (size_t k = 0; k < n; k++) {
    const Value& x = top(n - 1 - k);
    if (!(typeBit(x) & op->types[k]))
      raise(Err::typecheck, "operand " + std::to_string(k + 1) + " must be " + maskPhrase(op->types[k]) + ", got " +
                                typeWord(x));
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

void Interp::execNameSlow(uint32_t name, Value* v) {
  if (!v) {
    curOp_ = nullptr;
    raise(Err::undefined, "'" + std::string(nameStr(name)) + "' is not defined");
  }
  switch (v->type) {
    case T::Op: callOp(v->op); return;
    case T::Array:
      if (v->flags & F_EXEC) {
        curOp_ = nullptr;
        pushProc(*v, name);
        return;
      }
      push(*v);
      return;
    default:
      if (v->flags & F_EXEC) { Value c = *v; execValue(c); return; }
      push(*v);
  }
}

static void execPath(Interp& I, const Value& p) {
  const PathObj* po = static_cast<const PathObj*>(p.ref.obj);
  I.need(1);
  Value cur = I.top();
  for (uint32_t k : po->keys) {
    if (cur.type != T::Dict) raise(Err::typecheck, "path ." + std::string(nameStr(k)) + " needs a dictionary, got " + typeWord(cur));
    Value* v = cur.dict()->findName(k);
    if (!v) raise(Err::undefined, "key '" + std::string(nameStr(k)) + "' is not in the dictionary");
    cur = *v;
  }
  I.top() = cur;
}

void Interp::execToken(const Value& v) {
  switch (v.type) {
    case T::Name:
      if (v.flags & F_EXEC) { execName(v.name); return; }
      push(v);
      return;
    case T::Op: callOp(v.op); return;
    case T::RegLoad: {
      Value* r = reg(v.name);
      if (!r) {
        curOp_ = nullptr;
        raise(Err::undefined, std::string("register '") + (v.aux ? ';' : ':') + std::string(nameStr(v.name)) + "' is not set");
      }
      if (r->isProc() && !v.aux) pushProc(*r, v.name);  // :x runs a procedure, ;x pushes it
      else push(*r);
      return;
    }
    case T::RegStore:
      if (depth() < 1) { curOp_ = nullptr; raise(Err::stackunderflow, "'!" + std::string(nameStr(v.name)) + "' needs a value on the stack"); }
      setReg(v.name, top());
      pop();
      return;
    case T::Path: curOp_ = nullptr; execPath(*this, v); return;
    case T::Array: push(capture(v)); return;  // a procedure read from a source
    default: push(v);
  }
}

void Interp::execValue(const Value& v) {
  if (!(v.flags & F_EXEC)) { push(v); return; }
  switch (v.type) {
    case T::Array: pushProc(v); return;
    case T::String: {
      // The text is copied (the string may change while it runs), so it is counted like any
      // allocation: `500000 string cvx {dup exec} loop` ran past 6 GB and --max-steps before.
      SourceObj* s = newSource(std::string(v.sv()), "(string)");
      Frame f{FK::Source};
      f.owner = s;
      pushFrame(f);
      return;
    }
    default: execToken(v);
  }
}

// ---------------------------------------------------------------- registers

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
  if (own) setTopEnv(r);
  else enterEnv(r);
}

void Interp::setReg(uint32_t name, const Value& v) {
  RegFrame* f = env_ ? env_ : globalRegs_;
  if (Value* r = f->find(name)) { *r = v; return; }
  if (f->n < RegFrame::kInline) {
    f->names[f->n] = name;
    f->vals[f->n++].v = v;
    return;
  }
  size_t cap = f->more.capacity();
  f->more.emplace_back(name, v);
  if (f->more.capacity() != cap) heap.account((f->more.capacity() - cap) * sizeof(f->more[0]));
}

// ---------------------------------------------------------------- unwinding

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
    if (isLoop(k)) { unwindTo(i); return; }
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

// ---------------------------------------------------------------- the loop

// Results written in place over an operand of the same size: whole Values cost 9 instructions
// each, these 2 or 3 (the other fields are unused by integers and booleans).
static inline void setInt(Value* a, int64_t x) {
  a->flags = 0;
  a->i = x;
}
static inline void setBool(Value* a, bool x) {
  a->type = T::Bool;
  a->flags = 0;
  a->i = 0;
  a->b = x;
}

// The inline fast paths (Inl in registry.h): the commonest operators on their commonest operands
// run here, without the call through the table, the generic checks or the body's general cases.
// Whatever they do not cover (other types, too few operands, overflow, an error) goes to callOp,
// which checks and reports exactly as before. Below the operand stack's base lie kStackGuard
// null values, so a type test on a missing operand fails and sends it there too.
void Interp::loop() {
  Frame* fp;
  for (;;) {
    // Every run sits on a Barrier frame, which ends this loop; quit and --max-steps make
    // stepsLeft_ reach zero, so one decrement covers both.
    if (heap.pending) collectGarbage();
    if (__builtin_expect(--stepsLeft_ == 0, 0)) {
      stepLimit();
      if (quitting_) return;
    }
    fp = &estack.back();
    switch (fp->kind) {
      case FK::Proc:
      proc: {
        // Runs elements while a procedure frame is on top, without going back through the frame
        // switch: a tail call or a procedure pushed by an element is picked up here too.
        // ip, end and sp (the operand stack top) live in registers; SAVE writes them back to
        // fp->ip, curIp_ and osp_ before anything else may look: a call, an error, a new frame.
        // fib(32) with bind: 0.49 s cpu before the fast paths and register-held ip/sp, 0.25 s after
        // (same run, alternating); callgrind on fib(24): 105 M instructions before, 54 M after.
        const Value* ip = fp->ip;
        const Value* end = fp->end;
        Value* sp = osp_;
#define SAVE() (osp_ = sp, curIp_ = ip - 1, fp->ip = ip)
        // Pushes a procedure frame and runs it here; counts a step, so endless recursion or
        // loops built from fast paths still meet --max-steps.
#define ENTER_(procv, nameid, opdef, checkEnv)               \
  do {                                                       \
    const Value& pv_ = (procv);                              \
    if (__builtin_expect(--stepsLeft_ == 0, 0)) {            \
      SAVE();                                                \
      stepLimit();                                           \
      if (quitting_) return;                                 \
    }                                                        \
    if ((checkEnv) && __builtin_expect(pv_.flags & F_CLOSURE, 0) && \
        pv_.ref.env != env_) { /* a closure of another frame */ \
      SAVE();                                                \
      fp = enterClosure(ip == end, pv_.ref.env, (opdef));    \
    } else if (ip == end) { /* a tail call: the new body takes this frame */ \
      tailArr_ = static_cast<ArrayObj*>(fp->owner);          \
      tailName_ = fp->name;                                  \
    } else {                                                 \
      if (__builtin_expect(estack.full(), 0)) {              \
        SAVE();                                              \
        curOp_ = (opdef);                                    \
        execOverflow();                                      \
      }                                                      \
      fp->ip = ip;                                           \
      fp = &estack.grow();                                   \
      fp->kind = FK::Proc;                                   \
    }                                                        \
    fp->name = (nameid);                                     \
    ip = pv_.elems();                                        \
    end = ip + pv_.len;                                      \
    fp->end = end;                                           \
    fp->owner = pv_.ref.obj;                                 \
  } while (0)
        // ENTER_PLAIN: the caller has seen that the procedure is not a closure (F_CLOSURE clear).
#define ENTER(procv, nameid, opdef) ENTER_(procv, nameid, opdef, true)
#define ENTER_PLAIN(procv, nameid, opdef) ENTER_(procv, nameid, opdef, false)
        // Threaded dispatch (GNU labels as values, GCC and Clang): every element jumps through
        // one table, operators by their inline code and other values by type, and each handler
        // ends with its own copy of that jump (NEXT), so the branch predictor sees one indirect
        // jump per handler instead of a type test chain and one shared switch.
        // fib(35): 0.83 s user cpu with the switch, 0.68 s with this (medians of 5, alternating; gs
        // 1.48 s); callgrind on fib(25): 80.9 M instructions before, 72.9 M after, so most of the
        // gain is fewer mispredicted jumps. The other bench programs: same or fewer instructions.
        static void* const kDispatch[] = {
            // by type (T); T::Op is never dispatched on its type
            &&lit, &&lit, &&lit, &&lit, &&lit, &&name, &&lit, &&lit, &&lit, &&lit, &&array, &&lit,
            &&token, &&token, &&token, &&lit, &&lit, &&lit, &&lit, &&lit, &&lit, &&lit, &&lit,
            // operators by inline code (Inl), from kOpBase
            &&callop, &&i_add, &&i_sub, &&i_mul, &&i_lt, &&i_le, &&i_gt, &&i_ge, &&i_eq, &&i_ne,
            &&i_dup, &&i_exch, &&i_pop, &&i_index, &&i_if, &&i_ifelse, &&i_get, &&i_put};
        constexpr unsigned kOpBase = unsigned(T::Count);
        static_assert(sizeof(kDispatch) / sizeof(void*) == kOpBase + unsigned(Inl::Count));
        static_assert(T::Name == T(5) && T::Op == T(6) && T::Array == T(10) && T::RegLoad == T(12) &&
                      T::RegStore == T(13) && T::Path == T(14) && T::Count == T(23));
        const Value* v;  // the element being run; for a name that finds an operator, the operator
        Value *a, *b, *c;
        int64_t r;
        // The operator's aux is its inline code: fib(32) 8% less cpu than loading op->inl after op.
#define NEXT()                                                                          \
  do {                                                                                  \
    if (ip == end) goto done;                                                           \
    v = ip++;                                                                           \
    goto* kDispatch[v->type == T::Op ? kOpBase + v->aux : unsigned(v->type)];           \
  } while (0)
#define OPNEXT()  \
  do {            \
    sp = b;       \
    NEXT();       \
  } while (0)
        NEXT();
      done:  // this procedure is done: go on with the one below, if it is one
        estack.pop_back();
        fp = &estack.back();
        if (fp->kind != FK::Proc) goto leave;
        ip = fp->ip;
        end = fp->end;
        NEXT();
      name:
        if (v->flags & F_EXEC) {
          Value* d = lookup(v->name);
          if (d && d->type == T::Op) {
            v = d;
            goto* kDispatch[kOpBase + d->aux];
          } else if (d && d->type == T::Array && d->flags == F_EXEC) {
            ENTER_PLAIN(*d, v->name, nullptr);  // a closure goes to execNameSlow
            NEXT();
          } else if (d && !(d->flags & F_EXEC)) {  // a variable: its value is pushed
            v = d;
            goto lit;
          } else {
            SAVE();
            popIfLast(fp, ip == end);
            execNameSlow(v->name, d);
            goto general;
          }
        }
        goto lit;
      token:  // :x, !x, .a.b
        SAVE();
        popIfLast(fp, ip == end);
        execToken(*v);
        goto general;
      array:
        // `bool {..} if` and `bool {..} {..} ifelse` in a bound body run without pushing
        // the procedures. fib(24): 51 M instructions with this, 54 M without; fib(32) 3%
        // less cpu. Not when the frame or the step limit would fail: those report with the
        // operands on the stack, as ever. A closure (made at run time) takes the plain path.
        if (v->flags == F_EXEC) {  // a procedure, not yet a closure
          if (sp[-1].type == T::Bool && ip != end && !estack.full() && stepsLeft_ > 1) {
            if (ip->type == T::Op && Inl(ip->aux) == Inl::If) {
              const OpDef* ifop = ip->op;
              ip++;
              if ((--sp)->b) ENTER_PLAIN(*v, 0, ifop);
              NEXT();
            }
            if (end - ip >= 2 && ip->type == T::Array && ip->flags == F_EXEC &&
                ip[1].type == T::Op && Inl(ip[1].aux) == Inl::IfElse) {
              const Value& other = *ip;
              const OpDef* ifop = ip[1].op;
              ip += 2;
              ENTER_PLAIN((--sp)->b ? *v : other, 0, ifop);
              NEXT();
            }
          }
          // Pushed while a register frame is current, it keeps that frame (a closure). Run at
          // once above, it runs in the current frame, which is the same.
          if (env_) {
            if (__builtin_expect(sp >= olimit_, 0)) {
              SAVE();
              curOp_ = nullptr;
              stackFull();
            }
            *sp = *v;
            sp->ref.env = env_;
            sp->flags |= F_CLOSURE;
            env_->captured = true;
            sp++;
            NEXT();
          }
        }
        goto lit;
      lit:  // pushed as it is
        if (__builtin_expect(sp >= olimit_, 0)) {
          SAVE();
          curOp_ = nullptr;
          stackFull();
        }
        *sp++ = *v;
        NEXT();
      // add, sub, mul: integers unless they overflow, finite reals; anything else is the
      // operator's own body (mixed types, overflow to real, errors).
#define GML_ARITH(LABEL, OVERFLOW, OP)                                                   \
  LABEL:                                                                                 \
  a = sp - 2;                                                                            \
  b = sp - 1;                                                                            \
  if (a->type == T::Int && b->type == T::Int) {                                          \
    if (OVERFLOW(a->i, b->i, &r)) goto callop;                                           \
    setInt(a, r);                                                                        \
  } else if (a->type == T::Real && b->type == T::Real && std::isfinite(a->r OP b->r)) { \
    a->flags = 0;                                                                        \
    a->r = a->r OP b->r;                                                                 \
  } else {                                                                               \
    goto callop;                                                                         \
  }                                                                                      \
  OPNEXT();
      GML_ARITH(i_add, __builtin_add_overflow, +)
      GML_ARITH(i_sub, __builtin_sub_overflow, -)
      GML_ARITH(i_mul, __builtin_mul_overflow, *)
#undef GML_ARITH
      // Comparisons of two integers; `order` in logic.cpp gives the same answers.
      i_lt:
        a = sp - 2;
        b = sp - 1;
        if (a->type != T::Int || b->type != T::Int) goto callop;
        setBool(a, a->i < b->i);
        OPNEXT();
      i_le:
        a = sp - 2;
        b = sp - 1;
        if (a->type != T::Int || b->type != T::Int) goto callop;
        setBool(a, a->i <= b->i);
        OPNEXT();
      i_gt:
        a = sp - 2;
        b = sp - 1;
        if (a->type != T::Int || b->type != T::Int) goto callop;
        setBool(a, a->i > b->i);
        OPNEXT();
      i_ge:
        a = sp - 2;
        b = sp - 1;
        if (a->type != T::Int || b->type != T::Int) goto callop;
        setBool(a, a->i >= b->i);
        OPNEXT();
      i_eq:
        a = sp - 2;
        b = sp - 1;
        if (a->type != T::Int || b->type != T::Int) goto callop;
        setBool(a, a->i == b->i);
        OPNEXT();
      i_ne:
        a = sp - 2;
        b = sp - 1;
        if (a->type != T::Int || b->type != T::Int) goto callop;
        setBool(a, a->i != b->i);
        OPNEXT();
      i_dup:
        a = sp - 2;
        b = sp - 1;
        if (sp <= obase_ || sp >= olimit_) goto callop;
        *sp = *b;
        sp++;
        NEXT();
      i_exch:
        a = sp - 2;
        b = sp - 1;
        if (sp - obase_ < 2) goto callop;
        std::swap(*a, *b);
        NEXT();
      i_pop:
        a = sp - 2;
        b = sp - 1;
        if (sp <= obase_) goto callop;
        OPNEXT();
      i_index:
        a = sp - 2;
        b = sp - 1;
        if (b->type != T::Int || b->i < 0 || b->i >= sp - obase_ - 1) goto callop;
        *b = b[-1 - b->i];
        NEXT();
      i_if:
        a = sp - 2;
        b = sp - 1;
        if (a->type != T::Bool || b->type != T::Array || !(b->flags & F_EXEC)) goto callop;
        if (a->b) ENTER(*b, 0, v->op);  // the operands stay on the stack if this throws
        sp = a;
        NEXT();
      i_ifelse:
        a = sp - 2;
        b = sp - 1;
        c = sp - 3;
        if (c->type != T::Bool || a->type != T::Array || !(a->flags & F_EXEC) || b->type != T::Array ||
            !(b->flags & F_EXEC))
          goto callop;
        ENTER(c->b ? *a : *b, 0, v->op);
        sp = c;
        NEXT();
      i_get:
        a = sp - 2;
        b = sp - 1;
        if (b->type != T::Int || b->i < 0 || b->i >= int64_t(a->len)) goto callop;
        if (a->type == T::Array) *a = Value(a->elems()[b->i]);
        else if (a->type == T::String) *a = Value::Int(uint8_t(a->chars()[b->i]));
        else goto callop;
        OPNEXT();
      i_put:
        a = sp - 2;
        b = sp - 1;
        c = sp - 3;
        if (a->type != T::Int || a->i < 0 || a->i >= int64_t(c->len)) goto callop;
        if (c->type == T::Array) c->elems()[a->i] = *b;
        else if (c->type == T::String && b->type == T::Int && b->i >= 0 && b->i <= 255) c->chars()[a->i] = char(b->i);
        else goto callop;
        sp = c;
        NEXT();
      callop:  // an operator without a fast path, or a case its fast path does not cover
        SAVE();
        popIfLast(fp, ip == end);
        callOp(v->op);
      general:  // something was called: the operand stack, the frames or the heap may have changed
        sp = osp_;
        if (heap.pending) collectGarbage();
        if (__builtin_expect(--stepsLeft_ == 0, 0)) {
          stepLimit();
          if (quitting_) return;
        }
        fp = &estack.back();
        if (fp->kind != FK::Proc) break;  // a loop, a source or the barrier: the frame switch
        ip = fp->ip;
        end = fp->end;
        NEXT();
#undef NEXT
#undef OPNEXT
        break;
      leave:
        osp_ = sp;
        break;
#undef ENTER
#undef ENTER_PLAIN
#undef ENTER_
#undef SAVE
      }
      case FK::Source: {
        SourceObj* s = static_cast<SourceObj*>(fp->owner);
        Value v;
        SrcPos p;
        if (!readObject(*s, v, p)) { estack.pop_back(); break; }
        curIp_ = nullptr;
        curTokPos_ = p;
        execToken(v);
        break;
      }
      // The loops push the next round's body and go straight to it.
      case FK::ForI: {
        Frame& f = *fp;
        bool done = f.flag ? (f.b.i >= 0 ? double(f.a.i) > f.c.r : double(f.a.i) < f.c.r)
                           : (f.b.i >= 0 ? f.a.i > f.c.i : f.a.i < f.c.i);
        if (done) { estack.pop_back(); break; }
        push(Value::Int(f.a.i));
        if (__builtin_add_overflow(f.a.i, f.b.i, &f.a.i)) {  // the counter cannot pass the limit: last round
          Value body = f.body;
          estack.pop_back();
          pushProcFrame(body);
        } else {
          pushProcFrame(f.body);
        }
        fp = &estack.back();
        goto proc;
      }
      case FK::ForR: {
        Frame& f = *fp;
        if (f.b.r >= 0 ? f.a.r > f.c.r : f.a.r < f.c.r) { estack.pop_back(); break; }
        push(Value::Real(f.a.r));
        f.a.r += f.b.r;
        pushProcFrame(f.body);
        fp = &estack.back();
        goto proc;
      }
      case FK::Repeat: {
        Frame& f = *fp;
        if (f.a.i <= 0) { estack.pop_back(); break; }
        f.a.i--;
        pushProcFrame(f.body);
        fp = &estack.back();
        goto proc;
      }
      case FK::Loop:
        pushProcFrame(fp->body);
        fp = &estack.back();
        goto proc;
      case FK::ForallA: {
        Frame& f = *fp;
        if (f.ip == f.end) { estack.pop_back(); break; }
        push(*f.ip++);
        pushProcFrame(f.body);
        fp = &estack.back();
        goto proc;
      }
      case FK::ForallD: {
        Frame& f = *fp;
        DictObj* d = static_cast<DictObj*>(f.owner);
        size_t k = size_t(f.a.i);
        while (k < d->slots.size() && d->slots[k].key.type == T::Null) k++;
        if (k >= d->slots.size()) { estack.pop_back(); break; }
        f.a.i = int64_t(k + 1);
        Value key = d->slots[k].key, val = d->slots[k].val;
        push(key);
        push(val);
        pushProcFrame(f.body);
        fp = &estack.back();
        goto proc;
      }
      case FK::ForallS: {
        Frame& f = *fp;
        if (f.a.i >= f.b.i) { estack.pop_back(); break; }
        StringObj* s = static_cast<StringObj*>(f.owner);
        push(Value::Int(uint8_t(s->s[size_t(f.a.i++)])));
        pushProcFrame(f.body);
        fp = &estack.back();
        goto proc;
      }
      case FK::Stopped:
        estack.pop_back();
        push(Value::Bool(false));
        break;
      case FK::RegPop:
        restoreEnv(fp->owner);
        estack.pop_back();
        break;
      case FK::Barrier: return;
    }
  }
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
  m += "\n" + traceback();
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
    if (!handleError(e, base + 1, r)) { unwindTo(base); return r; }
  }
  r = run(base + 1);
  unwindTo(base);
  return r;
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
    if (curName) line.append("'").append(nameStr(curName)).append("'");
    else line.append("procedure");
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
      if (f.name) line.append("'").append(nameStr(f.name)).append("'");
      else line.append("procedure");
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
