// bench/peers/startup.cjs: time to first frame of the fieldstar demo against PathFinding.js's visual
// demo, side by side in one headless Chromium. Run by bench/peers/startup (which builds the page,
// installs playwright-core and sets NODE_PATH); only runs when pointed at the peer:
//
//   node bench/peers/startup.cjs --pathfinding-visual DIR --site SITE [--site SITE2 ...] [--rounds N] [--warm]
//        [--encoding precompressed|identity] [--observer injected|external|both] [--poll-ms N] [--embed] [--guide]
//        [--out FILE.json] [--server scripts/lib/serve_site.py]
//
// Both pages are copied to a temporary folder and served from 127.0.0.1 by the same static server
// (scripts/lib/serve_site.py, python's http.server plus .br/.gz sidecars). --encoding precompressed
// (default) writes the sidecars for both copies with one rule (scripts/lib/precompress.cjs --dir:
// gzip -9 and brotli 11 of every .html .js .css .wasm .json .svg .data); identity serves every file
// as stored. Rounds are interleaved (the order alternates), each page load in a fresh browser
// context (cold HTTP and code cache); --warm also reloads each page once in its context. Several
// --site folders (builds of the demo to compare, named by their folder) join the same rounds.
//
// One definition for both: the time from navigation start (performance.timeOrigin) until the
// page's first content is in the document, ready for the next paint, seen by a MutationObserver
// installed before any page script:
//   fieldstar        the loading overlay is hidden: the page does that right after the app's first
//                    frame (the map) is drawn into the canvas (web/shell/index.html, fieldstarAttach)
//   PathFinding.js   the grid is complete: View.generateGrid has added every one of the
//                    gridSize[0] x gridSize[1] rects and the controller its start and end rects
//                    (visual/js/view.js, controller.js: 64 x 36 + 2 in its demo)
// plus "painted": the first animation frame that starts after that moment.
//
// --observer external (or both: each page loaded once per observer and round) installs nothing in
// the pages: the benchmark polls each page from outside every POLL_MS (--poll-ms, default 20) with page.evaluate() and
// takes the page's clock at the first poll that sees the content: for PathFinding.js the same
// complete grid; for fieldstar "ready" (window.fieldstar set, which happens with fieldstarReady's
// resolution) and "two frames" (ready and state().frames >= 2). --embed adds a page holding one
// <fieldstar-view> (embed-one.html, written into the site's copy; ready = the element's `ready`
// resolved, seen through the page's own handler) and --guide the guide (explained/, its first
// view's `ready`, as guide.js records it): both measured by the external observer only.
'use strict';

const fs = require('fs');
const os = require('os');
const path = require('path');
const { spawn, spawnSync } = require('child_process');
const { chromium } = require('playwright-core');

const launchArgs = ['--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--ignore-gpu-blocklist', '--no-sandbox',
  '--disable-background-networking', '--disable-component-update', '--disable-sync', '--disable-quic',
  '--no-first-run'];
const PAGE_TIMEOUT_MS = 120000;  // one page load on a loaded 2-core machine stays well under this
let POLL_MS = 20;                // the external observer's interval (--poll-ms)

// The page with one embed, written into the site's copy for --embed (a docs page would do this).
const EMBED_PAGE = `<!doctype html>
<meta charset="utf-8"><meta name="viewport" content="width=device-width, initial-scale=1"><link rel="icon" href="data:,">
<title>one fieldstar-view</title>
<script type="module">
  import './fieldstar-view.js';
  document.querySelector('fieldstar-view').ready.then((api) => { window.viewApi = api; });
</script>
<p>A documentation page with one view.</p>
<fieldstar-view src="index.html" scenario="case2" algo="hybrid" ui="minimal" style="width:720px;height:480px"></fieldstar-view>`;

function usage(message) {
  if (message) console.error(`bench/peers/startup.cjs: ${message}`);
  console.error('usage: node bench/peers/startup.cjs --pathfinding-visual DIR --site SITE [--rounds N] [--warm] ' +
                '[--encoding precompressed|identity] [--out FILE.json]');
  process.exit(2);
}

