/* avrsim: see avrsim.h. */
#include "avrsim.h"
#include "board.h"

#include <stdio.h>
#include <string.h>

#include <avr_ioport.h>
#include <avr_timer.h>
#include <avr_uart.h>
#include <sim_cycle_timers.h>
#include <sim_elf.h>

#define AVRSIM_PAINT 0xA5u

/* ATmega16 TCCR0: data-space address (I/O 0x33 + 0x20) and its WGM bits */
#define M16_TCCR0 0x53u
#define M16_WGM00 6u
#define M16_WGM01 3u

int avrsim_fix_model(avr_t *avr, const char *mcu)
{
    const avr_chip_t *c = avr_chip_find(mcu);
    if (!c || strcmp(c->regs, "m16") != 0)   /* the ATmega16/32 layout: TCCR0 at 0x53 */
        return 0;
    for (avr_io_t *io = avr->io_port; io; io = io->next) {
        if (strcmp(io->kind, "timer") != 0)
            continue;
        avr_timer_t *t = (avr_timer_t *)io;   /* io is its first member */
        if (t->name != '0' || t->wgm[0].reg)
            continue;
        t->wgm[0] = (avr_regbit_t)AVR_IO_REGBIT(M16_TCCR0, M16_WGM00);
        t->wgm[1] = (avr_regbit_t)AVR_IO_REGBIT(M16_TCCR0, M16_WGM01);
        t->wgm_op[2] = (avr_timer_wgm_t)AVR_TIMER_WGM_CTC();
        t->wgm_op[3] = (avr_timer_wgm_t)AVR_TIMER_WGM_FASTPWM8();
        /* TCCR0 already has the timer's write handler (its CS bits), which
         * reads the WGM bits at every write */
        return 1;
    }
    return 0;
}

/* no real-time pacing while the AVR sleeps: simulated time only */
static void avrsim_sleep_none(avr_t *avr, avr_cycle_count_t how_long)
{
    (void)avr; (void)how_long;
}

int avrsim_open(avrsim_t *s, const char *elf_path, const char *mcu, uint32_t f_hz,
                char *err, int err_len)
{
    elf_firmware_t fw;
    memset(s, 0, sizeof *s);
    memset(&fw, 0, sizeof fw);
    const avr_chip_t *chip = avr_chip_find(mcu);
    if (!chip) {
        char names[512];
        avr_chip_names(names, sizeof names);
        snprintf(err, (size_t)err_len, "unknown MCU '%s' (boards/chips.h: %s)", mcu, names);
        return -1;
    }
    if (elf_read_firmware(elf_path, &fw) != 0) {
        snprintf(err, (size_t)err_len, "%s: cannot read the ELF image", elf_path);
        return -1;
    }
    s->avr = avr_make_mcu_by_name(chip->simavr);
    if (!s->avr || avr_init(s->avr) != 0) {
        snprintf(err, (size_t)err_len, "simavr has no %s (the core of %s)", chip->simavr, mcu);
        return -1;
    }
    s->avr->log = 0;
    s->avr->sleep = avrsim_sleep_none;
    s->model_fixed = avrsim_fix_model(s->avr, mcu);
    fw.frequency = f_hz;
    avr_load_firmware(s->avr, &fw);
    s->avr->frequency = f_hz;
    s->f_hz = f_hz;
    s->ram_start = s->avr->ioend + 1;   /* the first SRAM address: 0x60 (m16) .. 0x200 (m2560) */
    s->static_end = s->ram_start + (int)(fw.datasize + fw.bsssize);
    for (uint32_t i = 0; i < fw.symbolcount; i++)
        if (strcmp(fw.symbol[i]->symbol, "robot_step") == 0)
            s->step_pc = fw.symbol[i]->addr;
    s->tick_cycles = f_hz / 100u;
    for (int a = s->static_end; a <= s->avr->ramend; a++)
        s->avr->data[a] = AVRSIM_PAINT;
    uint32_t flags = 0;
    avr_ioctl(s->avr, AVR_IOCTL_UART_GET_FLAGS('0'), &flags);
    flags &= ~(uint32_t)AVR_UART_FLAG_STDIO;
    avr_ioctl(s->avr, AVR_IOCTL_UART_SET_FLAGS('0'), &flags);
    for (avr_io_t *io = s->avr->io_port; io; io = io->next)
        if (strcmp(io->kind, "uart") == 0 && ((avr_uart_t *)io)->name == '0')
            s->uart0 = (avr_uart_t *)io;   /* io is its first member */
    if (!s->uart0) {
        snprintf(err, (size_t)err_len, "simavr's %s has no UART 0", mcu);
        return -1;
    }
    return 0;
}

int avrsim_uart_byte_time(avrsim_t *s, uint32_t baud)
{
    avr_cycle_count_t want = (avr_cycle_count_t)s->f_hz * 10u / baud;
    if (s->uart0->cycles_per_byte == want)
        return 0;
    s->uart0->cycles_per_byte = want;
    return 1;
}

int avrsim_uart_rx_full(const avrsim_t *s)
{
    /* uart_fifo_isfull() of simavr's fifo_declare.h (its functions are
     * defined inside simavr only) */
    const uart_fifo_t *f = &s->uart0->input;
    return ((f->write + 1u) & (uart_fifo_fifo_size - 1u)) == f->read;
}

