// read_ply.cpp: PLY, ASCII and binary of either byte order.
#include "mesh_io_detail.h"

namespace gk::io {

namespace {

enum class PlyType { I8, U8, I16, U16, I32, U32, F32, F64 };

bool plyTypeOf(std::string_view s, PlyType& t) {
  static const std::pair<const char*, PlyType> names[] = {
      {"char", PlyType::I8},   {"int8", PlyType::I8},     {"uchar", PlyType::U8},   {"uint8", PlyType::U8},
      {"short", PlyType::I16}, {"int16", PlyType::I16},   {"ushort", PlyType::U16}, {"uint16", PlyType::U16},
      {"int", PlyType::I32},   {"int32", PlyType::I32},   {"uint", PlyType::U32},   {"uint32", PlyType::U32},
      {"float", PlyType::F32}, {"float32", PlyType::F32}, {"double", PlyType::F64}, {"float64", PlyType::F64}};
  for (auto& [n, ty] : names)
    if (s == n) {
      t = ty;
      return true;
    }
  return false;
}

// Indexed by PlyType: each type's size in a binary body and its loader.
template <class S>
double loadAs(const unsigned char* p, bool swap) {
  return static_cast<double>(loadScalar<S>(p, swap));
}
struct PlyTypeInfo {
  size_t size;
  double (*load)(const unsigned char*, bool swap);
};
constexpr PlyTypeInfo kPlyTypes[] = {{1, loadAs<int8_t>},   {1, loadAs<uint8_t>}, {2, loadAs<int16_t>},
                                     {2, loadAs<uint16_t>}, {4, loadAs<int32_t>}, {4, loadAs<uint32_t>},
                                     {4, loadAs<float>},    {8, loadAs<double>}};
static_assert(std::size(kPlyTypes) == static_cast<size_t>(PlyType::F64) + 1);
const PlyTypeInfo& plyInfo(PlyType t) { return kPlyTypes[static_cast<size_t>(t)]; }
size_t plySize(PlyType t) { return plyInfo(t).size; }

struct PlyProp {
  std::string name;
  bool list = false;
  PlyType type = PlyType::F32, countType = PlyType::U8;
};
struct PlyElem {
  std::string name;
  uint64_t count = 0;
  std::vector<PlyProp> props;
};

// Binary body source: bounds-checked reads.
// A list count for messages: counts past 2^64 (1e30 in a broken file) cannot become integers.
static std::string countText(double count) {
  if (count >= 0 && count < 1.8e19) return std::to_string(static_cast<uint64_t>(count));
  char b[32];
  std::snprintf(b, sizeof b, "%g", count);
  return b;
}

struct PlyBinary {
  const Ctx& c;
  const unsigned char *p, *e;
  bool swap;
  const std::string* where;  // current element name, for messages
  size_t remaining() const { return static_cast<size_t>(e - p); }
  double read(PlyType t) {
    const size_t n = plySize(t);
    if (remaining() < n) c.fail("truncated PLY (the file ends inside element '" + *where + "')");
    const double v = plyInfo(t).load(p, swap);
    p += n;
    return v;
  }
  // Fails fast when a list claims more items than the file can hold.
  void needItems(double count, PlyType item) {
    if (count > static_cast<double>(remaining() / plySize(item)))
      c.fail("truncated PLY (a list in element '" + *where + "' claims " + countText(count) + " items)");
  }
};

// ASCII body source: whitespace-separated numbers.
struct PlyAscii {
  const Ctx& c;
  const char *b, *p, *e;
  const std::string* where;
  size_t remaining() const { return static_cast<size_t>(e - p); }
  double read(PlyType) {
    p = skipSpace(p, e);
    if (p == e) c.fail("truncated PLY (the file ends inside element '" + *where + "')");
    double v;
    const char* tok = p;
    if (!parseReal(p, e, v) || (p < e && !isSpace(*p)))
      c.fail("PLY line " + std::to_string(lineOf(b, tok)) + ": bad number '" +
             excerpt(std::string_view(tok, static_cast<size_t>(tokenEnd(tok, e) - tok))) + "'");
    return v;
  }
  void needItems(double count, PlyType) {
    if (count > static_cast<double>(remaining()))
      c.fail("truncated PLY (a list in element '" + *where + "' claims " + countText(count) + " items)");
  }
};

struct PlyHeader {
  enum Format { Ascii, BinaryLE, BinaryBE } format = Ascii;
  std::vector<PlyElem> elems;
  size_t bodyOffset = 0;
};

PlyHeader readPlyHeader(const Ctx& c, std::string_view data) {
  PlyHeader h;
  const char *b = data.data(), *p = b, *e = b + data.size();
  auto bad = [&](const char* where, const std::string& why) {
    c.fail("broken PLY header (line " + std::to_string(lineOf(b, where)) + "): " + why);
  };
  bool first = true, haveFormat = false;
  for (;;) {
    if (p >= e) c.fail("broken PLY header: no 'end_header'");
    const char* le = static_cast<const char*>(std::memchr(p, '\n', static_cast<size_t>(e - p)));
    const char* next = le ? le + 1 : e;
    if (!le) le = e;
    const char* line = p;
    // Split the line into words.
    std::vector<std::string_view> w;
    for (const char* q = skipBlank(p, le); q < le; q = skipBlank(q, le)) {
      const char* qe = q;
      while (qe < le && !isBlank(*qe)) ++qe;
      w.emplace_back(q, static_cast<size_t>(qe - q));
      q = qe;
    }
    p = next;
    if (first) {
      if (w.size() != 1 || w[0] != "ply") c.fail("not a PLY file (it does not start with 'ply')");
      first = false;
      continue;
    }
    if (w.empty() || w[0] == "comment" || w[0] == "obj_info") continue;
    if (w[0] == "end_header") {
      h.bodyOffset = static_cast<size_t>(next - b);
      break;
    }
    if (w[0] == "format") {
      if (w.size() < 2) bad(line, "'format' needs a format name");
      if (w[1] == "ascii")
        h.format = PlyHeader::Ascii;
      else if (w[1] == "binary_little_endian")
        h.format = PlyHeader::BinaryLE;
      else if (w[1] == "binary_big_endian")
        h.format = PlyHeader::BinaryBE;
      else
        bad(line, "unknown format '" + excerpt(w[1]) + "'");
      haveFormat = true;
    } else if (w[0] == "element") {
      if (w.size() != 3) bad(line, "'element' needs a name and a count");
      PlyElem el;
      el.name = std::string(w[1]);
      const char* q = w[2].data();
      long long n;
      if (!parseInt(q, w[2].data() + w[2].size(), n) || q != w[2].data() + w[2].size() || n < 0)
        bad(line, "bad element count '" + excerpt(w[2]) + "'");
      el.count = static_cast<uint64_t>(n);
      h.elems.push_back(std::move(el));
    } else if (w[0] == "property") {
      if (h.elems.empty()) bad(line, "'property' before any 'element'");
      PlyProp pr;
      if (w.size() == 5 && w[1] == "list") {
        pr.list = true;
        if (!plyTypeOf(w[2], pr.countType) || !plyTypeOf(w[3], pr.type)) bad(line, "unknown property type");
        if (pr.countType == PlyType::F32 || pr.countType == PlyType::F64)
          bad(line, "a list count must be an integer type");
        pr.name = std::string(w[4]);
      } else if (w.size() == 3) {
        if (!plyTypeOf(w[1], pr.type)) bad(line, "unknown property type '" + excerpt(w[1]) + "'");
        pr.name = std::string(w[2]);
      } else {
        bad(line, "malformed 'property' line");
      }
      h.elems.back().props.push_back(std::move(pr));
    } else {
      // A number or a binary byte where a keyword should be: the data has begun without one.
      const unsigned char c0 = static_cast<unsigned char>(w[0][0]);
      if (std::isdigit(c0) || c0 == '-' || c0 == '+' || c0 == '.' || c0 < 0x20 || c0 >= 0x7f)
        bad(line, "no 'end_header' before the data (found '" + excerpt(w[0]) + "' where a keyword should be)");
      bad(line, "unknown keyword '" + excerpt(w[0]) + "'");
    }
  }
  if (!haveFormat) c.fail("broken PLY header: no 'format' line");
  return h;
}

template <class Src>
Mesh readPlyBody(const Ctx& c, const PlyHeader& h, Src& src, size_t minBytesPerValue) {
  Mesh m;
  std::vector<uint32_t> poly;
  std::vector<long long> strip;
  uint64_t maxIndex = 0;
  bool anyIndex = false, haveVertices = false;
  size_t shortFaces = 0;

  auto toIndex = [&](double v, const std::string& el) -> long long {
    if (v != std::floor(v) || std::fabs(v) > 4294967295.0) c.fail("PLY element '" + el + "' has a bad vertex index");
    return static_cast<long long>(v);
  };
  // Reads a list's count, checked against what the rest of the file can hold.
  auto listCount = [&](const PlyProp& pr, const std::string& el) {
    const double n = src.read(pr.countType);
    if (n < 0) c.fail("PLY element '" + el + "' has a negative list count");
    src.needItems(n, pr.type);
    return n;
  };
  // Reads past one property: a value, or a list and its items.
  auto skip = [&](const PlyProp& pr, const std::string& el) {
    if (!pr.list) {
      src.read(pr.type);
      return;
    }
    const double n = listCount(pr, el);
    for (double j = 0; j < n; ++j) src.read(pr.type);
  };

  for (const PlyElem& el : h.elems) {
    src.where = &el.name;
    if (el.props.empty() || el.count == 0) continue;
    // Plausibility: each element needs at least this many bytes.
    size_t minBytes = 0;
    for (const auto& pr : el.props)
      minBytes += minBytesPerValue ? minBytesPerValue : plySize(pr.list ? pr.countType : pr.type);
    if (el.count > src.remaining() / std::max<size_t>(minBytes, 1) + 1)
      c.fail("truncated PLY (header says " + std::to_string(el.count) + " elements '" + el.name +
             "', the rest of the file has room for at most " +
             std::to_string(src.remaining() / std::max<size_t>(minBytes, 1)) + ")");
    const size_t reserve =
        static_cast<size_t>(std::min<uint64_t>(el.count, src.remaining() / std::max<size_t>(minBytes, 1) + 1));

    if (el.name == "vertex") {
      if (haveVertices) c.fail("PLY has two 'vertex' elements");
      haveVertices = true;
      int ix = -1, iy = -1, iz = -1;
      for (int k = 0; k < static_cast<int>(el.props.size()); ++k) {
        const auto& pr = el.props[k];
        if (pr.list) continue;
        if (pr.name == "x")
          ix = k;
        else if (pr.name == "y")
          iy = k;
        else if (pr.name == "z")
          iz = k;
      }
      if (ix < 0 || iy < 0 || iz < 0) c.fail("PLY 'vertex' element has no x, y and z properties");
      if (el.count > std::numeric_limits<uint32_t>::max()) c.fail("PLY has too many vertices");
      m.V.reserve(reserve);
      for (uint64_t i = 0; i < el.count; ++i) {
        V3 v;
        for (int k = 0; k < static_cast<int>(el.props.size()); ++k) {
          const auto& pr = el.props[k];
          if (pr.list) {
            skip(pr, el.name);
            continue;
          }
          const double x = src.read(pr.type);
          if (k == ix)
            v.x = x;
          else if (k == iy)
            v.y = x;
          else if (k == iz)
            v.z = x;
        }
        m.V.push_back(v);
      }
    } else if (el.name == "face" || el.name == "tristrips") {
      const bool strips = el.name == "tristrips";
      int ii = -1;
      for (int k = 0; k < static_cast<int>(el.props.size()); ++k)
        if (el.props[k].list && (el.props[k].name == "vertex_indices" || el.props[k].name == "vertex_index")) ii = k;
      if (ii < 0) c.fail("PLY '" + el.name + "' element has no vertex_indices list");
      m.F.reserve(m.F.size() + (strips ? reserve : 2 * reserve));
      for (uint64_t i = 0; i < el.count; ++i) {
        for (int k = 0; k < static_cast<int>(el.props.size()); ++k) {
          const auto& pr = el.props[k];
          if (!pr.list || k != ii) {
            skip(pr, el.name);
            continue;
          }
          const double n = listCount(pr, el.name);
          if (!strips) {
            poly.clear();
            for (double j = 0; j < n; ++j) {
              const long long idx = toIndex(src.read(pr.type), el.name);
              if (idx < 0) c.fail("PLY face has a negative vertex index (" + std::to_string(idx) + ")");
              maxIndex = std::max<uint64_t>(maxIndex, static_cast<uint64_t>(idx));
              anyIndex = true;
              poly.push_back(static_cast<uint32_t>(idx));
            }
            if (poly.size() < 3)
              ++shortFaces;
            else
              addFan(m.F, poly);
          } else {
            // A strip: -1 restarts; triangle k of a run is (s[k], s[k+1], s[k+2]), odd ones reversed.
            strip.clear();
            auto flush = [&] {
              for (size_t t = 0; t + 2 < strip.size(); ++t) {
                uint32_t a = static_cast<uint32_t>(strip[t]), bb = static_cast<uint32_t>(strip[t + 1]),
                         cc = static_cast<uint32_t>(strip[t + 2]);
                if (t & 1) std::swap(a, bb);
                if (a == bb || bb == cc || a == cc) continue;  // strip joins
                m.F.push_back({a, bb, cc});
              }
              strip.clear();
            };
            for (double j = 0; j < n; ++j) {
              const long long idx = toIndex(src.read(pr.type), el.name);
              if (idx == -1 || idx == 4294967295LL) {
                flush();
                continue;
              }  // -1, also as uint32
              if (idx < 0) c.fail("PLY tristrip has a negative vertex index (" + std::to_string(idx) + ")");
              maxIndex = std::max<uint64_t>(maxIndex, static_cast<uint64_t>(idx));
              anyIndex = true;
              strip.push_back(idx);
            }
            flush();
          }
        }
      }
    } else {
      for (uint64_t i = 0; i < el.count; ++i)
        for (const auto& pr : el.props) skip(pr, el.name);
    }
  }
  if (anyIndex && maxIndex >= m.V.size())
    c.fail("PLY face refers to vertex " + std::to_string(maxIndex) + " but the file has only " +
           plural(m.V.size(), "vertex", "vertices"));
  if (shortFaces) c.warn("skipped " + plural(shortFaces, "face", "faces") + " with fewer than 3 vertices");
  return m;
}

}  // namespace

Mesh readPly(const Ctx& c, std::string_view data) {
  const PlyHeader h = readPlyHeader(c, data);
  if (h.format == PlyHeader::Ascii) {
    PlyAscii src{c, data.data(), data.data() + h.bodyOffset, data.data() + data.size(), nullptr};
    return readPlyBody(c, h, src, 2);
  }
  const auto* u = reinterpret_cast<const unsigned char*>(data.data());
  const bool swap = (h.format == PlyHeader::BinaryLE) != kHostLittle;
  PlyBinary src{c, u + h.bodyOffset, u + data.size(), swap, nullptr};
  return readPlyBody(c, h, src, 0);
}

}  // namespace gk::io
