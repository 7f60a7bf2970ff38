# ESP8266 firmware build (Debian's gcc-xtensa-lx106 and picolibc, no vendor
# SDK). Included by the top-level Makefile, which defines BUILD, CORE_SRC and
# ROBOT_ID; the radio messages' code is proto/msggen.py's (build/proto).
#
#   make firmware TARGET=esp8266 [ROBOT_ID=n]   build/esp8266/robot.elf, its size, and
#        build/esp8266/robot.bin, the flashable image (esptool.py write_flash 0x0 robot.bin)
#
# It proves that the portable core and the shell compile and link for the
# lx106 with the chip's memory map (firmware/port/esp8266/esp8266.ld); the
# same core rules as the AVR build are checked on its objects. The image is
# not run here (no emulator of the chip is packaged). esptool (PyPI, in
# build/venv: tools/requirements.txt) makes the flash image from the ELF:
# elf2image (version 1: IRAM + DRAM at flash 0x0, IROM at 0x10000, as
# esp8266.ld links it), the two parts merged into one robot.bin to write at
# 0x0 (firmware/port/esp8266/README.md).

ESP_CC   := xtensa-lx106-elf-gcc
ESP_SIZE := xtensa-lx106-elf-size
ESP_NM   := xtensa-lx106-elf-nm
ESP_DIR  := $(BUILD)/esp8266
ESP_SPECS := /usr/lib/xtensa-lx106-elf/picolibc.specs
# flash of a 4 MB module usable for code here (esp8266.ld irom), and the
# 80 KB of DRAM the image may fill [bytes]
ESP_IROM_MAX := 786432
ESP_DRAM_MAX := 81920
# the image's controller modes (docs/modes.md): ROBOT_MODES=..., default every one
ESP_MODES := $(call modes_words,$(if $(filter undefined,$(origin ROBOT_MODES)),$(MODES_ALL),$(ROBOT_MODES)))
ESP_CFLAGS = --specs=$(ESP_SPECS) -mlongcalls -Os -std=c99 -ffunction-sections -fdata-sections \
             -DESP_ROBOT_ID=$(ROBOT_ID) -DNEIGH_MAX=8 -DROBOT_RADIO_RX_MAX=4 -DROBOT_MAX_RANGES=4 $(call modes_d,$(ESP_MODES)) \
             -Ifirmware/core -Ifirmware/hal -Ifirmware/shell -Iproto -I$(BUILD)/proto -Ifirmware/port/avr -isystem $(AVR_INC) \
             -Wall -Wextra -Werror
ESP_LDFLAGS = --specs=$(ESP_SPECS) -nostartfiles -T firmware/port/esp8266/esp8266.ld -Wl,--gc-sections \
              -Wl,-Map,$(ESP_DIR)/robot.map
