// PathFinding.js side of bench/peers/run: AStarFinder with DiagonalMovement.OnlyWhenNoObstacles
// and the octile heuristic (8-connected, no corner cutting: the Moving AI rule) over every query
// of Moving AI .scen files. Only finder.findPath() is timed; the grid clone each query needs is
// made outside the timed region (in the peer's favour).
//
//   node pathfinding_js.js [--min-seconds S] MAP SCEN [MAP SCEN ...]
//
// Same output as astar_queries.hpp: "map <name> queries <n> passes <p> mean_ns <x> ..." and
// "len <name> <i> <length or -1>".
'use strict';
const fs = require('fs');
const path = require('path');
const PF = require('pathfinding');

function parseMap(file) {
  const lines = fs.readFileSync(file, 'utf8').split(/\r?\n/);
  let i = 0, width = 0, height = 0;
  for (; i < lines.length; ++i) {
    const l = lines[i].trim();
    if (l.startsWith('height')) height = parseInt(l.split(/\s+/)[1], 10);
    else if (l.startsWith('width')) width = parseInt(l.split(/\s+/)[1], 10);
    else if (l === 'map') { ++i; break; }
  }
  const matrix = [];
  for (let y = 0; y < height; ++y) {
    const row = lines[i + y];
    const r = new Array(width);
    for (let x = 0; x < width; ++x) {
      const c = row[x];
      r[x] = (c === '.' || c === 'G' || c === 'S') ? 0 : 1;
    }
    matrix.push(r);
  }
  return { width, height, matrix };
}

function parseScen(file) {
  const out = [];
  for (const line of fs.readFileSync(file, 'utf8').split(/\r?\n/)) {
    const f = line.split('\t');
    if (f.length < 9) continue;
    out.push({ sx: +f[4], sy: +f[5], gx: +f[6], gy: +f[7], opt: +f[8] });
  }
  return out;
}

function pathLength(p) {
  let len = 0;
  for (let i = 1; i < p.length; ++i) {
    const dx = Math.abs(p[i][0] - p[i - 1][0]), dy = Math.abs(p[i][1] - p[i - 1][1]);
    len += Math.sqrt(dx * dx + dy * dy);
  }
  return len;
}

const args = process.argv.slice(2);
let minSeconds = 0.3;
const files = [];
for (let i = 0; i < args.length; ++i) {
  if (args[i] === '--min-seconds') minSeconds = parseFloat(args[++i]);
  else files.push(args[i]);
}
const finder = new PF.AStarFinder({
  diagonalMovement: PF.DiagonalMovement.OnlyWhenNoObstacles,
  heuristic: PF.Heuristic.octile,
});
for (let f = 0; f < files.length; f += 2) {
  const m = parseMap(files[f]);
  const queries = parseScen(files[f + 1]);
  const base = new PF.Grid(m.width, m.height, m.matrix);
  const lengths = new Array(queries.length).fill(-1);
  let fail = 0;
  // Warm-up pass (JIT), also records the answers.
  queries.forEach((q, i) => {
    const p = finder.findPath(q.sx, q.sy, q.gx, q.gy, base.clone());
    if (p.length > 0) lengths[i] = pathLength(p); else ++fail;
  });
  let ns = 0n, passes = 0;
  while (passes === 0 || Number(ns) / 1e9 < minSeconds) {
    for (const q of queries) {
      const g = base.clone();  // outside the timed region
      const t0 = process.hrtime.bigint();
      finder.findPath(q.sx, q.sy, q.gx, q.gy, g);
      ns += process.hrtime.bigint() - t0;
    }
    ++passes;
  }
  const name = path.basename(files[f]).split('.')[0];
  console.log(`map ${name} queries ${queries.length} passes ${passes} mean_ns ${(Number(ns) / passes / queries.length).toFixed(1)} expansions -1 status_fail ${fail}`);
  lengths.forEach((l, i) => console.log(`len ${name} ${i} ${l.toFixed(6)}`));
}
