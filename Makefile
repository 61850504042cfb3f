# auv_gnc — the two commands that matter: `make demo` and `make test`.
PYTHON ?= python3
VENV   := .venv
PY     := $(VENV)/bin/python
STAMP  := $(VENV)/.installed

.PHONY: venv demo test test-quick lint bench clean

venv: $(STAMP)

$(STAMP): requirements.txt setup.py
	$(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --upgrade pip
	$(PY) -m pip install --quiet -r requirements.txt
	$(PY) -m pip install --quiet --no-deps -e .
	touch $(STAMP)

demo: venv
	$(VENV)/bin/auv-sim run gao2012_3d --sea waves --analyze

test: venv
	$(PY) -m ruff check .
	$(PY) -m pytest -q

test-quick: venv
	$(PY) -m pytest -q -m "not slow"

lint: venv
	$(PY) -m ruff check .

bench: venv
	$(PY) bench/bench_headless.py
	$(PY) bench/bench_graph.py
	$(PY) bench/bench_closed_loop.py
	$(PY) bench/bench_analysis.py
	$(PY) bench/bench_campaign.py

# The docs site (docs/, mkdocs.yml): its tools, pinned apart, go into the same .venv.
DOCS_STAMP := $(VENV)/.installed-docs

.PHONY: docs docs-serve

$(DOCS_STAMP): requirements-docs.txt $(STAMP)
	$(PY) -m pip install --quiet -r requirements-docs.txt
	touch $(DOCS_STAMP)

docs: $(DOCS_STAMP)
	NO_MKDOCS_2_WARNING=1 $(VENV)/bin/mkdocs build --strict --site-dir site

docs-serve: $(DOCS_STAMP)
	NO_MKDOCS_2_WARNING=1 $(VENV)/bin/mkdocs serve

# make test also builds the docs strictly (no broken link, no missing page, no warning)
test: docs

clean:
	rm -rf $(VENV) runs .pytest_cache
