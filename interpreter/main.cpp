// main.cpp: the gmlrun command line. It parses options, sets up artefact/outdir/args and -D
// parameters, runs -e code and the script, and maps outcomes to exit status 0, 1 or 2.
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include "batch.h"
#include "cli.h"
#include "interp.h"
#include "names.h"
#include "pending_writes.h"
#include "sandbox.h"
#include "process_heap.h"
#include "progress.h"
#include "tempfiles.h"

using namespace gml;

namespace {

const char* kUsage =
    "usage: gmlrun                                  start the REPL\n"
    "       gmlrun SCRIPT [ARTEFACT] [options]      run a script\n"
    "       gmlrun SCRIPT A.stl B.obj ... [options]  a batch: each artefact framed by its own run\n"
    "\n"
    "options:\n"
    "  -D name=value   set a parameter before the script runs (number, (x,y,z), \"string\", true/false;\n"
    "                  any other word is a string); a value the parameter does not take is refused\n"
    "  -o DIR          output directory (default: the current directory)\n"
    "  -i              drop into the REPL after the script, with its stack and definitions\n"
    "  -e CODE         run CODE before SCRIPT (repeatable)\n"
    "  -I DIR          let the script read files under DIR too (repeatable)\n"
    "  --unsafe        lift the file sandbox: read and write anywhere (the artefact is still never\n"
    "                  overwritten)\n"
    "  --max-steps N   stop with limitcheck after N steps\n"
    "  --max-memory MB stop with VMerror when the heap holds more than MB megabytes\n"
    "  --max-struts N  refuse a lattice of more than N struts before building it (default 2000000)\n"
    "  --profile       at exit, print to stderr the time spent in each operator (self time,\n"
    "                  heaviest first)\n"
    "  --quiet, -q     no progress line (shown on stderr only when it is a terminal)\n"
    "  --help          this text\n"
    "  --version       the version\n"
    "  --ops           list the operators with their stack effects and docs\n"
    "\n"
    "\n"
    "file sandbox: a script reads only under its own folder, the artefact, -I folders, the\n"
    "installed scripts folder and the files it wrote, and writes only inside -o DIR; anything\n"
    "else is invalidfileaccess. Without a script (-e, the REPL) the current folder stands for its folder.\n"
    "\n"
    "exit status: 0 done, 1 script error, 2 usage or file error (ioerror, invalidfileaccess, a refused\n"
    "parameter or input)\n"
    "\n"
    "In the REPL, Ctrl-C interrupts the running line (or drops the one being typed); Ctrl-D or quit leave.\n";

[[noreturn]] void usageError(const std::string& msg) {
  std::fprintf(stderr, "gmlrun: %s\n(gmlrun --help lists the options)\n", msg.c_str());
  std::exit(2);
}

struct Options {
  std::vector<std::pair<std::string, std::string>> defines;
  std::vector<std::string> code;
  std::vector<std::string> positional;
  std::vector<std::string> includes;
  std::string outdir = ".";
  bool unsafe = false;
  uint64_t maxStruts = 0;
  bool interactive = false;
  bool profile = false;
  uint64_t maxSteps = 0;
  size_t maxMemory = 0;
  std::string stem;                      // --stem: the output stem a batch gives this run
  std::vector<std::string> passthrough;  // every option as given, for a batch's runs
};

uint64_t parseCount(const std::string& opt, const std::string& s) {
  char* end = nullptr;
  errno = 0;
  unsigned long long v = std::strtoull(s.c_str(), &end, 10);
  if (s.empty() || *end || errno || s[0] == '-') usageError(opt + " needs a whole number, got '" + s + "'");
  return v;
}

Options parseArgs(int argc, char** argv) {
  Options o;
  bool noMore = false;
  for (int i = 1; i < argc; i++) {
    std::string a = argv[i];
    const int first = i;
    const size_t positionals = o.positional.size();
    auto value = [&](const std::string& opt) -> std::string {
      if (i + 1 >= argc) usageError(opt + " needs a value");
      return argv[++i];
    };
    if (noMore || a.empty() || a[0] != '-' || a == "-") {
      o.positional.push_back(a);
    } else if (a == "--") {
      noMore = true;
    } else if (a == "--help" || a == "-h") {
      std::fputs(kUsage, stdout);
      std::exit(0);
    } else if (a == "--version") {
      std::printf("gmlrun %s\n", GMLRUN_VERSION);
      std::exit(0);
    } else if (a == "--ops") {
      std::fputs(opsText().c_str(), stdout);
      std::exit(0);
    } else if (a == "--ops-markdown") {
      std::fputs(opsMarkdown().c_str(), stdout);
      std::exit(0);
    } else if (a.rfind("-D", 0) == 0) {
      std::string d = a.size() > 2 ? a.substr(2) : value("-D");
      size_t eq = d.find('=');
      if (eq == std::string::npos || eq == 0) usageError("-D needs name=value, got '" + d + "'");
      o.defines.emplace_back(d.substr(0, eq), d.substr(eq + 1));
    } else if (a == "-o") {
      o.outdir = value("-o");
    } else if (a == "-i") {
      o.interactive = true;
    } else if (a == "-e") {
      o.code.push_back(value("-e"));
    } else if (a.rfind("-I", 0) == 0) {
      o.includes.push_back(a.size() > 2 ? a.substr(2) : value("-I"));
    } else if (a == "--unsafe") {
      o.unsafe = true;
    } else if (a == "--max-struts") {
      o.maxStruts = parseCount(a, value(a));
      if (o.maxStruts == 0) usageError("--max-struts needs a positive number");
    } else if (a == "--profile") {
      o.profile = true;
    } else if (a == "--quiet" || a == "-q") {
      gk::setProgressQuiet(true);
    } else if (a == "--max-steps") {
      o.maxSteps = parseCount(a, value(a));
    } else if (a == "--max-memory") {
      o.maxMemory = size_t(parseCount(a, value(a))) << 20;
    } else if (a == "--stem") {
      o.stem = value(a);
      if (o.stem.empty() || o.stem.find('/') != std::string::npos) usageError("--stem needs a file name without '/'");
      continue;
    } else {
      usageError("unknown option '" + a + "'");
    }
    if (o.positional.size() == positionals)
      for (int k = first; k <= i; ++k) o.passthrough.push_back(argv[k]);
  }
  return o;
}

// A script error prints its line and the chain of procedures (exit 1). Bad input -- a refused
// parameter, an unreadable or malformed file, a path outside the sandbox -- is not the script's
// fault: one line, naming the file and the problem, and exit status 2.
int reportFailure(Interp& I, const RunResult& r) {
  gk::progress("", 1);  // clears a progress line, so the message starts its own
  I.out.flush();
  const int status = (r.usage || r.err == Err::ioerror || r.err == Err::invalidfileaccess) ? 2 : 1;
  std::string m = r.message;
  if (status == 2 && m.find('\n') != std::string::npos) m.resize(m.find('\n'));
  std::fputs(m.c_str(), stderr);
  if (!m.empty() && m.back() != '\n') std::fputc('\n', stderr);
  return status;
}

// The installed scripts folder (the one holding lib/frame.gml), readable by every script: next to
// the executable's folder (build/ or bin/), under share/gmlrun, or where CMake found the sources.
std::vector<std::filesystem::path> scriptsDirs() {
  namespace fs = std::filesystem;
  std::vector<fs::path> cands;
  std::error_code ec;
  fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    cands.push_back(exe.parent_path().parent_path() / "scripts");
    cands.push_back(exe.parent_path().parent_path() / "share" / "gmlrun" / "scripts");
  }
#ifdef GMLRUN_SCRIPTS_DIR
  cands.push_back(GMLRUN_SCRIPTS_DIR);
#endif
  std::vector<fs::path> found;
  for (auto& c : cands)
    if (fs::is_regular_file(c / "lib" / "frame.gml", ec)) found.push_back(c);
  return found;
}

