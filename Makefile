# flexlab: build, serve and test. The two documented entry points are `make serve` and
# `make test`; both install whatever is missing first (scripts/setup.sh, idempotent).
#
#   make serve   build www/pkg if needed, serve www/ on http://127.0.0.1:8080/ (PORT=...)
#   make test    setup, fmt + clippy, native tests, wasm32 tests under Node, build,
#                Node smoke test of www/pkg, browser tests (tests/browser), docs recipes
#   make build   wasm-pack --target web -> www/pkg/flexlab.js, www/pkg/flexlab_bg.wasm
#   make bench   native/SciPy/Node/Chromium benchmarks: table with targets, work-precision SVG (target/bench/)
#   make fuzz    the long form of the hostile-input and differential tests
#   make package the npm package: target/npm/flexlab/ and target/npm/flexlab-<version>.tgz
#   make embed-dist  the <flexlab-view> files a docs site needs -> target/embed/flexlab/
#   make test-docs   the docs-generator recipes (VitePress, MkDocs) in chromium (part of make test)
#   make checks  run the tests that measure the README's Checks figures, regenerate that table

SHELL := bash
.SHELLFLAGS := -euo pipefail -c
.NOTPARALLEL:
.DEFAULT_GOAL := help
MAKEFLAGS += --no-print-directory

CARGO_BIN := $(or $(CARGO_HOME),$(HOME)/.cargo)/bin
export PATH := $(CARGO_BIN):$(PATH)
# Never let an npm package download a browser of its own (Debian chromium is used).
export PLAYWRIGHT_SKIP_BROWSER_DOWNLOAD := 1

PORT ?= 8080
HOST ?= 127.0.0.1
export PORT HOST

# Flags for scripts/setup.sh; `make test` adds --browser (target-specific, inherited by
# its prerequisites).
SETUP_FLAGS ?=

