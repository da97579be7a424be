// Static file server for the browser benchmarks: serves the repository root on 127.0.0.1 at a
// free port (the page is /www/index.html, the solve bench page /bench/solve-page.html), logs
// every response's body size (page transfer), and sends COOP/COEP under /bench/ so that the
// solve bench page is cross-origin isolated (performance.now() at 5 µs, not 100 µs). No
// compression, no caching: what a plain localhost server sends.
import http from 'node:http';
import fs from 'node:fs';
import path from 'node:path';

const MIME = {
  '.html': 'text/html; charset=utf-8',
  '.js': 'text/javascript; charset=utf-8',
  '.mjs': 'text/javascript; charset=utf-8',
  '.css': 'text/css; charset=utf-8',
  '.json': 'application/json; charset=utf-8',
  '.wasm': 'application/wasm',
  '.svg': 'image/svg+xml',
  '.png': 'image/png',
};

/**
 * Serve `root`. Resolves to { url, log: [{path, bytes}], isolated, close() }; set `isolated`
 * to send COOP/COEP on every response (not only under /bench/).
 */
export function startServer(root) {
  const absRoot = path.resolve(root);
  const log = [];
  const api = { url: '', log, isolated: false, close: null };
  const server = http.createServer((req, res) => {
    const url = new URL(req.url, 'http://127.0.0.1');
    let rel = decodeURIComponent(url.pathname);
    if (rel.endsWith('/')) rel += 'index.html';
    const file = path.resolve(absRoot, '.' + rel);
    if (file !== absRoot && !file.startsWith(absRoot + path.sep)) {
      res.writeHead(403).end('forbidden');
      return;
    }
    fs.readFile(file, (err, body) => {
      if (err) {
        res.writeHead(404, { 'Content-Type': 'text/plain; charset=utf-8' }).end('not found');
        return;
      }
      const headers = {
        'Content-Type': MIME[path.extname(file).toLowerCase()] ?? 'application/octet-stream',
        'Content-Length': body.length,
        'Cache-Control': 'no-store',
      };
      if (rel.startsWith('/bench/') || api.isolated) {
        headers['Cross-Origin-Opener-Policy'] = 'same-origin';
        headers['Cross-Origin-Embedder-Policy'] = 'require-corp';
      }
      res.writeHead(200, headers);
      if (req.method === 'HEAD') {
        res.end();
        return;
      }
      log.push({ path: rel, bytes: body.length });
      res.end(body);
    });
  });
  return new Promise((resolve, reject) => {
    server.once('error', reject);
    server.listen(0, '127.0.0.1', () => {
      api.url = `http://127.0.0.1:${server.address().port}/`;
      api.close = () => new Promise((r) => { server.closeAllConnections?.(); server.close(() => r()); });
      resolve(api);
    });
  });
}
