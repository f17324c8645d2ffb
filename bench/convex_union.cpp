// convex_union.cpp (bench_convex_union): the exact union kernel (convex_union.h) per call on the
// node configurations a frame's joints are made of, beside solidify's hull joint of the same node
// (hullClusters, the default path) in the same run, with the ratio of the two medians.
//
// Joints: the union of a node's strut stubs (8-sided frustums of radius 0.75 from the node, cut at
// 2 radii as a ring plane would cut them): an octet node (12 struts at 60 and 90 degrees), the
// same with one and with two short stubs (0.4 radii, shorter than the joint), a 26-strut star
// (cube neighbours), a pair at 10 degrees (cut at 8 radii). The hull baseline solidifies the
// node's whole struts (to neighbours 10 mm away, as in bench_solidify): hull, sleeves and caps.
//
// Carved-frame joints, built as solidify's exact joints build them (each strut from the node to
// its ring, 2 radii out, the ring's face an open plane; convexUnionAt about the node without a
// cache: a miss, the cost in a carved frame): an octet node, the same with 1 to 4 dangling stubs
// (struts cut short at random lengths, whole and closed), an octet node on the box boundary (the
// struts leaving the box gone), one on an edge of the box, one near a split plane (every piece
// clipped by a flat plane 0.3 mm from the node) and a 26-strut star (rings at 4 radii, where
// neighbours 35 degrees apart no longer meet).
//
// Each configuration's mesh is printed as counts, volume and a hash of its vertices' bits and
// triangles, and --graphs N adds the union of each of the property sweep's first N random graphs
// (tests/unit/strut_graphs.h) with one hash over all: two builds made the same meshes when these
// lines agree (diff their output less the time columns).
// usage: bench_convex_union [--runs N] [--graphs N] [--no-hull] [--config K] [--lattice C]
//   --runs N    samples per configuration; the median is printed (default 7)
//   --graphs N  random graphs for the hash and the sweep time (default 300; 0: none)
//   --no-hull   skip the hull baseline (for profiling the union alone)
//   --config K  only the K-th configuration (from 0)
//   --lattice C an octet lattice of C cells, every junction with and without the cache (default
//               4; 0: none)
//   --calls N   only N unions of each configuration (convexUnionAt without a cache, or
//               convexUnion for the first five), nothing timed: for callgrind's counts
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>
#include <vector>

#include "convex_union.h"
#include "lattice_graph.h"
#include "mesh_check.h"
#include "solidify.h"
#include "timing.h"
#include "../tests/unit/octet_lines.h"
#include "../tests/unit/strut_graphs.h"

using namespace gk;

