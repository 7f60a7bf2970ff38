/* cc_lockstep: the command center's part of a lockstep tick (cc.h). */
#include <unistd.h>

#include "cc.h"

void cc_progress_init(cc_t *c)
{
    c->tty = isatty(STDOUT_FILENO);
    /* On a terminal redraw about 10 times a second of sim time; else every CC_PRINT_EVERY_S. */
    c->print_every_s = c->tty ? 0.1 : CC_PRINT_EVERY_S;
    c->next_print_s = 0;
    c->done_reported = 0;
    c->printed_utime = -1;
}

void cc_tick(cc_t *c)
{
    const ftb_sim_tick_t *t = participant_tick(&c->part);
    c->utime = t->utime;
    ftb_sim_ack_t ack = { 0 };
    if (t->tick == 0) {   /* the start barrier (see sim_tick_t.lcm): ack only */
        participant_ack(&c->part, &ack);
        return;
    }
    double now_s = (double)c->utime * 1e-6;
    int all_done = cc_step(c, now_s);
    if (!c->quiet && (now_s >= c->next_print_s || (all_done && !c->done_reported))) {
        cc_print_progress(c, c->tty, now_s);
        c->printed_utime = c->utime;
        c->next_print_s = now_s + c->print_every_s;
        c->done_reported = all_done;
    }
    ack.flags = (int8_t)((c->failed ? FTB_SIM_ACK_T_FLAG_FAILED : 0) | (all_done ? FTB_SIM_ACK_T_FLAG_DONE : 0));
    participant_ack(&c->part, &ack);
}

void cc_progress_end(cc_t *c)
{
    /* the last block once: not again when the last tick's block is already out */
    if (!c->quiet && c->utime != c->printed_utime)
        cc_print_progress(c, c->tty, (double)c->utime * 1e-6);
}
