// write_3mf.cpp: 3MF files. The writer makes the package itself: the model's XML (3MF core spec,
// with base materials for the colours) deflated into a ZIP as it is formatted (zip_write.h), with
// the OPC content types and relationship; the parts are copied first (prepare3mf), so the rest may
// run on another thread. The reader, for tests and checks, is lib3mf's (v1 C interface).
#include "write_3mf.h"

#include <Model/COM/NMR_DLLInterfaces.h>

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <memory>

#include "escape.h"
#include "zip_write.h"

namespace gk {
namespace {

using namespace NMR;

[[noreturn]] void fail(const std::string& path, const std::string& why) {
  throw GeomError("cannot write '" + path + "': " + why);
}

uint8_t srgbByte(float lin) {
  double x = std::isfinite(lin) ? std::clamp(double(lin), 0.0, 1.0) : 1.0;
  x = x <= 0.0031308 ? 12.92 * x : 1.055 * std::pow(x, 1 / 2.4) - 0.055;
  return uint8_t(std::lround(255 * x));
}

// A part as the package stores it: float coordinates, its colour as sRGB bytes.
struct Part3mf {
  std::string name;
  std::vector<float> xyz;
  std::vector<uint32_t> tri;
  uint8_t rgb[3];
};

// The model's XML, deflated into the zip a piece (about 1 MB) at a time.
void writeModel(const std::vector<Part3mf>& parts, ZipWriter& zip) {
  std::string x;
  x.reserve(1 << 20);
  auto flush = [&](bool always) {
    if (always || x.size() >= (1 << 20) - 256) {
      zip.write(x);
      x.clear();
    }
  };
  auto num = [&](auto v) {
    char b[32];
    const auto r = std::to_chars(b, b + sizeof b, v);
    x.append(b, r.ptr);
  };
  // one element a vertex or triangle: <tag k0="v" k1="v" k2="v"/>
  static const char* const kVertex[3] = {" x=\"", " y=\"", " z=\""};
  static const char* const kTriangle[3] = {" v1=\"", " v2=\"", " v3=\""};
  auto rows = [&](const auto& v, const char* tag, const char* const* keys) {
    for (size_t i = 0; i < v.size(); i += 3) {
      x += tag;
      for (int c = 0; c < 3; ++c) {
        x += keys[c];
        num(v[i + c]);
        x += '"';
      }
      x += "/>\n";
      flush(false);
    }
  };
  x += "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<model unit=\"millimeter\" xml:lang=\"en-US\" "
       "xmlns=\"http://schemas.microsoft.com/3dmanufacturing/core/2015/02\">\n<resources>\n<basematerials id=\"1\">\n";
  for (const Part3mf& p : parts) {
    char c[8];
    std::snprintf(c, sizeof c, "%02X%02X%02X", p.rgb[0], p.rgb[1], p.rgb[2]);
    x += "<base name=\"" + markupEscaped(p.name) + "\" displaycolor=\"#" + c + "\"/>\n";
  }
  x += "</basematerials>\n";
  for (size_t k = 0; k < parts.size(); ++k) {
    const Part3mf& p = parts[k];
    x += "<object id=\"" + std::to_string(k + 2) + "\" name=\"" + markupEscaped(p.name) +
         "\" type=\"model\" pid=\"1\" pindex=\"" + std::to_string(k) + "\">\n<mesh>\n<vertices>\n";
    rows(p.xyz, "<vertex", kVertex);
    x += "</vertices>\n<triangles>\n";
    rows(p.tri, "<triangle", kTriangle);
    x += "</triangles>\n</mesh>\n</object>\n";
  }
  x += "</resources>\n<build>\n";
  for (size_t k = 0; k < parts.size(); ++k) x += "<item objectid=\"" + std::to_string(k + 2) + "\"/>\n";
  x += "</build>\n</model>\n";
  flush(true);
}

}  // namespace

std::function<void()> prepare3mf(const std::vector<ScenePart>& parts, const std::string& path, OutputPlace* place) {
  auto held = std::make_shared<std::vector<Part3mf>>();
  for (const ScenePart& part : parts) {
    if (!part.mesh) fail(path, "part '" + part.name + "' has no mesh");
    const Mesh& m = *part.mesh;
    if (m.V.size() > std::numeric_limits<uint32_t>::max() / 3 || m.F.size() > std::numeric_limits<uint32_t>::max())
      fail(path, "part '" + part.name + "' is too large for 3MF");
    for (const auto& f : m.F)
      for (uint32_t i : f)
        if (i >= m.V.size()) fail(path, "the mesh has a triangle that refers to a missing vertex");
    for (const auto& p : m.V)
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
        fail(path, "the mesh has a non-finite coordinate");
    if (m.F.empty()) continue;  // 3MF has no empty objects
    Part3mf& q = held->emplace_back();
    q.name = part.name;
    q.xyz.reserve(3 * m.V.size());
    for (const auto& p : m.V) q.xyz.insert(q.xyz.end(), {float(p.x), float(p.y), float(p.z)});
    q.tri.reserve(3 * m.F.size());
    for (const auto& f : m.F) q.tri.insert(q.tri.end(), f.begin(), f.end());
    for (int c = 0; c < 3; ++c) q.rgb[c] = srgbByte(part.color[c]);
  }
  auto where = std::make_shared<OutputPlace>(place ? std::move(*place) : outputPlaceOf(path));
  return [held, where, path] {
    ZipWriter zip("cannot write '" + path + "'", 1);  // level 1: lib3mf's, and the fastest
    zip.begin("[Content_Types].xml");
    zip.write(
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
        "<Types xmlns=\"http://schemas.openxmlformats.org/package/2006/content-types\">\n"
        "<Default Extension=\"rels\" ContentType=\"application/vnd.openxmlformats-package.relationships+xml\"/>\n"
        "<Default Extension=\"model\" ContentType=\"application/vnd.ms-package.3dmanufacturing-3dmodel+xml\"/>\n"
        "</Types>\n");
    zip.begin("_rels/.rels");
    zip.write(
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
        "<Relationships xmlns=\"http://schemas.openxmlformats.org/package/2006/relationships\">\n"
        "<Relationship Type=\"http://schemas.microsoft.com/3dmanufacturing/2013/01/3dmodel\" "
        "Target=\"/3D/3dmodel.model\" Id=\"rel0\"/>\n</Relationships>\n");
    zip.begin("3D/3dmodel.model");
    writeModel(*held, zip);
    writeFileAtomic(path, zip.finish(), where.get());
  };
}

void save3mf(const std::vector<ScenePart>& parts, const std::string& path, OutputPlace* place) {
  prepare3mf(parts, path, place)();
}

namespace {

// Releases a lib3mf handle at scope exit.
struct Handle {
  PLib3MFBase* p = nullptr;
  ~Handle() {
    if (p) lib3mf_release(p);
  }
};

std::string lastError(PLib3MFBase* obj, const std::string& what) {
  DWORD code = 0;
  LPCSTR msg = nullptr;
  std::string s = std::string("lib3mf could not ") + what;
  if (obj && lib3mf_getlasterror(obj, &code, &msg) == LIB3MF_OK && msg && *msg) s += std::string(": ") + msg;
  return s;
}

}  // namespace

std::vector<Object3mf> read3mf(const std::string& path) {
  auto bad = [&](const std::string& why) -> GeomError { return GeomError("cannot read '" + path + "': " + why); };
  Handle model;
  if (lib3mf_createmodel(&model.p) != LIB3MF_OK) throw bad("lib3mf could not create a model");
  Handle reader;
  if (lib3mf_model_queryreader(model.p, "3mf", &reader.p) != LIB3MF_OK) throw bad(lastError(model.p, "make a reader"));
  if (lib3mf_reader_readfromfileutf8(reader.p, path.c_str()) != LIB3MF_OK)
    throw bad(lastError(reader.p, "read the file"));
  Handle it;
  if (lib3mf_model_getmeshobjects(model.p, &it.p) != LIB3MF_OK) throw bad(lastError(model.p, "list the objects"));
  std::vector<Object3mf> out;
  BOOL more = false;
  while (lib3mf_resourceiterator_movenext(it.p, &more) == LIB3MF_OK && more) {
    Handle res;
    if (lib3mf_resourceiterator_getcurrent(it.p, &res.p) != LIB3MF_OK) throw bad(lastError(it.p, "get an object"));
    Object3mf o;
    ULONG need = 0;
    lib3mf_object_getnameutf8(res.p, nullptr, 0, &need);
    std::string name(need + 1, '\0');
    lib3mf_object_getnameutf8(res.p, name.data(), ULONG(name.size()), &need);
    o.name = name.c_str();
    DWORD nv = 0, nt = 0;
    lib3mf_meshobject_getvertexcount(res.p, &nv);
    lib3mf_meshobject_gettrianglecount(res.p, &nt);
    std::vector<MODELMESHVERTEX> v(nv);
    std::vector<MODELMESHTRIANGLE> t(nt);
    if ((nv && lib3mf_meshobject_getvertices(res.p, v.data(), nv, nullptr) != LIB3MF_OK) ||
        (nt && lib3mf_meshobject_gettriangleindices(res.p, t.data(), nt, nullptr) != LIB3MF_OK))
      throw bad(lastError(res.p, "read a mesh"));
    for (const auto& p : v) o.mesh.V.push_back({p.m_fPosition[0], p.m_fPosition[1], p.m_fPosition[2]});
    for (const auto& f : t) o.mesh.F.push_back({f.m_nIndices[0], f.m_nIndices[1], f.m_nIndices[2]});
    Handle props;
    DWORD group = 0, index = 0;
    if (lib3mf_object_createdefaultpropertyhandler(res.p, &props.p) == LIB3MF_OK &&
        lib3mf_defaultpropertyhandler_getbasematerial(props.p, &group, &index) == LIB3MF_OK && group) {
      Handle mat;
      if (lib3mf_model_getbasematerialbyid(model.p, group, &mat.p) == LIB3MF_OK) {
        BYTE r = 0, g = 0, b = 0, a = 0;
        if (lib3mf_basematerial_getdisplaycolor(mat.p, index, &r, &g, &b, &a) == LIB3MF_OK)
          o.rgb[0] = r, o.rgb[1] = g, o.rgb[2] = b, o.alpha = a;
      }
    }
    out.push_back(std::move(o));
  }
  return out;
}

}  // namespace gk
