# The user's entry point. `make run`: install what is missing, build, run the main job.
# `make test`: the same set-up, a build with tests, then every test.
BUILD ?= build
JOBS ?= $(shell nproc 2>/dev/null || echo 2)
CMAKE_GEN := $(shell command -v ninja >/dev/null 2>&1 && echo "-G Ninja")

.PHONY: all deps build run test test-long test-quick test-sanitize fuzz bench clean

all: build

deps:
	@./scripts/install-deps.sh

$(BUILD)/CMakeCache.txt: | deps
	@cmake -S . -B $(BUILD) $(CMAKE_GEN) -DCMAKE_BUILD_TYPE=Release >/dev/null

build: deps $(BUILD)/CMakeCache.txt
	@cmake --build $(BUILD) -j $(JOBS)

run: build
	@./scripts/main-job.sh $(BUILD)/src/cli/robochart

test: build
	@cd $(BUILD) && ctest --output-on-failure -j $(JOBS) -LE long

test-long: build
	@cd $(BUILD) && ctest --output-on-failure -j $(JOBS) -L long

test-quick: build
	@cd $(BUILD) && ctest --output-on-failure -j $(JOBS) -L quick

test-sanitize: deps
	@cmake -S . -B build-sanitize $(CMAKE_GEN) -DCMAKE_BUILD_TYPE=Debug -DRC_SANITIZE=ON -DRC_BUILD_BENCH=OFF >/dev/null
	@cmake --build build-sanitize -j $(JOBS)
	@cd build-sanitize && ASAN_OPTIONS=detect_leaks=0 UBSAN_OPTIONS=print_stacktrace=1 ctest --output-on-failure -j $(JOBS) -LE long

fuzz: deps
	@./scripts/fuzz.sh

bench: build
	@./scripts/bench.sh $(BUILD)

clean:
	rm -rf $(BUILD) build-sanitize build-fuzz
