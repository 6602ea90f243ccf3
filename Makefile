# The two commands a newcomer needs:
#   make serve   build the wasm module and serve the playground at http://localhost:8080/
#   make test    run every test: fmt, clippy (native + wasm), cargo test, wasm-pack test --node,
#                the Node example, the headless-Chromium page suite and the npm package
# Each installs what it needs when missing (scripts/ensure-tools.sh).

SHELL := /bin/bash
export PATH := $(CURDIR)/node_modules/.bin:$(HOME)/.cargo/bin:$(PATH)
PORT ?= 8080

.PHONY: help serve build wasm-web wasm-node stage tools tools-browser test lint test-native \
        test-wasm test-node test-browser test-package package sizes golden bench bench-wasm bench-faithful bench-frames bench-yardstick results scaling fuzz clean

# List the targets with the line of comment above each.
help:
	@awk '/^# / { if (!incomment) doc = substr($$0, 3); incomment = 1; next } { incomment = 0 } /^[a-z][a-z-]*:/ { sub(/:.*/, "", $$1); if (doc != "") printf "  make %-16s %s\n", $$1, doc; doc = "" } /^$$/ { doc = "" }' $(MAKEFILE_LIST)

# Install what the build needs when missing (Rust wasm target, wasm-pack, npm packages).
tools:
	@scripts/ensure-tools.sh build

# Install the browser the page tests drive (Debian's chromium) when missing.
tools-browser:
	@scripts/ensure-tools.sh browser

## Build -------------------------------------------------------------------------------------

# The wasm module for the page (ES module in www/pkg/).
wasm-web: tools
	wasm-pack build --release --target web --out-dir www/pkg --out-name apf

# The wasm module for Node (CommonJS in pkg-node/).
wasm-node: tools
	wasm-pack build --release --target nodejs --out-dir pkg-node --out-name apf

# Public benchmark data (BARN, Moving AI, ...) lives outside the project; point BENCHMARKS at it.
BENCHMARKS ?= $(if $(APF_BENCHMARKS),$(APF_BENCHMARKS),../shared/benchmarks)
BARN ?= $(BENCHMARKS)/barn/scenarios

