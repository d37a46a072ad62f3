# The two set-up commands of the README: `make demo` and `make test`. Both install the
# missing Debian packages (deps/debian.txt), configure and build first.
PRESET ?= release
BUILD := build/$(PRESET)
JOBS ?= $(shell nproc)
WERROR ?= OFF
VISCOMP := $(BUILD)/tools/viscomp/viscomp

.PHONY: all deps configure build demo test asan fuzz bench consumer clean format

all: build

deps:
	@scripts/install-deps.sh

configure: deps
	@cmake --preset $(PRESET) -DVC_WERROR=$(WERROR) > /dev/null

build: configure
	@cmake --build $(BUILD) -j $(JOBS)

demo: build
	$(VISCOMP) demo --out out
	@echo "Gallery: out/index.html"

test: build
	@scripts/run-tests.sh $(BUILD)

asan:
	@$(MAKE) --no-print-directory test PRESET=asan

fuzz:
	@scripts/run-fuzzers.sh $(FUZZ_SECONDS)

bench: build
	@scripts/run-bench.sh $(BUILD)

consumer:
	@scripts/check-consumer.sh

format:
	@git ls-files '*.cpp' '*.hpp' | xargs clang-format -i

clean:
	rm -rf build out
