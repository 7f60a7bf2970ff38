/* medium: see medium.h. */
#include "medium.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "channel.h"
#include "msg_radio_msg_lcm.h"   /* generated (proto/msggen.py): the field checks */

/* Stream ids of the link rngs: apart from the sensors' (robot index * 8 +
 * source), keyed by robot ids so they do not depend on the robot order. */
#define LINK_STREAM(from_id, to_id) ((0x5241ULL << 32) | ((uint64_t)(from_id) << 8) | (uint64_t)(to_id))

static int cmp_by_id(const void *a, const void *b, const scenario_t *s)
{
    return s->robots[*(const int *)a].id - s->robots[*(const int *)b].id;
}

void medium_init(medium_t *m, const scenario_t *s, rejects_t *rejects)
{
    memset(m, 0, sizeof *m);
    m->scn = s;
    m->rejects = rejects;
    for (int i = 0; i < s->n_robots; i++)
        m->by_id[i] = i;
    for (int i = 1; i < s->n_robots; i++)   /* insertion sort: a few dozen ids */
        for (int j = i; j > 0 && cmp_by_id(&m->by_id[j - 1], &m->by_id[j], s) > 0; j--) {
            int t = m->by_id[j];
            m->by_id[j] = m->by_id[j - 1];
            m->by_id[j - 1] = t;
        }
    for (int i = 0; i < s->n_robots; i++)
        for (int j = 0; j < s->n_robots; j++)
            rng_init(&m->link_rng[i][j], s->seed, LINK_STREAM(s->robots[i].id, s->robots[j].id));
}

void medium_receive(medium_t *m, const char *channel, const void *data, int len, int32_t tick)
{
    (void)tick;
    ftb_radio_msg_t msg;
    char detail[96];
    int bad;
    if (ftb_radio_msg_t_decode(data, 0, len, &msg) < 0) {   /* a trailer after it is allowed */
        snprintf(detail, sizeof detail, "%d bytes", len);
        rejects_add(m->rejects, channel, "not a radio_msg_t or truncated", detail);
        return;
    }
    if (channel_robot_id(channel, "RADIO_") != msg.from_id) {
        snprintf(detail, sizeof detail, "from_id %d", msg.from_id);
        rejects_add(m->rejects, channel, "from_id does not match the channel", detail);
        return;
    }
    if (scenario_robot_index(m->scn, msg.from_id) < 0) {
        snprintf(detail, sizeof detail, "from_id %d", msg.from_id);
        rejects_add(m->rejects, channel, "sender not a robot of the scenario", detail);
        return;
    }
    if ((bad = msg_radio_msg_check_lcm(&msg)) != 0) {   /* the type's checks: a known kind, finite values */
        snprintf(detail, sizeof detail, "kind %d: %s", msg.kind, msg_radio_msg_why(bad));
        rejects_add(m->rejects, channel, bad == MSG_BAD_RADIO_MSG_KIND ? "unknown kind" : "a float is NaN or infinite",
                    detail);
        return;
    }
    if (!m->scn->radio.enabled) {
        rejects_add(m->rejects, channel, "the scenario has no radio section", NULL);
        return;
    }
    if (m->n_fresh == MEDIUM_MAX_PER_TICK) {
        m->overflow++;
        rejects_add(m->rejects, channel, "too many transmissions in one tick", NULL);
        return;
    }
    m->fresh[m->n_fresh++] = msg;
}

static int cmp_msg(const void *a, const void *b)
{
    const ftb_radio_msg_t *x = a, *y = b;
    if (x->from_id != y->from_id)
        return x->from_id - y->from_id;
    return x->seq - y->seq;
}

void medium_close_tick(medium_t *m, int32_t tick, const phys_world_t *w)
{
    const scenario_t *s = m->scn;
    const scn_radio_t *r = &s->radio;
    qsort(m->fresh, (size_t)m->n_fresh, sizeof m->fresh[0], cmp_msg);
    int32_t due = (int32_t)ceil((tick * (double)s->tick_ms + r->latency_ms) / s->tick_ms - 1e-9);
    if (due < tick + 1)
        due = tick + 1;
    /* Every robot's send-time pose once; the range test compares squared
     * distances and calls hypot() only within a relative 1e-9 of the range,
     * where the square's rounding could decide: the same answer as hypot()
     * alone, without 2450 calls a tick at 50 robots. */
    phys_pose_t pose[SCN_MAX_ROBOTS];
    if (m->n_fresh > 0)
        for (int j = 0; j < s->n_robots; j++)
            phys_get_pose(w, j, &pose[j]);
    double r2 = r->range_mm * r->range_mm, r2_lo = r2 * (1.0 - 1e-9), r2_hi = r2 * (1.0 + 1e-9);
    for (int k = 0; k < m->n_fresh; k++) {
        const ftb_radio_msg_t *msg = &m->fresh[k];
        if (k > 0 && cmp_msg(msg, &m->fresh[k - 1]) == 0)
            continue;   /* the same transmission heard twice */
        if (m->n_pending == MEDIUM_MAX_PENDING) {
            m->overflow++;
            rejects_add(m->rejects, "RADIO", "too many transmissions in flight", NULL);
            continue;
        }
        int from = scenario_robot_index(s, msg->from_id);
        const phys_pose_t *ps = &pose[from];
        medium_tx_t tx = { *msg, tick, due, from, { 0 } };
        int any = 0;
        for (int j = 0; j < s->n_robots; j++) {
            if (j == from)
                continue;
            double dx = pose[j].x_mm - ps->x_mm, dy = pose[j].y_mm - ps->y_mm, d2 = dx * dx + dy * dy;
            if (d2 > r2_hi || (d2 > r2_lo && hypot(dx, dy) > r->range_mm))
                continue;   /* out of range: neither delivered nor lost */
            if (r->loss_probability > 0 && rng_uniform(&m->link_rng[from][j]) < r->loss_probability)
                m->links[from][j].lost++;
            else
                any = 1, tx.to_mask[j / 64] |= 1ULL << (j % 64);   /* counted delivered when its SIM_TICK goes out */
        }
        m->heard++;
        if (any)
            m->pending[m->n_pending++] = tx;
    }
    m->n_fresh = 0;
}

int medium_deliveries(medium_t *m, int32_t tick, ftb_sim_radio_rx_t **out)
{
    const scenario_t *s = m->scn;
    int n = 0, kept = 0, n_words = (s->n_robots + 15) / 16;
    for (int k = 0; k < m->n_pending; k++) {
        medium_tx_t *tx = &m->pending[k];
        if (tx->deliver_tick > tick || n == MEDIUM_MAX_PER_TICK) {
            m->pending[kept++] = *tx;
            continue;
        }
        ftb_sim_radio_rx_t *rx = &m->out[n];
        int16_t *mask = m->out_mask[n];
        memset(mask, 0, sizeof m->out_mask[n]);
        for (int j = 0; j < s->n_robots; j++)   /* robot index j = robots[j] of the SIM_TICK */
            if (tx->to_mask[j / 64] & (1ULL << (j % 64))) {
                mask[j / 16] = (int16_t)((uint16_t)mask[j / 16] | (1u << (j % 16)));
                m->links[tx->from][j].delivered++;
            }
        rx->msg = tx->msg;
        rx->n_mask = (int16_t)n_words;
        rx->to_mask = mask;
        n++;
    }
    m->n_pending = kept;
    *out = m->out;
    return n;
}
