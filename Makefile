# RotorBlade: every target installs what it needs (a git-ignored venv from requirements.txt).
SHELL := /bin/bash
VENV := .venv
PY := $(VENV)/bin/python
CARGO ?= cargo
CC := gcc
LIB := target/release/librotorblade.so
FMU := fmu/RotorBlade.fmu
C_HOST := target/c_host

.PHONY: all fmu demo test cargo-test pytest chost header bench venv clean fuzz valgrind fmihost \
	capi install tools docs

all: fmu

venv: $(VENV)/.installed

$(VENV)/.installed: requirements.txt
	python3 -m venv $(VENV)
	$(VENV)/bin/pip install --quiet --disable-pip-version-check -r requirements.txt
	touch $@

fmu:
	$(CARGO) build --release --locked
	target/release/rotorblade-fmu --library $(LIB) --output $(FMU) --resources tests/data/blades=blades

# The C programs: tests/c/*.c (run by pytest) and examples/*.c, all against include/rotorblade.h.
C_LINK := -Ltarget/release -lrotorblade -Wl,-rpath,$(abspath target/release) -lm
CFLAGS_C := -std=c11 -Wall -Wextra -Werror -O2 -Iinclude

chost: fmu
	$(CC) $(CFLAGS_C) -o $(C_HOST) tests/c/host.c $(C_LINK)
	$(CC) $(CFLAGS_C) -o target/c_modes tests/c/modes.c $(C_LINK)
	$(CC) $(CFLAGS_C) -o target/c_campbell tests/c/campbell.c $(C_LINK)
	$(CC) $(CFLAGS_C) -o target/c_hover tests/c/hover.c $(C_LINK)
	$(CC) $(CFLAGS_C) -o target/c_blade_table tests/c/blade_table.c $(C_LINK)
	$(CC) $(CFLAGS_C) -o target/example_modal_analysis examples/modal_analysis.c $(C_LINK)

# The FMI 2.0 host in C (tests/c/fmi_host.c): dlopen()s the FMU's own binary from the
# extracted FMU in $(FMU_DIR), with the FMI 2 headers fmpy ships. pytest compares its tip.w
# series with fmpy's and runs its four-thread check; make valgrind runs it under memcheck.
FMU_DIR := target/fmu
FMI_HEADERS = $$($(PY) -c 'import fmpy, os; print(os.path.join(os.path.dirname(fmpy.__file__), "c-code"))')
fmihost: venv fmu
	$(CC) -std=c11 -Wall -Wextra -Werror -O2 -g -I"$(FMI_HEADERS)" -o target/fmi_host \
	    tests/c/fmi_host.c -ldl -lpthread -lm
	rm -rf $(FMU_DIR) && $(PY) -m zipfile -e $(FMU) $(FMU_DIR)

# make valgrind (not in make test: about 6 minutes; pytest runs a 100-cycle version): the C
# host under memcheck. 1000 instantiate/initialize/step/free cycles with the default
# parameters, every 10th also FMU state get/serialize/deserialize/set/free, a tunable change,
# an illegal call, reset and re-initialization; one 20 s run at 1 ms; four instances on four
# threads. Any memcheck error or definitely lost block fails it.
VALGRIND := valgrind -q --leak-check=full --errors-for-leak-kinds=definite --error-exitcode=1
valgrind: fmihost
	command -v valgrind >/dev/null || { apt-get update -qq && apt-get install -y -qq valgrind; }
	time $(VALGRIND) target/fmi_host $(FMU_DIR) cycles 1000 0 10
	time $(VALGRIND) target/fmi_host $(FMU_DIR) long 20 1e-3
	time $(VALGRIND) target/fmi_host $(FMU_DIR) threads 4 0.2

