# A thin layer over CMake: the README's two commands.
#   make run   install missing Debian packages, build (Release) the driver and the built-in
#              plugins only, run the default scene (the dry collapse D1 at d_p = 1.5 d_g) and
#              write its validation report
#   make test  install missing Debian packages, build (Release) everything, run the whole test
#              suite (labels unit, integration, validation; `make test LABEL=unit` runs one)
#   make sanitize  the same build with AddressSanitizer and UndefinedBehaviorSanitizer in
#              build-sanitize/, then the unit tests under them
#   make fuzz  the libFuzzer targets (clang++-14, libclang-rt-14-dev, libomp-14-dev) built in
#              build/build-fuzz/ and run FUZZ_SECONDS (30) each over their seeds; not part of `make test`
# CMAKE_ARGS passes options to CMake (.ci/run sets -DWCMPS_WERROR=ON).
BUILD ?= build
JOBS ?= $(shell nproc)
SCENE ?= configs/dry_collapse_d1.json
SCENE_ARGS ?= --set particle_spacing=0.001725
OUT ?= runs/default
CMAKE_ARGS ?=
LABEL ?=

.PHONY: deps configure build build-run run test sanitize fuzz clean
deps:
	@bash scripts/install_deps.sh
configure: deps
	@cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release $(CMAKE_ARGS) > /dev/null
build: configure
	@cmake --build $(BUILD) -j $(JOBS)
build-run: configure
	@cmake --build $(BUILD) -j $(JOBS) --target wcmps wcmps_plugins
run: build-run
	$(BUILD)/bin/wcmps run $(SCENE) -o $(OUT) --overwrite $(SCENE_ARGS)
	@if [ -f $(OUT)/front.csv ]; then /usr/bin/python3 scripts/report.py $(OUT); fi
test: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS) $(if $(LABEL),-L $(LABEL),)
sanitize: deps
	@cmake -S . -B build-sanitize -DCMAKE_BUILD_TYPE=RelWithDebInfo -DWCMPS_SANITIZE=ON $(CMAKE_ARGS) > /dev/null
	@cmake --build build-sanitize -j $(JOBS) --target wcmps_unit_tests
	cd build-sanitize && ctest --output-on-failure -j $(JOBS) -L unit
fuzz: build-run
	bash tests/scripts/test_fuzz.sh $(BUILD)
clean:
	rm -rf $(BUILD) build-sanitize
