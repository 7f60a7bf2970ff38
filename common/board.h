/* board: the board registry on the host side. The chips are the rows of
 * boards/chips.h (compiled in); a board is one file, boards/<name>.h, of
 * "#define BOARD_<field> value" lines, read here at run time (avr-robot,
 * board-check) and by the C preprocessor in the AVR build. The boards that
 * exist when the host is built are listed in build/gen/board_list.h
 * (mk/avr.mk), for the scenario loader.
 *
 * avr_board_load() reads a board file and checks every field against its
 * chip's row: the MCU is a known chip, the PWM timer is one of its 16-bit
 * timers and the channels are that timer's, the encoder interrupts exist,
 * every pin is on a port the chip has, and no pin serves two fields (the
 * UART's RXD/TXD included). Errors name the file, the line and the field:
 *     boards/x.h:21: BOARD_PWM_TIMER: the atmega16 has no Timer4 (its 16-bit timers: 1)
 */
#ifndef BOARD_H
#define BOARD_H

#include <stdint.h>
#include <stdio.h>

typedef struct {
    const char *name;       /* firmware: / TARGET= name, "atmega16" */
    const char *mmcu;       /* avr-gcc -mmcu */
    const char *simavr;     /* simavr's core */
    uint32_t flash_b, ram_b;
    const char *regs;       /* "m16" or "m48" (boards/chips.h) */
    const char *part, *signature;   /* avrdude -p, device signature */
    const char *timers16;   /* "1=D5/D4 3=..." */
    const char *ints;       /* "0=D2 1=D3" */
    const char *uarts;      /* "0=D0/D1" */
    const char *ports;      /* "ABCD" */
    const char *board;      /* default board, "" = none */
} avr_chip_t;

int avr_chip_count(void);
const avr_chip_t *avr_chip_at(int i);
const avr_chip_t *avr_chip_find(const char *name);   /* NULL if not a row */
/* "atmega16, atmega16a, ..." into out */
void avr_chip_names(char *out, int len);

/* The pin of output compare channel ch ('A'..'C') of 16-bit timer t, of
 * external interrupt n, of USART n's RXD (which 0) / TXD (1): 0 and
 * *port, *bit, or -1 if the chip has none. */
int avr_chip_oc_pin(const avr_chip_t *c, int t, char ch, char *port, int *bit);
int avr_chip_int_pin(const avr_chip_t *c, int n, char *port, int *bit);
int avr_chip_uart_pin(const avr_chip_t *c, int n, int which, char *port, int *bit);

/* The boards known when the host was built (build/gen/board_list.h):
 * their names and MCUs. */
int avr_board_count(void);
const char *avr_board_name(int i);
const char *avr_board_mcu(int i);
int avr_board_find(const char *name);   /* index, or -1 */
void avr_board_names(char *out, int len);

#define AVR_BOARD_NAME_LEN 32
typedef struct {
    char file[256];
    char name[AVR_BOARD_NAME_LEN];  /* the file's base name */
    const avr_chip_t *chip;
    uint32_t f_hz;
    int pwm_timer;                  /* the 16-bit timer of the motor PWM */
    char pwm_left, pwm_right;       /* its channels, 'A'..'C' */
    char pwm_left_port, pwm_right_port;
    int pwm_left_bit, pwm_right_bit;
    int two_in;                     /* 1: two direction inputs per motor */
    char motor_port;
    int lf, lr, rf, rr;             /* direction bits: left / right forward / reverse (-1: none) */
    int enc_left_int, enc_right_int;
    char enc_left_port, enc_right_port;   /* the interrupts' pins */
    int enc_left_bit, enc_right_bit;
    int quadrature;
    char b_port;                    /* quadrature B channels */
    int b_left, b_right;
    int rising;                     /* 1: count rising edges, 0: falling */
    int uart, tick_timer;
    char fault_port;
    int fault_bit;
} avr_board_t;

/* Read and check the board file at path. 0, or -1 with
 * "file:line: BOARD_FIELD: what is wrong" in err. */
int avr_board_load(avr_board_t *b, const char *path, char *err, int err_len);

/* The C header the AVR build includes for this board (AVR_BOARD_H): the
 * board file itself, then what its chip's row gives (the ports and masks
 * of the PWM and encoder input pins). 0, or -1 if it cannot write it. */
int avr_board_write_header(const avr_board_t *b, const char *board_include, const char *out_path);

/* A board file for chip c to fill in (make new-board): the first 16-bit
 * timer's A/B channels, the first two external interrupts, USART0, and
 * free pins (not the crystal's, JTAG's or RESET) for the rest, which pass
 * avr_board_load. 0, or -1 if the chip has not the resources. */
int avr_board_template(const avr_chip_t *c, const char *name, FILE *out);

#endif
