# The two set-up commands of the README: `make demo` and `make test`. Both install the
# missing Debian packages (deps/debian.txt), configure and build first.
PRESET ?= release
BUILD := build/$(PRESET)
JOBS ?= $(shell nproc)
WERROR ?= OFF
BENCH ?= ON
VISCOMP := $(BUILD)/tools/viscomp/viscomp

.PHONY: all deps configure build demo python test asan fuzz bench consumer clean format

all: build

deps:
	@scripts/install-deps.sh

configure: deps
	@cmake --preset $(PRESET) -DVC_WERROR=$(WERROR) -DVC_BUILD_BENCH=$(BENCH) > /dev/null

build: configure
	@cmake --build $(BUILD) -j $(JOBS)

# The Python package alone, importable from $(BUILD)/python (docs/python.md).
python: configure
	@cmake --build $(BUILD) -j $(JOBS) --target python

# The gallery needs only the library, the CLI and the examples: the tests and benchmarks are
# built by `make test` and `make bench`.
demo: configure
	@cmake --build $(BUILD) -j $(JOBS) --target viscomp examples
	@scripts/run-examples.sh $(BUILD) out/examples
	$(VISCOMP) demo --out out
	@echo "Gallery: out/index.html"

test: build
	@scripts/run-tests.sh $(BUILD)

# Mesa's one-off allocations are suppressed (tests/lsan.supp); UBSan stops at its first report.
asan:
	@LSAN_OPTIONS=suppressions=$(CURDIR)/tests/lsan.supp UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
	  $(MAKE) --no-print-directory test PRESET=asan BENCH=OFF

fuzz:
	@scripts/run-fuzzers.sh $(FUZZ_SECONDS)

bench:
	@$(MAKE) --no-print-directory build BENCH=ON
	@scripts/run-bench.sh $(BUILD)

consumer:
	@scripts/check-consumer.sh

format:
	@git ls-files '*.cpp' '*.hpp' | xargs clang-format -i

clean:
	rm -rf build out
