/* participant: one side of the lockstep (see lcmtypes/sim_tick_t.lcm),
 * written once for every process that takes part in it.
 *
 * The arena publishes SIM_TICK k; a participant works on k and answers on
 * SIM_ACK_<name>. This helper receives the ticks and decides what each one
 * means for us:
 *   - another run's tick (run_id differs) or a malformed one: counted on
 *     SIM_TICK (bus.h) and ignored;
 *   - tick -1 of our run: the run has ended;
 *   - a repeat of the tick we last acked: our ack went missing, so the
 *     stored ack is published again and no work is done;
 *   - a tick we do not take part in (lockstep_takes_part()), or an older
 *     one: ignored;
 *   - the next tick we take part in: handed to the caller to work on;
 *   - any later tick we take part in: impossible (the arena cannot pass a
 *     tick we have not acked), so counted and ignored.
 *
 * Ownership: the participant owns the decoded tick (participant_tick())
 * until the next call of participant_wait(); the caller owns the arrays
 * an ack points to until the next participant_ack().
 */
#ifndef PARTICIPANT_H
#define PARTICIPANT_H

#include <stdint.h>

#include "channel.h"
#include "ftb_sim_ack_t.h"
#include "ftb_sim_tick_t.h"
#include "transport.h"

typedef struct {
    const char *who;            /* for messages: "cc" */
    int64_t run_id;             /* ours (cli.run_id) */
    int tick_ms;                /* the scenario's tick */
    double period_ms;           /* we work in the ticks lockstep_takes_part(tick, tick_ms, period_ms) */
} participant_cfg_t;

typedef struct {
    participant_cfg_t cfg;
    tx_t *tx;                   /* the bus, or one process (transport.h) */
    char ack_channel[CHANNEL_LEN];   /* SIM_ACK_<name> */
    int32_t acked_tick;         /* last tick we acked, -1 before the first */
    int64_t latest_utime;       /* utime of the newest valid tick of our run seen [us] */
    long ticks_seen;            /* valid ticks of our run received, repeats included */
    int have_tick;              /* tick holds a new tick to work on */
    int ended;                  /* tick -1 of our run arrived */
    ftb_sim_tick_t tick;        /* the tick to work on (decoded; valid while have_tick or after) */
    int have_decoded;           /* tick holds decoded arrays to clean up */
    ftb_sim_ack_t ack;          /* the last ack sent: repeats of its tick get it again */
} participant_t;

/* Subscribe to SIM_TICK on tx and set up. name is the ack channel's suffix
 * ("CC" -> SIM_ACK_CC). Returns 0, or -1 if the subscription failed. */
int participant_init(participant_t *p, tx_t *tx, const char *name, const participant_cfg_t *cfg);

/* Handle one SIM_TICK message (what the SIM_TICK subscription calls; public
 * for the fuzz target). */
void participant_on_tick(participant_t *p, const char *channel, const void *data, int len);

/* Wait for the next tick to work on. Returns 1 (a tick: participant_tick()),
 * 0 the run has ended, -1 LCM failed, -2 no valid SIM_TICK for silence_s of
 * wall time. Over LCM only. */
int participant_wait(participant_t *p, double silence_s);

/* In one process (no waiting; the tick was delivered when the arena
 * published it): 1 a tick to work on (participant_tick()), 0 the run has
 * ended, 2 none for us this time. */
int participant_take(participant_t *p);

/* The tick to work on; valid until the next participant_wait(). */
static inline const ftb_sim_tick_t *participant_tick(const participant_t *p) { return &p->tick; }

/* A radio delivery's receivers (sim_radio_rx_t.to_mask: bit i of word i/16
 * = robot i of the tick): 1 if its mask fits a tick of n_robots robots (no
 * mask at all, or exactly (n_robots + 15) / 16 words with no bit beyond the
 * robots), 0 if not (the delivery is refused, counted by the caller). */
static inline int participant_mask_fits(const ftb_sim_radio_rx_t *rx, int n_robots)
{
    int n_words = (n_robots + 15) / 16, spare = n_robots % 16;
    return rx->n_mask == 0 ||
           (rx->n_mask == n_words && !(spare && (uint16_t)rx->to_mask[n_words - 1] >> spare));
}
/* 1 if robot index (its place in the tick's robots[]) is a receiver. */
static inline int participant_mask_has(const ftb_sim_radio_rx_t *rx, int index)
{
    return rx->n_mask > index / 16 && (((uint16_t)rx->to_mask[index / 16] >> (index % 16)) & 1);
}

/* Publish ack (its utime, run_id and tick are set here to the current
 * tick's) and keep it for repeats. */
void participant_ack(participant_t *p, ftb_sim_ack_t *ack);

/* Release the decoded tick (at the end). */
void participant_done(participant_t *p);

#endif
