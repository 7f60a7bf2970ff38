# Fuzz targets (tests/fuzz): every parser of outside bytes, with ASan and
# UBSan, driven by tests/fuzz/driver.c (gcc; no libFuzzer needed).
#   make fuzz [FUZZ_RUNS=N]     N mutated inputs per target (default 20000)
# `make test` runs them with FUZZ_SMOKE_RUNS each.
FUZZ_DIR   := $(BUILD)/fuzz
FUZZ_RUNS  ?= 20000
FUZZ_SMOKE_RUNS ?= 3000
FUZZ_CFLAGS := -std=c99 -O1 -g -D_DEFAULT_SOURCE -fsanitize=address,undefined -fno-sanitize-recover=all \
               -Wall -Wextra -Werror -Wno-format-truncation \
               -Ifirmware/core -Ifirmware/hal -Ifirmware/shell -Iproto -Ifirmware/port/avr -Icommon \
               -I$(BUILD)/lcmtypes/c -I$(BUILD)/proto -I$(BUILD)/gen
FUZZ_LCM_C := $(LCM_C)
FUZZ_CORE  := $(CORE_SRC) $(PROTO_SRC)

FUZZ_LOADER_SRC := $(filter-out common/participant.c common/bus_filter.c common/transport.c common/bus_auth.c,$(COMMON_SRC))   # the LCM-free part of common/
$(FUZZ_DIR)/fuzz_scenario: tests/fuzz/fuzz_scenario.c tests/fuzz/driver.c $(FUZZ_LOADER_SRC) $(FUZZ_CORE) $(LCM_STAMP) $(BOARD_LIST_H)
	@mkdir -p $(dir $@)
	$(CC) $(FUZZ_CFLAGS) $(filter %.c,$^) -lyaml -lm -o $@
$(FUZZ_DIR)/fuzz_radio: tests/fuzz/fuzz_radio.c tests/fuzz/driver.c $(SHELL_SRC) $(FUZZ_CORE) $(LCM_STAMP)
	@mkdir -p $(dir $@)
	$(CC) $(FUZZ_CFLAGS) $(filter %.c,$^) $(FUZZ_LCM_C) -w -llcm -lm -o $@
$(FUZZ_DIR)/fuzz_sim_tick: tests/fuzz/fuzz_sim_tick.c tests/fuzz/driver.c host/robot/hal_host.c common/participant.c common/radio_channel.c common/bus.c common/bus_filter.c common/transport.c common/bus_auth.c $(FUZZ_CORE) $(LCM_STAMP)
	@mkdir -p $(dir $@)
	$(CC) $(FUZZ_CFLAGS) -Ihost/robot $(filter %.c,$^) $(FUZZ_LCM_C) -w -llcm -lsodium -lm -o $@
$(FUZZ_DIR)/fuzz_avr_frame: tests/fuzz/fuzz_avr_frame.c tests/fuzz/driver.c proto/avr_frame.c $(LCM_STAMP)
	@mkdir -p $(dir $@)
	$(CC) $(FUZZ_CFLAGS) $(filter %.c,$^) -o $@
