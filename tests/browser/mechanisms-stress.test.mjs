// Browser test of what a designer checks on the stages-and-pivots page (www/mechanisms.html,
// issue 14): a section and material for the flexures gives each flexure's largest bending
// stress and safety factor in the readouts (= the API's, yield / max), a warning below 1 and the
// stress colouring; the vibration panel's frequencies are the API's `modes` of the same
// scenarios; the parallelogram with a stage mass on massless flexures has f₁ = √(24 EI/L³ / m)/2π
// at a small load; the exact model with flexure mass shows its massless note, not an error; a
// mode animation starts, and stops on an input; the link and the exports carry the new inputs.
// Debian chromium through playwright-core; no browser download.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import fs from 'node:fs';
import { openBrowser, frames, mechanismsSolved } from './harness.mjs';

let h; // harness.mjs: the static server and chromium
let page;
const problems = [];

/** Wait until the page has solved its current drag and drawn it. */
const solved = (p = page, timeout = 30000) => mechanismsSolved(p, timeout);

/** Wait until the vibration panel has the frequencies of the equilibrium now. */
async function vibrated(p = page, timeout = 30000) {
  await solved(p, timeout);
  await p.waitForFunction(() => {
    const v = /** @type {any} */ (window).flexlabMechanisms.vibration;
    return v.idle && document.querySelector('#vib-details')?.getAttribute('data-state') === 'done' && document.querySelectorAll('#vib-body tr').length > 0;
  }, null, { timeout });
  await frames(p);
}

/** The frequencies shown (Hz), per model row. */
const shownHz = () => page.$$eval('#vib-body tr', (rs) => Object.fromEntries(rs.map((r) => [r.dataset.model, [...r.querySelectorAll('td[data-value]')].map((td) => (td.dataset.value === '' ? null : Number(td.dataset.value)))])));

/** Set the drag offset exactly (the page's own entry point, as the keyboard and pointer use). */
async function dragTo(d) {
  // (setDrag requests the solve at once: `solved` is false until it has landed)
  await page.evaluate((dd) => /** @type {any} */ (window).flexlabMechanisms.setDrag(dd), d);
  await solved();
}

before(async () => {
  h = await openBrowser();
  ({ page } = await h.newPage({ viewport: { width: 1280, height: 900 } }, problems));
  await page.goto(`${h.url}mechanisms.html`);
  await page.waitForSelector('body[data-ready="true"]', { timeout: 30000 });
  await solved();
  // the package in the page, for the API's own answers
  await page.evaluate(async () => {
    const pkg = await import('./pkg/flexlab.js');
    await pkg.default();
    /** @type {any} */ (window).pkg = pkg;
  });
});

after(async () => {
  await h?.close();
});

test('EI stays the default: no stress, the table says so', async () => {
  assert.equal(await page.isChecked('#stiff-ei'), true);
  assert.equal(await page.locator('#stiff-fields').isHidden(), true);
  const sf = await page.$eval('#tbody tr[data-model="exact"]', (r) => r.dataset.sf);
  assert.deepEqual(JSON.parse(sf), [null, null], 'no safety factor without a section');
});

