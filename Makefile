# The two commands: `make demo` and `make test`. Both install what is
# missing (scripts/install-deps.sh), then build with CMake.
JOBS ?= $(shell nproc)
RELEASE := build/release
SANITIZE := build/sanitize
CMAKE_FLAGS := -DSKINFORGE_WERROR=ON
SKINFORGE := $(RELEASE)/skinforge
HEAD := ../shared/assets/head/LeePerrySmith.glb
HEAD_UNIT := --unit-mm 50

.PHONY: all deps build build-sanitize build-fuzz demo test fuzz soak clean preset-images \
	fidelity fidelity-deps bench-eevee blender-check

all: build

deps:
	@scripts/install-deps.sh

build: deps
	cmake -S . -B $(RELEASE) -DCMAKE_BUILD_TYPE=Release $(CMAKE_FLAGS) >/dev/null
	cmake --build $(RELEASE) -j $(JOBS)

build-sanitize: deps
	cmake -S . -B $(SANITIZE) -DCMAKE_BUILD_TYPE=Sanitize $(CMAKE_FLAGS) >/dev/null
	cmake --build $(SANITIZE) -j $(JOBS)

# The libFuzzer targets (tests/fuzz/), built by clang in a folder of their own.
FUZZ := build/fuzz
build-fuzz: deps
	CC=clang CXX=clang++ cmake -S . -B $(FUZZ) -DCMAKE_BUILD_TYPE=Release -DSKINFORGE_FUZZ=ON \
	  $(CMAKE_FLAGS) >/dev/null
	cmake --build $(FUZZ) -j $(JOBS)

# The main job on the embedded defaults: the creature bust in the studio
# with the default skin in skin mode, the thesis pipeline beside it, the
# intermediate buffers, every preset, an export for five engines (glTF with
# its viewer page, Unreal, Unity HDRP, Godot, Blender), the preview
# offscreen, and the
# thesis's comparison figures; the shared head scan too where it is present
# (its file unit is about 50 mm: HEAD_UNIT).
VIEWS := lightmap lightmap-blurred texture-normal normal ssao sss specular reflection
PRESETS := human reptile octopus alien undead dragon blended
comma := ,
PRESET_LIST := $(subst $(eval) ,$(comma),$(foreach p,$(PRESETS),presets/$(p).json))
demo: build
	$(SKINFORGE) info
	$(SKINFORGE) render --out out/creature.png
	$(SKINFORGE) render --shading thesis --out out/creature-thesis.png
	$(SKINFORGE) render --out out/creature.exr
	$(SKINFORGE) render --display-view "ACES 1.0 - SDR Video" --out out/creature-aces.png
	for view in $(VIEWS); do \
	  $(SKINFORGE) render --view $$view --size 640x360 --out out/views/creature-$$view.png || exit 1; \
	done
	for preset in $(PRESETS); do \
	  $(SKINFORGE) generate presets/$$preset.json --size 1024 --out out/presets/$$preset && \
	  $(SKINFORGE) render --preset presets/$$preset.json --texture-size 1024 \
	    --out out/presets/$$preset.png || exit 1; \
	done
	$(SKINFORGE) export presets/octopus.json --target gltf --target unreal --target unity-hdrp \
	  --target godot --target blender --size 1024 --out out/export
	$(SKINFORGE) preview presets/human.json --gl egl,osmesa --size 640x360 --texture-size 1024 \
	  --script scripts/preview-demo.json
	$(SKINFORGE) figures --out out/figures --preset presets/octopus.json
	$(SKINFORGE) figures --out out/figures --texture-size 1024 --presets $(PRESET_LIST)
	@if [ -f $(HEAD) ]; then \
	  $(SKINFORGE) render --model $(HEAD) $(HEAD_UNIT) --out out/head.png && \
	  $(SKINFORGE) figures --model $(HEAD) $(HEAD_UNIT) --preset presets/human.json --out out/figures; \
	else echo "SKIP: $(HEAD) absent, no head renders"; fi
	@echo "demo: images in out/"

# Every test in both builds (the Release one runs the 500-frame soak), then
# each fuzz target on a fixed set of inputs from its seeds (about 30 s;
# docs/reliability.md, "Fuzzing").
test: build build-sanitize build-fuzz
	ctest --test-dir $(RELEASE) --output-on-failure -j $(JOBS)
	ctest --test-dir $(SANITIZE) --output-on-failure -j $(JOBS)
	ctest --test-dir $(FUZZ) --output-on-failure -j $(JOBS)

# Each fuzz target for FUZZ_SECONDS (default 10 minutes) from a new random
# seed, from its seeds and what earlier runs found
# (build/fuzz/tests/fuzz/NAME/corpus); a finding
# stops with the input's path (docs/reliability.md, "Fuzzing").
FUZZ_SECONDS ?= 600
fuzz: build-fuzz
	FUZZ_SECONDS=$(FUZZ_SECONDS) ctest --test-dir $(FUZZ) --output-on-failure -j $(JOBS) \
	  --timeout $$(( $(FUZZ_SECONDS) + 300 ))

# 10,000 frames of the preview offscreen (scripts/soak.py): no GL error,
# resident memory flat after frame 1,000, no GL object made.
SOAK_FRAMES ?= 10000
soak: build
	python3 scripts/soak.py --skinforge $(SKINFORGE) --frames $(SOAK_FRAMES) --work build/soak

