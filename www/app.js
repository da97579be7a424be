// @ts-check
// Flexlab main page: the start. The page's modules are in app/ (one explicit state module,
// app/state.js, that the others import); the mechanics are in the wasm package.
//
//   app/state.js     the UI state (serialisable), the runtime references, debug counters
//   app/solve.js     one solve round: jobs (warm or cold), outcomes, the first picture
//   app/frame.js     the frame loop: solve when dirty, drag tracking, draw
//   app/picture.js   the drawing's inputs: pads, handles, badges
//   app/world.js     the world window: fit, expand
//   app/panel.js     the panel (tables, messages, fields) and its throttling while dragging
//   app/inputs.js    the load and tendon fields, edits, announcements
//   app/handles.js   pointer, keyboard and wheel on the drawing's handles
//   app/controls.js  legend, presets, units, ellipse scale, view options
//   app/link.js      the UI state in and out, the link (URL hash)
//   app/exports.js   SVG / PNG / CSV / JSON exports, the share panel
//   app/plots.js     the load sweep and its plots
//   app/pads.js      load pads: names, loads
import { $ } from './dom.js';
import { createView } from './draw.js';
import { createEditor, getPath } from './editor.js';
import { installModelCss } from './models.js';
import { DEFAULT_PRESET, presetById } from './presets.js';
import { createSolver } from './solver.js';
import { applyTheme, effectiveTheme, wireThemeSelect } from './theme.js';
import { applyModelOptions, applyPreset, buildLegend, buildPresets, syncEllipseSlider, updateUnitLabels, wireView } from './app/controls.js';
import { drawingSvg, exportJsonData, exportTables, loadExport, wireShare } from './app/exports.js';
import { wireHandles } from './app/handles.js';
import { announce, edit, wireLoadInputs, wireTendon } from './app/inputs.js';
import { copyLink, getUiState, restoreFromHash, scheduleHash, setUiState, writeHash } from './app/link.js';
import { loadMaterials, wireStiffness } from './app/materials.js';
import { wireProfile } from './app/profile-plot.js';
import { wireStress } from './app/stress.js';
import { wireVibration } from './app/vibration.js';
import { observeVisibility, panel, renderPanel } from './app/panel.js';
import { render } from './app/picture.js';
import { ramping, startRamp, stopRamp, wirePresentation } from './app/present.js';
import { plotCurves, plotsLoad, sweep } from './app/plots.js';
import { PLOTS_ON, SOLVE_TIMEOUT_MS, mech, rt, state, ui } from './app/state.js';
import * as M from './mechanism.js';
// the package, for the first picture's one solve in the page (the worker does every other)
import * as pagePkg from './pkg/flexlab.js';

// ---------------------------------------------------------------- start

async function main() {
  // the solver first (index.html has started its worker): it gets ready while the page is built
  // (the first round in the page when it is the default picture, not a link's: see solver.js)
  const solverP = createSolver({ timeoutMs: SOLVE_TIMEOUT_MS, pageFirst: location.hash ? null : pagePkg });
  solverP.catch(() => {});
  installModelCss();
  rt.view = createView($('view'));
  rt.view.setWorld(ui().world);
  rt.editor = createEditor($('editor'), {
    change: (mutate, opts) => edit(mutate, opts),
    applyJSON: (mm) => {
      edit((m) => {
        Object.assign(m, mm);
        return 'Scenario applied';
      }, { structural: true, fit: true });
      ui().selected = Math.min(ui().selected, Math.max(0, M.padList(mech()).length - 1));
    },
    parseError: (text) => {
      state.error = { text, path: null, whole: true, reason: 'parse' };
      renderPanel();
    },
    // strict input: the solver reads the JSON as typed; an unknown field is named
    check: async (scenario) => {
      if (!rt.solver) return null;
      const [o] = await rt.solver.run([{ id: 'json-check', scenario }]);
      return !o.ok && o.field && /unknown field/.test(o.error ?? '') ? { field: o.field, message: o.error } : null;
    },
  });
  buildLegend();
  buildPresets();
  wireLoadInputs();
  wireTendon();
  wireHandles();
  wireView();
  wireShare();
  wirePresentation();
  wireStiffness();
  wireStress();
  wireProfile();
  wireVibration();
  applyTheme(ui().theme, { remember: false });
  rt.themeSelect = wireThemeSelect($('theme'), (t) => {
    ui().theme = t;
    scheduleHash();
    announce(`${t === 'auto' ? `system theme (${effectiveTheme(t)})` : `${t} theme`}`);
  });
  // (the plots: their graphics, not the section, whose title line may show alone at the bottom
  // of the first screen; nothing of them is seen then, they wait for the end of a drag)
  observeVisibility({ results: $('results'), editor: $('editor'), plots: document.querySelector('#plots .sweep-plots') ?? $('plots') });
  if (!PLOTS_ON) $('plots').hidden = true;
  updateUnitLabels();
  syncEllipseSlider();
  applyModelOptions();
  try {
    rt.solver = await solverP;
  } catch (e) {
    const msg = $('message');
    msg.hidden = false;
    msg.textContent = `Could not load the solver package (www/pkg): ${e?.message ?? e}. Run \`make build\`.`;
    $('version').textContent = 'not loaded';
    document.body.dataset.ready = 'error';
    return;
  }
  $('version').textContent = `flexlab ${rt.solver.version}`;
  $('version').title = rt.solver.inWorker ? 'solving in a web worker' : 'solving in the page';
  Object.assign(window.flexlabDebug, {
    panel, // its drag timers (tests/browser/drag-editor.test.mjs waits for them)
    redraw: () => {
      renderPanel();
      render();
    },
    solver: rt.solver,
    getUiState,
    setUiState,
    getPath,
    sweep,
    sweepIdle: () => !PLOTS_ON || plotsLoad.failed || (!!rt.sweeper && !rt.sweeper.busy && !rt.plotsRaf && !rt.plotsTimer && !rt.plotsDeferred && !sweep.deferTimer && !sweep.deferred),
    plotCurves,
    linkHash: () => (writeHash(true), rt.lastHash),
    copyLink,
    exportSvgText: drawingSvg, // (async: export.js loads on first use)
    exportCsvText: async () => (await loadExport()).toCSV([], exportTables()),
    exportJsonData,
    ramp: { start: startRamp, stop: stopRamp, playing: ramping },
  });
  state.ready = true;
  loadMaterials();
  if (!restoreFromHash()) applyPreset(presetById(DEFAULT_PRESET), { now: true });
}

main();

