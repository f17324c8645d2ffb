// polyfill.cpp: ear clipping of polygons with holes. Where loops touch (two or more ring nodes at
// one point) the rings are first relinked there so that each corner of the region at that point
// is one ring corner: a hole touching its outer loop joins it, two touching holes become one, a
// hole touching at two points splits the region in two. The rings left holes are bridged to the
// outer rings in order of their leftmost vertex (a ray to -x finds the first boundary it meets;
// the vertex seen best from the hole is taken, as in Eberly's method), then ears are cut. Both
// searches use a uniform grid, so a cap with thousands of holes (a lattice's struts lying in the
// cutting plane) costs about the same per vertex as a single loop.
#include "polyfill.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace gk {

namespace {

inline double orient(P2 a, P2 b, P2 c) { return (b.x - a.x) * (c.y - a.y) - (b.y - a.y) * (c.x - a.x); }
inline bool same(P2 a, P2 b) { return a.x == b.x && a.y == b.y; }

// A uniform grid over a box, each cell a list of ids; ~3 entries a cell for n entries.
struct Grid {
  double x0 = 0, y0 = 0, ix = 1, iy = 1;
  int nx = 1, ny = 1;
  std::vector<std::vector<uint32_t>> cells;
  void init(double minx, double miny, double maxx, double maxy, size_t n) {
    const double w = std::max(maxx - minx, 1e-12), h = std::max(maxy - miny, 1e-12);
    const double target = std::max(1.0, std::min(double(n) / 3.0, double(1 << 20)));
    nx = std::clamp(int(std::ceil(std::sqrt(target * w / h))), 1, 1 << 12);
    ny = std::clamp(int(std::ceil(target / nx)), 1, 1 << 12);
    x0 = minx;
    y0 = miny;
    ix = nx / w;
    iy = ny / h;
    cells.assign(size_t(nx) * ny, {});
  }
  int cx(double x) const { return std::clamp(int((x - x0) * ix), 0, nx - 1); }
  int cy(double y) const { return std::clamp(int((y - y0) * iy), 0, ny - 1); }
  double left(int c) const { return x0 + c / ix; }
  // The columns [c0, c1] of row y that triangle (a, b, c) can touch: its x extent within the
  // row's band, from its edges clipped to the band (a long thin triangle touches few cells).
  void rowSpan(P2 a, P2 b, P2 c, int y, int& c0, int& c1) const {
    const double lo = y0 + y / iy, hi = y0 + (y + 1) / iy;
    double xmin = INFINITY, xmax = -INFINITY;
    const P2 t[3] = {a, b, c};
    for (int e = 0; e < 3; ++e) {
      P2 p = t[e], q = t[(e + 1) % 3];
      if (p.y > q.y) std::swap(p, q);
      if (q.y < lo || p.y > hi) continue;
      double x0 = p.x, x1 = q.x;
      if (q.y > p.y) {
        const double s = (q.x - p.x) / (q.y - p.y);
        if (p.y < lo) x0 = p.x + (lo - p.y) * s;
        if (q.y > hi) x1 = p.x + (hi - p.y) * s;
      }
      xmin = std::min({xmin, x0, x1});
      xmax = std::max({xmax, x0, x1});
    }
    if (!(xmin <= xmax)) {
      c0 = 1;
      c1 = 0;
      return;
    }
    c0 = cx(xmin);
    c1 = cx(xmax);
  }
  void addPoint(P2 p, uint32_t id) { cells[size_t(cy(p.y)) * nx + cx(p.x)].push_back(id); }
  void addBox(P2 a, P2 b, uint32_t id) {
    const int x1 = cx(std::min(a.x, b.x)), x2 = cx(std::max(a.x, b.x));
    const int y1 = cy(std::min(a.y, b.y)), y2 = cy(std::max(a.y, b.y));
    for (int y = y1; y <= y2; ++y)
      for (int x = x1; x <= x2; ++x) cells[size_t(y) * nx + x].push_back(id);
  }
};

struct Node {
  uint32_t v;    // index into pts
  uint32_t tag;  // ring it lies on after relinking (see Filler::merged)
  int32_t prev, next;
  int32_t copy;  // next node at the same point (a circle: the node itself when alone)
  bool removed;
};

// Whether the counter-clockwise angle from direction r to u, in (0, 2 pi], is less than from r to
// v (a direction along r counts as 2 pi).
bool ccwLess(P2 r, P2 u, P2 v) {
  auto half = [&](P2 d) {
    const double c = r.x * d.y - r.y * d.x, dot = r.x * d.x + r.y * d.y;
    return c > 0 || (c == 0 && dot < 0) ? 0 : 1;
  };
  const int hu = half(u), hv = half(v);
  if (hu != hv) return hu < hv;
  return u.x * v.y - u.y * v.x > 0;
}

struct Edge {
  P2 a, b;
  uint32_t na, nb, tag;
};  // a ring edge, a -> b (nodes at insertion)

struct Filler {
  const std::vector<P2>& pts;
  std::vector<std::array<uint32_t, 3>>& tris;
  FillStats& st;
  std::vector<Node> nodes;
  std::vector<Edge> edges;
  std::vector<uint8_t> merged;  // per ring tag: an outer ring, or a hole bridged into one
  Grid ng, eg;                  // nodes; edges
  mutable size_t tests = 0;     // for FillStats::tests

