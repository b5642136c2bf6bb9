# pipetool's verbs. `make help` lists them. Every target sets up .venv itself on a fresh machine.
PYTHON ?= python3.11
VENV   := .venv
PY     := $(VENV)/bin/python
PIPETOOL := $(VENV)/bin/pipetool
STAMP  := $(VENV)/.installed
JOBS   ?= 2
N      ?= 100
SEED   ?= 2024

# The paper's experiment: 100 rooms, both exact methods, the three constraint settings.
PRESETS := length length+elbow length+elbow+install
METHODS := dijkstra astar
RUNS := $(foreach m,$(METHODS),$(foreach w,$(PRESETS),$(m)__$(w)))
SCENE_STAMP := scenes/paper/.done

.PHONY: help setup test bench bench-drl reproduce clean train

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
	$(VENV)/bin/pip install -q -e '.[rl,render,dev]'
	@touch $@

setup: $(STAMP)  ## create .venv and install pipetool with its dependencies

test: $(STAMP)  ## run the test suite
	$(PY) -m pytest

bench: $(STAMP)  ## benchmarks: A*/Dijkstra medians on 100 rooms, a scipy baseline, scaling, start-up
	$(PY) benchmarks/bench_core.py

bench-drl: $(STAMP)  ## the shipped models on 200 unseen rooms against A*, env and training throughput
	$(PY) benchmarks/bench_drl.py

train: $(STAMP)  ## retrain the three shipped models (models/drl-PRESET.zip), about 20 minutes
	$(foreach w,$(PRESETS),$(PIPETOOL) train --weights $(w) --out models/drl-$(w).zip &&) true

$(SCENE_STAMP): $(STAMP)
	$(PIPETOOL) gen --n $(N) --seed $(SEED) --out scenes/paper
	@touch $@

layouts/%/.done: $(SCENE_STAMP)
	$(PIPETOOL) route scenes/paper/*.yaml --method $(firstword $(subst __, ,$*)) \
	  --weights $(lastword $(subst __, ,$*)) --jobs $(JOBS) --out layouts/$*
	@touch $@

LAYOUT_FILES = $(foreach r,$(RUNS),layouts/$(r)/*.layout.yaml)

renders/table2.csv: $(foreach r,$(RUNS),layouts/$(r)/.done)
	@mkdir -p renders
	$(PIPETOOL) score --csv $(LAYOUT_FILES) > renders/routes.csv.tmp && mv renders/routes.csv.tmp renders/routes.csv
	$(PIPETOOL) score --csv --no-routes $(LAYOUT_FILES) > $@.tmp && mv $@.tmp $@
	$(PIPETOOL) score --no-routes $(LAYOUT_FILES)

reproduce: renders/table2.csv  ## the paper's experiment end to end: gen, route (both exact methods), score

clean:  ## remove generated scenes, layouts and renders (keeps .venv)
	rm -rf scenes/paper layouts renders/table2.* renders/routes.csv
