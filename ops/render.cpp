// render.cpp: what a user sees of a run: render (a picture; the kernel is ops/kernel/render.cpp)
// and progress (the line on a terminal, ops/system/progress.cpp).
#include "geomvalues.h"
#include "progress.h"
#include "render.h"
#include "sandbox.h"

namespace gml {
namespace {

// Colours for parts given without one, in turn: ivory, orange, blue, green.
constexpr std::array<float, 3> kPalette[] = {
    {0.9f, 0.9f, 0.85f}, {0.85f, 0.55f, 0.2f}, {0.2f, 0.5f, 0.85f}, {0.3f, 0.7f, 0.35f}};

gk::V3 camVec(const Value& cam, const char* key, gk::V3 dflt) {
  const Value* v = cam.dict()->findName(intern(key));
  if (!v) return dflt;
  if (v->type != T::Vec3)
    raise(Err::typecheck, std::string("the camera's /") + key + " must be a 3D vector, got " + typeWord(*v));
  return toV3(*v);
}

gk::Camera cameraOf(const Value& v) {
  gk::Camera c;
  if (v.type == T::Null) return c;
  c.eye = camVec(v, "eye", c.eye);
  c.target = camVec(v, "target", c.target);
  c.dir = camVec(v, "dir", c.dir);
  c.up = camVec(v, "up", c.up);
  if (const Value* f = v.dict()->findName(intern("fov"))) {
    if (!f->isNum())
      raise(Err::typecheck, std::string("the camera's /fov must be a number of degrees, got ") + typeWord(*f));
    c.fovDeg = f->num();
  }
  return c;
}

// width, or [width height]; a width alone gives a 4:3 picture.
void sizeOf(const Value& v, int& w, int& h) {
  auto side = [](const Value& x) {
    if (x.type != T::Int)
      raise(Err::typecheck, std::string("a picture size is an integer width or [width height], got ") + typeWord(x));
    if (x.i < 16 || x.i > 4096)
      raise(Err::rangecheck, "a picture side must be 16 to 4096 pixels, not " + std::to_string(x.i));
    return int(x.i);
  };
  if (v.type == T::Int) {
    w = side(v);
    h = std::max(16, int(std::lround(w * 0.75)));
    return;
  }
  if (v.len != 2) raise(Err::rangecheck, "a picture size is [width height]");
  w = side(v.elems()[0]);
  h = side(v.elems()[1]);
}

// A mesh, or [[name mesh colour] ...] as savescene takes, as the parts to draw.
std::vector<gk::RenderPart> partsOf(const Value& sc) {
  std::vector<gk::RenderPart> parts;
  if (sc.type == T::Mesh) {
    parts.push_back({&meshOf(sc)->mesh, kPalette[0]});
    return parts;
  }
  if (sc.type != T::Array) raise(Err::typecheck, "the parts to draw are a mesh or [[name mesh (r,g,b)] ...]");
  for (uint32_t k = 0; k < sc.len; k++) {
    const Value& p = sc.elems()[k];
    const Value* e = p.type == T::Array ? p.elems() : nullptr;
    if (!e || p.len < 2 || e[1].type != T::Mesh)
      raise(Err::typecheck, "each part is [name mesh] or [name mesh (r,g,b)]");
    gk::RenderPart part{&meshOf(e[1])->mesh, kPalette[k % 4]};
    if (p.len > 2 && e[2].type == T::Vec3)
      for (int c = 0; c < 3; ++c) part.color[size_t(c)] = float(std::clamp(e[2].v[c], 0.0, 1.0));
    parts.push_back(part);
  }
  return parts;
}

// scene camera size path render: draws a mesh, or [[name mesh colour] ...] as savescene takes,
// to a PNG. The camera's optional /inset [parts camera [w h]] draws a second picture (a close-up,
// e.g. of a label too small to read in the whole view) into the bottom right corner, framed.
void op_render(Interp& I) {
  if (I.beforeWrite) I.beforeWrite();
  std::vector<gk::RenderPart> parts = partsOf(I.top(3));
  double tris = 0;
  for (const auto& p : parts) tris += double(p.mesh->F.size());
  const gk::Camera cam = cameraOf(I.top(2));
  int w = 0, h = 0;
  sizeOf(I.top(1), w, h);
  std::vector<gk::RenderPart> iparts;
  gk::Camera icam;
  int iw = 0, ih = 0;
  if (I.top(2).type == T::Dict)
    if (const Value* in = I.top(2).dict()->findName(intern("inset"))) {
      if (in->type != T::Array || in->len != 3 || in->elems()[1].type != T::Dict)
        raise(Err::typecheck, "the camera's /inset must be [parts camera [w h]]");
      iparts = partsOf(in->elems()[0]);
      icam = cameraOf(in->elems()[1]);
      sizeOf(in->elems()[2], iw, ih);
      if (iw + 12 > w || ih + 12 > h) raise(Err::rangecheck, "the inset must be smaller than the picture");
      for (const auto& p : iparts) tris += double(p.mesh->F.size());
    }
  std::string path(I.top().sv());
  if (path.size() < 4 ||
      !(path.compare(path.size() - 4, 4, ".png") == 0 || path.compare(path.size() - 4, 4, ".PNG") == 0))
    raise(Err::ioerror, "cannot write '" + path + "': a picture is written as .png");
  gk::OutputPlace place = sandbox().openWrite(path);
  // Paid before: the BVH an item a triangle, as a scene's; a pixel (two rays and the shading).
  gk::tick(Cost::Item, gk::units(tris));
  gk::tick(uint64_t(w) * uint64_t(h) + uint64_t(iw) * uint64_t(ih));
  gk::Image img = kernel(Err::rangecheck, [&] { return gk::render(parts, cam, w, h); });
  if (!iparts.empty()) {
    const gk::Image in = kernel(Err::rangecheck, [&] { return gk::render(iparts, icam, iw, ih); });
    // bottom right, 8 px in, with a 2 px dark frame round it
    const int x0 = w - iw - 8, y0 = h - ih - 8;
    for (int y = -2; y < ih + 2; y++)
      for (int x = -2; x < iw + 2; x++) {
        uint8_t* px = &img.rgb[size_t(3) * (size_t(y0 + y) * size_t(w) + size_t(x0 + x))];
        const bool edge = x < 0 || y < 0 || x >= iw || y >= ih;
        for (int c = 0; c < 3; c++)
          px[c] = edge ? 40 : in.rgb[size_t(3) * (size_t(y) * size_t(iw) + size_t(x)) + size_t(c)];
      }
  }
  kernel(Err::ioerror, [&] { gk::savePng(img, path, &place); });
  I.pop(4);
}

// step done progress: the progress line, when stderr is a terminal and not --quiet.
void op_progress(Interp& I) {
  const double done = I.top().num();
  if (!(done >= 0) || !std::isfinite(done))
    raise(Err::rangecheck, "progress: the share done must be a number from 0 to 1");
  if (gk::progressShown()) {
    I.out.flush();
    gk::progress(I.top(1).type == T::String ? I.top(1).sv() : std::string_view(nameStr(I.top(1).name)), done);
  }
  I.pop(2);
}

}  // namespace

// The table as rows, one an operator (clang-format would give each field a line).
// clang-format off
GML_TABLE(renderOps, "preview and progress",
  {"render", "mesh|[[name mesh color]...] camera|null size path →",
   "Draws a PNG by ray casting: camera << /eye /target /dir /up /fov >> (any left out, or null: a 3/4 view fitted to the box; /inset [parts camera [w h]] adds a close-up in the corner), size width or [w h].",
   op_render, 4, 0, {tm::MESH | tm::ARR, tm::DICT | bit(T::Null), tm::INT | tm::ARR, tm::STR}, Cost::Walk},
  {"progress", "step done →",
   "Shows 'gmlrun: step  45% done, about 3 s left' on stderr when it is a terminal (not with --quiet); done >= 1 clears it.",
   op_progress, 2, 0, {tm::STRNAME, tm::NUM}, Cost::Call},
);
// clang-format on

}  // namespace gml