void setUpSandbox(const Options& o, const std::string& script, const std::string& artefact) {
  namespace fs = std::filesystem;
  Sandbox& sb = sandbox();
  sb.clear();
  sb.active = !o.unsafe;
  if (!artefact.empty()) {
    sb.allowReadFile(artefact);
    sb.protect(artefact);  // never overwritten, not even with --unsafe
  }
  if (!script.empty()) {
    fs::path dir = fs::path(script).parent_path();
    sb.allowReadDir(dir.empty() ? fs::path(".") : dir);
  } else {
    sb.allowReadDir(".");  // -e code and the REPL on their own read under the current folder
  }
  for (auto& d : o.includes) {
    std::error_code ec;
    if (!fs::is_directory(d, ec)) usageError("-I " + d + ": not a folder");
    sb.allowReadDir(d);
  }
  for (auto& d : scriptsDirs()) sb.allowReadDir(d);
  sb.allowWriteDir(o.outdir);  // and a script may read back the files it wrote (Sandbox::written)
  // Writers lock the -o folder at their first write, until the run ends (safefs.h).
  // A batch's runs share the -o folder under the lock their parent holds (batch.cpp), with
  // distinct stems, so they do not take it one after another.
  const char* batchLock = std::getenv("GMLRUN_BATCH_HOLDS_LOCK");
  if (!sb.writeDirFds.empty() && *sb.writeDirFds.back() && !(batchLock && *batchLock))
    gk::setLockedOutputFolder(sb.writeDirFds.back()->get(), o.outdir);
}

}  // namespace

