// value.h: the 32-byte tagged value every stack, array and dictionary holds, and the heap objects
// it can point to. Scalars and 2D/3D vectors live inline, so arithmetic never allocates.
#pragma once
#include <cstdint>
#include <cstring>
#include <string>
#include <string_view>
#include <vector>

namespace gml {

struct OpDef;
struct Obj;
struct StringObj;
struct ArrayObj;
struct DictObj;

// Value types. The order matters: type masks are bit sets over these numbers.
enum class T : uint8_t {
  Null,
  Int,
  Real,
  Bool,
  Mark,
  Name,
  Op,
  Vec2,
  Vec3,
  String,
  Array,  // literal array, or procedure when executable
  Dict,
  RegLoad,   // :x, and ;x when aux is 1 (pushed without running)
  RegStore,  // !x
  Path,      // .a.b
  Mesh,
  Lines,
  Ray,
  Plane,
  Brep,    // a half-edge B-rep (ops/brep.cpp)
  Edge,    // a half-edge of a B-rep: obj is the B-rep, off the half-edge
  Balls,   // node balls: a centre and a radius each (ops/geomvalues.h)
  Points,  // a set of 3D points
  Count
};

// Per-value flag bits. F_CLOSURE: a procedure whose ref.env is set (tested as a flag, which the
// execution loop reads anyway, rather than loading the pointer on every call).
// The execution loop tests `flags == F_EXEC` for "a procedure, not a closure" in one compare.
enum : uint8_t { F_EXEC = 1, F_CLOSURE = 2 };

struct Value {
  T type = T::Null;
  uint8_t flags = 0;
  uint16_t aux = 0;  // operators: their inline code (OpDef::inl), read without loading the OpDef
  uint32_t len = 0;  // length of strings and arrays
  union {
    int64_t i;
    double r;
    bool b;
    uint32_t name;
    const OpDef* op;
    struct {
      Obj* obj;
      uint32_t off;  // start inside a shared string or array
      // A procedure's register frame (RegFrame, interp.h), captured when the procedure was
      // pushed inside a usereg frame (F_CLOSURE is then set); null for one made outside any
      // frame. Only arrays set it.
      Obj* env;
    } ref;
    double v[3];
  };

  Value() : i(0) { v[1] = v[2] = 0; }

  bool exec() const { return flags & F_EXEC; }
  bool isNum() const { return type == T::Int || type == T::Real; }
  bool isVec() const { return type == T::Vec2 || type == T::Vec3; }
  bool isProc() const { return type == T::Array && (flags & F_EXEC); }
  bool isHeap() const { return type >= T::String && type != T::RegLoad && type != T::RegStore; }
  double num() const { return type == T::Int ? double(i) : r; }

  StringObj* str() const { return reinterpret_cast<StringObj*>(ref.obj); }
  ArrayObj* arr() const { return reinterpret_cast<ArrayObj*>(ref.obj); }
  DictObj* dict() const { return reinterpret_cast<DictObj*>(ref.obj); }
  inline Value* elems() const;  // first element of an array value
  inline char* chars() const;   // first byte of a string value
  std::string_view sv() const { return {chars(), len}; }

  static Value Int(int64_t x) {
    Value v;
    v.type = T::Int;
    v.i = x;
    return v;
  }
  static Value Real(double x) {
    Value v;
    v.type = T::Real;
    v.r = x;
    return v;
  }
  static Value Bool(bool x) {
    Value v;
    v.type = T::Bool;
    v.b = x;
    return v;
  }
  static Value Null() { return Value(); }
  static Value Mark() {
    Value v;
    v.type = T::Mark;
    return v;
  }
  static Value Name(uint32_t id, bool exec = false) {
    Value v;
    v.type = T::Name;
    v.name = id;
    v.flags = exec ? F_EXEC : 0;
    return v;
  }
  static inline Value Op(const OpDef* op);  // in registry.h: aux carries the operator's inline code
  static Value Vec2(double x, double y) {
    Value v;
    v.type = T::Vec2;
    v.v[0] = x;
    v.v[1] = y;
    v.v[2] = 0;
    return v;
  }
  static Value Vec3(double x, double y, double z) {
    Value v;
    v.type = T::Vec3;
    v.v[0] = x;
    v.v[1] = y;
    v.v[2] = z;
    return v;
  }
  static Value Ref(T t, Obj* o, uint32_t off = 0, uint32_t len = 0, bool exec = false) {
    Value v;
    v.type = t;
    v.ref.obj = o;
    v.ref.off = off;
    v.len = len;
    v.flags = exec ? F_EXEC : 0;
    return v;
  }
};
static_assert(sizeof(Value) == 32, "Value must stay 32 bytes");

// ---------------------------------------------------------------- heap objects
// Every heap object is owned by the Heap (heap.h), which frees unreachable ones (mark and sweep).
struct Obj {
  Obj* next = nullptr;
  bool marked = false;
  virtual ~Obj() = default;
  virtual void trace(std::vector<Obj*>& work) { (void)work; }  // push children for marking
  virtual size_t bytes() const = 0;                            // for GC pacing and memory limits
  virtual std::string describe() const { return "-object-"; }  // short printed form
};

struct StringObj : Obj {
  std::string s;
  size_t bytes() const override { return sizeof(*this) + s.capacity(); }
};

// A source position: file id (index in Interp::files), line and column, 1-based.
struct SrcPos {
  uint32_t file = 0, line = 0, col = 0;
};

struct ArrayObj : Obj {
  std::vector<Value> v;
  std::vector<SrcPos> pos;  // parallel to v for procedures read from source; empty otherwise
  void trace(std::vector<Obj*>& work) override;
  size_t bytes() const override {
    return sizeof(*this) + v.capacity() * sizeof(Value) + pos.capacity() * sizeof(SrcPos);
  }
};

// A path `.a.b`: the key names in order.
struct PathObj : Obj {
  std::vector<uint32_t> keys;
  size_t bytes() const override { return sizeof(*this) + keys.capacity() * 4; }
};

inline Value* Value::elems() const { return arr()->v.data() + ref.off; }
inline char* Value::chars() const { return str()->s.data() + ref.off; }

inline void pushChild(std::vector<Obj*>& work, const Value& v) {
  if (v.isHeap() && v.ref.obj && !v.ref.obj->marked) work.push_back(v.ref.obj);
  if (v.type == T::Array && v.ref.env && !v.ref.env->marked) work.push_back(v.ref.env);
}

inline void ArrayObj::trace(std::vector<Obj*>& work) {
  for (const Value& e : v) pushChild(work, e);
}

// A string's escapes: a character and the letter after the backslash that stands for it (the
// reader reads them, `==` writes them).
struct StringEscape {
  char c, letter;
};
inline constexpr StringEscape kStringEscapes[] = {{'\n', 'n'}, {'\t', 't'},  {'\r', 'r'},
                                                  {'"', '"'},  {'\\', '\\'}, {'\0', '0'}};

// Identity/equality as PostScript's eq defines it.
bool valuesEqual(const Value& a, const Value& b);
// The same type and the same contents of the value itself: numbers of one type by value, names
// by id, composites by identity (a dictionary's key match, and eq once its own cases are done).
bool sameValue(const Value& a, const Value& b);

}  // namespace gml
