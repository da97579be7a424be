// The npm package (scripts/package.sh, `make package`) installed from its tarball into a
// temporary directory, as a user would: examples/node/compare.mjs runs there and prints the
// model table of the rectangular elastica; tsc type-checks examples/node/solve.ts against the
// package's generated types, and rejects wrongly typed scenarios.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { execFileSync, spawnSync } from 'node:child_process';
import fs from 'node:fs';
import os from 'node:os';
import path from 'node:path';
import { fileURLToPath } from 'node:url';

const root = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '..', '..');
const examples = path.join(root, 'examples', 'node');
const tsc = path.join(root, 'tests', 'node', 'node_modules', '.bin', 'tsc');
const version = /^\[package\][^[]*?^version\s*=\s*"([^"]+)"/ms.exec(fs.readFileSync(path.join(root, 'Cargo.toml'), 'utf8'))[1];
const tarball = path.join(root, 'target', 'npm', `flexlab-${version}.tgz`);
let dir;

before(() => {
  if (!fs.existsSync(path.join(root, 'www', 'pkg', 'flexlab_bg.wasm'))) throw new Error('www/pkg not built: run `make build` first');
  // (re)build the package from www/pkg: a copy and `npm pack`, about a second
  execFileSync('bash', [path.join(root, 'scripts', 'package.sh')], { cwd: root, stdio: ['ignore', 'ignore', 'inherit'] });
  assert.ok(fs.existsSync(tarball), `${tarball} missing after scripts/package.sh`);
  dir = fs.mkdtempSync(path.join(os.tmpdir(), 'flexlab-npm-'));
  fs.writeFileSync(path.join(dir, 'package.json'), JSON.stringify({ name: 'user', private: true, type: 'module' }));
  execFileSync('npm', ['install', '--offline', '--no-audit', '--no-fund', '--loglevel=error', tarball], { cwd: dir, stdio: ['ignore', 'ignore', 'inherit'] });
  for (const f of ['compare.mjs', 'solve.ts', 'tsconfig.json']) fs.copyFileSync(path.join(examples, f), path.join(dir, f));
});

after(() => {
  if (dir) fs.rmSync(dir, { recursive: true, force: true });
});

const run = (args) => {
  const r = spawnSync(process.execPath, args, { cwd: dir, encoding: 'utf8' });
  assert.equal(r.status, 0, `node ${args.join(' ')} failed:\n${r.stderr}`);
  return r.stdout;
};

