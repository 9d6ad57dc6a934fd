# A thin layer over CMake: the README's two commands.
#   make run   install missing Debian packages, build (Release), run the default scene
#   make test  install missing Debian packages, build (Release), run the whole test suite
BUILD ?= build
JOBS ?= $(shell nproc)
SCENE ?= configs/dam_break.json
OUT ?= runs/default

.PHONY: deps configure build run test clean
deps:
	@bash scripts/install_deps.sh
configure: deps
	@cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release > /dev/null
build: configure
	@cmake --build $(BUILD) -j $(JOBS)
run: build
	$(BUILD)/bin/wcmps run $(SCENE) -o $(OUT) --overwrite
test: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)
clean:
	rm -rf $(BUILD)
