# Set-up and everyday tasks. Every target creates its own virtual environment (.venv) on first use,
# so each works on a fresh Debian machine that has never seen the project:
#   make demo   install everything, then render the default demo motion
#   make test   install everything, then run the test suite (what CI runs, via .ci/run)
PYTHON ?= python3
VENV ?= .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed
DEMO ?= motions/elbow_bend.yaml

.PHONY: setup llvm test test-all demo bench clean

$(STAMP): pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -e '.[test,denoise]'
	touch $@

# Mitsuba's fast CPU variant (llvm_ad_rgb) needs a shared libLLVM >= 16; install Debian's
# libllvm19 when we are root and none is present (otherwise muscletrace falls back to scalar_rgb).
llvm:
	@if ls /usr/lib/llvm-1[6-9]/lib/libLLVM*.so* /usr/lib/llvm-2[0-9]/lib/libLLVM*.so* \
	      /usr/lib/*-linux-gnu/libLLVM-1[6-9]*.so* /usr/lib/*-linux-gnu/libLLVM-2[0-9]*.so* \
	      2>/dev/null | grep -q .; then :; \
	elif [ "$$(id -u)" = 0 ] && command -v apt-get >/dev/null; then \
	  echo "installing libllvm19 for Mitsuba's llvm_ad_rgb variant"; \
	  apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq libllvm19 >/dev/null; \
	else echo "note: no libLLVM >= 16 found; renders will use the slower scalar_rgb variant"; fi

setup: $(STAMP) llvm

test: setup
	$(BIN)/python -m pytest -q -m "not slow"

test-all: setup
	$(BIN)/python -m pytest -q

demo: setup
	$(BIN)/muscletrace render $(DEMO) --preset preview --preview

bench: setup
	for b in benchmarks/bench_*.py; do $(BIN)/python $$b || exit 1; done

clean:
	rm -rf $(VENV) renders .pytest_cache
