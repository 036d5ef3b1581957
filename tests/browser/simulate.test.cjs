// Browser tests of the demo's simulation (web/app/simulation_view.hpp): scenarios with moving
// obstacles played in the page end as `fieldstar simulate --format json` ends them (the same core
// Simulation, the same dt), load({simulate}) switches it, and a real mouse drag moves a disc.
// Run by tests/browser/run after demo.test.cjs, with the same FS_DEMO_URL, FS_OUT and FS_CLI.
// Prints one "ok"/"not ok" line per check; exits 1 on any failure.
'use strict';

const path = require('path');
const { spawnSync } = require('child_process');
const { env, launch, check, watch, waitFor, finish, run, desktopContext } = require('./harness.cjs');

const { base, outDir, cli } = env;

function cliSimulate(scenario) {
  const r = spawnSync(cli, ['simulate', '--format', 'json', '--scenario', scenario], { encoding: 'utf8', maxBuffer: 64 << 20 });
  if (r.status !== 0 && r.status !== 1) throw new Error(`fieldstar simulate --scenario ${scenario}: exit ${r.status}: ${r.stderr}`);
  return JSON.parse(r.stdout);
}

// The fields of the CLI's simulate JSON that differ in the page's state().simulation.result.
function differences(page, cliRun) {
  const out = [];
  for (const k of Object.keys(cliRun)) {
    if (k === 'trajectory') continue;  // the page leaves the per-tick trajectory out of state()
    if (k.endsWith('_ms')) {  // planner times: numbers on both sides, never equal across two runs
      if (typeof page[k] !== 'number') out.push(`${k} is not a number`);
      continue;
    }
    if (JSON.stringify(page[k]) !== JSON.stringify(cliRun[k])) out.push(`${k}: page ${JSON.stringify(page[k]).slice(0, 80)} vs CLI ${JSON.stringify(cliRun[k]).slice(0, 80)}`);
  }
  return out;
}

// Until the simulation has finished.
function waitSimulated(page, timeoutMs) { return waitFor(page, (s) => s.simulation && s.simulation.finished, timeoutMs); }

function compareWithCli(s, scenario) {
  const sim = s.simulation || {};
  check(sim.active === true && sim.finished === true, `${scenario}: the page simulates it to the end`, `${sim.status} at t ${sim.time}`);
  if (!cli) {
    check(false, 'the CLI to compare the simulation with (FS_CLI)', 'not given');
    return;
  }
  const c = cliSimulate(scenario);
  check(sim.status === c.status && sim.replans === c.replans && sim.plans === c.plans && sim.time === c.time,
    `${scenario}: status, replans, plans and final time equal fieldstar simulate's`,
    `page ${sim.status}, ${sim.replans} replans, ${sim.plans} plans, t ${sim.time}; CLI ${c.status}, ${c.replans}, ${c.plans}, t ${c.time}`);
  const diff = differences(sim.result || {}, c);
  check(diff.length === 0, `${scenario}: state().simulation.result = fieldstar simulate --format json, field by field (trajectory aside)`,
    diff.join('; ') || `${Object.keys(c).length - 1} fields, ${c.events.length} events`);
  const replans = (sim.result.events || []).filter((e) => e.type === 'replan');
  check(replans.length === c.replans && replans.every((e) => typeof e.reason === 'string'), `${scenario}: each replan event has its reason`,
    replans.map((e) => e.reason).join(','));
}

async function main() {
  const browser = await launch();
  const problems = [];
  try {
    const context = await desktopContext(browser);
    const page = await context.newPage();
    watch(page, '', problems);

    // 1. A scenario with moving obstacles from the URL: simulated at once, played to the end.
    await page.goto(`${base}?scenario=moving_corridor&speed=max`, { waitUntil: 'load' });
    await page.evaluate(() => window.fieldstarReady);
    const s = await waitSimulated(page, 120000);
    compareWithCli(s, 'moving_corridor');
    check(Array.isArray(s.simulation.robot) && s.simulation.robot.length === 2 && s.simulation.discs.length === 3,
      'state().simulation has the robot [x, y] and the discs where they are', JSON.stringify(s.simulation.robot));
    await page.screenshot({ path: path.join(outDir, 'simulate-moving-corridor.png') });

    // 2. load({scenario, simulate: true}) through the JS API.
    const loaded = await page.evaluate(() => window.fieldstar.load({ scenario: 'moving_door', simulate: true, speed: 'max' }));
    check(loaded.simulation.active === true && loaded.simulation.time === 0, 'load({scenario: "moving_door", simulate: true}) starts a run at t = 0',
      `${loaded.simulation.status}, t ${loaded.simulation.time}`);
    compareWithCli(await waitSimulated(page, 120000), 'moving_door');
    const off = await page.evaluate(() => window.fieldstar.load({ scenario: 'moving_corridor', simulate: false }));
    check(off.simulation.active === false && off.simulation.moving.length === 3, 'load({simulate: false}) plans on the still map',
      JSON.stringify({ active: off.simulation.active, moving: off.simulation.moving.length }));

    // 3. A bigger map: its plans may not fit a frame's budget and run over frames; the run still
    // ends as the CLI's does.
    await page.evaluate(() => window.fieldstar.load({ scenario: 'moving_hall', simulate: true, speed: 'max' }));
    const hall = await waitSimulated(page, 180000);
    compareWithCli(hall, 'moving_hall');
    console.log(`#   moving_hall in the page: ${hall.simulation.held_frames} frames held for a plan, ${hall.simulation.plans} plans`);

    // 4. A real mouse drag moves a disc's whole path (paused at t = 0: the disc is at its first point).
    const paused = await page.evaluate(() => window.fieldstar.load({ scenario: 'moving_corridor', simulate: true, autoplay: false }));
    await page.waitForTimeout(200);
    const v = (await page.evaluate(() => window.fieldstar.state())).view;
    const toScreen = (c) => [v.origin[0] + (c[0] + 0.5) * v.scale, v.origin[1] + (c[1] + 0.5) * v.scale];
    const first = paused.simulation.moving[0].path;
    const from = toScreen(first[0]), to = toScreen([first[0][0] + 5, first[0][1] + 1]);
    await page.mouse.move(from[0], from[1]);
    await page.mouse.down();
    await page.mouse.move(to[0], to[1], { steps: 6 });
    await page.mouse.up();
    await page.waitForTimeout(200);
    const dragged = (await page.evaluate(() => window.fieldstar.state())).simulation;
    const moved = dragged.moving[0].path;
    const dx = moved[0][0] - first[0][0], dy = moved[0][1] - first[0][1];
    const tol = 1.5 / v.scale;
    check(Math.abs(dx - 5) < tol && Math.abs(dy - 1) < tol && Math.abs(moved[1][0] - first[1][0] - dx) < 1e-3 &&
      Math.abs(dragged.discs[0][0] - moved[0][0]) < 1e-3 && dragged.time === 0,
      'a mouse drag shifts the disc\'s whole path; the run stays where it was', `shift (${dx.toFixed(3)}, ${dy.toFixed(3)})`);
  } finally {
    await browser.close();
  }
  check(problems.length === 0, 'simulation pages: no console errors or page errors', problems.join(' | ') || 'none');
  finish('simulation browser');
}

run(main);