# The installable native C library: the rb_* API only, built without the `fmi` feature (no
# fmi2* exports to clash with an FMU in the same host), in its own target directory (the FMU
# binary target/release/librotorblade.so keeps the FMI exports), with a SONAME.
VERSION := $(shell sed -n 's/^version = "\(.*\)"/\1/p' Cargo.toml | head -n 1)
VERSION_MAJOR := $(word 1,$(subst ., ,$(VERSION)))
VERSION_MINOR := $(word 2,$(subst ., ,$(VERSION)))
# Before 1.0 a minor release may break the ABI (Cargo's rule), so 0.x keeps its minor.
SOVERSION := $(if $(filter 0,$(VERSION_MAJOR)),$(VERSION_MAJOR).$(VERSION_MINOR),$(VERSION_MAJOR))
CAPI_LIB := target/capi/release/librotorblade.so
capi:
	$(CARGO) rustc --release --locked --lib --no-default-features --target-dir target/capi \
	    --crate-type cdylib -- -C link-arg=-Wl,-soname,librotorblade.so.$(SOVERSION)
	ln -sf librotorblade.so target/capi/release/librotorblade.so.$(SOVERSION)  # runs from the build tree

# make install PREFIX=/opt/rotorblade: lib/librotorblade.so.$(VERSION) (+ .so.$(SOVERSION) and
# .so links), include/rotorblade.h, lib/pkgconfig/rotorblade.pc and
# lib/cmake/RotorBlade/RotorBlade{Config,ConfigVersion}.cmake (templates in packaging/).
PREFIX ?= /usr/local
SUBST = sed -e 's|@PREFIX@|$(abspath $(PREFIX))|g' -e 's|@VERSION@|$(VERSION)|g' \
	-e 's|@SOVERSION@|$(SOVERSION)|g' -e 's|@VERSION_MAJOR@|$(VERSION_MAJOR)|g' \
	-e 's|@VERSION_MINOR@|$(VERSION_MINOR)|g'
install: capi
	install -d $(DESTDIR)$(PREFIX)/lib/pkgconfig $(DESTDIR)$(PREFIX)/lib/cmake/RotorBlade \
	    $(DESTDIR)$(PREFIX)/include
	install -m 755 $(CAPI_LIB) $(DESTDIR)$(PREFIX)/lib/librotorblade.so.$(VERSION)
	ln -sf librotorblade.so.$(VERSION) $(DESTDIR)$(PREFIX)/lib/librotorblade.so.$(SOVERSION)
	ln -sf librotorblade.so.$(SOVERSION) $(DESTDIR)$(PREFIX)/lib/librotorblade.so
	install -m 644 include/rotorblade.h $(DESTDIR)$(PREFIX)/include/rotorblade.h
	$(SUBST) packaging/rotorblade.pc.in > $(DESTDIR)$(PREFIX)/lib/pkgconfig/rotorblade.pc
	for f in RotorBladeConfig RotorBladeConfigVersion; do \
	    $(SUBST) packaging/$$f.cmake.in > $(DESTDIR)$(PREFIX)/lib/cmake/RotorBlade/$$f.cmake || exit 1; done
	@echo "installed RotorBlade $(VERSION) under $(PREFIX)"

# System tools make test needs beyond the image: cmake (the installed-prefix CMake consumer),
# pkg-config, Debian's chromium (the documentation page in a headless browser) and valgrind
# (tests/python/test_valgrind.py's memcheck run). apt-get update runs once, only when something
# is missing.
TOOLS := cmake pkg-config chromium valgrind
tools:
	@missing=""; for t in $(TOOLS); do command -v $$t >/dev/null || missing="$$missing $$t"; done; \
	if [ -n "$$missing" ]; then \
	    echo "installing$$missing with apt-get"; \
	    apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq $$missing; fi

cargo-test:
	$(CARGO) test --release --locked

pytest: venv fmu chost fmihost capi tools
	$(PY) -m pytest tests/python -q -rs

test: cargo-test pytest

demo: venv fmu
	$(PY) scripts/demo.py $(FMU) --out out

header:
	RB_UPDATE_HEADER=1 $(CARGO) test --release --locked --test header

# docs/variables.md, generated from the variable table (checked fresh by tests/docs_fresh.rs).
docs:
	RB_UPDATE_DOCS=1 $(CARGO) test --release --locked --test docs_fresh