int avrsim_stack_used(const avrsim_t *s)
{
    for (int a = s->static_end; a <= s->avr->ramend; a++)
        if (s->avr->data[a] != AVRSIM_PAINT)
            return s->avr->ramend + 1 - a;
    return 0;
}

int avrsim_stack_room(const avrsim_t *s)
{
    return s->avr->ramend + 1 - s->static_end;
}

/* a cycle timer at the end of the slice: a sleeping AVR wakes there
 * instead of sleeping past it */
static avr_cycle_count_t avrsim_wake(avr_t *avr, avr_cycle_count_t when, void *param)
{
    (void)avr; (void)when; (void)param;
    return 0;   /* once */
}

static void cycles_add(avrsim_cycles_t *c, avr_cycle_count_t v)
{
    if (v > c->max)
        c->max = v;
    c->sum += v;
    c->n++;
}

/* after one step of avr_run from cycle c0 (awake before it: the cycles ran code) */
static void avrsim_measure(avrsim_t *s, avr_cycle_count_t c0, int was_awake)
{
    avr_t *avr = s->avr;
    avr_cycle_count_t w = avr->cycle / s->tick_cycles, ran = was_awake ? avr->cycle - c0 : 0;
    if (w != s->busy_window) {   /* into a later window: the one counted is finished */
        cycles_add(&s->busy, s->busy_now + ran);
        for (avr_cycle_count_t k = s->busy_window + 1; k < w; k++)
            cycles_add(&s->busy, 0);              /* slept through */
        s->busy_now = 0;
        s->busy_window = w;
    } else {
        s->busy_now += ran;
    }
    if (!s->step_pc)
        return;
    uint16_t sp = (uint16_t)(avr->data[R_SPL] | avr->data[R_SPH] << 8);
    if (!s->in_step && avr->pc == s->step_pc) {
        s->in_step = 1;
        s->step_sp = sp;
        s->step_t0 = avr->cycle;
    } else if (s->in_step && sp > s->step_sp) {   /* its ret popped the return address */
        s->in_step = 0;
        cycles_add(&s->step, avr->cycle - s->step_t0);
    }
}

int avrsim_run_until(avrsim_t *s, avr_cycle_count_t until_cycle)
{
    avr_t *avr = s->avr;
    if (until_cycle > avr->cycle)
        avr_cycle_timer_register(avr, until_cycle - avr->cycle, avrsim_wake, NULL);
    while (avr->cycle < until_cycle) {
        int st = avrsim_step(s);
        if (st)
            return st;
    }
    return 0;
}

int avrsim_step(avrsim_t *s)
{
    avr_cycle_count_t c0 = s->avr->cycle;
    int awake = s->avr->state == cpu_Running;
    int st = avr_run(s->avr);
    if (st == cpu_Crashed || st == cpu_Done)
        return st;
    avrsim_measure(s, c0, awake);
    return 0;
}

void avrsim_cycles_text(const avrsim_t *s, char *out, int len)
{
    double ms = 1e3 / s->f_hz, tick = (double)s->tick_cycles;
    snprintf(out, (size_t)len, "robot_step: worst %llu cycles (%.2f ms), mean %.0f over %ld calls; "
             "awake per 10 ms tick: worst %llu cycles (%.1f %% of the tick's %llu), mean %.0f (%.1f %%)",
             (unsigned long long)s->step.max, s->step.max * ms, s->step.n ? (double)s->step.sum / s->step.n : 0.0,
             s->step.n, (unsigned long long)s->busy.max, 100.0 * s->busy.max / tick,
             (unsigned long long)s->tick_cycles, s->busy.n ? (double)s->busy.sum / s->busy.n : 0.0,
             s->busy.n ? 100.0 * s->busy.sum / s->busy.n / tick : 0.0);
}

static avr_io_t *avrsim_io(const avrsim_t *s, const char *kind, char name)
{
    for (avr_io_t *io = s->avr->io_port; io; io = io->next) {
        if (strcmp(io->kind, kind) != 0)
            continue;
        if (strcmp(kind, "port") == 0 ? ((avr_ioport_t *)io)->name == name : ((avr_timer_t *)io)->name == name)
            return io;
    }
    return NULL;
}

int avrsim_port_addr(const avrsim_t *s, char port)
{
    avr_ioport_t *p = (avr_ioport_t *)avrsim_io(s, "port", port);
    return p ? (int)p->r_port : -1;
}

int avrsim_timer_addrs(const avrsim_t *s, int timer, char ch_left, char ch_right, int *ocr_left,
                       int *ocr_right, int *icr)
{
    avr_timer_t *t = (avr_timer_t *)avrsim_io(s, "timer", (char)('0' + timer));
    if (!t || !t->r_icr || ch_left < 'A' || ch_left > 'C' || ch_right < 'A' || ch_right > 'C' ||
        !t->comp[ch_left - 'A'].r_ocr || !t->comp[ch_right - 'A'].r_ocr)
        return -1;
    *ocr_left = t->comp[ch_left - 'A'].r_ocr;
    *ocr_right = t->comp[ch_right - 'A'].r_ocr;
    *icr = t->r_icr;
    return 0;
}