PKG := www/pkg/flexlab.js www/pkg/flexlab_bg.wasm
CRATE_SOURCES := Cargo.toml Cargo.lock $(wildcard build.rs) $(shell find src -type f 2>/dev/null)
NODE_TESTS := $(wildcard tests/node/*.test.mjs)

T0 := $(shell date +%s)
# $(call header,title)
header = @printf '\n==> %s   [t+%ss]\n' '$(1)' "$$(( $$(date +%s) - $(T0) ))"

.PHONY: help setup build serve test lint test-native test-wasm test-node test-browser bench fuzz clean package embed-dist test-docs checks

help:
	@sed -n '1,13p' Makefile | sed 's/^# \{0,1\}//'

setup:
	$(call header,setup (installs only what is missing))
	@bash scripts/setup.sh $(SETUP_FLAGS)

build: setup
	$(call header,build www/pkg (wasm-pack --target web))
	@bash scripts/build.sh

# `make serve` builds only when www/pkg is missing or older than the crate sources.
$(PKG) &: $(CRATE_SOURCES)
	@$(MAKE) build
	@touch $(PKG)

serve: $(PKG)
	$(call header,serve www/)
	@exec python3 scripts/serve.py

test: SETUP_FLAGS += --browser
test: setup lint test-native test-wasm build test-ts test-node test-browser test-docs

lint:
	$(call header,cargo fmt --check)
	cargo fmt --check
	$(call header,cargo clippy --all-targets -- -D warnings)
	cargo clippy --all-targets -- -D warnings
	$(call header,cargo clippy --features ts --lib --test ts_types -- -D warnings)
	cargo clippy --features ts --lib --test ts_types -- -D warnings
	$(call header,cargo doc --no-deps (rustdoc warnings are errors))
	RUSTDOCFLAGS='-D warnings' cargo doc --no-deps

test-native:
	$(call header,native tests (cargo test: unit, tests/, doctests))
	cargo test
	$(call header,TypeScript declarations up to date (cargo test --features ts --test ts_types))
	cargo test --features ts --test ts_types

# The npm package from www/pkg (tests/node/examples.test.mjs also rebuilds it).
package: $(PKG)
	$(call header,npm package (scripts/package.sh))
	@bash scripts/package.sh

test-wasm:
	$(call header,wasm32 tests under Node (wasm-bindgen-test-runner))
	@bash scripts/test-wasm.sh

# The page modules' JSDoc types (checkJs) against the generated declarations in www/pkg.
test-ts: setup
	$(call header,type check of www/ (tsc --noEmit -p www/tsconfig.json and www/tsconfig.worker.json))
	@test -f www/pkg/flexlab.d.ts || { echo "www/pkg not built: run make build" >&2; exit 1; }
	tests/browser/node_modules/.bin/tsc --noEmit -p www/tsconfig.json
	tests/browser/node_modules/.bin/tsc --noEmit -p www/tsconfig.worker.json

test-node:
	$(call header,Node smoke test of www/pkg (node --test tests/node))
	@test -f www/pkg/flexlab.js || { echo "www/pkg not built: run make build" >&2; exit 1; }
	node --test $(NODE_TESTS)

test-browser:
	$(call header,browser tests (npm test --prefix tests/browser))
	@test -f tests/browser/package.json || { echo "tests/browser/package.json missing: the browser tests cannot run" >&2; exit 1; }
	npm test --prefix tests/browser

# The README's Checks table: the tests that measure its figures write them to
# target/checks/<row>.json (tests/common/mod.rs); scripts/checks.mjs writes the table between
# the README's marker comments; tests/node/checks.test.mjs (make test-node) fails on a mismatch.
CHECK_TESTS := models_vs_known_solutions models chain analysis rig buckling
checks:
	$(call header,Checks table: cargo test $(CHECK_TESTS), then scripts/checks.mjs -> README.md)
	cargo test $(addprefix --test ,$(CHECK_TESTS))
	node scripts/checks.mjs

# The files a docs site needs for <flexlab-view> and embed-frame.html (README "Embedding").
EMBED_DIST ?= target/embed/flexlab
embed-dist: $(PKG)
	$(call header,embed-dist: the <flexlab-view> files for a docs site -> $(EMBED_DIST))
	@node scripts/embed-dist.mjs $(EMBED_DIST)

# The README's docs-generator recipes, with VitePress (npm) and MkDocs (PyPI) installed by
# tests/docs/setup.sh; also run by `make test` (≈ 25 s with the installs, 14 s without).
test-docs: SETUP_FLAGS += --browser
test-docs: setup $(PKG)
	$(call header,docs recipes: VitePress and MkDocs sites under /docs/ in chromium (tests/docs))
	@bash tests/docs/setup.sh
	cd tests/docs && node --test --test-concurrency=1 vitepress.test.mjs mkdocs.test.mjs

# Every part fails soft (its table row then says why); the table is target/bench/table.md, the
# work-precision figure target/bench/work-precision.svg; each part's duration goes to
# target/bench/durations.tsv (the table prints them). BENCH_HOSTILE_CALLS: the hostile Node run.
BENCH_PARTS := native.json bvp.json scaling.json scipy.json node.json hostile.json browser.json wasm-size.json work-precision.svg durations.tsv
BENCH_HOSTILE_CALLS ?= 2000
# (stopped after this many seconds: then its row says not available)
BENCH_HOSTILE_SECONDS ?= 300
# $(call bench_part,name,command): run it, record its seconds, say FAILED (and go on) on failure
bench_part = t0=$$(date +%s); echo '--- $(1)'; { $(2); } || echo '--- $(1) FAILED (its rows say not available)'; \
  printf '%s\t%s\n' '$(1)' "$$(( $$(date +%s) - t0 ))" >> target/bench/durations.tsv; echo "--- $(1): $$(( $$(date +%s) - t0 )) s"
bench: SETUP_FLAGS += --browser
bench: build
	$(call header,benchmarks: native + SciPy + Node wasm + headless Chromium -> table with the targets)
	@mkdir -p target/bench && cd target/bench && rm -f $(BENCH_PARTS) table.md
	@$(call bench_part,compile the benches (cargo bench --no-run),cargo bench --no-run --bench solve --bench bvp --bench scaling)
	@$(call bench_part,native (cargo bench --bench solve),BENCH_JSON=target/bench/native.json cargo bench --bench solve)
	@$(call bench_part,bvp: collocation vs shooting + work-precision (cargo bench --bench bvp),BENCH_JSON=target/bench/bvp.json cargo bench --bench bvp)
	@$(call bench_part,scaling: chain length / modes / elements (cargo bench --bench scaling),BENCH_JSON=target/bench/scaling.json cargo bench --bench scaling)
	@$(call bench_part,SciPy solve_bvp (tools/bench-js-scipy/scipy.sh; venv in target/bench/venv),bash tools/bench-js-scipy/scipy.sh target/bench/scipy.json)
	@$(call bench_part,Node wasm (tools/bench-js-scipy/node-bench.mjs),node tools/bench-js-scipy/node-bench.mjs --json target/bench/node.json)
	@$(call bench_part,Node hostile calls: the slowest (tests/node/hostile.test.mjs x $(BENCH_HOSTILE_CALLS)),FLEXLAB_FUZZ_CALLS=$(BENCH_HOSTILE_CALLS) FLEXLAB_HOSTILE_JSON=target/bench/hostile.json timeout $(BENCH_HOSTILE_SECONDS) node --test tests/node/hostile.test.mjs | grep -E '^# .*slowest|^# (pass|fail)')
	@$(call bench_part,headless Chromium (tools/bench-js-scipy/browser-bench.mjs),node tools/bench-js-scipy/browser-bench.mjs --json target/bench/browser.json)
	@$(call bench_part,wasm size by feature (tools/bench-js-scipy/wasm-size.mjs),if [ -f tools/bench-js-scipy/wasm-size.mjs ]; then node tools/bench-js-scipy/wasm-size.mjs target/bench/wasm-size.json; else echo 'no tools/bench-js-scipy/wasm-size.mjs: the table keeps its plain size row'; fi)
	@$(call bench_part,work-precision figure (tools/bench-js-scipy/work-precision.mjs),node tools/bench-js-scipy/work-precision.mjs target/bench)
	@echo '--- node tools/bench-js-scipy/table.mjs'; node tools/bench-js-scipy/table.mjs target/bench

# The long (nightly-style) form of the hostile-input tests that `make test` runs short:
# native proptest × FUZZ_SCALE cases, then FUZZ_CALLS hostile calls through the wasm in Node.
FUZZ_SCALE ?= 100
FUZZ_CALLS ?= 200000
fuzz: build
	$(call header,fuzz: native proptest x$(FUZZ_SCALE), Node $(FUZZ_CALLS) hostile calls)
	FLEXLAB_FUZZ_SCALE=$(FUZZ_SCALE) cargo test --release --test hostile
	FLEXLAB_DIFF_SCALE=10 cargo test --release --test differential -- --nocapture
	FLEXLAB_FUZZ_CALLS=$(FUZZ_CALLS) node --test tests/node/hostile.test.mjs

clean:
	cargo clean
	rm -rf www/pkg
