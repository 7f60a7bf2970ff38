# Scale and speed (issue 13): the bare lockstep protocol's benchmark program
# and make bench-scale (tools/bench/bench_scale.py). Included by Makefile.
$(BIN)/bench-lockstep: $(call OBJ,tools/bench/bench_lockstep.c) $(HOST_LIBS)
HOST_BINS += $(BIN)/bench-lockstep

.PHONY: bench-scale
bench-scale: build $(VENV)/.ok $(BIN)/bench-physics ## realtime factor against robot count (1..200): in one process (batch), both process layouts, the bare protocol; issue 26's batch goals; EXP=all: every make exp-* timed beside its goal; scale.png in runs/<time>-bench-scale/ (DOCS_IMG=1: docs/img)
	@nice $(VENV)/bin/python tools/bench/bench_scale.py $(if $(EXP),--experiments $(EXP))
