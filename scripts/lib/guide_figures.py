#!/usr/bin/env python3
"""guide_figures.py: the static figures of the explorable guide (web/explained/index.html), drawn by
the native CLI, for readers without JavaScript and as the posters under the live views.

    python3 scripts/lib/guide_figures.py --cli FIELDSTAR --guide web/explained/index.html --out DIR

Every <fieldstar-view data-figure="NAME" ...> of the guide becomes DIR/NAME.svg: the view's own
attributes as the CLI's flags (scenario, algo, start, goal and every planner parameter by its flag
name, as the page's URL takes them), `fieldstar simulate --format svg` for a view with
simulate="1", else `fieldstar plan --format svg`. A view with a `costs` attribute (the URL's
terrain-cost regions, JSON) is planned on a copy of its scenario file with those "costs". Flags
the CLI does not know make it fail, naming them: the figure and the live view cannot drift apart
unnoticed. Exit 0 when every figure was drawn, 2 on bad input or a failed CLI run.
"""
import argparse
import html.parser
import json
import os
import subprocess
import sys
import tempfile

# Attributes that are the element's or the page's own (layout, animation), not planner input.
NOT_FLAGS = {'src', 'loading', 'ui', 'speed', 'layers', 'autoplay', 'play', 'compare', 'bench', 'simulate',
             'id', 'class', 'style', 'title', 'width', 'height', 'hidden', 'slot', 'tabindex', 'costs'}
REPO = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
CLI_TIMEOUT_S = 300  # one figure; the largest guide map plans in well under a second


class Views(html.parser.HTMLParser):
    def __init__(self):
        super().__init__()
        self.views = []

    def handle_starttag(self, tag, attrs):
        if tag != 'fieldstar-view':
            return
        a = dict(attrs)
        if 'data-figure' in a:
            self.views.append((self.getpos()[0], a))


def fail(message):
    print(f'guide_figures.py: {message}', file=sys.stderr)
    sys.exit(2)


def command(cli, attrs, scenario_file):
    """The CLI's argument list for one view's attributes."""
    simulate = attrs.get('simulate') == '1'
    args = [cli, 'simulate' if simulate else 'plan', '--format', 'svg']
    for name, value in attrs.items():
        if name in NOT_FLAGS or name.startswith(('data-', 'aria-', 'on')):
            continue
        if name == 'scenario':
            args += ['--scenario', scenario_file or value]
        elif name == 'algo' and value == 'hybrid-paper':
            args += ['--algo', 'hybrid', '--mode', 'paper']
        else:
            args += [f'--{name}', value if value is not None else 'true']
    return args


def scenario_with_costs(attrs, line, tmp):
    """A copy of the view's scenario file with its `costs` regions; None without costs."""
    if 'costs' not in attrs:
        return None
    name = attrs.get('scenario', '')
    src = os.path.join(REPO, 'assets', 'scenarios', f'{name}.json')
    if not os.path.isfile(src):
        fail(f'line {line}: costs need a built-in scenario file, and {src} does not exist')
    try:
        regions = json.loads(attrs['costs'])
    except ValueError as e:
        fail(f'line {line}: costs {attrs["costs"]!r} is not JSON ({e})')
    with open(src, encoding='utf-8') as f:
        scenario = json.load(f)
    scenario['costs'] = {'regions': regions} if isinstance(regions, list) else regions
    path = os.path.join(tmp, f'{name}-{line}.json')
    with open(path, 'w', encoding='utf-8') as f:
        json.dump(scenario, f)
    return path


def main():
    p = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    p.add_argument('--cli', required=True)
    p.add_argument('--guide', required=True)
    p.add_argument('--out', required=True)
    a = p.parse_args()
    if not os.access(a.cli, os.X_OK):
        fail(f'--cli {a.cli} is not an executable')
    parser = Views()
    try:
        with open(a.guide, encoding='utf-8') as f:
            parser.feed(f.read())
    except OSError as e:
        fail(f'cannot read {a.guide}: {e}')
    if not parser.views:
        fail(f'{a.guide} has no <fieldstar-view data-figure=...>')
    os.makedirs(a.out, exist_ok=True)
    names = set()
    with tempfile.TemporaryDirectory() as tmp:
        for line, attrs in parser.views:
            name = attrs['data-figure']
            if not name or not all(c.isalnum() or c in '-_' for c in name) or name in names:
                fail(f'{a.guide}:{line}: data-figure {name!r} must be a new name of letters, digits, - and _')
            names.add(name)
            out = os.path.join(a.out, f'{name}.svg')
            args = command(a.cli, attrs, scenario_with_costs(attrs, line, tmp)) + ['-o', out]
            r = subprocess.run(args, capture_output=True, text=True, timeout=CLI_TIMEOUT_S)
            # Exit 1 is a run that did not reach the goal (APF in a trap): a figure all the same.
            if r.returncode not in (0, 1) or not os.path.isfile(out):
                fail(f'{a.guide}:{line}: {" ".join(args[1:])} failed ({r.returncode}): {r.stderr.strip()}')
    for stale in set(os.listdir(a.out)) - {f'{n}.svg' for n in names}:
        if stale.endswith('.svg'):
            os.remove(os.path.join(a.out, stale))
    print(f'guide_figures.py: {len(names)} figures in {a.out}')


if __name__ == '__main__':
    main()
