# deltaplc — top-level entry points. `make` builds everything; `make test` runs the whole test suite
# (normal build, then ASan+UBSan build, then a bounded fuzz run); `make run` runs the demo;
# `make bench` runs every benchmark into build/bench/results.json (exit 1 when a goal is missed).
# Each installs what it needs first.
BUILD      ?= build
BUILD_SAN  ?= build-asan
BUILD_FUZZ ?= build-fuzz
JOBS       ?= $(shell nproc)
FUZZ_SECONDS ?= 60
CMAKE_FLAGS ?=

.PHONY: all deps configure build test test-fast test-asan test-asan-all asan-pass fuzz run bench clean experiments

all: build

deps:
	@scripts/install-deps.sh
	@scripts/python-env.sh $(BUILD)/venv

$(BUILD)/build.ninja: | deps
	@cmake -S . -B $(BUILD) -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo $(CMAKE_FLAGS) >/dev/null

configure: $(BUILD)/build.ninja

build: deps configure
	@cmake --build $(BUILD) -j $(JOBS)

test-fast: build
	@ctest --test-dir $(BUILD) -j $(JOBS) --output-on-failure

# The sanitizer pass covers the compiler and every ST suite (the generated code runs sanitized too);
# `make test-asan-all` sanitizes the whole tree (slower: the AD reference model at -O2 under ASan).
test-asan: deps
	@$(MAKE) --no-print-directory asan-pass ASAN_SCOPE=-DDELTAPLC_COMPILER_ONLY=ON

test-asan-all: deps
	@$(MAKE) --no-print-directory asan-pass ASAN_SCOPE=-DDELTAPLC_COMPILER_ONLY=OFF BUILD_SAN=$(BUILD_SAN)-all

asan-pass:
	@CXX=clang++ cmake -S . -B $(BUILD_SAN) -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DDELTAPLC_SANITIZE=ON \
	    -DDELTAPLC_BENCH=OFF $(ASAN_SCOPE) >/dev/null
	@cmake --build $(BUILD_SAN) -j $(JOBS)
	@ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
	    STC_TEST_CXXFLAGS="-fsanitize=address,undefined -fno-sanitize-recover=undefined" CXX=clang++ \
	    ctest --test-dir $(BUILD_SAN) -j $(JOBS) --output-on-failure

fuzz: deps
	@scripts/fuzz.sh $(FUZZ_SECONDS)

test: test-fast test-asan fuzz

# Builds only what it runs: the runtime and its dependencies (not the tests and benchmarks).
run: deps configure
	@cmake --build $(BUILD) -j $(JOBS) --target deltaplc-runtime
	@scripts/demo.sh $(BUILD)

bench: deps
	@cmake -S . -B $(BUILD) -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DDELTAPLC_BENCH=ON $(CMAKE_FLAGS) >/dev/null
	@cmake --build $(BUILD) -j $(JOBS)
	@python3 bench/run_all.py $(BUILD)

# The reliability campaign (issue 14, tests/reliability): PLCopen property test, 1 h simulated soak and a
# 1 h fault campaign; prints the table of scenarios × outcomes, writes $(BUILD)/reliability/.
.PHONY: reliability
reliability: deps configure
	@cmake --build $(BUILD) --target deltaplc-reliability -j $(JOBS)
	@$(BUILD)/tests/reliability/deltaplc-reliability --soak 3600s --faults 3600s --out $(BUILD)/reliability

# The chapter-5 experiments in simulation (experiments/README.md): report.md + figures.
experiments: build
	@$(BUILD)/experiments/deltaplc-experiments --out $(BUILD)/experiments

clean:
	rm -rf $(BUILD) $(BUILD_SAN) $(BUILD_FUZZ)
