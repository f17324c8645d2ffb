// errors.h: PostScript's error names and the exception an operator throws to raise one.
// The interpreter catches it, restores nothing (operators fail before they touch the stack),
// fills $error and unwinds to the nearest `stopped`, or reports it with file:line:col.
#pragma once
#include <string>

namespace gml {

#define GML_ERRORS(X)   \
  X(stackunderflow)     \
  X(typecheck)          \
  X(rangecheck)         \
  X(undefined)          \
  X(undefinedresult)    \
  X(unmatchedmark)      \
  X(invalidexit)        \
  X(syntaxerror)        \
  X(limitcheck)         \
  X(stackoverflow)      \
  X(execstackoverflow)  \
  X(dictstackoverflow)  \
  X(dictstackunderflow) \
  X(VMerror)            \
  X(ioerror)            \
  X(invalidfileaccess)  \
  X(invalidaccess)      \
  X(interrupt)          \
  X(unregistered)

enum class Err {
#define X(n) n,
  GML_ERRORS(X)
#undef X
};

const char* errName(Err e);

struct Error {
  Err code;
  std::string msg;     // what was expected and what was found; may be empty
  bool usage = false;  // a refused parameter or input: the command line exits with status 2
  bool whole = false;  // msg is the whole report (a -D value refused: "-D cell=8mm: ..."), no position
};

[[noreturn]] inline void raise(Err code, std::string msg = {}) { throw Error{code, std::move(msg)}; }

}  // namespace gml