// --profile's table: operators by self time (wall; cpu ms adds up every thread's CPU time, which
// stays meaningful on a loaded machine), the rest of the run (the execution loop, its
// inline arithmetic, stack and control paths, and start-up) as one row.
struct ProfilePrinter {
  Interp& I;
  std::chrono::steady_clock::time_point t0 = std::chrono::steady_clock::now();
  ~ProfilePrinter() {
    if (!I.profile) return;
    double total = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::vector<std::pair<const OpDef*, Interp::OpProfile::Stat>> rows(I.profile->stats.begin(),
                                                                       I.profile->stats.end());
    std::sort(rows.begin(), rows.end(), [](auto& a, auto& b) { return a.second.self > b.second.self; });
    double ops = 0;
    for (auto& r : rows) ops += r.second.self;
    std::fprintf(stderr, "profile: %.1f ms in all, %.1f ms in %zu operators\n", total * 1e3, ops * 1e3, rows.size());
    std::fprintf(stderr, "  %-16s %10s %11s %6s %11s\n", "operator", "calls", "self ms", "%", "cpu ms");
    size_t shown = 0;
    for (auto& [op, st] : rows) {
      if (++shown > 30) break;
      std::fprintf(stderr, "  %-16s %10llu %11.2f %6.1f %11.2f\n", op->name, (unsigned long long)st.calls,
                   st.self * 1e3, total > 0 ? 100 * st.self / total : 0.0, st.cpu * 1e3);
    }
    if (rows.size() > 30) std::fprintf(stderr, "  (%zu more operators)\n", rows.size() - 30);
    std::fprintf(stderr, "  %-16s %10s %11.2f %6.1f\n", "(rest)", "", (total - ops) * 1e3,
                 total > 0 ? 100 * (total - ops) / total : 0.0);
  }
};

