/* board-check: check a board file (boards/<name>.h) against its chip's row
 * of boards/chips.h, and write the header the AVR build compiles it with.
 * mk/avr.mk runs it before any AVR object of the board is compiled, so a
 * board the chip cannot support is refused at build time, naming the file,
 * the line and the field (exit 2). */
#include <stdio.h>
#include <string.h>

#include "board.h"
#include "cli_table.h"

static const char USAGE[] =
    "usage: board-check BOARD.H [--header OUT.H --include PATH]\n"
    "       board-check --chips | --boards\n"
    "       board-check --new NAME CHIP   (print a board file for CHIP to fill in: make new-board)\n"
    "Checks a board file (boards/<name>.h) against its chip's row of boards/chips.h: the MCU is a\n"
    "known chip, the PWM timer and channels, the encoder interrupts, the USART and every pin exist\n"
    "on it, and no pin serves two fields. Prints one line naming the board, its chip and its pins.\n"
    "  --header OUT.H   also write the header the AVR build includes (AVR_BOARD_H)\n"
    "  --include PATH   how that header includes the board file (default: BOARD.H as given)\n"
    "  --chips          list the chips (name mmcu flash_B ram_B default_board)\n"
    "  --boards         list the boards the host was built with (name mcu)\n"
    "Exit status: 0 the board is good, 2 it is not (file:line: BOARD_FIELD: why) or bad usage.\n";

/* --new NAME CHIP: print a board file for CHIP to fill in (make new-board). */
static int new_board(const char *name, const char *chip)
{
    if (!chip)
        return cli_refuse("board-check", USAGE, "--new NAME CHIP: CHIP is missing");
    const avr_chip_t *c = avr_chip_find(chip);
    size_t len = strlen(name);
    char names[512];
    if (len == 0 || len >= AVR_BOARD_NAME_LEN || strspn(name, "abcdefghijklmnopqrstuvwxyz0123456789_") != len ||
        strcmp(name, "chips") == 0) {
        fprintf(stderr, "board-check: NAME '%s' is not a board name (a-z, 0-9, _; at most %d; not 'chips')\n",
                name, AVR_BOARD_NAME_LEN - 1);
        return 2;
    }
    if (!c) {
        avr_chip_names(names, sizeof names);
        fprintf(stderr, "board-check: MCU '%s' is not a chip of boards/chips.h (%s)\n", chip, names);
        return 2;
    }
    if (avr_board_template(c, name, stdout)) {
        fprintf(stderr, "board-check: the %s has not the pins for a board (boards/chips.h)\n", c->name);
        return 2;
    }
    return 0;
}

int main(int argc, char **argv)
{
    const char *path = NULL, *header = NULL, *include = NULL, *new_name = NULL;
    int chips = 0, boards = 0;
    const cli_opt_t opts[] = {
        {.name = "--header", .str = &header},
        {.name = "--include", .str = &include},
        {.name = "--chips", .flag = &chips},
        {.name = "--boards", .flag = &boards},
        {.name = "--new", .str = &new_name},   /* --new NAME CHIP: CHIP is the positional argument */
        {.name = "BOARD.H", .str = &path},
        {0},
    };
    int rc = cli_options(argc, argv, "board-check", USAGE, opts);
    if (rc >= 0)
        return rc;
    if (chips) {
        for (int k = 0; k < avr_chip_count(); k++) {
            const avr_chip_t *c = avr_chip_at(k);
            printf("%s %s %u %u %s\n", c->name, c->mmcu, (unsigned)c->flash_b, (unsigned)c->ram_b,
                   c->board[0] ? c->board : "-");
        }
        return 0;
    }
    if (boards) {
        for (int k = 0; k < avr_board_count(); k++)
            printf("%s %s\n", avr_board_name(k), avr_board_mcu(k));
        return 0;
    }
    if (new_name)
        return new_board(new_name, path);
    if (!path)
        return cli_refuse("board-check", USAGE, "BOARD.H is missing");
    static avr_board_t b;
    char err[600];
    if (avr_board_load(&b, path, err, sizeof err)) {
        fprintf(stderr, "board-check: %s\n", err);
        return 2;
    }
    if (header && avr_board_write_header(&b, include ? include : path, header)) {
        fprintf(stderr, "board-check: cannot write %s\n", header);
        return 2;
    }
    printf("board %s: %s at %.4f MHz; PWM Timer%d OC%d%c P%c%d / OC%d%c P%c%d; encoders INT%d P%c%d / INT%d P%c%d "
           "(%s, %s edge); USART%d\n", b.name, b.chip->name, b.f_hz / 1e6, b.pwm_timer, b.pwm_timer, b.pwm_left,
           b.pwm_left_port, b.pwm_left_bit, b.pwm_timer, b.pwm_right, b.pwm_right_port, b.pwm_right_bit,
           b.enc_left_int, b.enc_left_port, b.enc_left_bit, b.enc_right_int, b.enc_right_port, b.enc_right_bit,
           b.quadrature ? "quadrature" : "single channel", b.rising ? "rising" : "falling", b.uart);
    return 0;
}
