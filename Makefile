# Two commands set everything up on a fresh clone: `make demo` and `make test`.
VENV   ?= .venv
PYTHON ?= python3
BIN    := $(VENV)/bin
OUT    ?= out/demo

.PHONY: demo test lint bench conform tools clean fuzz-verify

$(BIN)/ffpipe: pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -e '.[test]'
	@touch $@

# glslangValidator is the strict GLSL check the tests run, chromium the headless browser that checks the
# verify report page; install them where we may (root with apt).
tools:
	@command -v glslangValidator >/dev/null 2>&1 || { \
	  if [ "$$(id -u)" = 0 ] && command -v apt-get >/dev/null 2>&1; then \
	    (apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq glslang-tools) >/dev/null; \
	  else echo "note: glslangValidator missing (Debian package glslang-tools); its tests will skip"; fi; }
	@command -v chromium >/dev/null 2>&1 || { \
	  if [ "$$(id -u)" = 0 ] && command -v apt-get >/dev/null 2>&1; then \
	    (apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq chromium) >/dev/null; \
	  else echo "note: chromium missing (Debian package chromium); the report page test will skip"; fi; }

demo: $(BIN)/ffpipe
	$(BIN)/ffpipe demo -o $(OUT)

test: $(BIN)/ffpipe tools
	$(BIN)/ruff check ffpipe tests benchmarks
	$(BIN)/pytest -q

# The long run of the verify fuzzer: FUZZ_COUNT random valid effects from seed FUZZ_START must all verify.
FUZZ_START ?= 0
FUZZ_COUNT ?= 5000
fuzz-verify: $(BIN)/ffpipe
	$(BIN)/python -m tests.verify.fuzz_kit $(FUZZ_START) $(FUZZ_COUNT)

bench: $(BIN)/ffpipe
	$(BIN)/python benchmarks/run.py
	$(BIN)/python benchmarks/mesh_load.py

clean:
	rm -rf $(VENV) out build *.egg-info
