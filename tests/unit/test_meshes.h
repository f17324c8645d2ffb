// test_meshes.h: small procedural meshes for unit tests and benchmarks: spheres (closed, open,
// two-part), a cube and an unwelded soup, all outward-oriented, generated in code.
#pragma once
#include "geom.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <numbers>
#include <utility>
#include <vector>

namespace testmesh {

using gk::Mesh;
using gk::V3;

// Appends b to a (indices shifted).
inline Mesh concat(Mesh a, const Mesh& b) {
  const uint32_t off = uint32_t(a.V.size());
  a.V.insert(a.V.end(), b.V.begin(), b.V.end());
  for (auto f : b.F) a.F.push_back({f[0] + off, f[1] + off, f[2] + off});
  return a;
}

// Welded icosphere: 20 * 4^subdiv triangles, vertices exactly on the sphere.
inline Mesh icosphere(double r, int subdiv, V3 c = {0, 0, 0}) {
  const double t = (1 + std::sqrt(5.0)) / 2;
  std::vector<V3> v = {{-1, t, 0},  {1, t, 0},  {-1, -t, 0}, {1, -t, 0}, {0, -1, t},  {0, 1, t},
                       {0, -1, -t}, {0, 1, -t}, {t, 0, -1},  {t, 0, 1},  {-t, 0, -1}, {-t, 0, 1}};
  for (auto& p : v) p = gk::normalized(p);
  std::vector<std::array<uint32_t, 3>> f = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                                            {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                            {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                                            {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  for (int s = 0; s < subdiv; ++s) {
    std::map<std::pair<uint32_t, uint32_t>, uint32_t> mid;
    auto m = [&](uint32_t a, uint32_t b) {
      auto key = std::minmax(a, b);
      auto it = mid.find(key);
      if (it != mid.end()) return it->second;
      v.push_back(gk::normalized(v[a] + v[b]));
      return mid[key] = uint32_t(v.size() - 1);
    };
    std::vector<std::array<uint32_t, 3>> g;
    g.reserve(f.size() * 4);
    for (auto [a, b, cc] : f) {
      uint32_t ab = m(a, b), bc = m(b, cc), ca = m(cc, a);
      g.push_back({a, ab, ca});
      g.push_back({b, bc, ab});
      g.push_back({cc, ca, bc});
      g.push_back({ab, bc, ca});
    }
    f = std::move(g);
  }
  Mesh out;
  for (auto& p : v) out.V.push_back(c + p * r);
  out.F = std::move(f);
  return out;
}

// Welded UV sphere with single-vertex poles on the z axis: 2 * slices * (stacks - 1) triangles.
// Triangles whose centroid is above z = c.z + capZ * r are left out (capZ < 1 gives an open
// sphere with a round hole at the top).
inline Mesh uvSphere(double r, int stacks, int slices, V3 c = {0, 0, 0}, double capZ = 2) {
  Mesh m;
  m.V.push_back(c + V3{0, 0, -r});
  for (int i = 1; i < stacks; ++i) {
    double th = std::numbers::pi * i / stacks - std::numbers::pi / 2;
    for (int j = 0; j < slices; ++j) {
      double ph = 2 * std::numbers::pi * j / slices;
      m.V.push_back(c + V3{r * std::cos(th) * std::cos(ph), r * std::cos(th) * std::sin(ph), r * std::sin(th)});
    }
  }
  m.V.push_back(c + V3{0, 0, r});
  const uint32_t top = uint32_t(m.V.size() - 1);
  auto id = [&](int i, int j) { return uint32_t(1 + (i - 1) * slices + (j % slices)); };
  auto add = [&](uint32_t a, uint32_t b, uint32_t d) {
    V3 g = (m.V[a] + m.V[b] + m.V[d]) / 3;
    if (g.z - c.z <= capZ * r) m.F.push_back({a, b, d});
  };
  for (int j = 0; j < slices; ++j) add(0, id(1, j + 1), id(1, j));
  for (int i = 1; i + 1 < stacks; ++i)
    for (int j = 0; j < slices; ++j) {
      add(id(i, j), id(i, j + 1), id(i + 1, j + 1));
      add(id(i, j), id(i + 1, j + 1), id(i + 1, j));
    }
  for (int j = 0; j < slices; ++j) add(top, id(stacks - 1, j), id(stacks - 1, j + 1));
  return m;
}

// Axis-aligned box [lo, hi], 8 vertices, 12 outward triangles.
inline Mesh cube(V3 lo, V3 hi) {
  Mesh m;
  for (int i = 0; i < 8; ++i) m.V.push_back({(i & 1) ? hi.x : lo.x, (i & 2) ? hi.y : lo.y, (i & 4) ? hi.z : lo.z});
  m.F = {{0, 2, 3}, {0, 3, 1}, {4, 5, 7}, {4, 7, 6}, {0, 1, 5}, {0, 5, 4},
         {2, 6, 7}, {2, 7, 3}, {0, 4, 6}, {0, 6, 2}, {1, 3, 7}, {1, 7, 5}};
  return m;
}

// The same triangles with every corner its own vertex (as in an STL file).
inline Mesh soup(const Mesh& in) {
  Mesh m;
  for (auto f : in.F) {
    uint32_t b = uint32_t(m.V.size());
    for (uint32_t i : f) m.V.push_back(in.V[i]);
    m.F.push_back({b, b + 1, b + 2});
  }
  return m;
}

// Lines along x, y and z through a regular grid of points from lo to hi (fit and lattice tests).
inline gk::Lines grid(V3 lo, V3 hi, double step) {
  gk::Lines l;
  for (double a = lo.x; a <= hi.x + 1e-9; a += step)
    for (double b = lo.y; b <= hi.y + 1e-9; b += step) l.push_back({{a, b, lo.z}, {a, b, hi.z}});
  for (double a = lo.x; a <= hi.x + 1e-9; a += step)
    for (double c = lo.z; c <= hi.z + 1e-9; c += step) l.push_back({{a, lo.y, c}, {a, hi.y, c}});
  for (double b = lo.y; b <= hi.y + 1e-9; b += step)
    for (double c = lo.z; c <= hi.z + 1e-9; c += step) l.push_back({{lo.x, b, c}, {hi.x, b, c}});
  return l;
}

}  // namespace testmesh
