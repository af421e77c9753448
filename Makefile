# The two commands of the README. Each sets itself up on a fresh machine.
PYTHON ?= python3
VENV := .venv
PY := $(VENV)/bin/python
PIP := $(VENV)/bin/pip
# torch is pinned here (CPU build on these machines); pyproject keeps a sane range.
TORCH_PIN := torch==2.13.0

.PHONY: demo test lint format clean chromium

$(VENV)/.installed: pyproject.toml Makefile
	$(PYTHON) -m venv $(VENV)
	$(PIP) install --quiet --upgrade pip
	$(PIP) install --quiet $(TORCH_PIN)
	$(PIP) install --quiet -e .
	touch $@

$(VENV)/.installed-test: $(VENV)/.installed
	$(PIP) install --quiet $(TORCH_PIN) -e '.[test]'
	touch $@

# The browser test (tests/test_serve_browser.py) drives Debian's chromium: Playwright's own
# browser downloads are not used. Installed when missing and we may (root, or sudo without a
# password); otherwise the test skips and says why, and make test goes on.
chromium:
	@command -v chromium >/dev/null 2>&1 || { \
	  if [ "$$(id -u)" = 0 ]; then SUDO=; \
	  elif command -v sudo >/dev/null 2>&1 && sudo -n true 2>/dev/null; then SUDO=sudo; \
	  else echo "chromium is missing and needs root or sudo: the browser test will skip"; exit 0; fi; \
	  if ! command -v apt-get >/dev/null 2>&1; then echo "no apt-get: the browser test will skip"; exit 0; fi; \
	  $$SUDO apt-get install -y -qq chromium >/dev/null 2>&1 \
	  || { $$SUDO apt-get update -qq >/dev/null 2>&1 && $$SUDO apt-get install -y -qq chromium >/dev/null 2>&1; } \
	  || echo "could not install chromium: the browser test will skip"; }

demo: $(VENV)/.installed
	$(VENV)/bin/rpnn demo --out demo

test: $(VENV)/.installed-test chromium
	$(VENV)/bin/ruff check src tests benchmarks
	$(VENV)/bin/ruff format --check src tests benchmarks
	$(VENV)/bin/lint-imports --no-cache
	$(PY) -m pytest -q

lint: $(VENV)/.installed-test
	$(VENV)/bin/ruff check --fix src tests benchmarks
	$(VENV)/bin/ruff format src tests benchmarks

clean:
	rm -rf $(VENV) build dist src/*.egg-info .pytest_cache .ruff_cache demo