function parseArgs(argv) {
  const root = path.resolve(__dirname, '..', '..');
  const a = { rounds: 10, warm: false, encoding: 'precompressed', out: '', peer: '', sites: [], observer: 'injected',
              embed: false, guide: false,
              server: path.join(root, 'scripts', 'lib', 'serve_site.py'),
              precompress: path.join(root, 'scripts', 'lib', 'precompress.cjs') };
  for (let i = 0; i < argv.length; i++) {
    const need = () => { if (i + 1 >= argv.length) usage(`${argv[i]} needs a value`); return argv[++i]; };
    switch (argv[i]) {
      case '--pathfinding-visual': a.peer = need(); break;
      case '--site': a.sites.push(need()); break;
      case '--rounds': a.rounds = Number(need()); break;
      case '--warm': a.warm = true; break;
      case '--observer': a.observer = need(); break;
      case '--embed': a.embed = true; break;
      case '--guide': a.guide = true; break;
      case '--poll-ms': POLL_MS = Number(need()); break;
      case '--encoding': a.encoding = need(); break;
      case '--out': a.out = need(); break;
      case '--server': a.server = need(); break;
      default: usage(`unknown option '${argv[i]}'`);
    }
  }
  if (!a.peer) usage('--pathfinding-visual DIR is required (PathFinding.js\'s visual/ folder)');
  if (!fs.existsSync(path.join(a.peer, 'index.html')) || !fs.existsSync(path.join(a.peer, 'js', 'view.js')))
    usage(`'${a.peer}' is not PathFinding.js's visual/ folder (no index.html and js/view.js)`);
  if (a.sites.length === 0) usage('--site SITE is required (the built demo)');
  for (const site of a.sites)
    if (!fs.existsSync(path.join(site, 'index.html')) || !fs.existsSync(path.join(site, 'fieldstar.wasm')))
      usage(`--site '${site}' holds no built demo (index.html, fieldstar.wasm)`);
  if (!Number.isInteger(a.rounds) || a.rounds < 1 || a.rounds > 1000) usage(`--rounds must be 1..1000, not ${a.rounds}`);
  if (a.encoding !== 'precompressed' && a.encoding !== 'identity') usage(`--encoding must be precompressed or identity`);
  if (!(POLL_MS >= 1 && POLL_MS <= 5000)) usage(`--poll-ms must be 1..5000, not ${POLL_MS}`);
  if (!['injected', 'external', 'both'].includes(a.observer)) usage(`--observer must be injected, external or both, not ${a.observer}`);
  return a;
}

// A copy of a page's folder (sidecars removed, then written by one rule when precompressed).
function stage(src, dest, encoding, precompress) {
  fs.cpSync(src, dest, { recursive: true, filter: (p) => !/\.(gz|br)$/.test(p) });
  if (encoding === 'precompressed') {
    const r = spawnSync(process.execPath, [precompress, '--dir', dest], { encoding: 'utf8' });
    if (r.status !== 0) throw new Error(`precompress.cjs failed: ${r.stderr}`);
  }
}

function folderBytes(dir, suffix) {
  let total = 0;
  for (const e of fs.readdirSync(dir, { withFileTypes: true })) {
    const p = path.join(dir, e.name);
    if (e.isDirectory()) total += folderBytes(p, suffix);
    else if (suffix ? e.name.endsWith(suffix) : !/\.(gz|br)$/.test(e.name)) total += fs.statSync(p).size;
  }
  return total;
}

function startServer(script, dir, identity) {
  return new Promise((resolve, reject) => {
    const args = [script, '--directory', dir, '--port', '0'];
    if (identity) args.push('--identity');
    const child = spawn('python3', args, { stdio: ['ignore', 'pipe', 'inherit'] });
    let buffered = '';
    const timer = setTimeout(() => reject(new Error('the static server did not start in 20 s')), 20000);
    child.stdout.on('data', (d) => {
      buffered += d;
      const m = /on (http:\/\/127\.0\.0\.1:\d+\/)/.exec(buffered);
      if (m) { clearTimeout(timer); resolve({ child, url: m[1] }); }
    });
    child.on('exit', (code) => { clearTimeout(timer); reject(new Error(`the static server exited (${code})`)); });
  });
}

// Installed before any page script: the same observer on both pages (see the header).
const PROBE = () => {
  const probe = { content_ms: null, painted_ms: null, first_rect_ms: null };
  window.__startupProbe = probe;
  function contentShown() {
    const overlay = document.getElementById('overlay');
    if (overlay && document.getElementById('canvas')) return getComputedStyle(overlay).display === 'none';
    const area = document.getElementById('draw_area');
    const size = window.Controller && window.Controller.gridSize;
    if (!area || !size) return false;
    const rects = area.getElementsByTagName('rect').length;
    if (rects > 0 && probe.first_rect_ms === null) probe.first_rect_ms = performance.now();  // the grid's first row
    return rects >= size[0] * size[1] + 2;
  }
  const observer = new MutationObserver(() => {
    if (probe.content_ms !== null || !contentShown()) return;
    probe.content_ms = performance.now();
    observer.disconnect();
    requestAnimationFrame(() => { probe.painted_ms = performance.now(); });
  });
  observer.observe(document, { childList: true, subtree: true, attributes: true, attributeFilter: ['style', 'class'] });
};

