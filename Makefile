# The README's two first commands: `make demo` and `make test`.
BUILD ?= build
JOBS ?= 2
CMAKE_FLAGS ?=
ifeq ($(CI),true)
  CMAKE_FLAGS += -DOCCUSIM_WERROR=ON
endif

.PHONY: setup build test test-sanitize fuzz demo examples sensitivity bench clean

setup:
	@bash scripts/setup.sh

build: setup
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release $(CMAKE_FLAGS)
	cmake --build $(BUILD) -j$(JOBS)

test: build
	cd $(BUILD) && ctest --output-on-failure -j$(JOBS) --timeout 600

# Every test under AddressSanitizer + UndefinedBehaviorSanitizer (CMakePresets.json `asan-ubsan`,
# build dir build-asan; builds only occusim and occusim_tests). docs/reliability.md.
test-sanitize: setup
	cmake --preset asan-ubsan
	cmake --build --preset asan-ubsan -j$(JOBS)
	ctest --preset asan-ubsan

# libFuzzer for FUZZ_SECONDS per target (clang; build dir build-fuzz): the scenario loader and the
# in-memory run of what loads (seeds: the shipped scenarios and tests/data), then what `occusim
# plot`/`report` read back (plots.json NUL summary.json; seeds: fuzz/seeds/run_files). New inputs go to build-fuzz/corpus*, crashes to build-fuzz/crashes.
FUZZ_SECONDS ?= 60
fuzz:
	@bash scripts/setup.sh fuzz
	cmake --preset fuzz
	cmake --build --preset fuzz -j$(JOBS)
	mkdir -p build-fuzz/corpus build-fuzz/corpus-run build-fuzz/corpus-run-files build-fuzz/crashes build-fuzz/seeds
	cp scenarios/*.yaml build-fuzz/seeds/ 2>/dev/null || true
	for f in $$(find tests/data -name '*.yaml'); do cp $$f build-fuzz/seeds/$$(echo $$f | tr / _); done
	build-fuzz/occusim_fuzz_scenario -max_total_time=$(FUZZ_SECONDS) -timeout=10 -rss_limit_mb=2048 \
	  -dict=fuzz/scenario.dict -artifact_prefix=build-fuzz/crashes/ -print_final_stats=1 \
	  build-fuzz/corpus build-fuzz/seeds
	build-fuzz/occusim_fuzz_run -max_total_time=$(FUZZ_SECONDS) -timeout=10 -rss_limit_mb=2048 \
	  -dict=fuzz/scenario.dict -artifact_prefix=build-fuzz/crashes/run- -print_final_stats=1 \
	  build-fuzz/corpus-run build-fuzz/seeds
	build-fuzz/occusim_fuzz_run_files -max_total_time=$(FUZZ_SECONDS) -timeout=10 -rss_limit_mb=2048 \
	  -artifact_prefix=build-fuzz/crashes/run-files- -print_final_stats=1 \
	  build-fuzz/corpus-run-files fuzz/seeds/run_files

# The seed's sled test (scenarios/sled-test.yaml, docs/examples.md): run, then draw its figures.
demo: build
	$(BUILD)/occusim run scenarios/sled-test.yaml -o results/sled-test
	$(BUILD)/occusim plot results/sled-test
	@echo "demo: the sled test's channels are in results/sled-test/channels.csv (summary.json, plots.json"
	@echo "      beside it), its figures in results/sled-test/*.svg,"
	@echo "      its report in results/sled-test/report.html; docs/examples.md says what they show"

# The seed's three examples (docs/examples.md): all five scenarios, each run's figures in its results
# directory, and the compared figures (lap against lap + shoulder belt) in docs/figures/; and the
# default scenario, whose figures the README quotes.
EXAMPLES = sled-test guardrail-lap guardrail-lap-shoulder frontal-lap frontal-lap-shoulder default
examples: build
	@for s in $(EXAMPLES); do \
	  $(BUILD)/occusim run -q scenarios/$$s.yaml -o results/$$s && $(BUILD)/occusim plot -q results/$$s || exit $$?; \
	done
	$(BUILD)/occusim plot results/sled-test -o docs/figures/sled-test
	$(BUILD)/occusim plot results/guardrail-lap results/guardrail-lap-shoulder -o docs/figures/guardrail
	$(BUILD)/occusim plot results/frontal-lap results/frontal-lap-shoulder -o docs/figures/frontal
	@echo "examples: runs in results/<scenario>/, figures in docs/figures/ (see docs/examples.md)"

# How much the examples depend on the estimated joint, belt and seat data (docs/sensitivity.md):
# about 3.5 minutes; prints markdown tables. Needs python3.
sensitivity: build
	python3 scripts/sensitivity.py $(BUILD)/occusim

# occusim_bench is not part of `build` (EXCLUDE_FROM_ALL: `make test` does not run it); built here.
bench: build
	cmake --build $(BUILD) -j$(JOBS) --target occusim_bench
	$(BUILD)/occusim_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true

clean:
	rm -rf $(BUILD) build-asan build-fuzz results
