# pipetool's verbs. `make help` lists them. Every target sets up .venv itself on a fresh machine.
PYTHON ?= python3.11
VENV   := .venv
PY     := $(VENV)/bin/python
PIPETOOL := $(VENV)/bin/pipetool
STAMP  := $(VENV)/.installed
# NO_SETUP=1 (with PIPETOOL=... PY=... of an installed pipetool) runs the reproduce chain without creating
# .venv or installing anything: the test suite's smoke test does this.
SETUP  := $(if $(NO_SETUP),,$(STAMP))
JOBS   ?= 2
# BACKEND=ray: `make ablations` and `make compare-training` train their models as parallel Ray tasks, on the
# cluster at ADDRESS (auto, or HOST:PORT of its head), or without ADDRESS on a Ray instance on this machine.
BACKEND ?= local
ADDRESS ?=
RAY_OPTS = --backend $(BACKEND) $(if $(ADDRESS),--address $(ADDRESS))
TEST_JOBS ?= 2
N      ?= 100
SEED   ?= 2024

# The paper's experiment: 100 rooms, both exact methods, the three constraint settings.
PRESETS := length length+elbow length+elbow+install
METHODS := dijkstra astar drl
RUNS := $(foreach m,$(METHODS),$(foreach w,$(PRESETS),$(m)__$(w)))
.SECONDEXPANSION:

.PHONY: help setup browser docs test bench bench-ray bench-view view-screenshot bench-drl bench-multi bench-networks demo-networks bench-ifc bench-keep bench-storey demo-ifc demo-keep demo-order compare-training reproduce clean train ablations

# $(call apt,PACKAGES): install Debian packages, with sudo when not root.
SUDO := $(shell [ "$$(id -u)" = 0 ] || echo sudo)
apt = { echo "installing $(1) with apt" >&2; $(SUDO) apt-get update -qq && $(SUDO) DEBIAN_FRONTEND=noninteractive apt-get install -y -qq $(1); }

help:  ## list the targets
	@grep -E '^[a-z][a-zA-Z_-]*:.*## ' $(MAKEFILE_LIST) | awk 'BEGIN {FS = ":.*## "}; {printf "  %-12s %s\n", $$1, $$2}'

$(STAMP): pyproject.toml
	@command -v $(PYTHON) >/dev/null || { echo "error: $(PYTHON) not found; install Python 3.11" >&2; exit 1; }
	@$(PYTHON) -c 'import ensurepip' 2>/dev/null || $(call apt,python3.11-venv)
	@ldconfig -p | grep -q libOSMesa || $(call apt,libosmesa6)
	$(PYTHON) -m venv $(VENV)
	$(VENV)/bin/pip install -q --upgrade pip
	$(VENV)/bin/pip install -q -e '.[rl,render,ifc,dev,ray]'
	@touch $@

setup: $(STAMP)  ## create .venv and install pipetool with its dependencies

# The Khronos glTF validator (npm), which the tests run on every GLB we write; skipped with a note without npm.
GLTF_VALIDATOR := build/node/node_modules/gltf-validator/package.json
$(GLTF_VALIDATOR):
	@command -v npm >/dev/null || { echo "note: npm not found; the glTF validator tests will be skipped" >&2; exit 0; }
	@mkdir -p build/node
	npm install --silent --no-audit --no-fund --prefix build/node gltf-validator@2.0.0-dev.3.10 || \
	  echo "note: could not install gltf-validator with npm; the glTF validator tests will be skipped" >&2

# web-ifc (npm), the IFC geometry engine of web viewers (That Open Engine / IFC.js): the tests check that it
# meshes every piece we export; skipped with a note without npm.
WEB_IFC := build/node/node_modules/web-ifc/package.json
$(WEB_IFC): $(GLTF_VALIDATOR)
	@command -v npm >/dev/null || { echo "note: npm not found; the web-ifc tests will be skipped" >&2; exit 0; }
	@mkdir -p build/node
	npm install --silent --no-audit --no-fund --prefix build/node web-ifc@0.0.66 || \
	  echo "note: could not install web-ifc with npm; the web-ifc tests will be skipped" >&2

