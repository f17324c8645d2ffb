// control.cpp: control operators. Each pushes a frame on the execution stack and returns; the
// loop in interp_loop.cpp does the iterating, so nothing here recurses.
#include <unordered_set>

#include "opkit.h"

namespace gml {
namespace {

// Frames are pushed before operands are popped, so a full execution stack leaves them in place.
void op_exec(Interp& I) {
  Value v = I.top();
  if (!v.exec()) return;  // a literal executes to itself
  if (v.type == T::Array) {
    I.pushProc(v);
    I.pop();
    return;
  }
  I.pop();
  I.execValue(v);
}

void op_if(Interp& I) {
  if (I.top(1).b) I.pushProc(I.top());
  I.pop(2);
}

void op_ifelse(Interp& I) {
  I.pushProc(I.top(2).b ? I.top(1) : I.top());
  I.pop(3);
}

void op_for(Interp& I) {
  Value init = I.top(3), inc = I.top(2), lim = I.top(1), body = I.top();
  Frame f{FK::ForI};
  f.body = body;
  if (init.type == T::Int && inc.type == T::Int) {  // an integer counter, as Ghostscript, even for a real limit
    f.a.i = init.i;
    f.b.i = inc.i;
    if (lim.type == T::Int) {
      f.c.i = lim.i;
    } else {
      f.flag = 1;
      f.c.r = lim.r;
    }
  } else {
    f.kind = FK::ForR;
    f.a.r = init.num();
    f.b.r = inc.num();
    f.c.r = lim.num();
  }
  I.pushFrame(f);
  I.pop(4);
}

void op_repeat(Interp& I) {
  int64_t n = I.top(1).i;
  if (n < 0) raise(Err::rangecheck, "repeat count " + std::to_string(n) + " is negative");
  Frame f{FK::Repeat};
  f.a.i = n;
  f.body = I.top();
  I.pushFrame(f);
  I.pop(2);
}

void op_loop(Interp& I) {
  Frame f{FK::Loop};
  f.body = I.top();
  I.pushFrame(f);
  I.pop();
}

void op_exit(Interp& I) { I.exitLoop(); }

void op_forall(Interp& I) {
  Value c = I.top(1);
  Frame f{FK::ForallA};
  f.body = I.top();
  if (c.type == T::Array) {
    f.ip = c.elems();
    f.end = f.ip + c.len;
    f.owner = c.ref.obj;
  } else if (c.type == T::String) {
    f.kind = FK::ForallS;
    f.owner = c.ref.obj;
    f.a.i = c.ref.off;
    f.b.i = int64_t(c.ref.off) + c.len;
  } else {
    f.kind = FK::ForallD;
    f.owner = c.ref.obj;
    f.a.i = 0;
  }
  I.pushFrame(f);
  I.pop(2);
}

void op_stop(Interp& I) { I.stop(); }

void op_stopped(Interp& I) {
  Value v = I.top();
  Frame f{FK::Stopped};
  I.pushFrame(f);
  I.pop();
  I.execValue(v);
}

void op_quit(Interp& I) { I.quit(); }

// bind: replaces executable names that denote operators by the operators themselves, in the
// procedure and every procedure inside it (iteratively; each array once).
void op_bind(Interp& I) {
  std::vector<ArrayObj*> work{I.top().arr()};
  std::unordered_set<ArrayObj*> seen;
  while (!work.empty()) {
    ArrayObj* a = work.back();
    work.pop_back();
    if (!seen.insert(a).second) continue;
    I.chargeSteps(a->v.size());  // a step per element walked, so a bind loop is bounded
    for (Value& e : a->v) {
      if (e.type == T::Name && e.exec()) {
        Value* d = I.lookup(e.name);
        if (d && d->type == T::Op) e = *d;
      } else if (e.isProc()) {
        work.push_back(e.arr());
      }
    }
  }
}

}  // namespace

// The table as rows, one an operator (clang-format would give each field a line).
// clang-format off
GML_TABLE(controlOps, "control",
  {"exec", "any →", "Executes a value: a procedure runs, a name is looked up and run, others are pushed.", op_exec, 1,
   -1, {tm::ANY}},
  {"if", "bool proc →", "Runs proc when bool is true.", op_if, 2, 0, {tm::BOOL, tm::PROC}, Inl::If},
  {"ifelse", "bool proc1 proc2 →", "Runs proc1 when bool is true, else proc2.", op_ifelse, 3, 0,
   {tm::BOOL, tm::PROC, tm::PROC}, Inl::IfElse},
  {"for", "init inc limit proc →", "Runs proc with a counter from init by inc while it has not passed limit.", op_for, 4,
   0, {tm::NUM, tm::NUM, tm::NUM, tm::PROC}},
  {"repeat", "n proc →", "Runs proc n times.", op_repeat, 2, 0, {tm::INT, tm::PROC}},
  {"loop", "proc →", "Runs proc until it calls exit.", op_loop, 1, 0, {tm::PROC}},
  {"exit", "→", "Leaves the innermost for, repeat, loop or forall.", op_exit, 0, -1, {}},
  {"forall", "array|string|dict proc →", "Runs proc on each element (a dictionary gives key and value).", op_forall, 2,
   0, {tm::ARR | tm::STR | tm::DICT, tm::PROC}},
  {"stop", "→", "Leaves the innermost stopped, which then pushes true.", op_stop, 0, -1, {}},
  {"stopped", "any → bool", "Executes any; pushes true if it was ended by stop or an error, else false.", op_stopped, 1,
   -1, {tm::ANY}},
  {"quit", "→", "Ends the program.", op_quit, 0, -1, {}},
  {"bind", "proc → proc", "Replaces names of operators in proc (and procedures inside) by the operators.", op_bind, 1, 1,
   {tm::PROC}},
);
// clang-format on

}  // namespace gml
