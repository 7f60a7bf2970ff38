# ATmega firmware build (avr-gcc, avr-libc). Included by the top-level Makefile,
# which defines BUILD, LCM_STAMP and CORE_SRC.
#
#   make firmware [BOARD=<board>] [TARGET=<chip>] [ROBOT_ID=n] [V=1]
#        build/avr/<board>/r<n>/robot.elf, .hex, sizes and the budget
#   make firmware-check     every board, the budgets, the images in simavr
#   make new-board NAME=<name> MCU=<chip>   a board file to fill in
#
# The board registry is boards/: boards/chips.h, one row per chip (the one
# list of chips: -mmcu, flash, RAM, timers, interrupts and USARTs with their
# pins, avrdude's part), and one header per board, boards/<board>.h (its
# chip, clock, PWM timer and channels, direction pins, encoder interrupts,
# kind and edge, USART, tick timer, fuses). This file reads the chip rows
# with mk/chips.awk and a board's BOARD_MCU, BOARD_F_CPU and BOARD_FUSES
# lines; board-check (tools/launch/board_check.c) checks the board against
# its chip and writes build/avr/<board>/board.h, which the C code includes
# (AVR_BOARD_H). Objects are built per board (build/avr/<board>/obj/), the
# robot number and periods only into main_avr.o and the image
# (build/avr/<board>/r<n>/).
#
# The build proves the firmware rules of docs/architecture.md section 5: it
# fails if a firmware/core object references the heap, stdio or OS calls, or
# has mutable static data (.data/.bss/common symbols).

