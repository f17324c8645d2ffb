// interp.h: the machine: operand, execution and dictionary stacks, register frames, the heap,
// and the execution loop. The loop never recurses in C++: procedures, loops and `stopped` are
// frames on the execution stack, so script recursion depth is bounded by a counted limit.
#pragma once
#include <csignal>
#include <cstdint>
#include <functional>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

#include "dict.h"
#include "errors.h"
#include "heap.h"
#include "names.h"
#include "registry.h"
#include "value.h"

namespace gml {

enum class FK : uint8_t {
  Proc,    // running a procedure: ip..end
  Source,  // reading tokens from a source text (a file, -e code, a REPL line)
  ForI,    // integer for: a=counter b=increment c=limit
  ForR,    // real for
  Repeat,  // a=remaining
  Loop,
  ForallA,  // array: ip..end
  ForallD,  // dict: a=slot index
  ForallS,  // string: a=index, b=end
  Stopped,  // catches stop and errors
  RegPop,   // restores the register frame below: owner=the RegFrame to go back to (or null)
  Barrier,  // bottom of a nested run (Interp::run)
};

// The frames of the looping operators (for, repeat, loop, forall).
inline bool isLoop(FK k) {
  return k == FK::ForI || k == FK::ForR || k == FK::Repeat || k == FK::Loop || k == FK::ForallA || k == FK::ForallD ||
         k == FK::ForallS;
}

struct SourceObj;

// The registers of one usereg activation. A heap object, so that a procedure pushed while it is
// current (a closure: Value::ref.env) can use it from anywhere, also after the activation
// returned; the collector frees it when no closure or frame refers to it. The first few
// registers are inline: one allocation per usereg for most procedures.
struct RegFrame : Obj {
  static constexpr uint32_t kInline = 6;
  RegFrame() {}    // user-provided: make<RegFrame>() then leaves names and vals unset, not zeroed
  uint32_t n = 0;  // registers in names/vals; the rest are in more
  uint32_t names[kInline];
  union Slot {  // left unset until a register is stored (no 6 Values cleared per usereg)
    Value v;
    Slot() {}
  } vals[kInline];
  std::vector<std::pair<uint32_t, Value>> more;
  Value* find(uint32_t name) {
    for (uint32_t k = 0; k < n; k++)
      if (names[k] == name) return &vals[k].v;
    for (auto& r : more)
      if (r.first == name) return &r.second;
    return nullptr;
  }
  void trace(std::vector<Obj*>& work) override {
    for (uint32_t k = 0; k < n; k++) pushChild(work, vals[k].v);
    for (auto& r : more) pushChild(work, r.second);
  }
  size_t bytes() const override { return sizeof(*this) + more.capacity() * sizeof(more[0]); }
  // Set when a closure of this frame is made. A frame never captured cannot be current again
  // after its activation ends, so the loop reuses it for the next usereg (Interp::spareFrames_).
  bool captured = false;
  // Most frames are captured (a procedure literal in the body is enough), so they die in
  // batches at each collection, which defeats malloc's small caches: freed frames are kept on
  // a list of their own for the next usereg.
  static void* operator new(size_t n);
  static void operator delete(void* p, size_t n);
};

struct Frame {
  explicit Frame(FK k) : kind(k) {}
  FK kind;
  uint8_t flag = 0;
  uint32_t name = 0;          // the name that invoked a procedure (0: anonymous)
  const Value* ip = nullptr;  // Proc, ForallA
  const Value* end = nullptr;
  Obj* owner = nullptr;  // keeps the array, dict, string or source alive
  Value body;            // loop body
  union {
    int64_t i;
    double r;
  } a{0}, b{0}, c{0};
};

// The execution stack: a fixed block allocated once at the limit, so frames never move and
// pushing a procedure frame is a few stores (fib(32) spends a third of its time here).
class FrameStack {
 public:
  explicit FrameStack(size_t cap);
  ~FrameStack();
  FrameStack(const FrameStack&) = delete;
  FrameStack& operator=(const FrameStack&) = delete;
  size_t size() const { return size_t(top_ - buf_); }
  bool empty() const { return top_ == buf_; }
  bool full() const { return top_ >= limit_; }                // a pointer compare: no division by sizeof(Frame)
  bool fullFor(size_t k) const { return top_ + k > limit_; }  // no room for k more frames
  void setLimit(size_t n) { limit_ = buf_ + n; }
  Frame& back() { return top_[-1]; }
  const Frame& back() const { return top_[-1]; }
  void pop_back() { --top_; }
  void push_back(const Frame& f) { *top_++ = f; }
  Frame& grow() { return *top_++; }  // a slot whose fields the caller sets
  Frame& operator[](size_t i) { return buf_[i]; }
  const Frame& operator[](size_t i) const { return buf_[i]; }
  Frame* begin() { return buf_; }
  Frame* end() { return top_; }
  const Frame* begin() const { return buf_; }
  const Frame* end() const { return top_; }

