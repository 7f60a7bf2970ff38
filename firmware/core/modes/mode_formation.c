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
    s->ok = coord_init(&s->coord, &cfg->modes.formation.laws) == ERR_OK;
    s->e_mm = -1;
    return ERR_OK;
}

/* Take formation kind (FORMATION_COLUMN or _WEDGE: the configuration's
 * slots for the slots in use, as the host made them by formation_make();
 * this robot's slot as it is) as decision seq, decided by robot by (0:
 * this robot); tell it at this step's end. ERR_OK, or ERR_INVAL (nothing
 * changed). */
static int mf_take(mode_formation_t *s, const mode_formation_cfg_t *c, uint8_t kind, int16_t seq, uint8_t by)
{
    formation_shape_t *sh = &s->coord.shape;   /* edited in place: the slots in use stay */
    const mode_formation_slots_t *k = kind == FORMATION_COLUMN ? &c->column : &c->wedge;
    uint8_t i;
    if (!c->shapes || (kind != FORMATION_COLUMN && kind != FORMATION_WEDGE) || sh->n_slots > FORMATION_BUILTIN_SLOTS)
        return ERR_INVAL;
    sh->kind = kind;
    for (i = 0; i < sh->n_slots; i++) {
        sh->offset[i] = k->offset[i];
        sh->net[i] = k->net[i];
    }
    (void)coord_set_formation(&s->coord, sh, s->coord.slot);   /* replan at once; its slot < n_slots holds */
    s->seq = seq;
    s->decided_by = by;
    s->tell = 1;
    return ERR_OK;
}

/* A peer's KIND_FORMATION: a follower takes a newer decision (and relays
 * it); never a state for the neighbour table */
__attribute__((noinline)) static int mf_heard(mode_formation_t *s, const robot_t *r, const neigh_msg_t *p)
{
    if (p->kind != NEIGH_KIND_FORMATION)
        return 1;
    if (s->role == MODE_FORMATION_FOLLOWER && (int16_t)(p->arg - s->seq) > 0)
        (void)mf_take(s, &r->cfg->modes.formation, (uint8_t)p->formation, p->arg,
                      (uint8_t)(p->peer_id >= 1 && p->peer_id <= NEIGH_ID_MAX ? p->peer_id : p->from_id));
    return ERR_OK;
}

int mode_formation_msg(mode_formation_t *s, const robot_t *r, const mode_msg_t *m)
{
    const mode_formation_msg_t *f = m->formation;
    if (m->type == MODE_MSG_PEER)
        return mf_heard(s, r, m->peer);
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
    s->decided_by = 0;
    if (s->role == MODE_FORMATION_NONE)
        s->seq = 0;                            /* not in this formation: take the next one */
    return ERR_OK;
}

/* 1 if (x, y) is within d_mm of wall w (inside counts) */
__attribute__((noinline))
static uint8_t mf_near_wall(const mode_formation_wall_t *w, float x_mm, float y_mm, float d_mm)
{
    float dx = fmaxf(fmaxf((float)w->x0_mm - x_mm, x_mm - (float)w->x1_mm), 0.0f);
    float dy = fmaxf(fmaxf((float)w->y0_mm - y_mm, y_mm - (float)w->y1_mm), 0.0f);
    return dx * dx + dy * dy < d_mm * d_mm;
}

/* A9 by this follower on its own estimate (mode_formation.h): a switch
 * whose condition fires is decided here and told at once */
__attribute__((noinline))
static void mf_decide(mode_formation_t *s, const robot_t *r)
{
    const mode_formation_cfg_t *c = &r->cfg->modes.formation;
    float x_mm = r->odom.x_mm, y_mm = r->odom.y_mm;
    uint8_t i, kind = s->coord.shape.kind, next = 0;
    if (!c->decide)
        return;
    if (kind == c->start_kind)
        for (i = 0; i < c->n_walls && i < MODE_FORMATION_MAX_WALLS; i++)
            if (mf_near_wall(&c->wall[i], x_mm, y_mm, (float)c->column_within_mm))
                next = FORMATION_COLUMN;
    if (kind == FORMATION_COLUMN && c->wedge_switch && s->coord.slot + 1u == s->coord.shape.n_slots &&
        y_mm < (float)c->wedge_below_y_mm)
        next = FORMATION_WEDGE;
    if (next && next != kind && mf_take(s, c, next, (int16_t)(s->seq + 1), 0) == ERR_OK) {
        s->telling = 1;                        /* at this step's end, not the next */
        s->tell = 0;
    }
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
        ranges[i].dist_mm = r->range_mm[i] == ROBOT_RANGE_NONE ? r->cfg->modes.formation.laws.avoid.max_range_mm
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

/* Only a follower with no task to run; a decision taken from the radio
 * before this step is told at its end */
uint8_t mode_formation_step(mode_formation_t *s, const robot_t *r, const mode_step_t *in, float *vl_mm_s,
                            float *vr_mm_s)
{
    s->telling = s->tell;
    s->tell = 0;
    if (in->task != MODE_TASK_NONE || s->role != MODE_FORMATION_FOLLOWER)
        return 0;
    mf_decide(s, r);
    return mode_formation_follow(s, r, in, vl_mm_s, vr_mm_s);
}

/* In a formation: its kind (a follower's), slot, role and e; else none.
 * At once (now 1): a follower's decision of this step, decided or taken
 * (KIND_FORMATION: arg its number, peer_id who decided, 0 = this robot). */
uint8_t mode_formation_radio(const mode_formation_t *s, const robot_t *r, uint8_t now, mode_radio_t *b)
{
    uint8_t follower = s->role == MODE_FORMATION_FOLLOWER;
    (void)r;
    if (s->role == MODE_FORMATION_NONE || (now && !(follower && s->telling)))
        return 0;
    b->formation = (int8_t)(follower ? s->coord.shape.kind : 0);
    b->slot = (int8_t)(follower ? s->coord.slot : (uint8_t)-1);
    b->role = follower ? NEIGH_ROLE_FOLLOWER : NEIGH_ROLE_TARGET;
    b->peer_id = now ? s->decided_by : 0;
    b->arg = now ? s->seq : follower ? s->e_mm : 0;
    if (now)
        b->kind = NEIGH_KIND_FORMATION;
    return now;
}
