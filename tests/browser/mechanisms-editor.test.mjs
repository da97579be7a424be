// Browser test of mechanisms.html's scenario editor: the JSON of the preset shown, errors next
// to it naming the field (the page's structure checks and the solver's Error.field), an edited
// parallelogram solved and dragged (24 EI/L³ scales as 1/L³), the edited scenario in the link.
// Debian chromium through playwright-core; no browser download.
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { openBrowser, mechanismsSolved } from './harness.mjs';

let h;
let page;
const problems = [];

/** Wait until the page has solved its current drag and drawn it. */
const solved = (p = page, timeout = 30000) => mechanismsSolved(p, timeout);
const exactRow = (p = page) => p.evaluate(() => ({ ...(/** @type {HTMLElement} */ (document.querySelector('#tbody tr[data-model="exact"]')).dataset) }));

before(async () => {
  h = await openBrowser();
  ({ page } = await h.newPage({ viewport: { width: 1280, height: 900 } }, problems));
  await page.goto(`${h.url}mechanisms.html`);
  await page.waitForSelector('body[data-ready="true"]', { timeout: 30000 });
  await solved();
  await page.click('#editor-box summary');
});

after(async () => {
  await h?.close();
});

/** Put text in the editor, Apply, and wait for the error box or a solved page. */
async function apply(text) {
  await page.fill('#scenario-text', text);
  const before = await page.evaluate(() => document.querySelector('#view')?.dataset.solved);
  await page.click('#apply');
  await page.waitForFunction((b) => !document.querySelector('#editor-error')?.hidden || document.querySelector('#view')?.dataset.solved !== b, before, { timeout: 30000 });
  await solved();
}

test('the editor shows the preset\u2019s scenario, and follows the preset buttons', async () => {
  const j = JSON.parse(await page.inputValue('#scenario-text'));
  assert.equal(j.flexures.length, 2);
  assert.deepEqual(j.flexures[1].base.at, [0, 0.5]);
  assert.equal(j.axis, 'y');
  await page.click('[data-preset="cross-axis"]');
  await solved();
  const k = JSON.parse(await page.inputValue('#scenario-text'));
  assert.equal(k.axis, 'x');
  assert.ok(Math.abs(k.flexures[0].base.angle - Math.PI / 4) < 1e-12);
  await page.click('[data-preset="parallelogram"]');
  await solved();
});

test('errors next to the editor name the field; the page keeps the last good scenario', async () => {
  const good = JSON.parse(await page.inputValue('#scenario-text'));
  const rowBefore = await exactRow();
  const cases = [
    ['{"bodies": [', 'json', /not valid JSON/],
    [JSON.stringify({ ...good, flexures: [good.flexures[0], { ...good.flexures[1], base: { ...good.flexures[1].base, body: 5 } }] }), 'flexures[1].base.body', /must be a whole number from -1 to 0, got 5/],
    [JSON.stringify({ ...good, bodies: [{ pose: { x: '1', y: 0 } }] }), 'bodies[0].pose.x', /must be a finite number/],
    [JSON.stringify({ ...good, axis: 'z' }), 'axis', /must be "x" or "y"/],
    [JSON.stringify({ ...good, wobble: 1 }), 'wobble', /unknown field/],
    [JSON.stringify({ ...good, handle: [1e9, 0] }), 'handle', /more than 20 flexure lengths/],
    [JSON.stringify({ ...good, bodies: Array(17).fill(good.bodies[0]) }), 'bodies', /1 to 16 bodies/],
    ['{'.repeat(5000), 'json', /not valid JSON/],
    [JSON.stringify({ ...good, flexures: good.flexures.map((f) => ({ ...f, length: 1e300 })) }), 'flexures[0].length', /must be between 1e-100 and 1e100/],
    // the solver's own checks, its Error.field
    [JSON.stringify({ ...good, flexures: [{ ...good.flexures[0], length: -1 }, good.flexures[1]] }), 'flexures[0].length', /flexures\[0\]\.length: must be > 0, got -1/],
    [JSON.stringify({ ...good, flexures: [{ ...good.flexures[0], base: { body: 0, at: [0, 0], angle: 0 }, tip: undefined }] }), 'bodies[0]', /not connected to the ground/],
  ];
  for (const [text, field, re] of cases) {
    await apply(text);
    assert.equal(await page.locator('#editor-error').isVisible(), true, field);
    assert.equal(await page.locator('#editor-error').getAttribute('data-field'), field);
    assert.match(await page.locator('#editor-error').innerText(), re);
    assert.equal(await page.locator('#scenario-text').getAttribute('aria-invalid'), 'true');
  }
  const rowAfter = await exactRow();
  assert.equal(rowAfter.y, rowBefore.y, 'the picture is the last good one');
  assert.equal(await page.locator('[data-preset="parallelogram"]').getAttribute('aria-pressed'), 'true');
});

test('an edited parallelogram (flexures 0.8 L): solved, dragged by displacement, 24 EI/L³ / 0.8³; in the link', async () => {
  await page.click('#revert');
  await solved();
  assert.equal(await page.locator('#editor-error').isHidden(), true, 'Back to the preset clears the error');
  const good = JSON.parse(await page.inputValue('#scenario-text'));
  assert.equal(good.flexures.length, 2, 'the preset’s scenario back in the editor');
  const e = { ...good, bodies: [{ pose: { x: 0.8, y: 0.25, angle: 0 } }], flexures: good.flexures.map((f) => ({ ...f, length: 0.8 })) };
  await apply(JSON.stringify(e));
  assert.equal(await page.locator('#editor-error').isHidden(), true, await page.locator('#editor-error').innerText());
  assert.equal(await page.locator('#scenario-text').getAttribute('aria-invalid'), 'false');
  assert.equal(await page.locator('#presets [aria-pressed="true"]').count(), 0, 'no preset button pressed');
  await page.check('#drive');
  await solved();
  await page.focus('#view');
  await page.keyboard.press('ArrowUp');
  await solved();
  const r = await exactRow();
  assert.equal(r.error, 'false');
  const want = (24 / 0.8 ** 3) * 0.01;
  assert.ok(Math.abs(Number(r.fy) - want) < 0.01 * want, `reaction ${r.fy} vs ${want}`);
  assert.ok(await page.locator('#svg path.shape[data-model="exact"]').count() === 2);
  // the link carries the edited scenario
  await page.waitForFunction(() => {
    try { return JSON.parse(atob(location.hash.slice(4).replace(/-/g, '+').replace(/_/g, '/'))).preset === 'custom'; } catch { return false; }
  });
  const { context, page: p2, problems: pr } = await h.newPage({ viewport: { width: 1280, height: 900 } });
  await p2.goto(page.url());
  await p2.waitForSelector('body[data-ready="true"]', { timeout: 30000 });
  await p2.waitForFunction(() => /** @type {any} */ (window).flexlabMechanisms?.state.preset.id === 'custom' && Math.abs(window.flexlabMechanisms.state.s.d[1] - 0.01) < 1e-12);
  await solved(p2);
  const r2 = await exactRow(p2);
  assert.ok(Math.abs(Number(r2.fy) - Number(r.fy)) < 1e-9, `${r2.fy} vs ${r.fy}`);
  assert.equal(JSON.parse(await p2.inputValue('#scenario-text')).flexures[0].length, 0.8);
  assert.deepEqual(pr, []);
  await context.close();
  await page.uncheck('#drive');
  assert.deepEqual(problems, []);
});
