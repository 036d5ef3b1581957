// Shared by the browser tests (tests/browser/*.test.cjs): the environment tests/browser/run sets,
// how Chromium is launched, one "ok"/"not ok" line per check, and the waits on the page's state().
//   FS_DEMO_URL  http://127.0.0.1:PORT/   (the folder holding index.html)
//   FS_OUT       folder for screenshots and figures
//   FS_CLI       the native `fieldstar` CLI the page's results are compared with
'use strict';

const fs = require('fs');
const path = require('path');
const { chromium } = require('playwright-core');

const env = {
  root: path.resolve(__dirname, '..', '..'),
  base: process.env.FS_DEMO_URL || 'http://127.0.0.1:8080/',
  outDir: process.env.FS_OUT || path.resolve('browser-test-out'),
  cli: process.env.FS_CLI || '',
};
fs.mkdirSync(env.outDir, { recursive: true });

// Debian's Chromium with software WebGL2 (SwiftShader, so every machine draws the same) and no
// background traffic of its own.
const launchArgs = ['--use-angle=swiftshader', '--enable-unsafe-swiftshader', '--ignore-gpu-blocklist', '--no-sandbox',
  '--disable-background-networking', '--disable-component-update', '--disable-sync', '--disable-quic',
  '--no-first-run'];

function launch() {
  return chromium.launch({ executablePath: '/usr/bin/chromium', headless: true, args: launchArgs });
}

let failures = 0;
function check(ok, what, detail) {
  console.log(`${ok ? 'ok' : 'not ok'} - ${what}${detail !== undefined ? ` (${detail})` : ''}`);
  if (!ok) failures += 1;
  return ok;
}

// Collects `page`'s console errors and page errors into `into` (a new array when not given),
// each prefixed by `label` when there is one; returns the array.
function watch(page, label, into = []) {
  const prefix = label ? `${label}: ` : '';
  page.on('console', (m) => { if (m.type() === 'error') into.push(`${prefix}console error: ${m.text()}`); });
  page.on('pageerror', (e) => into.push(`${prefix}page error: ${e.message}`));
  return into;
}

// Polls state() until predicate(state) holds and returns that state; after timeoutMs it returns
// the last one (the bound only keeps a broken page from hanging the run: the checks then fail).
async function waitFor(page, predicate, timeoutMs) {
  const t0 = Date.now();
  for (;;) {
    const s = await page.evaluate(() => window.fieldstar.state());
    if (predicate(s) || Date.now() - t0 > timeoutMs) return s;
    await page.waitForTimeout(100);
  }
}

// Until the plan has finished.
function waitFinished(page, timeoutMs) { return waitFor(page, (s) => s.finished, timeoutMs); }

// The centre of an item's rectangle [x0, y0, x1, y1] of state().items, and a map cell's centre
// on the screen for a state().view ({origin, scale}) [CSS px].
const centre = (r) => [(r[0] + r[2]) / 2, (r[1] + r[3]) / 2];
const toScreen = (v, c) => [v.origin[0] + (c[0] + 0.5) * v.scale, v.origin[1] + (c[1] + 0.5) * v.scale];

// At least `ms` and two of the app's frames (state().frames): on a loaded machine one frame can
// take longer than the pause, and the app must see the press and the release in different
// frames. Frames that stop coming (a page in the background) end the wait after 5 s; a page
// that navigated away (no state() to ask) gets the plain pause.
async function pauseFrames(page, ms) {
  const frames = () => page.evaluate(() => window.fieldstar.state().frames).catch(() => null);
  const before = await frames();
  await page.waitForTimeout(ms);
  if (before === null) return;
  await page.waitForFunction((f) => window.fieldstar.state().frames >= f + 2, before, { polling: 10, timeout: 5000 })
    .catch(() => {});
}

// Clicks the page's item `name` (state().items) the way a person does: move, press, release,
// with pauses the app sees as separate frames.
async function clickItem(page, name) {
  const st = await page.evaluate(() => window.fieldstar.state());
  const at = centre(st.items[name]);
  await page.mouse.move(at[0], at[1]);
  await pauseFrames(page, 50);
  await page.mouse.down();
  await pauseFrames(page, 80);
  await page.mouse.up();
  await pauseFrames(page, 80);
}

// A person's drag from screen point a to b [CSS px] (the brush tools paint along it).
async function drag(page, a, b) {
  await page.mouse.move(a[0], a[1]);
  await page.mouse.down();
  await page.mouse.move(b[0], b[1], { steps: 8 });
  await page.mouse.up();
  await page.waitForTimeout(200);
}

// The desktop browser context every test starts with: 1280 x 800 CSS px at one device pixel each.
function desktopContext(browser) {
  return browser.newContext({ viewport: { width: 1280, height: 800 }, deviceScaleFactor: 1 });
}

// The last line (every check passed, or how many failed) and the exit code: 0 or 1.
function finish(what) {
  console.log(failures === 0 ? `# all ${what} checks passed` : `# ${failures} ${what} check(s) failed`);
  process.exit(failures === 0 ? 0 : 1);
}

// Runs the test's async main; an exception fails the run with its stack.
function run(main) { main().catch((e) => { console.error(e); process.exit(1); }); }

module.exports = { env, launchArgs, launch, check, watch, waitFor, waitFinished, finish, run, centre, toScreen, clickItem, drag, desktopContext };