namespace {

constexpr double kRadius = 0.75;
constexpr int kSides = 8;

struct Config {
  std::string name;
  std::vector<V3> dirs;      // unit directions from the node
  std::vector<double> stub;  // each stub's length (the joint's part of the strut)
};

std::vector<V3> octetDirs() {
  std::vector<V3> d;
  for (int i = 0; i < 3; i++)
    for (int s = -1; s <= 1; s += 2)
      for (int t = -1; t <= 1; t += 2) {
        V3 v{0, 0, 0};
        v[i] = s;
        v[(i + 1) % 3] = t;
        d.push_back(normalized(v));
      }
  return d;
}

std::vector<Config> configs() {
  std::vector<Config> c;
  const std::vector<V3> oct = octetDirs();
  const double ring = 2 * kRadius, shortStub = 0.4 * kRadius;
  c.push_back({"octet node (12)", oct, std::vector<double>(12, ring)});
  Config one = c[0];
  one.name = "octet, 1 short stub";
  one.stub[3] = shortStub;
  c.push_back(one);
  Config two = one;
  two.name = "octet, 2 short stubs";
  two.stub[8] = shortStub;
  c.push_back(two);
  Config star{"26-strut star", {}, {}};
  for (int x = -1; x <= 1; x++)
    for (int y = -1; y <= 1; y++)
      for (int z = -1; z <= 1; z++)
        if (x || y || z)
          star.dirs.push_back(normalized(V3{double(x), double(y), double(z)})), star.stub.push_back(ring);
  c.push_back(star);
  const double h = 5 * 3.14159265358979323846 / 180;
  c.push_back({"pair at 10 degrees",
               {{std::cos(h), std::sin(h), 0}, {std::cos(h), -std::sin(h), 0}},
               {8 * kRadius, 8 * kRadius}});
  return c;
}

// A carved frame's joint, as solidify's exact joints make it: each strut from the node out to
// len (its ring where open: that face left open), each piece clipped by flat (a plane through
// node + flatAt, facing flatN) where given.
struct CarvedStrut {
  V3 dir;
  double len;
  bool open;
};

struct Carved {
  std::string name;
  std::vector<CarvedStrut> s;
  bool flat = false;
  V3 flatN{0, 0, 0}, flatAt{0, 0, 0};
};

std::vector<Carved> carvedConfigs() {
  std::vector<Carved> c;
  const std::vector<V3> oct = octetDirs();
  const double ring = 2 * kRadius;
  Carved node{"octet node, open rings", {}};
  for (const V3& d : oct) node.s.push_back({d, ring, true});
  c.push_back(node);
  // Dangling stubs: struts cut short at random lengths (0.1 to 1.9 radii), whole (closed).
  uint64_t x = 0x9e3779b97f4a7c15ull;
  auto next = [&] {
    x ^= x << 13, x ^= x >> 7, x ^= x << 17;
    return double(x >> 11) * 0x1p-53;
  };
  for (int k = 1; k <= 4; k++) {
    Carved d = node;
    d.name = "octet, " + std::to_string(k) + " dangling stub" + (k > 1 ? "s" : "");
    for (int j = 0; j < k; j++) {
      size_t i;
      do i = size_t(next() * 12);
      while (!d.s[i].open);
      d.s[i] = {d.s[i].dir, (0.1 + 1.8 * next()) * kRadius, false};
    }
    c.push_back(d);
  }
  Carved face{"box face node (8)", {}};
  Carved edge{"box edge node (5)", {}};
  for (const V3& d : oct) {
    if (d.z <= 0) face.s.push_back({d, ring, true});
    if (d.z <= 0 && d.x <= 0) edge.s.push_back({d, ring, true});
  }
  c.push_back(face);
  c.push_back(edge);
  Carved split = node;
  split.name = "octet, split plane";
  split.flat = true;
  split.flatN = {0, 0, -1};
  split.flatAt = {0, 0, -0.3};
  c.push_back(split);
  Carved star{"26-strut star, open", {}};
  for (int i = -1; i <= 1; i++)
    for (int j = -1; j <= 1; j++)
      for (int k = -1; k <= 1; k++)
        if (i || j || k) star.s.push_back({normalized(V3{double(i), double(j), double(k)}), 2 * ring, true});
  c.push_back(star);
  return c;
}

std::vector<UnionPolytope> carvedPieces(const Carved& c, V3 node) {
  std::vector<UnionPolytope> p;
  for (const CarvedStrut& s : c.s) {
    UnionPolytope u = frustumPolytope(node, node + s.dir * s.len, kRadius, kRadius, kSides);
    if (s.open) u.planes[1].open = true;
    if (c.flat) u.planes.push_back({c.flatN, node + c.flatAt, 0, {}, false});
    p.push_back(std::move(u));
  }
  return p;
}

const V3 kNode{40.25, -42.5, 43.75};  // off the origin, as a frame's nodes are

const V3 kNode2 = kNode + V3{10, -10, 0};  // another node of a 10 mm lattice (one output grid)

std::vector<UnionPolytope> pieces(const Config& c, V3 node = kNode) {
  std::vector<UnionPolytope> p;
  for (size_t k = 0; k < c.dirs.size(); k++)
    p.push_back(frustumPolytope(node, node + c.dirs[k] * c.stub[k], kRadius, kRadius, kSides));
  return p;
}

bool sameMesh(const Mesh& a, const Mesh& b) {
  return a.V.size() == b.V.size() && a.F == b.F && std::memcmp(a.V.data(), b.V.data(), a.V.size() * sizeof(V3)) == 0;
}

uint64_t fnv(uint64_t h, const void* data, size_t n) {
  const auto* b = static_cast<const unsigned char*>(data);
  for (size_t i = 0; i < n; i++) h = (h ^ b[i]) * 0x100000001b3ull;
  return h;
}

uint64_t meshHash(const Mesh& m, uint64_t h = 0xcbf29ce484222325ull) {
  for (const V3& v : m.V) h = fnv(h, &v, sizeof v);
  for (const auto& f : m.F) h = fnv(h, f.data(), sizeof f);
  return h;
}

uint64_t loopsHash(const std::vector<std::vector<uint32_t>>& loops, uint64_t h) {
  for (const auto& l : loops) h = fnv(fnv(h, l.data(), l.size() * sizeof(uint32_t)), "|", 1);
  return h;
}

// Median thread CPU seconds per call of f (the host is shared: wall time counts the waits for a
// core) over `runs` samples of enough calls for ~20 ms each; *wall, when given, its median wall
// seconds per call.
double perCall(int runs, const std::function<void()>& f, double* wall = nullptr) {
  int reps = 1;
  while (true) {
    const double t = benchutil::seconds([&] {
      for (int i = 0; i < reps; i++) f();
    });
    if (t > 0.02 || reps >= (1 << 20)) break;
    reps *= 2;
  }
  double cpu = 0;
  const double w = benchutil::median(
      runs,
      [&] {
        for (int i = 0; i < reps; i++) f();
      },
      &cpu);
  if (wall) *wall = w / reps;
  return cpu / reps;
}

// The carved-frame joints (see the top): each one's mesh and loops (counts and a hash), and the
// median time of a miss (convexUnionAt without a cache), thread CPU and wall.
void carved(int runs, int only, size_t first) {
  std::printf("%-26s %6s %6s %5s %18s %10s %10s %s\n", "carved joint (a miss)", "verts", "tris", "loops", "hash",
              "cpu us", "wall us", "closed but for the loops");
  const std::vector<Carved> all = carvedConfigs();
  for (size_t ci = 0; ci < all.size(); ci++) {
    if (only >= 0 && size_t(only) != first + ci) continue;
    const std::vector<UnionPolytope> p = carvedPieces(all[ci], kNode);
    Mesh m;
    ConvexUnionStats st;
    std::vector<std::vector<uint32_t>> loops;
    const bool ok = convexUnionAt(kNode, p, m, &st, nullptr, &loops);
    double wall = 0;
    const double cpu = perCall(
        runs,
        [&] {
          Mesh t;
          std::vector<std::vector<uint32_t>> l;
          convexUnionAt(kNode, p, t, nullptr, nullptr, &l);
        },
        &wall);
    std::printf("%-26s %6zu %6zu %5zu %016llx %10.1f %10.1f %s\n", all[ci].name.c_str(), m.V.size(), m.F.size(),
                loops.size(), (unsigned long long)loopsHash(loops, meshHash(m)), cpu * 1e6, wall * 1e6,
                ok ? "yes" : "NO");
    std::printf("%-26s pieces %zu  planes %zu  polygons %zu  t-junctions %zu  welded %zu  tries %zu\n", "", st.pieces,
                st.planes, st.polygons, st.tJunctions, st.welded, st.tries);
  }
}

// Only `calls` unions of each configuration, untimed (for callgrind).
void callsOnly(int calls, int only) {
  const std::vector<Config> all = configs();
  const std::vector<Carved> cv = carvedConfigs();
  for (size_t ci = 0; ci < all.size() + cv.size(); ci++) {
    if (only >= 0 && size_t(only) != ci) continue;
    const std::vector<UnionPolytope> p = ci < all.size() ? pieces(all[ci]) : carvedPieces(cv[ci - all.size()], kNode);
    size_t tris = 0;
    for (int k = 0; k < calls; k++) {
      Mesh t;
      std::vector<std::vector<uint32_t>> l;
      if (ci < all.size())
        convexUnion(p, t);
      else
        convexUnionAt(kNode, p, t, nullptr, nullptr, &l);
      tris += t.F.size();
    }
    std::printf("configuration %zu: %d calls, %zu triangles\n", ci, calls, tris);
  }
}

// Every junction of an octet lattice of `cells` 10 mm cells at (70, 70, 70) (coordinates in one
// power-of-two range: one output grid) as the union of its stubs (radius 0.75, to 2 radii, the far
// cap open as a ring's), about its node: without a cache and with one (boundary nodes differ,
// interior ones repeat); the meshes must be the same.
void lattice(int cells) {
  Lines ls = testmesh::octetLines(cells, 10);
  for (Seg& e : ls) e.a = e.a + V3{70, 70, 70}, e.b = e.b + V3{70, 70, 70};
  const LatticeGraph g = buildLatticeGraph(ls, 0);
  std::vector<std::pair<V3, std::vector<UnionPolytope>>> joints;
  for (uint32_t i = 0; i < g.nodes.size(); ++i) {
    std::vector<UnionPolytope> j;
    for (uint32_t k = g.adjStart[i]; k < g.adjStart[i + 1]; ++k) {
      const auto& st = g.struts[g.adj[k] >> 1];
      const V3 e = normalized(g.nodes[(g.adj[k] & 1) ? st.a : st.b] - g.nodes[i]);
      UnionPolytope u = frustumPolytope(g.nodes[i], g.nodes[i] + e * (2 * kRadius), kRadius, kRadius, kSides);
      u.planes[1].open = true;
      j.push_back(std::move(u));
    }
    if (j.size() >= 2) joints.push_back({g.nodes[i], std::move(j)});
  }
  uint64_t h0 = 0xcbf29ce484222325ull, h1 = h0;
  ConvexUnionCache cache;
  const double c0 = benchutil::threadSeconds();
  for (const auto& [o, j] : joints) {
    Mesh m;
    convexUnionAt(o, j, m);
    h0 = meshHash(m, h0);
  }
  const double c1 = benchutil::threadSeconds();
  for (const auto& [o, j] : joints) {
    Mesh m;
    convexUnionAt(o, j, m, nullptr, &cache);
    h1 = meshHash(m, h1);
  }
  const double c2 = benchutil::threadSeconds();
  const double n = double(std::max<size_t>(joints.size(), 1));
  std::printf(
      "octet lattice, %d cells: %zu junctions; uncached %.1f us a node, cached %.1f us a node (%.1fx; %zu hits, "
      "%zu computed); %s\n",
      cells, joints.size(), (c1 - c0) / n * 1e6, (c2 - c1) / n * 1e6, (c1 - c0) / (c2 - c1), cache.hits, cache.misses,
      h0 == h1 ? "the same meshes" : "NOT THE SAME MESHES");
}

}  // namespace