ESP_SRC  := $(CORE_BASE_SRC) $(call modes_src,$(ESP_MODES)) $(wildcard firmware/shell/*.c) proto/avr_frame.c proto/msg.c \
            $(wildcard firmware/port/esp8266/*.c) firmware/port/esp8266/rom_thunks.S
ESP_OBJ  := $(patsubst %.S,$(ESP_DIR)/obj/%.o,$(patsubst %.c,$(ESP_DIR)/obj/%.o,$(ESP_SRC)))

.PHONY: esp8266-firmware esp8266-ok
esp8266-ok:
	@command -v $(ESP_CC) >/dev/null && test -f $(ESP_SPECS) || { echo "firmware: $(ESP_CC) or picolibc \
	not found (tools/launch/deps.sh installs gcc-xtensa-lx106 picolibc-xtensa-lx106-elf)" >&2; exit 2; }

ESPTOOL := $(VENV)/bin/esptool.py
esp8266-firmware: $(DEPS_STAMP) esp8266-ok $(VENV)/.ok
	@test -z "$(call modes_bad,$(ESP_MODES))" || { echo "firmware: ROBOT_MODES: no mode '$(call modes_bad,$(ESP_MODES))' (firmware/core/modes/mode_<name>.c); modes: $(MODES_ALL)" >&2; exit 2; }
	@$(MAKE) --no-print-directory $(ESP_DIR)/robot.elf $(ESP_DIR)/robot.bin
	@$(ESP_SIZE) -A $(ESP_DIR)/robot.elf | awk '$$1 ~ /^\.(text|irom0\.text|data|bss)$$/'
	@$(ESP_SIZE) -A $(ESP_DIR)/robot.elf | awk -v I=$(ESP_IROM_MAX) -v D=$(ESP_DRAM_MAX) \
	  '$$1==".text"{t=$$2} $$1==".irom0.text"{r=$$2} $$1==".data"{d=$$2} $$1==".bss"{b=$$2} END{ \
	   printf "esp8266 (lx106): flash %d B (IRAM %d + IROM %d + data %d; IROM %.1f %% of %d), RAM %d / %d B (%.1f %%; data %d + bss %d)\n", \
	          t+r+d, t, r, d, 100*r/I, I, d+b, D, 100*(d+b)/D, d, b; if (r > I || d+b > D) exit 1 }'
	@echo "image: $(ESP_DIR)/robot.bin  $$(stat -c %s $(ESP_DIR)/robot.bin) B to write at 0x0 (esptool.py --port /dev/ttyUSB0 write_flash 0x0 $(ESP_DIR)/robot.bin)"

# the objects are checked for the core's rules, as on the AVR (mk/avr.mk)
$(ESP_DIR)/robot.elf: $(ESP_OBJ) firmware/port/esp8266/esp8266.ld
	@bad=0; for o in $(filter $(ESP_DIR)/obj/firmware/core/%,$(ESP_OBJ)); do \
	  for s in $$($(ESP_NM) -u $$o | awk '{print $$NF}'); do \
	    case " $(AVR_FORBIDDEN) " in *" $$s "*) echo "firmware: $$o references '$$s'" >&2; bad=1;; esac; done; \
	done; test $$bad = 0
	$(AVR_SAY)echo "  link     $@"
	$(Q)$(ESP_CC) $(ESP_LDFLAGS) $(ESP_OBJ) -Wl,--start-group -lm -lc -lgcc -Wl,--end-group -o $@

# PROFILE=<scenario or robot model file> (mk/avr.mk): the robot of the image,
# as robot-profile's header; none: firmware/core/robot_profile.h as it is.
# Rewritten only when it changes, so main_esp8266.o rebuilds exactly then.
ESP_PROFILE_H := $(ESP_DIR)/robot_profile.h
$(ESP_PROFILE_H): avr-flags-check $(PROFILE) $(if $(PROFILE),$(BIN)/robot-profile)
	@mkdir -p $(dir $@)
	$(Q)$(if $(PROFILE),$(BIN)/robot-profile $(PROFILE) --header $@.new >/dev/null,echo "/* no PROFILE: the default robot of firmware/core/robot_profile.h */" > $@.new)
	@if cmp -s $@.new $@; then rm $@.new; else mv $@.new $@; fi
$(ESP_DIR)/obj/firmware/port/esp8266/main_esp8266.o: $(ESP_PROFILE_H)
$(ESP_DIR)/obj/firmware/port/esp8266/main_esp8266.o: ESP_CFLAGS += -include $(ESP_PROFILE_H)

# the flashable image: elf2image's two parts (0x00000: IRAM + DRAM, 0x10000: IROM) in one file
$(ESP_DIR)/robot.bin: $(ESP_DIR)/robot.elf $(VENV)/.ok
	@echo "  esptool  elf2image, merge_bin -> $@"
	$(Q)$(ESPTOOL) --chip esp8266 elf2image --version 1 -o $(ESP_DIR)/robot- $< >/dev/null
	$(Q)$(ESPTOOL) --chip esp8266 merge_bin -o $@ 0x0 $(ESP_DIR)/robot-0x00000.bin 0x10000 $(ESP_DIR)/robot-0x10000.bin >/dev/null

$(ESP_DIR)/obj/%.o: %.c $(AVR_HASHES_H)
	@mkdir -p $(dir $@)
	$(AVR_SAY)echo "  xtensa   $<"
	$(Q)$(ESP_CC) $(ESP_CFLAGS) -MMD -MP -c $< -o $@
$(ESP_DIR)/obj/%.o: %.S
	@mkdir -p $(dir $@)
	$(AVR_SAY)echo "  xtensa   $<"
	$(Q)$(ESP_CC) -c $< -o $@

-include $(shell find $(ESP_DIR) -name '*.d' 2>/dev/null)

# ---- the ESP8266 relay (paper 003's Wi-Fi link, docs/mqtt.md) ----
#   make relay-esp8266 [ROBOT_ID=n]   build/esp8266/relay/relay.o
# The relay's core (firmware/relay/relay.c) and its ESP8266 main
# (firmware/relay/esp8266/relay_esp8266.c) compiled for the lx106 and linked
# into one relocatable object; the vendor SDK is not packaged, so its calls
# (firmware/relay/esp8266/relay_sdk.h: sdk_*) stay undefined, and the
# target fails if anything else is (libc's memcpy / memset and libgcc's
# division helpers aside). docs/hardware.md says which SDK call goes where.
RELAY_ESP_DIR := $(ESP_DIR)/relay
RELAY_ESP_SRC := firmware/relay/relay.c firmware/relay/esp8266/relay_esp8266.c proto/frame_check.c \
                 proto/avr_frame.c proto/msg.c
RELAY_ESP_OBJ := $(patsubst %.c,$(RELAY_ESP_DIR)/obj/%.o,$(RELAY_ESP_SRC))
RELAY_ESP_CFLAGS = --specs=$(ESP_SPECS) -mlongcalls -Os -std=c99 -ffunction-sections -fdata-sections \
                   -DRELAY_ID=$(ROBOT_ID) -DAVR_FRAME_MAX_PAYLOAD=255 -Wno-type-limits \
                   -Ifirmware/core -Ifirmware/hal -Iproto -Ifirmware/relay -Ifirmware/relay/esp8266 -I$(BUILD)/proto \
                   -Wall -Wextra -Werror
$(RELAY_ESP_DIR)/obj/%.o: %.c $(LCM_STAMP)
	@mkdir -p $(dir $@)
	$(ESP_CC) $(RELAY_ESP_CFLAGS) -MMD -MP -c $< -o $@
$(RELAY_ESP_DIR)/relay.o: $(RELAY_ESP_OBJ)
	xtensa-lx106-elf-ld -r $^ -o $@

.PHONY: relay-esp8266
relay-esp8266: $(DEPS_STAMP) esp8266-ok ## the ESP8266 relay (firmware/relay) for the lx106, the SDK's calls left undefined
	@$(MAKE) --no-print-directory $(RELAY_ESP_DIR)/relay.o
	@undef=$$($(ESP_NM) -u $(RELAY_ESP_DIR)/relay.o | awk '{print $$NF}'); \
	 other=$$(echo "$$undef" | grep -v -E '^(sdk_[a-z_]+|memcpy|memset|__u?(div|mod)si3)$$' || true); \
	 if [ -n "$$other" ]; then echo "relay-esp8266: undefined beyond the SDK's calls: $$other" >&2; exit 1; fi; \
	 $(ESP_SIZE) -A $(RELAY_ESP_DIR)/relay.o | awk '$$1 ~ /^\.(text|literal|rodata|data|bss)/ {s[substr($$1,2,index(substr($$1,2)".",".")-1)] += $$2} \
	   END {printf "relay-esp8266 R%02d (lx106): code %d B, read-only data %d B, RAM %d B (data %d + bss %d); ", \
	        $(ROBOT_ID), s["text"] + s["literal"], s["rodata"], s["data"] + s["bss"], s["data"], s["bss"]}'; \
	 echo "left to the SDK: $$(echo "$$undef" | grep '^sdk_' | tr '\n' ' ')"