  Filler(const std::vector<P2>& p, std::vector<std::array<uint32_t, 3>>& t, FillStats& s) : pts(p), tris(t), st(s) {}

  P2 at(int32_t n) const { return pts[nodes[n].v]; }

  // A node at vertex v, in the copy circle of node like (or alone).
  int32_t addNode(uint32_t v, uint32_t tag, int32_t like = -1) {
    const int32_t id = int32_t(nodes.size());
    nodes.push_back({v, tag, -1, -1, id, false});
    if (like >= 0) {
      nodes[id].copy = nodes[like].copy;
      nodes[like].copy = id;
    }
    return id;
  }
  int32_t addRing(const std::vector<uint32_t>& loop, uint32_t tag) {
    const int32_t first = int32_t(nodes.size());
    for (uint32_t v : loop) addNode(v, tag);
    const int32_t k = int32_t(loop.size());
    for (int32_t i = 0; i < k; ++i) {
      nodes[first + i].next = first + (i + 1) % k;
      nodes[first + i].prev = first + (i + k - 1) % k;
    }
    return first;
  }

  // Whether the direction from node q to m points into the polygon's interior at q.
  bool wedgeHolds(int32_t q, P2 m) const {
    const P2 a = at(nodes[q].prev), b = at(q), c = at(nodes[q].next);
    if (orient(a, b, c) > 0) return orient(a, b, m) > 0 && orient(b, c, m) > 0;
    return orient(a, b, m) >= 0 || orient(b, c, m) >= 0;
  }

  // The node on the merged ring to bridge hole node m to, or -1.
  // Calls f(node, its point) for each live node of a merged ring in the grid cells that the
  // triangle (a, b, c) covers within columns x1..x2 and rows y1..y2, until f returns false;
  // returns whether it never did.
  template <class F>
  bool eachNodeIn(P2 a, P2 b, P2 c, int x1, int x2, int y1, int y2, F&& f) const {
    for (int y = y1; y <= y2; ++y) {
      int c0, c1;
      ng.rowSpan(a, b, c, y, c0, c1);
      for (int x = std::max(c0, x1); x <= std::min(c1, x2); ++x)
        for (uint32_t q : ng.cells[size_t(y) * ng.nx + x]) {
          ++tests;
          const Node& nq = nodes[q];
          if (nq.removed || !merged[nq.tag]) continue;
          if (!f(q, pts[nq.v])) return false;
        }
    }
    return true;
  }

