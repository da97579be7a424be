#!/usr/bin/env bash
# Idempotent install of the docs-generator recipe tests' dependencies (make test-docs), in the
# style of scripts/setup.sh: a fast no-op when nothing changed.
#   tests/docs/node_modules   VitePress (npm ci from package-lock.json; esbuild's binary comes
#                             inside its npm package, nothing else is downloaded)
#   target/docs-venv          MkDocs from PyPI (requirements.txt, pinned), in a venv
# Chromium and playwright-core are those of the browser tests (scripts/setup.sh --browser).
# shellcheck source=scripts/lib.sh
source "$(dirname "${BASH_SOURCE[0]}")/../../scripts/lib.sh"
export PLAYWRIGHT_SKIP_BROWSER_DOWNLOAD=1

ok() { printf '  ok       %s\n' "$*"; }
doing() { printf '  install  %s\n' "$*"; }
here="$FLEXLAB_ROOT/tests/docs"

# npm: when package.json or the lock file changed since the last install (a stamp)
stamp="$here/node_modules/.flexlab-setup-stamp"
fp=$(cat "$here/package.json" "$here/package-lock.json" | sha256sum | cut -d' ' -f1)
if [ -f "$stamp" ] && [ "$(cat "$stamp")" = "$fp" ]; then
  ok "tests/docs npm packages (up to date)"
else
  doing "tests/docs: npm ci (vitepress)"
  (cd "$here" && npm ci --no-audit --no-fund --loglevel=error)
  echo "$fp" >"$stamp"
fi

# Python: a venv with the pinned MkDocs, when requirements.txt changed (a stamp)
venv="$FLEXLAB_ROOT/target/docs-venv"
vstamp="$venv/.flexlab-setup-stamp"
vfp=$(sha256sum <"$here/requirements.txt" | cut -d' ' -f1)
if [ -x "$venv/bin/mkdocs" ] && [ -x "$venv/bin/sphinx-build" ] && [ -f "$vstamp" ] && [ "$(cat "$vstamp")" = "$vfp" ]; then
  ok "MkDocs/Sphinx venv target/docs-venv (up to date)"
else
  command -v python3 >/dev/null 2>&1 || die "python3 not found (apt-get install -y python3 python3-venv)"
  if ! python3 -m venv --help >/dev/null 2>&1; then die "python3 -m venv unavailable (apt-get install -y python3-venv)"; fi
  doing "MkDocs and Sphinx into target/docs-venv (pip, requirements.txt)"
  rm -rf "$venv"
  python3 -m venv "$venv"
  "$venv/bin/pip" install --quiet --disable-pip-version-check -r "$here/requirements.txt"
  echo "$vfp" >"$vstamp"
fi
ok "docs generators: vitepress $(node -p "require('$here/node_modules/vitepress/package.json').version"), $("$venv/bin/mkdocs" --version | awk '{print "mkdocs", $3}'), $("$venv/bin/sphinx-build" --version)"
