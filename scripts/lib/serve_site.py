#!/usr/bin/env python3
"""serve_site.py: the static server of the demo (scripts/demo), its browser tests and the start-up
benchmark: python's http.server, plus pre-compressed files.

    python3 scripts/lib/serve_site.py --directory DIR --port N [--bind 127.0.0.1] [--identity]

A request for X is answered with X.br (Content-Encoding: br) or X.gz (Content-Encoding: gzip) when
that file lies next to X and the request's Accept-Encoding allows it, with X's own Content-Type
(application/wasm for .wasm, which WebAssembly.instantiateStreaming requires) and
"Vary: Accept-Encoding". This is what a static host does with pre-compressed files (nginx
gzip_static / brotli_static, Apache MultiViews with .gz/.br types); hosts that cannot do it serve
X itself, which the page handles too. --identity ignores the sidecars (every file as stored).
"""
import argparse
import datetime
import email.utils
import functools
import http.server
import os
import sys

# Sidecar suffix and the Content-Encoding it stands for, in order of preference (br is smaller).
ENCODINGS = (('.br', 'br'), ('.gz', 'gzip'))


class SiteHandler(http.server.SimpleHTTPRequestHandler):
    extensions_map = dict(http.server.SimpleHTTPRequestHandler.extensions_map,
                          **{'.wasm': 'application/wasm', '.data': 'application/octet-stream',
                             '.js': 'text/javascript', '.cjs': 'text/javascript', '.json': 'application/json'})
    serve_sidecars = True

    def log_message(self, fmt, *args):  # quiet: the callers print what they need
        pass

    def accepted_encodings(self):
        header = self.headers.get('Accept-Encoding', '')
        accepted = set()
        for part in header.split(','):
            token, _, params = part.strip().partition(';')
            if params.strip().replace(' ', '') in ('q=0', 'q=0.0', 'q=0.00', 'q=0.000'):
                continue
            accepted.add(token.strip().lower())
        return accepted

    def send_head(self):
        path = self.translate_path(self.path)
        self.has_sidecar = False
        if self.serve_sidecars and os.path.isfile(path):
            accepted = self.accepted_encodings()
            for suffix, encoding in ENCODINGS:
                sidecar = path + suffix
                if os.path.isfile(sidecar):
                    self.has_sidecar = True
                    if encoding in accepted:
                        return self.send_sidecar(path, sidecar, encoding)
        return super().send_head()

    def not_modified(self, mtime):
        """True (and a 304 sent) when the request's If-Modified-Since covers mtime, as
        SimpleHTTPRequestHandler does for the files it sends itself."""
        since = self.headers.get('If-Modified-Since')
        if not since or self.headers.get('If-None-Match'):
            return False
        try:
            when = email.utils.parsedate_to_datetime(since)
        except (TypeError, IndexError, OverflowError, ValueError):
            return False
        if when.tzinfo is None:
            when = when.replace(tzinfo=datetime.timezone.utc)
        if int(mtime) > when.timestamp():
            return False
        self.send_response(304)
        self.end_headers()
        return True

    def send_sidecar(self, path, sidecar, encoding):
        mtime = os.stat(path).st_mtime
        if self.not_modified(mtime):
            return None
        try:
            f = open(sidecar, 'rb')
        except OSError:
            return super().send_head()
        try:
            size = os.fstat(f.fileno()).st_size
            self.send_response(200)
            self.send_header('Content-Type', self.guess_type(path))
            self.send_header('Content-Encoding', encoding)
            self.send_header('Content-Length', str(size))
            self.send_header('Last-Modified', self.date_time_string(int(mtime)))
            self.end_headers()
            return f
        except Exception:
            f.close()
            raise

    def end_headers(self):
        # A file with sidecars is answered by Accept-Encoding: a cache must not mix the answers.
        if getattr(self, 'has_sidecar', False):
            self.send_header('Vary', 'Accept-Encoding')
        super().end_headers()


def main():
    parser = argparse.ArgumentParser(description=__doc__.split('\n\n')[0])
    parser.add_argument('--directory', required=True, help='the folder to serve')
    parser.add_argument('--port', type=int, required=True, help='TCP port (0: any free one, printed)')
    parser.add_argument('--bind', default='127.0.0.1', help='address (default 127.0.0.1)')
    parser.add_argument('--identity', action='store_true', help='ignore .br/.gz sidecars')
    args = parser.parse_args()
    if not os.path.isdir(args.directory):
        print(f'serve_site.py: --directory {args.directory!r} is not a folder', file=sys.stderr)
        return 2
    SiteHandler.serve_sidecars = not args.identity
    handler = functools.partial(SiteHandler, directory=args.directory)
    with http.server.ThreadingHTTPServer((args.bind, args.port), handler) as server:
        print(f'serving {args.directory} on http://{args.bind}:{server.server_address[1]}/', flush=True)
        try:
            server.serve_forever()
        except KeyboardInterrupt:
            pass
    return 0


if __name__ == '__main__':
    sys.exit(main())
