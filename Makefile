# exactgrasp build / set-up.  GNU make.
#
#   make deps     system packages (libcdd-dev, libgmp-dev, lrslib, chromium); apt-get only when missing
#   make .venv    virtualenv with `pip install -e '.[test,docs]'` (redone only when pyproject.toml
#                 or this Makefile's install line changes)
#   make test     run the test suite (PYTEST_ARGS='-k foo -x' to pass options); it builds the
#                 documentation too (tests/test_docs_site.py)
#   make docs     the documentation site into docs/_build/html (sphinx-build -W: a warning fails)
#   make test-cpus  the float-sensitive tests (-m float_rounding) once per OpenBLAS kernel this
#                 CPU can run (Prescott, Sandybridge, Haswell, Zen, SkylakeX; tests/cpus.sh)
#   make demo     the paper's example through the CLI; its Figs. 7-10 and its html page into out/
#   make screenshot  the browser test retakes docs/img/html_paper_1-2-4.png (look at it, commit)
#   make proofs   python -m proofs (when proofs/__main__.py exists)
#   make corpus   regenerate the shipped corpus tests/corpus (inputs, golden files, manifest)
#   make bench    bench/run.py (stages), bench/facade.py (exact vs float), bench/scale.py (3-6 fingers:
#                 exact, float facade and the scipy baseline bench/scipy_baseline.py, their ratios),
#                 bench/estimate.py (the work estimate beside the measured CPU and memory)
#   make clean    remove .venv and stamp files

PYTHON      ?= python3
VENV        ?= .venv
VPY         := $(VENV)/bin/python
VPIP        := $(VENV)/bin/pip
STAMP       := $(VENV)/.installed
PYTEST_ARGS ?=

# Debian (bookworm) layout: pycddlib 3.0.2 includes <cddlib/cdd.h>, found under /usr/include
# without extra CFLAGS; gmp.h lives under the multiarch include dir.
CDD_H       ?= /usr/include/cddlib/cdd.h
GMP_H       ?= $(firstword $(wildcard /usr/include/gmp.h /usr/include/*/gmp.h))
LRS         ?= lrs
CHROMIUM    ?= /usr/bin/chromium

SHELL := /bin/bash

.PHONY: all deps venv .venv setup demo test test-cpus screenshot proofs bench corpus docs clean

all: setup

# ---------------------------------------------------------------- system packages
# Idempotent: checks the headers, the libraries, `lrs` and chromium; runs apt only when something
# is missing, and installs only what is. libcdd-dev and libgmp-dev are needed to build pycddlib;
# lrslib (lrs cross-checks volumes) and chromium (the html page's tests drive Debian's browser
# with Playwright; Playwright's own browser download is never used) only by tests that skip
# without them, so a non-root user missing only those gets a warning and the command.
deps:
	@missing=""; optional=""; \
	[ -f "$(CDD_H)" ] || missing="$$missing libcdd-dev"; \
	[ -n "$(GMP_H)" ] && [ -f "$(GMP_H)" ] || missing="$$missing libgmp-dev"; \
	command -v $(LRS) >/dev/null 2>&1 || optional="$$optional lrslib"; \
	[ -x "$(CHROMIUM)" ] || optional="$$optional chromium"; \
	if [ -z "$$missing$$optional" ]; then exit 0; fi; \
	echo "deps: missing:$$missing$$optional"; \
	if [ "$$(id -u)" = "0" ]; then \
	    set -e; \
	    apt-get update; \
	    DEBIAN_FRONTEND=noninteractive apt-get install -y $$missing $$optional; \
	elif [ -z "$$missing" ]; then \
	    echo "deps: warning: the tests that need$$optional will be skipped."; \
	    echo "      to install:"; \
	    echo "    sudo apt-get install -y$$optional"; \
	else \
	    echo "deps: not root; run this once, then re-run make:"; \
	    echo "    sudo apt-get install -y$$missing$$optional"; \
	    exit 1; \
	fi

# ---------------------------------------------------------------- virtualenv
$(VPY):
	$(PYTHON) -m venv $(VENV)

# Reinstall only when pyproject.toml changes, or the extras installed here do (the stamp records
# them: a venv made before the docs extra existed is brought up to date). deps is order-only:
# checked, never forces a reinstall.
EXTRAS      := test,docs
$(STAMP): pyproject.toml | deps $(VPY)
	$(VPIP) install -e '.[$(EXTRAS)]'
	@echo '$(EXTRAS)' > $@

# a stamp of other extras is out of date
ifneq ($(shell cat $(STAMP) 2>/dev/null),$(EXTRAS))
$(STAMP): FORCE
endif
FORCE:

setup venv .venv: $(STAMP)

# ---------------------------------------------------------------- use
demo: setup
	$(VENV)/bin/exactgrasp paper
	$(VENV)/bin/exactgrasp analyze examples/paper.json
	@echo "demo: the paper's Figs. 7-10, recomputed (edges 1-2-4):"
	$(VENV)/bin/exactgrasp plot examples/paper.json --edges 1,2,4 --out out
	@echo "demo: the interactive page of candidate 1-2-4 (open it in a browser):"
	$(VENV)/bin/exactgrasp html examples/paper.json --edges 1,2,4 --out out

test: setup
	$(VPY) -m pytest -q $(PYTEST_ARGS)

# Not part of `make test` or CI: those leave the machine's own OPENBLAS_* settings alone.
test-cpus: setup
	tests/cpus.sh $(VPY) $(PYTEST_ARGS)

docs: setup
	$(VPY) -m sphinx -W --keep-going -q -b html docs docs/_build/html
	@echo "docs: open docs/_build/html/index.html"

screenshot: setup
	EXACTGRASP_UPDATE_SCREENSHOT=1 $(VPY) -m pytest -q tests/test_html_browser.py -k screenshot

proofs: setup
	@if [ -f proofs/__main__.py ]; then \
	    $(VPY) -m proofs; \
	else \
	    echo "proofs: proofs/__main__.py does not exist yet; nothing to run"; \
	fi

# The shipped corpus (tests/corpus/README.md says why these sizes): 200 inputs of every kind,
# 2 to 5 fingers; a local Dask cluster of one worker per core.
CORPUS_ARGS ?= --count 200 --seed 12 --fingers 2:8,3:1,4:4,5:1 --max-pieces 42
# Everything is computed again (a changed program may write other bytes under the same version);
# an interrupted `exactgrasp corpus` command, run again as it was, completes only what is missing.
corpus: setup
	rm -rf tests/corpus/inputs tests/corpus/*.json
	$(VENV)/bin/exactgrasp corpus $(CORPUS_ARGS) --out tests/corpus

bench: setup
	$(VPY) bench/run.py
	$(VPY) bench/facade.py
	$(VPY) bench/scale.py
	$(VPY) bench/estimate.py

clean:
	rm -rf $(VENV) *.egg-info build .pytest_cache docs/_build docs/api
