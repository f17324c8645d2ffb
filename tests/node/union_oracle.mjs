// union_oracle.mjs: an outside oracle for the solidify property tests, Manifold (npm
// manifold-3d, pinned in package.json): the volume of the union of convex shapes, each given by
// its corner points (Manifold's hull of them), many graphs in one process.
// Usage: node union_oracle.mjs < request.json   (tests/unit/solid_check.cpp drives it)
//   request: {"graphs": [[[x0, y0, z0, x1, y1, z1, ...] per shape] per graph]}
//   answer, one JSON object on stdout:
//     {"controls": {"ok": bool, "report": "..."}, "volumes": [union volume or null per graph],
//      "status": [Manifold's status per graph]}
// Before the graphs it proves itself on controls, through the same hull-and-union path: two
// unit-2 boxes overlapping by half (union 12), two boxes sharing a face (union 16) and a
// regular octagonal frustum against its closed-form volume.
import fs from 'node:fs';
import Module from 'manifold-3d';

const wasm = await Module();
wasm.setup();
const { Manifold } = wasm;

function unionOf(shapes) {
  const parts = [];
  for (const flat of shapes) {
    const pts = [];
    for (let i = 0; i + 2 < flat.length; i += 3) pts.push([flat[i], flat[i + 1], flat[i + 2]]);
    if (pts.length >= 4) parts.push(Manifold.hull(pts));
  }
  if (parts.length === 0) return { volume: 0, status: 'NoError' };
  const u = parts.length === 1 ? parts[0] : Manifold.union(parts);
  const answer = { volume: u.volume(), status: u.status() };
  if (u !== parts[0]) u.delete();
  for (const p of parts) p.delete();
  return answer;
}

function box(x0, y0, z0, x1, y1, z1) {
  const f = [];
  for (const x of [x0, x1]) for (const y of [y0, y1]) for (const z of [z0, z1]) f.push(x, y, z);
  return f;
}

function frustum(n, ra, rb, h) {
  const f = [];
  for (const [r, z] of [[ra, 0], [rb, h]])
    for (let k = 0; k < n; k++) f.push(r * Math.cos(2 * Math.PI * k / n), r * Math.sin(2 * Math.PI * k / n), z);
  return f;
}

const report = [];
let ok = true;
function control(name, got, want) {
  const good = Math.abs(got - want) <= 1e-9 * Math.max(1, Math.abs(want));
  ok = ok && good;
  report.push(`${name} ${got.toPrecision(12)} (want ${want})${good ? '' : ' WRONG'}`);
}
control('overlapping boxes', unionOf([box(0, 0, 0, 2, 2, 2), box(1, 0, 0, 3, 2, 2)]).volume, 12);
control('boxes sharing a face', unionOf([box(0, 0, 0, 2, 2, 2), box(2, 0, 0, 4, 2, 2)]).volume, 16);
{
  const n = 8, ra = 1, rb = 0.5, h = 3;
  const area = (r) => 0.5 * n * r * r * Math.sin(2 * Math.PI / n);
  const want = h / 3 * (area(ra) + area(rb) + Math.sqrt(area(ra) * area(rb)));
  control('octagonal frustum', unionOf([frustum(n, ra, rb, h)]).volume, want);
}

const request = JSON.parse(fs.readFileSync(0, 'utf8'));
const volumes = [], status = [];
for (const g of request.graphs || []) {
  try {
    const a = unionOf(g);
    volumes.push(a.status === 'NoError' ? a.volume : null);
    status.push(a.status);
  } catch (e) {
    volumes.push(null);
    status.push(String(e && e.message ? e.message : e));
  }
}
process.stdout.write(JSON.stringify({ controls: { ok, report: report.join('; ') }, volumes, status }) + '\n');
