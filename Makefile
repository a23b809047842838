# The study's entry points: `make book` builds _build/html, `make test` runs every test (the
# strict book build and the PDF included), `make check` the unit tests and doctests alone, `make pdf` the whole book as one PDF (_build/pdf/),
# `make dist` packs the built book and its PDF into _build/dist/ (python -m ppps.book.dist).
# Each creates .venv from environment.txt when needed.
PYTHON ?= python3
VENV := .venv
STAMP := $(VENV)/.installed
# actionlint (WebAssembly, npm package pinned in tools/actionlint/package-lock.json), for the
# offline checks of .github/workflows in tests/test_workflow.py
ACTIONLINT := tools/actionlint/node_modules/.installed
# what the archive packs, built first: the site and its PDF
DIST_INPUTS := book pdf

.PHONY: book pdf test check bench dist clean

$(STAMP): environment.txt pyproject.toml
	rm -rf $(VENV)
	$(PYTHON) -m venv $(VENV)
	$(VENV)/bin/pip install --quiet --disable-pip-version-check -r environment.txt
	$(VENV)/bin/pip install --quiet --disable-pip-version-check --no-deps -e .
	touch $(STAMP)

$(ACTIONLINT): tools/actionlint/package.json tools/actionlint/package-lock.json
	cd tools/actionlint && npm ci --no-audit --no-fund --loglevel=error
	touch $(ACTIONLINT)

# the package's bytecode, written once (an environment with PYTHONDONTWRITEBYTECODE set would otherwise compile
# every module of ppps again in each kernel and test process); compileall skips what is up to date
BYTECODE := $(VENV)/bin/python -m compileall -q ppps tests

book: $(STAMP)
	$(BYTECODE)
	$(VENV)/bin/python -m ppps.book

pdf: book
	$(VENV)/bin/python -m ppps.book.pdf

# two test processes (pytest-xdist), each test module whole in one of them, the longest-building
# modules started first (tests/conftest.py, LONGEST_FIRST; hence --no-loadscope-reorder);
# --durations lists the slowest tests (the README's table of where the time goes)
test: $(STAMP) $(ACTIONLINT)
	$(BYTECODE)
	$(VENV)/bin/python -m pytest -n 2 --dist loadgroup --no-loadscope-reorder --durations=15

# the edit loop: unit tests and doctests, without building the book (tests marked "book" left out)
check: $(STAMP)
	$(BYTECODE)
	$(VENV)/bin/python -m pytest -n 2 -m "not book" -q --durations=5

bench: $(STAMP)
	$(VENV)/bin/python -m ppps.book.bench

dist: $(DIST_INPUTS)
	$(VENV)/bin/python -m ppps.book.dist

clean:
	rm -rf _build book/*.ipynb book/*.records.json book/_generated book/figures
