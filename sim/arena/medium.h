/* medium: the arena as the robots' radio medium (sim only).
 *
 * Every RADIO_Rnn transmission heard while the arena waits for the acks of
 * tick k is checked (decodes as radio_msg_t, from_id matches the channel and
 * is a robot of the scenario, kind known, floats finite; otherwise counted
 * and ignored, rejects.h) and belongs to tick k: a robot sends its radio
 * before its ack. When tick k closes (all acks in, before its physics), the
 * tick's transmissions are put in a fixed order (sender id, then seq; exact
 * repeats dropped), and each goes to every other robot within range_mm of
 * the sender's TRUE position at send time, unless that link loses it: each
 * link (from, to) draws from its own stream of the master seed, so the same
 * seed loses the same messages whatever else happens in the run. A
 * transmission is delivered in the SIM_TICK of the first tick at or after
 * send time + latency_ms, and never before tick k + 1, once per tick with
 * all its receivers (a bit per robot index, the SIM_TICK's robots[] order:
 * sim_radio_rx_t). Cost: O(N) messages per tick, O(N^2) distance checks in
 * the arena.
 */
#ifndef MEDIUM_H
#define MEDIUM_H

#include <stdint.h>

#include "ftb_sim_radio_rx_t.h"
#include "physics.h"
#include "rejects.h"
#include "rng.h"
#include "scenario.h"

#define MEDIUM_MAX_PER_TICK (4 * SCN_MAX_ROBOTS)   /* transmissions heard in one tick */
#define MEDIUM_MAX_PENDING  4096                   /* in flight (latency) */
#define MEDIUM_MASK_WORDS   ((SCN_MAX_ROBOTS + 63) / 64)   /* receivers: a bit per robot index */

typedef struct {
    ftb_radio_msg_t msg;
    int32_t sent_tick;
    int32_t deliver_tick;
    int from;                              /* the sender's robot index */
    uint64_t to_mask[MEDIUM_MASK_WORDS];   /* receivers, bit = robot index */
} medium_tx_t;

typedef struct {
    long delivered;               /* in a SIM_TICK that went out */
    long lost;                    /* in range, lost on the link */
} medium_link_t;                  /* out of range: neither; still in flight at the end: neither */

typedef struct {
    const scenario_t *scn;        /* not owned */
    rejects_t *rejects;           /* not owned */
    int by_id[SCN_MAX_ROBOTS];    /* robot indices in ascending id order */
    int n_fresh;
    ftb_radio_msg_t fresh[MEDIUM_MAX_PER_TICK];   /* heard in the open tick */
    int n_pending;
    medium_tx_t pending[MEDIUM_MAX_PENDING];      /* in send order */
    medium_link_t links[SCN_MAX_ROBOTS][SCN_MAX_ROBOTS];   /* [from index][to index] */
    rng_t link_rng[SCN_MAX_ROBOTS][SCN_MAX_ROBOTS];
    long heard, overflow;         /* accepted transmissions; dropped for want of room */
    /* what medium_deliveries() returns (valid until the next call) */
    ftb_sim_radio_rx_t out[MEDIUM_MAX_PER_TICK];
    int16_t out_mask[MEDIUM_MAX_PER_TICK][(SCN_MAX_ROBOTS + 15) / 16];
} medium_t;

void medium_init(medium_t *m, const scenario_t *s, rejects_t *rejects);

/* A message on channel (RADIO_R...) while the arena waits for tick `tick`. */
void medium_receive(medium_t *m, const char *channel, const void *data, int len, int32_t tick);

/* Tick `tick` closes: route its transmissions from the world's current
 * (send-time) truth. */
void medium_close_tick(medium_t *m, int32_t tick, const phys_world_t *w);

/* The transmissions delivered in the SIM_TICK of tick `tick`; *out points
 * into m. Returns their number. */
int medium_deliveries(medium_t *m, int32_t tick, ftb_sim_radio_rx_t **out);

#endif
