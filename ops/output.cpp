// output.cpp: printing: = == print pstack stack flush.
#include "opkit.h"

namespace gml {
namespace {

// Prints the top as write puts it, and a newline. Printing charges a step per 64 bytes written
// (Interp::chargeSteps).
template <class Write>
void printLine(Interp& I, Write write) {
  size_t before = I.out.buf.size();
  write(I.out.buf, I.top());
  I.chargeSteps((I.out.buf.size() - before) / 64);
  I.out.put("\n");
  I.pop();
}

void op_eqeq(Interp& I) {
  printLine(I, [](std::string& out, const Value& v) { writeRepr(out, v); });
}

void op_eq1(Interp& I) { printLine(I, writeText); }

void op_print(Interp& I) {
  I.out.put(I.top().sv());
  I.pop();
}

void op_pstack(Interp& I) {
  I.chargeSteps(I.depth());
  for (size_t k = 0; k < I.depth(); k++) {
    writeRepr(I.out.buf, I.top(k));
    I.out.put("\n");
  }
}

void op_stack(Interp& I) {
  I.chargeSteps(I.depth());
  for (size_t k = 0; k < I.depth(); k++) {
    writeText(I.out.buf, I.top(k));
    I.out.put("\n");
  }
}

void op_flush(Interp& I) { I.out.flush(); }

}  // namespace

// The table as rows, one an operator (clang-format would give each field a line).
// clang-format off
GML_TABLE(printOps, "printing",
  {"=", "any →", "Prints the text form of any and a newline (--nostringval-- for composites).", op_eq1, 1, 0, {tm::ANY}},
  {"==", "any →", "Prints any in the form that reads back, and a newline.", op_eqeq, 1, 0, {tm::ANY}},
  {"print", "string →", "Prints a string as it is.", op_print, 1, 0, {tm::STR}},
  {"pstack", "→", "Prints the whole stack with ==, top first, leaving it as it is.", op_pstack, 0, 0, {}},
  {"stack", "→", "Prints the whole stack with =, top first, leaving it as it is.", op_stack, 0, 0, {}},
  {"flush", "→", "Flushes standard output.", op_flush, 0, 0, {}},
);
// clang-format on

}  // namespace gml