int main(int argc, char** argv) {
  int runs = 7, graphs = 300;
  bool hulls = true;
  int only = -1, cells = 4, calls = 0;
  for (int i = 1; i < argc; ++i) {
    if (!std::strcmp(argv[i], "--runs") && i + 1 < argc)
      runs = std::max(1, std::atoi(argv[++i]));
    else if (!std::strcmp(argv[i], "--lattice") && i + 1 < argc)
      cells = std::max(0, std::atoi(argv[++i]));
    else if (!std::strcmp(argv[i], "--config") && i + 1 < argc)
      only = std::atoi(argv[++i]);
    else if (!std::strcmp(argv[i], "--calls") && i + 1 < argc)
      calls = std::max(1, std::atoi(argv[++i]));
    else if (!std::strcmp(argv[i], "--no-hull"))
      hulls = false;
    else if (!std::strcmp(argv[i], "--graphs") && i + 1 < argc)
      graphs = std::max(0, std::atoi(argv[++i]));
    else {
      std::fprintf(stderr,
                   "usage: bench_convex_union [--runs N] [--graphs N] [--no-hull] [--config K] [--lattice C] "
                   "[--calls N]\n");
      return 2;
    }
  }
  if (calls > 0) {
    callsOnly(calls, only);
    return 0;
  }
  std::printf(
      "bench_convex_union: radius %.2f, %d sides, one core, thread CPU time, median of %d; union = convexUnion of the "
      "stubs, "
      "hull = solidify's hull joint of the whole struts\n",
      kRadius, kSides, runs);
  std::printf("%-22s %8s %8s %10s %18s %12s %12s %8s\n", "configuration", "verts", "tris", "volume", "hash", "union us",
              "hull us", "ratio");
  const std::vector<Config> all = configs();
  for (size_t ci = 0; ci < all.size(); ci++) {
    const Config& c = all[ci];
    if (only >= 0 && size_t(only) != ci) continue;
    const std::vector<UnionPolytope> p = pieces(c);
    Mesh m;
    ConvexUnionStats st;
    const bool ok = convexUnion(p, m, &st);
    const MeshStats ms = analyze(m);
    const double tu = perCall(runs, [&] {
      Mesh t;
      convexUnion(p, t);
    });
    // The cache: primed at one node, the same configuration about another is a copy.
    const std::vector<UnionPolytope> p2 = pieces(c, kNode2);
    ConvexUnionCache cache;
    Mesh first, fresh, served;
    convexUnionAt(kNode, p, first, nullptr, &cache);
    convexUnionAt(kNode2, p2, fresh);
    convexUnionAt(kNode2, p2, served, nullptr, &cache);
    const bool hit = cache.hits == 1, same = sameMesh(fresh, served);
    const double tc = perCall(runs, [&] {
      Mesh t;
      convexUnionAt(kNode2, p2, t, nullptr, &cache);
    });
    Lines whole;
    for (const V3& d : c.dirs) whole.push_back({kNode, kNode + d * 10.0, 0, 0});
    const SolidifyOptions o{.radius = kRadius, .sides = kSides};
    const double th = hulls ? perCall(runs, [&] { (void)solidify(whole, o); }) : NAN;
    std::printf("%-22s %8zu %8zu %10.6f %016llx %12.2f %12.2f %8.2f%s\n", c.name.c_str(), m.V.size(), m.F.size(),
                ms.volume, (unsigned long long)meshHash(m), tu * 1e6, th * 1e6, tu / th,
                ok && ms.closed() && ms.manifold() ? "" : "  NOT A CLOSED MANIFOLD");
    std::printf("%-22s cached at another node: %s, %s; %.2f us (%.3f of the hull)\n", "", hit ? "a hit" : "NOT A HIT",
                same ? "the same mesh as computed there" : "NOT THE MESH COMPUTED THERE", tc * 1e6, tc / th);
    std::printf("%-22s pieces %zu  planes %zu  polygons %zu  t-junctions %zu  welded %zu  tries %zu\n", "", st.pieces,
                st.planes, st.polygons, st.tJunctions, st.welded, st.tries);
  }
  carved(runs, only, all.size());
  if (cells > 0) lattice(cells);
  if (graphs > 0) {
    uint64_t h = 0xcbf29ce484222325ull;
    size_t tris = 0;
    double vol = 0;
    const double c0 = benchutil::threadSeconds();
    (void)benchutil::seconds([&] {
      for (int s = 0; s < graphs; s++) {
        const Lines g = strutgen::randomGraph(uint64_t(s));
        std::vector<UnionPolytope> p;
        for (const Seg& e : g) {
          UnionPolytope u = frustumPolytope(e.a, e.b, e.ra > 0 ? e.ra : 1, e.rb > 0 ? e.rb : 1, kSides);
          if (!u.planes.empty()) p.push_back(std::move(u));
        }
        Mesh m;
        convexUnion(p, m);
        h = meshHash(m, h);
        tris += m.F.size();
        for (const auto& f : m.F) vol += dot(m.V[f[0]], cross(m.V[f[1]], m.V[f[2]])) / 6;
      }
    });
    const double t = benchutil::threadSeconds() - c0;
    std::printf("random graphs 0-%d: triangles %zu  volume %.9g  hash %016llx  time %.1f ms (%.1f us per graph)\n",
                graphs - 1, tris, vol, (unsigned long long)h, t * 1e3, t / graphs * 1e6);
  }
  return 0;
}
