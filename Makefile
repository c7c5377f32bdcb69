# activemap — the two commands a newcomer types: `make demo` and `make test`.
BUILD      ?= build
BUILD_ASAN ?= build-asan
BUILD_FUZZ ?= build-fuzz
FUZZ_SECONDS ?= 60
FUZZ_TARGETS ?= map_json scene_yaml detections tum_lists image pcd gltf urdf shape_table bag
JOBS       ?= $(shell nproc)
CMAKE_ARGS ?=
DEMO_OUT   ?= runs/demo
SCENE      ?= assets/scenes/default.yaml

.PHONY: all deps configure build demo ar-demo test bench test-asan fuzz format clean

all: build

deps:
	@./scripts/install-deps.sh

configure: deps
	@cmake -S . -B $(BUILD) -G Ninja -DCMAKE_BUILD_TYPE=Release $(CMAKE_ARGS) > /dev/null

build: configure
	@cmake --build $(BUILD) -j $(JOBS)

demo: build
	@./scripts/demo.sh $(BUILD) $(SCENE) $(DEMO_OUT)

ar-demo: build
	@./scripts/ar-demo.sh $(BUILD) runs/ar-demo

test: build
	@cd $(BUILD) && ctest --output-on-failure -j $(JOBS) --timeout 600

bench: build
	@./scripts/bench.sh $(BUILD)

test-asan: deps
	@cmake -S . -B $(BUILD_ASAN) -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DACTIVEMAP_SANITIZE=ON $(CMAKE_ARGS) > /dev/null
	@cmake --build $(BUILD_ASAN) -j $(JOBS)
	@cd $(BUILD_ASAN) && ASAN_OPTIONS=detect_leaks=0:abort_on_error=1 UBSAN_OPTIONS=halt_on_error=1:print_stacktrace=1 \
		ctest --output-on-failure -j $(JOBS) --timeout 1800

# libFuzzer on every parser of user files (docs/reliability.md): clang-14, ASan + UBSan, in
# $(BUILD_FUZZ); each target runs FUZZ_SECONDS (new inputs go to $(BUILD_FUZZ)/corpus/<target>,
# crashes, leaks and timeouts to $(BUILD_FUZZ)/findings/<target>/).
fuzz: deps
	@CC=clang-14 CXX=clang++-14 cmake -S . -B $(BUILD_FUZZ) -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DACTIVEMAP_FUZZ=ON $(CMAKE_ARGS) > /dev/null
	@cmake --build $(BUILD_FUZZ) -j $(JOBS) --target fuzz_all
	@./scripts/fuzz.sh $(BUILD_FUZZ) $(FUZZ_SECONDS) $(FUZZ_TARGETS)

format:
	@git ls-files '*.cpp' '*.hpp' | xargs clang-format -i

clean:
	@rm -rf $(BUILD) $(BUILD_ASAN) $(BUILD_FUZZ)