  int32_t findBridge(int32_t m) const {
    const P2 h = at(m);
    double best = -std::numeric_limits<double>::infinity();
    const Edge* hit = nullptr;
    const int row = eg.cy(h.y);
    for (int c = eg.cx(h.x); c >= 0; --c) {
      tests += eg.cells[size_t(row) * eg.nx + c].size();
      for (uint32_t id : eg.cells[size_t(row) * eg.nx + c]) {
        const Edge& e = edges[id];
        if (!merged[e.tag]) continue;
        // edges running down (-y): the interior lies on their +x side, so the ray leaves it there
        if (!(e.a.y >= h.y && h.y >= e.b.y && e.a.y != e.b.y)) continue;
        const double x = e.a.x + (h.y - e.a.y) * (e.b.x - e.a.x) / (e.b.y - e.a.y);
        if (x <= h.x && x > best) {
          best = x;
          hit = &e;
        }
      }
      if (hit && best >= eg.left(c)) break;
    }
    if (!hit) return -1;
    const P2 I{best, h.y};
    // the farther end of the hit edge, then any vertex inside triangle (h, I, p) seen at a
    // smaller angle from the ray: the nearest such vertex to the ray is visible from h
    P2 p = hit->a.x < hit->b.x ? hit->a : hit->b;
    int32_t pn = int32_t(hit->a.x < hit->b.x ? hit->na : hit->nb);
    if (same(I, hit->a)) {
      p = hit->a;
      pn = int32_t(hit->na);
    } else if (same(I, hit->b)) {
      p = hit->b;
      pn = int32_t(hit->nb);
    }
    if (!same(I, p)) {
      const double s = orient(h, I, p) >= 0 ? 1 : -1;
      const int x1 = ng.cx(std::min(p.x, I.x)), x2 = ng.cx(h.x);
      const int y1 = ng.cy(std::min(p.y, h.y)), y2 = ng.cy(std::max(p.y, h.y));
      double tanBest = std::fabs(p.y - h.y) / std::max(h.x - p.x, 1e-300), dBest = h.x - p.x;
      eachNodeIn(h, I, p, x1, x2, y1, y2, [&](uint32_t q, P2 Q) {
        if (same(Q, p) || !(Q.x < h.x)) return true;
        if (s * orient(h, I, Q) < 0 || s * orient(I, p, Q) < 0 || s * orient(p, h, Q) < 0) return true;
        const double t = std::fabs(Q.y - h.y) / (h.x - Q.x);
        if ((t < tanBest || (t == tanBest && h.x - Q.x < dBest)) && wedgeHolds(int32_t(q), h)) {
          tanBest = t;
          dBest = h.x - Q.x;
          pn = int32_t(q);
        }
        return true;
      });
    }
    // the copy of that point whose interior wedge faces h
    return copyFacing(pn, h, [&](int32_t q) { return merged[nodes[q].tag] != 0; });
  }

  // The live node at n's point, accepted by ok, whose interior wedge holds m; else any such node,
  // or -1.
  template <class F>
  int32_t copyFacing(int32_t n, P2 m, F&& ok) const {
    int32_t any = -1, q = n;
    do {
      if (!nodes[q].removed && ok(q)) {
        if (any < 0) any = q;
        if (wedgeHolds(q, m)) return q;
      }
      q = nodes[q].copy;
    } while (q != n);
    return any;
  }

  void addEdge(int32_t a, int32_t b) {
    const uint32_t id = uint32_t(edges.size());
    edges.push_back({at(a), at(b), uint32_t(a), uint32_t(b), nodes[a].tag});
    eg.addBox(at(a), at(b), id);
  }

