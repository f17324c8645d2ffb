// reader.cpp: the lexer and reader. It turns source text into values: numbers, "strings",
// (x,y,z) vectors, names, /literals, //immediates, !x :x ;x registers, .a.b paths and whole
// {procedures}, which are read iteratively so that deep nesting cannot overflow the C++ stack.
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>

#include "interp.h"
#include "names.h"

namespace gml {

namespace {

inline bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == '\f' || c == '\0'; }
inline bool isDelim(char c) {
  return c == '(' || c == ')' || c == '<' || c == '>' || c == '[' || c == ']' || c == '{' || c == '}' || c == '/' ||
         c == '%' || c == '"';
}
inline bool isRegular(char c) { return !isSpace(c) && !isDelim(c); }
inline bool isNameStart(char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; }

struct Lexer {
  SourceObj& s;
  const char* p;
  const char* e;
  explicit Lexer(SourceObj& src) : s(src), p(src.text.data() + src.pos), e(src.text.data() + src.text.size()) {}
  ~Lexer() { s.pos = size_t(p - s.text.data()); }

  char peek(size_t k = 0) const { return p + k < e ? p[k] : '\0'; }
  bool atEnd() const { return p >= e; }
  void adv() {
    if (*p == '\n') {
      s.line++;
      s.col = 1;
    } else {
      s.col++;
    }
    p++;
  }
  SrcPos here() const { return {s.file, s.line, s.col}; }
};

}  // namespace

// Parses a whole token as a number. PostScript forms: 12 -3 +4 1.5 .5 -.5 1e3 1.5E-2 16#ff.
bool parseNumber(std::string_view t, Value& out) {
  if (t.empty()) return false;
  size_t i = 0;
  bool neg = false;
  if (t[0] == '+' || t[0] == '-') {
    neg = t[0] == '-';
    i = 1;
  }
  if (i >= t.size()) return false;
  // radix: base#digits (no sign allowed)
  size_t hash = t.find('#');
  if (hash != std::string_view::npos && i == 0) {
    int base = 0;
    for (size_t k = 0; k < hash; k++) {
      if (t[k] < '0' || t[k] > '9') return false;
      base = base * 10 + (t[k] - '0');
      if (base > 36) return false;
    }
    if (base < 2 || hash + 1 >= t.size()) return false;
    uint64_t v = 0;
    for (size_t k = hash + 1; k < t.size(); k++) {
      char c = t[k];
      int d = (c >= '0' && c <= '9')   ? c - '0'
              : (c >= 'a' && c <= 'z') ? c - 'a' + 10
              : (c >= 'A' && c <= 'Z') ? c - 'A' + 10
                                       : 99;
      if (d >= base) return false;
      v = v * uint64_t(base) + uint64_t(d);
      if (v > 0xffffffffffffffffull / 64) return false;
    }
    out = Value::Int(int64_t(v));
    return true;
  }
  bool digits = false, dot = false, exp = false;
  for (size_t k = i; k < t.size(); k++) {
    char c = t[k];
    if (c >= '0' && c <= '9') {
      digits = true;
      continue;
    }
    if (c == '.' && !dot && !exp) {
      dot = true;
      continue;
    }
    if ((c == 'e' || c == 'E') && digits && !exp) {
      exp = true;
      if (k + 1 < t.size() && (t[k + 1] == '+' || t[k + 1] == '-')) k++;
      if (k + 1 >= t.size()) return false;
      continue;
    }
    return false;
  }
  if (!digits) return false;
  std::string buf(t);
  if (!dot && !exp) {
    errno = 0;
    char* end;
    long long v = std::strtoll(buf.c_str(), &end, 10);
    if (errno == ERANGE) {
      out = Value::Real(std::strtod(buf.c_str(), nullptr));
      return true;
    }
    (void)neg;
    out = Value::Int(v);
    return true;
  }
  double d = std::strtod(buf.c_str(), nullptr);
  if (!std::isfinite(d)) return false;
  out = Value::Real(d);
  return true;
}