# Chromium for the HTML view's browser tests: Debian's chromium package (playwright drives it and downloads no
# browser); where apt cannot install it, the browser tests are skipped with a note.
browser:
	@command -v chromium >/dev/null || \
	  { command -v apt-get >/dev/null && $(call apt,chromium); } || \
	  echo "note: could not install chromium with apt; the HTML view's browser tests will be skipped" >&2

test: $(STAMP) $(GLTF_VALIDATOR) $(WEB_IFC) browser  ## run the test suite
	$(PY) -m pytest -n $(TEST_JOBS) --dist loadgroup

bench: $(STAMP)  ## benchmarks: A*/Dijkstra on 100 rooms, a scipy baseline, scaling, start-up; the scale scenes; rendering
	$(PY) benchmarks/bench_core.py
	$(PY) benchmarks/bench_scale.py $(if $(BASELINE),--baseline $(BASELINE))
	$(PY) benchmarks/bench_render.py

bench-drl: $(STAMP)  ## the shipped models on the hold-out families (100 rooms each) and 10-pipe rooms, against A*; renders/drl-holdout.png
	$(PY) benchmarks/bench_drl.py

bench-multi: $(STAMP)  ## 10 mixed pipes in 100 rooms against sequential routing; 30 pipes on a 20 m floor
	$(PY) benchmarks/bench_multi.py

bench-networks: $(STAMP)  ## branched networks: exact against fast (2-4 terminals), 10 and 30 terminals, against separate pipes
	$(PY) benchmarks/bench_networks.py

bench-ifc: $(STAMP)  ## importing a storey of the shared office model: time and peak memory (fresh processes)
	$(PY) benchmarks/bench_ifc.py

bench-keep: $(STAMP)  ## add 3 pipes to the office storey's 10 with route --keep, against routing all 13 (fresh processes, median of 3)
	$(PY) benchmarks/bench_keep.py

bench-ray: $(STAMP)  ## Ray's overhead: 200 paper rooms with --backend ray against --jobs 2 and 1; PPO with 2 envs in Ray actors against local
	$(PY) benchmarks/bench_ray.py

# LAYOUT=FILE: a routed layout of bench-storey's 100-pipe storey, to skip routing it again (about 17 minutes).
bench-view: $(STAMP) browser  ## the HTML view: size, time to write and to open in Chromium; a paper room and a 100-pipe storey
	$(PY) benchmarks/bench_view.py $(if $(LAYOUT),--layout $(LAYOUT))

STOREY_PIPES ?= 10,100,300
bench-storey: $(STAMP)  ## 10, 100 and 300 pipes across Level 2 of the office model, and one 1 % drainage pipe (fresh processes)
	$(PY) benchmarks/bench_storey.py --pipes $(STOREY_PIPES)

# The demos write under DEMO; their pictures go to renders/ (the README's) only with the default DEMO, else
# beside the rest under DEMO, so that DEMO=elsewhere never replaces the committed pictures.
DEMO ?= demo
DEMO_RENDERS = $(if $(filter demo,$(DEMO)),renders,$(DEMO))

# `make demo-networks`: a generated room with a water, a sprinkler and a drainage network of 5 terminals each.
demo-networks: $(STAMP)  ## route three branched networks in a generated room, score, export IFC, render renders/networks.png
	@mkdir -p $(DEMO) $(DEMO_RENDERS)
	$(PIPETOOL) gen --n 1 --seed 14 --pipes 0 --networks 3 --terminals 5 --prefix networks --out $(DEMO)
	$(PIPETOOL) route $(DEMO)/networks_0000.yaml --out $(DEMO)/networks_0000.layout.yaml
	$(PIPETOOL) score $(DEMO)/networks_0000.layout.yaml
	$(PIPETOOL) export $(DEMO)/networks_0000.layout.yaml --ifc $(DEMO)/networks_0000.ifc
	$(PIPETOOL) render $(DEMO)/networks_0000.layout.yaml --out $(DEMO_RENDERS)/networks.png --labels --title "Three branched networks (make demo-networks)"

