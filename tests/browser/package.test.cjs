// Tests of the npm package fieldstar-view (scripts/demo --pack), run by tests/browser/run with
// FS_PACKAGE = the tarball: installed offline with npm into an empty project, a page there imports
// the entry from node_modules/fieldstar-view/ (twice, and the classic script too) and points `src`
// at the package's own index.html; the element works, defines itself once and reports the
// package's version. The .d.ts is checked against the real API: `tsc --strict` compiles a
// consumer that uses it (Debian's node-typescript), and the names of its interfaces are compared
// with the keys of real answers (plan(), state(), events, the element's methods, the planner
// parameters as attributes) through TypeScript's own parser.
'use strict';

const fs = require('fs');
const os = require('os');
const path = require('path');
const { serveSite } = require(path.join(__dirname, '..', '..', 'scripts', 'lib', 'serve_site.cjs'));
const { spawnSync } = require('child_process');
const { env, launch, check, watch, finish, run } = require('./harness.cjs');

const tarball = process.env.FS_PACKAGE || '';
const TS_PATHS = ['/usr/share/nodejs/typescript', '/usr/lib/nodejs/typescript'];

function npmInstall(project) {
  fs.writeFileSync(path.join(project, 'package.json'), JSON.stringify({ name: 'consumer', version: '1.0.0', private: true }));
  return spawnSync('npm', ['install', '--offline', '--no-audit', '--no-fund', '--ignore-scripts', '--loglevel=error', tarball],
                   { cwd: project, encoding: 'utf8', env: { ...process.env, npm_config_update_notifier: 'false' }, timeout: 300000 });
}

const CONSUMER_PAGE = `<!doctype html>
<meta charset="utf-8"><link rel="icon" href="data:,"><title>a site using fieldstar-view</title>
<script src="node_modules/fieldstar-view/fieldstar-embed.js"></script>
<script type="module">
  import { FieldstarView, version } from './node_modules/fieldstar-view/fieldstar-view.js';
  import * as again from './node_modules/fieldstar-view/fieldstar-view.js?again';
  window.imported = { FieldstarView, version, again: again.FieldstarView === FieldstarView,
                      defined: customElements.get('fieldstar-view') === FieldstarView };
</script>
<fieldstar-view id="v" src="node_modules/fieldstar-view/index.html" scenario="case1" algo="apf" ui="minimal"
                speed="max" style="width:640px;height:420px"></fieldstar-view>`;

// TypeScript's parser over index.d.ts: {InterfaceName: [member names]} (and the class's).
function declaredNames(ts, dts) {
  const source = ts.createSourceFile('index.d.ts', fs.readFileSync(dts, 'utf8'), ts.ScriptTarget.ES2020, true);
  const names = {};
  const nameOf = (m) => (m.name ? m.name.text || m.name.escapedText : null);
  const visit = (node) => {
    if (ts.isInterfaceDeclaration(node) || ts.isClassDeclaration(node)) {
      const key = node.name.text;
      names[key] = (names[key] || []).concat(node.members.map(nameOf).filter(Boolean).map(String));
    }
    ts.forEachChild(node, visit);
  };
  visit(source);
  return names;
}

// A consumer in TypeScript, compiled with --strict against the installed package's types.
const CONSUMER_TS = `import FieldstarViewDefault, { FieldstarView, version, PlanResult, State, FieldstarViewApi } from 'fieldstar-view';
const el: FieldstarView | null = document.querySelector('fieldstar-view');
const v: string = version + FieldstarView.version + (el ? el.version : '');
async function use(view: FieldstarView): Promise<number> {
  const api: FieldstarViewApi = await view.ready;
  const run: PlanResult = await api.plan({ scenario: 'case1', algo: 'apf', parameters: { 'repulsive-gain': 1000 }, path: false });
  const s: State = await api.load({ scenario: 'utrap', algo: 'hybrid', speed: 'max', layers: 'total,path' });
  const link: string = await api.permalink();
  const r: State = await api.replay(10);
  const firstMinimum = (run.events || []).find((e) => e.type === 'local_minimum');
  return run.length + s.layout.map[2] + link.length + r.replay.iteration + (firstMinimum ? firstMinimum.at[0] : 0) + v.length;
}
if (el) use(el);
const same: typeof FieldstarView = FieldstarViewDefault;
const page: Window = window;
if (page.fieldstarReady) page.fieldstarReady.then((api) => api.state().finished && same.version);
`;

function typecheck(project) {
  const tsc = spawnSync('tsc', ['--version'], { encoding: 'utf8' });
  if (tsc.status !== 0) return { ok: false, detail: 'tsc is not installed (Debian node-typescript)' };
  fs.writeFileSync(path.join(project, 'consumer.ts'), CONSUMER_TS);
  const r = spawnSync('tsc', ['--strict', '--noEmit', '--target', 'es2020', '--module', 'es2020', '--moduleResolution', 'node',
                              '--lib', 'es2020,dom', 'consumer.ts'], { cwd: project, encoding: 'utf8', timeout: 300000 });
  return { ok: r.status === 0, detail: `${tsc.stdout.trim()}: ${(r.stdout + r.stderr).trim().slice(0, 400) || 'no errors'}` };
}

function missing(keys, declared) { return keys.filter((k) => !declared.includes(k)); }

