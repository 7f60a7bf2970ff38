# Host programs (one process each) and the unit tests. Included by Makefile.
BIN := $(BUILD)/bin

SHELL_SRC := $(wildcard firmware/shell/*.c)
ROBOT_SRC := $(wildcard host/robot/*.c) $(SHELL_SRC)
$(BIN)/robot: $(call OBJ,$(ROBOT_SRC)) $(HOST_LIBS)
$(BIN)/arena: $(call OBJ,sim/arena/main.c) $(HOST_LIBS)
$(BIN)/cc: $(call OBJ,$(wildcard host/cc/*.c)) $(HOST_LIBS)
# the in-process batch runner: the arena (libsim), the command center and the
# host robots without their processes' main.c, on one transport (sim/batch)
BATCH_SRC := sim/batch/main.c $(filter-out host/cc/main.c,$(wildcard host/cc/*.c)) \
             $(filter-out %/main.c,$(ROBOT_SRC))
$(call OBJ,sim/batch/main.c): HOST_CFLAGS += -Ihost/cc -Ihost/robot
$(BIN)/batch: $(call OBJ,$(BATCH_SRC)) $(HOST_LIBS)
$(BIN)/scenario-check: $(call OBJ,tools/launch/scenario_check.c tools/launch/scenario_json.c) $(HOST_LIBS)
$(BIN)/robot-profile: $(call OBJ,tools/launch/robot_profile_main.c host/robot/robot_cfg_host.c) $(HOST_LIBS)
$(BIN)/bench-physics: $(call OBJ,tools/bench/bench_physics.c) $(HOST_LIBS)
$(BIN)/bench-planner: $(call OBJ,tools/bench/bench_planner.c) $(HOST_LIBS)
$(BIN)/bench-kinematic: $(call OBJ,tools/bench/bench_kinematic.c) $(HOST_LIBS)
$(BIN)/formation-cmd: $(call OBJ,tools/launch/formation_cmd.c) $(HOST_LIBS)
$(BIN)/bench-auth: $(call OBJ,tools/bench/bench_auth.c) $(HOST_LIBS)
$(BIN)/%:
	@mkdir -p $(dir $@)
	$(CC) $(filter %.o,$^) $(HOST_LIBS) $(HOST_LDLIBS) -o $@

# LD_PRELOAD shim that keeps lcm-logger from dropping messages (see the file)
$(BUILD)/lib/liblogger_unbounded.so: common/shim/logger_unbounded.c
	@mkdir -p $(dir $@)
	$(CC) -std=c99 -Wall -Wextra -Werror -O2 -shared -fPIC $< -o $@ -ldl -llcm

HOST_BINS := $(BIN)/robot $(BIN)/arena $(BIN)/cc $(BIN)/batch $(BIN)/scenario-check $(BIN)/robot-profile \
             $(BIN)/formation-cmd $(BUILD)/lib/liblogger_unbounded.so

# ---- unit tests: tests/unit/test_<module>.c, one executable each ----
UNIT_SRC  := $(sort $(wildcard tests/unit/test_*.c))
UNIT_BINS := $(patsubst tests/unit/%.c,$(BUILD)/test/%,$(UNIT_SRC))
# tests of the ports link the port's objects too (with their own fake HAL)
$(BUILD)/test/test_robot_loop: $(call OBJ,$(SHELL_SRC))
$(BUILD)/test/test_hal_host: $(call OBJ,host/robot/hal_host.c)
# test_robot_profile compares robot-profile's header with the host robot's configuration
$(BUILD)/gen/test_profile_r02.h: $(BIN)/robot-profile scenarios/paper000_track.yaml
	@mkdir -p $(dir $@)
	$(BIN)/robot-profile scenarios/paper000_track.yaml --id 2 --header $@ >/dev/null
$(call OBJ,tests/unit/test_robot_profile.c): $(BUILD)/gen/test_profile_r02.h
$(BUILD)/test/test_robot_profile: $(call OBJ,host/robot/robot_cfg_host.c)
$(BUILD)/test/%: $(BUILD)/obj/tests/unit/%.o $(HOST_LIBS)
	@mkdir -p $(dir $@)
	$(CC) $(filter %.o,$^) $(HOST_LIBS) $(HOST_LDLIBS) -lcmocka -o $@
