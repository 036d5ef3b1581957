// Browser tests of the fieldstar demo: playwright-core driving Debian's /usr/bin/chromium
// (software WebGL2 through SwiftShader). Run by tests/browser/run, which builds the page with
// `scripts/demo --build-only`, serves it on 127.0.0.1 and sets:
//   FS_DEMO_URL  http://127.0.0.1:PORT/   (the folder holding index.html)
//   FS_OUT       folder for screenshots and perf.json
//   FS_CLI       the native `fieldstar` CLI: plan() is compared with its `plan --format json`
// Prints one "ok"/"not ok" line per check and the measured figures; exits 1 on any failure.
'use strict';

const fs = require('fs');
const http = require('http');
const { spawnSync } = require('child_process');
const path = require('path');
const zlib = require('zlib');
const { env, launch, check, watch, waitFinished, finish, run, toScreen, clickItem: clickPageItem, desktopContext, drag } = require('./harness.cjs');
const { decodePng, countNear, VIRIDIS } = require('./png.cjs');

const { base, outDir, cli } = env;

// Palette (core/include/fieldstar/debug_draw.hpp) and the heat map's colour-map end points.
const APF_BLUE = [40, 110, 240];
const ASTAR_RED = [235, 60, 50];
const NOTICE_BG = [89, 64, 5];

const figures = {};

// --- the page's plan() against the CLI's plan JSON --------------------------------------------
// The same queries for both: plan(options) in the page, `fieldstar plan --format json ARGS` natively.
const CLI_QUERIES = [
  { page: { scenario: 'case2', algo: 'hybrid' }, args: ['--scenario', 'case2', '--algo', 'hybrid'] },
  { page: { scenario: 'case2', algo: 'hybrid', mode: 'paper', parameters: { 'repulsive-gain': 1500 } },
    args: ['--scenario', 'case2', '--algo', 'hybrid', '--mode', 'paper', '--repulsive-gain', '1500'] },
  { page: { scenario: 'case1', algo: 'theta' }, args: ['--scenario', 'case1', '--algo', 'theta'] },
  { page: { scenario: 'case2', algo: 'apf' }, args: ['--scenario', 'case2', '--algo', 'apf'] },
  { page: { scenario: 'case1', algo: 'astar', start: [60, 300], goal: [390, 60], connectivity: 4, heuristic: 'manhattan' },
    args: ['--scenario', 'case1', '--algo', 'astar', '--start', '60,300', '--goal', '390,60', '--connectivity', '4',
      '--heuristic', 'manhattan'] },
];
// The URL form of the last query (start, goal and parameters by their CLI flag names).
const URL_QUERY = '?scenario=case1&algo=astar&start=60,300&goal=390,60&connectivity=4&heuristic=manhattan&speed=max';
const URL_QUERY_CLI = CLI_QUERIES[4].args;

function cliPlan(args) {
  const r = spawnSync(cli, ['plan', '--format', 'json', ...args], { encoding: 'utf8', maxBuffer: 64 << 20 });
  if (r.status !== 0 && r.status !== 1) throw new Error(`fieldstar plan ${args.join(' ')}: exit ${r.status}: ${r.stderr}`);
  return JSON.parse(r.stdout);
}

// Differences between two JSON values (paths where they differ), at most `limit`.
function differences(a, b, where, out, limit) {
  if (out.length >= limit) return out;
  if (Array.isArray(b)) {
    if (!Array.isArray(a) || a.length !== b.length) { out.push(`${where}: length ${Array.isArray(a) ? a.length : typeof a} vs ${b.length}`); return out; }
    b.forEach((v, i) => differences(a[i], v, `${where}[${i}]`, out, limit));
  } else if (b !== null && typeof b === 'object') {
    if (a === null || typeof a !== 'object') { out.push(`${where}: ${JSON.stringify(a)} vs an object`); return out; }
    for (const k of Object.keys(b)) differences(a[k], b[k], `${where}.${k}`, out, limit);
  } else if (a !== b) {
    out.push(`${where}: page ${JSON.stringify(a)} vs CLI ${JSON.stringify(b)}`);
  }
  return out;
}

// Every field the CLI prints is in the page's answer with the same value (the times are measured:
// only their presence counts); the page adds nothing but its "map": {width, height}.
function compareRun(page, cliRun) {
  const out = [];
  for (const k of Object.keys(cliRun)) {
    if (!(k in page)) out.push(`missing ${k}`);
    else if (k === 'time_ms' || k === 'field_ms') { if (typeof page[k] !== 'number') out.push(`${k} is not a number`); }
    else differences(page[k], cliRun[k], k, out, 8);
  }
  for (const k of Object.keys(page)) if (!(k in cliRun) && k !== 'map') out.push(`page-only field ${k}`);
  return out;
}

