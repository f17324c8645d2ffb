// registry.cpp: the list of operator tables, lookup by name, the words used in type errors, and
// the generated reference (--ops text and the README's Markdown section).
#include "registry.h"

#include <cstdio>
#include <cstdlib>
#include <unordered_map>

#include "escape.h"
#include "interp.h"

namespace gml {

// Each ops/*.cpp file defines one table (GML_TABLE, ops/opkit.h).
extern const OpTable stackOps, mathOps, logicOps, controlOps, typeOps, arrayOps, dictOps, printOps, vectorOps, gmlOps,
    gmlWordOps, meshOps, latticeOps, reportOps, htmlOps, fitOps, renderOps, brepOps, modelOps, packOps;

// The one list of every family's table, in the order the reference documents them. Rows of a
// geometry family each declare a cost unit, and the dispatcher meters their work in it.
namespace {
struct Family {
  const OpTable* table;
  bool geometry;
};
const Family kFamilies[] = {
    {&stackOps, false},   {&mathOps, false},  {&logicOps, false},  {&controlOps, false}, {&typeOps, false},
    {&arrayOps, false},   {&dictOps, false},  {&printOps, false},  {&vectorOps, false},  {&gmlOps, false},
    {&gmlWordOps, false}, {&meshOps, true},   {&latticeOps, true}, {&reportOps, true},   {&htmlOps, true},
    {&fitOps, true},      {&renderOps, true}, {&brepOps, true},    {&modelOps, true},    {&packOps, true},
};

// A geometry operator's call, in place of its body: the work its kernels report (gk::tick, in
// the row's cost unit) is metered against the steps --max-steps has left, stopped with
// limitcheck once past them, and charged here when the body is done: the one place geometry
// work is charged. An error on the way charges nothing more (the error's own steps apart).
void meteredCall(Interp& I) {
  const OpDef* op = I.currentOp();
  const uint64_t left = I.stepsLeft();
  if (left == UINT64_MAX) return op->body(I);  // no --max-steps: nothing to meter, ticks cost a load
  gk::Work work(op->traits.cost, gk::costTicks(Cost::Walk, left));
  struct Scope {
    gk::Work* prev;
    ~Scope() { gk::currentWork.store(prev, std::memory_order_relaxed); }
  } scope{gk::currentWork.exchange(&work, std::memory_order_relaxed)};
  try {
    op->body(I);
  } catch (const gk::WorkLimitError&) {
    I.chargeSteps(left + 1);  // all that is left and one more: limitcheck, as any step past the limit
    throw;
  }
  I.chargeSteps(work.ticks() / gk::costTicks(Cost::Walk, 1));
}

void registerRow(OpDef& o, const OpTable& tab) {
  o.family = tab.family;
  o.inl = uint8_t(o.traits.inl);
  if (tab.geometry && o.traits.cost == Cost::Unset) {
    // Found at start-up, by every test, rather than by a fuzzer finding a loop of it unbounded.
    std::fprintf(stderr, "internal error: operator '%s' (%s) declares no cost unit\n", o.name, tab.family);
    std::abort();
  }
  o.body = o.fn;
  if (o.traits.cost > Cost::Call) o.fn = meteredCall;
  o.anyTypes = true;
  for (int k = 0; k < o.nargs; k++) {
    o.anyTypes &= o.types[k] == tm::ANY;
    o.fast[k] = o.types[k] & ~PROC_BIT;
    if (o.types[k] & PROC_BIT) o.fast[k] |= bit(T::Array);
    if ((o.types[k] & PROC_BIT) && !(o.types[k] & bit(T::Array))) o.procArgs |= uint8_t(1u << k);
  }
}
}  // namespace

const std::vector<OpTable>& allOpTables() {
  static const std::vector<OpTable> tables = [] {
    std::vector<OpTable> t;
    for (const Family& f : kFamilies) {
      t.push_back(*f.table);
      t.back().geometry = f.geometry;
      for (size_t i = 0; i < f.table->count; i++) registerRow(const_cast<OpDef&>(f.table->ops[i]), t.back());
    }
    return t;
  }();
  return tables;
}

const OpDef* findOp(std::string_view name) {
  static const std::unordered_map<std::string_view, const OpDef*> index = [] {
    std::unordered_map<std::string_view, const OpDef*> m;
    for (auto& t : allOpTables())
      for (size_t i = 0; i < t.count; i++) m.emplace(t.ops[i].name, &t.ops[i]);
    return m;
  }();
  auto it = index.find(name);
  return it == index.end() ? nullptr : it->second;
}

namespace {
// Each type's word in messages and its name as the type operator returns it, in T's order.
struct TypeNames {
  const char *word, *name;
};
constexpr TypeNames kTypeNames[] = {
    {"null", "nulltype"},         {"integer", "integertype"},   {"real", "realtype"},
    {"boolean", "booleantype"},   {"mark", "marktype"},         {"name", "nametype"},
    {"operator", "operatortype"}, {"vec2", "vec2type"},         {"vec3", "vec3type"},
    {"string", "stringtype"},     {"array", "arraytype"},       {"dictionary", "dicttype"},
    {"register", "registertype"}, {"register", "registertype"}, {"path", "pathtype"},
    {"mesh", "meshtype"},         {"lines", "linestype"},       {"ray", "raytype"},
    {"plane", "planetype"},       {"brep", "breptype"},         {"edge", "edgetype"},
    {"balls", "ballstype"},       {"points", "pointstype"}};
static_assert(std::size(kTypeNames) == size_t(T::Count), "a row for every type, in T's order");
}  // namespace

const char* typeWord(T t) { return size_t(t) < size_t(T::Count) ? kTypeNames[size_t(t)].word : "?"; }
const char* typeName(T t) { return size_t(t) < size_t(T::Count) ? kTypeNames[size_t(t)].name : "unknowntype"; }

const char* typeWord(const Value& v) {
  if (v.type == T::Array && v.exec()) return "procedure";
  return typeWord(v.type);
}

std::string maskPhrase(uint32_t mask) {
  struct Known {
    uint32_t m;
    const char* p;
  };
  static const Known known[] = {
      {tm::ANY, "any value"},
      {tm::NUM, "a number"},
      {tm::INT, "an integer"},
      {tm::BOOL, "a boolean"},
      {tm::NAME, "a name"},
      {tm::STR, "a string"},
      {tm::ARR, "an array"},
      {tm::PROC, "a procedure"},
      {tm::DICT, "a dictionary"},
      {tm::VEC, "a vector"},
      {tm::VEC3, "a 3D vector"},
      {tm::NUMVEC, "a number or vector"},
      {tm::BOOLINT, "a boolean or integer"},
      {tm::STRNAME, "a string or name"},
      {tm::ARRSTR, "an array or string"},
      {tm::MESH, "a mesh"},
      {tm::LINES, "lines"},
      {tm::RAY, "a ray"},
      {tm::PLANE, "a plane"},
      {tm::BREP, "a B-rep"},
      {tm::EDGE, "an edge"},
      {tm::BALLS, "balls"},
      {tm::POINTS, "points"},
  };
  for (auto& k : known)
    if (k.m == mask) return k.p;
  std::string s;
  for (unsigned t = 0; t < unsigned(T::Count); t++) {
    if (!(mask & (1u << t))) continue;
    if (!s.empty()) s += " or ";
    s += typeWord(T(t));
  }
  if (mask & PROC_BIT) s += s.empty() ? "a procedure" : " or procedure";
  return s;
}

// The reference, table by table: `heading` gives a family's heading, `row` an operator's line.
template <class Heading, class Row>
static std::string reference(Heading heading, Row row) {
  std::string s;
  for (const OpTable& t : allOpTables()) {
    s += heading(t);
    for (const OpDef& o : t) s += row(t, o);
  }
  return s;
}

std::string opsText() {
  return reference([](const OpTable& t) { return std::string("\n") + t.family + "\n"; },
                   [](const OpTable&, const OpDef& o) {
                     std::string head = std::string("  ") + o.name;
                     head.resize(std::max<size_t>(head.size() + 1, 16), ' ');
                     head += o.effect;
                     head.resize(std::max<size_t>(head.size() + 2, 52), ' ');
                     return head + o.doc + "\n";
                   });
}

static std::string mdEscape(std::string_view in) { return gk::escaped(in, {{'|', "\\|"}}); }

std::string opsMarkdown() {
  std::string s = reference(
      [](const OpTable& t) {
        return std::string("\n### ") + t.family +
               (t.geometry ? "\n\n| operator | stack effect | what it does | cost unit |\n|---|---|---|---|\n"
                           : "\n\n| operator | stack effect | what it does |\n|---|---|---|\n");
      },
      [](const OpTable& t, const OpDef& o) {
        std::string r = "| `" + mdEscape(o.name) + "` | `" + mdEscape(o.effect) + "` | " + mdEscape(o.doc) + " |";
        if (t.geometry) r += std::string(" ") + gk::kCostUnits[size_t(o.traits.cost)].name + " |";
        return r + "\n";
      });
  s += "\n### cost units\n\nWhat a unit of a geometry operator's work costs against `--max-steps` (its row's last "
       "column);"
       " its kernels count the units as they work.\n\n| unit | what one costs |\n|---|---|\n";
  for (size_t c = size_t(Cost::Call); c < size_t(Cost::Count); c++)
    s += std::string("| ") + gk::kCostUnits[c].name + " | " + mdEscape(gk::kCostUnits[c].what) + " |\n";
  return s;
}

}  // namespace gml
