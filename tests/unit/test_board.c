/* test_board: the board registry's host side (common/board.c): the chip
 * rows of boards/chips.h and their pins, the shipped board files read and
 * checked against their chips, and bad board files refused with
 * file:line: BOARD_FIELD: why. Run from the repository root (make unit). */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>
#include <cmocka.h>

#include "board.h"

static avr_board_t b;
static char err[600];

static void test_chips(void **state)
{
    (void)state;
    assert_true(avr_chip_count() >= 11);
    const avr_chip_t *c = avr_chip_find("atmega2560");
    assert_non_null(c);
    assert_int_equal(c->flash_b, 262144);
    assert_int_equal(c->ram_b, 8192);
    assert_string_equal(c->part, "m2560");
    assert_string_equal(c->signature, "1e9801");
    assert_string_equal(c->board, "mega2560");
    char port;
    int bit;
    assert_int_equal(avr_chip_oc_pin(c, 4, 'A', &port, &bit), 0);   /* OC4A = PH3 */
    assert_int_equal(port, 'H');
    assert_int_equal(bit, 3);
    assert_int_equal(avr_chip_oc_pin(c, 4, 'C', &port, &bit), 0);   /* OC4C = PH5 */
    assert_int_equal(bit, 5);
    assert_int_equal(avr_chip_int_pin(c, 5, &port, &bit), 0);       /* INT5 = PE5 */
    assert_int_equal(port, 'E');
    assert_int_equal(bit, 5);
    assert_int_equal(avr_chip_uart_pin(c, 1, 1, &port, &bit), 0);   /* TXD1 = PD3 */
    assert_int_equal(port, 'D');
    assert_int_equal(bit, 3);
    assert_int_equal(avr_chip_oc_pin(c, 2, 'A', &port, &bit), -1);  /* Timer2 is 8-bit */
    const avr_chip_t *m16 = avr_chip_find("atmega16");
    assert_non_null(m16);
    assert_string_equal(m16->mmcu, "atmega16a");
    assert_int_equal(avr_chip_oc_pin(m16, 1, 'B', &port, &bit), 0); /* OC1B = PD4 */
    assert_int_equal(port, 'D');
    assert_int_equal(bit, 4);
    assert_int_equal(avr_chip_oc_pin(m16, 1, 'C', &port, &bit), -1);
    assert_int_equal(avr_chip_int_pin(m16, 3, &port, &bit), -1);
    assert_null(avr_chip_find("atmega8"));
    assert_null(avr_chip_find(NULL));
}

static void test_shipped_boards(void **state)
{
    (void)state;
    assert_true(avr_board_count() >= 5);
    for (int i = 0; i < avr_board_count(); i++) {
        char path[128];
        snprintf(path, sizeof path, "boards/%s.h", avr_board_name(i));
        assert_int_equal(avr_board_load(&b, path, err, sizeof err), 0);
        assert_string_equal(b.chip->name, avr_board_mcu(i));
    }
    assert_int_equal(avr_board_load(&b, "boards/mega2560.h", err, sizeof err), 0);
    assert_int_equal(b.pwm_timer, 4);
    assert_int_equal(b.pwm_left_port, 'H');
    assert_int_equal(b.pwm_left_bit, 3);
    assert_int_equal(b.pwm_right_bit, 4);
    assert_int_equal(b.enc_left_int, 4);
    assert_int_equal(b.enc_left_port, 'E');
    assert_int_equal(b.enc_right_bit, 5);
    assert_int_equal(b.b_port, 'A');
    assert_int_equal(b.f_hz, 16000000);
    assert_int_equal(avr_board_load(&b, "boards/sparkv.h", err, sizeof err), 0);
    assert_int_equal(b.two_in, 1);
    assert_int_equal(b.quadrature, 0);
    assert_int_equal(b.enc_left_int, 1);
    assert_int_equal(b.enc_left_bit, 3);    /* INT1 = PD3 on the ATmega16 */
    assert_int_equal(b.rising, 0);
    assert_int_equal(b.f_hz, 7372800);
    assert_true(avr_board_find("uno") >= 0);
    assert_int_equal(avr_board_find("nosuch"), -1);
}

/* boards/uno.h with one line replaced, loaded; the message after the path */
static const char *bad(const char *from, const char *to)
{
    static char path[64];
    char text[8192];
    FILE *f = fopen("boards/uno.h", "r");
    assert_non_null(f);
    size_t n = fread(text, 1, sizeof text - 1, f);
    fclose(f);
    text[n] = 0;
    char *at = strstr(text, from);
    assert_non_null(at);
    snprintf(path, sizeof path, "/tmp/test_board_%d.h", (int)getpid());
    f = fopen(path, "w");
    assert_non_null(f);
    fprintf(f, "%.*s%s%s", (int)(at - text), text, to, at + strlen(from));
    fclose(f);
    int rc = avr_board_load(&b, path, err, sizeof err);
    unlink(path);
    assert_int_equal(rc, -1);
    assert_memory_equal(err, path, strlen(path));
    return err + strlen(path);
}

static void test_bad_boards(void **state)
{
    (void)state;
    assert_string_equal(bad("#define BOARD_PWM_TIMER 1", "#define BOARD_PWM_TIMER 3"),
                        ":19: BOARD_PWM_TIMER: the atmega328p has no 16-bit Timer3 (its 16-bit timers: 1)");
    assert_string_equal(bad("#define BOARD_PWM_RIGHT B", "#define BOARD_PWM_RIGHT A"),
                        ":21: BOARD_PWM_RIGHT: channel A is the left motor's too");
    assert_string_equal(bad("#define BOARD_ENC_RIGHT_INT 1", "#define BOARD_ENC_RIGHT_INT 2"),
                        ":28: BOARD_ENC_RIGHT_INT: the atmega328p has no INT2 (its external interrupts: 0, 1)");
    assert_string_equal(bad("#define BOARD_ENC_B_PORT D", "#define BOARD_ENC_B_PORT E"),
                        ":30: BOARD_ENC_B_PORT: the atmega328p has no port E (its ports: BCD)");
    assert_string_equal(bad("#define BOARD_LEFT_FWD_BIT 0", "#define BOARD_LEFT_FWD_BIT 1"),
                        ":25: BOARD_RIGHT_FWD_BIT: PC1 (the right direction) is also the left direction "
                        "(BOARD_LEFT_FWD_BIT)");
    assert_string_equal(bad("#define BOARD_ENC_B_LEFT_BIT 6", "#define BOARD_ENC_B_LEFT_BIT 0"),
                        ":35: BOARD_UART: PD0 (the USART's RXD) is also the left encoder's B (BOARD_ENC_B_LEFT_BIT)");
    assert_string_equal(bad("#define BOARD_TICK_TIMER 0", "#define BOARD_TICK_TIMER 2"),
                        ":36: BOARD_TICK_TIMER: Timer2: the HAL ticks on Timer0 (8-bit, CTC), which every chip of "
                        "boards/chips.h has");
    assert_string_equal(bad("#define BOARD_DRIVE_TWO_IN 0", "#define BOARD_DRIVE_TWO_IN 1"),
                        ": BOARD_LEFT_REV_BIT: missing: a line '#define BOARD_LEFT_REV_BIT N'");
    assert_string_equal(bad("#define BOARD_FUSES \"", "#define BOARD_FUSES \"\"\n#define BOARD_FUSES \""),
                        ":18: BOARD_FUSES: given twice (first on line 17)");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_chips),
        cmocka_unit_test(test_shipped_boards),
        cmocka_unit_test(test_bad_boards),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
