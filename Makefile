# A thin layer over CMake: the README's two commands.
#   make run   install missing Debian packages, build (Release), run the default scene (the dry
#              collapse D1 at d_p = 1.5 d_g) and write its validation report
#   make test  install missing Debian packages, build (Release), run the whole test suite
BUILD ?= build
JOBS ?= $(shell nproc)
SCENE ?= configs/dry_collapse_d1.json
SCENE_ARGS ?= --set particle_spacing=0.001725
OUT ?= runs/default

.PHONY: deps configure build run test clean
deps:
	@bash scripts/install_deps.sh
configure: deps
	@cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release > /dev/null
build: configure
	@cmake --build $(BUILD) -j $(JOBS)
run: build
	$(BUILD)/bin/wcmps run $(SCENE) -o $(OUT) --overwrite $(SCENE_ARGS)
	@if [ -f $(OUT)/front.csv ]; then /usr/bin/python3 scripts/report.py $(OUT); fi
test: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)
clean:
	rm -rf $(BUILD)