async function main() {
  const browser = await launch();
  const allProblems = [];
  try {
    const context = await desktopContext(browser);

    // 1. Case II with the hybrid, played to the end at full speed.
    {
      const page = await context.newPage();
      const problems = watch(page, 'case2');
      const preloadWarnings = [];
      page.on('console', (m) => { if (/preload/i.test(m.text())) preloadWarnings.push(m.text()); });
      const t0 = Date.now();
      await page.goto(`${base}?scenario=case2&algo=hybrid&autoplay=1&speed=max`, { waitUntil: 'load' });
      const ready = await page.evaluate(() => window.fieldstarReady.then((api) => typeof api.plan === 'function' &&
                                                                              typeof api.state === 'function'));
      check(ready, 'window.fieldstarReady resolves to an object with plan() and state()');
      const s = await waitFinished(page, 60000);
      figures.case2_wall_ms_to_finished = Date.now() - t0;
      check(s.finished === true, 'state().finished becomes true', `status ${s.status}`);
      check(s.scenario === 'case2' && s.algo === 'hybrid', 'state() names the scenario and the algorithm', `${s.scenario}/${s.algo}`);
      check(s.result && s.result.status === 'reached', 'Case II hybrid: goal reached', s.result && s.result.status);
      check(s.result && s.result.local_minima >= 2, 'Case II hybrid: at least two local minima', s.result && s.result.local_minima);
      check(s.first_astar_ends_at === 'border', 'Case II hybrid: the first A* stretch ends at a border point', s.first_astar_ends_at);
      // The robust hybrid shortens its path (line-of-sight shortcuts): few points, start to goal.
      const p = s.result.path, endAt = (q, c) => Array.isArray(q) && q[0] === c[0] && q[1] === c[1];
      check(Array.isArray(p) && p.length >= 2 && endAt(p[0], s.start) && endAt(p[p.length - 1], s.goal),
        'state().result has the path from the start to the goal', `${p.length} points`);
      check(s.result.segments.some((g) => g.algo === 'apf') && s.result.segments.some((g) => g.algo === 'astar'),
        'the fused path has APF and A* segments');
      figures.timing = s.timing;
      figures.case2_perf = s.perf;
      // Start-up path: the wasm compiled while streaming, sent brotli-compressed (the site's .br
      // copy), and the <link rel=preload> requests matched the page's own (no warning about them).
      check(s.timing.wasm_streaming === true, 'the wasm is compiled with WebAssembly.instantiateStreaming', String(s.timing.wasm_streaming));
      const wasmEntry = await page.evaluate(() => {
        const e = performance.getEntriesByType('resource').find((r) => /fieldstar\.wasm$/.test(r.name));
        return e ? { encoded: e.encodedBodySize, decoded: e.decodedBodySize } : null;
      });
      check(wasmEntry && wasmEntry.decoded === s.timing.wasm_bytes && wasmEntry.encoded > 0 && wasmEntry.encoded < wasmEntry.decoded / 2,
        'the wasm arrives compressed and decodes to the whole module', wasmEntry && `${wasmEntry.encoded} B sent, ${wasmEntry.decoded} B decoded`);
      check(preloadWarnings.length === 0, 'the preloaded wasm and script are used (no preload warning)', preloadWarnings.join(' | ') || 'none');

      // plan() answers, with the CLI's plan JSON fields.
      const r = await page.evaluate(() => window.fieldstar.plan({ scenario: 'case1', algo: 'apf' }));
      const fields = ['algo', 'status', 'length', 'time_ms', 'expansions', 'path', 'segments', 'events'];
      check(fields.every((f) => f in r), 'plan() returns algo, status, length, time_ms, expansions, path, segments, events',
        Object.keys(r).join(','));
      check(r.algo === 'apf' && typeof r.status === 'string' && r.path.length > 1, 'plan({scenario:"case1", algo:"apf"}) answers',
        `${r.status}, length ${r.length}`);
      const h = await page.evaluate(() => window.fieldstar.plan({ scenario: 'case2', algo: 'hybrid' }));
      check(h.status === 'reached' && h.events.filter((e) => e.type === 'local_minimum').length >= 2,
        'plan({scenario:"case2", algo:"hybrid"}) reaches the goal through two local minima', `${h.status}, ${h.local_minima}`);
      check(h.segments.every((g) => g.algo === 'apf' || g.algo === 'astar'), 'segment algo names are "apf" / "astar"');
      const custom = await page.evaluate(() => window.fieldstar.plan({
        map: { width: 40, height: 30, obstacles: [{ rect: [18, 0, 21, 22] }] }, start: [3, 3], goal: [36, 3], algo: 'astar' }));
      check(custom.status === 'reached' && custom.map.width === 40, 'plan() with a map object, start and goal', custom.status);
      const err = await page.evaluate(() => { try { window.fieldstar.plan({ scenario: 'case1', algo: 'nope' }); return ''; } catch (e) { return e.message; } });
      check(/algo/.test(err), 'plan() with a bad algo throws a message naming it', err);
      // The CLI's checks on the page: ends inside the map and free, map size within the budget, a deadline.
      const planError = (o) => page.evaluate((opts) => { try { window.fieldstar.plan(opts); return ''; } catch (e) { return e.message; } }, o);
      const outside = await planError({ scenario: 'case1', start: [5000, 3] });
      check(/start \(5000, 3\) is outside the \d+x\d+ map/.test(outside), 'plan() with a start outside the map throws naming it', outside);
      const onWall = await planError({ map: { width: 40, height: 30, obstacles: [{ rect: [0, 0, 10, 10] }] }, start: [3, 3], goal: [36, 3] });
      check(/start \[3,3\] is outside the map or on an obstacle/.test(onWall), 'plan() with a start on an obstacle throws naming it', onWall);
      const huge = await planError({ map: 'type octile\nheight 16384\nwidth 16384\nmap\n', start: [1, 1], goal: [2, 2] });
      check(/needs \d+ MB, limit 1024 MB/.test(huge), 'plan() with map text of 2^28 cells is refused before allocating', huge);
      const late = await planError({ scenario: 'map:64room_000', algo: 'astar', time_limit_ms: 0.001 });
      check(/time_limit_ms/.test(late), 'plan() past time_limit_ms throws instead of freezing the tab', late);
      const stillOk = await page.evaluate(() => window.fieldstar.plan({ scenario: 'case1', algo: 'apf', time_limit_ms: 60000 }));
      check(stillOk.status === 'reached', 'plan() within time_limit_ms answers', stillOk.status);

      // The same queries through the CLI: the same JSON, field by field.
      if (cli) {
        for (const q of CLI_QUERIES) {
          const answer = await page.evaluate((o) => window.fieldstar.plan(o), q.page);
          const diff = compareRun(answer, cliPlan(q.args));
          check(diff.length === 0, `plan(${JSON.stringify(q.page)}) = fieldstar plan ${q.args.join(' ')}, field by field`,
            diff.length === 0 ? `${Object.keys(answer).length} fields, ${answer.events.length} events` : diff.join('; '));
        }
      } else {
        check(false, 'the CLI to compare plan() with (FS_CLI)', 'not given');
      }

      // The screenshot: the field, the path and the timeline.
      await page.waitForTimeout(300);
      const shot = path.join(outDir, 'demo-case2.png');
      await page.screenshot({ path: shot });
      const img = decodePng(fs.readFileSync(shot));
      const blue = countNear(img, APF_BLUE, 12), red = countNear(img, ASTAR_RED, 12);
      const field = VIRIDIS.reduce((n, c) => n + countNear(img, c, 10), 0);
      figures.screenshot_pixels = { apf_blue: blue, astar_red: red, field_colours: field };
      check(blue > 200, 'screenshot: APF path pixels (blue) are present', blue);
      check(red > 50, 'screenshot: A* path pixels (red) are present', red);
      check(field > 1000, 'screenshot: field heat-map colours are present', field);
      allProblems.push(...problems);
      await page.close();
    }

    // 2. Bad URL values fall back to the defaults, with a visible notice.
    {
      const page = await context.newPage();
      const problems = watch(page, 'bad-params');
      await page.goto(`${base}?scenario=nope&algo=dijkstra&speed=fast&ui=tiny&layers=total,bogus`, { waitUntil: 'load' });
      await page.evaluate(() => window.fieldstarReady);
      await page.waitForTimeout(400);
      const s = await page.evaluate(() => window.fieldstar.state());
      check(s.scenario === 'case2' && s.algo === 'hybrid' && s.ui === 'full', 'bad URL values fall back to the defaults',
        `${s.scenario}/${s.algo}/${s.ui}/speed ${s.speed}`);
      check(s.notices.length >= 5, 'each bad URL value leaves a notice', s.notices.length);
      const shot = path.join(outDir, 'bad-params.png');
      await page.screenshot({ path: shot });
      const n = countNear(decodePng(fs.readFileSync(shot)), NOTICE_BG, 6);
      check(n > 500, 'the notice is visible on the page', `${n} notice-coloured pixels`);
      allProblems.push(...problems);
      await page.close();
    }

    // 3. URL parameters: minimal UI, APF on Case I, a layer list.
    {
      const page = await context.newPage();
      const problems = watch(page, 'minimal');
      await page.goto(`${base}?scenario=case1&algo=apf&ui=minimal&speed=50&layers=repulsive,arrows,path`, { waitUntil: 'load' });
      await page.evaluate(() => window.fieldstarReady);
      const s = await waitFinished(page, 30000);
      check(s.scenario === 'case1' && s.algo === 'apf' && s.ui === 'minimal' && s.layers.startsWith('repulsive') &&
        s.speed === 50 && s.notices.length === 0, 'URL parameters scenario, algo, ui, speed, layers are applied',
        `${s.scenario}/${s.algo}/${s.ui}/${s.layers}/${s.speed}`);
      check(s.finished && s.result.status === 'reached', 'Case I APF reaches the goal', s.result.status);
      allProblems.push(...problems);
      await page.close();
    }

    // 3a. Start, goal and planner parameters in the URL by their CLI flag names: the run ends as the
    // CLI's with the same flags; bad values fall back to the scenario's with a notice each.
    {
      const page = await context.newPage();
      const problems = watch(page, 'url-parameters');
      await page.goto(`${base}${URL_QUERY}`, { waitUntil: 'load' });
      await page.evaluate(() => window.fieldstarReady);
      const s = await waitFinished(page, 30000);
      check(s.notices.length === 0 && s.start[0] === 60 && s.start[1] === 300 && s.goal[0] === 390 &&
        s.parameters.connectivity === '4' && s.parameters.heuristic === 'manhattan',
        'URL start, goal, connectivity, heuristic are applied', `${s.start} -> ${s.goal}, ${s.parameters.connectivity}, ${s.notices}`);
      if (cli) {
        const diff = compareRun(s.result, cliPlan(URL_QUERY_CLI));
        check(diff.length === 0, `state().result after ${URL_QUERY} = fieldstar plan ${URL_QUERY_CLI.join(' ')}, field by field`,
          diff.join('; ') || `${s.result.status}, length ${s.result.length}`);
      }
      await page.goto(`${base}?scenario=case1&algo=astar&repulsive-gain=-5&connectivity=6&start=9999,1&goal=1,2,3`, { waitUntil: 'load' });
      await page.evaluate(() => window.fieldstarReady);
      await page.waitForTimeout(300);
      const bad = await page.evaluate(() => window.fieldstar.state());
      const named = ['repulsive-gain', 'connectivity', 'start', 'goal'].filter((n) => bad.notices.some((t) => t.includes(n)));
      check(named.length === 4 && bad.parameters.connectivity === '8' && bad.start[0] === 50 && bad.goal[0] === 400,
        'bad URL parameter values fall back to the scenario\'s, each with a notice', bad.notices.join(' | '));
      allProblems.push(...problems);
      await page.close();
    }

    // 3b. HiDPI (devicePixelRatio 2) and real mouse input: drag the goal, the plan follows.
    {
      const hidpi = await browser.newContext({ viewport: { width: 1000, height: 700 }, deviceScaleFactor: 2 });
      const page = await hidpi.newPage();
      const problems = watch(page, 'hidpi');
      await page.goto(`${base}?scenario=case1&algo=astar&speed=max`, { waitUntil: 'load' });
      await page.evaluate(() => window.fieldstarReady);
      const s0 = await waitFinished(page, 30000);
      const size = await page.evaluate(() => { const c = document.getElementById('canvas'); return [c.width, c.height, innerWidth, innerHeight]; });
      check(size[0] === 2 * size[2] && size[1] === 2 * size[3], 'HiDPI: the canvas has devicePixelRatio x its CSS size', size.join(' x '));
      const from = toScreen(s0.view, s0.goal);
      const target = [s0.goal[0] - 40, s0.goal[1] + 30];
      const to = toScreen(s0.view, target);
      await page.mouse.move(from[0], from[1]);
      await page.mouse.down();
      await page.mouse.move((from[0] + to[0]) / 2, (from[1] + to[1]) / 2, { steps: 4 });
      await page.mouse.move(to[0], to[1], { steps: 4 });
      await page.mouse.up();
      await page.waitForTimeout(200);
      const s1 = await waitFinished(page, 30000);
      check(Math.abs(s1.goal[0] - target[0]) <= 1 && Math.abs(s1.goal[1] - target[1]) <= 1,
        'mouse drag moves the goal (HiDPI coordinates map to cells)', `${s0.goal} -> ${s1.goal}, wanted ${target}`);
      const end = s1.result.path[s1.result.path.length - 1];
      check(s1.result.status === 'reached' && Math.abs(end[0] - s1.goal[0]) < 1e-6 && Math.abs(end[1] - s1.goal[1]) < 1e-6,
        'the plan follows the new goal', s1.result.status);
      await page.screenshot({ path: path.join(outDir, 'hidpi.png') });
      allProblems.push(...problems);
      await hidpi.close();
    }

    // 4. The embedding example loads and talks to the demo in its iframe.
    {
      const page = await context.newPage();
      const problems = watch(page, 'embed');
      await page.goto(`${base}embed-example.html`, { waitUntil: 'load' });
      await page.waitForFunction(() => document.body.dataset.planStatus, null, { timeout: 60000 });
      const status = await page.evaluate(() => document.body.dataset.planStatus);
      check(status === 'reached' || status === 'local_minimum', 'embed-example.html: plan() through the iframe answers', status);
      const inner = await page.evaluate(() => document.getElementById('demo').contentWindow.fieldstar.state());
      check(inner.ui === 'minimal' && inner.scenario === 'case2', 'embed-example.html: the iframe got its URL parameters',
        `${inner.ui}/${inner.scenario}`);
      await page.screenshot({ path: path.join(outDir, 'embed-example.png'), fullPage: true });
      allProblems.push(...problems);
      await page.close();
    }

    // 4a. Cross-origin: <fieldstar-view> on a page from another loopback port (another origin)
    // scripts the demo through postMessage.
    {
      const demoUrl = new URL(base);
      const hostHtml = `<!doctype html><meta charset="utf-8"><title>docs page</title>
<script src="${demoUrl.href}fieldstar-embed.js"></script>
<fieldstar-view id="view" src="${demoUrl.href}index.html" scenario="case2" algo="hybrid" ui="minimal" speed="max"
                style="width:800px;height:500px"></fieldstar-view>`;
      const server = http.createServer((req, res) => {
        res.writeHead(200, { 'Content-Type': 'text/html; charset=utf-8' });
        res.end(hostHtml);
      });
      await new Promise((resolve) => server.listen(0, '127.0.0.1', resolve));
      const hostUrl = `http://127.0.0.1:${server.address().port}/docs.html`;
      const page = await context.newPage();
      const problems = watch(page, 'cross-origin');
      try {
        await page.goto(hostUrl, { waitUntil: 'load' });
        check(new URL(hostUrl).origin !== demoUrl.origin, 'the docs page and the demo have different origins',
          `${new URL(hostUrl).origin} vs ${demoUrl.origin}`);
        const r = await page.evaluate(() => document.getElementById('view').ready.then(async (api) => {
          const kinds = ['plan', 'state', 'load', 'permalink'].map((k) => typeof api[k]).join(',');
          const sameOrigin = (() => { try { return typeof api.iframe.contentWindow.fieldstar; } catch (e) { return 'blocked'; } })();
          const run = await api.plan({ scenario: 'case1', algo: 'apf' });
          // A forged reply for the next request, from this page itself: the element must ignore it.
          const next = api.plan({ scenario: 'case2', algo: 'hybrid', events: false });
          window.postMessage({ fieldstar: 1, id: 3, result: 'forged' }, '*');
          const hybrid = await next;
          const error = await api.plan({ scenario: 'case1', algo: 'nope' }).then(() => '', (e) => e.message);
          const state = await api.state();
          const link = await api.permalink();
          return { kinds, sameOrigin, run: { status: run.status, algo: run.algo, points: run.path.length },
                   hybrid: typeof hybrid === 'object' ? hybrid.status : hybrid, error, ui: state.ui, scenario: state.scenario,
                   algo: state.algo, link };
        }), null);
        check(r.kinds === 'function,function,function,function', '<fieldstar-view>.ready gives plan, state, load, permalink', r.kinds);
        check(r.sameOrigin === 'blocked', 'the demo is cross-origin: contentWindow is closed to the docs page', r.sameOrigin);
        check(r.run.status === 'reached' && r.run.algo === 'apf' && r.run.points > 1,
          'plan() through <fieldstar-view> across origins answers with the run', `${r.run.status}, ${r.run.points} points`);
        check(r.hybrid === 'reached', 'a forged reply from another window is ignored; the real answer arrives', r.hybrid);
        check(/algo/.test(r.error), 'a bad option rejects the Promise with the page\'s message', r.error);
        check(r.ui === 'minimal' && r.scenario === 'case2' && r.algo === 'hybrid',
          'the element\'s attributes became the demo\'s URL parameters', `${r.ui}/${r.scenario}/${r.algo}`);
        check(r.link.startsWith(`${demoUrl.href}index.html?ui=minimal#s=`), 'permalink() through the element', r.link.slice(0, 80));
        await page.screenshot({ path: path.join(outDir, 'cross-origin.png') });
      } finally {
        allProblems.push(...problems);
        await page.close();
        server.close();
      }
    }

    // 4b. Permalink: after a map edit (paint stroke) and a moved goal (mouse drag), "Copy link"
    // gives a URL that, opened in a new page, runs the same plan.
    {
      const page = await context.newPage();
      const problems = watch(page, 'permalink');
      await page.goto(`${base}?scenario=case1&algo=hybrid&speed=max`, { waitUntil: 'load' });
      await page.evaluate(() => window.fieldstarReady);
      let s = await waitFinished(page, 30000);
      const clickItem = (name) => clickPageItem(page, name);
      // A wall across the path, a third of the way along it.
      const p = s.result.path[Math.floor(s.result.path.length / 3)];
      const blockedBefore = s.map.blocked;
      await clickItem('tool:paint');
      const a = toScreen(s.view, [Math.round(p[0]) - 8, Math.round(p[1])]), b = toScreen(s.view, [Math.round(p[0]) + 8, Math.round(p[1])]);
      await drag(page, a, b);
      await clickItem('tool:pan');
      s = await waitFinished(page, 30000);
      // The goal dragged to another free cell.
      const from = toScreen(s.view, s.goal);
      const target = [s.goal[0] - 40, s.goal[1] + 30];
      const to = toScreen(s.view, target);
      await page.mouse.move(from[0], from[1]);
      await page.mouse.down();
      await page.mouse.move(to[0], to[1], { steps: 6 });
      await page.mouse.up();
      await page.waitForTimeout(200);
      const edited = await waitFinished(page, 30000);
      check(edited.map.edits >= 1 && edited.map.blocked > blockedBefore && Math.abs(edited.goal[0] - target[0]) <= 1,
        'permalink set-up: the map was painted and the goal moved', `edits ${edited.map.edits}, blocked ${blockedBefore} -> ${edited.map.blocked}, goal ${edited.goal}`);
      await clickItem('copy-link');
      const copied = await page.evaluate(() => window.fieldstar.state().last_copy);
      const link = await page.evaluate(() => window.fieldstar.permalink());
      check(copied.kind === 'link' && copied.text === link && link.startsWith(base) && /^[^?#]*#s=[A-Za-z0-9_-]+$/.test(link),
        '"Copy link" produces the permalink() URL', `${link.length} characters; copied ${copied.kind} ${copied.text.slice(0, 80)}; link ${link.slice(0, 80)}`);
      figures.permalink_chars = link.length;
      await clickItem('copy-embed');
      const embed = await page.evaluate(() => window.fieldstar.state().last_copy);
      check(embed.kind === 'embed' && embed.text.includes(`<fieldstar-view src="${link}"`) && embed.text.includes('fieldstar-embed.js'),
        '"Copy embed code" produces a <fieldstar-view> of the permalink', embed.text.slice(0, 60));
      // Export: "Save JSON" downloads the run (state().result), "Save PNG" the canvas as drawn.
      const download = async (name) => {
        const [d] = await Promise.all([page.waitForEvent('download', { timeout: 20000 }), clickItem(name)]);
        return { name: d.suggestedFilename(), bytes: fs.readFileSync(await d.path()) };
      };
      const json = await download('save-json');
      const saved = JSON.parse(json.bytes.toString('utf8'));
      check(json.name === 'fieldstar-run.json' && saved.status === edited.result.status && saved.length === edited.result.length &&
        JSON.stringify(saved.events) === JSON.stringify(edited.result.events), '"Save JSON" downloads the run shown',
        `${json.name}: ${saved.status}, length ${saved.length}, ${json.bytes.length} bytes`);
      const png = await download('save-png');
      const canvasSize = await page.evaluate(() => [document.getElementById('canvas').width, document.getElementById('canvas').height]);
      let img = null;
      try { img = decodePng(png.bytes); } catch (e) { img = null; }
      const pngField = img ? VIRIDIS.reduce((n, c) => n + countNear(img, c, 10), 0) : 0;
      check(png.name === 'fieldstar.png' && img && img.width === canvasSize[0] && img.height === canvasSize[1] && pngField > 1000,
        '"Save PNG" downloads the canvas as drawn (its size, field colours present)',
        img ? `${img.width}x${img.height}, ${pngField} field-coloured pixels` : `${png.name}: not a PNG`);
      const exported = await page.evaluate(() => window.fieldstar.state().last_export);
      check(exported.kind === 'png' && exported.count === 2, 'state().last_export counts the exports', JSON.stringify(exported));
      allProblems.push(...problems);
      await page.close();

      const again = await context.newPage();
      const problems2 = watch(again, 'permalink-opened');
      await again.goto(link.replace('#', '?speed=max#'), { waitUntil: 'load' });
      await again.evaluate(() => window.fieldstarReady);
      const r = await waitFinished(again, 30000);
      const outcome = (x) => JSON.stringify({ status: x.result.status, length: x.result.length,
        events: x.result.events.map((e) => [e.type, e.iteration, e.at]) });
      check(r.finished && r.notices.length === 0 && r.map.blocked === edited.map.blocked &&
        r.goal[0] === edited.goal[0] && r.goal[1] === edited.goal[1] && r.scenario === 'case1' && r.algo === 'hybrid',
        'the permalink opens the edited map, the moved goal and the algorithm', `${r.scenario}/${r.algo}, blocked ${r.map.blocked}, goal ${r.goal}, ${r.notices}`);
      check(outcome(r) === outcome(edited) && r.result.events.length === edited.result.events.length,
        'the permalink reproduces the run: same status, length and events',
        `${r.result.status}, length ${r.result.length.toFixed(2)}, ${r.result.events.length} events (${edited.result.status}, ${edited.result.length.toFixed(2)}, ${edited.result.events.length})`);
      // The same link put into the hash of a page already open (a hashchange, no navigation).
      await again.goto(`${base}?scenario=case2&speed=max`, { waitUntil: 'load' });
      await again.evaluate(() => window.fieldstarReady);
      await again.evaluate((h) => { window.beforeHashChange = true; location.hash = h; }, link.slice(link.indexOf('#'))).catch(() => {});
      for (let i = 0; i < 300; ++i) {  // until the reloaded page (without the marker) has its API: at most 30 s
        const reloaded = await again.evaluate(() => !window.beforeHashChange && !!window.fieldstar).catch(() => false);
        if (reloaded) break;
        await again.waitForTimeout(100);
      }
      const r2 = await waitFinished(again, 30000);
      check(r2.scenario === 'case1' && outcome(r2) === outcome(edited), 'a permalink hash set on an open page reloads it into the same run',
        `${r2.scenario}, ${r2.result.status}, length ${r2.result.length.toFixed(2)}`);
      // A bad #s=: a visible notice, the defaults.
      await again.goto(`${base}#s=!!not-a-permalink`, { waitUntil: 'load' });
      await again.evaluate(() => window.fieldstarReady);
      await again.waitForTimeout(400);
      const bad = await again.evaluate(() => window.fieldstar.state());
      check(bad.scenario === 'case2' && bad.notices.some((t) => /permalink/.test(t)), 'a bad #s= leaves a notice and the defaults',
        bad.notices.join(' | '));
      const shot = path.join(outDir, 'bad-permalink.png');
      await again.screenshot({ path: shot });
      const n = countNear(decodePng(fs.readFileSync(shot)), NOTICE_BG, 6);
      check(n > 500, 'the bad-permalink notice is visible on the page', `${n} notice-coloured pixels`);
      allProblems.push(...problems2);
      await again.close();
    }

    // 5. No WebGL2: a clear message instead of a black page.
    {
      const page = await context.newPage();
      await page.addInitScript(() => {
        const original = HTMLCanvasElement.prototype.getContext;
        HTMLCanvasElement.prototype.getContext = function (type, ...rest) {
          return type === 'webgl2' ? null : original.call(this, type, ...rest);
        };
      });
      await page.goto(base, { waitUntil: 'load' });
      const rejected = await page.evaluate(() => window.fieldstarReady.then(() => '', (e) => e.message));
      const text = await page.evaluate(() => document.getElementById('message').textContent);
      const visible = await page.evaluate(() => getComputedStyle(document.getElementById('overlay')).display !== 'none');
      check(/WebGL 2/.test(text) && visible && /WebGL 2/.test(rejected), 'without WebGL2 the page says so and fieldstarReady rejects', text.slice(0, 60));
      await page.close();
    }

    // 5b. The pre-compressed copies: each decodes to the file itself, is sent with the file's
    // Content-Type (application/wasm: instantiateStreaming needs it) and Content-Encoding; and the
    // page still starts where instantiateStreaming is missing (the whole file, then compile).
    {
      const fetchRaw = (file, encoding) => new Promise((resolve, reject) => {
        const headers = encoding ? { 'Accept-Encoding': encoding } : {};
        http.get(new URL(file, base), { headers }, (res) => {
          const chunks = [];
          res.on('data', (c) => chunks.push(c));
          res.on('end', () => resolve({ status: res.statusCode, headers: res.headers, body: Buffer.concat(chunks) }));
        }).on('error', reject);
      });
      for (const file of ['fieldstar.wasm', 'fieldstar.js', 'index.html', 'fieldstar-embed.js', 'fieldstar-view.js', 'explained/index.html']) {
        const plain = await fetchRaw(file, '');
        const br = await fetchRaw(file, 'gzip, deflate, br');
        const gz = await fetchRaw(file, 'gzip');
        const brBytes = br.headers['content-encoding'] === 'br' ? zlib.brotliDecompressSync(br.body) : null;
        const gzBytes = gz.headers['content-encoding'] === 'gzip' ? zlib.gunzipSync(gz.body) : null;
        const type = file.endsWith('.wasm') ? 'application/wasm' : file.endsWith('.js') ? 'text/javascript' : 'text/html';
        check(plain.status === 200 && !plain.headers['content-encoding'] && brBytes && gzBytes &&
              brBytes.equals(plain.body) && gzBytes.equals(plain.body) &&
              [plain, br, gz].every((r) => String(r.headers['content-type']).startsWith(type)),
          `${file}: the .br and .gz copies decode to the same bytes, with Content-Type ${type}`,
          `${plain.body.length} B, br ${br.body.length} B, gzip ${gz.body.length} B`);
      }
      const page = await context.newPage();
      const problems = watch(page, 'no-streaming');
      await page.addInitScript(() => { delete WebAssembly.instantiateStreaming; });
      await page.goto(`${base}?scenario=case1&algo=astar&autoplay=0`, { waitUntil: 'load' });
      await page.evaluate(() => window.fieldstarReady);
      const st = await page.evaluate(() => window.fieldstar.state());
      const r = await page.evaluate(() => window.fieldstar.plan({ scenario: 'case1', algo: 'astar', path: false, events: false }));
      check(st.timing.wasm_streaming === false && st.scenario === 'case1' && r.status === 'reached',
        'without instantiateStreaming the page reads the whole wasm, then starts and plans', `${st.timing.wasm_streaming}, ${r.status}`);
      allProblems.push(...problems);
      await page.close();
    }

    // 6. Figures (measured, not asserted): a 512x512 map with the heat map rebuilt every frame.
    {
      const page = await context.newPage();
      const problems = watch(page, 'bench');
      await page.goto(`${base}?scenario=map:64room_000&algo=hybrid&autoplay=0&bench=1`, { waitUntil: 'load' });
      await page.evaluate(() => window.fieldstarReady);
      await page.waitForTimeout(3000);
      const s = await page.evaluate(() => window.fieldstar.state());
      figures.map512 = { map: s.map, perf: s.perf };
      allProblems.push(...problems);
      await page.close();
    }
    {
      const page = await context.newPage();
      const problems = watch(page, 'bench-static');
      await page.goto(`${base}?scenario=map:64room_000&algo=hybrid&autoplay=0`, { waitUntil: 'load' });
      await page.evaluate(() => window.fieldstarReady);
      await page.waitForTimeout(3000);
      figures.map512_static = (await page.evaluate(() => window.fieldstar.state())).perf;
      await page.evaluate(() => window.fieldstar.load({ autoplay: true, speed: 'max' }));
      await page.waitForTimeout(3000);
      const s2 = await page.evaluate(() => window.fieldstar.state());
      figures.map512_playing = { status: s2.status, perf: s2.perf, frames: s2.frames };
      allProblems.push(...problems);
      await page.close();
    }

    check(allProblems.length === 0, 'no console errors or page errors', allProblems.join(' | ') || 'none');
  } finally {
    await browser.close();
  }
  fs.writeFileSync(path.join(outDir, 'perf.json'), JSON.stringify(figures, null, 2));
  const t = figures.timing || {};
  const m = figures.map512 && figures.map512.perf;
  console.log('# figures (measured, not asserted):');
  console.log(`#   wasm: ${t.wasm_bytes} bytes; download ${fmt(t.wasm_download_ms)} ms; page script at ${fmt(t.script_start_ms)} ms, ` +
              `wasm compiled at ${fmt(t.wasm_ready_ms)} ms, runtime at ${fmt(t.runtime_ready_ms)} ms, first frame at ${fmt(t.first_frame_ms)} ms ` +
              `after navigation start (App start-up ${fmt(figures.case2_perf && figures.case2_perf.startup_ms)} ms)`);
  if (m) console.log(`#   512x512 (64room_000), heat map rebuilt every frame: frame ${fmt(m.frame_avg_ms)} ms mean, ${fmt(m.frame_max_ms)} ms worst; texture + UI ${fmt(m.texture_ui_avg_ms)} ms mean (heat map ${fmt(m.field_image_ms)}, UI ${fmt(m.ui_ms)} last); GL submission ${fmt(m.render_ms)} ms last`);
  const q = figures.map512_static;
  if (q) console.log(`#   512x512, field unchanged: frame ${fmt(q.frame_avg_ms)} ms mean; texture + UI ${fmt(q.texture_ui_avg_ms)} ms mean`);
  const p = figures.map512_playing && figures.map512_playing.perf;
  if (p) console.log(`#   512x512 planning at max speed: frame ${fmt(p.frame_avg_ms)} ms mean, ${fmt(p.frame_max_ms)} ms worst; CPU ${fmt(p.cpu_avg_ms)} ms mean`);
  console.log(`#   screenshots and perf.json in ${outDir}`);
  finish('browser');
}

function fmt(v) { return typeof v === 'number' ? v.toFixed(2) : String(v); }

run(main);
