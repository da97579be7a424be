// The last steps of the npm package (scripts/package.sh), in the package directory:
//  - web.js, the browser/bundler entry: the wasm-bindgen web glue (flexlab.js) with every
//    export re-exported, each function and class guarded so that a call before the wasm is
//    initialised throws "flexlab: solve() called before the wasm module was initialised: `await
//    init()` first …" instead of wasm-bindgen's "Cannot read properties of undefined". The
//    export list is read from the glue itself, so it follows the Rust exports.
//  - flexlab.d.ts: every optional property `name?: T` of the generated types becomes
//    `name?: T | undefined`, so that `{model: undefined}` (which the solver takes as missing)
//    type-checks under exactOptionalPropertyTypes too.
//  - package.json: npm/package.json with the version given.
//
//   node npm/prepare.mjs <package dir> <version>      (flexlab.js, flexlab.d.ts in it)
import fs from 'node:fs';
import path from 'node:path';
import { pathToFileURL } from 'node:url';

const dir = path.resolve(process.argv[2]);
const version = process.argv[3];
if (!version) throw new Error('usage: node npm/prepare.mjs <package dir> <version>');
const glue = await import(pathToFileURL(path.join(dir, 'flexlab.js')).href);
const isClass = (v) => typeof v === 'function' && /^class\b/.test(Function.prototype.toString.call(v));
const names = Object.keys(glue).filter((k) => k !== 'default' && k !== 'initSync').sort();
const lines = [
  '// The browser/bundler entry of flexlab (written by npm/prepare.mjs): the web glue flexlab.js,',
  '// every call checked to come after `await init()` (or `initSync({ module })`).',
  "import * as glue from './flexlab.js';",
  '',
  'let ready = false;',
  'function check(name) {',
  '  if (!ready) {',
  '    throw new Error(`flexlab: ${name} called before the wasm module was initialised: ` +',
  "      '`await init()` first (in a browser or bundler: import init, { solve } from \\'flexlab\\'; await init();), ' +",
  "      'or initSync({ module: bytes }). In Node, import from \\'flexlab\\' (initialised on import).');",
  '  }',
  '}',
  '',
  '/** Load and instantiate flexlab_bg.wasm (a URL, Response, bytes or module; default: next to this file). */',
  'export default async function init(moduleOrPath) {',
  '  const out = await glue.default(moduleOrPath);',
  '  ready = true;',
  '  return out;',
  '}',
  '/** Instantiate from wasm bytes or a WebAssembly.Module, synchronously. */',
  'export function initSync(module) {',
  '  const out = glue.initSync(module);',
  '  ready = true;',
  '  return out;',
  '}',
];
for (const n of names) {
  const v = glue[n];
  if (isClass(v)) {
    lines.push(`export class ${n} extends glue.${n} {`, `  constructor(...args) { check('new ${n}()'); super(...args); }`, '}');
  } else if (typeof v === 'function') {
    lines.push(`export function ${n}(...args) { check('${n}()'); return glue.${n}(...args); }`);
  } else {
    lines.push(`export const ${n} = glue.${n};`);
  }
}
fs.writeFileSync(path.join(dir, 'web.js'), lines.join('\n') + '\n');

// optional properties accept undefined (exactOptionalPropertyTypes)
const dtsFile = path.join(dir, 'flexlab.d.ts');
let optional = 0;
const dts = fs.readFileSync(dtsFile, 'utf8').replace(/^(\s+(?:readonly\s+)?[A-Za-z_$][\w$]*\?: )(.+?)([,;])$/gm, (m, head, type, end) => {
  if (/\|\s*undefined$/.test(type)) return m;
  optional++;
  return `${head}${type} | undefined${end}`;
});
fs.writeFileSync(dtsFile, strictReady(dts));

/**
 * The .d.ts under `tsc --strict` with no configuration (issue 30): the disposable lib that
 * wasm-bindgen's `[Symbol.dispose]` needs referenced from the file; `FlexlabError`, the type of
 * what every export throws (an Error with the `field` at fault); and each overloaded export
 * (solve, loadPath) with its chain overload last, so that a typo in a chain scenario (the
 * common one) is reported against `Scenario`, not `MechanismScenario`.
 * @param {string} text
 */
function strictReady(text) {
  let t = text;
  // (esnext.disposable uses Symbol.toStringTag: es2015.symbol.wellknown, absent from the default ES5 lib)
  if (!t.includes('reference lib="esnext.disposable"')) t = `/// <reference lib="es2015.symbol.wellknown" />\n/// <reference lib="esnext.disposable" />\n${t}`;
  for (const name of ['solve', 'loadPath']) {
    // one overload: its JSDoc and its line
    const re = new RegExp(`(/\\*\\*(?:(?!\\*/)[\\s\\S])*?\\*/\\n)?export function ${name}\\(scenario: (Scenario|MechanismScenario),[^\\n]*\\n`, 'g');
    const found = [...t.matchAll(re)];
    const chain = found.find((m) => m[2] === 'Scenario'), mech = found.find((m) => m[2] === 'MechanismScenario');
    if (!chain || !mech || chain.index > mech.index) continue;
    t = t.replace(chain[0], '');
    t = t.replace(mech[0], mech[0] + chain[0]);
  }
  if (!/export interface FlexlabError\b/.test(t)) {
    t += `
/**
 * What every export throws on bad input: an Error whose \`field\` names the input at fault
 * (e.g. "segments[0].flexure.ei"), as the message does.
 * @example try { solve(s); } catch (e) { console.log((e as FlexlabError).field); }
 */
export interface FlexlabError extends Error {
  /** The path of the field at fault in the input (e.g. "loads[1].force"). */
  readonly field: string;
}
`;
  }
  return t;
}

const pkg = JSON.parse(fs.readFileSync(new URL('./package.json', import.meta.url), 'utf8'));
pkg.version = version;
fs.writeFileSync(path.join(dir, 'package.json'), JSON.stringify(pkg, null, 2) + '\n');
console.log(`package: web.js with ${names.length} guarded exports; ${optional} optional properties | undefined`);
