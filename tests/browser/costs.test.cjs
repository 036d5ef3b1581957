// Browser tests of the demo's terrain costs: the swamp scenario's costs as the CLI's; load({costs}) with the scenario's cost regions plans
// as `fieldstar plan` plans on a copy of the scenario file with the same "costs" (status, length,
// cost, path); a cost stroke painted with the real mouse raises state().cost; its permalink opens
// the same costs and plan; the cost layer draws another picture than the field.
// Run by tests/browser/run with FS_DEMO_URL, FS_OUT and FS_CLI. Prints one "ok"/"not ok" line per
// check; exits 1 on any failure.
'use strict';

const fs = require('fs');
const os = require('os');
const path = require('path');
const { spawnSync } = require('child_process');
const { env, launch, check, watch: watchInto, waitFinished, finish, run, toScreen, clickItem: clickPageItem, desktopContext, drag } = require('./harness.cjs');

const { root, base, outDir, cli } = env;

// The regions both the page and the CLI get: a full-height band of cost 3 that every route crosses
// and a milder block near the start (cost units; the scenario's "costs" syntax, docs/embedding.md).
const regions = [{ rect: [200, 0, 230, 359], cost: 3 }, { rect: [60, 250, 120, 330], cost: 2.5 }];

// `fieldstar plan` on a copy of case1.json with the regions as its "costs".
function cliPlanWithCosts(algo) {
  const scenario = JSON.parse(fs.readFileSync(path.join(root, 'assets', 'scenarios', 'case1.json'), 'utf8'));
  scenario.costs = regions;
  const dir = fs.mkdtempSync(path.join(os.tmpdir(), 'fieldstar-costs-'));
  const file = path.join(dir, 'case1-costs.json');
  fs.writeFileSync(file, JSON.stringify(scenario));
  try {
    const r = spawnSync(cli, ['plan', '--format', 'json', '--scenario', file, '--algo', algo], { encoding: 'utf8', maxBuffer: 64 << 20 });
    if (r.status !== 0) throw new Error(`fieldstar plan --scenario ${file}: exit ${r.status}: ${r.stderr}`);
    return JSON.parse(r.stdout);
  } finally {
    fs.rmSync(dir, { recursive: true, force: true });
  }
}

