// Strict input in the page's JSON editor (issue 32): a scenario with a field the solver does
// not know is not applied; the solver's message (`laods: unknown field; did you mean
// loads?`) is shown beside the JSON, the key is selected in it, and the picture is kept. A
// well-formed scenario still applies. Run: node --test strict-editor.test.mjs
import { test, before, after } from 'node:test';
import assert from 'node:assert/strict';
import { openBrowser, ready, settled, screenshot } from './harness.mjs';

let h;
let page;
let problems;

before(async () => {
  h = await openBrowser();
  ({ page, problems } = await h.newPage());
  await page.goto(h.url);
  await ready(page);
  await settled(page);
});

after(async () => {
  await h?.close();
});

const FLEX = '{"flexure": {"length": 1, "ei": 1}}';
const typos = [
  [`{"segments": [${FLEX}], "laods": [{"segment": 0, "at": [0, 0], "force": [0, 1], "moment": 0}]}`, 'laods', 'laods: unknown field; did you mean loads?'],
  ['{"segments": [{"flexure": {"length": 1, "ei": 1, "EI": 5}}]}', 'EI', 'segments[0].flexure.EI: unknown field; did you mean ei?'],
  [`{"modle": "scm", "segments": [${FLEX}]}`, 'modle', 'modle: unknown field; did you mean model?'],
  [`{"segments": [${FLEX}], "loads": [{"segment": 0, "force": [0, 1], "momnet": 3}]}`, 'momnet', 'loads[0].momnet: unknown field; did you mean moment?'],
  [`{"segments": [${FLEX}], "probes": [{"segment": 0, "att": [0, 0]}]}`, 'att', 'probes[0].att: unknown field; did you mean at?'],
];

test('a typo in the JSON: named beside it with the nearest field, selected, nothing applied', async () => {
  await page.evaluate(() => { document.getElementById('json-details').open = true; });
  const d0 = await page.locator('#shape-exact').getAttribute('d');
  const json0 = await page.locator('#scenario-json').inputValue();
  for (const [text, key, message] of typos) {
    await page.fill('#scenario-json', text);
    await page.click('#json-apply');
    await page.waitForFunction(() => !document.getElementById('json-error').hidden, null, { timeout: 15000 });
    const shown = await page.locator('#json-error').innerText();
    assert.ok(shown.includes(message), `${shown} names ${message}`);
    assert.equal(await page.locator('#json-error').getAttribute('data-field'), message.split(': ')[0]);
    assert.equal(await page.locator('#scenario-json').getAttribute('aria-invalid'), 'true');
    const selected = await page.evaluate(() => {
      const b = /** @type {HTMLTextAreaElement} */ (document.getElementById('scenario-json'));
      return b.value.slice(b.selectionStart, b.selectionEnd);
    });
    assert.equal(selected, key, 'the unknown key is selected in the JSON');
    await settled(page);
    assert.equal(await page.locator('#shape-exact').getAttribute('d'), d0, `nothing applied for ${key}`);
  }
  await screenshot(page, 'strict-editor-typo');
  // the same scenario spelt right applies
  await page.fill('#scenario-json', `{"segments": [${FLEX}], "loads": [{"segment": 0, "at": [0, 0], "force": [0, 1], "moment": 0}]}`);
  await page.click('#json-apply');
  await page.waitForFunction(() => document.getElementById('json-status').textContent.startsWith('applied'), null, { timeout: 15000 });
  await settled(page);
  assert.equal(await page.locator('#json-error').isVisible(), false);
  assert.notEqual(await page.locator('#shape-exact').getAttribute('d'), d0, 'the corrected scenario is drawn');
  assert.notEqual(await page.locator('#scenario-json').inputValue(), json0);
  assert.deepEqual(problems, [], problems.join('\n'));
});
