// serveSite(dir): starts scripts/lib/serve_site.py on a free port for `dir` and resolves to
// { child, url } once it listens (rejects after 20 s); the caller kills `child` when done.
// Shared by the package's browser test and bench/guide_load.cjs.
'use strict';

const path = require('path');
const { spawn } = require('child_process');

function serveSite(dir) {
  return new Promise((resolve, reject) => {
    const child = spawn('python3', [path.join(__dirname, 'serve_site.py'), '--directory', dir, '--port', '0'],
                        { stdio: ['ignore', 'pipe', 'inherit'] });
    let out = '';
    const timer = setTimeout(() => reject(new Error('the static server did not start in 20 s')), 20000);
    child.stdout.on('data', (d) => {
      out += d;
      const m = /on (http:\/\/127\.0\.0\.1:\d+\/)/.exec(out);
      if (m) { clearTimeout(timer); resolve({ child, url: m[1] }); }
    });
  });
}

module.exports = { serveSite };