async function main() {
  const browser = await launch();
  const problems = [];
  const watch = (page) => watchInto(page, '', problems);
  try {
    const context = await desktopContext(browser);
    const page = await context.newPage();
    watch(page);
    // 0. A scenario with "costs" (swamp) plays with them, as `fieldstar plan --scenario swamp`.
    await page.goto(`${base}?scenario=swamp&algo=astar&speed=max`, { waitUntil: 'load' });
    await page.evaluate(() => window.fieldstarReady);
    const swamp = await waitFinished(page, 30000);
    if (cli) {
      const r = spawnSync(cli, ['plan', '--format', 'json', '--scenario', 'swamp', '--algo', 'astar'], { encoding: 'utf8', maxBuffer: 64 << 20 });
      const c = r.status === 0 ? JSON.parse(r.stdout) : {};
      check(swamp.map.costed > 0 && swamp.cost === c.cost && swamp.result.status === c.status && swamp.result.length === c.length,
        'scenario swamp: state().cost, status and length equal fieldstar plan --scenario swamp',
        `page cost ${swamp.cost}, length ${swamp.result.length}; CLI cost ${c.cost}, length ${c.length}`);
    }

    await page.goto(`${base}?scenario=case1&algo=astar&speed=max`, { waitUntil: 'load' });
    await page.evaluate(() => window.fieldstarReady);
    const plain = await waitFinished(page, 30000);
    check(plain.finished && plain.cost === plain.length, 'without costs state().cost is the length', `cost ${plain.cost}, length ${plain.length}`);

    // 1. load({costs}) against the CLI on the same scenario with the same regions.
    const loaded = await page.evaluate((r) => window.fieldstar.load({ costs: r, speed: 'max' }), regions);
    check(!loaded.error && loaded.map.costed > 0, 'load({costs: [{rect, cost}]}) takes the regions', loaded.error || `${loaded.map.costed} cells cost more than 1`);
    const s = await waitFinished(page, 30000);
    if (!cli) {
      check(false, 'the CLI to compare the costs with (FS_CLI)', 'not given');
    } else {
      const c = cliPlanWithCosts('astar');
      check(s.cost === c.cost && s.result.status === c.status && s.result.length === c.length,
        'state().cost, status and length equal fieldstar plan on the scenario with those costs',
        `page cost ${s.cost}, length ${s.result.length}; CLI cost ${c.cost}, length ${c.length}`);
      check(JSON.stringify(s.result.path) === JSON.stringify(c.path), 'the same path as the CLI', `${c.path.length} points`);
      check(c.cost > c.length && c.cost > plain.cost, 'the costs count: cost above the length and the uniform run\'s', `${c.cost} > ${c.length}`);
      const planned = await page.evaluate((r) => window.fieldstar.plan({ scenario: 'case1', algo: 'astar', costs: r, path: false, events: false }), regions);
      check(planned.cost === c.cost, 'plan({scenario, costs}) answers the CLI\'s cost too', `${planned.cost}`);
    }

    // 2. The cost layer draws another picture than the potential.
    await page.evaluate(() => window.fieldstar.load({ layers: 'total,path,legend', autoplay: false }));
    await page.waitForTimeout(300);
    const off = await page.screenshot();
    const on = await page.evaluate(() => window.fieldstar.load({ layers: 'total,path,legend,cost', autoplay: false }));
    await page.waitForTimeout(300);
    const shown = await page.screenshot({ path: path.join(outDir, 'costs-layer.png') });
    check(on.layers === 'total,path,legend,cost' && !shown.equals(off), 'layers "cost" draws the cost layer (another picture)', on.layers);

    // 3. The cost brush with the real mouse: a stroke through the start (begun beside it, so it
    // does not drag the start) makes every route leave through costly cells.
    const before = await page.evaluate(() => window.fieldstar.load({ costs: [], layers: 'total,path,legend', speed: 'max' }));
    let t = await waitFinished(page, 30000);
    check(before.map.costed === 0 && t.cost === t.length, 'load({costs: []}) clears the costs', `cost ${t.cost}`);
    const clickItem = (name) => clickPageItem(page, name);
    await clickItem('tool:cost');
    const a = toScreen(t.view, [t.start[0] - 12, t.start[1]]), b = toScreen(t.view, [t.start[0] + 12, t.start[1]]);
    await drag(page, a, b);
    await clickItem('tool:pan');
    const painted = await waitFinished(page, 30000);
    check(painted.map.costed > 0 && painted.cost > painted.length && painted.cost > t.cost && painted.cost === painted.result.cost,
      'a cost stroke around the start raises state().cost above the length', `${painted.map.costed} cells painted; cost ${t.cost} -> ${painted.cost}`);

    // 4. Its permalink opens the same costs and the same plan.
    const link = await page.evaluate(() => window.fieldstar.permalink());
    const again = await context.newPage();
    watch(again);
    await again.goto(link.replace(/^.*index\.html/, `${base}index.html`), { waitUntil: 'load' });
    await again.evaluate(() => window.fieldstarReady);
    const opened = await waitFinished(again, 30000);
    check(opened.map.costed === painted.map.costed && opened.cost === painted.cost &&
      JSON.stringify(opened.result.path) === JSON.stringify(painted.result.path),
      'the permalink opens the same costs, cost and path', `${opened.map.costed} cells, cost ${opened.cost}`);
  } finally {
    await browser.close();
  }
  check(problems.length === 0, 'cost pages: no console errors or page errors', problems.join(' | ') || 'none');
  finish('cost browser');
}

run(main);