# the command center's bus handlers (host/cc), on the in-process transport (common/transport.h)
FUZZ_CC_SRC := $(filter-out host/cc/main.c,$(wildcard host/cc/*.c))
$(FUZZ_DIR)/fuzz_cc: tests/fuzz/fuzz_cc.c tests/fuzz/driver.c $(FUZZ_CC_SRC) $(COMMON_SRC) $(PROTO_SRC) $(PLANNER_SRC) $(FUZZ_CORE) \
                     $(LCM_STAMP) $(BOARD_LIST_H)
	@mkdir -p $(dir $@)
	$(CC) $(FUZZ_CFLAGS) -Ihost/cc -Ihost/planner $(filter %.c,$^) $(LCM_C) -w -llcm -lsodium -lyaml -lm -o $@
$(FUZZ_DIR)/seeds/relay.bin: tests/fuzz/relay_seed.py $(LCM_STAMP)
	@mkdir -p $(dir $@)
	python3 tests/fuzz/relay_seed.py $(BUILD)/lcmtypes/python > $@
$(FUZZ_DIR)/seeds/cc.bin:
	@mkdir -p $(dir $@)
	python3 -c "import sys; sys.stdout.buffer.write(bytes(range(256)) + bytes([0x81, 40] + [0]*40 + [0x80, 8, 1] + [0]*7))" > $@

$(FUZZ_DIR)/seeds/.ok: tests/fuzz/make_seeds.c proto/avr_frame.c $(LCM_STAMP)
	@mkdir -p $(dir $@)
	$(CC) -std=c99 -O1 -Iproto -I$(BUILD)/proto -Ifirmware/port/avr -Ifirmware/shell -Ifirmware/core -I$(BUILD)/lcmtypes/c tests/fuzz/make_seeds.c \
	    proto/avr_frame.c $(FUZZ_LCM_C) -w -llcm -o $(FUZZ_DIR)/make_seeds
	$(FUZZ_DIR)/make_seeds $(dir $@)
	@touch $@

# the ESP8266 relay's frame handling (firmware/relay), its checks from the generated decoders
$(FUZZ_DIR)/fuzz_relay: tests/fuzz/fuzz_relay.c tests/fuzz/driver.c firmware/relay/relay.c proto/frame_check.c \
                        proto/avr_frame.c proto/msg.c $(LCM_STAMP)
	@mkdir -p $(dir $@)
	$(CC) $(FUZZ_CFLAGS) -Ifirmware/relay -I$(BUILD)/proto -DAVR_FRAME_MAX_PAYLOAD=255 -Wno-type-limits $(filter %.c,$^) -o $@

# the signature check of every received message (common/bus_auth.c)
$(FUZZ_DIR)/fuzz_bus_auth: tests/fuzz/fuzz_bus_auth.c tests/fuzz/driver.c common/bus_auth.c
	@mkdir -p $(dir $@)
	$(CC) $(FUZZ_CFLAGS) $^ -llcm -lsodium -o $@

FUZZ_BINS := $(FUZZ_DIR)/fuzz_relay $(FUZZ_DIR)/fuzz_scenario $(FUZZ_DIR)/fuzz_radio $(FUZZ_DIR)/fuzz_sim_tick \
             $(FUZZ_DIR)/fuzz_avr_frame $(FUZZ_DIR)/fuzz_cc $(FUZZ_DIR)/fuzz_bus_auth

# the arena's handlers of SIM_ACK_* and RADIO_R* (sim/arena/acks.c, medium.c), on ODE;
# it links the whole arena library, so every generated type
$(FUZZ_DIR)/fuzz_arena: tests/fuzz/fuzz_arena.c tests/fuzz/driver.c $(SIMLIB_SRC) $(COMMON_SRC) $(PROTO_SRC) $(FUZZ_CORE) $(LCM_STAMP)
	@mkdir -p $(dir $@)
	$(CC) $(FUZZ_CFLAGS) -Isim/arena $(filter %.c,$^) $(LCM_C) -w -lode -llcm -lsodium -lyaml -lm -o $@
FUZZ_BINS += $(FUZZ_DIR)/fuzz_arena
# the generated message code against lcm-gen's (tests/fuzz/fuzz_msg.c)
$(FUZZ_DIR)/fuzz_msg: tests/fuzz/fuzz_msg.c tests/fuzz/driver.c $(PROTO_SRC) $(LCM_STAMP)
	@mkdir -p $(dir $@)
	$(CC) $(FUZZ_CFLAGS) $(filter %.c,$^) $(FUZZ_LCM_C) -w -llcm -o $@
FUZZ_BINS += $(FUZZ_DIR)/fuzz_msg
# a seed per type: the type's byte, then a message (SIM_TICK: the tick seed)
$(FUZZ_DIR)/seeds/msg.bin: $(FUZZ_DIR)/seeds/.ok
	{ printf '\005'; cat $(FUZZ_DIR)/seeds/sim_tick.bin; } > $@
	{ printf '\004'; cat $(FUZZ_DIR)/seeds/radio.bin $(FUZZ_DIR)/seeds/radio.bin; } > $(FUZZ_DIR)/seeds/msg_long.bin
define fuzz_run
	$(FUZZ_DIR)/fuzz_scenario $(1) scenarios/*.yaml tests/integration/scenarios/*.yaml tests/integration/bad/*.yaml
	$(FUZZ_DIR)/fuzz_radio $(1) $(FUZZ_DIR)/seeds/radio.bin
	$(FUZZ_DIR)/fuzz_sim_tick $(1) $(FUZZ_DIR)/seeds/sim_tick.bin $(FUZZ_DIR)/seeds/task.bin
	$(FUZZ_DIR)/fuzz_avr_frame $(1) $(FUZZ_DIR)/seeds/frame.bin
	$(FUZZ_DIR)/fuzz_relay $(1) $(FUZZ_DIR)/seeds/frame.bin $(FUZZ_DIR)/seeds/relay.bin
	$(FUZZ_DIR)/fuzz_msg $(1) $(FUZZ_DIR)/seeds/msg.bin $(FUZZ_DIR)/seeds/msg_long.bin $(FUZZ_DIR)/seeds/task.bin
	$(FUZZ_DIR)/fuzz_cc $(1) $(FUZZ_DIR)/seeds/cc.bin
	$(FUZZ_DIR)/fuzz_bus_auth $(1) $(FUZZ_DIR)/seeds/sim_tick.bin $(FUZZ_DIR)/seeds/task.bin
	python3 tests/fuzz/fuzz_viewer_request.py $(1)
	$(FUZZ_DIR)/fuzz_arena $(1) $(FUZZ_DIR)/seeds/radio.bin tests/integration/scenarios/radio.yaml
endef

.PHONY: fuzz fuzz-smoke
fuzz: $(DEPS_STAMP) $(FUZZ_BINS) $(FUZZ_DIR)/seeds/.ok $(FUZZ_DIR)/seeds/cc.bin $(FUZZ_DIR)/seeds/relay.bin $(FUZZ_DIR)/seeds/msg.bin ## fuzz every parser of outside bytes (ASan+UBSan), FUZZ_RUNS each
	$(call fuzz_run,$(FUZZ_RUNS))
fuzz-smoke: $(FUZZ_BINS) $(FUZZ_DIR)/seeds/.ok $(FUZZ_DIR)/seeds/cc.bin $(FUZZ_DIR)/seeds/relay.bin $(FUZZ_DIR)/seeds/msg.bin
	@$(call fuzz_run,$(FUZZ_SMOKE_RUNS))
