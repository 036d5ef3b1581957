// bench/page_plan.cjs: plan() of two or more builds of the page, side by side in one headless
// Chromium (SwiftShader), to weigh build flags as the page's users see them:
//
//   NODE_PATH=<playwright-core's node_modules> node bench/page_plan.cjs [--rounds N] SITE...
//
// Each SITE (a built web/site folder, e.g. scripts/demo --build-only's last line) is served by
// scripts/lib/serve_site.py on its own port and opened in one page; then N rounds (default 7)
// call window.fieldstar.plan({..., path: false, events: false}) for every case in every page in
// turn (the page order alternates by round). Prints per case and site the fastest call [ms], the
// ratio to the first site and each module's size; every site must give the same length and
// expansions per case (exit 1 if not).
'use strict';

const path = require('path');
const fs = require('fs');
const { spawn } = require('child_process');
const { chromium } = require('playwright-core');

const CASES = [
  { name: 'case2 hybrid', options: { scenario: 'case2', algo: 'hybrid' } },
  { name: 'case2 jps', options: { scenario: 'case2', algo: 'jps' } },
  { name: '64room_000 astar', options: { scenario: 'map:64room_000', algo: 'astar' } },
  { name: '64room_000 jps', options: { scenario: 'map:64room_000', algo: 'jps' } },
  { name: '64room_000 hybrid', options: { scenario: 'map:64room_000', algo: 'hybrid' } },
];
const launchArgs = ['--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--ignore-gpu-blocklist', '--no-sandbox',
  '--disable-background-networking', '--disable-component-update', '--no-first-run'];

function parseArgs(argv) {
  const a = { rounds: 7, sites: [] };
  for (let i = 0; i < argv.length; ++i) {
    if (argv[i] === '--rounds') {
      a.rounds = Number(argv[++i]);
      if (!Number.isInteger(a.rounds) || a.rounds < 1) throw new Error(`--rounds '${argv[i]}': a positive integer`);
    } else if (argv[i].startsWith('--')) {
      throw new Error(`unknown option '${argv[i]}'`);
    } else {
      if (!fs.existsSync(path.join(argv[i], 'fieldstar.wasm'))) throw new Error(`'${argv[i]}' holds no fieldstar.wasm`);
      a.sites.push(argv[i]);
    }
  }
  if (a.sites.length === 0) throw new Error('give at least one site folder');
  return a;
}

function serve(dir, port) {
  const server = path.join(__dirname, '..', 'scripts', 'lib', 'serve_site.py');
  const child = spawn('python3', [server, '--directory', dir, '--port', String(port), '--bind', '127.0.0.1'],
                      { stdio: ['ignore', 'ignore', 'inherit'] });
  return child;
}

async function openSite(browser, port) {
  const page = await browser.newPage({ viewport: { width: 1024, height: 640 } });
  for (let attempt = 0; attempt < 50; ++attempt) {  // the server may need a moment to listen
    try { await page.goto(`http://127.0.0.1:${port}/index.html`, { timeout: 120000 }); break; }
    catch (e) { if (attempt === 49) throw e; await new Promise((r) => setTimeout(r, 200)); }
  }
  await page.waitForFunction(() => window.fieldstar !== undefined, null, { timeout: 120000 });
  return page;
}

async function timePlan(page, options) {
  return page.evaluate(async (o) => {
    const t0 = performance.now();
    const r = await window.fieldstar.plan({ ...o, path: false, events: false });
    return { ms: performance.now() - t0, length: r.length, expansions: r.expansions, status: r.status };
  }, options);
}

async function main() {
  const a = parseArgs(process.argv.slice(2));
  const servers = a.sites.map((dir, i) => serve(dir, 18400 + i));
  const browser = await chromium.launch({ executablePath: '/usr/bin/chromium', args: launchArgs });
  let failed = false;
  try {
    const pages = [];
    for (let i = 0; i < a.sites.length; ++i) pages.push(await openSite(browser, 18400 + i));
    const best = CASES.map(() => a.sites.map(() => Infinity));
    const seen = CASES.map(() => a.sites.map(() => null));
    for (let r = 0; r < a.rounds; ++r) {
      const order = r % 2 === 0 ? [...pages.keys()] : [...pages.keys()].reverse();
      for (const [c, testCase] of CASES.entries()) {
        for (const s of order) {
          const out = await timePlan(pages[s], testCase.options);
          best[c][s] = Math.min(best[c][s], out.ms);
          seen[c][s] = `${out.status} ${out.length} ${out.expansions}`;
        }
      }
    }
    const sizes = a.sites.map((dir) => fs.statSync(path.join(dir, 'fieldstar.wasm')).size);
    console.log(`${a.rounds} rounds; fastest plan() call [ms], ratio to the first site`);
    console.log(['case', ...a.sites.map((s, i) => `site ${i + 1}`)].join(' | '));
    for (const [c, testCase] of CASES.entries()) {
      const cells = best[c].map((ms, s) => `${ms.toFixed(2)} (${(ms / best[c][0]).toFixed(2)})`);
      console.log([testCase.name, ...cells].join(' | '));
      if (new Set(seen[c]).size !== 1) { failed = true; console.log(`  differs: ${seen[c].join(' / ')}`); }
    }
    console.log(['fieldstar.wasm bytes', ...sizes].join(' | '));
    a.sites.forEach((dir, i) => console.log(`site ${i + 1}: ${dir}`));
  } finally {
    await browser.close();
    servers.forEach((child) => child.kill());
  }
  process.exit(failed ? 1 : 0);
}

main().catch((e) => { console.error(`bench/page_plan.cjs: ${e.message}`); process.exit(2); });