async function main() {
  check(fs.existsSync(tarball), 'the package tarball exists (FS_PACKAGE)', tarball);
  const project = fs.mkdtempSync(path.join(os.tmpdir(), 'fieldstar-consumer-'));
  let server, browser;
  try {
    const npm = npmInstall(project);
    const pkgDir = path.join(project, 'node_modules', 'fieldstar-view');
    check(npm.status === 0 && fs.existsSync(path.join(pkgDir, 'package.json')), 'npm installs the tarball offline into an empty project',
      npm.status === 0 ? pkgDir : (npm.stderr || '').slice(0, 300));
    const pkg = JSON.parse(fs.readFileSync(path.join(pkgDir, 'package.json'), 'utf8'));
    const files = ['fieldstar-view.js', 'fieldstar-embed.js', 'index.d.ts', 'README.md', 'index.html', 'fieldstar.js', 'fieldstar.wasm',
                   'fieldstar.wasm.br', 'fieldstar.wasm.gz', 'fieldstar.js.br', 'fieldstar.js.gz', 'index.html.br', 'index.html.gz'];
    const absent = files.filter((f) => !fs.existsSync(path.join(pkgDir, f)));
    check(absent.length === 0 && pkg.type === 'module' && pkg.main === './fieldstar-view.js' && pkg.types === './index.d.ts',
      'the package holds the ES-module entry, the classic script, the types, a README and the site files', absent.join(', ') || pkg.version);
    const readme = fs.readFileSync(path.join(pkgDir, 'README.md'), 'utf8');
    check(/\| `src` \|/.test(readme) && /\| `loading` \|/.test(readme), 'the README has the attribute table');

    fs.writeFileSync(path.join(project, 'index.html'), CONSUMER_PAGE);
    server = await serveSite(project);
    browser = await launch();
    const page = await browser.newPage({ viewport: { width: 800, height: 600 } });
    const problems = watch(page, 'consumer');
    await page.goto(server.url, { waitUntil: 'load' });
    await page.waitForFunction(() => window.imported, null, { timeout: 60000 });
    const r = await page.evaluate(async () => {
      const view = document.getElementById('v');
      const api = await view.ready;
      const run = await api.plan({ scenario: 'case1', algo: 'apf' });
      let s = await api.state();
      for (let i = 0; i < 300 && !s.finished; ++i) { await new Promise((ok) => setTimeout(ok, 100)); s = await api.state(); }
      const i = window.imported;
      return { run, state: s, methods: Object.keys(api).filter((k) => typeof api[k] === 'function'), apiKeys: Object.keys(api),
               version: i.version, classVersion: i.FieldstarView && i.FieldstarView.version, elementVersion: view.version,
               again: i.again, defined: i.defined, upgraded: view instanceof i.FieldstarView };
    });
    check(r.run.status === 'reached' && r.state.finished && r.state.scenario === 'case1', 'a page using the installed package plans and shows a run',
      `${r.run.status}, length ${r.run.length.toFixed(1)}; view ${r.state.scenario}/${r.state.algo}`);
    check(r.again && r.defined && r.upgraded, 'importing the entry twice (and the classic script too) defines the element once');
    check(r.version === pkg.version && r.classVersion === pkg.version && r.elementVersion === pkg.version && r.state.version === pkg.version,
      'the module, the element and the page report the package\'s version (the CMake project version)',
      `${pkg.version}: ${r.version}, ${r.classVersion}, ${r.elementVersion}, ${r.state.version}`);
    check(problems.length === 0, 'no console or page errors on the consumer page', problems.slice(0, 3).join(' | '));

    // The types: the compiler, then the names against the real answers.
    const tc = typecheck(project);
    check(tc.ok, 'tsc --strict compiles a consumer against the installed index.d.ts', tc.detail);
    const tsPath = TS_PATHS.find((p) => fs.existsSync(p));
    if (!check(!!tsPath, 'TypeScript\'s parser is there to read index.d.ts', TS_PATHS.join(' or '))) return;
    const d = declaredNames(require(tsPath), path.join(pkgDir, 'index.d.ts'));
    const events = (r.run.events || []).concat(r.state.result.events || []);
    const eventKeys = [...new Set(events.flatMap((e) => Object.keys(e)))];
    const mismatches = {
      'plan() keys not in PlanResult': missing(Object.keys(r.run), d.PlanResult),
      'PlanResult members plan() lacks': missing(d.PlanResult, Object.keys(r.run)),
      'state() keys not in State': missing(Object.keys(r.state), d.State),
      'event keys not in PlanEvent': missing(eventKeys, d.PlanEvent),
      'layout keys not in Layout': missing(Object.keys(r.state.layout), d.Layout),
      'timing keys not in Timing': missing(Object.keys(r.state.timing), d.Timing),
      'API methods not in FieldstarViewApi': missing(r.apiKeys, d.FieldstarViewApi),
      'FieldstarViewApi members the API lacks': missing(d.FieldstarViewApi, r.apiKeys),
      'planner parameters not in FieldstarViewAttributes': missing(Object.keys(r.state.parameters), d.FieldstarViewAttributes),
    };
    // Optional members (events, phase, ...) are fine to be absent from one answer; required ones
    // of PlanResult must all be there (path and events were asked for).
    const bad = Object.entries(mismatches).filter(([, v]) => v.length);
    check(bad.length === 0, 'index.d.ts names every field of plan(), state(), the events and the layout, every method and parameter',
      bad.map(([k, v]) => `${k}: ${v.join(', ')}`).join('; ') || `${d.PlanResult.length} PlanResult, ${d.State.length} State, ${d.PlanEvent.length} PlanEvent members`);
  } finally {
    if (browser) await browser.close();
    if (server) server.child.kill();
    fs.rmSync(project, { recursive: true, force: true });
  }
  finish('package');
}

run(main);
