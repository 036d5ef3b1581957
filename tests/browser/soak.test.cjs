// Browser test of a long session (docs/robustness.md, "Long sessions"): after a warm-up round,
// 1,500 plan() calls (every planner, terrain costs, a robot radius, maps of the caller's own and
// bad requests), 200 replays and at least 10,000 simulation ticks, in 20 rounds, grow
// state().memory.heap_in_use (bytes malloc holds in the wasm heap) by at most 4 MB. The same
// session natively under LeakSanitizer is the UI test "a long session: ...". Run by
// tests/browser/run (FS_DEMO_URL); prints the heap after every round and the time taken (the
// time is not asserted).
'use strict';

const { env, launch, check, watch, waitFor, waitFinished, finish, run, desktopContext } = require('./harness.cjs');

const { base } = env;

// The native test's requests (tests/ui/ui_faults.cpp, kSoakPlans), as JS objects.
const PLANS = [
  { scenario: 'utrap', algo: 'astar' },
  { scenario: 'utrap', algo: 'hybrid' },
  { scenario: 'two_traps', algo: 'theta', path: false },
  { scenario: 'narrow_passage', algo: 'jps' },
  { scenario: 'utrap', algo: 'apf' },
  { scenario: 'two_traps', algo: 'modified-apf', events: false },
  { scenario: 'narrow_passage', algo: 'hybrid-paper' },
  { scenario: 'swamp', algo: 'astar' },
  { scenario: 'moving_door', algo: 'hybrid', radius: 0.8 },
  { map: 'type octile\nheight 6\nwidth 10\nmap\n..........\n.@@@@@@@@.\n.......@..\n.@@@@@.@..\n.@.....@..\n..........\n', algo: 'theta' },
  { map: { width: 40, height: 30, obstacles: [{ rect: [10, 0, 12, 20] }] }, start: [2, 2], goal: [37, 27], algo: 'hybrid',
    costs: [{ rect: [15, 5, 25, 25], cost: 6 }] },
  { scenario: 'nowhere' },
  { scenario: 'utrap', start: [5000, 3] },
  { algo: 'hybrid', 'max-iterations': '-1' },
  '{not json',  // a string: the options' JSON is then not an object
];
const PLANS_PER_ROUND = 75, REPLAYS_PER_ROUND = 10, ROUNDS = 20, TICKS_PER_ROUND = 500;

// One round, as the native test's soakRound: a hybrid run replayed at ten iterations, 75 plans,
// then simulations of moving_corridor until 500 more ticks have passed.
async function round(page, n) {
  await page.evaluate(() => window.fieldstar.load({ scenario: 'utrap', algo: 'hybrid', speed: 'max', simulate: false }));
  const s = await waitFinished(page, 60000);
  const last = s.result.iterations;
  n.replays += await page.evaluate(({ last, count }) => {
    let done = 0;
    for (let k = 0; k < count; ++k) done += window.fieldstar.replay(k === count - 1 ? null : Math.floor(last * k / count)).replay ? 1 : 0;
    return done;
  }, { last, count: REPLAYS_PER_ROUND });
  const planned = await page.evaluate(({ plans, from, count }) => {
    let errors = 0;
    for (let k = 0; k < count; ++k) {
      const options = plans[(from + k) % plans.length];
      try {
        window.fieldstar.plan(options);
      } catch (e) {
        ++errors;
      }
    }
    return errors;
  }, { plans: PLANS, from: n.plans, count: PLANS_PER_ROUND });
  n.plans += PLANS_PER_ROUND;
  n.errors += planned;
  for (let ticks = 0; ticks < TICKS_PER_ROUND;) {
    await page.evaluate(() => window.fieldstar.load({ scenario: 'moving_corridor', simulate: true, speed: 'max' }));
    const sim = await waitFor(page, (st) => st.simulation.active && st.simulation.status !== 'running', 120000);
    ticks += sim.simulation.ticks;
    n.ticks += sim.simulation.ticks;
  }
}

async function main() {
  const browser = await launch();
  const problems = [];
  try {
    const context = await desktopContext(browser);
    const page = await context.newPage();
    watch(page, 'soak', problems);
    await page.goto(`${base}?scenario=utrap&algo=hybrid&speed=max`, { waitUntil: 'load' });
    await page.evaluate(() => window.fieldstarReady);
    await waitFinished(page, 60000);
    const t0 = Date.now();
    const warmUp = { plans: 0, errors: 0, replays: 0, ticks: 0 };
    await round(page, warmUp);
    const m0 = (await page.evaluate(() => window.fieldstar.state())).memory;
    const n = { plans: 0, errors: 0, replays: 0, ticks: 0 };
    const heaps = [];
    for (let k = 0; k < ROUNDS; ++k) {
      await round(page, n);
      heaps.push((await page.evaluate(() => window.fieldstar.state())).memory.heap_in_use);
    }
    const m1 = (await page.evaluate(() => window.fieldstar.state())).memory;
    const mb = (b) => (b / 1048576).toFixed(2);
    const growth = (m1.heap_in_use - m0.heap_in_use) / 1048576;
    console.log(`# long session: ${n.plans} plans (${n.errors} refused), ${n.replays} replays, ${n.ticks} simulation ticks ` +
                `in ${((Date.now() - t0) / 1000).toFixed(1)} s; heap_in_use ${mb(m0.heap_in_use)} MB after the warm-up, ` +
                `${mb(m1.heap_in_use)} MB at the end (${growth >= 0 ? '+' : ''}${growth.toFixed(3)} MB); wasm memory ` +
                `${mb(m0.wasm_bytes)} -> ${mb(m1.wasm_bytes)} MB; per round: ${heaps.map(mb).join(' ')}`);
    check(typeof m0.wasm_bytes === 'number' && m0.wasm_bytes >= 64 * 1048576 && m0.heap_in_use > 0 && m0.heap_in_use < m0.wasm_bytes,
      'state().memory reports wasm_bytes and heap_in_use', `${m0.wasm_bytes} / ${m0.heap_in_use}`);
    check(n.plans === 1500 && n.errors === 400, '1,500 plans, the 400 bad ones refused', `${n.plans}, ${n.errors}`);
    check(n.replays === 200, '200 replays', n.replays);
    check(n.ticks >= 10000, 'at least 10,000 simulation ticks', n.ticks);
    check(growth <= 4, 'heap_in_use grows by at most 4 MB after the warm-up', `${growth.toFixed(3)} MB`);
    check(problems.length === 0, 'no page errors or console errors', problems.slice(0, 5).join(' | ') || 'none');
  } finally {
    await browser.close();
  }
  finish('long-session');
}

run(main);
