/* robot002: see robot002.h. */
#include "robot002.h"

#include <math.h>
#include <string.h>

#include "err.h"

/* A parked robot's priority until it is activated: 64 + its index in the
 * formation, below every active one and unique (7 bits with the index). */
#define ROBOT002_PARKED_PRIORITY 64u

/* index of id in cfg->id[], or cfg->n */
static uint8_t robot002_index(const robot002_cfg_t *c, uint8_t id)
{
    uint8_t k;
    for (k = 0; k < c->n && c->id[k] != id; k++)
        ;
    return k;
}

int robot002_is_follower(const robot002_cfg_t *cfg)
{
    return cfg->n > 0 && cfg->self_id != cfg->leader_id;
}

int robot002_init(robot002_t *r, const robot002_cfg_t *cfg, uint32_t now_ms)
{
    uint8_t self = robot002_index(cfg, cfg->self_id);
    if (cfg->n < 2 || cfg->n > ROBOT002_MAX || cfg->group_size < 1 || cfg->group_size > 2 ||
        self >= cfg->n || robot002_index(cfg, cfg->leader_id) >= cfg->n || !(cfg->settle_mm >= 0.0f))
        return ERR_INVAL;
    memset(r, 0, sizeof *r);
    r->cfg = cfg;
    r->t0_ms = now_ms;
    r->step_start_ms = now_ms;
    if (!robot002_is_follower(cfg)) {
        r->ctl.priority = 1;          /* the group leader: only its broadcast uses ctl */
        return ERR_OK;
    }
    return init002_robot_init(&r->ctl, &cfg->law, (uint8_t)(ROBOT002_PARKED_PRIORITY + self), &cfg->slot[self]);
}

/* A radio coordinate as the peers hear it (robot_loop: rounded to 1 mm,
 * halves away from zero), so that every robot orders the same numbers. */
static float robot002_as_heard(float mm)
{
    return (float)(int16_t)(mm < 0.0f ? mm - 0.5f : mm + 0.5f);
}

/* Whether the step is over for a parked robot (robot002.h): peers[0..n-1]
 * as heard, at[] their formation indices. */
static int robot002_step_over(const robot002_t *r, const init002_peer_t *leader, const uint8_t at[],
                              uint16_t n, uint32_t now_ms)
{
    const robot002_cfg_t *c = r->cfg;
    uint32_t elapsed_ms = now_ms - r->step_start_ms;
    uint16_t i;
    if (!r->decided)
        return 1;                     /* Step 1: the first group at once */
    if (c->step_ms)
        return elapsed_ms >= c->step_ms;
    if (elapsed_ms < c->min_step_ms)
        return 0;
    for (i = 0; i < n; i++) {
        const init002_peer_t *p = &r->peers[i];
        if (p != leader && p->moving) {
            vhrt_vec_t e = vhrt_error(&c->law.vhrt, &p->pose, &leader->pose, &c->slot[at[i]]);
            if (e.x_mm * e.x_mm + e.y_mm * e.y_mm > c->settle_mm * c->settle_mm)
                return 0;
        }
    }
    return 1;
}

/* Steps 2-3 for a parked robot: activate self if it is among the first
 * group_size parked robots by distance to their slots. Candidates in
 * formation order, so that every robot breaks ties alike. */
static void robot002_maybe_activate(robot002_t *r, const vhrt_pose_t *self, const init002_peer_t *leader,
                                    const uint8_t at[], uint16_t n, uint8_t followers)
{
    const robot002_cfg_t *c = r->cfg;
    init002_cand_t cand[ROBOT002_MAX];
    uint8_t order[ROBOT002_MAX];
    uint16_t m = 0, i = 0, mine = 0, rank;
    uint8_t k;
    memset(cand, 0, sizeof cand);     /* all used ones are set below; gcc cannot tell */
    for (k = 0; k < c->n; k++) {
        init002_cand_t one;
        while (i < n && at[i] < k)
            i++;
        if (c->id[k] == c->self_id) {
            mine = m;
            one.pose.x_mm = robot002_as_heard(self->x_mm);
            one.pose.y_mm = robot002_as_heard(self->y_mm);
            one.pose.theta_rad = self->theta_rad;
        } else if (i < n && at[i] == k && &r->peers[i] != leader && !r->peers[i].moving) {
            one.pose = r->peers[i].pose;
        } else {
            continue;
        }
        one.slot = c->slot[k];
        cand[m++] = one;
    }
    if (init002_order(&leader->pose, cand, m, order) != ERR_OK)
        return;
    for (rank = 0; rank < m && order[rank] != mine; rank++)
        ;
    if (rank < c->group_size)
        init002_activate(&r->ctl, (uint8_t)(2u + followers + rank));
}

