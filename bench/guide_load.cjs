// bench/guide_load.cjs: how heavy the explorable guide (explained/) is against one embed alone, in
// one headless Chromium (Debian's, SwiftShader). Run by bench/guide (which builds the site, installs
// playwright-core and sets NODE_PATH):
//
//   node bench/guide_load.cjs --site SITE [--site SITE2 ...] [--rounds N] [--out FILE.json]
//
// Several --site folders (variants of the build) are measured in the same rounds.
//
// Each round, in rotating order, each in a fresh browser (so its processes are its own):
//   one      a page with one <fieldstar-view> (the guide's first view's attributes);
//   guide    the guide, scrolled by one viewport height per second (a fast reader) to the bottom.
// Measured (page clock, ms from navigation start): each view's `ready` (guide.js records it;
// the one-view page records it the same way), so the first view ready and all views ready; for each
// view the time from the moment its element entered the start margin (its iframe was made) to
// ready, and from its page's script to its wasm instantiated (the view's own fieldstarTiming:
// download or the element's shared module, compile, instantiate; how much the views after the
// first save; `wasm_shared` says which path ran). Memory, once every view is ready and
// 3 s later: the proportional set size (PSS, /proc/PID/smaps_rollup) summed over the browser's
// processes, with about:blank's in a fresh browser as the baseline; and the wasm memories of the
// views (their HEAPU8 sizes). The machine is shared: compare within a round, take minima/medians.
'use strict';

const fs = require('fs');
const os = require('os');
const path = require('path');
const { serveSite } = require(path.join(__dirname, '..', 'scripts', 'lib', 'serve_site.cjs'));
const { chromium } = require('playwright-core');

const launchArgs = ['--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--ignore-gpu-blocklist', '--no-sandbox',
  '--disable-background-networking', '--disable-component-update', '--disable-sync', '--disable-quic', '--no-first-run'];
const TIMEOUT_MS = 180000;  // one page, every view ready, on a loaded 2-core machine
const VIEWPORT = { width: 1000, height: 800 };
const ONE_PAGE = `<!doctype html>
<meta charset="utf-8"><link rel="icon" href="data:,"><title>one view</title>
<script type="module">
  import './fieldstar-view.js';
  const view = document.querySelector('fieldstar-view');
  window.fieldstarGuide = { views: { field: { ready_ms: null } } };
  view.ready.then(() => { window.fieldstarGuide.views.field.ready_ms = performance.now(); });
</script>
<fieldstar-view data-figure="field" src="index.html" scenario="case1" algo="apf" ui="minimal" speed="3"
                layers="total,arrows,path,markers,legend" style="display:block;width:736px;height:607px"></fieldstar-view>`;

function parseArgs(argv) {
  const a = { sites: [], rounds: 3, out: '' };
  for (let i = 0; i < argv.length; i++) {
    const need = () => { if (i + 1 >= argv.length) throw new Error(`${argv[i]} needs a value`); return argv[++i]; };
    if (argv[i] === '--site') a.sites.push(need());
    else if (argv[i] === '--rounds') a.rounds = Number(need());
    else if (argv[i] === '--out') a.out = need();
    else throw new Error(`unknown option '${argv[i]}'`);
  }
  if (!a.sites.length) throw new Error('--site SITE is required');
  for (const site of a.sites)
    if (!fs.existsSync(path.join(site, 'explained', 'index.html'))) throw new Error(`--site '${site}' holds no guide (explained/index.html)`);
  if (!Number.isInteger(a.rounds) || a.rounds < 1 || a.rounds > 100) throw new Error('--rounds must be 1..100');
  return a;
}

// PSS [kB] summed over the Chromium processes this benchmark started (children of this node
// process running chromium, and their descendants; Linux /proc).
function browserPss() {
  let total = 0, processes = 0;
  for (const d of fs.readdirSync('/proc')) {
    if (!/^\d+$/.test(d)) continue;
    try {
      const stat = fs.readFileSync(`/proc/${d}/stat`, 'utf8');
      const ppid = Number(stat.slice(stat.lastIndexOf(')') + 2).split(' ')[1]);
      if (ppid !== process.pid || !fs.readFileSync(`/proc/${d}/cmdline`, 'utf8').includes('chromium')) continue;
      const t = pssTree(Number(d));
      total += t.pss_kb;
      processes += t.processes;
    } catch (e) { /* gone */ }
  }
  return { pss_kb: total, processes };
}

