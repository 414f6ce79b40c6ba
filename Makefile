# Thin wrapper: `make run` and `make test` are the two commands the README promises.
BUILD ?= build
JOBS ?= $(shell nproc)

.PHONY: deps configure build run detect test headless headless-test fresh-check lint vm-test bench fuzz clean

deps:
	./scripts/install-deps.sh

configure: deps
	cmake -S . -B $(BUILD) -G Ninja -DCMAKE_BUILD_TYPE=Release

build: configure
	cmake --build $(BUILD) -j $(JOBS)

# The main job on the embedded default: the closed loop as on the chair, in real time, on
# the synthetic corridor (sim:corridor) with the simulated controller and glove on ptys:
# one line per announced doorway (checked against the ground truth) and a summary.
run: build
	mkdir -p $(BUILD)/run
	$(BUILD)/app/lintel --no-gui loop --log $(BUILD)/run/loop.jsonl \
	  --summary $(BUILD)/run/summary.json --record $(BUILD)/run/corridor.rec

# The candidate search alone on every frame of the corridor, scored against the truth.
detect: build
	mkdir -p $(BUILD)/run
	$(BUILD)/app/lintel --no-gui --out $(BUILD)/run/results.jsonl \
	  --truth $(BUILD)/run/truth.jsonl --save-every 10 --save-dir $(BUILD)/run/frames

test: build
	ctest --test-dir $(BUILD) --output-on-failure -j $(JOBS)

# The chair's build: every --no-gui command, no Qt (scripts/install-deps.sh --headless is
# enough for it), and its tests.
HEADLESS ?= build-headless
headless:
	./scripts/install-deps.sh --headless
	cmake -S . -B $(HEADLESS) -G Ninja -DCMAKE_BUILD_TYPE=Release -DLINTEL_BUILD_GUI=OFF \
	  -DLINTEL_BUILD_BENCHMARKS=OFF
	cmake --build $(HEADLESS) -j $(JOBS)

headless-test: headless
	ctest --test-dir $(HEADLESS) --output-on-failure -j $(JOBS)

# clang-format on every file, clang-tidy (.clang-tidy) on the Qt-free code.
lint: configure
	./scripts/lint.sh $(BUILD)

# The README on a machine with nothing installed (a debootstrapped Debian 12 root; root only).
fresh-check:
	./scripts/fresh-check.sh $(BUILD)/fresh

# The V4L2 camera against the kernel's vivid driver, in a QEMU VM (downloads Debian's
# kernel package once into $(BUILD)/vm).
vm-test: build
	./scripts/vivid-vm.sh $(BUILD)

bench: build
	$(BUILD)/tests/bench/lintel_bench --benchmark_min_time=0.2
	$(BUILD)/tests/bench/lintel_sim_bench --benchmark_min_time=0.2
	$(BUILD)/tests/bench/lintel_metrics_bench --benchmark_min_time=1
	$(BUILD)/tests/bench/lintel_speech_bench
	QT_QPA_PLATFORM=offscreen $(BUILD)/tests/bench/lintel_gui_bench

# The protocol parsers under libFuzzer with ASan and UBSan, for FUZZ_SECONDS each.
fuzz: deps
	./scripts/fuzz.sh

clean:
	rm -rf $(BUILD)
