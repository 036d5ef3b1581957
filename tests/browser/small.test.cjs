// Browser tests of the demo on small screens and at first sight, run by tests/browser/run: at a
// phone's 390x800 and in a 360x240 docs-column embed the map takes the width, the panels fold into
// the bar's menu and bottom sheet, and nothing overlaps (the rectangles of state().layout and of
// the ImGui windows, state().items "window:*", with a screenshot of each case whose map area must
// show the field's colours); the status box and the legend keep off the start, the goal and the
// robot (moving_crowd after Fit view at 1280x800, a 512x512 map); a permalink opened in a fresh
// page or set as the hash of an open one: fieldstarReady resolves only once it is applied.
'use strict';

const fs = require('fs');
const path = require('path');
const { env, launch, check, watch, waitFor, finish, run } = require('./harness.cjs');
const { decodePng, countNear, VIRIDIS } = require('./png.cjs');

const { base, outDir } = env;

const overlaps = (a, b) => a[0] < b[2] && b[0] < a[2] && a[1] < b[3] && b[1] < a[3];
const inside = (a, b) => a[0] >= b[0] - 0.5 && a[1] >= b[1] - 0.5 && a[2] <= b[2] + 0.5 && a[3] <= b[3] + 0.5;
const fmt = (r) => `[${r.map((v) => Math.round(v)).join(',')}]`;

// The panels (bar, control panel, timeline) inside the window and off the map; the boxes over
// the map inside it, apart, and off what they keep clear. Returns the problems found.
function layoutProblems(s) {
  const l = s.layout, out = [];
  for (const name of ['window:bar', 'window:panel', 'window:timeline']) {
    const p = s.items[name];
    if (!p) continue;
    if (!inside(p, l.display)) out.push(`${name} ${fmt(p)} leaves the window ${fmt(l.display)}`);
    if (overlaps(p, l.map)) out.push(`${name} ${fmt(p)} overlaps the map ${fmt(l.map)}`);
  }
  const boxes = Object.entries(l.overlays);
  boxes.forEach(([name, r], i) => {
    if (!inside(r, l.map)) out.push(`${name} ${fmt(r)} leaves the map ${fmt(l.map)}`);
    for (const [other, q] of boxes.slice(0, i)) if (overlaps(r, q)) out.push(`${name} overlaps ${other}`);
    l.keep_clear.forEach((k, j) => { if (overlaps(r, k)) out.push(`${name} ${fmt(r)} covers ${['start', 'goal', 'robot'][j]} ${fmt(k)}`); });
  });
  if (l.covered !== 0) out.push(`covered ${l.covered}`);
  return out;
}

// Pixels of the field's colour scale inside the map rectangle of a screenshot (device pixels).
function fieldPixels(file, map, scale) {
  const img = decodePng(fs.readFileSync(file));
  const rect = map.map((v) => v * scale);
  return VIRIDIS.reduce((n, c) => n + countNear(img, c, 10, rect), 0);
}

async function openAt(browser, problems, label, size, query, extra = {}) {
  const context = await browser.newContext({ viewport: size, deviceScaleFactor: extra.scale || 1,
                                             isMobile: !!extra.mobile, hasTouch: !!extra.mobile });
  const page = await context.newPage();
  watch(page, label, problems);
  await page.goto(`${base}?${query}`, { waitUntil: 'load' });
  await page.evaluate(() => window.fieldstarReady);
  return { context, page };
}

// Settled: the run finished and three more frames drawn (the boxes' sizes are a frame late).
async function settled(page) {
  const s = await waitFor(page, (x) => x.finished, 60000);
  return waitFor(page, (x) => x.frames >= s.frames + 3, 10000);
}

async function shoot(page, name, s, scale) {
  const file = path.join(outDir, `${name}.png`);
  await page.screenshot({ path: file });
  return s.layout.map[3] > s.layout.map[1] ? fieldPixels(file, s.layout.map, scale) : 0;
}

async function clickItem(page, s, name) {
  const r = s.items[name];
  if (!r) return false;
  await page.mouse.click((r[0] + r[2]) / 2, (r[1] + r[3]) / 2);
  return true;
}

