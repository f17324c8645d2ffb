// dicts.cpp: dictionaries and the dictionary stack: dict begin end def load store known undef
// where currentdict countdictstack << >>.
#include "opkit.h"

namespace gml {
namespace {

Value keyOf(Interp& I, const Value& k) {
  if (k.type == T::Null) raise(Err::typecheck, "null cannot be a key");
  Value r = normKey(k);
  if (k.type == T::String) I.noteNames();
  return r;
}

std::string keyText(const Value& k) {
  if (k.type == T::Name) return std::string("'").append(nameStr(k.name)).append("'");
  return repr(k);
}

void op_dict(Interp& I) {
  int64_t n = I.top().i;
  if (n < 0) raise(Err::rangecheck, "dictionary size " + std::to_string(n) + " is negative");
  if (n > (int64_t(1) << 28))
    raise(Err::limitcheck, "a dictionary of " + std::to_string(n) + " entries is over the limit");
  I.top() = I.newDict(uint32_t(n));
}

void op_begin(Interp& I) {
  if (I.dstack.size() >= I.limits.dstack)
    raise(Err::dictstackoverflow, "more than " + std::to_string(I.limits.dstack) + " dictionaries begun");
  I.beginDict(I.top().dict());
  I.pop();
}

void op_end(Interp& I) {
  if (I.dstack.size() <= 2) raise(Err::dictstackunderflow, "'end' without a matching 'begin'");
  I.endDict();
}

void op_def(Interp& I) {
  // A name already in the dictionary takes one probe, without normalising the key.
  DictObj* cur = I.currentDict();
  if (I.top(1).type == T::Name && cur != I.systemdict)
    if (Value* v = cur->findName(I.top(1).name)) {
      *v = I.top();
      I.pop(2);
      return;
    }
  Value k = keyOf(I, I.top(1));
  checkWritable(I, I.currentDict());
  I.dictPut(I.currentDict(), k, I.top());
  I.pop(2);
}

void op_load(Interp& I) {
  Value k = keyOf(I, I.top());
  Value* v = k.type == T::Name ? I.lookup(k.name) : nullptr;
  if (!v)
    for (size_t i = I.dstack.size(); i-- > 0 && !v;) v = I.dstack[i]->find(k);
  if (!v) raise(Err::undefined, keyText(k) + " is not defined");
  I.top() = *v;
}

DictObj* whereDefined(Interp& I, const Value& k) {
  for (size_t i = I.dstack.size(); i-- > 0;)
    if (I.dstack[i]->find(k)) return I.dstack[i];
  return nullptr;
}

void op_store(Interp& I) {
  Value k = keyOf(I, I.top(1));
  DictObj* d = whereDefined(I, k);
  if (!d) d = I.currentDict();
  checkWritable(I, d);
  I.dictPut(d, k, I.top());
  I.pop(2);
}

void op_known(Interp& I) {
  Value k = keyOf(I, I.top());
  bool r = I.top(1).dict()->find(k) != nullptr;
  I.pop();
  I.top() = Value::Bool(r);
}

void op_undef(Interp& I) {
  Value k = keyOf(I, I.top());
  checkWritable(I, I.top(1).dict());
  I.top(1).dict()->remove(k);
  I.pop(2);
}

void op_where(Interp& I) {
  Value k = keyOf(I, I.top());
  DictObj* d = whereDefined(I, k);
  if (d) {
    I.push(Value::Bool(true));  // room first: a full stack leaves the key in place
    I.top(1) = Value::Ref(T::Dict, d);
  } else {
    I.top() = Value::Bool(false);
  }
}

void op_currentdict(Interp& I) { I.push(Value::Ref(T::Dict, I.currentDict())); }
void op_countdictstack(Interp& I) { I.push(Value::Int(int64_t(I.dstack.size()))); }

void op_dictstart(Interp& I) { I.push(Value::Mark()); }

void op_dictend(Interp& I) {
  const size_t n = findMark(I, "'>>' has no matching '<<'");  // the scan charges the copy's steps too
  if (n % 2) raise(Err::rangecheck, "'<< >>' needs key value pairs, got an odd count of " + std::to_string(n));
  Value* base = I.stackBase() + I.depth() - n;
  for (size_t k = 0; k < n; k += 2) keyOf(I, base[k]);
  Value d = I.newDict(uint32_t(n / 2));
  for (size_t k = 0; k < n; k += 2) {  // a repeated key keeps its first value, as in Ghostscript
    Value key = normKey(base[k]);
    if (!d.dict()->find(key)) I.dictPut(d.dict(), key, base[k + 1]);
  }
  I.pop(n + 1);
  I.push(d);
}

}  // namespace

// The table as rows, one an operator (clang-format would give each field a line).
// clang-format off
GML_TABLE(dictOps, "dictionaries",
  {"dict", "n → dict", "A new empty dictionary with room for n entries (it grows as needed).", op_dict, 1, 1, {tm::INT}},
  {"begin", "dict →", "Pushes dict on the dictionary stack.", op_begin, 1, 0, {tm::DICT}},
  {"end", "→", "Pops the dictionary stack.", op_end, 0, 0, {}},
  {"def", "key value →", "Defines key in the current dictionary.", op_def, 2, 0, {tm::ANY, tm::ANY}},
  {"load", "key → value", "Looks key up through the dictionary stack.", op_load, 1, 1, {tm::ANY}},
  {"store", "key value →", "Replaces key where it is defined, else defines it in the current dictionary.", op_store, 2,
   0, {tm::ANY, tm::ANY}},
  {"known", "dict key → bool", "Whether key is in dict.", op_known, 2, 1, {tm::DICT, tm::ANY}},
  {"undef", "dict key →", "Removes key from dict.", op_undef, 2, 0, {tm::DICT, tm::ANY}},
  {"where", "key → dict true | false", "Finds the dictionary that defines key.", op_where, 1, -1, {tm::ANY}},
  {"currentdict", "→ dict", "The dictionary on top of the dictionary stack.", op_currentdict, 0, 1, {}},
  {"countdictstack", "→ n", "The depth of the dictionary stack.", op_countdictstack, 0, 1, {}},
  {"<<", "→ mark", "Starts a dictionary (pushes a mark).", op_dictstart, 0, 1, {}},
  {">>", "mark k1 v1 .. kn vn → dict", "Makes a dictionary of the pairs above the mark.", op_dictend, 0, -1, {}},
);
// clang-format on

}  // namespace gml