// PSS [kB] summed over a process and its descendants (Linux /proc).
function pssTree(rootPid) {
  const children = {};
  for (const d of fs.readdirSync('/proc')) {
    if (!/^\d+$/.test(d)) continue;
    try {
      const stat = fs.readFileSync(`/proc/${d}/stat`, 'utf8');
      const ppid = Number(stat.slice(stat.lastIndexOf(')') + 2).split(' ')[1]);
      (children[ppid] = children[ppid] || []).push(Number(d));
    } catch (e) { /* gone */ }
  }
  let total = 0, count = 0;
  const visit = (pid) => {
    try {
      const m = /^Pss:\s+(\d+) kB/m.exec(fs.readFileSync(`/proc/${pid}/smaps_rollup`, 'utf8'));
      if (m) { total += Number(m[1]); count += 1; }
    } catch (e) { /* gone */ }
    for (const c of children[pid] || []) visit(c);
  };
  visit(rootPid);
  return { pss_kb: total, processes: count };
}

const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

// Per view: ready time, when its iframe appeared, and its wasm script to wasm ready.
async function viewFigures(page) {
  return page.evaluate(() => [...document.querySelectorAll('fieldstar-view[data-figure]')].map((v) => {
    const name = v.dataset.figure, f = v.querySelector('iframe');
    const entry = window.fieldstarGuide.views[name];
    const out = { name, ready_ms: entry.ready_ms, started_ms: v.__startedAt || null };
    if (f && f.contentWindow && f.contentWindow.fieldstarTiming) {
      const w = f.contentWindow, off = w.performance.timeOrigin - performance.timeOrigin;
      const t = w.fieldstarTiming, wasm = w.performance.getEntriesByType('resource').find((e) => /\.wasm$/.test(e.name));
      out.frame_origin_ms = off;
      // From the page's script to the wasm instantiated: download (or the shared module) and compile.
      out.wasm_wait_ms = t.wasm_ready_ms !== null ? t.wasm_ready_ms - t.script_start_ms : null;
      out.wasm_shared = !!t.wasm_shared;
      out.wasm_transfer_bytes = wasm ? wasm.transferSize : null;
      out.heap_bytes = w.Module && w.Module.HEAPU8 ? w.Module.HEAPU8.length : null;
      out.first_frame_ms = t.first_frame_ms !== null ? t.first_frame_ms + off : null;
    }
    return out;
  }));
}

async function loadPage(url, scroll) {
  const browser = await chromium.launch({ executablePath: '/usr/bin/chromium', args: launchArgs, headless: true });
  try {
    const page = await browser.newPage({ viewport: VIEWPORT });
    // When each element makes its iframe (the lazy start), seen by the page's own DOM.
    await page.addInitScript(() => {
      new MutationObserver((records) => {
        for (const r of records) for (const n of r.addedNodes)
          if (n.tagName === 'IFRAME' && n.parentElement && n.parentElement.tagName === 'FIELDSTAR-VIEW') n.parentElement.__startedAt = performance.now();
      }).observe(document, { childList: true, subtree: true });
    });
    const errors = [];
    page.on('pageerror', (e) => errors.push(e.message));
    await page.goto(url, { waitUntil: 'load' });
    const t0 = Date.now();
    for (;;) {
      const views = await page.evaluate(() => Object.values(window.fieldstarGuide ? window.fieldstarGuide.views : {}));
      if (views.length && views.every((v) => v.ready_ms !== null)) break;
      if (Date.now() - t0 > TIMEOUT_MS) throw new Error(`${url}: not every view ready in ${TIMEOUT_MS / 1000} s`);
      if (scroll) await page.evaluate(() => window.scrollBy(0, window.innerHeight));
      await sleep(scroll ? 1000 : 100);
    }
    const views = await viewFigures(page);
    const memReady = browserPss();
    await sleep(3000);
    const memLater = browserPss();
    if (errors.length) throw new Error(`${url}: page error: ${errors[0]}`);
    return { views, mem_ready: memReady, mem_3s: memLater };
  } finally {
    await browser.close();
  }
}

async function blankMemory() {
  const browser = await chromium.launch({ executablePath: '/usr/bin/chromium', args: launchArgs, headless: true });
  try {
    const page = await browser.newPage({ viewport: VIEWPORT });
    await page.goto('about:blank');
    await sleep(2000);
    return browserPss();
  } finally {
    await browser.close();
  }
}

function median(xs) {
  const s = xs.filter((x) => typeof x === 'number').sort((p, q) => p - q);
  return s.length ? (s.length % 2 ? s[s.length >> 1] : (s[s.length / 2 - 1] + s[s.length / 2]) / 2) : null;
}

