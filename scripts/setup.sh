#!/usr/bin/env bash
# Idempotent setup: installs what the build and the tests need, and is a fast no-op when
# everything is already there.
#
#   scripts/setup.sh            native Rust tools + the wasm toolchain (wasm-pack, wasm-bindgen)
#   scripts/setup.sh --browser  also Chromium/ChromeDriver and tests/browser's npm packages
#
# The wasm toolchain: when the active rustc has a wasm32-unknown-unknown std (e.g. a rustup
# target) it is used as is; otherwise Debian's rustc-web/cargo-web + rust-src + rust-lld are
# installed with apt and the wasm build uses -Zbuild-std (see scripts/lib.sh).
# shellcheck source=scripts/lib.sh disable=SC2034
source "$(dirname "${BASH_SOURCE[0]}")/lib.sh"

# Installed when missing; any already-installed version is accepted.
WASM_PACK_VERSION="${WASM_PACK_VERSION:-0.15.1}"

want_browser=0
for arg in "$@"; do
  case "$arg" in
    --browser) want_browser=1 ;;
    -h|--help) sed -n '2,12p' "$0"; exit 0 ;;
    *) die "unknown argument: $arg" ;;
  esac
done

export DEBIAN_FRONTEND=noninteractive
# Never let an npm package fetch a browser of its own: we use Debian's chromium.
export PLAYWRIGHT_SKIP_BROWSER_DOWNLOAD=1

ok() { printf '  ok       %s\n' "$*"; }
doing() { printf '  install  %s\n' "$*"; }

# ---------------------------------------------------------------- apt helpers
APT_WANTED=()
deb_installed() { # pkg...
  local p status
  for p in "$@"; do
    status="$(dpkg-query -W -f='${db:Status-Abbrev}' "$p" 2>/dev/null || true)"
    [[ "$status" == ii* ]] || return 1
  done
}
have_apt() { command -v apt-get >/dev/null 2>&1 && command -v dpkg-query >/dev/null 2>&1; }
want_deb() { # pkg... : queue the ones that are not installed
  local p
  for p in "$@"; do deb_installed "$p" || APT_WANTED+=("$p"); done
}
apt_install_wanted() {
  [ "${#APT_WANTED[@]}" -gt 0 ] || return 0
  have_apt || die "need Debian packages (${APT_WANTED[*]}) but apt-get is not available"
  local sudo=()
  if [ "$(id -u)" -ne 0 ]; then
    command -v sudo >/dev/null 2>&1 || die "need root (or sudo) to apt-get install ${APT_WANTED[*]}"
    sudo=(sudo -n)
  fi
  doing "apt: ${APT_WANTED[*]}"
  "${sudo[@]}" apt-get update -q
  "${sudo[@]}" apt-get install -y -q "${APT_WANTED[@]}"
  APT_WANTED=()
}

# ---------------------------------------------------------------- cargo install helpers
wait_for_other_cargo_install() { # crate
  local waited=0
  while pgrep -f "cargo install $1( |$)" >/dev/null 2>&1; do
    [ "$waited" -eq 0 ] && log "  waiting  another 'cargo install $1' is running; waiting for it"
    sleep 5
    waited=$((waited + 5))
    [ "$waited" -lt 3600 ] || die "gave up waiting for the other 'cargo install $1'"
  done
}
tool_version() { # binary -> second word of `binary --version`, or empty
  command -v "$1" >/dev/null 2>&1 || return 0
  "$1" --version 2>/dev/null | awk 'NR == 1 { print $2 }' | sed 's/^v//'
}

echo "setup: checking tools (installs only what is missing)"

# ---------------------------------------------------------------- native Rust
command -v cargo >/dev/null 2>&1 || die "cargo not found: install Rust (https://rustup.rs) first"
missing_components=()
cargo fmt --version >/dev/null 2>&1 || missing_components+=(rustfmt)
cargo clippy --version >/dev/null 2>&1 || missing_components+=(clippy)
if [ "${#missing_components[@]}" -gt 0 ]; then
  command -v rustup >/dev/null 2>&1 || die "missing ${missing_components[*]} and no rustup to add them"
  doing "rustup components: ${missing_components[*]}"
  rustup component add "${missing_components[@]}"
fi
ok "native rust: $(rustc --version)"

# ---------------------------------------------------------------- Node.js (wasm tests, smoke tests)
if ! command -v node >/dev/null 2>&1 || ! command -v npm >/dev/null 2>&1; then
  want_deb nodejs npm
fi

# ---------------------------------------------------------------- wasm toolchain
mode="$(flexlab_wasm_mode)"
if [ "$mode" = debian ]; then
  if have_apt; then
    want_deb "${DEBIAN_RUST_PACKAGES[@]}"
  elif command -v rustup >/dev/null 2>&1; then
    doing "rustup target wasm32-unknown-unknown (no apt-get for the Debian toolchain)"
    rustup target add wasm32-unknown-unknown
    mode="$(flexlab_wasm_mode)"
  else
    die "no wasm32-unknown-unknown std for $(command -v rustc) and no apt-get/rustup to get one"
  fi
