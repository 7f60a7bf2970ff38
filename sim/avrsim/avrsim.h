/* avrsim: the real AVR image (robot.elf) in libsimavr, shared by the
 * firmware check (tests/avr/avr_sim_check.c) and the lockstep runner
 * (sim/avrsim/main.c).
 *
 * avrsim_open() loads the ELF into simavr's model of the chip, repairs the
 * one defect of simavr 1.6's model our firmware meets (avrsim_fix_model),
 * paints the RAM above the static data for the stack measurement and
 * takes the UART off simavr's stdio. Time is simavr's cycle counter:
 * F_CPU cycles a simulated second; nothing here reads the wall clock.
 */
#ifndef AVRSIM_H
#define AVRSIM_H

#include <stdint.h>

#include <sim_avr.h>

/* Cycle counts of one measured thing: worst, sum and count [cycles]. */
typedef struct {
    avr_cycle_count_t max, sum;
    long n;
} avrsim_cycles_t;

typedef struct {
    avr_t *avr;
    uint32_t f_hz;          /* the image's F_CPU [Hz] */
    int ram_start;          /* first SRAM address (after the I/O space) */
    int static_end;         /* first address above .data + .bss */
    int model_fixed;        /* 1: avrsim_fix_model repaired the model */
    /* Measured while running (avrsim_run_until, one instruction a step):
     * robot_step() from its first instruction to its return (the ELF's
     * symbol; the interrupts taken meanwhile included), and the cycles
     * the CPU is awake (not in SLEEP) in each tick_cycles window of AVR
     * time: the whole control tick, ISRs and UART included. */
    uint32_t step_pc;       /* robot_step's byte address, 0 = no symbol */
    int in_step;
    uint16_t step_sp;       /* SP at its entry */
    avr_cycle_count_t step_t0;
    avrsim_cycles_t step;
    avr_cycle_count_t tick_cycles;   /* F_CPU x 10 ms */
    avr_cycle_count_t busy_window, busy_now;   /* the window being counted, its awake cycles */
    avrsim_cycles_t busy;   /* per finished window */
    struct avr_uart_t *uart0;   /* simavr's UART 0 (its receive FIFO: avrsim_uart_rx_full) */
} avrsim_t;

/* simavr 1.6 computes the UART's byte time when UBRRL is written, from the
 * bits set then (our U2X comes after), and counts a parity bit: a byte took
 * 2.2x its time on the ATmega328P, 1.6x on the ATmega16 (docs/hardware.md
 * section 7), so the model's link carried ~33 of a 53-byte frame a second
 * where the chip's carries 72. This sets the byte time to the chip's at
 * baud 8N1 (10 bits); the runner (sim/avrsim/main.c) calls it before each
 * slice, so a write of UBRRL meanwhile is repaired too. Returns 1 if it
 * changed the model's. */
int avrsim_uart_byte_time(avrsim_t *s, uint32_t baud);

/* mcu: a chip of boards/chips.h ("atmega16", "atmega2560", ...; simavr's
 * core is its row's). 0, or -1 with a message in err. */
int avrsim_open(avrsim_t *s, const char *elf_path, const char *mcu, uint32_t f_hz,
                char *err, int err_len);

/* simavr 1.6 (Debian's) models the ATmega16's Timer0 without its WGM bits:
 * TCCR0 = CTC is taken as normal mode, so the timer counts to 0xFF instead
 * of OCR0 and the compare interrupt comes every 256 counts, not OCR0 + 1
 * (our 1 kHz tick at OCR0 = 124 came at 488 Hz: the robot clock ran at
 * 0.49x). The chip's datasheet (TCCR0: WGM00 bit 6, WGM01 bit 3; mode 2 =
 * CTC, TOP = OCR0) and simavr upstream (commit 8d8e833, in 1.8, issue
 * #538) agree; this puts the two bits and the CTC and fast-PWM modes into
 * the loaded model. Returns 1 if it repaired the model, 0 if the model
 * already had them (a fixed simavr) or the chip is not of the ATmega16/32
 * layout (boards/chips.h regs m16: TCCR0 at the same address). */
int avrsim_fix_model(avr_t *avr, const char *mcu);

/* 1 if simavr's receive FIFO of UART 0 is full: a byte raised on its
 * UART_IRQ_INPUT now would be dropped, so a feeder must wait. simavr 1.6
 * delivers the FIFO's bytes to the firmware at its own byte time, which is
 * 1.6x (ATmega16) to 2.2x (ATmega328P) the chip's at our 38400 baud (it
 * reads UBRR before U2X is set and counts a parity bit, see
 * tests/avr/avr_sim_check.c), so bytes fed at the chip's rate pile up in the
 * 63 the FIFO holds: an 83-byte formation frame and a 53-byte broadcast back
 * to back overflowed it and the broadcast lost bytes (the parser then waited
 * in its payload for bytes that never came, until the next frame, which
 * failed its checksum). On the chip the UART takes each byte as it comes. */
int avrsim_uart_rx_full(const avrsim_t *s);

/* simavr's data-space addresses of PORTx, and of OCRnx (left, right
 * channels 'A'..'C') and ICRn of 16-bit timer n: -1 if the model has no
 * such port or timer. */
int avrsim_port_addr(const avrsim_t *s, char port);
int avrsim_timer_addrs(const avrsim_t *s, int timer, char ch_left, char ch_right, int *ocr_left,
                       int *ocr_right, int *icr);

/* Stack used so far [bytes]: from the top of RAM down to the lowest byte
 * above the static data that is no longer the paint (ISRs included). */
int avrsim_stack_used(const avrsim_t *s);
/* RAM above the static data [bytes]: what the stack may use. */
int avrsim_stack_room(const avrsim_t *s);

/* "robot_step: worst N cycles (x ms), mean M over K calls; awake per
 * 10 ms tick: worst ... (p % of the tick), mean ..." into out. */
void avrsim_cycles_text(const avrsim_t *s, char *out, int len);

/* One step of simavr (an instruction, or a sleep to the next event),
 * measured; simavr's cpu state if it crashed or stopped, else 0. */
int avrsim_step(avrsim_t *s);

/* Run until the cycle counter reaches until_cycle (or the AVR crashes or
 * stops: returns simavr's cpu state, cpu_Crashed / cpu_Done, else 0). */
int avrsim_run_until(avrsim_t *s, avr_cycle_count_t until_cycle);

#endif
