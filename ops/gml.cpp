// gml.cpp: GML's additions to the PostScript core: usereg (local registers), default (script
// parameters that -D can set), run (include another script) and help.
#include <cerrno>
#include <cstring>
#include <filesystem>

#include "cli.h"
#include "opkit.h"
#include "sandbox.h"

namespace gml {
namespace {

void op_usereg(Interp& I) { I.openRegisters(); }

// A parameter's refusal, as one line naming the value given and what the parameter accepts:
// "-D cell=8mm: cell must be a number (default 10)". Exit status 2; `stopped` catches it.
[[noreturn]] void refuseParam(Interp& I, Err code, uint32_t name, const std::string& accepts) {
  std::string n(nameStr(name)), m;
  auto given = I.paramText.find(name);
  if (given != I.paramText.end()) {
    m = "-D " + n + "=" + given->second;
  } else {
    Value* v = I.lookup(name);
    m = n + "=" + (v ? repr(*v) : std::string("(undefined)"));
  }
  m += ": " + accepts;
  auto d = I.paramDefault.find(name);
  if (d != I.paramDefault.end()) m += " (default " + d->second + ")";
  Error e{code, m, true};
  e.whole = true;
  throw e;
}

// What a -D value must be, judged by the declared default: a number, a vector of the same
// size, true/false, or a string (any text given to a string parameter is taken as written);
// a default of another type (null, an array) takes anything. words: strings also accepted.
void declareParam(Interp& I, uint32_t name, const Value& dflt, const Value* words) {
  checkWritable(I, I.currentDict());
  I.paramDefault[name] = dflt.type == T::String ? text(dflt) : repr(dflt);  // as -D would give it
  Value v = dflt;
  if (Value* p = I.params->findName(name)) {
    auto t = I.paramText.find(name);
    const std::string text = t != I.paramText.end() ? t->second : repr(*p);
    std::vector<std::string> accepts(1);
    bool isWord = false;
    for (uint32_t k = 0; words && k < words->len; k++) {
      const Value& w = words->elems()[k];
      if (w.type != T::String) continue;
      accepts.emplace_back(w.sv());
      if (p->type == T::String && p->sv() == w.sv()) isWord = true;
    }
    const bool outOfRange = p->type == T::String && numberShaped(text);
    if (isWord) {
      v = *p;
    } else if (outOfRange && dflt.type != T::String) {
      refuseParam(I, Err::limitcheck, name,
                  std::string(nameStr(name)) + " must be a number from about -1.8e308 to 1.8e308; " + text +
                      " is out of range");
    } else if (dflt.type == T::String) {
      // a string parameter takes the text as written: -D units=5 is "5", for the script to judge
      v = p->type == T::String ? *p : I.newString(text);
    } else {
      bool ok = true;
      if (dflt.isNum()) {
        ok = p->isNum();
        std::string w = text;
        for (auto& c : w) c = char(std::tolower(static_cast<unsigned char>(c)));
        if (!w.empty() && (w[0] == '+' || w[0] == '-')) w.erase(0, 1);
        accepts[0] = (w == "nan" || w == "inf" || w == "infinity") ? "a finite number" : "a number";
      } else if (dflt.isVec()) {
        ok = p->type == dflt.type;
        accepts[0] = dflt.type == T::Vec2 ? "a vector (x,y)" : "a vector (x,y,z)";
      } else if (dflt.type == T::Bool) {
        ok = p->type == T::Bool;
        accepts[0] = "true or false";
      }
      if (!ok) {
        std::string m = std::string(nameStr(name)) + " must be ";
        for (size_t k = 0; k < accepts.size(); k++)
          m += (k == 0 ? "" : k + 1 == accepts.size() ? " or " : ", ") + accepts[k];
        refuseParam(I, Err::typecheck, name, m);
      }
      v = *p;
    }
  }
  if (std::find(I.declaredParams.begin(), I.declaredParams.end(), name) == I.declaredParams.end())
    I.declaredParams.push_back(name);
  I.dictPut(I.currentDict(), Value::Name(name), v);
}

void op_default(Interp& I) {
  declareParam(I, I.top(1).name, I.top(), nullptr);
  I.pop(2);
}

// The text of a script `run` resolved, read through the sandbox: opened without a race on the
// path and only when it is a regular file (a FIFO is refused, never waited on), its size checked
// against --max-memory before a byte is read.
std::string readScriptFile(Interp& I, const std::string& path) {
  gk::InputFile in = sandbox().openRead(path);  // checkRead, and ioerror for a FIFO or a device
  I.checkMemory(in.size);
  std::string text(in.size, '\0');
  size_t got = 0;
  if (!gk::readAll(in.fd.get(), text.data(), text.size(), got))
    raise(Err::ioerror, "cannot read '" + path + "': " + std::strerror(errno));
  text.resize(got);
  return text;
}

void op_defaultor(Interp& I) {
  Value words = I.top();
  declareParam(I, I.top(2).name, I.top(1), &words);
  I.pop(3);
}

// /name given: whether -D name=... set it on the command line (a script that picks something
// itself unless told, as frame.gml's parting plane, asks this; the value alone cannot say).
void op_given(Interp& I) { I.top() = Value::Bool(I.params->findName(I.top().name) != nullptr); }

void op_refuseparam(Interp& I) { refuseParam(I, Err::rangecheck, I.top(1).name, std::string(I.top().sv())); }

// The file `run` reads. An absolute path is taken as it is; a relative one from the running
// script's folder, else from the first folder of the library path (the -I folders, then the
// installed scripts/ folder) that has it, as Ghostscript's library path: so "lib/frame.gml" run
// works from a script in any folder. Found nowhere: ioerror naming the places looked in.
std::filesystem::path runPath(Interp& I, const std::string& path) {
  namespace fs = std::filesystem;
  fs::path p(path);
  if (p.is_absolute()) return p;
  fs::path here = fs::path(I.currentFileDir()) / p;
  std::error_code ec;
  if (fs::exists(here, ec)) return here;
  for (const std::string& dir : I.libraryPath) {
    fs::path c = fs::path(dir) / p;
    if (fs::exists(c, ec)) return c;
  }
  std::string places;
  places.append("'").append(I.currentFileDir()).append("/' (the running script's folder)");
  for (const std::string& dir : I.libraryPath) places.append(", '").append(dir).append("/'");
  raise(Err::ioerror, "cannot read '" + path + "': it is in none of " + places);
}

void op_run(Interp& I) {
  std::filesystem::path p = runPath(I, std::string(I.top().sv()));
  sandbox().checkRead(p.string());
  std::error_code ec;
  if (std::filesystem::is_directory(p, ec))
    raise(Err::invalidfileaccess, "'" + p.string() + "' is a directory, not a script");
  SourceObj* s = I.newSource(readScriptFile(I, p.string()), p.lexically_normal().string());
  Frame f{FK::Source};
  f.owner = s;
  I.leaveEnv();  // the file's top level is outside the caller's registers (lexical)
  I.pushFrame(f);
  I.pop();
}

// help's name when the stack holds none: the next token of the running source, so that
// `help clip` works in a script as in the REPL (or the next element of the running procedure).
// Only a name is taken; anything else is left to run.
bool nextName(Interp& I, std::string& name) {
  if (I.estack.empty()) return false;
  Frame& f = I.estack.back();
  if (f.kind == FK::Source) {
    auto* src = static_cast<SourceObj*>(f.owner);
    const size_t pos = src->pos;
    const uint32_t line = src->line, col = src->col;
    Value v;
    SrcPos at;
    bool got = false;
    try {
      got = I.readObject(*src, v, at);
    } catch (const Error&) {
      got = false;
    }
    if (got && v.type == T::Name) {
      name = nameStr(v.name);
      return true;
    }
    src->pos = pos;  // not a name: it runs as it would have
    src->line = line;
    src->col = col;
    return false;
  }
  if (f.kind == FK::Proc && f.ip && f.ip != f.end && f.ip->type == T::Name) {
    name = nameStr(f.ip->name);
    f.ip++;
    return true;
  }
  return false;
}

void op_help(Interp& I) {
  std::string name;
  if (I.depth() && (I.top().type == T::String || I.top().type == T::Name)) {
    Value k = I.top();
    name = k.type == T::String ? std::string(k.sv()) : std::string(nameStr(k.name));
    I.pop();
  } else if (!nextName(I, name)) {
    I.out.put(helpOverview());
    return;
  }
  if (!name.empty() && name[0] == '/') name.erase(0, 1);
  if (const OpDef* o = findOp(name)) {
    I.out.put(std::string(o->name) + "  " + o->effect + "\n  " + o->doc + "  [" + o->family + "]\n");
  } else if (Value* v = I.lookup(intern(name))) {
    I.out.put(name + " is defined as " + repr(*v) + "\n");
  } else {
    I.out.put("'" + name + "' is neither an operator nor defined\n");
  }
}

// message refuse: ends the run as a usage error (exit status 2), for bad parameters and input.
void op_refuse(Interp& I) {
  std::string m(I.top().sv());
  throw Error{Err::rangecheck, m, true};
}

}  // namespace

// The table as rows, one an operator (clang-format would give each field a line).
// clang-format off
GML_TABLE(gmlOps, "GML",
  {"usereg", "→",
   "Opens a frame of registers for this run of the procedure: !x stores into x, :x pushes (or runs) it, ;x pushes it; "
     "procedures made inside keep the frame.",
   op_usereg, 0, 0, {}},
  {"default", "/name value →",
   "Defines name as value unless -D name=... set it on the command line; a -D value of another type than the default "
     "(a word for a number) is refused at once, exit status 2.",
   op_default, 2, 0, {tm::NAME, tm::ANY}},
  {"defaultor", "/name value words →",
   "As default, and -D name= may also give one of the strings in words (e.g. 0.5 [\"auto\"] for a fraction or auto).",
   op_defaultor, 3, 0, {tm::NAME, tm::ANY, tm::ARR}},
  {"given", "/name → bool",
   "Whether -D name=... set name on the command line (true even when it gave the default's value).", op_given, 1, 1,
   {tm::NAME}},
  {"refuseparam", "/name message →",
   "Refuses a parameter (exit status 2) with one line: -D name=VALUE as given, the message (what it accepts), and the "
     "declared default.",
   op_refuseparam, 2, -1, {tm::NAME, tm::STR}},
  {"run", "path →",
   "Runs another script; a relative path is looked for in the running script's folder, then the -I folders, then the "
     "installed scripts folder.",
   op_run, 1, 0, {tm::STR}},
  {"refuse", "message →",
   "Stops with rangecheck and that message; uncaught, gmlrun exits with status 2 (a bad parameter or input).", op_refuse,
   1, -1, {tm::STR}},
  {"help", "/name → | help NAME",
   "Prints an operator's stack effect and doc, or what a name is defined as; without a name or string on the stack it "
     "takes the next name of the running script (help clip), and with none lists the operators.",
   op_help, 0, -1, {}},
);
// clang-format on

}  // namespace gml