async function measure(page, url, name) {
  const errors = [];
  const onError = (e) => errors.push(String(e));
  page.on('pageerror', onError);
  await page.goto(url, { waitUntil: 'commit', timeout: PAGE_TIMEOUT_MS });
  await page.waitForFunction(() => window.__startupProbe && window.__startupProbe.painted_ms !== null,
                             null, { timeout: PAGE_TIMEOUT_MS, polling: 50 });
  const r = await page.evaluate(() => {
    const res = performance.getEntriesByType('resource');
    const nav = performance.getEntriesByType('navigation')[0];
    const wasm = res.find((e) => /\.wasm$/.test(e.name));
    return {
      content_ms: window.__startupProbe.content_ms,
      painted_ms: window.__startupProbe.painted_ms,
      first_rect_ms: window.__startupProbe.first_rect_ms,
      requests: res.length + 1,
      transfer_bytes: res.reduce((s, e) => s + e.transferSize, nav ? nav.transferSize : 0),
      wasm_transfer_bytes: wasm ? wasm.transferSize : null,
      fieldstar: window.fieldstarTiming ? Object.assign({}, window.fieldstarTiming) : null,
    };
  });
  page.off('pageerror', onError);
  if (errors.length) throw new Error(`${name}: page error: ${errors[0]}`);
  return r;
}

// The external observer: nothing installed; polled from outside (see the header).
const POLL = async () => {
  const now = performance.now();
  const size = window.Controller && window.Controller.gridSize;
  const area = document.getElementById('draw_area');
  if (area && size) {
    const rects = area.getElementsByTagName('rect').length;
    return { now, rects, content: rects >= size[0] * size[1] + 2 };
  }
  if (window.fieldstar) return { now, ready: true, frames: window.fieldstar.state().frames };
  if (window.viewApi) return { now, ready: true, frames: (await window.viewApi.state()).frames };
  const guide = window.fieldstarGuide;
  if (guide && guide.views.field && guide.views.field.ready_ms !== null) {
    const api = await document.querySelector('fieldstar-view').ready;
    return { now, ready: true, frames: (await api.state()).frames };
  }
  return { now };
};

const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

async function measureExternal(page, url, name) {
  const errors = [];
  const onError = (e) => errors.push(String(e));
  page.on('pageerror', onError);
  await page.goto(url, { waitUntil: 'commit', timeout: PAGE_TIMEOUT_MS });
  const r = { content_ms: null, ready_ms: null, two_frames_ms: null, polls: 0 };
  const t0 = Date.now();
  while (Date.now() - t0 < PAGE_TIMEOUT_MS && r.content_ms === null && r.two_frames_ms === null) {
    const seen = await page.evaluate(POLL).catch(() => null);  // null between documents
    r.polls += 1;
    if (seen && seen.content) r.content_ms = seen.now;
    if (seen && seen.rects > 0 && r.first_rect_ms === undefined) r.first_rect_ms = seen.now;
    if (seen && seen.ready && r.ready_ms === null) r.ready_ms = seen.now;
    if (seen && seen.ready && seen.frames >= 2) r.two_frames_ms = seen.now;
    await sleep(POLL_MS);
  }
  // The page's own marks, to see how late the poll saw what the page had done (top-level pages).
  r.fieldstar = await page.evaluate(() => (window.fieldstarTiming ? Object.assign({}, window.fieldstarTiming) : null)).catch(() => null);
  page.off('pageerror', onError);
  if (errors.length) throw new Error(`${name}: page error: ${errors[0]}`);
  // What counts as the first content: PathFinding.js's grid; ours ready with two frames drawn.
  if (r.content_ms === null) r.content_ms = r.two_frames_ms;
  if (r.content_ms === null) throw new Error(`${name}: no content within ${PAGE_TIMEOUT_MS / 1000} s`);
  return r;
}

function stats(xs) {
  const s = xs.filter((x) => typeof x === 'number').sort((a, b) => a - b);
  const mid = s.length >> 1;
  return { min: s[0], median: s.length % 2 ? s[mid] : (s[mid - 1] + s[mid]) / 2, max: s[s.length - 1] };
}

