# Build and test infrastructure for the reproducible study (all offline after the
# one-time installs from PyPI and the npm registry).
#
#   make book    build the Jupyter Book into _build/html (open _build/html/index.html)
#   make test    ruff + unit tests + notebook validation (nbval) + book build (-W)
#                + headless-Chromium check of every built page
#   make test-portable    unit tests + nbval under four OpenBLAS kernels (a developer's check)
#   make nbval-portable   nbval alone under those kernels
#   make lock    regenerate requirements.lock from a fresh venv (see the target below)
#   make lint / make format / make clean / make distclean
#
# Programs that are not Python or npm packages (Node.js/npm for MathJax, Chromium for the
# browser check) are installed by tools/system-deps.sh with apt-get when missing (as root),
# or named in one line (otherwise).
#
# The project venv (.venv) is created from requirements.lock and re-created/updated
# whenever requirements.lock or pyproject.toml change (stamp: .venv/.stamp).

SHELL := /bin/bash
.SHELLFLAGS := -euo pipefail -c
.DEFAULT_GOAL := book
.DELETE_ON_ERROR:

PYTHON ?= $(shell command -v python3.11 2>/dev/null || command -v python3)
VENV := .venv
BIN := $(VENV)/bin
VENV_STAMP := $(VENV)/.stamp

NODE_STAMP := node_modules/.stamp
MATHJAX_DIR := _static/mathjax
MATHJAX_STAMP := $(MATHJAX_DIR)/.stamp

BUILD_DIR := _build
HTML_DIR := $(BUILD_DIR)/html
JB_FLAGS ?= -W -n --keep-going
# Notebooks as nbval executed and validated them (tools/nbval_executed.py); the book build
# takes their outputs from here instead of executing every chapter again.
EXECUTED_DIR := $(BUILD_DIR)/executed
JOBS ?= $(shell nproc 2>/dev/null || echo 2)
# One BLAS thread per test process: the study's matrices are small, and with two pytest
# workers (or two notebook kernels) each spinning a pool of OpenBLAS threads on two cores,
# the suite ran markedly slower (the reproduce --json test 23 s against 12 s). This sets the
# thread count only; the kernel OpenBLAS selects (OPENBLAS_CORETYPE) is left alone.
TEST_ENV := OPENBLAS_NUM_THREADS=1 OMP_NUM_THREADS=1
NBVAL_FLAGS := --nbval --nbval-current-env --nbval-cell-timeout=600 --nbval-sanitize-with book/sanitize.cfg

# Directories that exist in this checkout (ruff errors on missing paths; git does
# not keep empty directories).
LINT_DIRS := $(wildcard auvlib tests benchmarks tests_browser _ext tools)
NOTEBOOKS = $(shell find book -name '*.ipynb' -not -path '*/.ipynb_checkpoints/*' 2>/dev/null)
# The longest notebooks first, so that the nbval workers finish together; then the rest.
NBVAL_LONGEST := book/robust_vehicle.ipynb book/mixed_h2hinf.ipynb book/reproduction.ipynb book/results.ipynb book/robustness.ipynb
NBVAL_ORDER = $(wildcard $(NBVAL_LONGEST)) $(filter-out $(NBVAL_LONGEST),$(sort $(NOTEBOOKS)))
UNIT_TESTS = $(shell find tests -name 'test_*.py' -o -name '*_test.py' 2>/dev/null)

.PHONY: all .venv venv node_modules mathjax book book-cache-check test lint-check unit \
        nbval nbval-portable browser sysdeps-test lint format lock clean distclean

all: book

# --------------------------------------------------------------------------- venv
$(VENV_STAMP): requirements.lock pyproject.toml
	@test -x $(BIN)/python || { echo "creating $(VENV) with $(PYTHON)"; $(PYTHON) -m venv $(VENV); }
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -r requirements.lock
	$(BIN)/python -m pip install --quiet --no-deps -e .
	@touch $@

.venv venv: $(VENV_STAMP)

# ------------------------------------------------------------------------ MathJax
# package.json / package-lock.json pin mathjax@3.2.2; `npm ci` installs exactly that.
$(NODE_STAMP): package.json package-lock.json
	bash tools/system-deps.sh book
	npm ci --no-audit --no-fund --loglevel=error
	@touch $@

node_modules: $(NODE_STAMP)

