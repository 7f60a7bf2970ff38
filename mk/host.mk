# Host programs (one process each) and the unit tests. Included by Makefile.
BIN := $(BUILD)/bin

ROBOT_SRC := $(wildcard firmware/port/host/*.c) firmware/port/robot_loop.c
$(BIN)/robot: $(call OBJ,$(ROBOT_SRC)) $(HOST_LIBS)
$(BIN)/arena: $(call OBJ,sim/arena/main.c) $(HOST_LIBS)
$(BIN)/cc: $(call OBJ,$(wildcard host/cc/*.c)) $(HOST_LIBS)
$(BIN)/scenario-check: $(call OBJ,tools/scenario_check.c) $(HOST_LIBS)
$(BIN)/bench-physics: $(call OBJ,tools/bench_physics.c) $(HOST_LIBS)
$(BIN)/%:
	@mkdir -p $(dir $@)
	$(CC) $(filter %.o,$^) $(HOST_LIBS) $(HOST_LDLIBS) -o $@

HOST_BINS := $(BIN)/robot $(BIN)/arena $(BIN)/cc $(BIN)/scenario-check

# ---- unit tests: tests/unit/test_<module>.c, one executable each ----
UNIT_SRC  := $(sort $(wildcard tests/unit/test_*.c))
UNIT_BINS := $(patsubst tests/unit/%.c,$(BUILD)/test/%,$(UNIT_SRC))
$(BUILD)/test/%: $(BUILD)/obj/tests/unit/%.o $(HOST_LIBS)
	@mkdir -p $(dir $@)
	$(CC) $< $(HOST_LIBS) $(HOST_LDLIBS) -lcmocka -o $@