bool Interp::readObject(SourceObj& src, Value& out, SrcPos& pos) {
  Lexer L(src);
  // Procedures under construction: elements and their positions.
  struct Open {
    std::vector<Value> v;
    std::vector<SrcPos> pos;
    SrcPos start;
  };
  std::vector<Open> open;

  auto fail = [&](const SrcPos& at, std::string msg) -> void {
    curIp_ = nullptr;
    curTokPos_ = at;
    curOp_ = nullptr;
    raise(Err::syntaxerror, std::move(msg));
  };

  for (;;) {
    // skip white space and comments
    while (!L.atEnd()) {
      char c = L.peek();
      if (isSpace(c)) {
        L.adv();
        continue;
      }
      if (c == '%') {
        while (!L.atEnd() && L.peek() != '\n') L.adv();
        continue;
      }
      break;
    }
    if (L.atEnd()) {
      if (!open.empty()) fail(open.back().start, "unterminated procedure: '{' has no matching '}'");
      return false;
    }
    SrcPos at = L.here();
    char c = L.peek();
    Value tok;
    bool have = true;

    if (c == '{') {
      L.adv();
      open.push_back({});
      open.back().start = at;
      continue;
    } else if (c == '}') {
      L.adv();
      if (open.empty()) fail(at, "unmatched '}'");
      ArrayObj* a = make<ArrayObj>();
      a->v = std::move(open.back().v);
      a->pos = std::move(open.back().pos);
      heap.account(a->v.size() * (sizeof(Value) + sizeof(SrcPos)));
      tok = Value::Ref(T::Array, a, 0, uint32_t(a->v.size()), true);
      at = open.back().start;
      open.pop_back();
    } else if (c == '"') {
      L.adv();
      std::string s;
      for (;;) {
        if (L.atEnd()) fail(at, "unterminated string: '\"' has no closing '\"'");
        char d = L.peek();
        if (d == '"') {
          L.adv();
          break;
        }
        if (d == '\\') {
          L.adv();
          if (L.atEnd()) fail(at, "unterminated string");
          char x = L.peek();
          L.adv();
          if (x == '\n') continue;  // a line continuation
          const auto* e = std::find_if(std::begin(kStringEscapes), std::end(kStringEscapes),
                                       [x](const StringEscape& k) { return k.letter == x; });
          if (e == std::end(kStringEscapes))
            fail(L.here(), std::string("unknown escape '\\") + x + "' in string (use \\n \\t \\\" \\\\)");
          s.push_back(e->c);
          continue;
        }
        s.push_back(d);
        L.adv();
      }
      tok = newString(s);
    } else if (c == '(') {
      // (x,y) or (x,y,z): numbers separated by commas. Anything else is an error.
      L.adv();
      double comp[3];
      int n = 0;
      const char* msg = nullptr;
      for (;;) {
        while (!L.atEnd() && (L.peek() == ' ' || L.peek() == '\t')) L.adv();
        std::string num;
        while (!L.atEnd() && L.peek() != ',' && L.peek() != ')' && !isSpace(L.peek()) && L.peek() != '"') {
          num.push_back(L.peek());
          L.adv();
        }
        while (!L.atEnd() && (L.peek() == ' ' || L.peek() == '\t')) L.adv();
        Value nv;
        if (!parseNumber(num, nv)) {
          msg = "bad";
          break;
        }
        if (n == 3) {
          msg = "too many";
          break;
        }
        comp[n++] = nv.num();
        if (L.atEnd()) {
          msg = "bad";
          break;
        }
        if (L.peek() == ',') {
          L.adv();
          continue;
        }
        if (L.peek() == ')') {
          L.adv();
          break;
        }
        msg = "bad";
        break;
      }
      if (msg || n < 2) {
        if (msg && std::string(msg) == "too many") fail(at, "a vector has 2 or 3 components, as in (1,2) or (1,2,3)");
        fail(at, "'(' starts a vector like (1,2,3); write strings in double quotes: \"text\"");
      }
      tok = n == 2 ? Value::Vec2(comp[0], comp[1]) : Value::Vec3(comp[0], comp[1], comp[2]);
    } else if (c == ')') {
      L.adv();
      fail(at, "unmatched ')'; write strings in double quotes: \"text\"");
    } else if (c == '[' || c == ']') {
      L.adv();
      tok = Value::Name(intern(std::string_view(&c, 1)), true);
    } else if (c == '<' || c == '>') {
      if (L.peek(1) == c) {
        L.adv();
        L.adv();
        tok = Value::Name(intern(c == '<' ? "<<" : ">>"), true);
      } else {
        L.adv();
        fail(at, std::string("unexpected '") + c + "' (dictionaries are written << /key value >>)");
      }
    } else if (c == '/') {
      L.adv();
      bool immediate = false;
      if (L.peek() == '/') {
        L.adv();
        immediate = true;
      }
      std::string name;
      while (!L.atEnd() && isRegular(L.peek())) {
        name.push_back(L.peek());
        L.adv();
      }
      uint32_t id = internLimited(name);
      if (immediate) {
        Value* v = lookup(id);
        if (!v) {
          curIp_ = nullptr;
          curTokPos_ = at;
          curOp_ = nullptr;
          raise(Err::undefined, "'//" + name + "' is not defined when read");
        }
        tok = *v;
      } else {
        tok = Value::Name(id, false);
      }
    } else {
      std::string t;
      while (!L.atEnd() && isRegular(L.peek())) {
        t.push_back(L.peek());
        L.adv();
      }
      if (parseNumber(t, tok)) {
      } else if ((t[0] == '!' || t[0] == ':' || t[0] == ';') && t.size() > 1) {
        tok.type = t[0] == '!' ? T::RegStore : T::RegLoad;
        tok.flags = F_EXEC;
        tok.aux = t[0] == ';';  // ;x pushes the register's value without running it
        tok.name = internLimited(std::string_view(t).substr(1));
      } else if (t[0] == '.' && t.size() > 1 && isNameStart(t[1])) {
        PathObj* po = make<PathObj>();
        size_t k = 1;
        while (k <= t.size()) {
          size_t dot = t.find('.', k);
          if (dot == std::string::npos) dot = t.size();
          if (dot == k) fail(at, "empty key in path '" + t + "'");
          po->keys.push_back(internLimited(std::string_view(t).substr(k, dot - k)));
          k = dot + 1;
        }
        tok = Value::Ref(T::Path, po, 0, uint32_t(po->keys.size()), true);
      } else {
        tok = Value::Name(internLimited(t), true);
        noteNames();
      }
    }
    (void)have;
    if (open.empty()) {
      out = tok;
      pos = at;
      return true;
    }
    open.back().v.push_back(tok);
    open.back().pos.push_back(at);
  }
}

}  // namespace gml