test('section + material: each flexure\'s σmax and safety factor in the table are the API\'s (yield / max); a warning below 1; stress colouring', async () => {
  await page.click('[data-preset="parallelogram"]');
  await solved();
  await page.check('#stiff-section');
  await page.selectOption('#material', 'steel301');
  await solved();
  // the API, on the scenario the page solved (its JSON export's), warm-started from the page's result
  const [dj] = await Promise.all([page.waitForEvent('download'), page.click('#export-json')]);
  const j = JSON.parse(fs.readFileSync(await dj.path(), 'utf8'));
  assert.equal(j.stiffness.from, 'section');
  assert.ok(Math.abs(j.stiffness.E_Pa - 193e9) < 1, 'E in the export');
  const rows = await page.$$eval('#tbody tr', (rs) => rs.map((r) => ({ model: r.dataset.model, max: JSON.parse(r.dataset.stressMax), sf: JSON.parse(r.dataset.sf) })));
  for (const row of rows) {
    const sc = j.models[row.model].scenario;
    assert.ok(sc.flexures.every((f) => f.section && f.material && f.ei === undefined), `${row.model}: the flexures given by a section`);
    const r = await page.evaluate(([s, prev]) => /** @type {any} */ (window).pkg.solve(s, prev), [sc, { model: j.models[row.model].result.model, state: j.models[row.model].result.state }]);
    r.flexures.forEach((f, i) => {
      const y = sc.flexures[i].material.yield;
      assert.ok(Math.abs(row.max[i] - f.stress.max) <= 1e-9 * f.stress.max, `${row.model} flexure ${i}: σmax ${row.max[i]} = the API's ${f.stress.max}`);
      assert.ok(Math.abs(row.sf[i] - y / f.stress.max) <= 1e-9 * row.sf[i], `${row.model} flexure ${i}: safety factor ${row.sf[i]} = yield / max ${y / f.stress.max}`);
      assert.ok(Math.abs(f.stress.safety_factor - y / f.stress.max) <= 1e-12 * row.sf[i], 'the API\'s own safety factor is yield / max');
    });
  }
  // the preset's start (δ = 0.15 L = 4.5 mm on 0.4 mm steel): above yield, σ ≈ 3 E t δ / L² = 1158 MPa
  const exact = rows.find((r) => r.model === 'exact');
  assert.ok(Math.min(...exact.sf) < 1, `yielded at the start: ${exact.sf}`);
  assert.equal(await page.locator('#stress-warning').isVisible(), true, 'the yield warning');
  assert.match(await page.locator('#stress-warning').innerText(), /safety factor below 1.*Exact flexure 1/);
  assert.match(await page.locator('#tbody tr[data-model="exact"] td.sf').innerText(), /⚠ 0\.\d+ yielded/);
  // a small drag: safe, no warning
  await dragTo([0, 0.05]);
  const sf2 = JSON.parse(await page.$eval('#tbody tr[data-model="exact"]', (r) => r.dataset.sf));
  assert.ok(Math.min(...sf2) > 1, `safe at 0.05 L: ${sf2}`);
  assert.equal(await page.locator('#stress-warning').isHidden(), true, 'no warning when safe');
  // stress colouring: bins drawn per model, the legend in σ/σy with the yield marked
  await page.check('#stress-colour');
  await frames(page);
  for (const m of rows.map((r) => r.model)) assert.ok(await page.locator(`#svg [data-testid="stress-${m}"] path.stress-bin`).count() > 0, `${m}: coloured`);
  assert.equal(await page.locator('#stress-legend').isVisible(), true);
  assert.match(await page.locator('#stress-legend').innerText(), /1 = yield|σ/);
  // in steel units the stress reads in MPa: the exact σmax × 38 123 Pa
  await page.check('#units-steel');
  await frames(page);
  const maxNd = Math.max(...JSON.parse(await page.$eval('#tbody tr[data-model="exact"]', (r) => r.dataset.stressMax)));
  const want = (maxNd * (193e9 * 1.6e-13) / 0.03 ** 4 / 1e6).toPrecision(4);
  assert.ok((await page.locator('#tbody tr[data-model="exact"]').innerText()).includes(`${want} MPa`), `exact σmax ${want} MPa shown`);
  await page.check('#units-nondim');
  await page.uncheck('#stress-colour');
});

test('a parallelogram with a stage mass m on massless flexures: f₁ ≈ √(24 EI/L³ / m)/2π at a small load', async () => {
  await page.check('#stiff-ei');
  await page.click('[data-preset="parallelogram"]');
  await solved();
  await page.locator('#vib-details summary').click();
  await page.fill('#mass-m-0', '50'); // g
  await dragTo([0, 0.01]); // a load 0.24 EI/L² (α ≈ 0.1): the geometric stiffening is second order
  await vibrated();
  const EI = 193e9 * 1.6e-13, L = 0.03, m = 0.05;
  const want = Math.sqrt((24 * EI) / L ** 3 / m) / (2 * Math.PI); // 117.9 Hz
  const hz = await shownHz();
  // exact and SCM: the linear small-deflection stiffness to the load's second-order effect and the
  // stage's rotation, which the flexures' axial stiffness (inextensible) locks: 0.2 % is ample at
  // this load (measured: exact 5e-5, SCM 8e-5); FEM-16 is ~0.2 % stiff at rest (its end hinges), PRB-3R's
  // lumped pivots ~6 % soft (0.7346 against √24/2π = 0.7797 non-dimensionally)
  const tol = { exact: 2e-3, scm: 2e-3, fem: 1e-2, prb3r: 0.08 };
  for (const [id, f] of Object.entries(hz)) {
    assert.ok(Math.abs(f[0] - want) <= tol[id] * want, `${id}: f₁ = ${f[0]} Hz, want ${want.toFixed(2)} Hz ± ${tol[id] * 100} %`);
  }
  console.log(`# parallelogram, m = 50 g: f₁ = ${Object.entries(hz).map(([id, f]) => `${id} ${f[0].toFixed(3)}`).join(', ')} Hz; √(24 EI/L³/m)/2π = ${want.toFixed(3)} Hz`);
});

