# lsa kit. `make` (or `make help`) lists every target.
.DEFAULT_GOAL := help
SHELL := /bin/bash

PYTHON_311 ?= $(shell command -v python3.11 || command -v python3)
VENV := .venv
PY := $(VENV)/bin/python
LSA := $(VENV)/bin/lsa
STAMP := $(VENV)/.installed
NOTEBOOKS := $(sort $(wildcard notebooks/*.ipynb))
# The published CR5 logs: data/external/cr5-study if fetched, else ../shared when present (CI, tests).
LSA_CR5_DATA ?= $(abspath $(firstword $(wildcard data/external/cr5-study ../shared/paper-data/cr5-study)))
export LSA_CR5_DATA

.PHONY: help setup test test-fast lint notebooks lab study lock data reproduce book fetch-paper-data bench clean hub-proxy hub test-hub

help: ## list every target
	@grep -E '^[a-zA-Z_-]+:.*## ' $(MAKEFILE_LIST) | awk -F':.*## ' '{printf "  make %-18s %s\n", $$1, $$2}'

# The engines compile once into the cache every kernel reads (lsa.sim.cache); quick when they are there.
# environment.lock pins every extra too (the class server, Voilà, Dask), so setup installs them all.
setup: $(STAMP) ## create .venv from environment.lock, install lsa editable, compile the engines
	$(LSA) precompile

$(STAMP): environment.lock pyproject.toml
	@$(PYTHON_311) -c 'import sys; sys.exit(0 if sys.version_info[:2] == (3, 11) else "lsa needs Python 3.11 (pybullet has no wheels for " + sys.version.split()[0] + "); install python3.11 or set PYTHON_311=/path/to/python3.11")'
	$(PYTHON_311) -m venv --clear $(VENV)
	$(PY) -m pip install --quiet --require-hashes --no-deps -r environment.lock
	$(PY) -m pip install --quiet --no-deps --no-build-isolation -e .
	$(LSA) precompile
	touch $@

lock: ## regenerate environment.lock (hashed pins) from pyproject.toml
	$(UV) pip compile pyproject.toml --all-extras --generate-hashes --python-version 3.11.7 \
	  --python-platform x86_64-manylinux_2_28 -o environment.lock

lint: $(STAMP) ## ruff over lsa, tests, benchmarks and notebooks
	$(VENV)/bin/ruff check lsa tests benchmarks notebooks

# The small synthetic cohorts the notebooks read are simulated once, first, into one output folder that the
# browser tests' JupyterLab and nbval share; then both pytest runs spread their files over both cores
# (--dist loadfile keeps each file, and so each module-scoped server or notebook, on one worker; for the tests,
# loadgroup does the same with the units tests/conftest.py names, longest first, and both JupyterLab files on one).
# The notebooks run after the tests, not beside them: beside them make test took 13.5 instead of about 18 minutes,
# but in two fresh-clone CI runs out of two JupyterLab then dropped a browser test's run-all command.
XDIST := -n 2 --dist loadfile
TEST_XDIST := -n 2 --dist loadgroup --no-loadscope-reorder
test: $(STAMP) lint ## lint, unit and property tests, notebooks under nbval (the class server has its own: test-hub)
	out=$$(mktemp -d) && \
	LSA_FAST=1 LSA_OUT=$$out $(PY) -c 'from lsa.study.synthetic import study_data; study_data("plane"); study_data("cr5")' && \
	LSA_TEST_OUT=$$out $(PY) -m pytest -q -p no:cacheprovider $(TEST_XDIST) --doctest-modules \
	  --ignore=tests/e2e/test_hub.py lsa tests && \
	LSA_FAST=1 LSA_HEADLESS=1 LSA_OUT=$$out $(PY) -m pytest -q -p no:cacheprovider $(XDIST) --nbval-lax --nbval-current-env notebooks

test-fast: $(STAMP) ## the fast tests alone, without the end-to-end ones (servers, browsers, kernels, clusters): -m "not e2e"
	$(PY) -m pytest -q -p no:cacheprovider $(TEST_XDIST) --doctest-modules -m "not e2e" --ignore=tests/e2e/test_hub.py lsa tests

notebooks: $(STAMP) ## re-execute notebooks (fast mode) and store the key-number outputs nbval checks
	$(LSA) notebooks refresh

# Containers and class machines often run as root, which JupyterLab refuses without --allow-root.
# lsa/lab_config holds the kit's JupyterLab defaults (no news pop-up, no update check).
AS_ROOT = $(filter 0,$(shell id -u))
lab: $(STAMP) ## start JupyterLab on the notebooks (as root with --allow-root; LAB_ARGS="..." adds options)
	@if [ -n "$(AS_ROOT)" ]; then echo "make lab: running as root (a container or class machine?), so JupyterLab gets --allow-root"; fi
	JUPYTER_CONFIG_PATH=$(CURDIR)/lsa/lab_config$${JUPYTER_CONFIG_PATH:+:$$JUPYTER_CONFIG_PATH} \
	  $(VENV)/bin/jupyter lab notebooks $(if $(AS_ROOT),--allow-root) $(LAB_ARGS)

STUDY ?= plane
LOG_ROOT ?= data/raw
PROTOCOL ?= paper
PORT ?= 8866
study: $(STAMP) ## serve a study to participants (Voilà; STUDY=plane|cr5 LOG_ROOT=data/raw PROTOCOL=paper|short PORT=8866)
	$(LSA) study --study $(STUDY) --root $(LOG_ROOT) --protocol $(PROTOCOL) --port $(PORT)

data: $(STAMP) ## simulate the SYNTHETIC cohorts into data/raw/synthetic (skips what exists), check them against the engine
	$(LSA) data all

reproduce: $(STAMP) ## rerun every notebook, write figures/ and tables, print where they are
	LSA_HEADLESS=1 $(LSA) reproduce

book: $(STAMP) ## the notebooks reproduce executed (build/notebooks) as a static site: build/book/index.html
	$(LSA) book --notebooks build/notebooks --out build/book

fetch-paper-data: $(STAMP) ## download the authors' CR5 logs (pinned commit, sha256-checked) into data/external/
	$(LSA) fetch --dest data/external/cr5-study

bench: $(STAMP) ## speed benchmarks: the kit against plain references, same run
	$(PY) benchmarks/bench_step.py
	$(PY) benchmarks/bench_batch.py
	$(PY) benchmarks/bench_arm.py
	$(PY) benchmarks/bench_ui.py

.PHONY: arm-scene bench-class
ARM3D := lsa/study/arm3d
arm-scene: ## rebuild the CR5 scene's browser module (lsa/study/arm3d/arm3d.js, committed) from its npm lock
	@command -v npm >/dev/null || { echo "make arm-scene needs node and npm (Debian: apt-get install nodejs npm)"; exit 1; }
	npm ci --prefix $(ARM3D) --no-audit --no-fund
	npm run --prefix $(ARM3D) build

bench-class: $(STAMP) ## a class on one server: 1, 4, 8 headless student kernels play live trials and a what-if (CPU, memory, bytes/s, lateness)
	$(PY) benchmarks/bench_class.py --students 1 4 8
	$(PY) benchmarks/bench_class.py --students 1 --hogs 1 2

HUB_PROXY := deploy/node_modules/.bin/configurable-http-proxy

hub-proxy: $(HUB_PROXY) ## install JupyterHub's proxy (configurable-http-proxy, pinned in deploy/package-lock.json) with npm

$(HUB_PROXY): deploy/package.json deploy/package-lock.json
	@command -v npm >/dev/null || { echo "make hub-proxy needs node and npm (Debian: apt-get install nodejs npm)"; exit 1; }
	npm ci --prefix deploy --no-audit --no-fund
	@test -x $@ && touch $@

hub: $(STAMP) $(HUB_PROXY) ## run the class server: JupyterHub, one server and kernel per student (deploy/README.md)
	@# the compiled engines once for the class, where every student's kernel reads them (lsa.sim.cache);
	@# if the build fails each kernel compiles its own, so the hub starts anyway
	@test -x $(VENV)/bin/jupyterhub || { echo "make hub: JupyterHub (the kit's hub extra) is not installed; make setup installs it"; exit 2; }
	-$(LSA) precompile
	$(VENV)/bin/jupyterhub -f deploy/jupyterhub_config.py

test-hub: $(STAMP) $(HUB_PROXY) ## the class server's test: JupyterHub, two students in headless Chromium, both logs collected
	$(PY) -m pytest -q -p no:cacheprovider tests/e2e/test_hub.py

clean: ## remove derived files (never data/raw: logged trials are kept)
	rm -rf build *.egg-info .pytest_cache .ruff_cache data/processed
	find . -name __pycache__ -type d -prune -exec rm -rf {} +
