/* mode_formation: see mode_formation.h. */
#include "mode_formation.h"

#include <math.h>
#include <string.h>

#include "err.h"
#include "robot.h"

int mode_formation_init(mode_formation_t *s, const robot_cfg_t *cfg, uint32_t now_ms)
{
    (void)now_ms;
    /* no command yet: no role. Without a valid configuration of the laws
     * every command is refused. */
    s->ok = coord_init(&s->coord, &cfg->modes.formation) == ERR_OK;
    s->e_mm = -1;
    return ERR_OK;
}

int mode_formation_msg(mode_formation_t *s, const robot_t *r, const mode_msg_t *m)
{
    const mode_formation_msg_t *f = m->formation;
    (void)r;
    if (m->type != MODE_MSG_FORMATION)
        return 1;
    if (s->role != MODE_FORMATION_NONE && (int16_t)(f->seq - s->seq) <= 0)
        return 1;                              /* a repeat or an older decision */
    if (!s->ok || f->target_id < 1u ||   /* a uint8 id is at most NEIGH_ID_MAX */
        (f->slot >= 0 && coord_set_formation(&s->coord, &f->shape, (uint8_t)f->slot) != ERR_OK))
        return ERR_INVAL;
    s->role = f->slot >= 0 ? MODE_FORMATION_FOLLOWER : f->self_is_target ? MODE_FORMATION_TARGET : MODE_FORMATION_NONE;
    s->target_id = f->target_id;
    s->seq = f->seq;
    if (s->role == MODE_FORMATION_NONE)
        s->seq = 0;                            /* not in this formation: take the next one */
    return ERR_OK;
}

/* A follower's step: coord_step() on the robot's own estimate, the A6
 * events of this step, the neighbour table (the target's broadcast, the
 * peers') and the range readings. 0 (brake) while it stands still (no
 * target heard, or complete), else 1. noinline: its frame (~600 B of the
 * AVR's stack) only when it runs. */
__attribute__((noinline))
static uint8_t mode_formation_follow(mode_formation_t *s, const robot_t *r, const mode_step_t *step,
                                     float *vl_mm_s, float *vr_mm_s)
{
    coord_peer_t peers[COORD_MAX_PEERS];
    avoid_range_t ranges[ROBOT_MAX_RANGES];
    coord_input_t in;
    coord_output_t out;
    neigh_msg_t t;
    uint32_t age_ms, now_ms = step->now_ms;
    uint8_t i, n = 0;

    memset(&in, 0, sizeof in);
    in.now_ms = now_ms;
    in.x_mm = r->odom.x_mm;
    in.y_mm = r->odom.y_mm;
    in.theta_rad = r->odom.theta_rad;
    in.events = step->events;
    if (neigh_get(&r->neigh, s->target_id, now_ms, &t, &age_ms) == ERR_OK) {
        in.has_target = 1;
        in.target_x_mm = (float)t.x_mm;
        in.target_y_mm = (float)t.y_mm;
        in.target_theta_rad = 0.001f * (float)t.theta_mrad;
        in.target_v_mm_s = (float)t.v_mm_s;
        in.target_w_rad_s = 0.001f * (float)t.w_mrad_s;
        in.target_heard_ms = now_ms - age_ms;
    }
    for (i = 0; i < r->neigh.count && n < COORD_MAX_PEERS; i++) {
        const neigh_entry_t *e = &r->neigh.e[i];
        if (e->msg.from_id == s->target_id)
            continue;
        peers[n].id = e->msg.from_id;
        peers[n].formation = (uint8_t)e->msg.formation;
        peers[n].slot = e->msg.slot;
        peers[n].x_mm = (float)e->msg.x_mm;
        peers[n].y_mm = (float)e->msg.y_mm;
        peers[n].e_mm = (float)e->msg.arg;          /* < 0: no assessment yet */
        peers[n].heard_ms = e->heard_ms;
        n++;
    }
    for (i = 0; i < r->cfg->modes.n_ranges; i++) {
        ranges[i].angle_rad = r->cfg->modes.range_angle_rad[i];
        ranges[i].dist_mm = r->range_mm[i] == ROBOT_RANGE_NONE ? r->cfg->modes.formation.avoid.max_range_mm
                                                               : (float)r->range_mm[i];
    }
    in.peers = peers;
    in.n_peers = n;
    in.ranges = ranges;
    in.n_ranges = r->cfg->modes.n_ranges;
    coord_step(&s->coord, &in, &out);
    if (out.assessed)
        s->e_mm = (int16_t)fminf(out.e_mm + 0.5f, 32767.0f);
    s->rules = out.rules;
    *vl_mm_s = out.v_left_mm_s;
    *vr_mm_s = out.v_right_mm_s;
    return (uint8_t)!(out.rules & (COORD_RULE_DONE | COORD_RULE_NOTARGET));
}

/* Only a follower with no task to run */
uint8_t mode_formation_step(mode_formation_t *s, const robot_t *r, const mode_step_t *in, float *vl_mm_s,
                            float *vr_mm_s)
{
    if (in->task != MODE_TASK_NONE || s->role != MODE_FORMATION_FOLLOWER)
        return 0;
    return mode_formation_follow(s, r, in, vl_mm_s, vr_mm_s);
}

/* In a formation: its kind (a follower's), slot, role and e; else none. */
uint8_t mode_formation_radio(const mode_formation_t *s, const robot_t *r, uint8_t now, mode_radio_t *b)
{
    uint8_t follower = s->role == MODE_FORMATION_FOLLOWER;
    (void)r;
    if (now || s->role == MODE_FORMATION_NONE)
        return 0;
    b->formation = (int8_t)(follower ? s->coord.shape.kind : 0);
    b->slot = (int8_t)(follower ? s->coord.slot : (uint8_t)-1);
    b->role = follower ? NEIGH_ROLE_FOLLOWER : NEIGH_ROLE_TARGET;
    b->peer_id = 0;
    b->arg = follower ? s->e_mm : 0;
    return 0;
}