$(MATHJAX_STAMP): $(NODE_STAMP)
	rm -rf $(MATHJAX_DIR)
	mkdir -p $(dir $(MATHJAX_DIR))
	cp -r node_modules/mathjax/es5 $(MATHJAX_DIR)
	@touch $@

mathjax: $(MATHJAX_STAMP)

# --------------------------------------------------------------------------- book
# The Jupyter Book execution cache (_build/.jupyter_cache) is keyed on the notebooks'
# code cells only: it does not notice a change in auvlib/ or data/, and Sphinx would not
# re-read an unchanged notebook either. So that the book never shows stale output,
# book-cache-check hashes auvlib/**/*.py, data/**, pyproject.toml and requirements.lock
# into _build/.inputs.sha256; when the hash differs from the stored one it deletes the
# execution cache, the doctrees and the HTML, so every notebook is executed afresh.
INPUTS_HASH_FILE := $(BUILD_DIR)/.inputs.sha256
inputs_hash = { find auvlib data -type f -not -path '*/__pycache__/*' \
                  \( -path 'data/*' -o -name '*.py' \) -print0 2>/dev/null \
                | LC_ALL=C sort -z | xargs -0 -r sha256sum; \
                sha256sum pyproject.toml requirements.lock; } | sha256sum | cut -d' ' -f1

book-cache-check:
	@new=$$($(inputs_hash)); \
	old=$$(cat $(INPUTS_HASH_FILE) 2>/dev/null || true); \
	if [ "$$new" != "$$old" ]; then \
	  echo "auvlib/, data/ or the pinned environment changed: clearing execution cache"; \
	  rm -rf $(BUILD_DIR)/.jupyter_cache $(BUILD_DIR)/.doctrees $(HTML_DIR); \
	  mkdir -p $(BUILD_DIR); echo "$$new" > $(INPUTS_HASH_FILE); \
	fi
	@if [ -d $(EXECUTED_DIR) ]; then \
	  $(BIN)/python tools/fill_book_cache.py $(EXECUTED_DIR) $(BUILD_DIR)/.jupyter_cache "$$($(inputs_hash))"; \
	  rm -rf $(EXECUTED_DIR); \
	fi

# _build/html is always written afresh (cheap: unchanged pages come from the pickled
# doctrees and the execution cache), so pages of removed chapters never linger.
book: $(VENV_STAMP) $(MATHJAX_STAMP) book-cache-check
	rm -rf $(HTML_DIR)
	$(BIN)/jupyter-book build . $(JB_FLAGS)
	@echo "HTML: $(HTML_DIR)/index.html"

# --------------------------------------------------------------------------- test
# Steps stop at the first failure: lint, nbval, book, then the unit tests and the browser
# check side by side (the browser check leaves most of a core idle while pages load; its
# output is printed when it ends). pytest exits 5 when it collects nothing; a step is
# skipped (with a message) only when there are no test files or notebooks at all, so once
# they exist they must run and pass. Each step is timed ("== step: N s").
timed = @t0=$$(date +%s); $(MAKE) --no-print-directory $(1); echo "== $(1): $$(( $$(date +%s) - t0 )) s"

# The results some processes of one run would compute again (the mixed H2/H∞ search) are
# kept in RESULT_CACHE for that run only (auvlib/base/result_cache.py): emptied when the run
# starts, keyed by inputs, code, package versions and the OpenBLAS kernel.
RESULT_CACHE := $(abspath $(BUILD_DIR))/result-cache
test: export AUVLIB_RESULT_CACHE := $(RESULT_CACHE)/test
test: sysdeps-test $(VENV_STAMP) $(MATHJAX_STAMP)
	@rm -rf $(RESULT_CACHE)/test
	$(call timed,lint-check)
	$(call timed,nbval)
	$(call timed,book)
	@mkdir -p $(BUILD_DIR); log=$(BUILD_DIR)/browser.log; \
	( t0=$$(date +%s); rc=0; $(MAKE) --no-print-directory browser > $$log 2>&1 || rc=$$?; \
	  echo "== browser: $$(( $$(date +%s) - t0 )) s" >> $$log; exit $$rc ) & bpid=$$!; \
	t0=$$(date +%s); urc=0; $(MAKE) --no-print-directory unit || urc=$$?; \
	echo "== unit: $$(( $$(date +%s) - t0 )) s"; \
	brc=0; wait $$bpid || brc=$$?; cat $$log; \
	echo "== result cache: results kept for this run: $$(ls $(RESULT_CACHE)/test/*.pickle 2>/dev/null | wc -l)"; \
	if [ $$urc -ne 0 ] || [ $$brc -ne 0 ]; then echo "test: unit exit $$urc, browser exit $$brc"; exit 1; fi

