# ESP8266 firmware build (Debian's gcc-xtensa-lx106 and picolibc, no vendor
# SDK). Included by the top-level Makefile, which defines BUILD, CORE_SRC and
# ROBOT_ID; the radio hash constants come from mk/avr.mk's ftb_hashes.h.
#
#   make firmware TARGET=esp8266 [ROBOT_ID=n]   build/esp8266/robot.elf and its size
#
# It proves that the portable core and the shell compile and link for the
# lx106 with the chip's memory map (firmware/port/esp8266/esp8266.ld); the
# same core rules as the AVR build are checked on its objects. The image is
# not run here (no emulator of the chip is packaged): flash it with
# esptool.py elf2image / write_flash (firmware/port/esp8266/README.md).

ESP_CC   := xtensa-lx106-elf-gcc
ESP_SIZE := xtensa-lx106-elf-size
ESP_NM   := xtensa-lx106-elf-nm
ESP_DIR  := $(BUILD)/esp8266
ESP_SPECS := /usr/lib/xtensa-lx106-elf/picolibc.specs
# flash of a 4 MB module usable for code here (esp8266.ld irom), and the
# 80 KB of DRAM the image may fill [bytes]
ESP_IROM_MAX := 786432
ESP_DRAM_MAX := 81920
ESP_CFLAGS = --specs=$(ESP_SPECS) -mlongcalls -Os -std=c99 -ffunction-sections -fdata-sections \
             -DESP_ROBOT_ID=$(ROBOT_ID) -DNEIGH_MAX=8 -DROBOT_RADIO_RX_MAX=4 -DROBOT_MAX_RANGES=4 \
             -Ifirmware/core -Ifirmware/hal -Ifirmware/shell -Iproto -Ifirmware/port/avr -isystem $(AVR_INC) \
             -Wall -Wextra -Werror
ESP_LDFLAGS = --specs=$(ESP_SPECS) -nostartfiles -T firmware/port/esp8266/esp8266.ld -Wl,--gc-sections \
              -Wl,-Map,$(ESP_DIR)/robot.map
ESP_SRC  := $(CORE_SRC) $(wildcard firmware/shell/*.c) proto/avr_frame.c \
            $(wildcard firmware/port/esp8266/*.c) firmware/port/esp8266/rom_thunks.S
ESP_OBJ  := $(patsubst %.S,$(ESP_DIR)/obj/%.o,$(patsubst %.c,$(ESP_DIR)/obj/%.o,$(ESP_SRC)))

.PHONY: esp8266-firmware esp8266-ok
esp8266-ok:
	@command -v $(ESP_CC) >/dev/null && test -f $(ESP_SPECS) || { echo "firmware: $(ESP_CC) or picolibc \
	not found (tools/launch/deps.sh installs gcc-xtensa-lx106 picolibc-xtensa-lx106-elf)" >&2; exit 2; }

esp8266-firmware: $(DEPS_STAMP) esp8266-ok
	@$(MAKE) --no-print-directory $(ESP_DIR)/robot.elf
	@$(ESP_SIZE) -A $(ESP_DIR)/robot.elf | awk '$$1 ~ /^\.(text|irom0\.text|data|bss)$$/'
	@$(ESP_SIZE) -A $(ESP_DIR)/robot.elf | awk -v I=$(ESP_IROM_MAX) -v D=$(ESP_DRAM_MAX) \
	  '$$1==".text"{t=$$2} $$1==".irom0.text"{r=$$2} $$1==".data"{d=$$2} $$1==".bss"{b=$$2} END{ \
	   printf "esp8266 (lx106): flash %d B (IRAM %d + IROM %d + data %d; IROM %.1f %% of %d), RAM %d / %d B (%.1f %%; data %d + bss %d)\n", \
	          t+r+d, t, r, d, 100*r/I, I, d+b, D, 100*(d+b)/D, d, b; if (r > I || d+b > D) exit 1 }'

# the objects are checked for the core's rules, as on the AVR (mk/avr.mk)
$(ESP_DIR)/robot.elf: $(ESP_OBJ) firmware/port/esp8266/esp8266.ld
	@bad=0; for o in $(filter $(ESP_DIR)/obj/firmware/core/%,$(ESP_OBJ)); do \
	  for s in $$($(ESP_NM) -u $$o | awk '{print $$NF}'); do \
	    case " $(AVR_FORBIDDEN) " in *" $$s "*) echo "firmware: $$o references '$$s'" >&2; bad=1;; esac; done; \
	done; test $$bad = 0
	$(ESP_CC) $(ESP_LDFLAGS) $(ESP_OBJ) -Wl,--start-group -lm -lc -lgcc -Wl,--end-group -o $@

$(ESP_DIR)/obj/%.o: %.c $(AVR_HASHES_H)
	@mkdir -p $(dir $@)
	$(ESP_CC) $(ESP_CFLAGS) -MMD -MP -c $< -o $@
$(ESP_DIR)/obj/%.o: %.S
	@mkdir -p $(dir $@)
	$(ESP_CC) -c $< -o $@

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