/* peers[] and at[] from the neighbour table at now_ms (the peers heard within
 * stale_ms with a state), the rest in *h; returns how long they stay as they
 * are if the table does not change [ms] */
static uint32_t robot002_hear(robot002_t *r, const neigh_t *nb, uint32_t now_ms, uint8_t at[],
                              robot002_heard_t *h)
{
    const robot002_cfg_t *c = r->cfg;
    uint16_t n = 0;
    uint8_t k, heard_all = 1, followers = 0, leader = 0;
    uint32_t fresh_ms = 0xffffu;      /* at most stale_ms's range: no age can wrap within it */
    for (k = 0; k < c->n; k++) {
        neigh_msg_t m;
        uint32_t age_ms = 0;
        init002_peer_t *p = &r->peers[n];
        if (c->id[k] == c->self_id)
            continue;
        if (neigh_get(nb, c->id[k], now_ms, &m, &age_ms) != ERR_OK || age_ms > c->stale_ms ||
            m.kind != NEIGH_KIND_STATE) {
            heard_all = 0;
            if (age_ms >= 0xffff0000UL)
                fresh_ms = 0;         /* (found:) its age could wrap to fresh: made again next time */
            continue;
        }
        if ((uint32_t)(c->stale_ms - age_ms) < fresh_ms)
            fresh_ms = c->stale_ms - age_ms;   /* it stays fresh this long */
        /* mm, mrad -> rad */
        p->pose.x_mm = (float)m.x_mm;
        p->pose.y_mm = (float)m.y_mm;
        p->pose.theta_rad = 0.001f * (float)m.theta_mrad;
        p->u.v_mm_s = (float)m.v_mm_s;
        p->u.w_rad_s = 0.001f * (float)m.w_mrad_s;
        p->moving = m.role != NEIGH_ROLE_NONE;
        p->priority = c->id[k] == c->leader_id ? 1u : (uint8_t)(m.arg & 127);
        if (c->id[k] == c->leader_id)
            leader = (uint8_t)(n + 1u);
        else if (p->moving)
            followers++;
        at[n++] = k;
    }
    h->n = n;
    h->leader = leader;
    h->heard_all = heard_all;
    h->followers = followers;
    return fresh_ms;
}

int robot002_step(robot002_t *r, const neigh_t *nb, const vhrt_pose_t *self, uint32_t now_ms,
                  vhrt_twist_t *u)
{
    const init002_peer_t *leader;
    uint16_t n;
    uint8_t k, heard_all, followers;
#if ROBOT002_KEEP_PEERS
    const uint8_t *at = r->at;
    const robot002_heard_t *h = &r->heard;
    if (r->made_nb != nb || r->made_stored != nb->stored || (uint32_t)(now_ms - r->made_ms) > r->fresh_ms) {
        r->fresh_ms = robot002_hear(r, nb, now_ms, r->at, &r->heard);
        r->made_nb = nb;
        r->made_stored = nb->stored;
        r->made_ms = now_ms;
    }
#else
    uint8_t at[ROBOT002_MAX];         /* formation index of peers[i] */
    robot002_heard_t hh, *h = &hh;
    (void)robot002_hear(r, nb, now_ms, at, h);
#endif
    u->v_mm_s = 0.0f;
    u->w_rad_s = 0.0f;
    n = h->n;
    leader = h->leader ? &r->peers[h->leader - 1u] : 0;
    heard_all = h->heard_all;
    followers = h->followers;
    k = (uint8_t)(followers + (r->ctl.mode != INIT002_PARKED));
    if (k != r->n_active) {           /* someone was activated: a step begins */
        r->n_active = k;
        r->step_start_ms = now_ms;
    }
    if (!leader)
        return 0;
    if (r->ctl.mode == INIT002_PARKED && heard_all && robot002_step_over(r, leader, at, n, now_ms)) {
        robot002_maybe_activate(r, self, leader, at, n, followers);
        r->decided = 1;
    }
    (void)init002_robot_step(&r->ctl, 0.001f * (float)(now_ms - r->t0_ms), self, leader, r->peers, n, u);
    return r->ctl.mode != INIT002_PARKED;
}

void robot002_radio(const robot002_t *r, int8_t *role, int16_t *arg)
{
    const init002_robot_t *c = &r->ctl;
    *role = !robot002_is_follower(r->cfg) ? NEIGH_ROLE_LEADER :
            c->mode == INIT002_PARKED ? NEIGH_ROLE_NONE : NEIGH_ROLE_FOLLOWER;
    *arg = (int16_t)((c->priority & 127u) | (uint16_t)(c->pll3.point & 3u) << 7 |
                     (uint16_t)(c->mode & 3u) << 9 | (uint16_t)(c->reactions & 15u) << 11);
}
