// manifold_oracle.mjs: an outside oracle for the tests, Manifold (npm manifold-3d, pinned in
// package.json). It reads STL files, welds vertices that share exact coordinates (STL stores
// none shared) and answers, per request, whether each mesh is a valid manifold, its volume and
// genus, and the volume of the boolean intersection of two meshes.
// Usage: node manifold_oracle.mjs < requests.json   (tests/cli/oracle.py drives it)
//   requests: [{"volume": "a.stl"} | {"intersect": ["a.stl", "b.stl"]}, ...]
//   answers, one JSON array on stdout, in order:
//     {"file", "status", "volume", "genus", "triangles"} | {"files", "status", "volume"}
// A file that cannot be read or turned into a manifold answers with its status (not NoError),
// never an exception, so the caller sees which one failed.
import fs from 'node:fs';
import Module from 'manifold-3d';

function readStl(path) {
  const buf = fs.readFileSync(path);
  const head = buf.subarray(0, Math.min(buf.length, 512)).toString('latin1');
  let coords = [];
  const binarySize = buf.length >= 84 ? 84 + 50 * buf.readUInt32LE(80) : -1;
  if (binarySize === buf.length) {
    const n = buf.readUInt32LE(80);
    coords = new Float32Array(n * 9);
    for (let i = 0; i < n; i++)
      for (let k = 0; k < 9; k++) coords[i * 9 + k] = buf.readFloatLE(84 + 50 * i + 12 + 4 * k);
  } else if (/^\s*solid/.test(head)) {
    const m = buf.toString('latin1').match(/vertex\s+\S+\s+\S+\s+\S+/g) || [];
    coords = new Float32Array(m.length * 3);
    m.forEach((line, i) => line.split(/\s+/).slice(1, 4).forEach((x, k) => { coords[i * 3 + k] = Math.fround(Number(x)); }));
  } else {
    throw new Error('not an STL file');
  }
  // Weld by exact position: gmlrun's STL writer and the tests' own writers emit each shared
  // vertex with bit-identical coordinates. The corners' bits (-0 made +0) go in an open-addressing
  // table: string keys in a Map took 8 s of a 2 M-triangle half's 24.
  for (let i = 0; i < coords.length; i++) coords[i] += 0;
  const bits = new Uint32Array(coords.buffer, coords.byteOffset, coords.length);
  const corners = coords.length / 3;
  let size = 1;
  while (size < 2 * corners) size *= 2;
  const table = new Int32Array(size).fill(-1);
  const pos = new Float32Array(coords.length);
  const posBits = new Uint32Array(pos.buffer);
  const tri = new Uint32Array(corners);
  let verts = 0;
  for (let v = 0; v < corners; v++) {
    const x = bits[3 * v], y = bits[3 * v + 1], z = bits[3 * v + 2];
    let h = (Math.imul(x, 0x9e3779b1) ^ Math.imul(y, 0x85ebca77) ^ Math.imul(z, 0xc2b2ae3d)) >>> 0;
    h = (h ^ (h >>> 15)) & (size - 1);
    for (;;) {
      const id = table[h];
      if (id < 0) {
        table[h] = verts;
        pos[3 * verts] = coords[3 * v]; pos[3 * verts + 1] = coords[3 * v + 1]; pos[3 * verts + 2] = coords[3 * v + 2];
        tri[v] = verts++;
        break;
      }
      if (posBits[3 * id] === x && posBits[3 * id + 1] === y && posBits[3 * id + 2] === z) { tri[v] = id; break; }
      h = (h + 1) & (size - 1);
    }
  }
  return { numProp: 3, vertProperties: pos.slice(0, 3 * verts), triVerts: tri };
}

const wasm = await Module();
wasm.setup();
const { Manifold, Mesh } = wasm;
const cache = new Map();

function load(path) {
  if (cache.has(path)) return cache.get(path);
  let entry;
  try {
    const m = readStl(path);
    const man = new Manifold(new Mesh(m));
    entry = { man, status: man.status(), triangles: m.triVerts.length / 3 };
  } catch (e) {
    entry = { man: null, status: String(e && e.message ? e.message : e), triangles: 0 };
  }
  cache.set(path, entry);
  return entry;
}

const requests = JSON.parse(fs.readFileSync(0, 'utf8'));
const answers = [];
for (const r of requests) {
  if (r.volume !== undefined) {
    const e = load(r.volume);
    const ok = e.status === 'NoError';
    answers.push({ file: r.volume, status: e.status, triangles: e.triangles,
                   volume: ok ? e.man.volume() : null, genus: ok ? e.man.genus() : null });
  } else if (r.intersect !== undefined) {
    const [a, b] = r.intersect.map(load);
    if (a.status !== 'NoError' || b.status !== 'NoError') {
      answers.push({ files: r.intersect, status: 'input: ' + a.status + ' / ' + b.status, volume: null });
      continue;
    }
    const x = Manifold.intersection(a.man, b.man);
    answers.push({ files: r.intersect, status: x.status(), volume: x.volume() });
  } else {
    answers.push({ status: 'unknown request ' + JSON.stringify(r) });
  }
}
process.stdout.write(JSON.stringify(answers) + '\n');
