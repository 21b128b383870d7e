# SPDX-License-Identifier: GPL-3.0-or-later
# The two commands of the README: `make demo` and `make test` (Debian 12, as root).
# Both install what is missing, build, and run.
SHELL := /bin/bash
JOBS ?= $(shell nproc)
BUILD ?= build
DEPS := cmake g++ make libcgal-dev libgmp-dev libmpfr-dev libboost-dev libcli11-dev \
        nlohmann-json3-dev libgtest-dev libgmock-dev libbenchmark-dev libtbb-dev \
        coinor-libcbc-dev libgdal-dev gdal-bin python3-gdal python3-numpy python3-dev pybind11-dev \
        python3-pytest python3-scipy python3-meshio python-matplotlib-data clang clang-format \
        libclang-rt-14-dev
# ccache, when present, only speeds up rebuilds (CI's fresh machine builds without it).
LAUNCHER := $(if $(shell command -v ccache),-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)

.PHONY: deps build release install demo test test-asan clang fuzz bench format format-check clean

deps:
	@missing=""; for p in $(DEPS); do dpkg -s $$p >/dev/null 2>&1 || missing="$$missing $$p"; done; \
	if [ -n "$$missing" ]; then \
	  echo "installing:$$missing"; \
	  if [ "$$(id -u)" != 0 ]; then echo "make deps: run as root to install:$$missing" >&2; exit 1; fi; \
	  apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends $$missing; \
	fi

build: deps
	cmake -S . -B $(BUILD) $(LAUNCHER) -DCMAKE_BUILD_TYPE=Release -DHODT_ASSERTS=ON >/dev/null
	cmake --build $(BUILD) -j $(JOBS)

# The product configuration: the library, `hodt` and the benchmarks without the test suite, so
# without the internal invariant checks (HODT_ASSERT) and the CLI's self-check of its results,
# which are on in every tree that builds the tests (`make build`). Benchmarks measure this.
release: deps
	cmake -S . -B $(BUILD)-release $(LAUNCHER) -DCMAKE_BUILD_TYPE=Release -DHODT_BUILD_TESTS=OFF -DHODT_BUILD_EXAMPLES=OFF -DHODT_ASSERTS=OFF >/dev/null
	cmake --build $(BUILD)-release -j $(JOBS)

# Installs the release build: bin/hodt, include/hodt, lib/libhodt.a and lib/cmake/hodt (for
# find_package(hodt) and the target hodt::hodt). PREFIX=/usr/local unless given.
PREFIX ?= /usr/local
install: release
	cmake --install $(BUILD)-release --prefix $(PREFIX)

demo: build
	bash examples/demo.sh $(BUILD)/hodt demo-out

test: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

test-asan: deps
	cmake -S . -B $(BUILD)-asan $(LAUNCHER) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DHODT_SANITIZE=ON -DHODT_ASSERTS=ON -DHODT_BUILD_BENCH=OFF >/dev/null
	cmake --build $(BUILD)-asan -j $(JOBS)
	cd $(BUILD)-asan && ASAN_OPTIONS=detect_leaks=1 UBSAN_OPTIONS=print_stacktrace=1 ctest --output-on-failure -j $(JOBS)

# The library, `hodt`, the benchmarks and the examples built by clang (Debian 12's clang 14), the
# project's own warnings as errors (CI builds with both compilers).
clang: deps
	cmake -S . -B $(BUILD)-clang $(LAUNCHER) -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=Release -DHODT_BUILD_TESTS=OFF -DHODT_WERROR=ON >/dev/null
	cmake --build $(BUILD)-clang -j $(JOBS)

# The libFuzzer harnesses of tests/fuzz (clang, ASan + UBSan; libclang-rt-14-dev has libFuzzer),
# one after the other, each for FUZZ_SECONDS seconds (default 60), or for FUZZ_RUNS executions
# (`ci`: the counts of tests/fuzz/harnesses, as in CI). FUZZ=NAME... runs only those. Their
# corpora grow in $(BUILD)-fuzz/fuzz/corpus; findings go to $(BUILD)-fuzz/fuzz/findings.
FUZZ_SECONDS ?= 60
FUZZ_LIMIT = $(if $(FUZZ_RUNS),--runs $(FUZZ_RUNS),--seconds $(FUZZ_SECONDS))
fuzz: deps
	cmake -S . -B $(BUILD)-fuzz $(LAUNCHER) -DCMAKE_CXX_COMPILER=clang++ -DHODT_FUZZ=ON -DHODT_WERROR=ON \
	  -DHODT_BUILD_TESTS=OFF -DHODT_BUILD_BENCH=OFF -DHODT_BUILD_EXAMPLES=OFF \
	  -DCMAKE_BUILD_TYPE=RelWithDebInfo "-DCMAKE_CXX_FLAGS_RELWITHDEBINFO=-O1 -gline-tables-only -DNDEBUG" >/dev/null
	cmake --build $(BUILD)-fuzz --target hodt_fuzzers -j $(JOBS)
	bash tests/fuzz/run.sh $(BUILD)-fuzz $(FUZZ_LIMIT) $(FUZZ)

bench: release
	bash bench/run.sh $(BUILD)-release
	bash bench/run_polygon.sh $(BUILD)-release
	bash bench/run_nd.sh $(BUILD)-release
	bash bench/run_points.sh $(BUILD)-release
	bash bench/run_triangulate.sh $(BUILD)-release
	bash bench/run_nd_points.sh $(BUILD)-release

# The C++ sources follow .clang-format (Debian 12's clang-format 14): `make format` applies it,
# `make format-check` (run by .ci/run) fails on any file it would change.
FORMAT_FILES = $(shell git ls-files '*.cpp' '*.hpp' '*.h')
format: deps
	clang-format -i $(FORMAT_FILES)
format-check: deps
	@clang-format --dry-run -Werror $(FORMAT_FILES) && echo "format-check: $(words $(FORMAT_FILES)) files follow .clang-format"

clean:
	rm -rf $(BUILD) $(BUILD)-asan $(BUILD)-release $(BUILD)-clang $(BUILD)-fuzz demo-out
