# Two commands set everything up on a fresh machine: `make derive` and `make test`.
# The first call creates .venv from pyproject.toml (with the dev extras) and installs
# vmelastic in editable mode; later calls reuse it. The installed packages are byte-compiled
# on every core (pip compiles them one file at a time).

PYTHON ?= python3
VENV   := .venv
BIN    := $(VENV)/bin
STAMP  := $(VENV)/.installed-stamp
SCENE  ?=

.PHONY: derive test figures bench sphere tissue tex demo-page docs check-generated lint clean help

help:
	@echo "make derive           derive with SymPy and rewrite generated/, tex/, ERRATA.md"
	@echo "make derive SCENE=x   derive only scene x (derive/scenes/x.toml) into build/scenes/x"
	@echo "make test             run the test suite (the README's test command)"
	@echo "make check-generated  fail if the committed generated/ and tex/ are stale"
	@echo "make figures          draw Fig. 2 A-D and the moduli figure from the generated package"
	@echo "make bench            error against run time, generated vs lambdify (bench/results.md)"
	@echo "make sphere           vertex model on the sphere: tiling thresholds, table, Fig. 2 D"
	@echo "make tissue           disordered periodic vertex model: onsets, moduli, fig_tissue (dask)"
	@echo "make tex              compile tex/demo.tex and tex/minimal.tex into build/tex (TeX Live)"
	@echo "make demo-page        redraw figures/demo_page.png (the demo's first page) from make tex"
	@echo "make docs             the documentation site into build/docs (Sphinx, warnings are errors)"
	@echo "make lint             ruff on derive/, tests/, bench/, simulation/, figures/, reference/"
	@echo "make clean            remove .venv, build/ and .pytest_cache (the derivation cache stays)"
	@echo "make help             this list"

$(STAMP): pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet --no-compile -e '.[dev]'
	$(BIN)/python -m pip install --quiet --no-compile -e '.[dev,tyssue]' || echo "tyssue \
	  did not install (it builds from source: a C++ compiler, CMake): tests/simulation/test_tyssue.py skips"
	$(BIN)/python -m compileall -q -j 0 $(VENV)/lib >/dev/null
	touch $@

derive: $(STAMP)
	$(BIN)/python -m derive $(if $(SCENE),--scene $(SCENE))

# every core (pytest-xdist); tests that share a costly fixture run in one worker (loadgroup);
# one BLAS thread per worker (the workers already fill the cores)
test: $(STAMP)
	OPENBLAS_NUM_THREADS=1 OMP_NUM_THREADS=1 $(BIN)/python -m pytest -q -n auto --dist loadgroup

figures: $(STAMP)
	$(BIN)/python -m pip install --quiet -e '.[dev,figures]'
	$(BIN)/python figures/fig2.py
	$(BIN)/python figures/moduli.py

# the vertex model on the sphere: thresholds of the ordered and disordered tilings, the table
# (figures/sphere_thresholds.json, .csv) and Fig. 2 D redrawn with them
sphere: $(STAMP)
	$(BIN)/python -m pip install --quiet -e '.[dev,figures]'
	OPENBLAS_NUM_THREADS=1 $(BIN)/python figures/sphere.py $(if $(MAXCELLS),--max-cells $(MAXCELLS))

# the site: the repository's Markdown pages, the API and the equation catalogue (docs/conf.py)
docs: $(STAMP)
	$(BIN)/python -m pip install --quiet -e '.[dev,docs]'
	$(BIN)/python -m sphinx -W --keep-going -q -j auto -c docs -b html . build/docs

bench: $(STAMP)
	$(BIN)/python -m pip install --quiet -e '.[dev,figures]'
	$(BIN)/python bench/run.py

# the disordered periodic vertex model at fixed topology: onsets, moduli at rest and against
# strain, on a local dask cluster of WORKERS processes (or the scheduler at ADDRESS); the table
# (figures/tissue_sweep.json, .csv) and figures/fig_tissue
WORKERS ?= 2
tissue: $(STAMP)
	$(BIN)/python -m pip install --quiet -e '.[dev,tissue]'
	OPENBLAS_NUM_THREADS=1 $(BIN)/python figures/tissue.py --workers $(WORKERS) \
	  $(if $(ADDRESS),--address $(ADDRESS))

# The demo manuscript (revtex4-2) and the minimal article, with TeX Live's latexmk, into
# build/tex only (the tree stays clean). max_print_line: unwrapped log lines.
tex:
	cd tex && max_print_line=100000 latexmk -pdf -interaction=nonstopmode -halt-on-error \
	  -outdir=../build/tex demo.tex minimal.tex

# the PNG of the demo's first page, the picture of docs/latex.md: committed, so redrawn only
# when asked (poppler-utils)
demo-page: tex
	pdftoppm -r 80 -f 1 -l 1 -png -singlefile build/tex/demo.pdf figures/demo_page

check-generated: $(STAMP)
	$(BIN)/python -m pytest -q tests/pipeline/test_pipeline.py -k committed

lint: $(STAMP)
	$(BIN)/ruff check derive tests bench simulation figures reference

clean:
	rm -rf $(VENV) build .pytest_cache
