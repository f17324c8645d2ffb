// fuzz_eval.cpp: the evaluator on arbitrary scripts. Each input runs with Interp::runSource in a
// machine in its initial state (see reset below), under the limits a shared script would get: at most 100 000 steps, 64
// MB of heap, 1000 execution frames and 100 dictionaries.
//
// File access is cut off: the operators that read or write files (run loadmesh savemesh
// savescene writejson) are replaced in systemdict by one that raises invalidfileaccess, so no
// spelling of their names (a literal, `cvn cvx exec`, `load`) can reach the file system. The
// script sees `artefact` null, `outdir` a private temporary directory and `args` empty, as
// the command line would set them (the directory is never created: nothing can write there).
//
// Any outcome of the run (success, an uncaught PostScript error, quit) is fine. A C++ exception
// escaping runSource, a sanitizer report, a timeout or running out of memory is a finding.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <string>

#include "dict.h"
#include "interp.h"
#include "lattice.h"
#include "names.h"
#include "registry.h"

namespace fs = std::filesystem;

namespace {

std::string gDir;

void op_denied(gml::Interp&) { gml::raise(gml::Err::invalidfileaccess, "file access is disabled in the fuzzer"); }

// Same names as the real operators, so messages still say "in 'savemesh'"; no operand checks.
gml::OpDef gDenied[] = {
    {"run", "", "", op_denied, 0, -1, {}},       {"loadmesh", "", "", op_denied, 0, -1, {}},
    {"savemesh", "", "", op_denied, 0, -1, {}},  {"savescene", "", "", op_denied, 0, -1, {}},
    {"writejson", "", "", op_denied, 0, -1, {}},
};

// Interp's API is moving: newer versions take the step limit through setMaxSteps (which arms the
// counter), older ones read limits.maxSteps directly. Use whichever this tree has.
template <class M>
void setStepLimit(M& I, uint64_t n) {
  if constexpr (requires { I.setMaxSteps(n); })
    I.setMaxSteps(n);
  else
    I.limits.maxSteps = n;
}

[[noreturn]] void finding(const char* what, const char* detail = "") {
  std::fprintf(stderr, "fuzz_eval: %s %s\n", what, detail);
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerInitialize(int*, char***) {
  const char* base = fs::is_directory("/dev/shm") ? "/dev/shm" : nullptr;
  std::string root = base ? base : fs::temp_directory_path().string();
  gDir = root + "/gmlfuzz-eval-" + std::to_string(getpid()) + "-out";
  gk::setLatticeThreads(1);  // deterministic and cheap; results do not depend on it
  return 0;
}

namespace {

// Empties a dictionary through its public interface (remove() invalidates the interpreter's
// name-lookup cache, as `undef` does).
void clearDict(gml::DictObj* d) {
  for (size_t k = 0; k < d->slots.size(); k++)
    if (d->slots[k].key.type != gml::T::Null) d->remove(gml::Value(d->slots[k].key));
}

// A machine costs ~40 ms to build and free under ASan (it callocs its 8 MB operand stack and
// 6 MB execution stack), so one is kept and, after each input, reset to the state a new one has:
// empty stacks, the two standard dictionaries, an empty userdict apart from what the command line
// defines, a fresh $error, the limits, and everything else collected. Resetting at the end rather
// than the start keeps each input's allocations and frees balanced, so libFuzzer's leak check only
// re-runs inputs that really leak. After `quit` (which latches) the machine is rebuilt. Set
// GMLFUZZ_FRESH=1 to build a new machine for every input instead, e.g. to confirm that a
// reproducer does not depend on what ran before it.
void reset(gml::Interp* I) {
  using namespace gml;
  // No memory limit while resetting: the input's garbage is still counted until the collection
  // below, and defining `outdir` must not raise VMerror here (the campaign found that).
  I->limits.maxMemory = 0;
  I->truncate(0);
  I->dstack.resize(2);  // systemdict userdict
  clearDict(I->userdict);
  clearDict(I->errordict);
  clearDict(I->params);
  I->errordict->put(Value::Name(intern("newerror")), Value::Bool(false));
  I->declaredParams.clear();
  I->roots.clear();
  I->randState = 1;
  I->out.buf.clear();  // what the script printed: not worth writing out
  I->limits.estack = 1000;
  I->estack.setLimit(I->limits.estack);  // the Interp applies limits.estack only when it is made
  I->limits.dstack = 100;
  setStepLimit(*I, 100000);
  I->userdict->put(Value::Name(intern("artefact")), Value::Null());
  I->userdict->put(Value::Name(intern("outdir")), I->newString(gDir));
  I->userdict->put(Value::Name(intern("args")), I->newArray(0));
  I->collectGarbage();  // frees what the input made; the GC pace restarts from here
  if constexpr (requires { I->restartNameCount(); }) I->restartNameCount();  // names are never freed
  I->limits.maxMemory = size_t(64) << 20;
}

gml::Interp* machine(bool fresh) {
  using namespace gml;
  static Interp* I = nullptr;
  if (fresh && I) {
    delete I;
    I = nullptr;
  }
  if (!I) {
    I = new Interp();
    for (const OpDef& d : gDenied) I->systemdict->put(Value::Name(intern(d.name)), Value::Op(&d));
    reset(I);
  }
  return I;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  using namespace gml;
  static const bool fresh = std::getenv("GMLFUZZ_FRESH") != nullptr;
  static bool rebuild = false;
  try {
    Interp* I = machine(fresh || rebuild);
    RunResult r = I->runSource(std::string(reinterpret_cast<const char*>(data), size), "<fuzz>");
    rebuild = r.quit;
    reset(I);
  } catch (const std::exception& e) {
    finding("C++ exception escaped runSource:", e.what());
  } catch (const gml::Error& e) {
    finding("gml::Error escaped runSource:", e.msg.c_str());
  }
  return 0;
}