async function phone(browser, problems) {
  const { context, page } = await openAt(browser, problems, 'phone', { width: 390, height: 800 },
                                          'scenario=case2&algo=hybrid&speed=max', { mobile: true, scale: 2 });
  let s = await settled(page);
  const canvas = await page.evaluate(() => [document.getElementById('canvas').width, document.getElementById('canvas').height]);
  check(s.layout.mode === 'compact' && s.layout.map[2] - s.layout.map[0] === 390 && s.view.scale * 460 > 370,
    'a phone (390x800): the map takes the width', `${s.layout.mode}, map ${fmt(s.layout.map)}, scale ${s.view.scale.toFixed(3)}, canvas ${canvas}`);
  let bad = layoutProblems(s);
  let field = await shoot(page, 'phone-390x800', s, 2);
  check(bad.length === 0 && field > 2000, 'a phone: nothing overlaps, the map shows the field (screenshot)', bad.join('; ') || `${field} field pixels`);
  check(await clickItem(page, s, 'menu'), 'a phone: the bar has a Menu button');
  s = await waitFor(page, (x) => x.layout.sheet === 'controls' && x.items['window:panel'], 10000);
  s = await waitFor(page, (x) => x.frames >= s.frames + 3, 10000);
  bad = layoutProblems(s);
  field = await shoot(page, 'phone-390x800-menu', s, 2);
  const panel = s.items['window:panel'] || [0, 0, 0, 0];
  check(bad.length === 0 && panel[2] - panel[0] === 390 && s.layout.map[3] <= panel[1] && field > 1000 && !!s.items.algo,
    'a phone: Menu opens the controls as a bottom sheet under the map', bad.join('; ') || `panel ${fmt(panel)}, map ${fmt(s.layout.map)}`);
  await clickItem(page, s, 'sheet:timeline');
  s = await waitFor(page, (x) => x.layout.sheet === 'timeline' && x.items['event:0'], 10000);
  s = await waitFor(page, (x) => x.frames >= s.frames + 3, 10000);
  bad = layoutProblems(s);
  await shoot(page, 'phone-390x800-timeline', s, 2);
  const row = s.items['event:0'] || [0, 0, 0, 0];
  check(bad.length === 0 && row[2] - row[0] > 390, 'a phone: the timeline sheet keeps its columns (it scrolls sideways)',
    bad.join('; ') || `row ${fmt(row)}`);
  await context.close();
}

async function smallEmbed(browser, problems) {
  for (const ui of ['minimal', 'full']) {
    const { context, page } = await openAt(browser, problems, `360x240 ${ui}`, { width: 360, height: 240 },
                                            `scenario=case2&algo=hybrid&speed=max&ui=${ui}`);
    let s = await settled(page);
    const bad = layoutProblems(s);
    const field = await shoot(page, `small-360x240-${ui}`, s, 1);
    check(bad.length === 0 && field > 500 && s.layout.map[2] - s.layout.map[0] === 360,
      `a 360x240 view (${ui} UI): the map takes the width, nothing overlaps or covers the ends (screenshot)`,
      bad.join('; ') || `${s.layout.mode}, ${field} field pixels, boxes ${JSON.stringify(s.layout.overlays)}`);
    if (ui === 'full') {
      await clickItem(page, s, 'menu');
      s = await waitFor(page, (x) => x.layout.sheet === 'controls', 10000);
      s = await waitFor(page, (x) => x.frames >= s.frames + 3, 10000);
      const more = layoutProblems(s);
      await shoot(page, 'small-360x240-menu', s, 1);
      check(more.length === 0 && s.layout.map[3] - s.layout.map[1] === 0 && s.items['window:panel'],
        'a 360x240 view: the menu takes the window under the bar (no map beside it)', more.join('; ') || fmt(s.layout.map));
    }
    await context.close();
  }
  // <fieldstar-view> 360x240 in a docs column (same origin: the page's state through the element).
  const context = await browser.newContext({ viewport: { width: 420, height: 700 } });
  const page = await context.newPage();
  watch(page, 'column', problems);
  await page.route(`${base}column.html`, (route) => route.fulfill({ contentType: 'text/html', body: `<!doctype html>
<meta name="viewport" content="width=device-width"><body style="margin:0;padding:30px">
<p>A column of text.</p><script src="fieldstar-embed.js"></script>
<fieldstar-view id="v" src="index.html" scenario="utrap" algo="hybrid" ui="minimal" speed="max" style="width:360px;height:240px"></fieldstar-view>` }));
  await page.goto(`${base}column.html`);
  let s = await page.evaluate(async () => { const api = await document.getElementById('v').ready; return api.state(); });
  for (let i = 0; i < 200 && !s.finished; ++i) {
    await page.waitForTimeout(100);
    s = await page.evaluate(async () => (await document.getElementById('v').ready).state());
  }
  const frames = s.frames;
  for (let i = 0; i < 50 && s.frames < frames + 3; ++i) s = await page.evaluate(async () => (await document.getElementById('v').ready).state());
  const bad = layoutProblems(s);
  await page.screenshot({ path: path.join(outDir, 'column-360x240.png') });
  check(s.finished && bad.length === 0 && s.layout.display[2] === 360 && s.layout.display[3] === 240,
    'a 360x240 <fieldstar-view> in a docs column: nothing overlaps or covers the ends', bad.join('; ') || fmt(s.layout.display));
  await context.close();
}