AVR_CHIPS   := $(shell awk -v field=1 -f mk/chips.awk boards/chips.h)
AVR_BOARDS  := $(sort $(filter-out chips,$(patsubst boards/%.h,%,$(wildcard boards/*.h))))
# field n of chip $(1)'s row (mk/chips.awk): 2 mmcu, 3 simavr, 4 flash, 5 RAM, 7 part, 8 signature, 13 board
avr_chip_field = $(shell awk -v chip=$(1) -v field=$(2) -f mk/chips.awk boards/chips.h)
# one "#define BOARD_<field> value" line of a board header
avr_board_field = $(shell sed -n '/^.define BOARD_$(2) /{s/^.define BOARD_$(2)  *//;s/[ \t]*\/\*.*//;p;}' boards/$(1).h 2>/dev/null)
ifdef BOARD
TARGET ?= $(call avr_board_field,$(BOARD),MCU)
else
TARGET ?= atmega16
# the board of a TARGET given alone: its chip's row
BOARD  := $(call avr_chip_field,$(TARGET),13)
endif
# make firmware F_CPU=... ROBOT_ID=... STATUS_MS=... RADIO_MS=...: the
# clock [Hz] (default: the board's), the robot number nn this image is, its
# status period and state-broadcast period [ms] (0: none; main_avr.c).
# Defaults: 10 Hz each (the default scenario's status rate; equal periods
# keep the broadcast half a period from the status, so the two frames never
# share a tick and the TX ring). tools/launch/run.py builds a scenario's AVR
# robots with the scenario's periods.
F_CPU     ?= $(call avr_board_field,$(BOARD),F_CPU)
ROBOT_ID  ?= 1
STATUS_MS ?= 100
RADIO_MS  ?= 100
# GRID="cols rows cell_mm origin_x_mm origin_y_mm" and START="x_mm y_mm theta_mrad":
# a scenario's grid and this robot's start pose (tools/launch/run.py), where the
# robot stands on a known cell as paper 003's robots do; empty: the default
# 7 x 7 grid of 170 mm cells at (0, 0) and the frame (0, 0, 0) until a fix.
GRID  ?=
START ?=
# PROFILE=<scenario or robot model file>: the robot this image is, its
# geometry, encoders and motor (robot_model) and its odometry's calibration,
# as the header build/bin/robot-profile writes (firmware/core/robot_profile.h;
# tools/launch/run.py passes the scenario of the run); empty: robot_profile.h's
# default robot
PROFILE ?=
avr_csv = $(subst $(eval) ,$(comma),$(strip $(1)))
comma := ,
AVR_ROBOT_D = -DAVR_ROBOT_ID=$(ROBOT_ID) -DAVR_STATUS_MS=$(STATUS_MS) -DAVR_RADIO_MS=$(RADIO_MS) \
              $(if $(strip $(GRID)),-DAVR_GRID=$(call avr_csv,$(GRID))) $(if $(strip $(START)),-DAVR_START=$(call avr_csv,$(START)))

# the chip of this build (boards/chips.h): -mmcu, flash and RAM [bytes]
ifneq ($(filter esp8266,$(TARGET)),esp8266)
AVR_MMCU  := $(call avr_chip_field,$(TARGET),2)
AVR_FLASH := $(call avr_chip_field,$(TARGET),4)
AVR_RAM   := $(call avr_chip_field,$(TARGET),5)
AVR_PART  := $(call avr_chip_field,$(TARGET),7)
AVR_SIG   := $(call avr_chip_field,$(TARGET),8)
endif
# The budget checked by firmware-check [bytes], on every chip: 2 KB of the
# flash and 320 B of the RAM (the stack) kept free; over it is an error,
# or only a warning with AVR_BUDGET_STRICT=0. On the ATmega16 that is
# 14336 / 704 B. History: the foundation (odometry, speed control, motion,
# task queue, radio) had 8192 / 512 and used 8116 / 476; the tag map, A2
# rectification, A6 trigger and paper 003's grid (issue 3) took it to about
# 10.3 KB / 526 B; the headfix extension and camera position fixes (issue
# 4, with a held frame per radio channel) to about 12.4 KB / 626 B. The
# robot-to-robot radio (issue 9: the state broadcast, peers' messages, a
# 2-peer neighbour table, input checks, a TX ring a status fits, frames
# parsed in the RX interrupt) to 13.5 KB / 689 B. avr-sim-check measured
# 284 B of the ATmega16's stack in use (ISRs included) on the deepest path
# it drives (a grid command, a peer's message, a position fix, status and
# broadcast).
AVR_BUDGET_FLASH = $(shell echo $$(( $(AVR_FLASH) - 2048 )))
AVR_BUDGET_RAM   = $(shell echo $$(( $(AVR_RAM) - 320 )))
AVR_BUDGET_STRICT ?= 1

# The image's controller modes (docs/modes.md): ROBOT_MODES=formation,lf,
# the names of firmware/core/modes/mode_<name>.c; LF=1 is ROBOT_MODES=lf.
# Default: none on the ATmega16A (paper 000's formation mode does not fit
# its 16 KB beside the rest, docs/paper000.md "Memory"), formation on the
# ATmega328P. The leader-follower mode of papers 001/004 (lf) adds ~16 KB
# (docs/paper001_004.md): it fits the ATmega328P instead of paper 000's,
# 29520 B / 1309 B for a follower of scenarios/paper004_avr.yaml ("Size on
# the AVR"); firmware-check does not build it. Built with PROFILE= a
# scenario, the image takes the mode's configuration from it
# (robot-profile --id: ROBOT_P_LF_CFG, modes/mode_lf.h); without one the
# mode is off. make exp-004 AVR=1 runs four such followers. Paper 002's (init002: vhrt + pll3 +
# init002 + robot002) takes ~10 KB alone (docs/paper002.md). An image with
# other modes than its target's default goes into build/avr/<board>-<modes>/.
AVR_DEFAULT_MODES_atmega16   :=
AVR_DEFAULT_MODES_atmega328p := formation
ifeq ($(LF),1)
ROBOT_MODES := lf
endif
AVR_MODES = $(call modes_words,$(if $(filter undefined,$(origin ROBOT_MODES)),$(AVR_DEFAULT_MODES_$(AVR_MODES_OF)),$(ROBOT_MODES)))
# Table sizes of firmware/core set smaller for the ATmega16's 1 KB of RAM:
# 2 peers in the neighbour table (neigh.h, 25 B each on the AVR: a leader
# and one neighbour), one radio reception a step (robot_input_t, on the
# stack; 100 a second is plenty), one range reading (the AVR has no range
# sensor yet; 8 for the leader-follower mode). The ATmega328P's
# neighbour table has 5 peers (the target and 4 followers); the formation
# mode a 32-point trail and the two walls of a road (paper 000's switching
# by the robots); the leader-follower mode a 16-point trail, 4 followers
# and 4 waypoints.
AVR_NEIGH_atmega16   := -DNEIGH_MAX=2
AVR_NEIGH_atmega328p := -DNEIGH_MAX=5
# Odometry on chips of 32 KB flash or less sums its position in plain
# float32 (ODOM_COMPENSATED=0, odom.h): the carried rounding error costs
# 8 B of RAM and ~420 B of code that neither budget has (the uno formation
# image: 31034 B with it against 30720, 30616 B without; the ATmega16A's
# 14336 has no room at all). On their arenas of at most 4 m a float32 add
# errs by at most 2.4e-4 mm (half a step of float32 at 4 m), 3.6 mm after
# 150 s of 10 ms updates in the worst case, the rounding usually cancelling
# far below that. Chips with more flash (644p, 1284p, 2560) carry the error
# as the host build does.
AVR_ODOM = $(if $(filter 16384 32768,$(AVR_FLASH)),-DODOM_COMPENSATED=0)
AVR_MODE_D_formation := -DCOORD_TRAIL_LEN=32 -DMODE_FORMATION_MAX_WALLS=2
AVR_MODE_D_lf        := -DROBOT_LF_TRAIL=16 -DROBOT_LF_CENTRAL_MAX=4 -DROBOT_LF_PATH_MAX=4
AVR_MODE_D_init002   := -DROBOT002_MAX=5
AVR_SIZES_D = -DROBOT_RADIO_RX_MAX=1 -DROBOT_MAX_RANGES=$(if $(filter lf,$(AVR_MODES)),8,1) $(AVR_NEIGH_$(AVR_MODES_OF)) $(AVR_ODOM) \
              $(call modes_d,$(AVR_MODES)) $(foreach m,$(AVR_MODES),$(AVR_MODE_D_$(m)))
# a chip of 16 KB flash carries the ATmega16's modes, a larger one the ATmega328P's
AVR_MODES_OF = $(if $(filter 16384,$(AVR_FLASH)),atmega16,atmega328p)
# the boards whose image has the formation mode by default (chips beyond 16 KB):
# avr-sim-check runs them as a follower too
AVR_COORD_BOARDS = $(foreach b,$(AVR_BOARDS),$(if $(filter-out 16384,$(call avr_chip_field,$(call avr_board_field,$(b),MCU),4)),$(b)))

AVR_CC      := avr-gcc
AVR_OBJCOPY := avr-objcopy
AVR_NM      := avr-nm
AVR_SIZE    := avr-size

AVR_BOARD_DIR = $(BUILD)/avr/$(BOARD)$(if $(filter-out $(AVR_DEFAULT_MODES_$(AVR_MODES_OF)),$(AVR_MODES))$(filter-out $(AVR_MODES),$(AVR_DEFAULT_MODES_$(AVR_MODES_OF))),-$(subst $(eval) ,-,$(or $(AVR_MODES),none)))
AVR_BOARD_H   := $(AVR_BOARD_DIR)/board.h
# V=1: the commands as they run; else one line per file (Q, SAY: Makefile)
AVR_SAY  := $(SAY)
# r<n>, and -s<status>-b<broadcast> for other periods than the defaults
# (a scenario's robot), so each image has a folder of its own
AVR_DIR   := $(AVR_BOARD_DIR)/r$(ROBOT_ID)$(if $(filter-out 100/100,$(STATUS_MS)/$(RADIO_MS)),-s$(STATUS_MS)-b$(RADIO_MS))$(if $(strip $(GRID)),-g$(subst $(eval) ,_,$(strip $(GRID))))$(if $(strip $(START)),-p$(subst $(eval) ,_,$(strip $(START))))$(if $(PROFILE),-m$(shell cksum < $(PROFILE) 2>/dev/null | cut -d' ' -f1))
AVR_PROFILE_H := $(if $(PROFILE),$(AVR_DIR)/robot_profile.h)
AVR_INC   := $(BUILD)/avr-include
AVR_LCMC  := $(BUILD)/lcmtypes/c-nopubsub
# Size: -Os plus link-time optimisation. The objects are fat (-ffat-lto-objects:
# machine code besides the GIMPLE), so the core-check below still reads real
# symbols with avr-nm; the link itself optimises the whole image at once
# (inlining across files, dropping unused code), which -ffunction-sections
# and --gc-sections alone cannot. -mstrict-X: X only for plain indirect
# addressing, which saves ~70 B of pointer arithmetic. The -fno-* below
# undo -Os passes that grow this float-heavy code on avr-gcc 5.4 (measured
# on the atmega16 image: wide-type splitting and small-function inlining
# ~250 B, loop-invariant motion ~110 B, IV canonicalisation ~70 B, SCEV
# constant propagation ~25 B); drop any that stops paying on a newer gcc.
AVR_OPT = -Os -flto -ffat-lto-objects -mstrict-X \
          -fno-split-wide-types -fno-inline-small-functions -fno-move-loop-invariants \
          -fno-tree-loop-ivcanon -fno-tree-scev-cprop
AVR_CFLAGS_BASE = -mmcu=$(AVR_MMCU) -DF_CPU=$(F_CPU) -DAVR_BOARD_H='"$(AVR_BOARD_H)"' $(AVR_OPT) -std=c99 \
                  -ffunction-sections -fdata-sections -mcall-prologues -mrelax \
                  -iquote . -Ifirmware/core -Ifirmware/hal -Ifirmware/shell -Iproto -Ifirmware/port/avr \
                  -I$(BUILD)/proto -isystem $(AVR_INC) $(AVR_SIZES_D)
AVR_CFLAGS  = $(AVR_CFLAGS_BASE) -Wall -Wextra -Werror
AVR_LDFLAGS = -mmcu=$(AVR_MMCU) $(AVR_OPT) -mcall-prologues -mrelax -Wl,--gc-sections

# Symbols no firmware/core object may reference (heap, stdio, OS, process).
AVR_FORBIDDEN := malloc calloc realloc free strdup \
    printf sprintf snprintf vprintf vsprintf vsnprintf fprintf vfprintf dprintf \
    puts fputs putchar fputc putc getchar fgetc getc gets fgets \
    scanf sscanf fscanf vfscanf fopen fdopen fclose fwrite fread fflush fseek ftell \
    perror fdevopen exit abort atexit system getenv time clock sleep usleep

AVR_CORE_SRC   = $(CORE_BASE_SRC) $(call modes_src,$(AVR_MODES))
# main_avr.c is built per robot (below); the frame codec is proto/'s
AVR_PORT_SRC  := $(filter-out firmware/port/avr/main_avr.c,$(sort $(wildcard firmware/port/avr/*.c))) proto/avr_frame.c proto/msg.c
AVR_LOOP_SRC  := $(wildcard firmware/shell/*.c)
AVR_OBJ        = $(patsubst %.c,$(AVR_BOARD_DIR)/obj/%.o,$(1))
AVR_CORE_OBJ  := $(call AVR_OBJ,$(AVR_CORE_SRC))
AVR_ID_OBJ    := $(AVR_DIR)/main_avr.o
AVR_ALL_OBJ   := $(AVR_CORE_OBJ) $(call AVR_OBJ,$(AVR_PORT_SRC) $(AVR_LOOP_SRC)) $(AVR_ID_OBJ)

.PHONY: firmware avr-firmware firmware-check avr-target-ok avr-print-image

# board-check (tools/launch/board_check.c over common/board.c): a host
# program of its own, without LCM, so make firmware needs no host build.
# build/gen/board_list.h lists the boards (name, MCU) for the host's
# scenario loader; rewritten only when a board or its MCU changes.
BOARD_CHECK   := $(BUILD)/bin/board-check
BOARD_LIST_H  := $(BUILD)/gen/board_list.h
$(BOARD_LIST_H): avr-flags-check
	$(call avr_write_stamp,$(foreach b,$(AVR_BOARDS),AVR_BOARD_ROW("$(b)", "$(call avr_board_field,$(b),MCU)")))
$(BOARD_CHECK): tools/launch/board_check.c common/board.c common/board.h common/cli_table.c common/cli_table.h boards/chips.h $(BOARD_LIST_H)
	@mkdir -p $(dir $@)
	$(AVR_SAY)echo "  cc       $@"
	$(Q)$(CC) -std=c99 -O1 -g -D_DEFAULT_SOURCE -Wall -Wextra -Werror -Icommon -I$(BUILD)/gen \
	    tools/launch/board_check.c common/board.c common/cli_table.c -o $@
$(call OBJ,common/board.c): $(BOARD_LIST_H)
HOST_CFLAGS += -I$(BUILD)/gen
HOST_BINS += $(BOARD_CHECK)

# the image, board file and chip signature these variables make (for
# tools/launch/run.py and flash-check)
avr-print-image: avr-target-ok
	@echo $(AVR_DIR)/robot.elf boards/$(BOARD).h $(AVR_SIG)

# The board and the chip, before anything is built: a clear error (exit 2)
# for an unknown one, a board of another chip, or a board the chip cannot
# support (board-check names the file, line and field).
avr-target-ok: $(BOARD_CHECK)
	@test -z "$(BOARD)" || case " $(AVR_BOARDS) " in *" $(BOARD) "*) ;; \
	 *) echo "firmware: unknown BOARD '$(BOARD)' (no boards/$(BOARD).h); boards: $(AVR_BOARDS)" >&2; exit 2;; esac
	@case " $(AVR_CHIPS) " in *" $(TARGET) "*) ;; \
	 *) echo "firmware: unknown TARGET '$(TARGET)' (not a row of boards/chips.h); chips: $(AVR_CHIPS)" >&2; exit 2;; esac
	@test -n "$(BOARD)" || { echo "firmware: TARGET=$(TARGET) has no default board (boards/chips.h): name one with BOARD=, or write one with make new-board NAME=<name> MCU=$(TARGET)" >&2; exit 2; }
	@test "$(call avr_board_field,$(BOARD),MCU)" = "$(TARGET)" || { echo "firmware: BOARD=$(BOARD) is an $(call avr_board_field,$(BOARD),MCU) (boards/$(BOARD).h: BOARD_MCU), not TARGET=$(TARGET)" >&2; exit 2; }
	@$(BOARD_CHECK) boards/$(BOARD).h >/dev/null
	@case "$(ROBOT_ID)" in [1-9]|[1-9][0-9]) ;; *) echo "firmware: ROBOT_ID '$(ROBOT_ID)' is not a robot number 1..99" >&2; exit 2;; esac
	@test -z "$(PROFILE)" || test -r "$(PROFILE)" || { echo "firmware: PROFILE=$(PROFILE): no such file (a scenario or a robot model file)" >&2; exit 2; }
	@test -z "$(PROFILE)" || $(MAKE) --no-print-directory -s $(BIN)/robot-profile
	@test -z "$(PROFILE)" || $(BIN)/robot-profile $(PROFILE) >/dev/null
	@test -z "$(call modes_bad,$(AVR_MODES))" || { echo "firmware: ROBOT_MODES: no mode '$(call modes_bad,$(AVR_MODES))' (firmware/core/modes/mode_<name>.c); modes: $(MODES_ALL)" >&2; exit 2; }
	@command -v $(AVR_CC) >/dev/null || { echo "firmware: $(AVR_CC) not found (apt-get install gcc-avr avr-libc)" >&2; exit 2; }

firmware: $(if $(filter esp8266,$(TARGET)),esp8266-firmware,avr-firmware) ## build the robot image: BOARD=<board> (make help lists them; or TARGET=<chip>) ROBOT_ID=n [V=1]: build/avr/<board>/r<n>/robot.hex; TARGET=esp8266 (mk/esp8266.mk)

avr-firmware: avr-target-ok
	@$(MAKE) --no-print-directory $(AVR_DIR)/robot.hex
	@$(MAKE) --no-print-directory avr-budget avr-size-report

# make new-board NAME=<name> MCU=<chip>: boards/<name>.h to fill in (board-check --new
# picks the chip's first 16-bit timer, two interrupts, USART0 and free pins), checked at once
.PHONY: new-board
new-board: $(BOARD_CHECK) ## write boards/NAME.h for MCU=<chip> to fill in (docs/porting.md): make new-board NAME=myrobot MCU=atmega1284p
	@test -n "$(NAME)" -a -n "$(MCU)" || { echo "new-board: give NAME=<name> MCU=<chip> (chips: $(AVR_CHIPS))" >&2; exit 2; }
	@test ! -e boards/$(NAME).h || { echo "new-board: boards/$(NAME).h exists; edit it, or choose another NAME" >&2; exit 2; }
	@$(BOARD_CHECK) --new $(NAME) $(MCU) > boards/$(NAME).h.tmp || { rm -f boards/$(NAME).h.tmp; exit 2; }
	@mv boards/$(NAME).h.tmp boards/$(NAME).h
	@$(BOARD_CHECK) boards/$(NAME).h
	@echo "new-board: wrote boards/$(NAME).h: set its clock, fuses and pins to your board (docs/porting.md), then make firmware BOARD=$(NAME)"

firmware-check: ## build the firmware for every board and the ESP8266; check core rules and each budget, run every AVR image in simavr, flash-check
	@set -e; for b in $(AVR_BOARDS); do $(MAKE) --no-print-directory firmware BOARD=$$b ROBOT_ID=1 STATUS_MS=100 RADIO_MS=100; done
	@$(MAKE) --no-print-directory avr-sim-check
	@$(MAKE) --no-print-directory flash-check
	@$(MAKE) --no-print-directory firmware TARGET=esp8266
	@$(MAKE) --no-print-directory relay-esp8266

# The images in simavr (tests/avr/avr_sim_check.c): radio frames in and
# out, a status and a broadcast every 200 ms, the stack's depth.
AVR_SIM_CHECK := $(BUILD)/avr/avr_sim_check
AVR_SIM_LCM_C := $(addprefix $(AVR_LCMC)/,ftb_task_t.c ftb_radio_msg_t.c ftb_robot_status_t.c ftb_pose_fix_t.c \
                 ftb_formation_cmd_t.c)
$(AVR_SIM_CHECK): tests/avr/avr_sim_check.c sim/avrsim/avrsim.c sim/avrsim/avrsim.h common/board.c $(BOARD_LIST_H) \
                  proto/avr_frame.c proto/avr_frame.h $(LCM_STAMP)
	@mkdir -p $(dir $@)
	$(CC) -std=c99 -O1 -D_DEFAULT_SOURCE -DAVR_FRAME_MAX_PAYLOAD=255 -Wall -Wextra -Werror \
	    -I/usr/include/simavr -Isim/avrsim -Icommon -Iproto -I$(BUILD)/proto -Ifirmware/port/avr -Ifirmware/shell -Ifirmware/core -I$(AVR_LCMC) \
	    -c tests/avr/avr_sim_check.c -o $@.o
	$(CC) -std=c99 -O1 -D_DEFAULT_SOURCE -Wall -Wextra -Werror -I/usr/include/simavr -Icommon \
	    -c sim/avrsim/avrsim.c -o $@-avrsim.o
	$(CC) -std=c99 -O1 -D_DEFAULT_SOURCE -Wall -Wextra -Werror -Icommon -I$(BUILD)/gen -c common/board.c -o $@-board.o
	$(CC) -std=c99 -O1 -DAVR_FRAME_MAX_PAYLOAD=255 -w -Iproto -I$(BUILD)/proto -Ifirmware/port/avr -Ifirmware/shell -Ifirmware/core \
	    -I$(AVR_LCMC) $@.o $@-avrsim.o $@-board.o proto/avr_frame.c proto/msg.c $(AVR_SIM_LCM_C) -lsimavr -o $@

.PHONY: avr-sim-check
avr-sim-check: $(AVR_SIM_CHECK)
	@set -e -o pipefail; $(foreach b,$(AVR_BOARDS),\
	  $(AVR_SIM_CHECK) $(BUILD)/avr/$(b)/r1/robot.elf $(call avr_board_field,$(b),MCU) $(call avr_board_field,$(b),F_CPU) $(b) \
	    2>&1 | { grep -v '^Loaded' || true; };)
	@set -e -o pipefail; $(foreach b,$(AVR_COORD_BOARDS),\
	  $(AVR_SIM_CHECK) $(BUILD)/avr/$(b)/r1/robot.elf $(call avr_board_field,$(b),MCU) $(call avr_board_field,$(b),F_CPU) $(b) \
	    formation 2>&1 | { grep -v '^Loaded' || true; };)

# The radio messages' code (fingerprints, lengths, codecs) is generated
# from lcmtypes/ by proto/msggen.py with lcm-gen's (the LCM stamp): every
# object waits for it.
AVR_HASHES_H := $(LCM_STAMP)

# The flags of this board's build and of this robot's, each rewritten only
# when it changes (a make variable such as F_CPU or ROBOT_ID): the objects
# depend on the first, main_avr.o and the image on the second, so they
# rebuild exactly when their flags changed.
AVR_FLAGS_STAMP := $(AVR_BOARD_DIR)/flags.txt
AVR_ID_STAMP    := $(AVR_DIR)/flags.txt
avr_write_stamp = @mkdir -p $(dir $@); echo '$(1)' > $@.tmp; \
	 if cmp -s $@.tmp $@; then rm $@.tmp; else mv $@.tmp $@; fi
$(AVR_FLAGS_STAMP): avr-flags-check
	$(call avr_write_stamp,$(AVR_CFLAGS))
$(AVR_ID_STAMP): avr-flags-check
	$(call avr_write_stamp,$(AVR_CFLAGS) $(AVR_ROBOT_D) | $(AVR_LDFLAGS))
.PHONY: avr-flags-check
avr-flags-check:

$(AVR_BOARD_DIR)/obj/%.o: %.c $(AVR_FLAGS_STAMP) $(AVR_BOARD_H) | $(AVR_HASHES_H)
	@mkdir -p $(dir $@)
	$(AVR_SAY)echo "  avr-gcc  $<"
	$(Q)$(AVR_CC) $(AVR_CFLAGS) -MMD -MP -c $< -o $@
$(AVR_ID_OBJ): firmware/port/avr/main_avr.c $(AVR_ID_STAMP) $(AVR_BOARD_H) $(AVR_PROFILE_H) | $(AVR_HASHES_H)
	@mkdir -p $(dir $@)
	$(AVR_SAY)echo "  avr-gcc  $< (robot $(ROBOT_ID))"
	$(Q)$(AVR_CC) $(AVR_CFLAGS) $(AVR_ROBOT_D) $(if $(AVR_PROFILE_H),-include $(AVR_PROFILE_H)) -MMD -MP -c $< -o $@

# the robot of PROFILE (robot-profile checks the file with the scenario loader)
$(AVR_DIR)/robot_profile.h: $(PROFILE) $(BIN)/robot-profile
	@mkdir -p $(dir $@)
	$(AVR_SAY)echo "  profile  $(PROFILE)"
	$(Q)$(BIN)/robot-profile $(PROFILE) --header $@ --id $(ROBOT_ID) >/dev/null

# the board checked against its chip, and the header the C code includes
$(AVR_BOARD_H): boards/$(BOARD).h boards/chips.h $(BOARD_CHECK)
	@mkdir -p $(dir $@)
	$(AVR_SAY)echo "  board    boards/$(BOARD).h ($(TARGET))"
	$(Q)$(BOARD_CHECK) boards/$(BOARD).h --header $@ >/dev/null

# firmware/core rules, checked on the AVR objects
$(AVR_BOARD_DIR)/core-check.ok: $(AVR_CORE_OBJ)
	@bad=0; for o in $^; do \
	  for s in $$($(AVR_NM) -u $$o | awk '{print $$NF}'); do \
	    case " $(AVR_FORBIDDEN) " in *" $$s "*) \
	      echo "firmware: $$o references forbidden symbol '$$s' (no heap, stdio or OS calls in firmware/core)" >&2; bad=1;; esac; \
	  done; \
	  for s in $$($(AVR_NM) $$o | awk '$$2 ~ /^[bBdDC]$$/ && $$3 !~ /^__gnu_lto_/ {print $$3}'); do \
	    echo "firmware: $$o defines mutable static data '$$s' (no mutable file-scope statics in firmware/core)" >&2; bad=1; \
	  done; \
	done; test $$bad = 0
	@touch $@

$(AVR_DIR)/robot.elf: $(AVR_ALL_OBJ) $(AVR_BOARD_DIR)/core-check.ok $(AVR_ID_STAMP)
	$(AVR_SAY)echo "  link     $@"
	$(Q)$(AVR_CC) $(AVR_LDFLAGS) $(AVR_ALL_OBJ) -lm -Wl,-Map,$(AVR_DIR)/robot.map -o $@

$(AVR_DIR)/robot.hex: $(AVR_DIR)/robot.elf
	$(AVR_SAY)echo "  hex      $@"
	$(Q)$(AVR_OBJCOPY) -O ihex -R .eeprom $< $@

# flash = .text + .data (initial values); static RAM = .data + .bss + .noinit
AVR_SIZES = $(AVR_SIZE) -A $(AVR_DIR)/robot.elf | \
  awk '$$1==".text"{t=$$2} $$1==".data"{d=$$2} $$1==".bss"{b=$$2} $$1==".noinit"{n=$$2} \
       END{print t+d, d+b+n}'

.PHONY: avr-size-report avr-budget
# the last line of make firmware: the image, its flash and RAM against the chip's
avr-size-report:
	@set -- $$($(AVR_SIZES)); \
	 awk -v img=$(AVR_DIR)/robot.hex -v f=$$1 -v r=$$2 -v F=$(AVR_FLASH) -v R=$(AVR_RAM) 'BEGIN{ \
	   printf "image: %s  flash %d / %d B (%.1f %%)  RAM %d / %d B\n", img, f, F, 100*f/F, r, R }'

avr-budget:
	@set -- $$($(AVR_SIZES)); \
	 if [ $$1 -gt $(AVR_BUDGET_FLASH) ] || [ $$2 -gt $(AVR_BUDGET_RAM) ]; then \
	   echo "firmware: $(BOARD) ($(TARGET)) over budget: flash $$1 B (max $(AVR_BUDGET_FLASH)), static RAM $$2 B (max $(AVR_BUDGET_RAM): the chip's less 2048 B flash, 320 B RAM)" >&2; \
	   test "$(AVR_BUDGET_STRICT)" != 1; \
	 else echo "$(BOARD) R$(ROBOT_ID) ($(AVR_MMCU), $(F_CPU:UL=) Hz) within budget: flash $$1 <= $(AVR_BUDGET_FLASH) B, static RAM $$2 <= $(AVR_BUDGET_RAM) B"; fi

-include $(shell find $(BUILD)/avr -name '*.d' 2>/dev/null)

.PHONY: bench-avr
bench-avr: build ## the AVR images in the default square under simavr: cycles per control tick (worst, mean), stack, per board
	@python3 tools/bench/bench_avr.py

# ---- the AVR image in a simulated run: build/bin/avr-robot (sim/avrsim) ----
# A host program over libsimavr; the frame channel numbers are radio_table.h's
# with every row (the AVR builds have the same rows in the same order, the
# ATmega16's without the last, FORMATION); its frame parser takes any length.
AVRSIM_SRC := sim/avrsim/main.c sim/avrsim/avrsim.c
AVRSIM_OBJ := $(call OBJ,$(AVRSIM_SRC)) $(BUILD)/obj/avrsim/avr_frame.o
$(call OBJ,$(AVRSIM_SRC)): HOST_CFLAGS += -I/usr/include/simavr -Isim/avrsim -Ifirmware/port/avr \
                                          -DAVR_FRAME_MAX_PAYLOAD=255
$(BUILD)/obj/avrsim/avr_frame.o: proto/avr_frame.c $(LCM_STAMP)
	@mkdir -p $(dir $@)
	$(CC) $(HOST_CFLAGS) -DAVR_FRAME_MAX_PAYLOAD=255 -Wno-type-limits -Ifirmware/port/avr -c $< -o $@
$(BIN)/avr-robot: HOST_LDLIBS += -lsimavr
$(BIN)/avr-robot: $(AVRSIM_OBJ) $(HOST_LIBS)
HOST_BINS += $(BIN)/avr-robot

# ---- make flash: the image onto a board with avrdude ----
# PROGRAMMER: avrdude's -c (usbasp, avrisp2, arduino for a boot loader over
# its serial port, ...); PORT: its -P (usb, /dev/ttyUSB0, /dev/ttyACM0);
# BAUD: its -b, if the programmer needs one (arduino: 115200 for an Uno's
# optiboot); FUSES=1 also writes the board's fuses (BOARD_FUSES of its
# profile; an ISP programmer only: a boot loader cannot write fuses).
PROGRAMMER ?= usbasp
PORT       ?= usb
BAUD       ?=
FUSES      ?= 0
AVRDUDE_ARGS = -p $(AVR_PART) -c $(PROGRAMMER) -P $(PORT) $(if $(BAUD),-b $(BAUD)) \
               -U flash:w:$(AVR_DIR)/robot.hex:i $(if $(filter 1,$(FUSES)),$(subst ",,$(call avr_board_field,$(BOARD),FUSES)))

.PHONY: flash flash-check
flash: avr-firmware ## write the image with avrdude: BOARD= ROBOT_ID= PROGRAMMER=usbasp PORT=usb [BAUD=] [FUSES=1] (docs/hardware.md)
	@command -v avrdude >/dev/null || { echo "flash: avrdude not found (tools/launch/deps.sh installs it)" >&2; exit 2; }
	@echo "avrdude $(AVRDUDE_ARGS)"
	@avrdude $(AVRDUDE_ARGS) || { echo "flash: no $(TARGET) answered on PORT=$(PORT) with PROGRAMMER=$(PROGRAMMER): check the cable and the board's power, that you may open the port (ls -l $(if $(filter usb,$(PORT)),/dev/bus/usb/*/*,$(PORT)); the dialout or plugdev group: sudo usermod -aG dialout \$$USER, then log in again), and that make flash-check passes (the same make flash against a pretend board)" >&2; exit 1; }

# Debian's avrdude 7.1 has no dryrun programmer: flash-check runs make flash
# to the end with the arduino programmer (STK500 v1) over a pty against
# tools/launch/stk500_target.py, which keeps the pages written and compares them
# with the .hex, for every board.
flash-check: ## make flash end to end for every board: avrdude's arduino programmer over a pty against tools/launch/stk500_target.py
	@set -e; for b in $(AVR_BOARDS); do \
	  $(MAKE) --no-print-directory avr-firmware BOARD=$$b >/dev/null; \
	  set -- $$($(MAKE) --no-print-directory -s avr-print-image BOARD=$$b); \
	  echo "flash-check $$b:"; \
	  python3 tools/launch/stk500_target.py $${1%.elf}.hex $$3 --timeout 120 -- \
	    $(MAKE) --no-print-directory flash BOARD=$$b PROGRAMMER=arduino PORT={pty} BAUD=115200; done

# ---- real robots on the bus: build/bin/serial-bridge (host/bridge) ----
BRIDGE_OBJ := $(call OBJ,host/bridge/main.c host/bridge/serial_line.c) $(BUILD)/obj/avrsim/avr_frame.o
$(call OBJ,host/bridge/main.c): HOST_CFLAGS += -Ifirmware/port/avr -Ihost/bridge -DAVR_FRAME_MAX_PAYLOAD=255
$(BIN)/serial-bridge: $(BRIDGE_OBJ) $(HOST_LIBS)
HOST_BINS += $(BIN)/serial-bridge

# ---- paper 003's Wi-Fi chain: build/bin/mqtt-bridge (host/bridge) and the
# ESP8266 relay's host build build/bin/relay (firmware/relay + host/relay),
# both on libmosquitto (docs/mqtt.md) ----
RELAY_CORE := firmware/relay/relay.c proto/frame_check.c
MQTT_CFLAGS := -Ifirmware/relay -Ihost/bridge -DAVR_FRAME_MAX_PAYLOAD=255
$(call OBJ,host/bridge/mqtt_bridge.c host/relay/main.c $(RELAY_CORE)): HOST_CFLAGS += $(MQTT_CFLAGS)
$(BIN)/mqtt-bridge: HOST_LDLIBS += -lmosquitto
$(BIN)/mqtt-bridge: $(call OBJ,host/bridge/mqtt_bridge.c host/bridge/mqtt_link.c proto/frame_check.c) \
                    $(BUILD)/obj/avrsim/avr_frame.o $(HOST_LIBS)
$(BIN)/relay: HOST_LDLIBS += -lmosquitto
$(BIN)/relay: $(call OBJ,host/relay/main.c host/bridge/mqtt_link.c host/bridge/serial_line.c $(RELAY_CORE)) \
              $(BUILD)/obj/avrsim/avr_frame.o $(HOST_LIBS)
HOST_BINS += $(BIN)/mqtt-bridge $(BIN)/relay
