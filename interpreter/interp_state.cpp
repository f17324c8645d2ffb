// interp_state.cpp: the interpreter's state: its stacks, the system dictionaries, allocation
// under --max-memory and garbage collection (as Lua's lstate.c beside lvm.c).
#include "interp.h"

#include <sys/mman.h>

#include <cstdio>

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
  raise(Err::execstackoverflow,
        "execution stack is full (" + std::to_string(limits.estack) + " frames): runaway recursion?");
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
    raise(Err::VMerror,
          "allocating " +
              (bytes >= (1u << 20) ? std::to_string(bytes >> 20) + " MB" : std::to_string(bytes) + " bytes") +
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

}  // namespace gml
