/* board: see board.h. */
#include "board.h"

#include <ctype.h>
#include <errno.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

static const avr_chip_t chips[] = {
#define AVR_CHIP(name, mmcu, simavr, flash, ram, regs, part, sig, timers, ints, uarts, ports, board) \
    { #name, #mmcu, #simavr, flash, ram, #regs, #part, #sig, timers, ints, uarts, ports, board },
#include "../boards/chips.h"
#undef AVR_CHIP
};

int avr_chip_count(void)
{
    return (int)(sizeof chips / sizeof chips[0]);
}

const avr_chip_t *avr_chip_at(int i)
{
    return i >= 0 && i < avr_chip_count() ? &chips[i] : NULL;
}

const avr_chip_t *avr_chip_find(const char *name)
{
    for (int i = 0; name && i < avr_chip_count(); i++)
        if (strcmp(chips[i].name, name) == 0)
            return &chips[i];
    return NULL;
}

void avr_chip_names(char *out, int len)
{
    int n = 0;
    out[0] = 0;
    for (int i = 0; i < avr_chip_count() && n < len; i++)
        n += snprintf(out + n, (size_t)(len - n), "%s%s", i ? ", " : "", chips[i].name);
}

/* In a list "k=P1/P2 k=..." the entry of key k, pin number which (0..2):
 * 0 and its port and bit, or -1. */
static int list_pin(const char *list, int key, int which, char *port, int *bit)
{
    const char *p = list;
    while (p && *p) {
        while (*p == ' ')
            p++;
        char *end;
        long k = strtol(p, &end, 10);
        if (end == p || *end != '=')
            return -1;
        p = end + 1;
        for (int i = 0; *p && *p != ' '; i++) {
            if (k == key && i == which && isupper((unsigned char)p[0]) && isdigit((unsigned char)p[1])) {
                *port = p[0];
                *bit = p[1] - '0';
                return 0;
            }
            while (*p && *p != '/' && *p != ' ')
                p++;
            if (*p == '/')
                p++;
        }
    }
    return -1;
}

/* the keys of a list ("1, 3, 4") into out */
static void list_keys(const char *list, char *out, int len)
{
    int n = 0;
    out[0] = 0;
    for (const char *p = list; *p && n < len; p++)
        if ((p == list || p[-1] == ' ') && isdigit((unsigned char)*p))
            n += snprintf(out + n, (size_t)(len - n), "%s%ld", n ? ", " : "", strtol(p, NULL, 10));
}

int avr_chip_oc_pin(const avr_chip_t *c, int t, char ch, char *port, int *bit)
{
    return ch >= 'A' && ch <= 'C' ? list_pin(c->timers16, t, ch - 'A', port, bit) : -1;
}

int avr_chip_int_pin(const avr_chip_t *c, int n, char *port, int *bit)
{
    return list_pin(c->ints, n, 0, port, bit);
}

int avr_chip_uart_pin(const avr_chip_t *c, int n, int which, char *port, int *bit)
{
    return list_pin(c->uarts, n, which, port, bit);
}

/* ---- the boards of the build ---- */

static const struct { const char *name, *mcu; } boards[] = {
#define AVR_BOARD_ROW(name, mcu) { name, mcu },
#include "board_list.h"
#undef AVR_BOARD_ROW
};

int avr_board_count(void)
{
    return (int)(sizeof boards / sizeof boards[0]);
}

const char *avr_board_name(int i)
{
    return boards[i].name;
}

const char *avr_board_mcu(int i)
{
    return boards[i].mcu;
}

int avr_board_find(const char *name)
{
    for (int i = 0; i < avr_board_count(); i++)
        if (strcmp(boards[i].name, name) == 0)
            return i;
    return -1;
}

void avr_board_names(char *out, int len)
{
    int n = 0;
    out[0] = 0;
    for (int i = 0; i < avr_board_count() && n < len; i++)
        n += snprintf(out + n, (size_t)(len - n), "%s%s", i ? ", " : "", boards[i].name);
}

/* ---- one board file ---- */

enum { F_MCU, F_F_CPU, F_FUSES, F_PWM_TIMER, F_PWM_LEFT, F_PWM_RIGHT, F_DRIVE_TWO_IN, F_MOTOR_PORT,
       F_LEFT_FWD_BIT, F_LEFT_REV_BIT, F_RIGHT_FWD_BIT, F_RIGHT_REV_BIT, F_ENC_LEFT_INT, F_ENC_RIGHT_INT,
       F_ENC_QUADRATURE, F_ENC_B_PORT, F_ENC_B_LEFT_BIT, F_ENC_B_RIGHT_BIT, F_ENC_RISING, F_UART,
       F_TICK_TIMER, F_FAULT_PORT, F_FAULT_BIT, F_COUNT };
static const char *const field_names[F_COUNT] = {
    "MCU", "F_CPU", "FUSES", "PWM_TIMER", "PWM_LEFT", "PWM_RIGHT", "DRIVE_TWO_IN", "MOTOR_PORT",
    "LEFT_FWD_BIT", "LEFT_REV_BIT", "RIGHT_FWD_BIT", "RIGHT_REV_BIT", "ENC_LEFT_INT", "ENC_RIGHT_INT",
    "ENC_QUADRATURE", "ENC_B_PORT", "ENC_B_LEFT_BIT", "ENC_B_RIGHT_BIT", "ENC_RISING", "UART",
    "TICK_TIMER", "FAULT_PORT", "FAULT_BIT" };

typedef struct {
    const char *file;
    char *err;
    int err_len;
    int line[F_COUNT];           /* 0: absent */
    char val[F_COUNT][128];
} reader_t;

__attribute__((format(printf, 3, 4)))
static int fail(reader_t *R, int f, const char *fmt, ...)
{
    char msg[400];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(msg, sizeof msg, fmt, ap);
    va_end(ap);
    if (R->line[f])
        snprintf(R->err, (size_t)R->err_len, "%s:%d: BOARD_%s: %s", R->file, R->line[f], field_names[f], msg);
    else
        snprintf(R->err, (size_t)R->err_len, "%s: BOARD_%s: %s", R->file, field_names[f], msg);
    return -1;
}

static int need(reader_t *R, int f, const char *what)
{
    return R->line[f] ? 0 : fail(R, f, "missing: a line '#define BOARD_%s %s'", field_names[f], what);
}

/* an integer field in [lo, hi] */
static int get_int(reader_t *R, int f, long lo, long hi, int *out)
{
    char *end;
    if (need(R, f, "N"))
        return -1;
    long v = strtol(R->val[f], &end, 0);
    if (end == R->val[f] || (*end && strcmp(end, "u") && strcmp(end, "U")) || v < lo || v > hi)
        return fail(R, f, "'%s' is not a number %ld..%ld", R->val[f], lo, hi);
    *out = (int)v;
    return 0;
}

/* a port letter of the chip */
static int get_port(reader_t *R, int f, const avr_chip_t *c, char *out)
{
    if (need(R, f, "X (a port letter)"))
        return -1;
    const char *v = R->val[f];
    if (!isupper((unsigned char)v[0]) || v[1])
        return fail(R, f, "'%s' is not a port letter (A, B, ...)", v);
    if (!strchr(c->ports, v[0]))
        return fail(R, f, "the %s has no port %c (its ports: %s)", c->name, v[0], c->ports);
    *out = v[0];
    return 0;
}

typedef struct {
    char port;
    int bit;
    int field;
    const char *what;
} pin_use_t;

int avr_board_load(avr_board_t *b, const char *path, char *err, int err_len)
{
    static reader_t R;
    memset(&R, 0, sizeof R);
    memset(b, 0, sizeof *b);
    R.file = path;
    R.err = err;
    R.err_len = err_len;
    snprintf(b->file, sizeof b->file, "%s", path);
    const char *base = strrchr(path, '/');
    base = base ? base + 1 : path;
    size_t n = strcspn(base, ".");
    if (n == 0 || n >= sizeof b->name) {
        snprintf(err, (size_t)err_len, "%s: not a board file name (boards/<name>.h)", path);
        return -1;
    }
    memcpy(b->name, base, n);
    FILE *f = fopen(path, "r");
    if (!f) {
        snprintf(err, (size_t)err_len, "%s: cannot open: %s", path, strerror(errno));
        return -1;
    }
    char line[512];
    int ln = 0;
    while (fgets(line, sizeof line, f)) {
        ln++;
        char key[64], val[120];
        if (sscanf(line, " #define BOARD_%63s %119[^\n]", key, val) != 2)
            continue;
        char *c = strstr(val, "/*");   /* the value without its comment */
        if (c)
            *c = 0;
        for (size_t k = strlen(val); k > 0 && isspace((unsigned char)val[k - 1]); k--)
            val[k - 1] = 0;
        int fi;
        for (fi = 0; fi < F_COUNT && strcmp(key, field_names[fi]) != 0; fi++)
            ;
        if (fi == F_COUNT) {
            fclose(f);
            snprintf(err, (size_t)err_len, "%s:%d: BOARD_%s: not a board field (fields: boards/generic.h)",
                     path, ln, key);
            return -1;
        }
        if (R.line[fi]) {
            fclose(f);
            snprintf(err, (size_t)err_len, "%s:%d: BOARD_%s: given twice (first on line %d)", path, ln, key,
                     R.line[fi]);
            return -1;
        }
        R.line[fi] = ln;
        snprintf(R.val[fi], sizeof R.val[fi], "%s", val);
    }
    fclose(f);

    if (need(&R, F_MCU, "atmega16"))
        return -1;
    b->chip = avr_chip_find(R.val[F_MCU]);
    if (!b->chip) {
        char names[512];
        avr_chip_names(names, sizeof names);
        return fail(&R, F_MCU, "'%s' is not a chip of boards/chips.h (%s)", R.val[F_MCU], names);
    }
    const avr_chip_t *c = b->chip;
    char *end;
    if (need(&R, F_F_CPU, "8000000UL"))
        return -1;
    unsigned long hz = strtoul(R.val[F_F_CPU], &end, 10);
    if (end == R.val[F_F_CPU] || (*end && strcmp(end, "UL") && strcmp(end, "ul") && strcmp(end, "L")) ||
        hz < 1000000ul || hz > 20000000ul)
        return fail(&R, F_F_CPU, "'%s' is not a clock of 1000000..20000000 Hz", R.val[F_F_CPU]);
    b->f_hz = (uint32_t)hz;
    /* Timer0's 10 ms tick: /64 x 10 or /1024 x 1 (hal_avr.c) */
    unsigned long tick = hz / 100ul;
    if (!(tick % 640ul == 0 && tick / 640ul <= 256ul) && !(tick % 1024ul == 0 && tick / 1024ul <= 256ul))
        return fail(&R, F_F_CPU, "%lu Hz gives no exact 10 ms tick on Timer0 (/64 x 10 or /1024 x 1): "
                    "use 8, 16 or 7.3728 MHz, or another multiple of 64 kHz up to 16.384 MHz", hz);
    if (need(&R, F_FUSES, "\"-U lfuse:w:0x..:m ...\"") || R.val[F_FUSES][0] != '"' ||
        R.val[F_FUSES][strlen(R.val[F_FUSES]) - 1] != '"' || strlen(R.val[F_FUSES]) < 2)
        return R.line[F_FUSES] ? fail(&R, F_FUSES, "a string in double quotes (avrdude's -U options)") : -1;

    char keys[64];
    if (get_int(&R, F_PWM_TIMER, 0, 9, &b->pwm_timer))
        return -1;
    char p;
    int bit;
    if (avr_chip_oc_pin(c, b->pwm_timer, 'A', &p, &bit)) {
        list_keys(c->timers16, keys, sizeof keys);
        return fail(&R, F_PWM_TIMER, "the %s has no 16-bit Timer%d (its 16-bit timers: %s)", c->name,
                    b->pwm_timer, keys);
    }
    static const int pwm_f[2] = { F_PWM_LEFT, F_PWM_RIGHT };
    for (int k = 0; k < 2; k++) {
        const char *v = R.val[pwm_f[k]];
        if (need(&R, pwm_f[k], "A (the timer's output compare channel)"))
            return -1;
        char *chp = k ? &b->pwm_right : &b->pwm_left;
        char *pp = k ? &b->pwm_right_port : &b->pwm_left_port;
        int *bp = k ? &b->pwm_right_bit : &b->pwm_left_bit;
        if (v[1] || !(v[0] >= 'A' && v[0] <= 'C'))
            return fail(&R, pwm_f[k], "'%s' is not a channel A, B or C", v);
        if (avr_chip_oc_pin(c, b->pwm_timer, v[0], pp, bp))
            return fail(&R, pwm_f[k], "Timer%d of the %s has no channel %c (OC%d%c)", b->pwm_timer, c->name,
                        v[0], b->pwm_timer, v[0]);
        *chp = v[0];
    }
    if (b->pwm_left == b->pwm_right)
        return fail(&R, F_PWM_RIGHT, "channel %c is the left motor's too", b->pwm_right);

    if (get_int(&R, F_DRIVE_TWO_IN, 0, 1, &b->two_in) || get_port(&R, F_MOTOR_PORT, c, &b->motor_port) ||
        get_int(&R, F_LEFT_FWD_BIT, 0, 7, &b->lf) || get_int(&R, F_RIGHT_FWD_BIT, 0, 7, &b->rf))
        return -1;
    b->lr = b->rr = -1;
    if (b->two_in && (get_int(&R, F_LEFT_REV_BIT, 0, 7, &b->lr) || get_int(&R, F_RIGHT_REV_BIT, 0, 7, &b->rr)))
        return -1;
    if (!b->two_in && (R.line[F_LEFT_REV_BIT] || R.line[F_RIGHT_REV_BIT]))
        return fail(&R, R.line[F_LEFT_REV_BIT] ? F_LEFT_REV_BIT : F_RIGHT_REV_BIT,
                    "only with BOARD_DRIVE_TWO_IN 1 (one direction pin per motor here)");

    static const int int_f[2] = { F_ENC_LEFT_INT, F_ENC_RIGHT_INT };
    for (int k = 0; k < 2; k++) {
        int *ip = k ? &b->enc_right_int : &b->enc_left_int;
        if (get_int(&R, int_f[k], 0, 7, ip))
            return -1;
        if (avr_chip_int_pin(c, *ip, k ? &b->enc_right_port : &b->enc_left_port,
                             k ? &b->enc_right_bit : &b->enc_left_bit)) {
            list_keys(c->ints, keys, sizeof keys);
            return fail(&R, int_f[k], "the %s has no INT%d (its external interrupts: %s)", c->name, *ip, keys);
        }
        /* the m16 layout's INT2 senses edges with one bit (ISC2), the HAL
         * sets INT0 and INT1 there */
        if (strcmp(c->regs, "m16") == 0 && *ip > 1)
            return fail(&R, int_f[k], "INT%d: on the %s the HAL takes INT0 and INT1 only", *ip, c->name);
    }
    if (b->enc_left_int == b->enc_right_int)
        return fail(&R, F_ENC_RIGHT_INT, "INT%d is the left encoder's too", b->enc_right_int);
    if (get_int(&R, F_ENC_QUADRATURE, 0, 1, &b->quadrature) || get_int(&R, F_ENC_RISING, 0, 1, &b->rising))
        return -1;
    b->b_left = b->b_right = -1;
    if (b->quadrature && (get_port(&R, F_ENC_B_PORT, c, &b->b_port) ||
                          get_int(&R, F_ENC_B_LEFT_BIT, 0, 7, &b->b_left) ||
                          get_int(&R, F_ENC_B_RIGHT_BIT, 0, 7, &b->b_right)))
        return -1;
    if (!b->quadrature && (R.line[F_ENC_B_PORT] || R.line[F_ENC_B_LEFT_BIT] || R.line[F_ENC_B_RIGHT_BIT]))
        return fail(&R, R.line[F_ENC_B_PORT] ? F_ENC_B_PORT : R.line[F_ENC_B_LEFT_BIT] ? F_ENC_B_LEFT_BIT
                                                                                        : F_ENC_B_RIGHT_BIT,
                    "only with BOARD_ENC_QUADRATURE 1 (single-channel encoders here)");

    if (get_int(&R, F_UART, 0, 9, &b->uart))
        return -1;
    char rx_p, tx_p;
    int rx_b, tx_b;
    if (avr_chip_uart_pin(c, b->uart, 0, &rx_p, &rx_b) || avr_chip_uart_pin(c, b->uart, 1, &tx_p, &tx_b)) {
        list_keys(c->uarts, keys, sizeof keys);
        return fail(&R, F_UART, "the %s has no USART%d (its USARTs: %s)", c->name, b->uart, keys);
    }
    if (get_int(&R, F_TICK_TIMER, 0, 9, &b->tick_timer))
        return -1;
    if (b->tick_timer != 0)
        return fail(&R, F_TICK_TIMER, "Timer%d: the HAL ticks on Timer0 (8-bit, CTC), which every chip of "
                    "boards/chips.h has", b->tick_timer);
    if (get_port(&R, F_FAULT_PORT, c, &b->fault_port) || get_int(&R, F_FAULT_BIT, 0, 7, &b->fault_bit))
        return -1;

    /* every pin on a port of the chip, and no pin for two things */
    pin_use_t use[16];
    int nu = 0;
    use[nu++] = (pin_use_t){ b->pwm_left_port, b->pwm_left_bit, F_PWM_LEFT, "the left PWM" };
    use[nu++] = (pin_use_t){ b->pwm_right_port, b->pwm_right_bit, F_PWM_RIGHT, "the right PWM" };
    use[nu++] = (pin_use_t){ b->motor_port, b->lf, F_LEFT_FWD_BIT, "the left direction" };
    use[nu++] = (pin_use_t){ b->motor_port, b->rf, F_RIGHT_FWD_BIT, "the right direction" };
    if (b->two_in) {
        use[nu++] = (pin_use_t){ b->motor_port, b->lr, F_LEFT_REV_BIT, "the left reverse input" };
        use[nu++] = (pin_use_t){ b->motor_port, b->rr, F_RIGHT_REV_BIT, "the right reverse input" };
    }
    use[nu++] = (pin_use_t){ b->enc_left_port, b->enc_left_bit, F_ENC_LEFT_INT, "the left encoder's A" };
    use[nu++] = (pin_use_t){ b->enc_right_port, b->enc_right_bit, F_ENC_RIGHT_INT, "the right encoder's A" };
    if (b->quadrature) {
        use[nu++] = (pin_use_t){ b->b_port, b->b_left, F_ENC_B_LEFT_BIT, "the left encoder's B" };
        use[nu++] = (pin_use_t){ b->b_port, b->b_right, F_ENC_B_RIGHT_BIT, "the right encoder's B" };
    }
    use[nu++] = (pin_use_t){ rx_p, rx_b, F_UART, "the USART's RXD" };
    use[nu++] = (pin_use_t){ tx_p, tx_b, F_UART, "the USART's TXD" };
    use[nu++] = (pin_use_t){ b->fault_port, b->fault_bit, F_FAULT_BIT, "the fault output" };
    /* ports the 28-pin chips have only in part: PC7 and PB6/PB7 (the crystal) */
    for (int i = 0; i < nu; i++) {
        if (strcmp(c->ports, "BCD") == 0 && use[i].port == 'C' && use[i].bit > 5)
            return fail(&R, use[i].field, "P%c%d (%s) does not exist on the %s (PC0..PC5; PC6 is RESET)",
                        use[i].port, use[i].bit, use[i].what, c->name);
        for (int j = 0; j < i; j++)
            if (use[i].port == use[j].port && use[i].bit == use[j].bit)
                return fail(&R, use[i].field, "P%c%d (%s) is also %s (BOARD_%s)", use[i].port, use[i].bit,
                            use[i].what, use[j].what, field_names[use[j].field]);
    }
    return 0;
}

/* the ports of a pin set and each one's mask, as X(port, mask) */
static void x_ports(FILE *f, const char *name, const char *ports, const int *bits, int n)
{
    char done[16] = "";
    fprintf(f, "#define %s(X)", name);
    for (int i = 0; i < n; i++) {
        if (strchr(done, ports[i]))
            continue;
        unsigned mask = 0;
        for (int j = i; j < n; j++)
            if (ports[j] == ports[i])
                mask |= 1u << bits[j];
        fprintf(f, " X(%c, 0x%02xu)", ports[i], mask);
        done[strlen(done)] = ports[i];
    }
    fprintf(f, "\n");
}

int avr_board_write_header(const avr_board_t *b, const char *board_include, const char *out_path)
{
    char tmp[600];
    snprintf(tmp, sizeof tmp, "%s.tmp", out_path);
    FILE *f = fopen(tmp, "w");
    if (!f)
        return -1;
    fprintf(f, "/* generated by board-check from %s and its chip's row in boards/chips.h (%s):\n"
               " * do not edit. The HAL (hal_avr.c) includes it as AVR_BOARD_H. */\n"
               "#include \"%s\"\n", b->file, b->chip->name, board_include);
    fprintf(f, "#define AVR_BOARD_NAME \"%s\"\n", b->name);
    char pp[2] = { b->pwm_left_port, b->pwm_right_port };
    int pb[2] = { b->pwm_left_bit, b->pwm_right_bit };
    fprintf(f, "/* the PWM pins: OC%d%c = P%c%d, OC%d%c = P%c%d */\n", b->pwm_timer, b->pwm_left, pp[0], pb[0],
            b->pwm_timer, b->pwm_right, pp[1], pb[1]);
    x_ports(f, "AVR_PWM_PINS", pp, pb, 2);
    char ep[4] = { b->enc_left_port, b->enc_right_port, b->b_port, b->b_port };
    int eb[4] = { b->enc_left_bit, b->enc_right_bit, b->b_left, b->b_right };
    fprintf(f, "/* the encoder inputs (pull-ups on): INT%d = P%c%d, INT%d = P%c%d%s */\n", b->enc_left_int,
            ep[0], eb[0], b->enc_right_int, ep[1], eb[1], b->quadrature ? ", the B channels" : "");
    x_ports(f, "AVR_ENC_IN_PINS", ep, eb, b->quadrature ? 4 : 2);
    int rc = fclose(f);
    return rc || rename(tmp, out_path) ? -1 : 0;
}

/* ---- a new board file ---- */

/* pins a new board should not take: the crystal (PB6/PB7 on the 28-pin
 * chips), JTAG (PC2-PC5 on the 40-pin ones, until the fuse turns it off),
 * RESET (PC6) */
static int pin_avoided(const avr_chip_t *c, char port, int bit)
{
    if (strcmp(c->ports, "BCD") == 0)
        return (port == 'B' && bit >= 6) || (port == 'C' && bit >= 6);
    if (strcmp(c->ports, "ABCD") == 0)
        return port == 'C' && bit >= 2 && bit <= 5;
    return 0;
}

int avr_board_template(const avr_chip_t *c, const char *name, FILE *out)
{
    char used[26][8] = { { 0 } };
    char p, l_port, r_port, ports[2];
    int bit, l_bit, r_bit, timer = (int)strtol(c->timers16, NULL, 10), ints[2], n = 0;
    if (avr_chip_oc_pin(c, timer, 'A', &l_port, &l_bit) || avr_chip_oc_pin(c, timer, 'B', &r_port, &r_bit))
        return -1;
    used[l_port - 'A'][l_bit] = used[r_port - 'A'][r_bit] = 1;
    /* the first two external interrupts the HAL takes */
    for (int k = 0; k < 8 && n < 2; k++)
        if (avr_chip_int_pin(c, k, &p, &bit) == 0 && !(strcmp(c->regs, "m16") == 0 && k > 1)) {
            ints[n++] = k;
            used[p - 'A'][bit] = 1;
        }
    if (n < 2)
        return -1;
    for (int w = 0; w < 2; w++)
        if (avr_chip_uart_pin(c, 0, w, &p, &bit) == 0)
            used[p - 'A'][bit] = 1;
    /* two free pins on one port for the directions, two for the B channels, one for the fault LED */
    static const int need_of[3] = { 2, 2, 1 };
    int pick[5][2], np = 0;
    for (int want = 0; want < 3; want++) {
        int need = need_of[want], done = 0;
        for (const char *q = c->ports; *q && !done; q++) {
            int got[2], g = 0;
            for (int b2 = 0; b2 < 8 && g < need; b2++)
                if (!used[*q - 'A'][b2] && !pin_avoided(c, *q, b2))
                    got[g++] = b2;
            if (g < need)
                continue;
            for (int i = 0; i < need; i++) {
                pick[np][0] = *q;
                pick[np++][1] = got[i];
                used[*q - 'A'][got[i]] = 1;
            }
            done = 1;
        }
        if (!done)
            return -1;
    }
    ports[0] = (char)pick[0][0];
    ports[1] = (char)pick[2][0];
    fprintf(out,
            "/* board %s: an %s. Written by make new-board from the chip's row of\n"
            " * boards/chips.h: every pin below is one the chip has and no other field\n"
            " * takes; change them to your board's wiring (docs/porting.md), then\n"
            " *     build/bin/board-check boards/%s.h      (each field against the chip)\n"
            " *     make firmware BOARD=%s                 (the image and its size)\n"
            " * The fields: boards/generic.h and docs/hardware.md section 1.\n"
            " */\n"
            "#define BOARD_MCU %s\n"
            "#define BOARD_F_CPU 16000000UL      /* the clock [Hz]: 8 or 16 MHz, 7.3728 MHz, ... */\n"
            "#define BOARD_FUSES \"\"              /* avrdude -U options for make flash FUSES=1 */\n\n"
            "#define BOARD_PWM_TIMER %d           /* a 16-bit timer: fast PWM at 20 kHz */\n"
            "#define BOARD_PWM_LEFT A            /* OC%dA (P%c%d): the left motor's PWM */\n"
            "#define BOARD_PWM_RIGHT B           /* OC%dB (P%c%d): the right's */\n"
            "#define BOARD_DRIVE_TWO_IN 0        /* 0: one direction pin per motor (PWM + DIR); 1: two (L293D) */\n"
            "#define BOARD_MOTOR_PORT %c\n"
            "#define BOARD_LEFT_FWD_BIT %d        /* 1 = forward */\n"
            "#define BOARD_RIGHT_FWD_BIT %d\n\n"
            "#define BOARD_ENC_LEFT_INT %d        /* the left encoder's A channel on INT%d */\n"
            "#define BOARD_ENC_RIGHT_INT %d\n"
            "#define BOARD_ENC_QUADRATURE 1      /* 0: single channel (the sign from the commanded direction) */\n"
            "#define BOARD_ENC_B_PORT %c          /* the B channels: low at A's edge = forward */\n"
            "#define BOARD_ENC_B_LEFT_BIT %d\n"
            "#define BOARD_ENC_B_RIGHT_BIT %d\n"
            "#define BOARD_ENC_RISING 1          /* count rising edges (0: falling) */\n\n"
            "#define BOARD_UART 0                /* the radio link, 38400 8N1 */\n"
            "#define BOARD_TICK_TIMER 0          /* Timer0, CTC: the 10 ms control tick */\n\n"
            "#define BOARD_FAULT_PORT %c\n"
            "#define BOARD_FAULT_BIT %d           /* an LED, set by hal_fault() */\n",
            name, c->name, name, name, c->name, timer, timer, l_port, l_bit, timer, r_port, r_bit, ports[0], pick[0][1],
            pick[1][1], ints[0], ints[0], ints[1], ports[1], pick[2][1], pick[3][1], (char)pick[4][0], pick[4][1]);
    return 0;
}