fi

# ---------------------------------------------------------------- browser (Debian chromium)
if [ "$want_browser" -eq 1 ]; then
  if have_apt; then
    want_deb chromium chromium-driver
  elif ! command -v chromium >/dev/null 2>&1; then
    log "  warning  chromium not found and no apt-get; the browser tests may fail"
  fi
fi

apt_install_wanted
command -v node >/dev/null 2>&1 || die "node not found after setup"

if [ "$mode" = debian ]; then
  [ -x "$DEBIAN_RUSTC" ] || die "$DEBIAN_RUSTC missing after installing ${DEBIAN_RUST_PACKAGES[*]}"
  [ -x "$DEBIAN_CARGO" ] || die "$DEBIAN_CARGO missing after installing ${DEBIAN_RUST_PACKAGES[*]}"
  [ -d "$DEBIAN_RUST_SRC" ] || die "$DEBIAN_RUST_SRC missing (package rust-web-src)"
  [ -x "$DEBIAN_RUST_LLD" ] || die "$DEBIAN_RUST_LLD missing (package rust-web-llvm / lld-22)"
  ok "wasm toolchain: Debian $("$DEBIAN_RUSTC" --version) with -Zbuild-std"
else
  ok "wasm toolchain: $(rustc --version) with its wasm32-unknown-unknown target"
fi
if [ "$want_browser" -eq 1 ] && command -v chromium >/dev/null 2>&1; then
  ok "browser: $(chromium --version 2>/dev/null | head -n1)"
fi

# ---------------------------------------------------------------- wasm-bindgen-cli (exact version)
wb_want="$(flexlab_wasm_bindgen_version)"
if [ "$(tool_version wasm-bindgen)" != "$wb_want" ] \
  || [ "$(tool_version wasm-bindgen-test-runner)" != "$wb_want" ]; then
  wait_for_other_cargo_install wasm-bindgen-cli
fi
if [ "$(tool_version wasm-bindgen)" = "$wb_want" ] \
  && [ "$(tool_version wasm-bindgen-test-runner)" = "$wb_want" ]; then
  ok "wasm-bindgen-cli $wb_want (matches Cargo.lock)"
else
  doing "wasm-bindgen-cli $wb_want (cargo install; takes a few minutes)"
  # (--locked does not work for wasm-bindgen-cli here; plain install is fine)
  cargo install wasm-bindgen-cli --version "$wb_want"
  [ "$(tool_version wasm-bindgen)" = "$wb_want" ] \
    || die "wasm-bindgen on PATH ($(command -v wasm-bindgen)) is not $wb_want after cargo install"
fi

# ---------------------------------------------------------------- wasm-pack
command -v wasm-pack >/dev/null 2>&1 || wait_for_other_cargo_install wasm-pack
if command -v wasm-pack >/dev/null 2>&1; then
  ok "wasm-pack $(tool_version wasm-pack)"
else
  doing "wasm-pack $WASM_PACK_VERSION (cargo install; takes a few minutes)"
  cargo install wasm-pack --version "$WASM_PACK_VERSION"
  command -v wasm-pack >/dev/null 2>&1 || die "wasm-pack not on PATH after cargo install"
fi

# ---------------------------------------------------------------- npm packages
# npm_dir DIR WHAT: npm ci (or install, without a lock file) in DIR when its package.json or
# lock file changed since the last run (a stamp in node_modules).
npm_dir() {
  local dir="$FLEXLAB_ROOT/$1" what="$2"
  [ -f "$dir/package.json" ] || { ok "$1: no package.json, nothing to install"; return 0; }
  local stamp="$dir/node_modules/.flexlab-setup-stamp" fp
  fp=$(cat "$dir/package.json" "$dir/package-lock.json" 2>/dev/null | sha256sum | cut -d' ' -f1)
  if [ -f "$stamp" ] && [ "$(cat "$stamp")" = "$fp" ]; then
    ok "$1 npm packages (up to date)"
    return 0
  fi
  doing "$1: npm install ($what)"
  (cd "$dir" && if [ -f package-lock.json ]; then npm ci --no-audit --no-fund; else npm install --no-audit --no-fund; fi)
  echo "$fp" >"$stamp"
}

npm_dir tools "binaryen's wasm-opt, for the wasm build"
npm_dir tests/node "typescript, for the type check of the npm package"
# (also without --browser: its typescript is the type check of www/, make test-ts; playwright-core
# downloads no browser)
npm_dir tests/browser "playwright-core (drives Debian chromium) and typescript (make test-ts)"

echo "setup: done"