# make bench: bench/run.py prints one table and writes bench/results.json (git-ignored). It
# needs the FMU, the in-process Rust harness (src/bin/rotorblade-bench.rs, built with the FMU),
# the C host benchmark (tests/c/bench.c, on the time-domain C API), the trivial reference
# FMU (bench/trivial, built against the FMI 2 headers fmpy ships) and the FMI-path benchmark
# (bench/fmi_bench.c: the FMU binary through fmi2DoStep/fmi2GetReal), and the hand-written
# floor of the hover step's arithmetic (bench/floor.c), and of the forward-flight step's
# (bench/floor_flight.c, on the paper blade's modes that bench/flight_floor.py writes through
# the C API). See bench/README.md.
BENCH_DIR := target/bench
bench: venv fmu
	$(CC) $(CFLAGS_C) -o target/c_bench tests/c/bench.c $(C_LINK)
	rm -rf $(BENCH_DIR)
	mkdir -p $(BENCH_DIR)
	for v in "Trivial" "TrivialAny -DRB_ANY_GUID"; do set -- $$v; \
	  $(CC) -std=c11 -Wall -Wextra -Werror -Wno-unused-parameter -O2 -fPIC -shared $$2 \
	    -I"$$($(PY) -c 'import fmpy, os; print(os.path.join(os.path.dirname(fmpy.__file__), "c-code"))')" \
	    -o $(BENCH_DIR)/$$1.so bench/trivial/trivial.c || exit 1; done
	$(PY) bench/trivial/package.py $(BENCH_DIR) $(BENCH_DIR)/Trivial.so $(BENCH_DIR)/TrivialAny.so fmu/RotorBlade.fmu
	$(CC) -std=c11 -Wall -Wextra -Werror -O3 -o $(BENCH_DIR)/floor bench/floor.c -lm
	$(CC) -std=c11 -Wall -Wextra -Werror -O3 -mavx2 -mfma -o $(BENCH_DIR)/floor_avx2 bench/floor.c -lm
	$(CC) -std=c11 -Wall -Wextra -Werror -O3 -o $(BENCH_DIR)/floor_flight bench/floor_flight.c -lm
	$(CC) -std=c11 -Wall -Wextra -Werror -O3 -mavx2 -mfma -o $(BENCH_DIR)/floor_flight_avx2 \
	    bench/floor_flight.c -lm
	$(PY) bench/flight_floor.py $(LIB) $(BENCH_DIR)/floor_flight.dat
	$(CC) -std=c11 -Wall -Wextra -Werror -O2 -I"$(FMI_HEADERS)" -o $(BENCH_DIR)/fmi_bench \
	    bench/fmi_bench.c -ldl -lm
	$(CC) -std=c11 -Wall -Wextra -Werror -O2 \
	    -I"$$($(PY) -c 'import fmpy, os; print(os.path.join(os.path.dirname(fmpy.__file__), "c-code"))')" \
	    -o $(BENCH_DIR)/fmi_getreal_bench bench/fmi_getreal_bench.c -ldl
	$(PY) bench/run.py --out bench/results.json

# make fuzz: cargo-fuzz (libFuzzer) on the state deserializer, the layup, airfoil and blade-file parsers
# and random FMI call sequences, FUZZ_SECONDS each. cargo-fuzz needs nightly features:
# RUSTC_BOOTSTRAP=1 lets the machine's stable toolchain build them. A crash input is copied to
# fuzz/regressions/<target>/, which tests/fuzz_regressions.rs replays in `make test`.
FUZZ_SECONDS ?= 60
FUZZ_TARGETS := state_deserialize layup_parse airfoil_parse fmi_sequence blade_parse
fuzz:
	command -v cargo-fuzz >/dev/null || $(CARGO) install cargo-fuzz --locked
	cd fuzz && for t in $(FUZZ_TARGETS); do \
	    mkdir -p corpus/$$t regressions/$$t; \
	    RUSTC_BOOTSTRAP=1 $(CARGO) fuzz run -O $$t corpus/$$t -- -max_total_time=$(FUZZ_SECONDS) -max_len=512 \
	        || { cp artifacts/$$t/crash-* regressions/$$t/ 2>/dev/null; exit 1; }; \
	done

clean:
	rm -rf target $(VENV) fmu/*.fmu out