 private:
  Frame* buf_;
  Frame* top_;
  Frame* limit_;
  size_t bytes_;
};

// A text being read token by token.
struct SourceObj : Obj {
  std::string text;
  size_t pos = 0;
  uint32_t file = 0, line = 1, col = 1;
  size_t bytes() const override { return sizeof(*this) + text.capacity(); }
};

// Buffered standard output; flushed before input is read, before errors are printed, at exit.
struct Out {
  std::string buf;
  void put(std::string_view s) {
    buf.append(s);
    if (buf.size() > (1 << 16)) flush();
  }
  void put(char c) { buf.push_back(c); }
  void flush();
};

// What a run ended with.
struct RunResult {
  bool ok = true;
  bool quit = false;
  Err err = Err::unregistered;
  std::string message;  // the whole report of an uncaught error, several lines
  bool usage = false;   // the script refused its parameters or input (exit status 2)
};

class Interp {
 public:
  // Every limit a run has, set from the command line (main.cpp). maxSteps is armed with
  // setMaxSteps; geometry operators meter their work against it (registry.cpp, work.h).
  struct Limits {
    size_t ostack = 500000;
    size_t estack = 100000;
    size_t dstack = 1000;
    uint64_t maxSteps = 0;  // 0: none
    size_t maxMemory = 0;   // bytes, 0: none
    // clip refuses to make more segments than this (--max-struts). A real frame has thousands of
    // strut lines (a 30 cm artefact at 2 mm cells ~300 000); 2 M are 128 MB as lines and several
    // GB once meshed, so more is a mistake in the parameters, refused before any work.
    uint64_t maxStruts = 2'000'000;
  } limits;

  Interp();
  ~Interp();
  Interp(const Interp&) = delete;
  Interp& operator=(const Interp&) = delete;

  // ---- running code
  // Runs source text (a file's contents, -e code, a REPL line) to completion.
  RunResult runSource(std::string text, const std::string& fileName);
  RunResult runFile(const std::string& path);
  // Executes one value as `exec` would and runs until it is done.
  RunResult runValue(const Value& v);

  // ---- operand stack (ops use these; top(0) is the top)
  Value& top(size_t i = 0) { return osp_[-1 - ptrdiff_t(i)]; }
  size_t depth() const { return size_t(osp_ - obase_); }
  // Inlined everywhere: an out-of-line push in the loop's for case cost a third more time on a
  // long for loop with the same instruction count (the value went through memory).
  [[gnu::always_inline]] void push(const Value& v) {
    if (__builtin_expect(osp_ >= olimit_, 0)) stackFull();
    *osp_++ = v;
  }
  [[noreturn, gnu::cold, gnu::noinline]] void stackFull();
  void pop(size_t n = 1) { osp_ -= n; }
  Value popv() { return *--osp_; }
  Value* stackBase() { return obase_; }
  void truncate(size_t d) { osp_ = obase_ + d; }
  void need(size_t n) {
    if (depth() < n) raise(Err::stackunderflow);
  }

  // ---- allocation
  Value newString(size_t len, char fill = 0);
  Value newString(std::string_view s);
  Value newArray(size_t n, bool exec = false);
  Value newDict(uint32_t cap);
  // Script text to run (a file, a string being executed), counted as an allocation.
  SourceObj* newSource(std::string text, const std::string& fileName);
  // Before allocating bytes: a step per 64 of them against --max-steps, and VMerror if they
  // would take the heap past --max-memory.
  void checkAlloc(size_t bytes);
  // VMerror if bytes more would take the heap past --max-memory (no steps charged): for work
  // whose size is known before it starts (a file's size, a mesh's triangle count).
  void checkMemory(size_t bytes);
  template <class O, class... A>
  O* make(A&&... args) {
    return heap.make<O>(std::forward<A>(args)...);
  }
  // What --max-memory compares: the heap's live bytes plus the names made since namesBase
  // (names are never freed, so a loop of cvn on new strings would otherwise grow without bound).
  size_t memoryInUse() const { return heap.liveBytes() + (Names::get().bytes() - namesBase); }
  size_t namesBase = Names::get().bytes();
  size_t namesNoted_ = namesBase;
  // Counts only names made from now on (the fuzz harness, resetting a kept machine).
  void restartNameCount() { namesBase = namesNoted_ = Names::get().bytes(); }
  // Paces collection by the names made since the last call (cvn, string keys, the reader).
  void noteNames() {
    size_t b = Names::get().bytes();
    if (b != namesNoted_) {
      heap.account(b - namesNoted_);
      namesNoted_ = b;
    }
  }
  // DictObj::put for operators: a table that grows counts its new slots, so the collector runs
  // and --max-memory sees them (a loop of `d i 1 put` grew to gigabytes unseen).
  void dictPut(DictObj* d, const Value& k, const Value& v) {
    if (limits.maxMemory) {
      // The new table is allocated while the old one is still held: refused before, not after.
      if (const size_t g = d->growBytes(); g && !d->find(k)) checkMemory(g);
    }
    size_t before = d->slots.size();
    d->put(k, v);
    if (d->slots.size() != before) heap.account((d->slots.size() - before) * sizeof(DictObj::Slot));
  }

