# shellcheck shell=bash
# Shared helpers for the flexlab build/test scripts. Source it; do not run it.
#
# After sourcing:
#   FLEXLAB_ROOT          the repository root
#   flexlab_wasm_mode     prints "plain" (the active rustc has a wasm32 std, e.g. a rustup
#                         target) or "debian" (use Debian's rustc-web + -Zbuild-std)
#   flexlab_wasm_env      exports the environment for cargo/wasm-pack targeting wasm32 and
#                         sets the array WASM_CARGO_ARGS (extra cargo args) and WASM_PACK_MODE
#   flexlab_wasm_bindgen_version   the exact wasm-bindgen version from Cargo.lock

set -euo pipefail

FLEXLAB_ROOT="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
export FLEXLAB_ROOT

# cargo-installed tools (wasm-pack, wasm-bindgen) live here; make sure they are found.
_cargo_bin="${CARGO_HOME:-$HOME/.cargo}/bin"
case ":$PATH:" in
  *":$_cargo_bin:"*) ;;
  *) export PATH="$_cargo_bin:$PATH" ;;
esac
unset _cargo_bin

# The Debian toolchain used when no wasm32 std is available to the active rustc.
DEBIAN_RUSTC=/usr/bin/rustc
DEBIAN_CARGO=/usr/bin/cargo
DEBIAN_RUST_SRC=/usr/lib/rustlib/src/rust/library
DEBIAN_RUST_LLD=/usr/bin/rust-lld
DEBIAN_RUST_PACKAGES=(rustc-web cargo-web rust-web-src rust-web-llvm lld-22)

log() { printf '%s\n' "$*" >&2; }
die() { printf 'error: %s\n' "$*" >&2; exit 1; }

# True when the rustc first on PATH ships a wasm32-unknown-unknown std
# (a rustup target, or a distro toolchain that includes it).
flexlab_has_plain_wasm_target() {
  command -v rustc >/dev/null 2>&1 || return 1
  local sysroot
  sysroot="$(rustc --print sysroot 2>/dev/null)" || return 1
  [ -d "$sysroot/lib/rustlib/wasm32-unknown-unknown/lib" ]
}

flexlab_wasm_mode() {
  case "${FLEXLAB_WASM_MODE:-}" in
    plain|debian) echo "$FLEXLAB_WASM_MODE"; return ;;
    "") ;;
    *) die "FLEXLAB_WASM_MODE must be 'plain' or 'debian', got '$FLEXLAB_WASM_MODE'" ;;
  esac
  if flexlab_has_plain_wasm_target; then echo plain; else echo debian; fi
}

flexlab_wasm_env() {
  WASM_MODE="$(flexlab_wasm_mode)"
  WASM_CARGO_ARGS=()
  WASM_PACK_MODE=()
  if [ "$WASM_MODE" = debian ]; then
    [ -x "$DEBIAN_RUSTC" ] && [ -x "$DEBIAN_CARGO" ] \
      || die "Debian rust toolchain missing ($DEBIAN_RUSTC, $DEBIAN_CARGO); run scripts/setup.sh"
    # /usr/bin first so that `cargo` (also when wasm-pack runs it) is Debian's cargo.
    export PATH="/usr/bin:$PATH"
    export RUSTC="$DEBIAN_RUSTC"
    export RUSTC_BOOTSTRAP=1
    # Separate target dir so the Debian toolchain does not thrash the native build cache.
    export CARGO_TARGET_DIR="$FLEXLAB_ROOT/target/wasm-debian"
    WASM_CARGO_ARGS=(-Zbuild-std=std,panic_abort)
    # wasm-pack's normal mode insists on a rustup sysroot with the target installed.
    WASM_PACK_MODE=(--mode force)
  fi
  export WASM_MODE
}

flexlab_wasm_bindgen_version() {
  local lock="$FLEXLAB_ROOT/Cargo.lock"
  [ -f "$lock" ] || die "Cargo.lock not found at $lock"
  local v
  v="$(awk '$0 == "name = \"wasm-bindgen\"" { getline; gsub(/"/, "", $3); print $3; exit }' "$lock")"
  [ -n "$v" ] || die "could not find the wasm-bindgen version in Cargo.lock"
  echo "$v"
}