// The pages to load: the demo's sites, the embed and guide pages, the peer; each with its observers.
function pagesOf(a, tmp) {
  const PEER = 'PathFinding.js';
  const observers = a.observer === 'both' ? ['injected', 'external'] : [a.observer];
  const pages = a.sites.map((site, i) => {
    const name = a.sites.length === 1 ? 'fieldstar' : `fieldstar:${path.basename(path.resolve(site))}`;
    return { name, ours: true, src: site, dir: path.join(tmp, `fieldstar-${i}`), path: '', observers };
  });
  const first = pages[0];
  if (a.embed) pages.push({ name: 'one <fieldstar-view>', ours: true, shares: first, path: 'embed-one.html', observers: ['external'] });
  if (a.guide) pages.push({ name: 'guide, first view', ours: true, shares: first, path: 'explained/', observers: ['external'] });
  pages.push({ name: PEER, ours: false, src: a.peer, dir: path.join(tmp, 'pathfinding-visual'), path: '', observers });
  return { pages, PEER, observers };
}

async function loadOnce(browser, p, observer, warm) {
  const context = await browser.newContext({ viewport: { width: 1280, height: 720 } });
  if (observer === 'injected') await context.addInitScript(PROBE);
  const page = await context.newPage();
  const measureWith = observer === 'injected' ? measure : measureExternal;
  const out = { cold: await measureWith(page, p.url, p.name) };
  if (warm) {
    await page.goto('about:blank');
    out.warm = await measureWith(page, p.url, p.name);
  }
  await context.close();
  return out;
}

function report(a, pages, PEER, load0, load1) {
  const modes = a.warm ? ['cold', 'warm'] : ['cold'];
  const summary = { encoding: a.encoding, rounds: a.rounds, load_before: load0, load_after: load1, pages: {}, ratios: {} };
  console.log('');
  const width = Math.max(22, ...pages.map((p) => p.name.length));
  console.log(`${'page'.padEnd(width)} observer mode  first content ms (min / median / max)   ready ms (min / median)`);
  for (const p of pages) {
    summary.pages[p.name] = { site_bytes: p.bytes, site_br_bytes: p.brBytes };
    for (const [key, samples] of Object.entries(p.samples)) {
      const [observer, mode] = key.split(' ');
      const c = stats(samples.map((x) => x.content_ms));
      const ready = stats(samples.map((x) => (observer === 'injected' ? x.painted_ms : x.ready_ms)));
      summary.pages[p.name][key] = { content: c, ready, samples };
      console.log(`${p.name.padEnd(width)} ${observer.padEnd(8)} ${mode.padEnd(5)} ${c.min.toFixed(0).padStart(8)} / ${c.median.toFixed(0).padStart(6)} / ${c.max.toFixed(0).padStart(6)}` +
                  `${''.padEnd(19)}${ready.min !== undefined ? `${ready.min.toFixed(0).padStart(6)} / ${ready.median.toFixed(0).padStart(6)}` : ''}` +
                  (observer === 'injected' ? '   (ready column: painted)' : ''));
    }
  }
  for (const p of pages.filter((q) => q.ours)) {
    for (const key of Object.keys(p.samples)) {
      const [observer, mode] = key.split(' ');
      const peer = summary.pages[PEER][`${observer} ${mode}`] || summary.pages[PEER][`external ${mode}`];
      if (!peer) continue;
      const ours = summary.pages[p.name][key];
      const ratio = { min: ours.content.min / peer.content.min, median: ours.content.median / peer.content.median };
      if (observer === 'external') ratio.ready = { min: ours.ready.min / peer.content.min, median: ours.ready.median / peer.content.median };
      summary.ratios[`${p.name} ${key}`] = ratio;
      console.log(`${p.name} / ${PEER} (${key}): min ${ratio.min.toFixed(2)}, median ${ratio.median.toFixed(2)}` +
                  (ratio.ready ? `; ready alone: min ${ratio.ready.min.toFixed(2)}, median ${ratio.ready.median.toFixed(2)}` : '') +
                  ' (< 1: fieldstar shows its first frame sooner)');
    }
  }
  const peer = pages.find((q) => !q.ours);
  for (const [key, samples] of Object.entries(peer.samples)) {
    // PathFinding.js builds its grid a row per task: from its first rect to the whole grid.
    const build = samples.filter((x) => typeof x.first_rect_ms === 'number').map((x) => x.content_ms - x.first_rect_ms);
    const first = stats(samples.map((x) => x.first_rect_ms));
    if (build.length) {
      const b = stats(build);
      console.log(`${PEER} ${key}: first rect at ${first.min.toFixed(0)} / ${first.median.toFixed(0)} ms, the grid complete ` +
                  `${b.min.toFixed(0)} / ${b.median.toFixed(0)} / ${b.max.toFixed(0)} ms later (min / median / max)`);
    }
  }
  for (const p of pages.filter((q) => q.ours && q.samples['external cold'])) {
    // How long after the page's first frame (and its ready) the outside poll saw it.
    const lag = p.samples['external cold'].filter((x) => x.fieldstar && x.fieldstar.first_frame_ms !== null)
      .map((x) => x.ready_ms - x.fieldstar.first_frame_ms);
    if (lag.length) {
      const l = stats(lag);
      console.log(`${p.name} external: the poll saw ready ${l.min.toFixed(0)} / ${l.median.toFixed(0)} / ${l.max.toFixed(0)} ms ` +
                  '(min / median / max) after the page\'s first_frame_ms mark');
    }
  }
  for (const p of pages.filter((q) => q.ours && q.samples['injected cold'])) {
    const ft = p.samples['injected cold'].map((x) => x.fieldstar).filter(Boolean);
    // Every mark the page recorded (web/shell/index.html, web/main_wasm.cpp), in time order.
    const keys = ft.length ? Object.keys(ft[0]).filter((k) => /_ms$/.test(k) && ft.every((t) => typeof t[k] === 'number')) : [];
    keys.sort((x, y) => stats(ft.map((t) => t[x])).median - stats(ft.map((t) => t[y])).median);
    if (ft.length) {
      console.log(`${p.name} cold, window.fieldstarTiming medians: ` +
                  keys.map((k) => `${k} ${stats(ft.map((t) => t[k])).median.toFixed(0)}`).join(', '));
    }
  }
  console.log(`load average after: ${load1.map((x) => x.toFixed(2)).join(' ')}`);
  if (a.out) fs.writeFileSync(a.out, JSON.stringify(summary, null, 2) + '\n');
}