  // ---- dictionaries
  // Through the dictionary stack, top first. Each name caches its answer until gDictEpoch moves
  // (a new key anywhere, begin or end): a bound-free loop then looks names up in one compare.
  Value* lookup(uint32_t name) {
    if (name < ncacheSize_ && ncache_[name].epoch == gDictEpoch) return ncache_[name].slot;
    return lookupSlow(name);
  }
  Value* lookupSlow(uint32_t name);
  DictObj* currentDict() { return dstack.back(); }
  // begin and end: only the cached lookups of names the dictionary holds can change answer.
  void beginDict(DictObj* d) {
    dstack.push_back(d);
    forgetNames(d);
  }
  void endDict() {
    DictObj* d = dstack.back();
    dstack.pop_back();
    forgetNames(d);
  }
  void forgetNames(const DictObj* d);
  std::vector<DictObj*> dstack;
  DictObj* systemdict = nullptr;
  DictObj* userdict = nullptr;
  DictObj* errordict = nullptr;  // $error

  // ---- execution stack helpers for control operators
  void pushFrame(const Frame& f) {
    if (__builtin_expect(f.body.flags & F_CLOSURE, 0)) {
      pushLoopOfClosure(f);
      return;
    }
    if (estack.full()) execOverflow();
    estack.push_back(f);
  }
  [[gnu::always_inline]] void pushProc(const Value& proc, uint32_t name = 0) {
    if (__builtin_expect(proc.flags & F_CLOSURE, 0) && proc.ref.env != env_) enterEnv(proc.ref.env);
    pushProcFrame(proc, name);
  }
  // A procedure frame, in the current register frame (a loop's body: see pushLoopOfClosure).
  [[gnu::always_inline]] void pushProcFrame(const Value& proc, uint32_t name = 0) {
    if (__builtin_expect(estack.full(), 0)) execOverflow();
    Frame& f = estack.grow();
    f.kind = FK::Proc;
    f.name = name;
    f.ip = proc.elems();
    f.end = f.ip + proc.len;
    f.owner = proc.ref.obj;
  }
  [[noreturn, gnu::cold, gnu::noinline]] void execOverflow();
  // Executes v as `exec` does: procedures run, names are looked up, others are pushed.
  void execValue(const Value& v);
  // The hot path of running a name: an operator is called, a procedure pushed.
  void execName(uint32_t name) {
    Value* v = lookup(name);
    if (v && v->type == T::Op) {
      callOp(v->op);
      return;
    }
    if (v && v->type == T::Array && (v->flags & F_EXEC)) {
      curOp_ = nullptr;
      pushProc(*v, name);
      return;
    }
    execNameSlow(name, v);
  }
  void execNameSlow(uint32_t name, Value* v);
  // Checks the operand count and types declared in the registry, then runs the body.
  void callOp(const OpDef* op) {
    curOp_ = op;
    size_t n = size_t(op->nargs);
    if (__builtin_expect(osp_ < obase_ + n, 0)) opCheckFailed(op);
    if (!op->anyTypes) {
      // One shift and mask per operand; only operands that must be procedures look at flags.
      const Value* args = osp_ - n;
      for (size_t k = 0; k < n; k++)
        if (!((1u << unsigned(args[k].type)) & op->fast[k])) opCheckFailed(op);
      if (op->procArgs)
        for (size_t k = 0; k < n; k++)
          if ((op->procArgs >> k & 1) && !(args[k].flags & F_EXEC)) opCheckFailed(op);
    }
    if (__builtin_expect(profile != nullptr, 0)) profiledCall(op);
#ifdef GML_CHECK_EFFECTS
    else
      checkedCall(op);
#else
    else
      op->fn(*this);
#endif
  }
  // --profile: time spent in each operator's body, excluding operators it calls (self time).
  struct OpProfile {
    struct Stat {
      uint64_t calls = 0;
      double self = 0, cpu = 0;
    };
    std::unordered_map<const OpDef*, Stat> stats;
    // per active call: wall and CPU time (all threads) spent in operators it called
    std::vector<std::pair<double, double>> childTime;
  };
  OpProfile* profile = nullptr;
  void profiledCall(const OpDef* op);
  [[noreturn, gnu::cold, gnu::noinline]] void opCheckFailed(const OpDef* op);
  void checkedCall(const OpDef* op);
  void stop();      // unwind to the nearest `stopped`
  void exitLoop();  // unwind to the nearest loop
  void quit() {
    quitting_ = true;
    stepsLeft_ = 1;
  }  // the loop's next step notices
  // Ctrl-C at the REPL, called from its SIGINT handler on this thread (async-signal-safe): the
  // step count drops to its end, so the loop's existing check (the one --max-steps uses, no new
  // test per element) raises interrupt at the next element, or after the running operator.
  void requestInterrupt() {
    if (!interruptPending_) interruptSaved_ = stepsLeft_;
    interruptPending_ = 1;
    stepsLeft_ = 1;
  }
  bool interruptPending() const { return interruptPending_ != 0; }
  // The run ended before the loop noticed the request: forget it (the REPL, SIGINT blocked).
  void cancelInterrupt() {
    if (!interruptPending_) return;
    interruptPending_ = 0;
    stepsLeft_ = interruptSaved_ > 1 ? interruptSaved_ : 1;
  }
  void setMaxSteps(uint64_t n) {
    limits.maxSteps = n;
    stepsLeft_ = n ? n + 1 : UINT64_MAX;
  }
  // The steps an operator may still charge before limitcheck (UINT64_MAX: no limit), so a long
  // kernel can stop itself while it works instead of being charged after.
  uint64_t stepsLeft() const {
    return limits.maxSteps && !quitting_ ? (stepsLeft_ > 1 ? stepsLeft_ - 1 : 0) : UINT64_MAX;
  }
  // An operator whose work grows with a count it is given (values printed, moved or copied)
  // charges that count against --max-steps, so a step limit bounds the time a run can take:
  // the fuzzer found `stack` inside a loop that grows the stack running minutes in 100 000
  // steps. Raises limitcheck when the steps run out.
  static constexpr uint64_t kErrorSteps = 100;  // what an error caught by `stopped` charges
  void chargeSteps(uint64_t n) {
    if (!limits.maxSteps || quitting_ || n == 0) return;
    if (n + 1 >= stepsLeft_)
      stepLimit();
    else
      stepsLeft_ -= n;
  }
  // ---- registers (lexical: see README's language section)
  void openRegisters();                                                          // usereg
  Value* reg(uint32_t name) { return (env_ ? env_ : globalRegs_)->find(name); }  // nullptr when not set
  void setReg(uint32_t name, const Value& v);
  // A procedure pushed as a value while a register frame is current captures it (a closure);
  // one that already has a frame keeps it.
  Value capture(const Value& v) const {
    Value c = v;
    if (env_ && (c.flags & (F_EXEC | F_CLOSURE)) == F_EXEC) {
      c.ref.env = env_;
      c.flags |= F_CLOSURE;
      env_->captured = true;
    }
    return c;
  }
  // A loop whose body is a closure: its frame is made current for the whole loop (a RegPop below
  // the loop frame restores the one before), so each round pushes the body as a plain frame.
  [[gnu::noinline]] void pushLoopOfClosure(const Frame& f);
  // Before a procedure with its own frame runs: makes that frame current until the procedure
  // returns (a RegPop frame below it restores the one before; one already there is reused).
  [[gnu::noinline]] void enterEnv(Obj* env);
  // The frame a file started by `run` reads in: none, so its top level is not inside the
  // procedure that ran it (its definitions do not keep that activation alive).
  void leaveEnv() {
    if (env_) enterEnv(nullptr);
  }
  void setTopEnv(RegFrame* env);
  Frame* enterClosure(bool tail, Obj* env, const OpDef* op);