lint-check: $(VENV_STAMP)
	$(BIN)/ruff check $(LINT_DIRS)
	$(BIN)/lint-imports --no-cache

# auvlib/autopilot.py is the same module object as auvlib/vehicle/autopilot.py (its first name,
# kept for other simulators), so its doctests are collected once, from the vehicle package.
unit: $(VENV_STAMP)
	@if [ -z "$(strip $(UNIT_TESTS))" ]; then \
	  echo "unit: no test files in tests/ yet -- skipped"; \
	else \
	  $(TEST_ENV) $(BIN)/pytest -n $(JOBS) --dist worksteal --durations=10 --doctest-modules \
	    --ignore=auvlib/autopilot.py tests auvlib; \
	fi

# Each notebook runs in its own kernel on one of $(JOBS) workers; the validated notebooks
# are kept in $(EXECUTED_DIR) for the book build (stamped with the inputs they ran against).
nbval: $(VENV_STAMP)
	@if [ -z "$(strip $(NOTEBOOKS))" ]; then \
	  echo "nbval: no notebooks in book/ yet -- skipped"; \
	else \
	  rm -rf $(EXECUTED_DIR); h=$$($(inputs_hash)); \
	  $(TEST_ENV) NBVAL_EXECUTED_DIR=$(EXECUTED_DIR).tmp PYTHONPATH=tools $(BIN)/pytest -p no:cacheprovider \
	    -p nbval_executed -n $(JOBS) --dist loadfile $(NBVAL_FLAGS) $(NBVAL_ORDER); \
	  rm -rf $(EXECUTED_DIR); mv $(EXECUTED_DIR).tmp $(EXECUTED_DIR); echo "$$h" > $(EXECUTED_DIR)/.inputs.sha256; \
	fi

# The verdicts and the stored outputs must hold whatever OpenBLAS kernel a reader's CPU
# selects. test-portable runs the unit tests with the doctests, and nbval, under the
# native kernel and under Haswell, Prescott and Sandybridge (a developer's command: tests
# and CI never set the OpenBLAS variables). A kernel this CPU cannot execute (SkylakeX
# needs AVX-512) is skipped with one line; every other kernel must pass. nbval-portable
# is the notebooks alone.
PORTABLE_KERNELS ?= native Haswell Prescott Sandybridge
# PORTABLE_UNIT=no leaves out the unit tests (that is nbval-portable).
PORTABLE_UNIT ?= yes
.PHONY: test-portable
test-portable: sysdeps-test $(VENV_STAMP)
	@seen=; for k in $(PORTABLE_KERNELS); do \
	  if [ "$$k" = native ]; then env=(env -u OPENBLAS_CORETYPE -u OPENBLAS_L2_SIZE); \
	  else env=(env -u OPENBLAS_L2_SIZE OPENBLAS_CORETYPE=$$k); fi; \
	  if ! "$${env[@]}" $(BIN)/python tools/openblas_kernel.py --check >/dev/null 2>&1; then \
	    echo "== $$k: skipped, this CPU cannot execute the kernel"; continue; fi; \
	  used=$$("$${env[@]}" $(BIN)/python tools/openblas_kernel.py); \
	  case " $$seen " in *" $$used "*) echo "== $$k: skipped, it is $$used, already run"; continue;; esac; \
	  seen="$$seen $$used"; \
	  rm -rf $(RESULT_CACHE)/$$k; env+=(AUVLIB_RESULT_CACHE=$(RESULT_CACHE)/$$k); \
	  echo "== OPENBLAS_CORETYPE=$$k, kernel in use: $$used"; \
	  if [ "$(PORTABLE_UNIT)" = yes ]; then \
	    "$${env[@]}" $(TEST_ENV) $(BIN)/pytest -p no:cacheprovider -q -n $(JOBS) --dist worksteal \
	      --doctest-modules --ignore=auvlib/autopilot.py tests auvlib \
	      || { echo "test-portable: unit tests fail under kernel $$k"; exit 1; }; \
	  fi; \
	  "$${env[@]}" $(TEST_ENV) $(BIN)/pytest -p no:cacheprovider -q -n $(JOBS) --dist loadfile $(NBVAL_FLAGS) $(NBVAL_ORDER) \
	    || { echo "test-portable: stored outputs differ under kernel $$k"; exit 1; }; \
	done; echo "test-portable: passed under $(PORTABLE_KERNELS) (less any skipped above)"

