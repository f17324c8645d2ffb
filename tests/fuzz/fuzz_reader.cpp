// fuzz_reader.cpp: the lexer and reader on arbitrary text, without executing anything. Every
// object is read with Interp::readObject from one SourceObj, as the execution loop reads a
// script, until the end of the text or a syntax error. Each object is also printed with `==`'s
// writeRepr and `=`'s writeText, which walk whatever the reader built.
//
// A gml::Error (syntaxerror; undefined for a //name that is not defined) is the reader refusing
// the text: fine. Anything else escaping, or a sanitizer report, is a finding.
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "interp.h"

namespace {

[[noreturn]] void finding(const char* what, const char* detail = "") {
  std::fprintf(stderr, "fuzz_reader: %s %s\n", what, detail);
  std::abort();
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  // One machine for the whole run: reading touches only the heap (collected below) and the
  // process-wide name table, never the stacks or the dictionaries.
  static gml::Interp* I = new gml::Interp();
  try {
    gml::SourceObj* s = I->make<gml::SourceObj>();
    s->text.assign(reinterpret_cast<const char*>(data), size);
    s->file = I->fileId("<fuzz>");
    gml::Value v;
    gml::SrcPos pos;
    std::string out;
    size_t n = 0;
    while (I->readObject(*s, v, pos)) {
      if (pos.line == 0 || pos.col == 0) finding("object read at an invalid position");
      if (s->pos > s->text.size()) finding("source position past the end of the text");
      out.clear();
      gml::writeRepr(out, v);
      gml::writeText(out, v);
      if (++n > size + 1) finding("more objects than bytes: the reader is not advancing");
    }
    if (s->pos != s->text.size()) finding("end of source reported before the end of the text");
  } catch (const gml::Error&) {
    // syntaxerror (or undefined for //name): the reader refusing the text
  } catch (const std::exception& e) {
    finding("exception other than gml::Error escaped readObject:", e.what());
  }
  I->collectGarbage();  // nothing read is rooted: frees it all
  return 0;
}