  // ---- current source position and the chain of running procedures, for messages
  SrcPos currentPos() const;
  std::string posString(const SrcPos& p) const;
  std::string traceback(size_t maxLines = 12) const;
  const OpDef* currentOp() const { return curOp_; }
  std::string currentFileDir() const;  // directory of the file being run, for `run`
  uint32_t fileId(const std::string& name);
  const std::string& fileName(uint32_t id) const { return files_[id]; }

  // ---- reading
  // Reads one token or whole procedure from a source; false at end. Throws syntaxerror.
  bool readObject(SourceObj& src, Value& out, SrcPos& pos);

  Heap heap;
  Out out;
  FrameStack estack;
  uint64_t steps = 0;
  uint64_t randState = 1;
  // Parameters set with -D, for `default`, and the names the script declared with `default`.
  DictObj* params = nullptr;
  std::vector<uint32_t> declaredParams;
  // For messages that name a parameter: the -D text as given, and the declared default (repr).
  std::unordered_map<uint32_t, std::string> paramText, paramDefault;
  // Where `run` looks for a relative path after the running script's folder: the -I folders,
  // then the installed scripts folder (main.cpp sets it).
  std::vector<std::string> libraryPath;
  // Called before any operator writes a file (e.g. to refuse unknown -D parameters).
  std::function<void()> beforeWrite;
  // Embedders' extra GC roots.
  std::vector<Value> roots;

