#!/usr/bin/env python3
"""Serve www/ on localhost for development: `make serve` (PORT=8080, HOST=127.0.0.1).

Static files only, with application/wasm for .wasm, JavaScript MIME types for .js/.mjs and
no caching, so a rebuilt www/pkg is picked up by a plain reload.
"""
import functools
import http.server
import os
import sys

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "www")


class Handler(http.server.SimpleHTTPRequestHandler):
    extensions_map = {
        **http.server.SimpleHTTPRequestHandler.extensions_map,
        ".wasm": "application/wasm",
        ".js": "text/javascript",
        ".mjs": "text/javascript",
        ".json": "application/json",
        ".css": "text/css",
        ".html": "text/html",
        ".svg": "image/svg+xml",
    }

    def end_headers(self):
        self.send_header("Cache-Control", "no-store")
        super().end_headers()


def main():
    host = os.environ.get("HOST", "127.0.0.1")
    port = int(os.environ.get("PORT", "8080"))
    root = os.path.realpath(ROOT)
    handler = functools.partial(Handler, directory=root)
    try:
        server = http.server.ThreadingHTTPServer((host, port), handler)
    except OSError as e:
        sys.exit(f"cannot listen on {host}:{port}: {e} (set PORT=... to use another port)")
    shown = f"[{host}]" if ":" in host else host
    print(f"Flexlab is served at http://{shown}:{server.server_address[1]}/", flush=True)
    print(f"(serving {root}; press Ctrl-C to stop)", flush=True)
    try:
        server.serve_forever()
    except KeyboardInterrupt:
        pass
    finally:
        server.server_close()


if __name__ == "__main__":
    main()
