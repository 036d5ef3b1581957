// Browser tests of the explorable guide (web/explained/, served at /explained/), run by
// tests/browser/run: scrolled top to bottom, every view starts only near the viewport, becomes
// ready and finishes its run (the simulation's, for the moving-obstacles view); a view scrolled far
// away stops drawing and goes on when it comes back; a button under a view reloads it; no console
// errors; without JavaScript every view shows its still figure (an SVG the CLI drew) and the
// buttons are hidden; on a phone (390 wide, touch) the views fit the width, the page does not
// scroll sideways, the full-UI view folds its panels, and a finger drags a view's goal.
'use strict';

const path = require('path');
const { env, launch, check, watch, finish, run } = require('./harness.cjs');

const { base, outDir } = env;
const guideUrl = `${base}explained/`;
const VIEW_TIMEOUT_MS = 120000;  // one view on a loaded machine: ready and finished well within this

// The state of the view named `name` through its element (null while it has not started).
function viewState(page, name) {
  return page.evaluate(async (n) => {
    const v = document.querySelector(`fieldstar-view[data-figure="${n}"]`);
    if (!v.querySelector('iframe')) return null;
    return (await v.ready).state();
  }, name);
}

const done = (s) => !!s && (s.simulation.active ? s.simulation.finished : s.finished);

async function untilDone(page, name) {
  const t0 = Date.now();
  let s = null;
  while (Date.now() - t0 < VIEW_TIMEOUT_MS) {
    s = await viewState(page, name);
    if (done(s)) return s;
    await page.waitForTimeout(250);
  }
  return s;
}

async function scrollThrough(browser, problems) {
  const context = await browser.newContext({ viewport: { width: 1000, height: 800 } });
  const page = await context.newPage();
  watch(page, 'guide', problems);
  await page.goto(guideUrl, { waitUntil: 'load' });
  const names = await page.evaluate(() => [...document.querySelectorAll('fieldstar-view[data-figure]')].map((v) => v.dataset.figure));
  check(names.length >= 6, 'the guide has at least six live views', names.join(', '));
  await page.waitForFunction(() => window.fieldstarGuide && window.fieldstarGuide.views.field.ready_ms !== null, null, { timeout: VIEW_TIMEOUT_MS });
  const started = await page.evaluate(() => [...document.querySelectorAll('fieldstar-view')].filter((v) => v.querySelector('iframe')).length);
  check(started < names.length, 'at the top only the views near the viewport have started', `${started} of ${names.length}`);
  const results = [];
  for (const name of names) {
    await page.evaluate((n) => document.querySelector(`fieldstar-view[data-figure="${n}"]`).scrollIntoView({ block: 'center' }), name);
    const s = await untilDone(page, name);
    results.push(`${name}: ${s ? (s.simulation.active ? s.simulation.status : s.status) : 'not started'}`);
    check(done(s) && !s.paused, `view "${name}" scrolled into view becomes ready and finishes its run`, results[results.length - 1]);
  }
  await page.screenshot({ path: path.join(outDir, 'guide-bottom.png') });
  // The first view is now far above: it stops drawing, and goes on when scrolled back.
  const far = await viewState(page, names[0]);
  const framesFar = far.frames;
  await page.waitForTimeout(1000);
  const stillFar = await viewState(page, names[0]);
  check(far.paused && stillFar.frames === framesFar, 'a view scrolled far away stops drawing', `paused ${far.paused}, frames ${framesFar} -> ${stillFar.frames}`);
  await page.evaluate((n) => document.querySelector(`fieldstar-view[data-figure="${n}"]`).scrollIntoView({ block: 'center' }), names[0]);
  await page.waitForTimeout(1000);
  const back = await viewState(page, names[0]);
  check(!back.paused && back.frames > framesFar, 'scrolled back, it draws again', `paused ${back.paused}, frames ${back.frames}`);
  // A button under a view: the oscillation view switches to modified APF and ends in a minimum.
  await page.evaluate(() => document.querySelector('fieldstar-view[data-figure="oscillation"]').scrollIntoView({ block: 'center' }));
  await page.click('.try[data-view="oscillation"] button:nth-of-type(2)');
  let osc = null;
  for (let i = 0; i < 200 && !(osc && osc.algo === 'modified-apf' && osc.finished); ++i) {
    await page.waitForTimeout(200);
    osc = await viewState(page, 'oscillation');
  }
  const oscillations = osc ? osc.result.events.filter((e) => e.type === 'oscillation').length : 0;
  check(osc && osc.algo === 'modified-apf' && osc.status === 'local_minimum' && oscillations > 0,
    'the "modified APF" button reloads its view: oscillations found, then the local minimum',
    osc ? `${osc.algo} ${osc.status}, ${oscillations} oscillation events` : 'no state');
  const version = await page.evaluate(() => [window.fieldstarGuide.version, document.getElementById('version').textContent]);
  const pageVersion = (await viewState(page, names[0])).version;
  check(version[0] === pageVersion && version[1] === pageVersion, 'the guide shows the build\'s version', `${version} / ${pageVersion}`);
  await context.close();
}

