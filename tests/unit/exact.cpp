// exact.cpp: see exact.h. Expansions are kept in increasing order of magnitude, non-overlapping,
// without zeros, so the sign of a sum is the sign of its last component.
#include "exact.h"

#include <atomic>
#include <cmath>

namespace exact {
namespace {

std::atomic<long> gExact{0};

// An expansion with room for the largest one orient3d builds (192 components).
struct Exp {
  double v[192];
  int n = 0;
  void push(double x) { v[n++] = x; }
};

// a + b = x + y exactly, x = fl(a + b) (branch-free two-sum).
inline void twoSum(double a, double b, double& x, double& y) {
  x = a + b;
  const double bv = x - a, av = x - bv;
  y = (a - av) + (b - bv);
}

// a * b = x + y exactly (the fused multiply-add gives the rounding error of the product).
inline void twoProd(double a, double b, double& x, double& y) {
  x = a * b;
  y = std::fma(a, b, -x);
}

// e += b (in place: each component is read before its slot is written).
void grow(Exp& e, double b) {
  double q = b;
  int m = 0;
  for (int k = 0; k < e.n; k++) {
    double s, err;
    twoSum(q, e.v[k], s, err);
    if (err != 0) e.v[m++] = err;
    q = s;
  }
  if (q != 0) e.v[m++] = q;
  e.n = m;
}

Exp add(const Exp& e, const Exp& f) {
  Exp r = e;
  for (int k = 0; k < f.n; k++) grow(r, f.v[k]);
  return r;
}

Exp neg(Exp e) {
  for (int k = 0; k < e.n; k++) e.v[k] = -e.v[k];
  return e;
}

Exp mul(const Exp& e, const Exp& f) {
  Exp r;
  for (int j = 0; j < f.n; j++)
    for (int k = 0; k < e.n; k++) {
      double p, q;
      twoProd(e.v[k], f.v[j], p, q);
      if (q != 0) grow(r, q);
      if (p != 0) grow(r, p);
    }
  return r;
}

Exp diff(double a, double b) {
  double x, y;
  twoSum(a, -b, x, y);
  Exp e;
  if (y != 0) e.push(y);
  if (x != 0) e.push(x);
  return e;
}

int sign(const Exp& e) { return e.n == 0 ? 0 : (e.v[e.n - 1] > 0 ? 1 : -1); }

// Relative error bounds of the floating-point evaluations below (a little above the rounding
// analysis of each formula, differences included).
constexpr double kBound3 = 1e-15, kBound2 = 4e-16;
// Below this the products may underflow and the bound says nothing: go exact.
constexpr double kTiny = 1e-250;

}  // namespace

int orient3d(const gk::V3& a, const gk::V3& b, const gk::V3& c, const gk::V3& d) {
  const double adx = a.x - d.x, ady = a.y - d.y, adz = a.z - d.z;
  const double bdx = b.x - d.x, bdy = b.y - d.y, bdz = b.z - d.z;
  const double cdx = c.x - d.x, cdy = c.y - d.y, cdz = c.z - d.z;
  const double bc = bdy * cdz - bdz * cdy, ca = cdy * adz - cdz * ady, ab = ady * bdz - adz * bdy;
  const double det = adx * bc + bdx * ca + cdx * ab;
  const double perm = (std::fabs(bdy * cdz) + std::fabs(bdz * cdy)) * std::fabs(adx) +
                      (std::fabs(cdy * adz) + std::fabs(cdz * ady)) * std::fabs(bdx) +
                      (std::fabs(ady * bdz) + std::fabs(adz * bdy)) * std::fabs(cdx);
  if (perm > kTiny && std::fabs(det) > kBound3 * perm) return det > 0 ? 1 : -1;
  if (perm == 0) return 0;  // every product is exactly zero
  gExact.fetch_add(1, std::memory_order_relaxed);
  const Exp ex = diff(a.x, d.x), ey = diff(a.y, d.y), ez = diff(a.z, d.z);
  const Exp fx = diff(b.x, d.x), fy = diff(b.y, d.y), fz = diff(b.z, d.z);
  const Exp gx = diff(c.x, d.x), gy = diff(c.y, d.y), gz = diff(c.z, d.z);
  const Exp m1 = add(mul(fy, gz), neg(mul(fz, gy)));
  const Exp m2 = add(mul(gy, ez), neg(mul(gz, ey)));
  const Exp m3 = add(mul(ey, fz), neg(mul(ez, fy)));
  return sign(add(add(mul(ex, m1), mul(fx, m2)), mul(gx, m3)));
}

int orient2d(const gk::V3& a, const gk::V3& b, const gk::V3& c, int i, int j) {
  const double acx = a[i] - c[i], acy = a[j] - c[j], bcx = b[i] - c[i], bcy = b[j] - c[j];
  const double l = acx * bcy, r = acy * bcx, det = l - r;
  const double perm = std::fabs(l) + std::fabs(r);
  if (perm > kTiny && std::fabs(det) > kBound2 * perm) return det > 0 ? 1 : -1;
  if (perm == 0) return 0;
  gExact.fetch_add(1, std::memory_order_relaxed);
  const Exp ax = diff(a[i], c[i]), ay = diff(a[j], c[j]), bx = diff(b[i], c[i]), by = diff(b[j], c[j]);
  return sign(add(mul(ax, by), neg(mul(ay, bx))));
}

long exactEvaluations() { return gExact.load(); }

}  // namespace exact
