// Browser tests of the page's faults (docs/robustness.md, "The page's faults"): the WebGL context
// lost and restored (WEBGL_lose_context), the postMessage boundary under 20,000 junk, oversized and
// failing messages, maps past the page's memory budget, and messages that are not UTF-8. Whatever
// happens, the map, its edits and the run survive, and plan() and state() answer. Run by
// tests/browser/run (FS_DEMO_URL, FS_OUT); one "ok"/"not ok" line per check, the figures printed.
// Only behaviour is asserted: the times are printed, never compared with a bound.
'use strict';

const http = require('http');
const path = require('path');
const { env, launch, check, watch, waitFor, waitFinished, finish, run, desktopContext } = require('./harness.cjs');

const { base, outDir } = env;

// Distinct colours of a screenshot (of `clip` when given), decoded by the browser in `scratch`.
async function screenshotColours(page, scratch, clip, file) {
  const png = await page.screenshot(clip ? { clip, path: file } : { path: file });
  return scratch.evaluate(async (b64) => {
    const img = new Image();
    img.src = `data:image/png;base64,${b64}`;
    await img.decode();
    const c = document.createElement('canvas');
    c.width = img.width;
    c.height = img.height;
    const g = c.getContext('2d');
    g.drawImage(img, 0, 0);
    const d = g.getImageData(0, 0, c.width, c.height).data;
    const seen = new Set();
    for (let i = 0; i < d.length; i += 4) seen.add((d[i] << 16) | (d[i + 1] << 8) | d[i + 2]);
    return seen.size;
  }, png.toString('base64'));
}

// 1. WEBGL_lose_context: pixels before, a blank canvas and the notice during (plan() and state()
// answering, a load() playing), pixels again after.
async function contextLoss(context, scratch, problems) {
  const page = await context.newPage();
  watch(page, 'context loss', problems);
  await page.goto(`${base}?scenario=case2&algo=hybrid&speed=max`, { waitUntil: 'load' });
  await page.evaluate(() => window.fieldstarReady);
  await waitFinished(page, 60000);
  // A map edit first (through the API: a wall the run must go round), so that its survival counts.
  const edited = await page.evaluate(() => window.fieldstar.load({ costs: [{ rect: [200, 100, 240, 140], cost: 9 }], speed: 'max' }));
  check(!edited.error && edited.map.costed > 0, 'a cost patch is on the map before the loss', edited.error || `${edited.map.costed} cells`);
  let s = await waitFinished(page, 60000);
  await page.waitForTimeout(300);
  const below = { x: 0, y: 120, width: 1280, height: 680 };  // under the notice's place
  const before = await screenshotColours(page, scratch, below, path.join(outDir, 'context-before.png'));
  check(before > 100, 'before the loss the page draws the map', `${before} colours`);
  const framesBefore = s.frames;

  await page.evaluate(() => {
    const gl = document.getElementById('canvas').getContext('webgl2');
    window.fieldstarLoseContext = gl.getExtension('WEBGL_lose_context');
    window.fieldstarLoseContext.loseContext();
  });
  s = await waitFor(page, (st) => st.graphics && st.graphics.context_lost, 10000);
  check(s.graphics.context_lost === true && s.graphics.losses === 1, 'state().graphics reports the loss', JSON.stringify(s.graphics));
  await page.waitForTimeout(300);
  const during = await screenshotColours(page, scratch, below, path.join(outDir, 'context-lost.png'));
  check(during <= 2, 'during the loss the canvas is blank', `${during} colours`);
  const notice = await page.evaluate(() => {
    const n = document.getElementById('context-lost');
    return n && getComputedStyle(n).display !== 'none' ? n.textContent : '';
  });
  check(/graphics context/.test(notice) && /kept/.test(notice), 'the page shows a notice during the loss', notice.slice(0, 60));
  const planned = await page.evaluate(() => window.fieldstar.plan({ scenario: 'case1', algo: 'astar', path: false, events: false }));
  check(planned.status === 'reached', 'plan() answers during the loss', planned.status);
  const loaded = await page.evaluate(() => window.fieldstar.load({ algo: 'theta', speed: 'max' }));
  check(!loaded.error && loaded.algo === 'theta', 'load() answers during the loss', loaded.error || loaded.algo);
  s = await waitFinished(page, 60000);
  check(s.result.status === 'reached' && s.frames > framesBefore, 'the run plays during the loss (frames go on, nothing is drawn)',
    `${s.result.status}, ${s.frames - framesBefore} frames`);
  check(s.map.costed === edited.map.costed, 'the cost patch is still on the map', `${s.map.costed} cells`);

  await page.evaluate(() => window.fieldstarLoseContext.restoreContext());
  s = await waitFor(page, (st) => st.graphics.restores === 1 && !st.graphics.context_lost, 10000);
  check(s.graphics.restores === 1 && s.graphics.context_lost === false, 'state().graphics reports the restore', JSON.stringify(s.graphics));
  const restoredAt = s.frames;
  await waitFor(page, (st) => st.frames > restoredAt + 5, 10000);
  await page.waitForTimeout(300);
  const theta = await screenshotColours(page, scratch, below, path.join(outDir, 'context-restored.png'));
  check(theta > 100, 'after the restore the page draws the map again (the run loaded during the loss)', `${theta} colours`);
  // Back to the run of before the loss: the same picture as then (within a few colours of
  // anti-aliasing).
  await page.evaluate(() => window.fieldstar.load({ algo: 'hybrid', speed: 'max' }));
  await waitFinished(page, 60000);
  await page.waitForTimeout(300);
  const after = await screenshotColours(page, scratch, below, path.join(outDir, 'context-restored-hybrid.png'));
  check(Math.abs(after - before) <= before / 10, 'the same run draws as before the loss',
    `${before} colours before, ${during} during, ${after} after`);
  const hidden = await page.evaluate(() => getComputedStyle(document.getElementById('context-lost')).display === 'none');
  check(hidden, 'the notice goes away with the restore');
  s = await page.evaluate(() => window.fieldstar.state());
  check(s.algo === 'hybrid' && s.map.costed === edited.map.costed && s.result.status === 'reached',
    'the map and its costs are those of before the loss', `${s.algo}, ${s.map.costed} cells, ${s.result.status}`);
  console.log(`# context loss: ${before} colours before, ${during} during, ${after} after`);
  await page.close();
}

