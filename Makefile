# sinew: the two commands a fresh machine needs are `make demo` and `make test`.
# Both install missing Debian packages first (scripts/install-deps, as root).

BUILD ?= build
JOBS ?= $(shell nproc)
CMAKE_FLAGS ?= -DCMAKE_BUILD_TYPE=Release

.PHONY: all build deps test demo report bench goldens fixtures realdata check-sanitize check-viewer check-report fuzz format clean

all: build

deps:
	@sh scripts/install-deps

$(BUILD)/build.ninja:
	cmake -S . -B $(BUILD) -G Ninja $(CMAKE_FLAGS)

build: $(BUILD)/build.ninja
	cmake --build $(BUILD) -j $(JOBS)

test: deps
	@$(MAKE) --no-print-directory build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)

demo: deps
	@$(MAKE) --no-print-directory build
	@sh scripts/demo $(BUILD)/bin demo

# The demo's replays (network, taught network, tracker; a clip trained on and one not) as the
# batch report page demo/report/index.html (scripts/batch-report), to open from the file system.
report: build
	@sh scripts/demo-report $(BUILD)/bin demo

bench: deps
	@$(MAKE) --no-print-directory build
	@sh scripts/bench $(BUILD)/bin

# Regenerate the expected outputs of every golden-file test; review the diff like code.
# GOLDEN_ORDER=reverse or shuffle rewrites them in another order (each case stands alone).
GOLDEN_ORDER ?= sorted
goldens: build
	python3 tests/golden/run_golden.py --bin $(BUILD)/bin --root . --update --order $(GOLDEN_ORDER) tests/golden

# Remake the golden cases' shared inputs (tests/data/fixtures/) with the tools: on purpose
# only, then review `git diff tests/data/fixtures` and run `make goldens`.
fixtures: build
	sh tests/data/fixtures/make_fixtures.sh $(BUILD)/bin

# The real hand (MyoHand model, MyoDM clips) from PyPI into a cache outside the source tree
# ($SINEW_DATA, default ~/.cache/sinew/myosuite-2.12.2), once; the clips as .mot tables.
realdata: deps
	@python3 scripts/realdata

# The whole test suite (units, goldens, integration) on a build with AddressSanitizer and
# UndefinedBehaviorSanitizer (GCC's), in its own folder: any report fails the test it is in.
# The install tests are left out (their consumer builds without the sanitizers' runtime), and
# leaks inside assimp and Open MPI are suppressed (tests/sanitize/lsan.supp); the long tests'
# time limits are scaled by 6. About 36 minutes to build on two cores and 10 to test (616 s on
# 2026-12-21, the Slurm recipe's test 444 s of it, the MyoHand ones 2 minutes): not part of `make test`.
SANITIZE_BUILD ?= build-sanitize
SANITIZE_FLAGS := -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer
check-sanitize: deps
	cmake -S . -B $(SANITIZE_BUILD) -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
	  -DCMAKE_CXX_FLAGS="$(SANITIZE_FLAGS)" -DCMAKE_EXE_LINKER_FLAGS="$(SANITIZE_FLAGS)" \
	  -DSINEW_TEST_TIME_SCALE=6
	cmake --build $(SANITIZE_BUILD) -j $(JOBS)
	cd $(SANITIZE_BUILD) && ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 \
	  LSAN_OPTIONS=suppressions=$(CURDIR)/tests/sanitize/lsan.supp:print_suppressions=0 \
	  UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 ctest --output-on-failure -j $(JOBS) -E '^install/'

# libFuzzer over every reader (fuzz/README.md): a clang build with ASan and UBSan of the fuzz
# targets only (build-fuzz/), then each target for FUZZ_SECONDS, one after another, over its
# corpus in build-fuzz/corpus/<target>/ (started from fuzz/seeds.txt's seeds and the regressions
# in tests/fuzz/regressions/). FUZZ_TARGETS="bvh vec" picks some. Prints per target the inputs
# run and the coverage; fails on any finding, printing the path of its input
# (build-fuzz/findings/<target>/). `make test` replays the seeds and regressions (ctest fuzz/*).
FUZZ_BUILD ?= build-fuzz
FUZZ_SECONDS ?= 60
FUZZ_TARGETS ?=
fuzz: deps
	cmake -S . -B $(FUZZ_BUILD) -G Ninja -DCMAKE_CXX_COMPILER=clang++-14 -DSINEW_FUZZ=ON
	cmake --build $(FUZZ_BUILD) -j $(JOBS) --target fuzzers
	python3 scripts/fuzz $(FUZZ_BUILD) $(FUZZ_SECONDS) $(FUZZ_TARGETS)

# The replay GLB in a browser: three replays loaded by three.js in headless Chromium (installed
# here from Debian, three.js pinned from the npm registry), checked against simulate's own
# outputs; screenshots in $(BUILD)/check-viewer/. About 20 seconds: not part of `make test`.
check-viewer: deps
	@sh scripts/install-deps scripts/viewer-packages.txt
	@$(MAKE) --no-print-directory build
	@sh scripts/check-viewer $(BUILD)/bin $(BUILD)/check-viewer

# The batch report page (scripts/batch-report) in a browser: a small batch of the sample
# forefinger, its page opened from file:// in headless Chromium (installed as for check-viewer)
# and checked against the batch's reports, plots and GLBs; the viewer plays a replay (screenshot
# in $(BUILD)/check-report/report.png). About 15 seconds: not part of `make test`, which checks
# the page without a browser (ctest's report/page).
check-report: deps
	@sh scripts/install-deps scripts/viewer-packages.txt
	@$(MAKE) --no-print-directory build
	@sh scripts/check-report $(BUILD)/bin $(BUILD)/check-report

# Every C++ file in the repository's style (.clang-format); ctest's format-check fails otherwise.
format:
	git ls-files '*.cpp' '*.h' | grep -v '^tests/data/' | xargs clang-format -i

clean:
	rm -rf $(BUILD) $(SANITIZE_BUILD) $(FUZZ_BUILD) demo