  void collectGarbage();

 private:
  void loop();                 // runs until the Barrier frame under the current run
  RunResult run(size_t base);  // runs frames above base, handles errors
  bool handleError(const Error& e, size_t base, RunResult& res);
  void unwindTo(size_t level);  // pops frames, closing register frames on the way
  void execToken(const Value& v);
  // The last element of a procedure is called after its frame is gone, so tail calls take no
  // stack; the frame is remembered for messages.
  void popIfLast(const Frame* fp, bool last) {
    if (!last) return;
    tailArr_ = static_cast<ArrayObj*>(fp->owner);
    tailName_ = fp->name;
    estack.pop_back();
  }
  void setError(const Error& e);
  void registerOps();

  Value* obase_ = nullptr;
  Value* osp_ = nullptr;
  Value* olimit_ = nullptr;
  Value* ostore_ = nullptr;  // mapped zero pages: zero bytes are null values, untouched pages cost nothing
  size_t ostoreBytes_ = 0;
  static constexpr size_t kStackGuard = 4;  // null values below obase_, never written

  // Registers: the current usereg frame, null outside any; then registers go to globalRegs_,
  // which the top level and procedures run from it share.
  RegFrame* env_ = nullptr;
  RegFrame* globalRegs_ = nullptr;
  // Frames whose activation ended without a closure, emptied, for the next usereg: recursion
  // with a usereg per call then allocates nothing (the collector counts them as roots).
  std::vector<RegFrame*> spareFrames_;
  static constexpr size_t kSpareFrames = 256;
  // A RegPop frame's work: back to the frame saved there; the one left is kept as a spare
  // unless a closure may still use it.
  void restoreEnv(Obj* saved) {
    RegFrame* left = env_;
    env_ = static_cast<RegFrame*>(saved);
    if (left && !left->captured && left != env_) spareFrame(left);
  }
  [[gnu::noinline]] void spareFrame(RegFrame* f);

  const OpDef* curOp_ = nullptr;
  // What is running, for messages. The loop stores only curIp_ per element; the array it
  // belongs to is found at error time: the top procedure frame, or the one a tail call popped.
  const Value* curIp_ = nullptr;  // the procedure element being executed (null: a source token)
  ArrayObj* tailArr_ = nullptr;   // the procedure whose frame the last tail call popped
  uint32_t tailName_ = 0;         // and the name that invoked it
  uint64_t stepsLeft_ = UINT64_MAX;
  uint64_t interruptSaved_ = 0;  // stepsLeft_ when Ctrl-C came
  volatile std::sig_atomic_t interruptPending_ = 0;
  struct NameCacheEntry {
    uint64_t epoch = 0;
    Value* slot = nullptr;
  };
  std::vector<NameCacheEntry> nameCache_;
  NameCacheEntry* ncache_ = nullptr;  // nameCache_'s data and size, one load each on the hot path
  size_t ncacheSize_ = 0;
  bool locateCurrent(const ArrayObj*& arr, uint32_t& name, bool& onStack) const;
  void stepLimit();
  SrcPos curTokPos_;  // position of the token being executed from a source
  bool quitting_ = false;
  std::vector<std::string> files_;
  std::vector<SrcPos> pendingPos_;
};

// Reading (reader.cpp): a whole token as a number, by the reader's rules.
bool parseNumber(std::string_view token, Value& out);

// Printing (print.cpp): `==` form and `=`/cvs text form.
void writeRepr(std::string& out, const Value& v, int depth = 0);
void writeText(std::string& out, const Value& v);
std::string repr(const Value& v);
std::string text(const Value& v);
void formatReal(std::string& out, double r);

}  // namespace gml