# The source images of presets/blended.json, made by skinforge itself.
preset-images: build
	$(SKINFORGE) generate presets/images/sources.json --out build/preset-images
	cp build/preset-images/albedo.png presets/images/scales.png
	cp build/preset-images/height.png presets/images/freckles.png

# The fidelity benchmark against Cycles (docs/renderer.md, "Fidelity against
# a path tracer"), not part of `make test`: Blender is installed only here.
# The Cycles reference (about 2 minutes on 2 cores) is rendered again only
# when the scene or its script changes. Debian's python3 has the numpy and
# OpenImageIO that scripts/install-deps.sh installs for it.
FIDELITY := build/fidelity
FIDELITY_SCENE := scripts/fidelity/scene.json
FIDELITY_PYTHON := /usr/bin/python3

fidelity-deps:
	@scripts/install-deps.sh blender python3-numpy python3-openimageio

$(FIDELITY)/cycles.exr $(FIDELITY)/sphere.glb &: $(FIDELITY_SCENE) scripts/fidelity/cycles_scene.py | fidelity-deps
	@mkdir -p $(FIDELITY)
	@echo "fidelity: rendering the Cycles reference (log: $(FIDELITY)/cycles.log)"
	@blender -b --factory-startup --python-exit-code 1 --python scripts/fidelity/cycles_scene.py -- \
	  $(FIDELITY_SCENE) $(FIDELITY) >$(FIDELITY)/cycles.log 2>&1 || { tail -n 20 $(FIDELITY)/cycles.log; exit 1; }
	@grep '^cycles_scene:' $(FIDELITY)/cycles.log

# The AO half: Cycles' AO pass of Blender's monkey on a floor (about 30 s),
# against skinforge's baked AO, GTAO and the thesis's SSAO (`--view ao`).
FIDELITY_AO_SCENE := scripts/fidelity/ao_scene.json
$(FIDELITY)/cycles-ao.exr $(FIDELITY)/monkey.glb &: $(FIDELITY_AO_SCENE) scripts/fidelity/cycles_ao.py | fidelity-deps
	@mkdir -p $(FIDELITY)
	@echo "fidelity: rendering Cycles' AO pass (log: $(FIDELITY)/cycles-ao.log)"
	@blender -b --factory-startup --python-exit-code 1 --python scripts/fidelity/cycles_ao.py -- \
	  $(FIDELITY_AO_SCENE) $(FIDELITY) >$(FIDELITY)/cycles-ao.log 2>&1 || { tail -n 20 $(FIDELITY)/cycles-ao.log; exit 1; }
	@grep '^cycles_ao:' $(FIDELITY)/cycles-ao.log

fidelity: build fidelity-deps $(FIDELITY)/cycles.exr $(FIDELITY)/sphere.glb \
          $(FIDELITY)/cycles-ao.exr $(FIDELITY)/monkey.glb
	$(FIDELITY_PYTHON) scripts/fidelity/fidelity.py --scene $(FIDELITY_SCENE) \
	  --skinforge $(SKINFORGE) --dir $(FIDELITY)
	$(FIDELITY_PYTHON) scripts/fidelity/fidelity_ao.py --scene $(FIDELITY_AO_SCENE) \
	  --skinforge $(SKINFORGE) --dir $(FIDELITY)

# skinforge against Blender's EEVEE on the same CPU (docs/performance.md):
# the fidelity scene at 512x512, one sample, SSS and AO on, both frame times
# and the ratio. Not part of `make test`: Blender is installed only here,
# and runs under Xvfb (EEVEE needs a display).
BENCH_EEVEE := build/bench-eevee
# Blender's glTF add-on imports numpy, which Debian's blender does not
# depend on: bench-eevee and blender-check install it beside it.
bench-eevee: build
	@scripts/install-deps.sh blender python3-numpy xvfb xauth
	/usr/bin/python3 scripts/fidelity/eevee_bench.py --scene $(FIDELITY_SCENE) \
	  --skinforge $(SKINFORGE) --dir $(BENCH_EEVEE)

# Every shipped preset's gltf and blender targets as Blender takes them
# (docs/export.md, "Checked in Blender"): its glTF importer on the .glb,
# build_material.py on the imported mesh, a Cycles render in the base
# colour's hue. Not part of `make test`: Blender is installed only here.
BLENDER_CHECK := build/blender-check
BLENDER_CHECK_SIZE := 512
blender-check: build
	@scripts/install-deps.sh blender python3-numpy
	@rm -rf $(BLENDER_CHECK)
	@for p in $(PRESETS); do \
	  $(SKINFORGE) export presets/$$p.json --target gltf --target blender \
	    --size $(BLENDER_CHECK_SIZE) --out $(BLENDER_CHECK)/$$p >/dev/null && \
	  blender -b --factory-startup --python-exit-code 1 --python scripts/export/blender_check.py \
	    -- $(BLENDER_CHECK)/$$p $(BLENDER_CHECK_SIZE) >$(BLENDER_CHECK)/$$p.log 2>&1 && \
	  echo "blender-check: $$p: $$(grep -c '^blender_check: ok' $(BLENDER_CHECK)/$$p.log) checks passed" || \
	  { grep '^blender_check\|Error' $(BLENDER_CHECK)/$$p.log | tail -n 5; exit 1; }; \
	done

clean:
	rm -rf build out