# `make demo-order`: from layout to order: a small room's pipes with their hangers, the picture and the BOM.
demo-order: $(STAMP)  ## route examples/hangers-room.yaml, render renders/hangers.png, write the bill of materials (DEMO/hangers-room.bom.csv)
	@mkdir -p $(DEMO) $(DEMO_RENDERS)
	$(PIPETOOL) route examples/hangers-room.yaml --out $(DEMO)/hangers-room.layout.yaml
	$(PIPETOOL) render $(DEMO)/hangers-room.layout.yaml --out $(DEMO_RENDERS)/hangers.png --size 1100x750 --title "Hangers: each pipe's clamps and rods (make demo-order)"
	$(PIPETOOL) bom $(DEMO)/hangers-room.layout.yaml
	$(PIPETOOL) bom $(DEMO)/hangers-room.layout.yaml --csv $(DEMO)/hangers-room.bom.csv

# `make demo-ifc`: a real building, in and out. Outputs under DEMO; the pictures to DEMO_RENDERS.
IFC_MODEL ?= ../shared/data/ifc/hhs-office-construction.ifc
demo-ifc: $(STAMP)  ## import Level 2 of the shared office model, route 10 pipes with astar, export them into a copy, render (PNG and HTML view)
	@test -f $(IFC_MODEL) || { echo "error: $(IFC_MODEL) not found (set IFC_MODEL=...)" >&2; exit 1; }
	@mkdir -p $(DEMO) $(DEMO_RENDERS)
	$(PIPETOOL) import $(IFC_MODEL) --storey "Level 2" --ports examples/hhs-office-level2-ports.yaml --out $(DEMO)/level2.yaml
	$(PIPETOOL) route $(DEMO)/level2.yaml --method astar --out $(DEMO)/level2.layout.yaml
	$(PIPETOOL) score $(DEMO)/level2.layout.yaml
	$(PIPETOOL) export $(DEMO)/level2.layout.yaml --ifc $(DEMO)/hhs-office-with-pipes.ifc --into $(IFC_MODEL)
	$(PIPETOOL) render $(DEMO)/level2.layout.yaml --out $(DEMO_RENDERS)/ifc-demo.png --view top --size 1400x1150 --labels --title "HHS office, Level 2: 10 pipes routed with A*, coloured by system"
	$(PIPETOOL) render $(DEMO)/level2.layout.yaml --out $(DEMO_RENDERS)/ifc-demo.html --title "HHS office, Level 2: 10 pipes routed with A*"
	$(PIPETOOL) bom $(DEMO)/level2.layout.yaml --csv $(DEMO)/level2.bom.csv
	$(PIPETOOL) clash $(DEMO)/level2.layout.yaml --ifc $(IFC_MODEL) --bcf $(DEMO)/level2-clashes.bcf

# `make demo-keep`, after demo-ifc: three more pipes on the same storey, the ten routes kept as they are.
demo-keep: $(STAMP)  ## after demo-ifc: add 3 pipes to its storey and route only them (route --keep), score, export
	@test -f $(DEMO)/level2.layout.yaml || { echo "error: $(DEMO)/level2.layout.yaml not found (run make demo-ifc first)" >&2; exit 1; }
	$(PIPETOOL) import $(IFC_MODEL) --storey "Level 2" --ports examples/hhs-office-level2-ports.yaml --ports examples/hhs-office-level2-three-more.yaml --out $(DEMO)/level2-13.yaml
	$(PIPETOOL) route $(DEMO)/level2-13.yaml --keep $(DEMO)/level2.layout.yaml --out $(DEMO)/level2-13.layout.yaml
	$(PIPETOOL) score $(DEMO)/level2-13.layout.yaml
	$(PIPETOOL) export $(DEMO)/level2-13.layout.yaml --ifc $(DEMO)/hhs-office-13-pipes.ifc --into $(IFC_MODEL)
	$(PIPETOOL) clash $(DEMO)/level2-13.layout.yaml --ifc $(IFC_MODEL)

# The README's screenshot of the HTML view (headless Chromium): `make demo-ifc` first writes renders/ifc-demo.html.
view-screenshot: $(STAMP) browser  ## renders/ifc-demo-view.png, the README's screenshot of renders/ifc-demo.html with a pipe clicked
	@test -f renders/ifc-demo.html || { echo "error: renders/ifc-demo.html not found (run make demo-ifc)" >&2; exit 1; }
	$(PY) benchmarks/screenshot_view.py renders/ifc-demo.html renders/ifc-demo-view.png --zoom 14 --pipe dra1

