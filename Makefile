# Two entry points for a fresh machine: `make demo` and `make test`.
PY ?= python3
VENV ?= .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed

.PHONY: demo test install clean

$(STAMP): pyproject.toml constraints.txt
	$(PY) -m venv $(VENV)
	$(BIN)/pip install -q --upgrade pip
	$(BIN)/pip install -q -c constraints.txt -e '.[dev]'
	touch $(STAMP)

install: $(STAMP)

demo: $(STAMP)
	$(BIN)/shail-sumo demo

test: $(STAMP)
	$(BIN)/python -m pytest -q

clean:
	rm -rf $(VENV) build *.egg-info

# Regenerate the embedded synthetic scene (scenarios/synthetic) and its committed SUMO scenario (sumo_nets/).
.PHONY: synthetic sumo-nets
synthetic: $(STAMP)
	$(BIN)/python -m converters.synthetic --out scenarios/synthetic

sumo-nets: $(STAMP)
	$(BIN)/shail-sumo convert-scenario --scene SYN_Roundabout --data-root scenarios/synthetic --out sumo_nets/SYN_Roundabout
