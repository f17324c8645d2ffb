// write_3mf.cpp: 3MF through lib3mf's v1 C interface. The parts are copied into a lib3mf model
// (prepare3mf); the package is then built in memory (lib3mf's callback writer, which seeks while it
// zips: most of the time) and written by writeFileAtomic.
#include "write_3mf.h"

#include <Model/COM/NMR_DLLInterfaces.h>

#include "hash.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <memory>

namespace gk {
namespace {

using namespace NMR;

[[noreturn]] void fail(const std::string& path, const std::string& why) {
  throw GeomError("cannot write '" + path + "': " + why);
}

// A UUID from the content (RFC 9562's version 8, for names made by the writer): lib3mf would draw
// random ones, and a 3MF of the same frame then differed from run to run in those bytes alone.
std::string contentUuid(uint64_t h) {
  const uint64_t hi = hashCombine(h, 1), lo = hashCombine(h, 2);
  char b[40];
  std::snprintf(b, sizeof b, "%08x-%04x-%04x-%04x-%012llx", unsigned(hi >> 32), unsigned(hi >> 16) & 0xFFFFu,
                (unsigned(hi) & 0x0FFFu) | 0x8000u, (unsigned(lo >> 48) & 0x3FFFu) | 0x8000u,
                static_cast<unsigned long long>(lo & 0xFFFFFFFFFFFFull));
  return b;
}

// The hash of a part: its name, vertices (as written, float) and triangles.
uint64_t partHash(const std::string& name, const std::vector<MODELMESHVERTEX>& v,
                  const std::vector<MODELMESHTRIANGLE>& t) {
  uint64_t h = hashMix(name.size() + 1);
  for (unsigned char c : name) h = hashCombine(h, c);
  for (const auto& x : v) {
    uint32_t w[3];
    std::memcpy(w, x.m_fPosition, sizeof w);
    h = hashCombine(h, uint64_t(w[0]) | uint64_t(w[1]) << 32);
    h = hashCombine(h, w[2]);
  }
  for (const auto& x : t) {
    h = hashCombine(h, uint64_t(x.m_nIndices[0]) | uint64_t(x.m_nIndices[1]) << 32);
    h = hashCombine(h, x.m_nIndices[2]);
  }
  return h;
}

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

uint8_t srgbByte(float lin) {
  double x = std::isfinite(lin) ? std::clamp(double(lin), 0.0, 1.0) : 1.0;
  x = x <= 0.0031308 ? 12.92 * x : 1.055 * std::pow(x, 1 / 2.4) - 0.055;
  return uint8_t(std::lround(255 * x));
}

struct Sink {
  std::string bytes;
  size_t pos = 0;
};
uint32_t sinkWrite(uint8_t* data, uint32_t n, void* user) {
  auto* s = static_cast<Sink*>(user);
  if (s->pos + n > s->bytes.size()) s->bytes.resize(s->pos + n);
  std::memcpy(s->bytes.data() + s->pos, data, n);
  s->pos += n;
  return 0;
}
uint32_t sinkSeek(uint64_t to, void* user) {
  auto* s = static_cast<Sink*>(user);
  if (to > s->bytes.size()) s->bytes.resize(to);
  s->pos = size_t(to);
  return 0;
}

}  // namespace

std::function<void()> prepare3mf(const std::vector<ScenePart>& parts, const std::string& path, OutputPlace* place) {
  for (const ScenePart& part : parts) {
    if (!part.mesh) fail(path, "part '" + part.name + "' has no mesh");
    const Mesh& m = *part.mesh;
    if (m.V.size() > std::numeric_limits<DWORD>::max() || m.F.size() > std::numeric_limits<DWORD>::max())
      fail(path, "part '" + part.name + "' is too large for 3MF");
    for (const auto& f : m.F)
      for (uint32_t i : f)
        if (i >= m.V.size()) fail(path, "the mesh has a triangle that refers to a missing vertex");
    for (const auto& p : m.V)
      if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.z))
        fail(path, "the mesh has a non-finite coordinate");
  }
  auto held = std::make_shared<Handle>();
  Handle& model = *held;
  if (lib3mf_createmodel(&model.p) != LIB3MF_OK) fail(path, "lib3mf could not create a model");
  if (lib3mf_model_setunit(model.p, MODELUNIT_MILLIMETER) != LIB3MF_OK) fail(path, lastError(model.p, "set the unit"));
  Handle materials;
  if (lib3mf_model_addbasematerialgroup(model.p, &materials.p) != LIB3MF_OK)
    fail(path, lastError(model.p, "add materials"));
  DWORD groupId = 0;
  lib3mf_basematerial_getresourceid(materials.p, &groupId);
  std::vector<MODELMESHVERTEX> verts;
  std::vector<MODELMESHTRIANGLE> tris;
  uint64_t build = 0, index = 0;
  for (const ScenePart& part : parts) {
    const Mesh& m = *part.mesh;
    if (m.F.empty()) continue;
    DWORD matIndex = 0;
    if (lib3mf_basematerial_addmaterialutf8(materials.p, part.name.c_str(), srgbByte(part.color[0]),
                                            srgbByte(part.color[1]), srgbByte(part.color[2]), &matIndex) != LIB3MF_OK)
      fail(path, lastError(materials.p, "add a material"));
    Handle mesh;
    if (lib3mf_model_addmeshobject(model.p, &mesh.p) != LIB3MF_OK) fail(path, lastError(model.p, "add an object"));
    lib3mf_object_setnameutf8(mesh.p, part.name.c_str());
    verts.resize(m.V.size());
    for (size_t i = 0; i < m.V.size(); ++i) verts[i] = {{float(m.V[i].x), float(m.V[i].y), float(m.V[i].z)}};
    tris.resize(m.F.size());
    for (size_t i = 0; i < m.F.size(); ++i) tris[i] = {{m.F[i][0], m.F[i][1], m.F[i][2]}};
    if (lib3mf_meshobject_setgeometry(mesh.p, verts.data(), DWORD(verts.size()), tris.data(), DWORD(tris.size())) !=
        LIB3MF_OK)
      fail(path, lastError(mesh.p, "store the mesh of '" + part.name + "'"));
    Handle props;
    if (lib3mf_object_createdefaultpropertyhandler(mesh.p, &props.p) != LIB3MF_OK ||
        lib3mf_defaultpropertyhandler_setbasematerial(props.p, groupId, matIndex) != LIB3MF_OK)
      fail(path, lastError(mesh.p, "colour '" + part.name + "'"));
    Handle item;
    if (lib3mf_model_addbuilditem(model.p, mesh.p, nullptr, &item.p) != LIB3MF_OK)
      fail(path, lastError(model.p, "add a build item"));
    const uint64_t h = hashCombine(partHash(part.name, verts, tris), ++index);
    build = hashCombine(build, h);
    if (lib3mf_object_setuuidutf8(mesh.p, contentUuid(h).c_str()) != LIB3MF_OK ||
        lib3mf_builditem_setuuidutf8(item.p, contentUuid(hashCombine(h, 3)).c_str()) != LIB3MF_OK)
      fail(path, lastError(model.p, "name '" + part.name + "'"));
  }
  if (lib3mf_model_setbuilduuidutf8(model.p, contentUuid(build).c_str()) != LIB3MF_OK)
    fail(path, lastError(model.p, "name the build"));
  auto where = std::make_shared<OutputPlace>(place ? std::move(*place) : outputPlaceOf(path));
  return [held, where, path] {
    Handle writer;
    if (lib3mf_model_querywriter(held->p, "3mf", &writer.p) != LIB3MF_OK)
      fail(path, lastError(held->p, "make a writer"));
    Sink sink;
    if (lib3mf_writer_writetocallback(writer.p, reinterpret_cast<void*>(&sinkWrite), reinterpret_cast<void*>(&sinkSeek),
                                      &sink) != LIB3MF_OK)
      fail(path, lastError(writer.p, "write the package"));
    writeFileAtomic(path, sink.bytes, where.get());
  };
}

void save3mf(const std::vector<ScenePart>& parts, const std::string& path, OutputPlace* place) {
  prepare3mf(parts, path, place)();
}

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
          o.rgb[0] = r, o.rgb[1] = g, o.rgb[2] = b;
      }
    }
    out.push_back(std::move(o));
  }
  return out;
}

}  // namespace gk
