# Two entry points for a fresh machine: `make demo` and `make test`.
PY ?= python3
VENV ?= .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed

# pytest-xdist workers of the suites (auto: one per CPU)
TEST_JOBS ?= auto

.PHONY: demo test test-fast test-slow bench install clean

$(STAMP): pyproject.toml constraints.txt
	$(PY) -m venv $(VENV)
	$(BIN)/pip install -q --upgrade pip
	$(BIN)/pip install -q -c constraints.txt -e '.[dev]'
	touch $(STAMP)

install: $(STAMP)

demo: $(STAMP)
	$(BIN)/shail-sumo demo

# the suite: every test but those marked slow
test: $(STAMP)
	$(BIN)/python -m pytest -q -n $(TEST_JOBS) --maxschedchunk 1

# unit tests on hand-made inputs: no dataset, no whole pipelines
test-fast: $(STAMP)
	$(BIN)/python -m pytest -q -n $(TEST_JOBS) --maxschedchunk 1 -m "not slow and not dataset and not integration"

# the longer checks (every recording, whole sweeps, the README's quick start); .ci/run runs them after make test
test-slow: $(STAMP)
	$(BIN)/python -m pytest -q -n $(TEST_JOBS) --maxschedchunk 1 -m slow

# the quick benchmarks, on the embedded synthetic scene, into bench_out/ (benchmarks/README.md lists them all)
bench: $(STAMP)
	bash benchmarks/quick.sh bench_out

clean:
	rm -rf $(VENV) build *.egg-info

# Regenerate the embedded synthetic scene (scenarios/synthetic) and its committed SUMO scenario (sumo_nets/).
.PHONY: synthetic sumo-nets
synthetic: $(STAMP)
	$(BIN)/python -m converters.synthetic --out scenarios/synthetic

sumo-nets: $(STAMP)
	$(BIN)/shail-sumo convert-scenario --scene SYN_Roundabout --data-root scenarios/synthetic --out sumo_nets/SYN_Roundabout