function roundLine(label, r) {
  const first = r.guide.views[0], last = Math.max(...r.guide.views.map((v) => v.ready_ms));
  const lag = r.guide.views.map((v) => v.ready_ms - v.started_ms);
  const shared = r.guide.views.filter((v) => v.wasm_shared).length;
  return `${label}: one view ready ${r.one.views[0].ready_ms.toFixed(0)} ms; guide first view ${first.ready_ms.toFixed(0)} ms, ` +
    `all ${r.guide.views.length} ready ${last.toFixed(0)} ms (scrolling a screen a second), start-to-ready per view ` +
    `${lag.map((x) => x.toFixed(0)).join(' ')} ms; script to wasm ready ` +
    `${r.guide.views.map((v) => (v.wasm_wait_ms === null ? '-' : v.wasm_wait_ms.toFixed(0))).join(' ')} ms ` +
    `(${shared} shared; one view: ${r.one.views[0].wasm_wait_ms.toFixed(0)}); PSS one view ${(r.one.mem_3s.pss_kb / 1024).toFixed(0)} MB, ` +
    `guide ${(r.guide.mem_3s.pss_kb / 1024).toFixed(0)} MB (at all ready ${(r.guide.mem_ready.pss_kb / 1024).toFixed(0)}); wasm memories ` +
    `${r.guide.views.map((v) => (v.heap_bytes / 1048576).toFixed(0)).join('+')} MB`;
}

function summaryOf(rows) {
  const m = (f) => median(rows.map(f));
  return {
    one_view_ready_ms: m((r) => r.one.views[0].ready_ms),
    guide_first_ready_ms: m((r) => r.guide.views[0].ready_ms),
    guide_all_ready_ms: m((r) => Math.max(...r.guide.views.map((v) => v.ready_ms))),
    start_to_ready_first_ms: m((r) => r.guide.views[0].ready_ms - r.guide.views[0].started_ms),
    start_to_ready_later_ms: median(rows.flatMap((r) => r.guide.views.slice(1).map((v) => v.ready_ms - v.started_ms))),
    wasm_wait_first_ms: m((r) => r.guide.views[0].wasm_wait_ms),
    wasm_wait_later_ms: median(rows.flatMap((r) => r.guide.views.slice(1).map((v) => v.wasm_wait_ms))),
    wasm_wait_one_ms: m((r) => r.one.views[0].wasm_wait_ms),
    pss_blank_mb: m((r) => r.blank.pss_kb) / 1024,
    pss_one_mb: m((r) => r.one.mem_3s.pss_kb) / 1024,
    pss_guide_mb: m((r) => r.guide.mem_3s.pss_kb) / 1024,
    views: rows[0].guide.views.length,
  };
}

async function main() {
  const a = parseArgs(process.argv.slice(2));
  const variants = [];
  const rows = {};
  try {
    for (const [i, site] of a.sites.entries()) {
      const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'fieldstar-guide-'));
      fs.cpSync(site, dir, { recursive: true });
      fs.writeFileSync(path.join(dir, 'one-view.html'), ONE_PAGE);
      const label = a.sites.length === 1 ? 'site' : `${i + 1}:${path.basename(path.resolve(site))}`;
      variants.push({ label, dir, server: await serveSite(dir) });
      rows[label] = [];
    }
    console.log(`machine: ${os.cpus().length} cores, load average ${os.loadavg().map((x) => x.toFixed(2)).join(' ')}`);
    for (let round = 0; round < a.rounds; ++round) {
      const blank = await blankMemory();
      const order = round % 2 ? variants.slice().reverse() : variants;
      for (const v of order) {
        const r = { blank };
        for (const what of round % 2 ? ['guide', 'one'] : ['one', 'guide'])
          r[what] = await loadPage(v.server.url + (what === 'one' ? 'one-view.html' : 'explained/'), what === 'guide');
        rows[v.label].push(r);
        console.log(`round ${round + 1}, ${roundLine(v.label, r)}; PSS blank ${(blank.pss_kb / 1024).toFixed(0)} MB`);
      }
    }
    const summary = {};
    for (const v of variants) {
      summary[v.label] = summaryOf(rows[v.label]);
      console.log(`${v.label}, medians over ${a.rounds} rounds: ${JSON.stringify(summary[v.label])}`);
    }
    if (a.out) fs.writeFileSync(a.out, JSON.stringify({ summary, rows }, null, 2) + '\n');
  } finally {
    for (const v of variants) {
      v.server.child.kill();
      fs.rmSync(v.dir, { recursive: true, force: true });
    }
  }
}

main().catch((e) => { console.error(`bench/guide_load.cjs: ${e.message}`); process.exit(1); });
