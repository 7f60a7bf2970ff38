/* participant: see participant.h. */
#include "participant.h"

#include <stdio.h>
#include <string.h>

#include "bus.h"
#include "lockstep.h"
#include "msg_sim_tick_lcm.h"   /* build/proto: the count walk before lcm-gen allocates */

static void on_tick_msg(void *user, const char *channel, const void *data, int len)
{
    participant_on_tick(user, channel, data, len);
}

int participant_init(participant_t *p, tx_t *tx, const char *name, const participant_cfg_t *cfg)
{
    memset(p, 0, sizeof *p);
    p->cfg = *cfg;
    p->tx = tx;
    snprintf(p->ack_channel, sizeof p->ack_channel, "SIM_ACK_%s", name);
    p->acked_tick = -1;
    p->latest_utime = -1;
    return tx_subscribe(tx, "SIM_TICK", on_tick_msg, p, 0);
}

/* The first tick after `after` that we take part in. */
static int32_t next_tick(const participant_t *p, int32_t after)
{
    int32_t k = after + 1;
    while (k < INT32_MAX && !lockstep_takes_part(k, p->cfg.tick_ms, p->cfg.period_ms))
        k++;
    return k;
}

void participant_on_tick(participant_t *p, const char *channel, const void *data, int len)
{
    ftb_sim_tick_t t;
    /* counts first: lcm-gen's decoder allocates each array before it checks its bytes (and leaks
     * on a later failure), so a stream of ticks with big counts grew a process by hundreds of MB */
    if (!msg_sim_tick_fits(data, len)) {
        bus_reject(p->cfg.who, channel, "counts (n_robots, n_ranges, n_radio, n_objects) do not fit the "
                                        "message or its limits");
        return;
    }
    if (ftb_sim_tick_t_decode(data, 0, len, &t) < 0) {
        bus_bad_message(p->cfg.who, channel, len);
        return;
    }
    char why[128] = "";
    int64_t period_us = (int64_t)p->cfg.tick_ms * 1000;
    if (t.run_id != p->cfg.run_id)
        snprintf(why, sizeof why, "run_id %lld is not this run's %lld", (long long)t.run_id,
                 (long long)p->cfg.run_id);
    else if (t.tick < -1 || t.period_us != period_us || t.utime < 0 ||
             (t.tick >= 0 && t.utime != t.tick * period_us))
        snprintf(why, sizeof why, "tick %ld, utime %lld us, period %ld us do not fit tick_ms %d",
                 (long)t.tick, (long long)t.utime, (long)t.period_us, p->cfg.tick_ms);
    else if (t.tick > p->acked_tick && lockstep_takes_part(t.tick, p->cfg.tick_ms, p->cfg.period_ms) &&
             t.tick != next_tick(p, p->acked_tick))
        snprintf(why, sizeof why, "tick %ld skips our tick %ld, which we have not acked", (long)t.tick,
                 (long)next_tick(p, p->acked_tick));
    if (why[0]) {
        bus_reject(p->cfg.who, channel, why);
        ftb_sim_tick_t_decode_cleanup(&t);
        return;
    }
    p->ticks_seen++;
    if (t.tick >= 0 && t.utime > p->latest_utime)
        p->latest_utime = t.utime;
    if (t.tick < 0) {
        p->ended = 1;
    } else if (t.tick == p->acked_tick) {
        TX_PUBLISH(p->tx, ftb_sim_ack_t, p->ack_channel, &p->ack);   /* our ack went missing */
    } else if (t.tick > p->acked_tick && !p->have_tick &&
               lockstep_takes_part(t.tick, p->cfg.tick_ms, p->cfg.period_ms)) {
        if (p->have_decoded)
            ftb_sim_tick_t_decode_cleanup(&p->tick);
        p->tick = t;
        p->have_decoded = 1;
        p->have_tick = 1;
        return;   /* kept: p->tick owns t's arrays now */
    }
    ftb_sim_tick_t_decode_cleanup(&t);
}

int participant_wait(participant_t *p, double silence_s)
{
    p->have_tick = 0;
    double last_rx = bus_wall_s();
    long seen = p->ticks_seen;
    while (!p->have_tick && !p->ended) {
        int rc = lcm_handle_timeout(tx_lcm_of(p->tx), 100);
        if (rc < 0)
            return -1;
        if (p->ticks_seen != seen) {
            seen = p->ticks_seen;
            last_rx = bus_wall_s();
        } else if (bus_wall_s() - last_rx > silence_s) {
            return -2;
        }
    }
    return p->have_tick ? 1 : 0;
}

int participant_take(participant_t *p)
{
    if (p->have_tick) {
        p->have_tick = 0;
        return 1;
    }
    return p->ended ? 0 : 2;
}

void participant_ack(participant_t *p, ftb_sim_ack_t *ack)
{
    ack->utime = p->tick.utime;
    ack->run_id = p->cfg.run_id;
    ack->tick = p->tick.tick;
    TX_PUBLISH(p->tx, ftb_sim_ack_t, p->ack_channel, ack);
    p->ack = *ack;
    p->acked_tick = ack->tick;
}

void participant_done(participant_t *p)
{
    if (p->have_decoded)
        ftb_sim_tick_t_decode_cleanup(&p->tick);
    p->have_decoded = 0;
}