test('the frequencies shown are the API\'s modes of the same scenario (and the exports carry them)', async () => {
  const { jobs, HZ } = await page.evaluate(() => {
    const m = /** @type {any} */ (window).flexlabMechanisms;
    return { jobs: m.vibration.jobs(), HZ: m.HZ };
  });
  const hz = await shownHz();
  assert.ok(jobs.length >= 3, 'a job per model');
  for (const job of jobs.filter((jb) => !jb.id.includes(':'))) {
    const r = await page.evaluate((jb) => /** @type {any} */ (window).pkg.modes(jb.scenario, { count: 3 }, jb.previous), job);
    assert.ok(job.scenario.bodies[0].mass === 0.05, `${job.id}: the stage mass (kg) in the modes scenario`);
    r.frequencies.slice(0, 3).forEach((f, i) => {
      assert.ok(Math.abs(hz[job.id][i] - f * HZ) <= 1e-9 * f * HZ, `${job.id} f${i + 1}: shown ${hz[job.id][i]} = the API's ${f * HZ}`);
    });
  }
  const [dl] = await Promise.all([page.waitForEvent('download'), page.click('#export-csv')]);
  const csv = fs.readFileSync(await dl.path(), 'utf8');
  assert.match(csv, /Natural frequencies/);
  assert.match(csv, /body masses \(kg[^\n]*body 0 0\.05 /);
  const line = csv.split(/\r?\n/).find((l) => l.startsWith('exact,') && l.split(',').length <= 7 && l.includes('false'));
  assert.ok(line && Math.abs(Number(line.split(',')[1]) - hz.exact[0]) < 1e-9 * hz.exact[0], `CSV exact f1: ${line}`);
  const [dj] = await Promise.all([page.waitForEvent('download'), page.click('#export-json')]);
  const j = JSON.parse(fs.readFileSync(await dj.path(), 'utf8'));
  assert.equal(j.masses[0].m, 0.05);
  assert.ok(Math.abs(j.vibration.frequencies_hz.exact.hz[0] - hz.exact[0]) < 1e-9 * hz.exact[0]);
  assert.deepEqual(j.state.mass[0][0], 0.05, 'the link state carries the mass');
});

test('the exact model with flexure mass shows the massless note, not an error; the discretised models include the flexures\' mass', async () => {
  await page.check('#stiff-section');
  await page.selectOption('#material', 'steel301');
  await vibrated();
  assert.equal(await page.locator('#vib-exact-note').isVisible(), true, 'the massless note');
  assert.match(await page.locator('#vib-exact-note').innerText(), /exact elastica treats the flexures as\s+massless/);
  assert.match(await page.locator('#vib-body tr[data-model="exact"] td.msg').innerText(), /flexures massless/);
  assert.equal(await page.locator('#vib-message').isHidden(), true, `no error message: ${await page.locator('#vib-message').innerText()}`);
  const hz = await shownHz();
  assert.ok(hz.exact[0] > 0, 'the exact model has its frequency');
  // its frequency is the bodies' on massless flexures; SCM's with the flexures' 2 × 7880 × 30 × 0.4 mm × 30 mm = 5.7 g
  // added to the 50 g stage is lower
  assert.ok(hz.scm[0] < hz.exact[0] * 0.99, `SCM with flexure mass ${hz.scm[0]} below exact ${hz.exact[0]}`);
  const jobs = await page.evaluate(() => /** @type {any} */ (window).flexlabMechanisms.vibration.jobs());
  const ex = jobs.find((jb) => jb.id === 'exact');
  assert.ok(ex.scenario.flexures.every((f) => f.material.density === undefined && f.mass_per_length === undefined), 'the exact job has massless flexures');
  assert.ok(jobs.find((jb) => jb.id === 'scm').scenario.flexures.every((f) => f.material.density > 0), 'SCM has the density');
  // the API itself refuses the flexure mass for the exact model, naming the field
  const err = await page.evaluate((s) => {
    try { /** @type {any} */ (window).pkg.modes({ ...s, flexures: s.flexures.map((f) => ({ ...f, material: { ...f.material, density: 0.2 } })) }, { count: 3 }); return null; } catch (e) { return e.field; }
  }, ex.scenario);
  assert.match(String(err), /^flexures\[0\]\.material\.density$/);
});

test('a mode animates about the equilibrium and stops on an input', async () => {
  await page.selectOption('#vib-model', 'scm');
  await page.click('#vib-animate');
  assert.equal(await page.getAttribute('#vib-animate', 'aria-pressed'), 'true');
  await page.waitForSelector('#svg [data-testid="mode-anim"]');
  const d0 = await page.getAttribute('#svg .mode-anim path.mode-flexure', 'd');
  // the flexures move: the drawn path changes (awaited, up to 5 s)
  await page.waitForFunction((d) => document.querySelector('#svg .mode-anim path.mode-flexure')?.getAttribute('d') !== d, d0, { timeout: 5000 });
  assert.match(await page.locator('#vib-anim-status').innerText(), /SCM-3, mode 1 \(\d/);
  // an input: the arrow key on the drawing
  await page.focus('#view');
  await page.keyboard.press('ArrowUp');
  await frames(page);
  assert.equal(await page.locator('#svg [data-testid="mode-anim"]').count(), 0, 'stopped by the drag');
  assert.equal(await page.getAttribute('#vib-animate', 'aria-pressed'), 'false');
  // and a mass change
  await vibrated();
  await page.click('#vib-animate');
  await page.waitForSelector('#svg [data-testid="mode-anim"]');
  await page.fill('#mass-m-0', '40');
  assert.equal(await page.locator('#svg [data-testid="mode-anim"]').count(), 0, 'stopped by a mass input');
});

test('prefers-reduced-motion: the two extremes, still', async () => {
  const { page: p, context } = await h.newPage({ viewport: { width: 1280, height: 900 }, reducedMotion: 'reduce' }, problems);
  await p.goto(`${h.url}mechanisms.html`);
  await p.waitForSelector('body[data-ready="true"]', { timeout: 30000 });
  await p.locator('#vib-details summary').click();
  await vibrated(p);
  await p.click('#vib-animate');
  await p.waitForSelector('#svg [data-testid="mode-anim"]');
  assert.equal(await p.getAttribute('#vib-details', 'data-anim'), 'still');
  assert.equal(await p.locator('#svg .mode-anim path.extreme').count(), 4, 'two extremes of both flexures');
  const d0 = await p.getAttribute('#svg .mode-anim path.extreme', 'd');
  // still over 30 frames (an animation would redraw on each)
  await p.evaluate(() => new Promise((r) => {
    let n = 0;
    const f = () => (++n >= 30 ? r(undefined) : requestAnimationFrame(f));
    requestAnimationFrame(f);
  }));
  assert.equal(await p.getAttribute('#svg .mode-anim path.extreme', 'd'), d0, 'not moving');
  await context.close();
});

test('the link carries the section, the masses and the colouring', async () => {
  await page.check('#stress-colour');
  await solved();
  const url = page.url();
  assert.match(url, /#m1=/);
  const { page: p, context } = await h.newPage({ viewport: { width: 390, height: 844 } }, problems);
  await p.goto(url);
  await p.waitForSelector('body[data-ready="true"]', { timeout: 30000 });
  await solved(p);
  assert.equal(await p.isChecked('#stiff-section'), true);
  assert.equal(await p.inputValue('#material'), 'steel301');
  assert.equal(await p.isChecked('#stress-colour'), true);
  assert.equal(await p.inputValue('#mass-m-0'), '40');
  const st = await p.evaluate(() => /** @type {any} */ (window).flexlabMechanisms.state);
  assert.ok(Math.abs(st.stiff.E - 193e9 / ((193e9 * 1.6e-13) / 0.03 ** 4)) < 1e-3, 'E restored');
  assert.equal(st.masses[0].m, 0.04);
  // the page fits 390 px (the tables scroll inside their own boxes)
  const sw = await p.evaluate(() => document.documentElement.scrollWidth);
  assert.ok(sw <= 392, `no sideways scroll at 390 px (${sw})`);
  await context.close();
  // an old link (no mat, mass, sc) still opens with EI
  await page.goto(`${h.url}mechanisms.html#m1=${Buffer.from(JSON.stringify({ v: 1, preset: 'parallelogram', mode: 'force', d: [0, 0.1], on: {} })).toString('base64url')}`);
  await page.reload();
  await page.waitForSelector('body[data-ready="true"]', { timeout: 30000 });
  await solved();
  assert.equal(await page.isChecked('#stiff-ei'), true);
  assert.equal(await page.locator('#link-message').isHidden(), true);
});

test('no console errors', () => {
  assert.deepEqual(problems, []);
});