  // Joins hole node b to ring node a: a -> b ... around the hole ... b' -> a' -> (a's next).
  void bridge(int32_t a, int32_t b) {
    const int32_t an = nodes[a].next, bp = nodes[b].prev;
    const int32_t a2 = addNode(nodes[a].v, nodes[a].tag, a), b2 = addNode(nodes[b].v, nodes[a].tag, b);
    nodes[a].next = b;
    nodes[b].prev = a;
    nodes[bp].next = b2;
    nodes[b2].prev = bp;
    nodes[b2].next = a2;
    nodes[a2].prev = b2;
    nodes[a2].next = an;
    nodes[an].prev = a2;
    ng.addPoint(at(a2), uint32_t(a2));
    ng.addPoint(at(b2), uint32_t(b2));
    addEdge(a, b);
    addEdge(b2, a2);
  }

  bool isEar(int32_t a, int32_t b, int32_t c) const {
    const P2 A = at(a), B = at(b), C = at(c);
    if (!(orient(A, B, C) > 0)) return false;
    const int x1 = ng.cx(std::min({A.x, B.x, C.x})), x2 = ng.cx(std::max({A.x, B.x, C.x}));
    const int y1 = ng.cy(std::min({A.y, B.y, C.y})), y2 = ng.cy(std::max({A.y, B.y, C.y}));
    return eachNodeIn(A, B, C, x1, x2, y1, y2, [&](uint32_t, P2 Q) {
      if (same(Q, A) || same(Q, B) || same(Q, C)) return true;
      return !(orient(A, B, Q) >= 0 && orient(B, C, Q) >= 0 && orient(C, A, Q) >= 0);
    });
  }

  void cut(int32_t b) {
    const int32_t a = nodes[b].prev, c = nodes[b].next;
    tris.push_back({nodes[a].v, nodes[b].v, nodes[c].v});
    st.triangles++;
    nodes[a].next = c;
    nodes[c].prev = a;
    nodes[b].removed = true;
  }

  void clipEars(int32_t ear, size_t count) {
    size_t since = 0;
    while (count > 3) {
      const int32_t a = nodes[ear].prev, c = nodes[ear].next;
      if (isEar(a, ear, c)) {
        cut(ear);
        --count;
        ear = a;  // a's corner changed: the likeliest next ear (a walk on to c takes more turns)
        since = 0;
        continue;
      }
      ear = c;
      if (++since <= count) continue;
      // no clean ear in a whole turn (touching loops, rounding): cut the first convex corner
      int32_t pick = ear;
      for (size_t k = 0; k < count; ++k, ear = nodes[ear].next)
        if (orient(at(nodes[ear].prev), at(ear), at(nodes[ear].next)) > 0) {
          pick = ear;
          break;
        }
      ear = nodes[pick].next;
      cut(pick);
      --count;
      st.forced++;
      since = 0;
    }
    if (count == 3) cut(ear);
  }

  // Relinks the ring nodes at one point (g, two or more) so that each node's incoming edge is
  // followed by the first outgoing edge clockwise from it: each corner of the region there is then
  // one ring corner. Left alone when an edge there has no length or the edges do not alternate in
  // and out around the point (crossing or wrongly turned loops).
  void relink(const std::vector<int32_t>& g) {
    const P2 V = at(g[0]);
    auto dir = [&](int32_t n) { return P2{at(n).x - V.x, at(n).y - V.y}; };
    for (int32_t n : g)
      if (same(at(nodes[n].prev), V) || same(at(nodes[n].next), V)) return;
    std::vector<int32_t> to(g.size());
    std::vector<uint8_t> taken(g.size(), 0);
    for (size_t i = 0; i < g.size(); ++i) {
      const P2 r = dir(nodes[g[i]].prev);
      size_t best = 0;
      for (size_t j = 1; j < g.size(); ++j)
        if (ccwLess(r, dir(nodes[g[best]].next), dir(nodes[g[j]].next))) best = j;
      const P2 b = dir(nodes[g[best]].next);
      if (taken[best] || (r.x * b.y - r.y * b.x == 0 && r.x * b.x + r.y * b.y > 0)) return;
      taken[best] = 1;
      to[i] = nodes[g[best]].next;
    }
    for (size_t i = 0; i < g.size(); ++i) {
      nodes[g[i]].next = to[i];
      nodes[to[i]].prev = g[i];
    }
  }

