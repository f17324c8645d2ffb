// interp_loop.cpp: the execution loop. Everything a script does passes through Interp::loop;
// it never calls itself. Name lookup and the slow paths it calls are in interp.cpp.
#include "interp.h"

#include <cmath>

namespace gml {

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
// Aligned to a cache line, with its jump targets on 32-byte boundaries (this file alone, in
// CMakeLists.txt: the padding would slow the lookups beside it): the loop's speed depends on
// where its handlers fall in the fetch blocks, which otherwise moves whenever code linked before
// it grows (the measured effect is in the commit messages).
[[gnu::aligned(64)]] void Interp::loop() {
  Frame* fp;
  // Counts a step. Every run sits on a Barrier frame, which ends this loop; quit and --max-steps
  // make stepsLeft_ reach zero, so one decrement covers both. `before` writes back what the
  // limit's report may look at.
#define COUNT_STEP(before)                        \
  do {                                            \
    if (__builtin_expect(--stepsLeft_ == 0, 0)) { \
      before;                                     \
      curOp_ = nullptr;                           \
      stepLimit();                                \
      if (quitting_) return;                      \
    }                                             \
  } while (0)
  for (;;) {
    if (heap.pending) collectGarbage();
    COUNT_STEP();
    fp = &estack.back();
    switch (fp->kind) {
      case FK::Proc:
      proc : {
        // Runs elements while a procedure frame is on top, without going back through the frame
        // switch: a tail call or a procedure pushed by an element is picked up here too.
        // ip, end and sp (the operand stack top) live in registers; SAVE writes them back to
        // fp->ip, curIp_ and osp_ before anything else may look: a call, an error, a new frame.
        // (Held in memory, each element's push and pop went through them: with the fast paths this
        // halves the instructions of a bound fib, bench/run's fib row.)
        const Value* ip = fp->ip;
        const Value* end = fp->end;
        Value* sp = osp_;
#define SAVE() (osp_ = sp, curIp_ = ip - 1, fp->ip = ip)
        // Pushes a procedure frame and runs it here; counts a step, so endless recursion or
        // loops built from fast paths still meet --max-steps.
#define ENTER_(procv, nameid, opdef, checkEnv)                               \
  do {                                                                       \
    const Value& pv_ = (procv);                                              \
    COUNT_STEP(SAVE());                                                      \
    if ((checkEnv) && __builtin_expect(pv_.flags & F_CLOSURE, 0) &&          \
        pv_.ref.env != env_) { /* a closure of another frame */              \
      SAVE();                                                                \
      fp = enterClosure(ip == end, pv_.ref.env, (opdef));                    \
    } else if (ip == end) { /* a tail call: the new body takes this frame */ \
      tailArr_ = static_cast<ArrayObj*>(fp->owner);                          \
      tailName_ = fp->name;                                                  \
    } else {                                                                 \
      if (__builtin_expect(estack.full(), 0)) {                              \
        SAVE();                                                              \
        curOp_ = (opdef);                                                    \
        execOverflow();                                                      \
      }                                                                      \
      fp->ip = ip;                                                           \
      fp = &estack.grow();                                                   \
      fp->kind = FK::Proc;                                                   \
    }                                                                        \
    fp->name = (nameid);                                                     \
    ip = pv_.elems();                                                        \
    end = ip + pv_.len;                                                      \
    fp->end = end;                                                           \
    fp->owner = pv_.ref.obj;                                                 \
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
            &&lit, &&lit, &&lit, &&lit, &&lit, &&name, &&lit, &&lit, &&lit, &&lit, &&array, &&lit, &&token, &&token,
            &&token, &&lit, &&lit, &&lit, &&lit, &&lit, &&lit, &&lit, &&lit,
            // operators by inline code (Inl), from kOpBase
            &&callop, &&i_add, &&i_sub, &&i_mul, &&i_lt, &&i_le, &&i_gt, &&i_ge, &&i_eq, &&i_ne, &&i_dup, &&i_exch,
            &&i_pop, &&i_index, &&i_if, &&i_ifelse, &&i_get, &&i_put};
        constexpr unsigned kOpBase = unsigned(T::Count);
        static_assert(sizeof(kDispatch) / sizeof(void*) == kOpBase + unsigned(Inl::Count));
        static_assert(T::Name == T(5) && T::Op == T(6) && T::Array == T(10) && T::RegLoad == T(12) &&
                      T::RegStore == T(13) && T::Path == T(14) && T::Count == T(23));
        const Value* v;  // the element being run; for a name that finds an operator, the operator
        Value *a, *b, *c;
        int64_t r;
        // The operator's aux is its inline code: fib(32) 8% less cpu than loading op->inl after op.
#define NEXT()                                                                \
  do {                                                                        \
    if (ip == end) goto done;                                                 \
    v = ip++;                                                                 \
    goto* kDispatch[v->type == T::Op ? kOpBase + v->aux : unsigned(v->type)]; \
  } while (0)
#define OPNEXT() \
  do {           \
    sp = b;      \
    NEXT();      \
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
        curOp_ = nullptr;  // no operator runs: a limit its allocation meets is the script's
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
            if (end - ip >= 2 && ip->type == T::Array && ip->flags == F_EXEC && ip[1].type == T::Op &&
                Inl(ip[1].aux) == Inl::IfElse) {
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
#define GML_ARITH(LABEL, OVERFLOW, OP)                                                  \
  LABEL:                                                                                \
  a = sp - 2;                                                                           \
  b = sp - 1;                                                                           \
  if (a->type == T::Int && b->type == T::Int) {                                         \
    if (OVERFLOW(a->i, b->i, &r)) goto callop;                                          \
    setInt(a, r);                                                                       \
  } else if (a->type == T::Real && b->type == T::Real && std::isfinite(a->r OP b->r)) { \
    a->flags = 0;                                                                       \
    a->r = a->r OP b->r;                                                                \
  } else {                                                                              \
    goto callop;                                                                        \
  }                                                                                     \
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
        if (a->type == T::Array)
          *a = Value(a->elems()[b->i]);
        else if (a->type == T::String)
          *a = Value::Int(uint8_t(a->chars()[b->i]));
        else
          goto callop;
        OPNEXT();
      i_put:
        a = sp - 2;
        b = sp - 1;
        c = sp - 3;
        if (a->type != T::Int || a->i < 0 || a->i >= int64_t(c->len)) goto callop;
        if (c->type == T::Array)
          c->elems()[a->i] = *b;
        else if (c->type == T::String && b->type == T::Int && b->i >= 0 && b->i <= 255)
          c->chars()[a->i] = char(b->i);
        else
          goto callop;
        sp = c;
        NEXT();
      callop:  // an operator without a fast path, or a case its fast path does not cover
        SAVE();
        popIfLast(fp, ip == end);
        callOp(v->op);
      general:  // something was called: the operand stack, the frames or the heap may have changed
        sp = osp_;
        if (heap.pending) collectGarbage();
        COUNT_STEP();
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
#undef COUNT_STEP
      }
      case FK::Source: {
        SourceObj* s = static_cast<SourceObj*>(fp->owner);
        Value v;
        SrcPos p;
        curOp_ = nullptr;  // reading allocates: a limit met there is the script's, not the last operator's
        if (!readObject(*s, v, p)) {
          estack.pop_back();
          break;
        }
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
        if (done) {
          estack.pop_back();
          break;
        }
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
        if (f.b.r >= 0 ? f.a.r > f.c.r : f.a.r < f.c.r) {
          estack.pop_back();
          break;
        }
        push(Value::Real(f.a.r));
        f.a.r += f.b.r;
        pushProcFrame(f.body);
        fp = &estack.back();
        goto proc;
      }
      case FK::Repeat: {
        Frame& f = *fp;
        if (f.a.i <= 0) {
          estack.pop_back();
          break;
        }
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
        if (f.ip == f.end) {
          estack.pop_back();
          break;
        }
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
        if (k >= d->slots.size()) {
          estack.pop_back();
          break;
        }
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
        if (f.a.i >= f.b.i) {
          estack.pop_back();
          break;
        }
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
      case FK::Barrier:
        return;
    }
  }
}

}  // namespace gml
