// @ts-check
// Light / dark theme shared by the pages. "auto" follows prefers-color-scheme; "light" and
// "dark" set data-theme on <html> (the CSS palettes switch on it). The last choice is
// remembered in localStorage so that every page opens in it; on the main page the theme is
// also part of the shared state (URL).
export const THEMES = ['auto', 'light', 'dark'];
const KEY = 'flexlab-theme';

export function storedTheme() {
  try {
    const t = localStorage.getItem(KEY);
    return THEMES.includes(t) ? t : 'auto';
  } catch {
    return 'auto';
  }
}

/** Apply a theme to the document (and remember it). */
export function applyTheme(theme, { remember = true } = {}) {
  const t = THEMES.includes(theme) ? theme : 'auto';
  const root = document.documentElement;
  if (t === 'auto') delete root.dataset.theme;
  else root.dataset.theme = t;
  if (remember) {
    try {
      localStorage.setItem(KEY, t);
    } catch {
      // storage may be unavailable (private mode, file://): the choice still holds for this page
    }
  }
  return t;
}

/** The palette in effect: 'light' or 'dark'. */
export function effectiveTheme(theme) {
  if (theme === 'light' || theme === 'dark') return theme;
  return typeof matchMedia === 'function' && matchMedia('(prefers-color-scheme: dark)').matches ? 'dark' : 'light';
}

/**
 * Wire a <select> (options auto / light / dark) to the theme. `onChange(theme)` is called after
 * the user picks one. Returns { set(theme) } to reflect a theme set elsewhere.
 */
/** @param {HTMLSelectElement} select @param {(theme: string) => void} [onChange] */
export function wireThemeSelect(select, onChange = () => {}) {
  select.value = document.documentElement.dataset.theme ?? 'auto';
  select.addEventListener('change', () => {
    const t = applyTheme(select.value);
    onChange(t);
  });
  return {
    set(t) {
      select.value = THEMES.includes(t) ? t : 'auto';
    },
  };
}

/** Secondary pages: apply the remembered theme and wire the header's select, if any. */
export function initPageTheme(selectId = 'theme') {
  applyTheme(storedTheme(), { remember: false });
  const sel = document.getElementById(selectId);
  if (sel) wireThemeSelect(/** @type {HTMLSelectElement} */ (sel));
}
