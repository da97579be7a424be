// Node entry of the flexlab package: the web-target glue, initialised synchronously from the
// wasm file next to it, so `import { solve } from 'flexlab'` is ready to call.
import { readFileSync } from 'node:fs';
import init, { initSync } from './flexlab.js';

initSync({ module: readFileSync(new URL('./flexlab_bg.wasm', import.meta.url)) });

export * from './flexlab.js';
// `await init()` also works (it returns at once: the module is already initialised).
export default init;
