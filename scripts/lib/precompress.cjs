#!/usr/bin/env node
// precompress.cjs: writes FILE.gz (gzip -9) and FILE.br (brotli quality 11) next to each file, for
// servers that send pre-compressed files (scripts/lib/serve_site.py, nginx gzip_static, ...).
//
//   node scripts/lib/precompress.cjs FILE...        these files
//   node scripts/lib/precompress.cjs --dir DIR      every .html .js .css .wasm .json .svg .data
//                                                   file under DIR (the start-up benchmark's rule)
//
// Node's zlib writes no time stamp or name into the gzip header, so equal inputs give equal bytes.
// A sidecar that would not be smaller than its file is not written (and an old one is removed).
'use strict';
const fs = require('fs');
const path = require('path');
const zlib = require('zlib');

const COMPRESSIBLE = new Set(['.html', '.js', '.css', '.wasm', '.json', '.svg', '.data']);

function listDir(dir) {
  const out = [];
  for (const entry of fs.readdirSync(dir, { withFileTypes: true })) {
    const p = path.join(dir, entry.name);
    if (entry.isDirectory()) out.push(...listDir(p));
    else if (entry.isFile() && COMPRESSIBLE.has(path.extname(entry.name).toLowerCase())) out.push(p);
  }
  return out.sort();
}

function writeIfChanged(file, bytes) {
  if (fs.existsSync(file) && Buffer.compare(fs.readFileSync(file), bytes) === 0) return;
  fs.writeFileSync(file, bytes);
}

function precompress(file) {
  const raw = fs.readFileSync(file);
  const variants = {
    '.gz': zlib.gzipSync(raw, { level: 9 }),
    '.br': zlib.brotliCompressSync(raw, {
      params: { [zlib.constants.BROTLI_PARAM_QUALITY]: 11, [zlib.constants.BROTLI_PARAM_SIZE_HINT]: raw.length },
    }),
  };
  const sizes = [];
  for (const [suffix, bytes] of Object.entries(variants)) {
    if (bytes.length < raw.length) {
      writeIfChanged(file + suffix, bytes);
      sizes.push(`${suffix} ${bytes.length}`);
    } else if (fs.existsSync(file + suffix)) {
      fs.unlinkSync(file + suffix);
    }
  }
  return `${file}: ${raw.length} B${sizes.length ? ', ' + sizes.join(', ') : ''}`;
}

function main(argv) {
  let files = [];
  let verbose = false;
  for (let i = 0; i < argv.length; i++) {
    if (argv[i] === '--dir') {
      if (i + 1 >= argv.length) throw new Error('--dir needs a folder');
      files.push(...listDir(argv[++i]));
    } else if (argv[i] === '--verbose') {
      verbose = true;
    } else if (argv[i].startsWith('-')) {
      throw new Error(`unknown option '${argv[i]}'`);
    } else {
      files.push(argv[i]);
    }
  }
  if (files.length === 0) throw new Error('no files (give FILE... or --dir DIR)');
  for (const f of files) {
    if (!fs.statSync(f, { throwIfNoEntry: false })?.isFile()) throw new Error(`'${f}' is not a file`);
    const line = precompress(f);
    if (verbose) console.log(line);
  }
}

try {
  main(process.argv.slice(2));
} catch (e) {
  console.error(`precompress.cjs: ${e.message}`);
  process.exit(2);
}