nbval-portable:
	@$(MAKE) --no-print-directory test-portable PORTABLE_UNIT=no

# Opens every page of the already built book in headless Debian Chromium (/usr/bin/chromium).
browser: sysdeps-test $(VENV_STAMP)
	$(BIN)/pytest -p no:cacheprovider -n $(JOBS) tests_browser

sysdeps-test:
	@bash tools/system-deps.sh test

# --------------------------------------------------------------------------- lint
lint: $(VENV_STAMP)
	$(BIN)/ruff check $(LINT_DIRS)
	$(BIN)/ruff format --check $(LINT_DIRS)
	$(BIN)/lint-imports --no-cache

format: $(VENV_STAMP)
	$(BIN)/ruff check --fix $(LINT_DIRS)
	$(BIN)/ruff format $(LINT_DIRS)

# --------------------------------------------------------------------------- lock
# Regenerate requirements.lock: install the project (its dependencies from pyproject.toml)
# plus the build/test tools below into a throw-away venv with the newest releases PyPI
# offers, then freeze it. Review the diff, run `make test`, and commit the lock file.
# Python 3.11 is required (pyproject: requires-python >=3.11,<3.12).
# jupyter-book is held below 2: Jupyter Book 2 is a different (MyST/Node) tool and does not
# read this _config.yml/_toc.yml.
LOCK_TOOLS := 'jupyter-book>=1,<2' nbval papermill playwright pytest hypothesis coverage \
              ruff ipykernel pytest-xdist threadpoolctl import-linter numpydoc
LOCK_VENV := $(BUILD_DIR)/lock-venv
LOCK_FILE ?= requirements.lock

lock:
	rm -rf $(LOCK_VENV)
	$(PYTHON) -m venv $(LOCK_VENV)
	$(LOCK_VENV)/bin/python -m pip install --quiet --upgrade pip
	$(LOCK_VENV)/bin/python -m pip install --quiet . $(LOCK_TOOLS)
	{ echo "# Pinned environment for the study (Python 3.11). Regenerate with: make lock"; \
	  $(LOCK_VENV)/bin/python -m pip freeze --exclude-editable | grep -v '^auvlib'; \
	} > $(LOCK_FILE)
	rm -rf $(LOCK_VENV)
	@echo "$(LOCK_FILE) regenerated; review with git diff"

# -------------------------------------------------------------------------- clean
clean:
	rm -rf $(BUILD_DIR) .pytest_cache .ruff_cache .hypothesis book/api/generated
	find . -path ./.venv -prune -o -path ./node_modules -prune -o \
	  \( -name __pycache__ -o -name .ipynb_checkpoints \) -type d -print0 | xargs -0 -r rm -rf

distclean: clean
	rm -rf $(VENV) node_modules $(MATHJAX_DIR) *.egg-info

# ------------------------------------------------------------------------- re-run
# A variant of the book for other parameters (see tools/rerun.py):
#   make rerun NAME=mine W1='40/(s^2+4*s+3)' W2=0.01 W3='(s^2+5*s+8)/200' SPEED=1.5
#   make rerun NAME=mine PARAMS=file.json     (keys of data/weights.json)
# Output: _build/rerun/NAME/html/index.html; the main book is not touched. The variant gets
# the browser check of the main book.
rerun_args = $(if $(W1),--W1 '$(W1)') $(if $(W2),--W2 '$(W2)') $(if $(W3),--W3 '$(W3)') \
             $(if $(SPEED),--speed '$(SPEED)') $(if $(BACKOFF),--backoff '$(BACKOFF)') \
             $(if $(FIN_LIMIT),--fin-limit '$(FIN_LIMIT)') $(if $(PARAMS),--params '$(PARAMS)')

.PHONY: rerun
rerun: sysdeps-test $(VENV_STAMP) $(MATHJAX_STAMP)
	@$(BIN)/python tools/rerun.py '$(NAME)' $(rerun_args) --jobs $(JOBS)
	@BOOK_HTML_DIR=$(BUILD_DIR)/rerun/$(NAME)/html $(BIN)/pytest -p no:cacheprovider -q -n $(JOBS) tests_browser