async function boxesMove(browser, problems) {
  const { context, page } = await openAt(browser, problems, 'moving_crowd', { width: 1280, height: 800 }, 'scenario=moving_crowd&speed=max');
  await page.keyboard.press('f');
  const seen = [];
  let s;
  for (let i = 0; i < 30; ++i) {
    s = await page.evaluate(() => window.fieldstar.state());
    seen.push(...layoutProblems(s));
    if (s.simulation.finished) break;
    await page.waitForTimeout(150);
  }
  check(seen.length === 0 && s.layout.keep_clear.length === 3 && s.layout.overlays.legend,
    'moving_crowd at 1280x800 after Fit view: the legend and the status box never cover the start, the goal or the robot',
    seen.slice(0, 3).join('; ') || `legend at ${fmt(s.layout.overlays.legend)}`);
  await context.close();
  const big = await openAt(browser, problems, '64room', { width: 1280, height: 800 }, 'scenario=map:64room_000&algo=astar&speed=max');
  s = await settled(big.page);
  const bad = layoutProblems(s);
  await shoot(big.page, 'map-512x512', s, 1);
  check(bad.length === 0, 'a 512x512 map: the status box leaves its corners (and the ends) clear', bad.join('; ') || fmt(s.layout.overlays.status));
  await big.context.close();
}

async function readyAfterPermalink(browser, problems) {
  const context = await browser.newContext({ viewport: { width: 1000, height: 700 } });
  const page = await context.newPage();
  watch(page, 'permalink-ready', problems);
  await page.goto(`${base}?scenario=case1&algo=astar&speed=max`);
  await page.evaluate(() => window.fieldstarReady);
  await page.evaluate(() => window.fieldstar.load({ goal: [400, 40], algo: 'theta' }));
  const link = await page.evaluate(() => window.fieldstar.permalink());
  const linked = (s) => s.scenario === 'case1' && s.goal[0] === 400 && s.goal[1] === 40 && s.algo === 'theta';
  // A fresh page on the link: the first state() after ready is the link's.
  const fresh = await context.newPage();
  watch(fresh, 'permalink-fresh', problems);
  await fresh.goto(link);
  const first = await fresh.evaluate(async () => (await window.fieldstarReady).state());
  check(linked(first), 'a permalink opened: the first state() after fieldstarReady is the link\'s',
    `${first.scenario}/${first.algo}, goal ${first.goal}`);
  // The same link set as the hash of an open page of another run: ready never answers with the old.
  await fresh.goto(`${base}?scenario=case2&speed=max`);
  await fresh.evaluate(() => window.fieldstarReady);
  const answer = await fresh.evaluate(async (h) => {
    location.hash = h;
    const s = (await window.fieldstarReady).state();
    return { scenario: s.scenario, goal: s.goal, algo: s.algo };
  }, link.slice(link.indexOf('#'))).catch(() => 'reloaded');
  check(answer === 'reloaded' || linked(answer), 'a permalink set as the hash of an open page: fieldstarReady waits for the reload',
    JSON.stringify(answer));
  let after = null;
  for (let i = 0; i < 300 && !after; ++i) {
    after = await fresh.evaluate(async () => (window.fieldstar ? (await window.fieldstarReady).state() : null)).catch(() => null);
    if (!after) await fresh.waitForTimeout(100);
  }
  check(after && linked(after), 'after the reload the first state() is the link\'s', after ? `${after.scenario}/${after.algo}, goal ${after.goal}` : 'no page');
  await context.close();
}

async function main() {
  const browser = await launch();
  const problems = [];
  try {
    await phone(browser, problems);
    await smallEmbed(browser, problems);
    await boxesMove(browser, problems);
    await readyAfterPermalink(browser, problems);
  } finally {
    await browser.close();
  }
  check(problems.length === 0, 'no console or page errors in the small-screen pages', problems.slice(0, 5).join(' | '));
  finish('small-screen');
}

run(main);