  // Puts the nodes at one point into copy circles and relinks the rings where they touch.
  void linkTouches() {
    std::vector<int32_t> order(nodes.size());
    for (size_t i = 0; i < order.size(); ++i) order[i] = int32_t(i);
    std::sort(order.begin(), order.end(), [&](int32_t a, int32_t b) {
      const P2 p = at(a), q = at(b);
      return p.x < q.x || (p.x == q.x && p.y < q.y);
    });
    std::vector<int32_t> g;
    for (size_t i = 0; i < order.size();) {
      size_t k = i + 1;
      while (k < order.size() && same(at(order[k]), at(order[i]))) ++k;
      if (k - i > 1) {
        g.assign(order.begin() + i, order.begin() + k);
        for (size_t j = 0; j < g.size(); ++j) nodes[g[j]].copy = g[(j + 1) % g.size()];
        relink(g);
      }
      i = k;
    }
  }

  void fillOne(const std::vector<uint32_t>& outer, const std::vector<const std::vector<uint32_t>*>& holes) {
    nodes.clear();
    edges.clear();
    double minx = INFINITY, miny = INFINITY, maxx = -INFINITY, maxy = -INFINITY;
    size_t total = outer.size();
    for (uint32_t v : outer) {
      minx = std::min(minx, pts[v].x);
      maxx = std::max(maxx, pts[v].x);
      miny = std::min(miny, pts[v].y);
      maxy = std::max(maxy, pts[v].y);
    }
    for (auto* h : holes) total += h->size() + 2;
    nodes.reserve(total);
    addRing(outer, 0);
    for (size_t k = 0; k < holes.size(); ++k) addRing(*holes[k], uint32_t(k + 1));
    linkTouches();
    // the rings now: counter-clockwise ones are filled, each clockwise one is a hole bridged to
    // them from its leftmost node
    struct Ring {
      int32_t first, left;
      double area2;
    };
    std::vector<Ring> rings;
    const int32_t loopNodes = int32_t(nodes.size());
    for (auto& n : nodes) n.tag = UINT32_MAX;
    for (int32_t i = 0; i < loopNodes; ++i) {
      if (nodes[i].tag != UINT32_MAX) continue;
      Ring r{i, i, 0};
      int32_t q = i;
      do {
        nodes[q].tag = uint32_t(rings.size());
        const P2 a = at(q), b = at(nodes[q].next), l = at(r.left);
        r.area2 += (a.x - b.x) * (a.y + b.y);
        if (a.x < l.x || (a.x == l.x && a.y < l.y)) r.left = q;
        q = nodes[q].next;
      } while (q != i);
      rings.push_back(r);
    }
    merged.assign(rings.size(), 0);
    std::vector<int32_t> lefts;  // leftmost node of each hole ring
    for (const Ring& r : rings)
      if (r.area2 > 0)
        merged[nodes[r.first].tag] = 1;
      else if (r.area2 < 0)
        lefts.push_back(r.left);
    ng.init(minx, miny, maxx, maxy, total);
    eg.init(minx, miny, maxx, maxy, total);
    for (int32_t i = 0; i < loopNodes; ++i) {
      ng.addPoint(at(i), uint32_t(i));
      addEdge(i, nodes[i].next);
    }
    std::sort(lefts.begin(), lefts.end(), [&](int32_t p, int32_t q) {
      const P2 a = at(p), b = at(q);
      return a.x < b.x || (a.x == b.x && a.y < b.y);
    });
    for (int32_t m : lefts) {
      const uint32_t tag = nodes[m].tag;
      const int32_t p = findBridge(m);
      if (p < 0) {  // not inside after all: left unfilled
        for (int32_t q = m;;) {
          nodes[q].removed = true;
          q = nodes[q].next;
          if (q == m) break;
        }
        st.dropped++;
        continue;
      }
      // the hole ring may pass its leftmost point twice (two holes touching there)
      const int32_t b = copyFacing(m, at(p), [&](int32_t q) { return nodes[q].tag == tag; });
      merged[tag] = 1;
      bridge(p, b);
    }
    for (const Ring& r : rings) {
      if (!(r.area2 > 0)) continue;
      size_t count = 0;
      int32_t q = r.first;
      do {
        ++count;
        q = nodes[q].next;
      } while (q != r.first);
      clipEars(r.first, count);
    }
  }
};

bool insideLoop(const std::vector<P2>& pts, const std::vector<uint32_t>& loop, P2 p) {
  bool in = false;
  for (size_t i = 0, j = loop.size() - 1; i < loop.size(); j = i++) {
    const P2 a = pts[loop[i]], b = pts[loop[j]];
    if ((a.y > p.y) != (b.y > p.y) && p.x < a.x + (p.y - a.y) * (b.x - a.x) / (b.y - a.y)) in = !in;
  }
  return in;
}

}  // namespace