docs: $(STAMP)  ## the documentation site into build/site (MkDocs, strict: any warning fails it), docs/commands.md regenerated from the CLI
	$(PY) docs/hooks/commands.py
	$(PY) -m mkdocs build --strict

compare-training: $(STAMP)  ## warm start alone, warm start + PPO and PPO from scratch, judged on the hold-out families
	$(PY) benchmarks/compare_training.py $(RAY_OPTS)

train: $(STAMP)  ## retrain the three shipped models (pipetool/models/drl-PRESET.zip), about 30 minutes each on 2 cores
	$(foreach w,$(PRESETS),$(PIPETOOL) train --weights $(w) --out pipetool/models/drl-$(w).zip &&) true

ablations: $(STAMP)  ## retrain Figure 2's ablations (no angle feature; elbow reward -20) on the wide rooms, about 30 minutes each (BACKEND=ray: in parallel)
	$(PY) benchmarks/ablations.py $(RAY_OPTS)

# `make reproduce` writes under WORK (default: here): scenes/paper, layouts, renders.
WORK    ?= .
SCENES  := $(WORK)/scenes/paper
LAYOUTS := $(WORK)/layouts
RENDERS := $(WORK)/renders
LAYOUT_FILES = $(foreach r,$(RUNS),$(LAYOUTS)/$(r)/*.layout.yaml)
DONE = $(foreach r,$(RUNS),$(LAYOUTS)/$(r)/.done)

$(SCENES)/.done: $(SETUP)
	$(PIPETOOL) gen --n $(N) --seed $(SEED) --out $(SCENES)
	@touch $@

# layouts/METHOD__PRESET/.done; drl layouts also depend on the model they use: the shipped
# pipetool/models/drl-PRESET.zip, and ./models/drl-PRESET.zip where `pipetool train` wrote one (route prefers it).
DRL_MODELS = pipetool/models/drl-$(1).zip $(wildcard models/drl-$(1).zip)
$(LAYOUTS)/%/.done: $(SCENES)/.done $$(if $$(findstring drl__,$$*),$$(call DRL_MODELS,$$(lastword $$(subst __, ,$$*))))
	$(PIPETOOL) route $(SCENES)/*.yaml --method $(firstword $(subst __, ,$*)) \
	  --weights $(lastword $(subst __, ,$*)) --jobs $(JOBS) --out $(LAYOUTS)/$* || [ $$? = 3 ]
	@touch $@

$(RENDERS)/table2.md: $(DONE)
	@mkdir -p $(RENDERS)
	$(PIPETOOL) score --csv $(LAYOUT_FILES) > $(RENDERS)/routes.csv.tmp && mv $(RENDERS)/routes.csv.tmp $(RENDERS)/routes.csv
	$(PIPETOOL) report table2 $(LAYOUT_FILES) --out $(RENDERS)/table2

$(RENDERS)/figure2.png: $(wildcard pipetool/models/*.log.csv pipetool/models/ablations/*.log.csv models/*.log.csv models/ablations/*.log.csv) | $(SETUP)
	$(PIPETOOL) report figure2 --out $@

# figure3.png, one PNG per method and constraint, and figure3.html: the room in the interactive view.
$(RENDERS)/figure3.png: $(DONE)
	$(PIPETOOL) report figure3 --layouts $(LAYOUTS) --out $(RENDERS)

ifeq ($(TRAIN),1)
reproduce: train ablations
endif
reproduce: $(RENDERS)/table2.md $(RENDERS)/figure2.png $(RENDERS)/figure3.png  ## the paper's experiment end to end: Table 2, Figures 2 and 3 (TRAIN=1 retrains first)
	@cat $(RENDERS)/table2.md

clean:  ## remove generated scenes, layouts and renders (keeps .venv and models)
	rm -rf $(SCENES) $(LAYOUTS) $(RENDERS)/table2.* $(RENDERS)/routes.csv $(RENDERS)/figure*.png $(RENDERS)/figure3.html $(RENDERS)/room_*.png $(DEMO)
