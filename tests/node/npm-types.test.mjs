// The npm package's types under `tsc --strict` with no tsconfig (issue 30): the package built
// from its tarball (scripts/package.sh with FLEXLAB_NPM_OUT, its own folder) and installed into
// a temporary folder; a file that solves, reads the result and reads the thrown error's `field`
// through the exported FlexlabError type type-checks with TypeScript 5 (tests/node's) and no
// options but --strict; a chain scenario with a typo (`EI` for `ei`) is reported against the
// chain format (the chain overload last), with TypeScript's "Did you mean 'ei'?".
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync, spawnSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..', '..');
const tsc = path.join(root, 'tests', 'node', 'node_modules', '.bin', 'tsc');
const version = /^\[package\][^[]*?^version\s*=\s*"([^"]+)"/ms.exec(fs.readFileSync(path.join(root, 'Cargo.toml'), 'utf8'))[1];
let tmp, dir;

before(() => {
  if (!fs.existsSync(path.join(root, 'www', 'pkg', 'flexlab_bg.wasm'))) throw new Error('www/pkg not built: run `make build` first');
  tmp = fs.mkdtempSync(path.join(os.tmpdir(), 'flexlab-types-'));
  const out = path.join(tmp, 'npm');
  execFileSync('bash', [path.join(root, 'scripts', 'package.sh')], { cwd: root, stdio: ['ignore', 'ignore', 'inherit'], env: { ...process.env, FLEXLAB_NPM_OUT: out } });
  dir = path.join(tmp, 'user');
  fs.mkdirSync(dir);
  fs.writeFileSync(path.join(dir, 'package.json'), JSON.stringify({ name: 'user', private: true, type: 'module' }));
  execFileSync('npm', ['install', '--offline', '--no-audit', '--no-fund', '--loglevel=error', path.join(out, `flexlab-${version}.tgz`)], { cwd: dir, stdio: ['ignore', 'ignore', 'inherit'] });
});

after(() => {
  if (tmp) fs.rmSync(tmp, { recursive: true, force: true });
});

const check = (file, text) => {
  fs.writeFileSync(path.join(dir, file), text);
  return spawnSync(tsc, ['--strict', '--noEmit', file], { cwd: dir, encoding: 'utf8' });
};

test('tsc --strict, no tsconfig: solve, the result and FlexlabError.field type-check', () => {
  assert.ok(!fs.existsSync(path.join(dir, 'tsconfig.json')));
  const r = check('strict.ts', `import { solve, type FlexlabError } from 'flexlab';
const r = solve({ segments: [{ flexure: { length: 1, ei: 1 } }], loads: [{ segment: 0, force: [0, 1] }] });
const y: number = r.tip.y;
try { solve({ segments: [] }); } catch (e) { const f: string = (e as FlexlabError).field; console.log(f, y); }
`);
  assert.equal(r.status, 0, `tsc --strict:\n${r.stdout}${r.stderr}`);
});

test('a typo in a chain scenario is reported against the chain format', () => {
  const r = check('typo.ts', `import { solve } from 'flexlab';
solve({ segments: [{ flexure: { length: 1, EI: 1 } }] });
`);
  assert.notEqual(r.status, 0, 'the typo is an error');
  // the last overload tried (the one an editor shows) is the chain one, and says what to write
  const lines = r.stdout.split('\n').filter((l) => /Overload \d of \d/.test(l));
  assert.match(lines[lines.length - 1], /scenario: Scenario,/, r.stdout);
  assert.match(r.stdout, /'EI' does not exist in type[^\n]*Did you mean to write 'ei'\?/, r.stdout);
});