async function withoutJavaScript(browser, problems) {
  const context = await browser.newContext({ viewport: { width: 1000, height: 800 }, javaScriptEnabled: false });
  const page = await context.newPage();
  watch(page, 'no-js', problems);
  await page.goto(guideUrl, { waitUntil: 'load' });
  const figures = await page.evaluate(async () => {
    const out = [];
    for (const v of document.querySelectorAll('fieldstar-view')) {
      const img = v.querySelector('img');
      v.scrollIntoView();
      if (img && !img.complete) await new Promise((r) => { img.onload = img.onerror = r; });
      const caption = v.closest('figure') && v.closest('figure').querySelector('figcaption');
      out.push({ name: v.dataset.figure, svg: img ? img.currentSrc : '', width: img ? img.naturalWidth : 0,
                 shown: img ? img.getBoundingClientRect().height : 0, caption: caption ? caption.textContent.length : 0,
                 frame: !!v.querySelector('iframe') });
    }
    const buttons = [...document.querySelectorAll('.try')].filter((t) => getComputedStyle(t).display !== 'none').length;
    return { out, buttons };
  }).catch((e) => ({ out: [], buttons: -1, error: e.message }));
  // javaScriptEnabled: false stops page scripts; evaluate still runs in the utility world.
  const bad = figures.out.filter((f) => !/figures\/[\w-]+\.svg$/.test(f.svg) || f.width < 100 || f.shown < 100 || f.caption < 80 || f.frame);
  check(figures.out.length >= 6 && bad.length === 0, 'without JavaScript every view shows its still figure and caption',
    bad.length ? JSON.stringify(bad[0]) : `${figures.out.length} figures${figures.error ? `, ${figures.error}` : ''}`);
  check(figures.buttons === 0, 'without JavaScript the buttons are hidden', `${figures.buttons} shown`);
  await page.screenshot({ path: path.join(outDir, 'guide-no-js.png'), fullPage: false });
  await context.close();
}

async function phone(browser, problems) {
  const context = await browser.newContext({ viewport: { width: 390, height: 800 }, deviceScaleFactor: 2, isMobile: true, hasTouch: true });
  const page = await context.newPage();
  watch(page, 'guide-phone', problems);
  await page.goto(guideUrl, { waitUntil: 'load' });
  await page.waitForFunction(() => window.fieldstarGuide && window.fieldstarGuide.views.field.ready_ms !== null, null, { timeout: VIEW_TIMEOUT_MS });
  const sizes = await page.evaluate(() => ({
    scroll: document.documentElement.scrollWidth,
    views: [...document.querySelectorAll('fieldstar-view')].map((v) => { const r = v.getBoundingClientRect(); return [r.width, r.height]; }),
  }));
  check(sizes.scroll <= 390 && sizes.views.every(([w, h]) => w >= 340 && w <= 370 && h > 250 && h <= 800 * 0.78 + 1),
    'on a phone the views take the column\'s width and most of a screen at most; no sideways scroll',
    `scrollWidth ${sizes.scroll}, views ${sizes.views.map(([w, h]) => `${Math.round(w)}x${Math.round(h)}`).join(' ')}`);
  await page.evaluate(() => document.querySelector('fieldstar-view[data-figure="handoffs"]').scrollIntoView({ block: 'center' }));
  const handoffs = await untilDone(page, 'handoffs');
  check(handoffs && handoffs.layout.mode === 'compact' && handoffs.layout.map[2] - handoffs.layout.map[0] === handoffs.layout.display[2],
    'on a phone the full-UI view folds its panels behind its bar', handoffs ? `${handoffs.layout.mode}, map ${handoffs.layout.map}` : 'none');
  // One finger drags the goal of the first view (the demo's touch input, inside the iframe).
  await page.evaluate(() => document.querySelector('fieldstar-view[data-figure="field"]').scrollIntoView({ block: 'center' }));
  let s = await untilDone(page, 'field');
  const box = await page.evaluate(() => { const r = document.querySelector('fieldstar-view[data-figure="field"]').getBoundingClientRect(); return [r.left, r.top]; });
  const at = (c) => [box[0] + s.view.origin[0] + (c[0] + 0.5) * s.view.scale, box[1] + s.view.origin[1] + (c[1] + 0.5) * s.view.scale];
  const from = at(s.goal), to = at([s.goal[0] - 60, s.goal[1] + 40]);
  const cdp = await context.newCDPSession(page);
  const touch = (type, pts) => cdp.send('Input.dispatchTouchEvent', { type, touchPoints: pts.map((p, i) => ({ x: p[0], y: p[1], id: i })) });
  await touch('touchStart', [from]);
  for (let i = 1; i <= 6; ++i) await touch('touchMove', [[from[0] + (to[0] - from[0]) * i / 6, from[1] + (to[1] - from[1]) * i / 6]]);
  await touch('touchEnd', []);
  await page.waitForTimeout(500);
  const goal0 = s.goal;
  s = await viewState(page, 'field');
  const moved = Math.hypot(s.goal[0] - (goal0[0] - 60), s.goal[1] - (goal0[1] + 40));
  check(moved < 3, 'on a phone a finger drags a view\'s goal', `goal ${goal0} -> ${s.goal}`);
  await page.screenshot({ path: path.join(outDir, 'guide-phone.png') });
  await context.close();
}

async function main() {
  const browser = await launch();
  const problems = [];
  try {
    await scrollThrough(browser, problems);
    await withoutJavaScript(browser, problems);
    await phone(browser, problems);
  } finally {
    await browser.close();
  }
  check(problems.length === 0, 'no console or page errors in the guide and its views', problems.slice(0, 5).join(' | '));
  finish('guide');
}

run(main);
