# The two commands of the README:
#   make serve   build the JupyterLite site and serve it on http://127.0.0.1:8000
#   make test    run every test (unit, notebooks, browser)
# Both create their own virtual environment (.venv) with pinned packages.

PYTHON ?= python3
VENV   := .venv
PY     := $(VENV)/bin/python
PIP    := $(VENV)/bin/pip
STAMP  := $(VENV)/.installed

.PHONY: serve test site bench clean-site

$(STAMP): pyproject.toml .ci/constraints.txt
	$(PYTHON) -m venv $(VENV)
	$(PIP) install --quiet --upgrade pip
	$(PIP) install --quiet -c .ci/constraints.txt -e ".[dev]"
	touch $(STAMP)

# Debian's chromium for the browser tests (Playwright cannot download its own here).
chromium:
	@command -v chromium >/dev/null 2>&1 || [ -x /usr/bin/chromium ] || \
	  { echo "installing Debian's chromium"; apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq chromium; }

site: $(STAMP)
	$(PY) site/build.py

serve: site
	$(PY) site/serve.py

test: $(STAMP) chromium
	$(PY) -m pytest

bench: $(STAMP)
	$(PY) tests/benchmarks/bench_rotlib.py