// 2. The postMessage boundary: a docs page on another origin posts 20,000 messages into the embed
// (junk, oversized, failing), waits for the answers the well-formed ones are owed, then plans.
async function messageBoundary(context, problems) {
  const demoUrl = new URL(base);
  const hostHtml = `<!doctype html><meta charset="utf-8"><title>docs page</title>
<script src="${demoUrl.href}fieldstar-embed.js"></script>
<fieldstar-view id="view" src="${demoUrl.href}index.html" scenario="case1" algo="astar" ui="minimal" autoplay="0"
                style="width:640px;height:400px"></fieldstar-view>`;
  const server = http.createServer((req, res) => {
    res.writeHead(200, { 'Content-Type': 'text/html; charset=utf-8' });
    res.end(hostHtml);
  });
  await new Promise((resolve) => server.listen(0, '127.0.0.1', resolve));
  const page = await context.newPage();
  watch(page, 'messages', problems);
  try {
    await page.goto(`http://127.0.0.1:${server.address().port}/docs.html`, { waitUntil: 'load' });
    const r = await page.evaluate(async () => {
      const api = await document.getElementById('view').ready;
      const frame = api.iframe.contentWindow, origin = new URL(api.iframe.src).origin;
      const answers = { oversized: 0, oversizedNamed: 0, failed: 0, refusedQueue: 0, other: [] };
      window.addEventListener('message', (e) => {
        const m = e.data;
        if (e.source !== frame || !m || typeof m.id !== 'string') return;
        if (m.id.startsWith('big-')) {
          answers.oversized++;
          if (/reads at most/.test(m.error || '')) answers.oversizedNamed++;
        } else if (m.id.startsWith('fail-')) {
          if (/requests are waiting \(at most 32/.test(m.error || '')) answers.refusedQueue++;
          else if (/unknown scenario/.test(m.error || '')) answers.failed++;
          else if (answers.other.length < 3) answers.other.push(String(m.error || m.result).slice(0, 120));
        }
      });
      const mb = 'x'.repeat(1 << 20), over = 'y'.repeat(9 * 1024 * 1024);
      let deep = { scenario: 'case1' };
      for (let k = 0; k < 70; ++k) deep = { inner: deep };
      const wide = new Array((1 << 20) + 10).fill(0);
      const junk = [null, 42, 'text', [1, 2], {}, { fieldstar: 2, id: 1, method: 'plan' }, { fieldstar: 1 },
        { fieldstar: 1, id: {}, method: 'plan' }, { fieldstar: 1, id: 'i'.repeat(100), method: 'plan' },
        { fieldstar: 1, id: 1, method: 5 }, { fieldstar: 1, id: 1, result: 'forged' },
        { fieldstar: 1, id: 1, method: 'plan', error: 'x' }, { fieldstar: '1', id: 1, method: 'plan' },
        { fieldstar: 1, id: NaN, method: 'state' }, { fieldstar: 2, blob: mb }];
      const t0 = performance.now();
      let posted = 0, megabytes = 0;
      const post = (m) => { frame.postMessage(m, origin); ++posted; };
      for (let k = 0; k < 15000; ++k) {
        const m = junk[k % junk.length];
        if (m && m.blob && megabytes >= 100) { post(junk[0]); continue; }
        if (m && m.blob) ++megabytes;
        post(m);
      }
      for (let k = 0; k < 1100; ++k) {  // past the options' bounds: size, values, nesting, not JSON
        const options = k < 20 ? { scenario: over } : k < 40 ? { map: wide } : k % 2 ? deep : { when: new Date(0) };
        post({ fieldstar: 1, id: `big-${k}`, method: 'plan', options });
      }
      for (let k = 0; k < 3900; ++k)  // well-formed, failing; a hundred of them carry 1 MB
        post({ fieldstar: 1, id: `fail-${k}`, method: 'plan', options: { scenario: k < 100 ? mb : `nowhere-${k}` } });
      const postedMs = performance.now() - t0;
      // The answers the 5,000 well-formed requests are owed, each one message (bounded: a broken
      // page must not hang the run; the checks then fail).
      for (let waited = 0; answers.oversized + answers.failed + answers.refusedQueue + answers.other.length < 5000 && waited < 1200; ++waited)
        await new Promise((resolve) => setTimeout(resolve, 50));
      const answeredMs = performance.now() - t0;
      const run = await api.plan({ scenario: 'case1', algo: 'astar', path: false, events: false });
      const planMs = performance.now() - t0 - answeredMs;
      const state = await api.state();
      // The element's own bound: 40 calls at once, 32 wait for answers, 8 are refused at once.
      const burst = await Promise.all(Array.from({ length: 40 }, () => api.state().then(() => 'ok', (e) => e.message)));
      return { posted, postedMs, answeredMs, planMs, answers, run: run.status, scenario: state.scenario,
               burstOk: burst.filter((b) => b === 'ok').length, burstRefused: burst.filter((b) => /at most 32/.test(b)).length };
    });
    const counts = await page.frames().find((f) => f.url().includes('index.html')).evaluate(() => window.fieldstarMessages);
    console.log(`# messages: ${r.posted} posted in ${r.postedMs.toFixed(0)} ms; their answers after ${r.answeredMs.toFixed(0)} ms; ` +
                `then plan() answered in ${r.planMs.toFixed(0)} ms; page counts ${JSON.stringify(counts)}`);
    check(r.posted === 20000, 'the docs page posted 20,000 messages', r.posted);
    check(counts.dropped === 15000, 'the 15,000 malformed ones are dropped without an answer', counts.dropped);
    check(r.answers.oversized === 1100 && r.answers.oversizedNamed === 1100 && counts.refused_size === 1100,
      'the 1,100 oversized ones are refused with the limits named', `${r.answers.oversizedNamed} of ${r.answers.oversized}`);
    check(r.answers.failed + r.answers.refusedQueue === 3900 && r.answers.other.length === 0,
      'each of the 3,900 failing requests gets one answer: the error, or the queue\'s limit',
      `${r.answers.failed} served, ${r.answers.refusedQueue} refused at the limit${r.answers.other.length ? `; other: ${r.answers.other.join(' | ')}` : ''}`);
    check(counts.refused_queue === r.answers.refusedQueue && counts.max_queued <= 32,
      'at most 32 requests ever waited', `most waiting ${counts.max_queued}, refused ${counts.refused_queue}`);
    check(r.run === 'reached' && r.scenario === 'case1', 'then plan() answers, and state() shows the page as it was', `${r.run}, ${r.scenario}`);
    check(counts.max_waited <= 32, 'a request waited for at most 32 others to be served', counts.max_waited);
    check(r.burstOk === 32 && r.burstRefused === 8, 'the element lets 32 requests wait and refuses the 8 past them at once',
      `${r.burstOk} answered, ${r.burstRefused} refused`);
  } finally {
    await page.close();
    server.close();
  }
}

// 3. Maps past the page's budget (given to load() and dropped on the page) are refused with the
// CLI's "needs N MB, limit M MB"; messages that are not UTF-8 come back as errors. The map on
// screen and its edits stay.
async function budgetsAndBadText(context, problems) {
  const page = await context.newPage();
  watch(page, 'budget', problems);
  await page.goto(`${base}?scenario=case1&algo=astar&speed=max`, { waitUntil: 'load' });
  await page.evaluate(() => window.fieldstarReady);
  await waitFinished(page, 60000);
  const before = await page.evaluate(() => window.fieldstar.load({ costs: [{ rect: [10, 10, 30, 30], cost: 4 }], speed: 'max' }));
  await waitFinished(page, 60000);
  const big = 'type octile\nheight 8000\nwidth 8000\nmap\n';
  const loaded = await page.evaluate((text) => { try { window.fieldstar.load({ map: text }); return ''; } catch (e) { return e.message; } }, big);
  check(/needs \d+ MB, limit \d+ MB/.test(loaded), 'load() of a map past the budget is refused with needs N MB, limit M MB', loaded.slice(0, 120));
  await page.evaluate((text) => {
    const dt = new DataTransfer();
    dt.items.add(new File([text], 'big.map'));
    document.dispatchEvent(new DragEvent('drop', { dataTransfer: dt, bubbles: true, cancelable: true }));
  }, big);
  let s = await waitFor(page, (st) => st.notices.some((n) => /big\.map/.test(n)), 10000);
  const dropped = s.notices.find((n) => /big\.map/.test(n)) || '';
  check(/needs \d+ MB, limit \d+ MB/.test(dropped), 'a dropped map past the budget is refused with needs N MB, limit M MB', dropped.slice(0, 120));
  check(s.scenario === 'case1' && s.map.costed === before.map.costed && s.map.width === 460,
    'the map on screen and its costs stay', `${s.scenario}, ${s.map.width}x${s.map.height}, ${s.map.costed} cells`);
  // A map the page takes, on which the page's budget (1024 MB by the core's estimates, for
  // everything it runs at once) leaves no room for a hybrid plan() or the compare rows beside the
  // run on screen: both are refused with the figures; A*'s smaller plan() fits.
  const wide = `type octile\nheight 2400\nwidth 2400\nmap\n${`${'.'.repeat(2400)}\n`.repeat(2400)}`;
  const taken = await page.evaluate((text) => { try { return window.fieldstar.load({ map: text, autoplay: false }).map.width; } catch (e) { return e.message; } }, wide);
  check(taken === 2400, 'a 2400 x 2400 map is within the page\'s budget', taken);
  const hybrid = await page.evaluate(() => { try { return window.fieldstar.plan({ algo: 'hybrid', path: false, events: false }).status; } catch (e) { return e.message; } });
  check(/^fieldstar plan\(\): hybrid on a 2400x2400 map \(the page holds \d+ MB of its 1024 MB\) needs \d+ MB, limit \d+ MB/.test(hybrid),
    'plan() of the hybrid beside the run on screen is refused with the figures', hybrid.slice(0, 160));
  const astar = await page.evaluate(() => { try { return window.fieldstar.plan({ algo: 'astar', path: false, events: false }).status; } catch (e) { return e.message; } });
  check(astar === 'reached', 'plan() of A* fits beside it', astar.slice(0, 120));
  s = await page.evaluate(() => window.fieldstar.load({ compare: true, autoplay: false }));
  const compareNotice = s.notices.find((n) => /compare on a 2400x2400 map/.test(n)) || '';
  check(!s.compare.active && /needs \d+ MB, limit \d+ MB/.test(compareNotice), 'compare is refused with a notice naming the figures',
    compareNotice.slice(0, 160));
  const memory = s.memory;
  console.log(`# a 2400 x 2400 map on the page: heap_in_use ${(memory.heap_in_use / 1048576).toFixed(0)} MB, wasm memory ${(memory.wasm_bytes / 1048576).toFixed(0)} MB`);
  await page.evaluate(() => window.fieldstar.load({ scenario: 'case1', algo: 'astar', speed: 'max' }));
  await waitFinished(page, 60000);
  const again = await page.evaluate(() => window.fieldstar.load({ costs: [{ rect: [10, 10, 30, 30], cost: 4 }], speed: 'max' }));
  await waitFinished(page, 60000);
  // A value cut inside a UTF-8 character, quoted in the error: the answer is still a message.
  const odd = await page.evaluate(() => { try { window.fieldstar.plan({ algo: `a${'\u00e9'.repeat(30)}` }); return ''; } catch (e) { return e.message; } });
  check(/unknown algo/.test(odd), 'an option quoted cut inside a character is still a readable error', odd.slice(0, 80));
  const still = await page.evaluate(() => window.fieldstar.plan({ scenario: 'case1', algo: 'astar', path: false, events: false }));
  check(still.status === 'reached', 'and the page goes on answering', still.status);
  s = await page.evaluate(() => window.fieldstar.state());
  check(s.result.status === 'reached' && s.map.costed === again.map.costed, 'the run on screen is the one before', s.result.status);
  await page.close();
}

async function main() {
  const browser = await launch();
  const problems = [];
  try {
    const context = await desktopContext(browser);
    const scratch = await context.newPage();
    await contextLoss(context, scratch, problems);
    await messageBoundary(context, problems);
    await budgetsAndBadText(context, problems);
    check(problems.length === 0, 'no page errors or console errors', problems.slice(0, 5).join(' | ') || 'none');
  } finally {
    await browser.close();
  }
  finish('faults');
}

run(main);
