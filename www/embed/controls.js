// @ts-check
// <flexlab-view>'s control bar: a toggle per model (or a legend without toggles) and the
// tendon tension slider, built from the element's configuration.
import { show } from '../units.js';
import { modelColor } from './style.js';

/**
 * (Re)build the bar of `view` (the element: its _config, _bar, _hidden, _draw, _request).
 * @param {any} view
 */
export function buildControls(view) {
  const { controls, models, mech } = view._config;
  view._bar.replaceChildren();
  if (controls.has('models')) {
    for (const m of models) {
      const lab = document.createElement('label');
      lab.title = m.title;
      const cb = document.createElement('input');
      cb.type = 'checkbox';
      cb.checked = !view._hidden.has(m.key);
      cb.dataset.model = m.key;
      cb.addEventListener('change', () => {
        if (cb.checked) view._hidden.delete(m.key);
        else view._hidden.add(m.key);
        view._draw();
      });
      const sw = document.createElement('span');
      sw.className = 'sw';
      sw.style.borderTopColor = modelColor(m.model);
      if (m.model.line.dash) sw.style.borderTopStyle = 'dashed';
      lab.append(cb, sw, m.label);
      view._bar.append(lab);
    }
  } else {
    // a legend without toggles
    for (const m of models) {
      const s = document.createElement('span');
      s.className = 'note';
      const sw = document.createElement('span');
      sw.className = 'sw';
      sw.style.borderTopColor = modelColor(m.model);
      s.append(sw, ` ${m.label}`);
      view._bar.append(s);
    }
  }
  if (controls.has('tension') && mech.tendon) {
    const lab = document.createElement('label');
    const max = view._config.view?.tensionMax ?? Math.max(4, 2 * mech.tendon.tension);
    const r = document.createElement('input');
    Object.assign(r, { type: 'range', min: 0, max, step: max / 200, value: mech.tendon.tension });
    r.setAttribute('aria-label', 'Tendon tension');
    const out = document.createElement('output');
    const fmtT = () => { out.textContent = `${show(view._config.sys, 'force', mech.tendon.tension)} ${view._config.sys.force.unit}`; };
    fmtT();
    r.addEventListener('input', () => {
      mech.tendon.tension = Number(r.value);
      fmtT();
      view._request();
    });
    lab.append('Tension', r, out);
    view._bar.append(lab);
  }
}
