// The guide's script: the buttons under the views (data-load: options for the view's load(), the
// view named by the enclosing .try's data-view), the version in the footer, and for the guide's
// measurements (docs/performance.md, "the guide") the time each view became ready:
// window.fieldstarGuide.views[NAME] = {ready_ms} (performance.now() of this page).
import { FieldstarView, version } from '../fieldstar-view.js';

document.documentElement.classList.add('js');
const guide = window.fieldstarGuide = { version, views: {} };
const shown = document.getElementById('version');
if (shown) shown.textContent = version;

function viewNamed(name) { return document.querySelector(`fieldstar-view[data-figure="${name}"]`); }

for (const view of document.querySelectorAll('fieldstar-view[data-figure]')) {
  const entry = guide.views[view.dataset.figure] = { ready_ms: null, error: null };
  view.ready.then(() => { entry.ready_ms = performance.now(); },
                  (e) => { entry.error = e.message; });
}

for (const group of document.querySelectorAll('.try[data-view]')) {
  const view = viewNamed(group.dataset.view);
  if (!(view instanceof FieldstarView)) continue;
  for (const button of group.querySelectorAll('button[data-load]')) {
    button.addEventListener('click', async () => {
      const api = await view.ready;
      await api.load(JSON.parse(button.dataset.load));
      for (const b of group.querySelectorAll('button')) b.setAttribute('aria-pressed', String(b === button));
    });
  }
}
