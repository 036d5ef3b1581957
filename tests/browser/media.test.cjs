// Browser tests of the demo's replay slider, its exports, touch and dropped files: playwright-core
// driving Debian's /usr/bin/chromium (SwiftShader WebGL2), run by tests/browser/run after
// demo.test.cjs with the same environment (FS_DEMO_URL, FS_OUT). One "ok"/"not ok" line per
// check; exits 1 on any failure.
'use strict';

const fs = require('fs');
const path = require('path');
const zlib = require('zlib');
const { env, launch, check, watch, waitFor, finish, run, centre, toScreen } = require('./harness.cjs');

const { base, outDir } = env;
// An 8-bit greyscale PNG (colour type 0, no interlace) of w x h bytes, for the drop test.
function encodeGreyPng(w, h, pixels) {
  const crcTable = Array.from({ length: 256 }, (_, n) => {
    let c = n;
    for (let k = 0; k < 8; ++k) c = c & 1 ? 0xedb88320 ^ (c >>> 1) : c >>> 1;
    return c >>> 0;
  });
  const crc32 = (buf) => {
    let c = 0xffffffff;
    for (const b of buf) c = crcTable[(c ^ b) & 0xff] ^ (c >>> 8);
    return (c ^ 0xffffffff) >>> 0;
  };
  const chunk = (type, data) => {
    const head = Buffer.alloc(8);
    head.writeUInt32BE(data.length, 0);
    head.write(type, 4, 'ascii');
    const crc = Buffer.alloc(4);
    crc.writeUInt32BE(crc32(Buffer.concat([head.subarray(4), data])), 0);
    return Buffer.concat([head, data, crc]);
  };
  const ihdr = Buffer.alloc(13);
  ihdr.writeUInt32BE(w, 0);
  ihdr.writeUInt32BE(h, 4);
  ihdr[8] = 8;  // bit depth; colour type 0 (grey), compression, filter and interlace 0
  const rows = [];
  for (let y = 0; y < h; ++y) rows.push(Buffer.from([0]), pixels.subarray(y * w, (y + 1) * w));  // filter 0 per row
  return Buffer.concat([Buffer.from([0x89, 0x50, 0x4e, 0x47, 0x0d, 0x0a, 0x1a, 0x0a]), chunk('IHDR', ihdr),
                        chunk('IDAT', zlib.deflateSync(Buffer.concat(rows))), chunk('IEND', Buffer.alloc(0))]);
}