double loopArea2(const std::vector<P2>& pts, const std::vector<uint32_t>& loop) {
  double a = 0;
  for (size_t i = 0, j = loop.size() - 1; i < loop.size(); j = i++)
    a += (pts[loop[j]].x - pts[loop[i]].x) * (pts[loop[j]].y + pts[loop[i]].y);
  return a;
}

void fillPolygons(const std::vector<P2>& pts, const std::vector<std::vector<uint32_t>>& loops,
                  std::vector<std::array<uint32_t, 3>>& tris, FillStats* stats) {
  FillStats local;
  FillStats& st = stats ? *stats : local;
  struct Outer {
    uint32_t loop;
    double area;
    double minx, miny, maxx, maxy;
  };
  std::vector<Outer> outers;
  std::vector<uint32_t> holes;
  for (uint32_t i = 0; i < loops.size(); ++i) {
    const double a = loops[i].size() >= 3 ? loopArea2(pts, loops[i]) : 0;
    if (a > 0) {
      Outer o{i, a, INFINITY, INFINITY, -INFINITY, -INFINITY};
      for (uint32_t v : loops[i]) {
        o.minx = std::min(o.minx, pts[v].x);
        o.maxx = std::max(o.maxx, pts[v].x);
        o.miny = std::min(o.miny, pts[v].y);
        o.maxy = std::max(o.maxy, pts[v].y);
      }
      outers.push_back(o);
    } else if (a < 0) {
      holes.push_back(i);
    } else {
      st.dropped++;
    }
  }
  st.outers += outers.size();
  std::sort(outers.begin(), outers.end(), [](const Outer& a, const Outer& b) { return a.area < b.area; });
  std::vector<std::vector<const std::vector<uint32_t>*>> holesOf(outers.size());
  for (uint32_t h : holes) {
    // the middle of an edge of the hole as its test point: a hole may touch its outer loop at
    // vertices, not along edges
    const P2 a = pts[loops[h][0]], b = pts[loops[h][1]];
    const P2 p{(a.x + b.x) / 2, (a.y + b.y) / 2};
    size_t owner = outers.size();
    if (outers.size() == 1)
      owner = 0;
    else
      for (size_t o = 0; o < outers.size(); ++o) {
        const Outer& b = outers[o];
        if (p.x < b.minx || p.x > b.maxx || p.y < b.miny || p.y > b.maxy) continue;
        if (insideLoop(pts, loops[b.loop], p)) {
          owner = o;
          break;
        }
      }
    if (owner == outers.size()) {
      st.dropped++;
      continue;
    }
    holesOf[owner].push_back(&loops[h]);
    st.holes++;
  }
  Filler f(pts, tris, st);
  for (size_t o = 0; o < outers.size(); ++o) f.fillOne(loops[outers[o].loop], holesOf[o]);
  st.tests += f.tests;
}

}  // namespace gk
