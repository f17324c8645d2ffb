// pins.cpp: see pins.h.
#include "pins.h"

#include <algorithm>
#include <map>
#include <unordered_map>

#include "polyfill.h"
#include "scene.h"

namespace gk {

namespace {

int axisOf(V3 n) {
  V3 a{std::fabs(n.x), std::fabs(n.y), std::fabs(n.z)};
  int k = a.x >= a.y && a.x >= a.z ? 0 : (a.y >= a.z ? 1 : 2);
  if (std::fabs(a[k] - norm(n)) > 1e-12 * norm(n))
    throw GeomError("pins need a parting plane whose normal is a coordinate axis");
  return k;
}

// The least distance from the line segment [a, b] to the artefact, sampled every `step` (each
// sample's distance less half a step bounds the segment's).
double lineClearance(const Scene& art, V3 a, V3 b, double step) {
  const double L = norm(b - a);
  const int n = std::max(1, int(std::ceil(L / step)));
  double best = INFINITY;
  for (int i = 0; i <= n; i++) best = std::min(best, art.distance(a + (b - a) * (double(i) / n)) - 0.5 * L / n);
  return best;
}

// q turned by `quarter` quarter turns about the axis through c along the third axis (b, d the
// other two).
V3 quarterTurn(V3 q, V3 c, int b, int d, int quarter) {
  double x = q[b] - c[b], y = q[d] - c[d];
  for (int k = 0; k < quarter; k++) {
    double t = x;
    x = -y;
    y = t;
  }
  V3 r = q;
  r[b] = c[b] + x;
  r[d] = c[d] + y;
  return r;
}

}  // namespace

bool onLines(V3 p, const Lines& l, double tol) {
  for (const Seg& s : l)
    if (segmentDistance(p, s) <= tol) return true;
  return false;
}

bool pinsSymmetric(const std::vector<V3>& sites, V3 c, int a, double tol) {
  const int b = (a + 1) % 3, d = (a + 2) % 3;
  for (int turn = 1; turn < 4; turn++) {
    bool all = true;
    for (const V3& s : sites) {
      const V3 r = quarterTurn(s, c, b, d, turn);
      bool hit = false;
      for (const V3& o : sites) hit = hit || norm(o - r) <= tol;
      all = all && hit;
    }
    if (all) return true;
  }
  return false;
}

namespace {

// The least distance between a point of segment [a, b] at parameter t and segment s's axis.
double distAt(const Seg& g, double t, const Seg& p) { return segmentDistance(g.a + (g.b - g.a) * t, p); }

}  // namespace

Lines clearOfPads(const Lines& segs, const std::vector<Lines>& pads, double gap, double tol) {
  Lines out;
  for (const Seg& g : segs) {
    const double rg = std::max(g.ra, g.rb);
    // the parameter intervals of g to cut out
    std::vector<std::pair<double, double>> cuts;
    for (const Lines& pad : pads) {
      if (pad.empty() || segmentDistance(pad.back().b, g) <= tol) continue;
      for (const Seg& p : pad) {
        const double D = std::max(p.ra, p.rb) + rg + gap;
        // the distance along g to a segment is convex in t: its minimum by golden section,
        // then the interval where it is below D by bisection each side
        double lo = 0, hi = 1;
        for (int k = 0; k < 80; k++) {
          double m1 = lo + (hi - lo) * 0.382, m2 = lo + (hi - lo) * 0.618;
          if (distAt(g, m1, p) < distAt(g, m2, p))
            hi = m2;
          else
            lo = m1;
        }
        const double tm = 0.5 * (lo + hi);
        if (distAt(g, tm, p) >= D) continue;
        // Towards each end (outside starts there, inside at tm): that end when it is below D
        // too, else where the distance crosses D, by bisection.
        auto crossing = [&](double& inside, double& outside) {
          if (distAt(g, outside, p) < D) {
            inside = outside;
            return;
          }
          for (int k = 0; k < 60; k++) {
            double m = 0.5 * (outside + inside);
            (distAt(g, m, p) < D ? inside : outside) = m;
          }
        };
        double a0 = 0, a1 = tm, b0 = tm, b1 = 1;
        crossing(a1, a0);
        crossing(b0, b1);
        cuts.push_back({a0, b1});
      }
    }
    keepUncut(g, cuts, tol, out);
  }
  return out;
}

static std::vector<PinSite> pinSitesOmitting(const Lines& below, const Lines& above, const Scene& art,
                                             const Plane& plane, const PinSiteOptions& opt, int omit);

std::vector<PinSite> pinSites(const Lines& below, const Lines& above, const Scene& art, const Plane& plane,
                              const PinSiteOptions& opt) {
  axisOf(plane.normal);
  if (!(opt.h > 0) || opt.box.empty()) throw GeomError("pins: the lattice box is empty");
  if (opt.count < 3 || opt.count > 6) throw GeomError("pins must be 0 or 3 to 6");
  // Three of the four corners (each left out in turn until the pins and their blockers fit), then
  // the middles of the sides.
  std::string last;
  for (int omit = 3; omit >= 0; omit--) {
    try {
      return pinSitesOmitting(below, above, art, plane, opt, omit);
    } catch (const GeomError& e) {
      last = e.what();
    }
  }
  throw GeomError(last);
}

static std::vector<PinSite> pinSitesOmitting(const Lines& below, const Lines& above, const Scene& art,
                                             const Plane& plane, const PinSiteOptions& opt, int omit) {
  const int a = axisOf(plane.normal), b = (a + 1) % 3, d = (a + 2) % 3;
  const V3 n = normalized(plane.normal);
  const V3 lo = opt.box.min, hi = opt.box.max;
  const int Nb = int(std::lround((hi[b] - lo[b]) / opt.h)), Nd = int(std::lround((hi[d] - lo[d]) / opt.h));
  const int Na = int(std::lround((hi[a] - lo[a]) / opt.h));
  const double tol = 1e-6 * std::max(1.0, norm(hi - lo));
  const double inset = opt.keep;
  const double mb = 0.5 * (lo[b] + hi[b]), md = 0.5 * (lo[d] + hi[d]);
  const double cb[] = {lo[b] + inset, hi[b] - inset, lo[b] + inset, hi[b] - inset};
  const double cd[] = {lo[d] + inset, lo[d] + inset, hi[d] - inset, hi[d] - inset};
  double tb[6], td[6];
  for (int k = 0, m = 0; k < 4; k++)
    if (k != omit) {
      tb[m] = cb[k];
      td[m] = cd[k];
      m++;
    }
  // the middles of the sides, the one nearest the left-out corner last
  tb[3] = mb, td[3] = omit < 2 ? hi[d] - inset : lo[d] + inset;
  tb[4] = omit % 2 ? lo[b] + inset : hi[b] - inset, td[4] = md;
  tb[5] = mb, td[5] = omit < 2 ? lo[d] + inset : hi[d] - inset;
  std::vector<std::pair<int, int>> cols;
  for (int i = 0; i <= Nb; i++)
    for (int j = 0; j <= Nd; j++) cols.push_back({i, j});
  std::vector<PinSite> out;
  size_t tried = 0;
  // a column at q for a pad: clear of the artefact over the box's height, with a node of the
  // half's segments at least minRun from the plane on it (below, above, or both)
  std::string why;
  auto column = [&](V3 q, bool wantBelow, PinSite& s) {
    V3 bot = q, top = q;
    bot[a] = lo[a];
    top[a] = hi[a];
    if (lineClearance(art, bot, top, 0.5) < opt.keep) {
      why = "it would come nearer the artefact than the pad's keep";
      return false;
    }
    // a pad across a bed cut lies along the cut's normal: the lines along the pull through it,
    // across the whole frame, must keep clear too, or the pad would stand in the artefact's way
    if (opt.pullAxis >= 0)
      for (double t = -opt.pullRun; t <= opt.pullRun + 1e-9; t += 1.0) {
        V3 x = q + n * t, x0 = x, x1 = x;
        x0[opt.pullAxis] = opt.pullLo;
        x1[opt.pullAxis] = opt.pullHi;
        if (lineClearance(art, x0, x1, 0.5) < opt.keep) {
          why = "it would stand in the artefact's way out";
          return false;
        }
      }
    // a lattice line along the column (a cubic lattice's) would run inside the pad
    if (onLines(q + n * (0.5 * opt.h), above, tol) || onLines(q - n * (0.5 * opt.h), below, tol)) {
      why = "a strut of the lattice runs along it";
      return false;
    }
    why = "the half has no node on that column at the pad's length";
    s = PinSite{q, q, q, false};
    // the first node of each half on the column far enough for its pad (minRun for a socket's,
    // minPin for a pin's or a blocker's); nodes the pad passes lose their struts to clearOfPads
    const double needAbove = wantBelow ? opt.minRun : opt.minPin;
    bool okb = !wantBelow, oka = false;
    double hb = -INFINITY, ha = INFINITY;
    for (int kk = 0; kk <= Na; kk++) {
      V3 g = q;
      g[a] = lo[a] + kk * opt.h;
      const double hh = dot(g - plane.point, n);
      if (wantBelow && hh <= -opt.minPin && hh >= -opt.minPin - 2 * opt.h && hh > hb && onLines(g, below, tol)) {
        s.below = g;
        hb = hh;
        okb = true;
      }
      if (hh >= needAbove && hh <= needAbove + 2 * opt.h && hh < ha && onLines(g, above, tol)) {
        s.above = g;
        ha = hh;
        oka = true;
      }
    }
    return okb && oka;
  };
  for (int t = 0; t < opt.count; t++) {
    std::sort(cols.begin(), cols.end(), [&](auto& p, auto& q) {
      double pb = lo[b] + p.first * opt.h - tb[t], pd = lo[d] + p.second * opt.h - td[t];
      double qb = lo[b] + q.first * opt.h - tb[t], qd = lo[d] + q.second * opt.h - td[t];
      return pb * pb + pd * pd < qb * qb + qd * qd;
    });
    bool found = false;
    for (size_t k = 0; k < cols.size() && k < 400 && !found; k++) {
      V3 q = plane.point;
      q[b] = lo[b] + cols[k].first * opt.h;
      q[d] = lo[d] + cols[k].second * opt.h;
      bool apart = true;
      for (auto& s : out) apart = apart && norm(s.q - q) >= 2 * opt.keep;
      if (!apart) continue;
      tried++;
      PinSite s;
      if (column(q, true, s)) {
        out.push_back(s);
        found = true;
      }
    }
    if (!found)
      throw GeomError("no room for pin " + std::to_string(t + 1) + " of " + std::to_string(opt.count) +
                      ": no grid column near that corner of the plane keeps " + std::to_string(opt.keep).substr(0, 5) +
                      " mm from the artefact with struts of both halves on it (" + std::to_string(tried) +
                      " columns tried); use a larger margin (-D margin=...) or -D pins=0");
  }
  std::vector<V3> qs;
  for (auto& s : out) qs.push_back(s.q);
  const V3 c = 0.5 * (lo + hi);
  if (pinsSymmetric(qs, c, a, 0.5 * opt.h))
    throw GeomError("the pins found would let the summit seat more than one way; use -D pins=0 or another margin");
  // Blockers: the summit turned by a half turn (or a quarter, when the box is square, so that a
  // quarter-turned summit covers the base) must meet at least one pin with something solid. The
  // pin at s meets the turned summit's feature at the turn's inverse of s: a strut of the summit
  // near it, or a pad's flat face off its socket, stops it; when none does for any pin, a pad
  // (no socket) is added there for the first pin whose place has room for one.
  const bool square = std::fabs((hi[b] - lo[b]) - (hi[d] - lo[d])) < 0.5 * opt.h;
  const size_t npins = out.size();
  auto turned = [&](V3 q, int quarter) { return quarterTurn(q, c, b, d, quarter); };
  auto stops = [&](V3 x) {
    for (const PinSite& f : out) {
      const double dq = norm(f.q - x);
      if (!f.blocker && dq < 0.5 * opt.h) return false;  // its socket: the pin goes in
      if (dq < opt.pad + opt.pin) return true;           // the pad's face, off its socket
    }
    for (const Seg& g : above)
      if (segmentDistance(x, g) <= opt.block) return true;
    return false;
  };
  for (int turn = 1; turn < 4; turn++) {
    if (turn != 2 && !square) continue;
    bool held = false;
    for (size_t i = 0; i < npins && !held; i++) held = stops(turned(out[i].q, 4 - turn));
    for (size_t i = 0; i < npins && !held; i++) {
      const V3 x = turned(out[i].q, 4 - turn);
      bool apart = true;
      for (auto& f : out) apart = apart && norm(f.q - x) >= 2 * opt.keep;
      PinSite s;
      if (!apart || !column(x, false, s)) continue;
      s.blocker = true;
      out.push_back(s);
      held = true;
    }
    if (!held)
      throw GeomError("no room for a blocking pad in the summit (so that a summit turned " + std::to_string(90 * turn) +
                      " degrees cannot seat): " + (why.empty() ? std::string("too near another pad") : why) +
                      "; use -D pins=0 or another margin");
  }
  return out;
}

Mesh addPin(const Mesh& half, V3 point, V3 out, V3 axis, V3 c, double apothem, double height, double chamfer, int sides,
            bool socket, double margin, PinStats* stats) {
  if (sides < 3 || sides > 256 || !(apothem > 0) || !(height > 0)) throw GeomError("pin: bad size");
  const V3 o = normalized(out);
  V3 u, v;
  perpendicularFrame(normalized(axis), u, v);
  const double flip = dot(o, normalized(axis)) >= 0 ? 1.0 : -1.0;  // 2D seen from o: counter-clockwise
  const Box bb = half.bbox();
  const double tol = 1e-7 * std::max(1.0, norm(bb.max - bb.min));
  auto h = [&](V3 p) { return dot(p - point, o); };
  auto to2 = [&](V3 p) { return P2{dot(p - c, u), flip * dot(p - c, v)}; };
  // the faces lying in the plane and facing out
  std::vector<char> cap(half.F.size(), 0);
  for (size_t f = 0; f < half.F.size(); f++) {
    const V3 &A = half.V[half.F[f][0]], &B = half.V[half.F[f][1]], &C = half.V[half.F[f][2]];
    if (std::fabs(h(A)) <= tol && std::fabs(h(B)) <= tol && std::fabs(h(C)) <= tol && dot(cross(B - A, C - A), o) > 0)
      cap[f] = 1;
  }
  // the one holding c
  long seed = -1;
  for (size_t f = 0; f < half.F.size() && seed < 0; f++) {
    if (!cap[f]) continue;
    P2 p[3];
    for (int k = 0; k < 3; k++) p[k] = to2(half.V[half.F[f][k]]);
    bool in = true;
    for (int k = 0; k < 3; k++) {
      const P2 &e0 = p[k], &e1 = p[(k + 1) % 3];
      in = in && (e1.x - e0.x) * (0 - e0.y) - (e1.y - e0.y) * (0 - e0.x) >= -1e-12;
    }
    if (in) seed = long(f);
  }
  if (seed < 0)
    throw GeomError("no flat cut face under the pin's place on the parting plane (was its pad cut for clearance?)");
  // the face region around it: cap faces joined through shared edges
  std::map<std::pair<uint32_t, uint32_t>, std::vector<uint32_t>> edges;
  for (size_t f = 0; f < half.F.size(); f++)
    if (cap[f])
      for (int k = 0; k < 3; k++) {
        uint32_t i = half.F[f][k], j = half.F[f][(k + 1) % 3];
        edges[{std::min(i, j), std::max(i, j)}].push_back(uint32_t(f));
      }
  // the face region around it: cap faces joined through shared edges (and passing keep), and
  // its outline as directed edges (counter-clockwise seen from o round the outside)
  std::vector<char> in(half.F.size(), 0);
  std::vector<uint32_t> region;
  std::multimap<uint32_t, uint32_t> next;
  auto flood = [&](auto keep) {
    std::fill(in.begin(), in.end(), 0);
    region.clear();
    std::vector<uint32_t> stack{uint32_t(seed)};
    in[seed] = 1;
    while (!stack.empty()) {
      uint32_t f = stack.back();
      stack.pop_back();
      region.push_back(f);
      for (int k = 0; k < 3; k++) {
        uint32_t i = half.F[f][k], j = half.F[f][(k + 1) % 3];
        const auto& l = edges[{std::min(i, j), std::max(i, j)}];
        if (l.size() != 2) continue;
        for (uint32_t g : l)
          if (!in[g] && keep(g)) {
            in[g] = 1;
            stack.push_back(g);
          }
      }
    }
    next.clear();
    for (uint32_t f : region)
      for (int k = 0; k < 3; k++) {
        uint32_t i = half.F[f][k], j = half.F[f][(k + 1) % 3];
        const auto& l = edges[{std::min(i, j), std::max(i, j)}];
        bool inner = l.size() == 2 && in[l[0]] && in[l[1]];
        if (!inner) next.insert({i, j});
      }
  };
  flood([](uint32_t) { return true; });
  const double R = apothem / std::cos(M_PI / sides);
  double room = INFINITY;
  for (auto& [i, j] : next) {
    P2 A = to2(half.V[i]), B = to2(half.V[j]);
    double dx = B.x - A.x, dy = B.y - A.y, L2 = dx * dx + dy * dy;
    double t = L2 > 0 ? std::clamp(-(A.x * dx + A.y * dy) / L2, 0.0, 1.0) : 0.0;
    room = std::min(room, std::hypot(A.x + t * dx, A.y + t * dy));
  }
  if (room < R + margin)
    throw GeomError("the flat face at the pin's place is too small: " + std::to_string(room).substr(0, 5) +
                    " mm from its centre to its edge, " + std::to_string(R + margin).substr(0, 5) + " mm needed");
  // Only the face's triangles near the polygon are filled again: a large face (struts lying in
  // the plane, joined at their nodes) may touch itself at vertices, and its outline would then
  // not come apart into simple loops. Those meeting the disc of radius R + margin, reached from
  // the seed, cover the disc (the face holds it); their outline is simple round it.
  const double Rsel = R + 0.5 * margin;
  auto nearDisc = [&](uint32_t f) {
    P2 p[3];
    for (int k = 0; k < 3; k++) p[k] = to2(half.V[half.F[f][k]]);
    bool inside = true;
    for (int k = 0; k < 3; k++) {
      const P2 &e0 = p[k], &e1 = p[(k + 1) % 3];
      inside = inside && (e1.x - e0.x) * (0 - e0.y) - (e1.y - e0.y) * (0 - e0.x) >= 0;
      double dx = e1.x - e0.x, dy = e1.y - e0.y, L2 = dx * dx + dy * dy;
      double t = L2 > 0 ? std::clamp(-(e0.x * dx + e0.y * dy) / L2, 0.0, 1.0) : 0.0;
      if (std::hypot(e0.x + t * dx, e0.y + t * dy) < Rsel) return true;
    }
    return inside;
  };
  flood(nearDisc);
  std::vector<P2> pts;
  std::vector<uint32_t> meshIndex;
  std::unordered_map<uint32_t, uint32_t> local;
  auto L = [&](uint32_t mi) {
    auto it = local.find(mi);
    if (it != local.end()) return it->second;
    uint32_t k = uint32_t(pts.size());
    pts.push_back(to2(half.V[mi]));
    meshIndex.push_back(mi);
    local[mi] = k;
    return k;
  };
  std::vector<std::vector<uint32_t>> loops;
  while (!next.empty()) {
    auto it = next.begin();
    uint32_t start = it->first, cur = it->second;
    std::vector<uint32_t> loop{L(start)};
    next.erase(it);
    size_t guard = 0;
    while (cur != start) {
      loop.push_back(L(cur));
      auto nx = next.find(cur);
      if (nx == next.end() || ++guard > half.V.size())
        throw GeomError("the flat face at the pin's place has an open boundary");
      cur = nx->second;
      next.erase(nx);
    }
    loops.push_back(loop);
  }
  Mesh m;
  m.V = half.V;
  for (size_t f = 0; f < half.F.size(); f++)
    if (!in[f]) m.F.push_back(half.F[f]);
  const double sgn = socket ? -1.0 : 1.0;
  auto ringPoint = [&](int k, double ap, double t) {
    double th = 2 * M_PI * k / sides, r = ap / std::cos(M_PI / sides);
    return c + (u * std::cos(th) + v * std::sin(th)) * r + o * (sgn * t);
  };
  // the hole in the face: the polygon's vertices, clockwise seen from o
  std::vector<uint32_t> ring0(sides), hole;
  for (int k = 0; k < sides; k++) {
    ring0[k] = uint32_t(m.V.size());
    m.V.push_back(ringPoint(k, apothem, 0));
  }
  for (int k = 0; k < sides; k++) {
    uint32_t pk = uint32_t(pts.size());
    pts.push_back(to2(m.V[ring0[k]]));
    meshIndex.push_back(ring0[k]);
    hole.push_back(pk);
  }
  if (loopArea2(pts, hole) > 0) std::reverse(hole.begin(), hole.end());
  loops.push_back(hole);
  std::vector<std::array<uint32_t, 3>> tris;
  FillStats fs;
  fillPolygons(pts, loops, tris, &fs);
  if (fs.dropped || fs.forced)
    throw GeomError("the flat face at the pin's place could not be filled again around the pin");
  auto addTri = [&](uint32_t i, uint32_t j, uint32_t k, V3 want) {
    V3 nrm = cross(m.V[j] - m.V[i], m.V[k] - m.V[i]);
    if (dot(nrm, want) < 0) std::swap(j, k);
    m.F.push_back({i, j, k});
  };
  for (auto& t : tris) addTri(meshIndex[t[0]], meshIndex[t[1]], meshIndex[t[2]], o);
  // the walls, ring by ring, and the end
  std::vector<std::pair<double, double>> rings;  // (apothem, height)
  const double ch = socket ? 0 : std::clamp(chamfer, 0.0, std::min(0.5 * height, 0.5 * apothem));
  if (ch > 0)
    rings = {{apothem, height - ch}, {apothem - ch, height}};
  else
    rings = {{apothem, height}};
  std::vector<uint32_t> prev = ring0;
  for (auto& [ap, t] : rings) {
    std::vector<uint32_t> cur(sides);
    for (int k = 0; k < sides; k++) {
      cur[k] = uint32_t(m.V.size());
      m.V.push_back(ringPoint(k, ap, t));
    }
    for (int k = 0; k < sides; k++) {
      int k1 = (k + 1) % sides;
      V3 mid = (m.V[prev[k]] + m.V[prev[k1]]) * 0.5 - c;
      V3 radial = mid - o * dot(mid, o);
      V3 want = socket ? -radial : radial;
      addTri(prev[k], prev[k1], cur[k1], want);
      addTri(prev[k], cur[k1], cur[k], want);
    }
    prev = cur;
  }
  uint32_t centre = uint32_t(m.V.size());
  m.V.push_back(c + o * (sgn * rings.back().second));
  for (int k = 0; k < sides; k++) addTri(centre, prev[k], prev[(k + 1) % sides], o);
  if (stats) {
    stats->capTriangles = region.size();
    stats->fillTriangles = tris.size();
    stats->room = room;
    // prism (and chamfer frustum) volume of a regular polygon: area = sides * ap^2 * tan(pi/sides)
    auto area = [&](double ap) { return sides * ap * ap * std::tan(M_PI / sides); };
    double vol = area(apothem) * rings[0].second;
    if (rings.size() > 1) {
      double a0 = area(apothem), a1 = area(rings[1].first);
      vol += (rings[1].second - rings[0].second) * (a0 + a1 + std::sqrt(a0 * a1)) / 3;
    }
    stats->volume = vol;
  }
  return m;
}

}  // namespace gk
