# Two commands set everything up on a fresh clone: `make demo` and `make test`.
VENV   ?= .venv
PYTHON ?= python3
BIN    := $(VENV)/bin
OUT    ?= out/demo

.PHONY: demo test lint bench conform tools clean

$(BIN)/ffpipe: pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -e '.[test]'
	@touch $@

# glslangValidator is the strict GLSL check the tests run; install it where we may (root with apt).
tools:
	@command -v glslangValidator >/dev/null 2>&1 || { \
	  if [ "$$(id -u)" = 0 ] && command -v apt-get >/dev/null 2>&1; then \
	    (apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq glslang-tools) >/dev/null; \
	  else echo "note: glslangValidator missing (Debian package glslang-tools); its tests will skip"; fi; }

demo: $(BIN)/ffpipe
	$(BIN)/ffpipe demo -o $(OUT)

test: $(BIN)/ffpipe tools
	$(BIN)/ruff check ffpipe tests benchmarks
	$(BIN)/pytest -q

bench: $(BIN)/ffpipe
	$(BIN)/python benchmarks/run.py

clean:
	rm -rf $(VENV) out build *.egg-info