async function main() {
  const browser = await launch();
  const problems = [];
  try {
    const context = await browser.newContext({ viewport: { width: 1280, height: 800 }, deviceScaleFactor: 1, acceptDownloads: true });

    // 1. Replay: replay(k) through the API and the slider with the mouse; the final figures stay.
    {
      const page = await context.newPage();
      watch(page, 'replay', problems);
      await page.goto(`${base}?scenario=case2&algo=hybrid&speed=max`, { waitUntil: 'load' });
      await page.evaluate(() => window.fieldstarReady);
      const end = await waitFor(page, (s) => s.finished, 30000);
      const events = end.result.events;
      const handoff = events.findIndex((e) => e.type === 'handoff' && e.direction === 'to_astar');
      const k = handoff >= 0 ? events[handoff].iteration : Math.floor(end.replay.iterations / 3);
      const r = await page.evaluate((it) => window.fieldstar.replay(it), k);
      let row = -1;
      events.forEach((e, i) => { if (e.iteration <= k) row = i; });
      check(r.replay.active && r.replay.iteration === k && r.replay.reached === k && r.replay.event === row,
        'replay(k) shows the run at iteration k and the row of the event at or before it',
        `k ${k} of ${r.replay.iterations}, row ${r.replay.event} (${row})`);
      // (The hybrid shortens its path at the end: the path at k has other points, not fewer.)
      check(r.replay.path_points !== end.result.path.length && r.searched_cells < end.searched_cells &&
        Math.hypot(r.replay.path_end[0] - events[handoff].at[0], r.replay.path_end[1] - events[handoff].at[1]) < 1.5,
        'at k the path (ending at the hand-off) and the search area are as they were', `${r.replay.path_points} of ${end.result.path.length} points, ` +
        `${r.searched_cells} of ${end.searched_cells} cells searched`);
      check(r.status === end.status && r.result.length === end.result.length && r.result.expansions === end.result.expansions,
        'while replaying the final figures show', `${r.status}, length ${r.result.length.toFixed(1)}`);
      // The slider, dragged with the mouse from its left end to the middle.
      await page.evaluate(() => window.fieldstar.replay());
      await page.waitForTimeout(200);
      const s0 = await page.evaluate(() => window.fieldstar.state());
      const slider = s0.items.replay;
      check(!!slider && !s0.replay.active, 'the replay slider is drawn; replay() goes back to the end',
        slider ? slider.map((v) => v.toFixed(0)).join(',') : 'no slider');
      if (slider) {
        const y = (slider[1] + slider[3]) / 2;
        await page.mouse.move(slider[0] + 4, y);
        await page.mouse.down();
        await page.mouse.move((slider[0] + slider[2]) / 2, y, { steps: 6 });
        await page.mouse.up();
        // The replayed run's first state at or after the iteration (the hybrid counts a hedge
        // search's expansions when it takes them: its work can jump past an iteration).
        const s1 = await waitFor(page, (s) => s.replay.active && s.replay.reached >= s.replay.iteration, 10000);
        const frac = s1.replay.iteration / s1.replay.iterations;
        check(s1.replay.active && frac > 0.3 && frac < 0.7 && s1.replay.reached >= s1.replay.iteration,
          'dragging the slider scrubs the run to about the middle', `iteration ${s1.replay.iteration} of ${s1.replay.iterations}`);
        await page.screenshot({ path: path.join(outDir, 'replay.png') });
      }
      await page.close();
    }

    // 1b. replay over the postMessage protocol (what <fieldstar-view>.replay() sends): the parent
    // page of embed-example.html asks its iframe.
    {
      const page = await context.newPage();
      watch(page, 'replay-message', problems);
      await page.goto(`${base}embed-example.html`, { waitUntil: 'load' });
      const reply = await page.evaluate(() => new Promise((resolve) => {
        const frame = document.querySelector('iframe');
        const ask = (id, method, options) => frame.contentWindow.postMessage({ fieldstar: 1, id, method, options }, location.origin);
        const answers = {};
        window.addEventListener('message', (e) => {
          if (e.source !== frame.contentWindow || !e.data || e.data.fieldstar !== 1) return;
          answers[e.data.id] = e.data;
          if (e.data.id === 'ready') { ask('at', 'replay', 40); }
          else if (e.data.id === 'at') { ask('end', 'replay', null); }
          else if (e.data.id === 'end') { resolve(answers); }
        });
        const poll = setInterval(() => {
          if (answers.ready) { clearInterval(poll); return; }
          ask('ready', 'ready');
        }, 300);
        setTimeout(() => resolve(answers), 30000);
      }));
      const at = reply.at && reply.at.result, back = reply.end && reply.end.result;
      check(!!at && at.replay.active && at.replay.iteration === 40 && at.finished && !!back && !back.replay.active,
        'replay over postMessage: the iteration, then null for the run as it ended',
        at ? `iteration ${at.replay.iteration} of ${at.replay.iterations}, then active ${back && back.replay.active}` : JSON.stringify(reply).slice(0, 120));
      await page.close();
    }

    // 2. Exports: Save PNG, Save SVG (the CLI's figure) and Save JSON downloads.
    {
      const page = await context.newPage();
      watch(page, 'export', problems);
      await page.goto(`${base}?scenario=case1&algo=astar&speed=max`, { waitUntil: 'load' });
      await page.evaluate(() => window.fieldstarReady);
      const s = await waitFor(page, (x) => x.finished, 30000);
      const download = async (name) => {
        const st = await page.evaluate(() => window.fieldstar.state());
        const at = centre(st.items[name]);
        const [d] = await Promise.all([page.waitForEvent('download', { timeout: 20000 }), (async () => {
          await page.mouse.move(at[0], at[1]);
          await page.waitForTimeout(50);
          await page.mouse.down();
          await page.waitForTimeout(80);
          await page.mouse.up();
        })()]);
        return { name: d.suggestedFilename(), bytes: fs.readFileSync(await d.path()) };
      };
      const svg = await download('save-svg');
      const text = svg.bytes.toString('utf8');
      check(svg.name === 'fieldstar.svg' && text.startsWith('<?xml') && text.includes('<svg') &&
        text.includes('case1: astar, reached') && text.includes('data:image/png;base64,') && text.trim().endsWith('</svg>'),
        '"Save SVG" downloads the CLI\'s figure of the run', `${svg.name}: ${svg.bytes.length} bytes`);
      const png = await download('save-png');
      check(png.name === 'fieldstar.png' && png.bytes.readUInt32BE(0) === 0x89504e47, '"Save PNG" downloads a PNG', `${png.bytes.length} bytes`);
      const json = await download('save-json');
      const saved = JSON.parse(json.bytes.toString('utf8'));
      check(json.name === 'fieldstar-run.json' && saved.status === s.result.status && saved.length === s.result.length,
        '"Save JSON" downloads the run', `${saved.status}, length ${saved.length}`);
      const last = await page.evaluate(() => window.fieldstar.state().last_export);
      check(last.kind === 'json' && last.count === 3, 'state().last_export counts the three exports', JSON.stringify(last));
      await page.close();
    }

    // 3. Touch (a touch-screen context; CDP Input.dispatchTouchEvent): one finger drags the goal,
    // one finger pans by exactly its way (the SDL mouse made from it does not pan again), two
    // fingers pinch-zoom about their midpoint.
    {
      const touchContext = await browser.newContext({ viewport: { width: 1280, height: 800 }, deviceScaleFactor: 1, hasTouch: true });
      const page = await touchContext.newPage();
      watch(page, 'touch', problems);
      await page.goto(`${base}?scenario=case1&algo=astar&speed=max`, { waitUntil: 'load' });
      await page.evaluate(() => window.fieldstarReady);
      let s = await waitFor(page, (x) => x.finished, 30000);
      const cdp = await touchContext.newCDPSession(page);
      const touch = async (type, points) => {
        await cdp.send('Input.dispatchTouchEvent', { type, touchPoints: points.map((p, i) => ({ x: p[0], y: p[1], id: i })) });
        await page.waitForTimeout(40);
      };
      const from = toScreen(s.view, s.goal);
      const target = [s.goal[0] - 40, s.goal[1] + 30];
      const to = toScreen(s.view, target);
      await touch('touchStart', [from]);
      for (let i = 1; i <= 6; ++i) await touch('touchMove', [[from[0] + (to[0] - from[0]) * i / 6, from[1] + (to[1] - from[1]) * i / 6]]);
      await touch('touchEnd', []);
      s = await waitFor(page, (x) => x.finished && x.touch.fingers === 0, 30000);
      check(Math.abs(s.goal[0] - target[0]) <= 1 && Math.abs(s.goal[1] - target[1]) <= 1 && s.status === 'reached',
        'one finger drags the goal and the plan follows', `goal ${s.goal} (wanted ${target}), ${s.status}`);
      const a = s.view.map_area;
      const p = [(a[0] + a[2]) / 2, (a[1] + a[3]) / 2 + 40];
      const origin = s.view.origin;
      await touch('touchStart', [p]);
      await touch('touchMove', [[p[0] + 30, p[1] + 10]]);
      await touch('touchMove', [[p[0] + 60, p[1] + 20]]);
      await touch('touchEnd', []);
      await page.waitForTimeout(100);
      s = await page.evaluate(() => window.fieldstar.state());
      const dx = s.view.origin[0] - origin[0], dy = s.view.origin[1] - origin[1];
      check(Math.abs(dx - 60) < 1.5 && Math.abs(dy - 20) < 1.5, 'one finger on the map pans by its way, once',
        `moved ${dx.toFixed(1)}, ${dy.toFixed(1)} for 60, 20`);
      const scale = s.view.scale;
      const under = [(p[0] - s.view.origin[0]) / scale - 0.5, (p[1] - s.view.origin[1]) / scale - 0.5];
      await touch('touchStart', [[p[0] - 50, p[1]], [p[0] + 50, p[1]]]);
      for (let i = 1; i <= 5; ++i) await touch('touchMove', [[p[0] - 50 - 10 * i, p[1]], [p[0] + 50 + 10 * i, p[1]]]);
      await touch('touchEnd', []);
      await page.waitForTimeout(100);
      s = await page.evaluate(() => window.fieldstar.state());
      const still = [(p[0] - s.view.origin[0]) / s.view.scale - 0.5, (p[1] - s.view.origin[1]) / s.view.scale - 0.5];
      const drift = Math.hypot(still[0] - under[0], still[1] - under[1]);
      check(Math.abs(s.view.scale / scale - 2) < 0.05 && drift < 0.3 && s.touch.pinches === 1,
        'two fingers spreading to twice their distance zoom 2x about their midpoint',
        `scale x${(s.view.scale / scale).toFixed(3)}, midpoint moved ${drift.toFixed(2)} cells`);
      await page.screenshot({ path: path.join(outDir, 'touch.png') });
      await touchContext.close();
    }

    // 4. Drag and drop of a .map, .pgm, .png and scenario .json file onto the page; a bad file
    // leaves a notice naming it.
    {
      const page = await context.newPage();
      watch(page, 'drop', problems);
      await page.goto(`${base}?scenario=case2&speed=max`, { waitUntil: 'load' });
      await page.evaluate(() => window.fieldstarReady);
      // text or bytes (a Buffer, passed as an array of numbers) as a dropped file
      const drop = (name, content) => page.evaluate(([n, t, isBytes]) => {
        const dt = new DataTransfer();
        dt.items.add(new File([isBytes ? new Uint8Array(t) : t], n, { type: 'application/octet-stream' }));
        const canvas = document.getElementById('canvas');
        canvas.dispatchEvent(new DragEvent('dragover', { dataTransfer: dt, bubbles: true, cancelable: true }));
        canvas.dispatchEvent(new DragEvent('drop', { dataTransfer: dt, bubbles: true, cancelable: true }));
      }, Buffer.isBuffer(content) ? [name, Array.from(content), true] : [name, content, false]);
      const rows = ['type octile', 'height 20', 'width 30', 'map'];
      for (let y = 0; y < 20; ++y) rows.push(y === 10 ? '.'.repeat(5) + '@'.repeat(20) + '.'.repeat(5) : '.'.repeat(30));
      await drop('corridor.map', rows.join('\n') + '\n');
      let s = await waitFor(page, (x) => x.map.width === 30 && x.finished, 15000);
      check(s.scenario === 'custom' && s.map.width === 30 && s.map.height === 20 && s.map.blocked === 20 &&
        s.notices.length === 0 && s.status === 'reached', 'a .map dropped on the page loads and is planned on',
        `${s.scenario} ${s.map.width}x${s.map.height}, ${s.map.blocked} blocked, ${s.status}`);
      // A binary PGM (P5), 32x24: white is free, a black 6x5 block (30 cells) is an obstacle.
      const grey = (w, h, blocked) => {
        const v = Buffer.alloc(w * h, 255);
        for (let y = 0; y < h; ++y) for (let x = 0; x < w; ++x) if (blocked(x, y)) v[y * w + x] = 0;
        return v;
      };
      const pgmPixels = grey(32, 24, (x, y) => x >= 10 && x < 16 && y >= 8 && y < 13);
      await drop('block.pgm', Buffer.concat([Buffer.from('P5\n32 24\n255\n'), pgmPixels]));
      s = await waitFor(page, (x) => x.map.width === 32 && x.finished, 15000);
      check(s.scenario === 'custom' && s.map.height === 24 && s.map.blocked === 30 && s.notices.length === 0 &&
        s.status === 'reached', 'a .pgm dropped on the page loads (black cells blocked) and is planned on',
        `${s.map.width}x${s.map.height}, ${s.map.blocked} blocked, ${s.status}, ${s.notices.join(' | ') || 'no notice'}`);
      // An 8-bit greyscale PNG, 40x28, with a black 3x7 bar (21 cells).
      const pngPixels = grey(40, 28, (x, y) => x >= 20 && x < 23 && y >= 5 && y < 12);
      await drop('bar.png', encodeGreyPng(40, 28, pngPixels));
      s = await waitFor(page, (x) => x.map.width === 40 && x.finished, 15000);
      check(s.scenario === 'custom' && s.map.height === 28 && s.map.blocked === 21 && s.notices.length === 0 &&
        s.status === 'reached', 'a .png dropped on the page loads (black cells blocked) and is planned on',
        `${s.map.width}x${s.map.height}, ${s.map.blocked} blocked, ${s.status}, ${s.notices.join(' | ') || 'no notice'}`);
      // A scenario .json with its own map, start and goal.
      const scenario = { name: 'dropped', description: 'a dropped scenario', start: [3, 3], goal: [45, 30],
                         map: { width: 50, height: 36, obstacles: [{ rect: [20, 0, 24, 25] }] } };
      await drop('dropped.json', JSON.stringify(scenario));
      s = await waitFor(page, (x) => x.map.width === 50 && x.finished, 15000);
      check(s.scenario === 'custom' && s.map.height === 36 && s.start[0] === 3 && s.start[1] === 3 &&
        s.goal[0] === 45 && s.goal[1] === 30 && s.notices.length === 0 && s.status === 'reached',
        'a scenario .json dropped on the page loads with its map, start and goal and is planned on',
        `${s.map.width}x${s.map.height}, start ${s.start}, goal ${s.goal}, ${s.status}, ${s.notices.join(' | ') || 'no notice'}`);
      await drop('broken.map', 'type octile\nheight 2\nwidth 3\nmap\n..\n');
      s = await waitFor(page, (x) => x.notices.length > 0, 5000);
      check(s.notices.some((t) => /broken\.map/.test(t)) && s.map.width === 50,
        'a bad dropped file leaves a notice naming the file and the problem; the map stays', s.notices.join(' | '));
      await drop('notes.txt', 'hello');
      s = await waitFor(page, (x) => x.notices.some((t) => /notes\.txt/.test(t)), 5000);
      check(s.notices.some((t) => /notes\.txt/.test(t) && /\.map, \.pgm, \.png or scenario \.json/.test(t)) && s.map.width === 50,
        'a dropped file of another kind leaves a notice naming the kinds it takes', s.notices.join(' | '));
      await page.close();
    }

    check(problems.length === 0, 'no console errors or page errors', problems.join(' | ') || 'none');
  } finally {
    await browser.close();
  }
  finish('media');
}

run(main);