namespace {

// A 3MF still being written (pending_writes.h) is waited for before the run ends or the REPL
// starts; its error fails the run (exit status 2) unless the run had failed already.
int finishWrites(int status) {
  try {
    gk::waitWrite();
  } catch (const gk::GeomError& e) {
    gk::progress("", 1);
    std::fflush(stdout);
    std::fprintf(stderr, "gmlrun: ioerror in 'savescene': %s\n", e.what());
    return status ? status : 2;
  }
  return status;
}

int run(int argc, char** argv) {
  gk::setUpProcessHeap();  // huge pages, freed memory kept (process_heap.h)
  Options o = parseArgs(argc, argv);
  // Several artefacts: one run each (batch.h), as many at once as there are cores.
  if (o.positional.size() > 2 && o.code.empty() && !o.interactive &&
      isBatch({o.positional.begin() + 1, o.positional.end()})) {
    std::error_code ec;
    BatchSpec b;
    b.exe = std::filesystem::read_symlink("/proc/self/exe", ec).string();
    if (ec) b.exe = argv[0];
    b.script = o.positional[0];
    b.artefacts.assign(o.positional.begin() + 1, o.positional.end());
    b.options = o.passthrough;
    b.outdir = o.outdir;
    return runBatch(b);
  }
  Interp I;
  Interp::OpProfile profile;
  if (o.profile) I.profile = &profile;
  ProfilePrinter printProfile{I};
  I.setMaxSteps(o.maxSteps);
  I.limits.maxMemory = o.maxMemory;
  if (o.maxStruts) I.limits.maxStruts = o.maxStruts;
  gk::installTempFileCleanup();  // SIGINT and SIGTERM remove half-written outputs

  std::string script = o.positional.empty() ? "" : o.positional[0];
  if (!script.empty()) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(script, ec))
      usageError("cannot read script '" + script +
                 "': " + (std::filesystem::exists(script, ec) ? "not a regular file" : "no such file"));
    if (access(script.c_str(), R_OK) != 0) usageError("cannot read script '" + script + "': " + std::strerror(errno));
  }
  std::string artefact = o.positional.size() > 1 ? o.positional[1] : "";
  if (!artefact.empty()) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(artefact, ec) || access(artefact.c_str(), R_OK) != 0)
      usageError("cannot read artefact '" + artefact +
                 "': " + (std::filesystem::exists(artefact, ec) ? "not a readable file" : "no such file"));
  }
  {
    std::error_code ec;
    std::filesystem::create_directories(o.outdir, ec);
    if (!std::filesystem::is_directory(o.outdir, ec)) usageError("cannot use output directory '" + o.outdir + "'");
  }
  setUpSandbox(o, script, artefact);
  const bool repl = o.interactive || (script.empty() && o.code.empty());
  gk::allowBackgroundWrites(!repl);  // in the REPL a file is there when its line returns
  I.libraryPath = o.includes;        // for run: after the script's folder (ops/gml.cpp)
  for (auto& d : scriptsDirs()) {
    std::string r = resolvePath(d).string();  // two candidates are often the same folder
    if (std::find(I.libraryPath.begin(), I.libraryPath.end(), r) == I.libraryPath.end()) I.libraryPath.push_back(r);
  }

  // The script's view of the command line.
  auto def = [&](const char* name, const Value& v) { I.userdict->put(Value::Name(intern(name)), v); };
  def("artefact", artefact.empty() ? Value::Null() : I.newString(artefact));
  // The stem the outputs are named by: the artefact's, or the one a batch gave this run.
  def("artefact_stem", !o.stem.empty()    ? I.newString(o.stem)
                       : artefact.empty() ? Value::Null()
                                          : I.newString(std::filesystem::path(artefact).stem().string()));
  def("outdir", I.newString(o.outdir));
  Value args = I.newArray(o.positional.size() > 1 ? o.positional.size() - 1 : 0);
  for (size_t k = 1; k < o.positional.size(); k++) args.elems()[k - 1] = I.newString(o.positional[k]);
  def("args", args);
  for (auto& [name, text] : o.defines) {
    Value v;
    std::string err;
    if (!parseParamValue(I, text, v, err)) {  // one line: the option itself was well formed
      std::fprintf(stderr, "gmlrun: -D %s=%s: %s\n", name.c_str(), text.c_str(), err.c_str());
      return 2;
    }
    I.params->put(Value::Name(intern(name)), v);
    I.paramText[intern(name)] = text;
  }
  I.beforeWrite = [&] { checkParams(I, o.defines, true); };

  for (auto& c : o.code) {
    RunResult r = I.runSource(c, "-e");
    if (!r.ok) return reportFailure(I, r);
    if (r.quit) {
      I.out.flush();
      return 0;
    }
  }
  if (!script.empty()) {
    RunResult r = I.runFile(script);
    if (!r.ok) {
      int status = reportFailure(I, r);
      if (!o.interactive) return status;
    } else if (r.quit) {
      I.out.flush();
      return 0;
    }
    int pstatus = checkParams(I, o.defines, false);
    if (pstatus) return pstatus;
  }
  I.out.flush();
  if (repl) {
    finishWrites(0);
    gk::allowBackgroundWrites(false);
    return runRepl(I);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) { return finishWrites(run(argc, argv)); }