async function main() {
  const a = parseArgs(process.argv.slice(2));
  const tmp = fs.mkdtempSync(path.join(os.tmpdir(), 'fieldstar-startup-'));
  const servers = [];
  let browser;
  try {
    const { pages, PEER } = pagesOf(a, tmp);
    for (const p of pages) {
      p.samples = {};
      if (p.shares) {  // a page of the first site's copy, served by its server
        p.url = p.shares.url + p.path;
        continue;
      }
      stage(p.src, p.dir, a.encoding, a.precompress);
      if (p === pages[0] && a.embed) {
        const file = path.join(p.dir, 'embed-one.html');
        fs.writeFileSync(file, EMBED_PAGE);
        if (a.encoding === 'precompressed') spawnSync(process.execPath, [a.precompress, file]);  // its sidecars, by the same rule
      }
      p.bytes = folderBytes(p.dir, '');
      p.brBytes = folderBytes(p.dir, '.br');
      const srv = await startServer(a.server, p.dir, a.encoding === 'identity');
      servers.push(srv.child);
      p.url = srv.url + p.path;
    }
    const load0 = os.loadavg();
    console.log(`machine: ${os.cpus().length} cores, ${os.cpus()[0].model.trim()}, load average ${load0.map((x) => x.toFixed(2)).join(' ')}`);
    console.log(`server: scripts/lib/serve_site.py on 127.0.0.1, encoding ${a.encoding}` +
                (a.encoding === 'precompressed' ? ' (.br sidecars of both sites, brotli 11, chosen by Accept-Encoding)' : ''));
    console.log(`observer: ${a.observer}${a.observer !== 'injected' ? ` (external: page.evaluate() every ${POLL_MS} ms)` : ''}`);
    browser = await chromium.launch({ executablePath: '/usr/bin/chromium', args: launchArgs, headless: true });
    const loads = pages.flatMap((p) => p.observers.map((o) => ({ p, o })));
    for (let round = 0; round < a.rounds; round++) {
      // Rotate the order, so no page is always first (or always right after another).
      const order = loads.map((_, i) => loads[(i + round) % loads.length]);
      const line = [];
      for (const { p, o } of order) {
        const r = await loadOnce(browser, p, o, a.warm);
        for (const mode of Object.keys(r)) (p.samples[`${o} ${mode}`] = p.samples[`${o} ${mode}`] || []).push(r[mode]);
        line.push(`${p.name} ${o} ${r.cold.content_ms.toFixed(0)} ms`);
      }
      console.log(`round ${round + 1}/${a.rounds}: ${line.join(', ')}`);
    }
    report(a, pages, PEER, load0, os.loadavg());
  } finally {
    if (browser) await browser.close();
    for (const s of servers) s.kill();
    fs.rmSync(tmp, { recursive: true, force: true });
  }
}

main().catch((e) => { console.error(`bench/peers/startup.cjs: ${e.message}`); process.exit(1); });