# Copy the scenario files next to the page, with an index the page reads (and the BARN worlds
# when they are here).
stage:
	@mkdir -p www/scenarios
	@rm -f www/scenarios/*.json
	@cp scenarios/*.json www/scenarios/
	@rm -rf www/scenarios/worlds && mkdir -p www/scenarios/worlds && cp scenarios/worlds/*.json www/scenarios/worlds/
	@cd scenarios && { printf '%s\n' *.json; printf 'worlds/%s\n' $$(cd worlds && ls *.json); } | sed 's/.*/"&"/' | paste -sd, | sed 's/^/[/; s/$$/]/' > ../www/scenarios/index.json
	@rm -rf www/scenarios/barn
	@if [ -f "$(BARN)/index.json" ]; then mkdir -p www/scenarios/barn && cp "$(BARN)"/*.json www/scenarios/barn/; \
	else echo "note: no BARN worlds at $(BARN) (set BARN=DIR or BENCHMARKS=DIR): the page's BARN world box says how to get them"; fi
	@scripts/precache.sh

# Build the page: the wasm module, the scenarios and the offline file list.
build: wasm-web stage

# Build and serve the playground at http://localhost:$(PORT)/.
serve: build
	@echo "Playground: http://localhost:$(PORT)/   (Ctrl-C to stop)"
	http-server www -p $(PORT) -c-1 -a 127.0.0.1 --silent

## Tests -------------------------------------------------------------------------------------

# fmt, clippy on both targets, rustdoc, the JavaScript parses and type-checks, the package's types check.
lint: tools wasm-web
	cargo fmt --all -- --check
	cargo clippy --all-targets -- -D warnings
	cargo clippy --all-targets --target wasm32-unknown-unknown -- -D warnings
	RUSTDOCFLAGS="-D warnings" cargo doc --no-deps --quiet
	@# The page's JavaScript and the scripts parse (ES modules), and the package's types check.
	@for f in $$(find www/js -name '*.js') www/embed.js www/sw.js scripts/*.mjs tests/node/*.mjs tests/browser/*.mjs tests/package/*.mjs; do node --check "$$f" || exit 1; done
	tsc --noEmit --strict --skipLibCheck false npm/types/api.d.ts
	@# The page's modules against their JSDoc types and the DOM's (jsconfig.json; the wasm
	@# module's declarations come from the build in www/pkg/).
	tsc -p jsconfig.json
	tsc -p jsconfig.sw.json

# Every Rust suite natively, optimised (the `suite` profile of Cargo.toml: release without
# LTO, so ~35 test binaries link in minutes, not in seven).
test-native:
	cargo test --profile suite

# wasm-pack test --node (the same test bodies on wasm).
test-wasm: tools
	scripts/wasm-test.sh

# The Node example and the page's pure helpers and lesson files.
test-node: wasm-node
	node --test tests/node/

# The page in headless Chromium.
test-browser: tools-browser build
	node --test --test-concurrency=1 tests/browser/

# Assemble the npm package apf-playground in target/npm/apf-playground (ours).
package: wasm-node wasm-web
	node scripts/npm-package.mjs

# The npm package packed, installed into an empty folder, used from Node, TypeScript and a page.
test-package: tools-browser package
	node --test tests/package/

# Run every test (the README's second command).
test: lint test-native test-wasm test-node test-browser test-package
	@echo "all suites passed"

## Tools for maintainers -----------------------------------------------------------------------

# The longest files and functions of src/ and www/ (the house's limits: about 600 and 80 lines).
sizes: tools
	node scripts/sizes.mjs --top 10

# Regenerate tests/golden/*.json from the native build (after an intended planner change).
golden:
	cargo run --release --example golden

# Criterion benchmarks (plan per scenario and planner, RRT, one force, 256x256 field).
bench:
	cargo bench --bench planner

# Plan time vs obstacle count, grid index vs linear scan; writes results/scaling.svg.
scaling:
	cargo run --release --example scaling

# Coverage-guided fuzzing of parse + validate + plan (not part of `make test`).
# cargo-fuzz needs nightly flags; RUSTC_BOOTSTRAP lets the stable toolchain accept them.
FUZZ_SECONDS ?= 300
fuzz:
	@command -v cargo-fuzz >/dev/null || cargo install --locked cargo-fuzz
	@mkdir -p fuzz/corpus/scenario && cp scenarios/*.json fuzz/corpus/scenario/
	RUSTC_BOOTSTRAP=1 cargo fuzz run scenario -- -max_total_time=$(FUZZ_SECONDS) -max_len=4096

# wasm (Node) vs native plan() time per scenario.
bench-wasm: wasm-node
	cargo run --release --example bench_native > target/bench_native.json
	node examples/node/bench.mjs target/bench_native.json

# The paper's planners against the version before the vehicle work (criterion baseline).
bench-faithful:
	scripts/bench-faithful.sh

# The page's frame budget: five runs of the browser benchmark, medians written to
# artifacts/browser/frame-budget.json (about 3 minutes; run on a quiet machine).
bench-frames: tools-browser build
	cargo run --release --example bench_native > target/bench_native.json
	APF_FRAME_RUNS=5 APF_NATIVE=target/bench_native.json node --test --test-concurrency=1 --test-name-pattern="frame budget" tests/browser/worker.test.mjs

# The exact shortest path (lazy A*) in wasm under Node against native, 100-1000 discs.
bench-yardstick: wasm-node
	cargo run --release --example yardstick_scenes > target/yardstick-native.json
	node examples/node/yardstick.mjs target/yardstick-native.json

# Remove every build product and the npm packages.
clean:
	cargo clean
	rm -rf www/pkg pkg-node www/scenarios node_modules artifacts

# Rerun every experiment of the paper and refresh RESULTS.md and results/.
results:
	cargo run --release -- report
