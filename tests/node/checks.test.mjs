// The README's figures against the values the Rust tests measured (target/checks/*.json,
// written by `CheckRow` in tests/common/mod.rs during `cargo test`; `make test` cleans the
// folder and runs the native tests first). Fails when a README figure and the measured one
// disagree beyond the digits shown, when a figure lies outside the bounds its test asserts or
// its bounds are wider than its printed digits, when a figure the README marks
// (`<!--c:id-->`) has no writer or a record names no test, and when a number of the README's
// prose that looks measured is neither marked nor listed (GIVEN, UNPINNED in
// scripts/checks.mjs). Fix: `make checks` (reruns the writers, regenerates the table).
import { test } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import {
  GIVEN, README, ROWS, UNPINNED, currentTable, loadAll, loadChecks, markers, parseShown, problems, renderTable,
  testSources, unmarked,
} from '../../scripts/checks.mjs';

test('parseShown reads the README number formats and the half unit of their last digit', () => {
  assert.deepEqual(parseShown('2.00'), { value: 2, halfUnit: 0.005 });
  assert.equal(parseShown('−0.021').value, -0.021);
  assert.equal(parseShown('+0.257').value, 0.257);
  const s = parseShown('3.1·10⁻¹¹');
  assert.ok(Math.abs(s.value - 3.1e-11) < 1e-25 && Math.abs(s.halfUnit - 0.05e-11) < 1e-25);
  const e = parseShown('9.3e-3');
  assert.ok(Math.abs(e.value / 9.3e-3 - 1) < 1e-15 && Math.abs(e.halfUnit / 0.5e-4 - 1) < 1e-15);
  assert.deepEqual(parseShown('12'), { value: 12, halfUnit: 0.5 });
  assert.throws(() => parseShown('about 3'));
});

const fig = (f) => ({ upper: false, slack: 1, why: '', ...f });
const row = (f, extra = {}) => ({ id: 'pure-moment-cc', result: `x ${f.shown}`, figures: [fig(f)], mentions: [], test: 't::f', ...extra });
const only = (out) => out.filter((p) => !/^README line|GIVEN\/UNPINNED/.test(p));

test('problems() catches a figure shown wrongly, out of its bounds, bounded wider than its digits, or gone from the prose', () => {
  const ok = { name: 'a', value: 0.2574, shown: '0.257', lo: 0.256, hi: 0.258 };
  assert.deepEqual(only(problems([row(ok)], '')), []);
  assert.equal(only(problems([row({ ...ok, value: 0.2576 })], '')).length, 1, 'not its rounding');
  assert.equal(only(problems([row({ ...ok, hi: 0.2573 })], '')).length, 1, 'outside its bound');
  assert.equal(only(problems([row({ ...ok, lo: null, hi: null })], '')).length, 2, 'no bound (and no lower one)');
  assert.equal(only(problems([row({ ...ok, hi: 0.3 })], '')).length, 1, 'upper bound wider than the digits');
  assert.equal(only(problems([row({ ...ok, lo: 0.2 })], '')).length, 1, 'lower bound wider than the digits');
  assert.equal(only(problems([row({ ...ok, lo: null })], '')).length, 1, 'no lower bound on a measured figure');
  assert.deepEqual(only(problems([row({ ...ok, lo: null, upper: true })], '')), [], 'a "within" figure');
  assert.equal(only(problems([row({ ...ok, lo: 0.25, hi: 0.264, slack: 7 })], '')).length, 1, 'slack without a reason');
  assert.deepEqual(only(problems([row({ ...ok, lo: 0.25, hi: 0.264, slack: 7, why: 'noise' })], '')), []);
  assert.equal(only(problems([row(ok, { mentions: ['order 2.00'] })], 'order 2.01')).length, 1);
});

test('problems() ties prose markers to records both ways and finds each record\'s test', () => {
  const prose = (extra = {}) => ({ id: 'p-x', result: '0.257', mentions: [], test: 'stress::guided_beam_stress', figures: [fig({ name: 'a', value: 0.2574, shown: '0.257', lo: 0.256, hi: 0.258 })], ...extra });
  const readme = 'it is 0.257<!--c:p-x--> here';
  const sources = { stress: 'fn guided_beam_stress() {}' };
  assert.deepEqual(only(problems([prose()], readme, sources)), []);
  assert.equal(only(problems([prose()], 'it is 0.257 here', sources)).length, 2, 'a stale record: unmarked');
  assert.equal(only(problems([], readme, sources)).length, 1, 'a marker with no writer');
  assert.equal(only(problems([prose()], 'it is 0.258<!--c:p-x--> here', sources)).length, 2, 'a marker on another number');
  assert.equal(only(problems([prose({ test: 'stress::gone' })], readme, sources)).length, 1, 'no test behind it');
  assert.deepEqual(markers(readme), [{ shown: '0.257', id: 'p-x', at: 6 }]);
});

test('unmarked() finds numbers that look measured, outside code, GIVEN and UNPINNED', () => {
  assert.deepEqual(unmarked('error 9.3e-3 and 2.5 % and `x = 1.5`', [], []).map((u) => u.text), ['9.3e-3', '2.5 %']);
  assert.deepEqual(unmarked('error 9.3e-3<!--c:a--> at δ = 0.02', ['δ = 0.02'], []), []);
  assert.deepEqual(unmarked('```\n1.25\n```\nv1.2.3 and 3 loads', [], []), []);
});

test("README's figures are the measured ones (make checks regenerates the table)", () => {
  const rows = loadChecks();
  assert.deepEqual(rows.map((r) => r.id), ROWS);
  const records = loadAll();
  const readme = fs.readFileSync(README, 'utf8');
  assert.deepEqual(problems(records, readme, testSources()), []);
  const want = renderTable(rows).split('\n');
  const have = currentTable(readme).split('\n');
  for (let i = 0; i < Math.max(want.length, have.length); i++) {
    assert.equal(have[i], want[i], `README.md Checks table line ${i}: run \`make checks\``);
  }
  const pinned = records.reduce((n, r) => n + r.figures.length, 0);
  console.log(`${pinned} figures pinned by ${records.length} records (${markers(readme).length} prose markers); GIVEN ${GIVEN.length}, UNPINNED ${UNPINNED.length}`);
});