test('the installed package has the version of Cargo.toml, conditional exports and types', () => {
  const pkg = JSON.parse(fs.readFileSync(path.join(dir, 'node_modules', 'flexlab', 'package.json'), 'utf8'));
  assert.equal(pkg.name, 'flexlab');
  assert.equal(pkg.version, version);
  assert.equal(pkg.type, 'module');
  assert.deepEqual(Object.keys(pkg.exports['.']), ['types', 'node', 'default']);
  const dts = fs.readFileSync(path.join(dir, 'node_modules', 'flexlab', 'flexlab.d.ts'), 'utf8');
  assert.match(dts, /export function solve\(scenario: Scenario, previous\?: .*\): SolveResult;/);
  assert.match(dts, /export type Scenario = \{/);
  // the same declarations as the committed file generated from the Rust types
  const generated = fs.readFileSync(path.join(root, 'ts', 'flexlab-types.d.ts'), 'utf8');
  const firstDecl = generated.slice(generated.indexOf('export type'), generated.indexOf('export type Scenario'));
  assert.ok(dts.includes(firstDecl.trim()), 'flexlab.d.ts includes ts/flexlab-types.d.ts');
});

test('examples/node/compare.mjs prints a sane model table for the rectangular elastica', () => {
  const out = run(['compare.mjs']);
  const rows = out.split('\n').filter((l) => /^\| \S/.test(l) && !l.startsWith('| model'));
  const table = Object.fromEntries(rows.map((l) => {
    const c = l.split('|').slice(1, -1).map((s) => s.trim());
    return [c[0], c.slice(1).map(Number)];
  }));
  assert.deepEqual(Object.keys(table), ['exact', 'SCM-3', 'SCM-8', 'CC', 'PRB', 'FEM-16'], out);
  for (const [m, v] of Object.entries(table)) assert.ok(v.length === 7 && v.every(Number.isFinite), `${m}: ${v}`);
  const [x, y, angle] = table.exact;
  assert.ok(Math.abs(x - 0.456947) < 2e-6 && Math.abs(y - 0.76276) < 2e-6 && Math.abs(angle - 90) < 1e-4, `exact ${table.exact}`);
  // SCM-3: paper 001 — 0.26 % in x, 0.02 % in y, 0.07° in angle
  const [, , , sx, sy, sa] = table['SCM-3'];
  assert.ok(Math.abs(sx) < 0.27 && Math.abs(sy) < 0.03 && Math.abs(sa) < 0.08, `SCM-3 ${table['SCM-3']}`);
  assert.ok(Math.abs(table['CC'][3]) > 10, 'constant curvature is far off');
  assert.ok(Math.abs(table['FEM-16'][3]) < 0.5, 'FEM-16 within 0.5 %');
  // --json: the same numbers, machine-readable
  const j = JSON.parse(run(['compare.mjs', '--json']));
  assert.equal(j.version, version);
  assert.ok(Math.abs(j.load + 3.43759291) < 1e-7);
  assert.ok(j.rows.find((r) => r.model === 'exact').tip_error < 1e-8);
  assert.ok(j.rows.every((r) => r.status === 'converged'));
});

test('the package works in Node without initSync; errors name the field', () => {
  const out = run(['--input-type=module', '-e', `
    import init, { solve, version } from 'flexlab';
    await init(); // a no-op in Node, for code shared with the browser
    const r = solve({ segments: [{ flexure: { length: 1, ei: 1 } }], loads: [{ segment: 0, force: [0, 1] }] });
    let msg = '';
    try { solve({ segments: [{ flexure: { length: -1, ei: 1 } }] }); } catch (e) { msg = e.message; }
    console.log(JSON.stringify({ v: version(), status: r.status, y: r.tip.y, msg }));`]);
  const o = JSON.parse(out);
  assert.equal(o.v, version);
  assert.equal(o.status, 'converged');
  assert.ok(o.y > 0.3 && o.y < 0.4, `tip y ${o.y}`);
  assert.match(o.msg, /^segments\[0\]\.flexure\.length: must be > 0/);
});

test('tsc type-checks examples/node/solve.ts against the package and rejects wrong scenarios', (t) => {
  if (!fs.existsSync(tsc)) {
    assert.fail(`${tsc} missing: run scripts/setup.sh (npm ci in tests/node)`);
  }
  const ok = spawnSync(tsc, ['-p', 'tsconfig.json'], { cwd: dir, encoding: 'utf8' });
  assert.equal(ok.status, 0, `tsc on solve.ts:\n${ok.stdout}${ok.stderr}`);
  fs.writeFileSync(path.join(dir, 'bad.ts'), [
    "import { solve } from 'flexlab';",
    "solve({ segments: [{ flexure: { length: '1', ei: 1 } }] });",
    "solve({ model: 'bogus', segments: [] });",
    'solve({ loads: [] });',
    'solve({ segments: [] }).tip.z;',
    '',
  ].join('\n'));
  const cfg = JSON.parse(fs.readFileSync(path.join(dir, 'tsconfig.json'), 'utf8'));
  cfg.files = ['bad.ts'];
  fs.writeFileSync(path.join(dir, 'tsconfig.bad.json'), JSON.stringify(cfg));
  const bad = spawnSync(tsc, ['-p', 'tsconfig.bad.json'], { cwd: dir, encoding: 'utf8' });
  assert.notEqual(bad.status, 0);
  const errs = bad.stdout.split('\n').filter((l) => l.startsWith('bad.ts('));
  assert.deepEqual(errs.map((l) => Number(/^bad\.ts\((\d+),/.exec(l)[1])), [2, 3, 4, 5], bad.stdout);
  t.diagnostic(`tsc rejected: ${errs.map((l) => l.replace(/^bad\.ts\(\d+,\d+\): /, '')).join(' / ')}`);
});
