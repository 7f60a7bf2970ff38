/* mode_lf: see mode_lf.h. */
#include "mode_lf.h"

#include <math.h>

#include "err.h"
#include "robot.h"

int mode_lf_init(mode_lf_t *s, const robot_cfg_t *cfg, uint32_t now_ms)
{
    const mode_lf_cfg_t *c = &cfg->modes.lf;
    if (c->role != ROBOT_LF_OFF &&
        (c->role > ROBOT_LF_FOLLOWER || c->law > ROBOT_LF_LAW_LL || cfg->modes.n_ranges > ROBOT_MAX_RANGES ||
         lf_cfg_check(&c->law_cfg) != ERR_OK || behav_init(&s->behav, &c->behav) != ERR_OK ||
         (c->wedge && lfwedge_init(&s->wedge, &c->wedge_cfg) != ERR_OK) ||
         c->n_path == 1 || c->n_path > ROBOT_LF_PATH_MAX ||
         (c->switching &&
          (c->law != ROBOT_LF_LAW_EQ3 ||
           roles_init(&s->roles, &c->roles, c->role == ROBOT_LF_FOLLOWER ? c->leader_id : 0,
                      c->role == ROBOT_LF_FOLLOWER ? c->phid_rad : 0.0f, now_ms) != ERR_OK))))
        return ERR_INVAL;
    return ERR_OK;
}

/* A leader's command (centralized mode): taken if it is ours and from our
 * leader; never a state (its v, w are the command). Role switching hears
 * every other message. */
int mode_lf_msg(mode_lf_t *s, const robot_t *r, const mode_msg_t *m)
{
    const mode_lf_cfg_t *c = &r->cfg->modes.lf;
    const neigh_msg_t *p = m->peer;
    if (m->type != MODE_MSG_PEER)
        return 1;
    if (p->kind == NEIGH_KIND_COMMAND) {
        if (c->centralized && p->peer_id == c->self_id && p->from_id == c->leader_id) {
            s->central = (lf_cmd_t){ (float)p->v_mm_s, 0.001f * (float)p->w_mrad_s };
            s->central_ms = m->now_ms;
            s->has_central = 1;
        }
        return ERR_OK;
    }
    if (c->switching) {
        roles_msg_t rm = { p->kind, p->from_id, p->peer_id, p->role, p->arg };
        roles_on_msg(&s->roles, m->now_ms, &rm);
    }
    return 1;
}

/* Peer id's last KIND_STATE in *s, world frame, brought up to now by its
 * age if cfg predict: ERR_OK, or ERR_RANGE if nothing was heard from
 * it within stale_ms. */
static int lfm_heard(const robot_t *r, uint8_t id, uint32_t now_ms, lf_state_t *st)
{
    neigh_msg_t m;
    uint32_t age_ms;
    if (neigh_get(&r->neigh, id, now_ms, &m, &age_ms) != ERR_OK || age_ms > r->cfg->modes.lf.stale_ms)
        return ERR_RANGE;
    /* mm, mrad -> rad */
    *st = (lf_state_t){ (float)m.x_mm, (float)m.y_mm, 0.001f * (float)m.theta_mrad, (float)m.v_mm_s,
                       0.001f * (float)m.w_mrad_s };
    if (r->cfg->modes.lf.predict)
        lf_predict(st, 0.001f * (float)age_ms);
    return ERR_OK;
}

/* Robot id's state now: this robot's own odometry, or the peer's as heard
 * (lfm_heard). ERR_OK or ERR_RANGE. */
static int lfm_state(const robot_t *r, uint8_t id, uint32_t now_ms, lf_state_t *st)
{
    const odom_t *o = &r->odom;
    if (id != r->cfg->modes.lf.self_id)
        return lfm_heard(r, id, now_ms, st);
    *st = (lf_state_t){ o->x_mm, o->y_mm, o->theta_rad, 0.5f * (o->v_left_mm_s + o->v_right_mm_s),
                       (o->v_right_mm_s - o->v_left_mm_s) / r->cfg->odom.wheel_base_mm };
    return ERR_OK;
}

/* The formation command of follower law->id (this robot or, centralized,
 * another) from the states of its leaders and its own, by its law: eq 3,
 * l-psi, or l-l where that is not singular (|S| >= 0.1), else l-psi on the
 * first leader. ERR_OK, or ERR_RANGE if a state is missing or stale (or
 * the follower sits on its leader's axle centre). */
static int lfm_law(const robot_t *r, uint32_t now_ms, const robot_lf_law_t *law, const lf_state_t *self,
                        lf_cmd_t *cmd)
{
    const lf_cfg_t *k = &r->cfg->modes.lf.law_cfg;
    lf_state_t leader, leader2;
    if (lfm_state(r, law->leader_id, now_ms, &leader) != ERR_OK ||
        (law->law == ROBOT_LF_LAW_LL && lfm_state(r, law->leader2_id, now_ms, &leader2) != ERR_OK))
        return ERR_RANGE;
    if (law->law == ROBOT_LF_LAW_EQ3) {
        lf_track(k, &leader, self, law->ld_mm, law->phid_rad, cmd);
        return ERR_OK;
    }
    if (law->law == ROBOT_LF_LAW_LL && lfdok_ll(k, &leader, &leader2, self, law->ld_mm, law->ld2_mm, 0.1f, cmd, 0) == ERR_OK)
        return ERR_OK;
    return lfdok_lpsi(k, &leader, self, law->ld_mm, law->phid_rad, cmd) == ERR_OK ? ERR_OK : ERR_RANGE;
}

/* The mode a wedge follower takes: its leader's, as heard in the arg of
 * its last broadcast (the wedge until one is heard). */
static uint8_t lfm_heard_mode(const robot_t *r)
{
    neigh_msg_t m;
    if (neigh_get(&r->neigh, r->cfg->modes.lf.leader_id, 0, &m, 0) != ERR_OK ||
        (m.arg != LFWEDGE_WEDGE && m.arg != LFWEDGE_COLUMN))
        return LFWEDGE_WEDGE;
    return (uint8_t)m.arg;
}

/* A wedge follower records its leader's way: the heard position, once it
 * is ROBOT_LF_TRAIL_MM from the last point recorded. */
static void lfm_trail(mode_lf_t *s, const lf_state_t *leader)
{
    float *last = s->trail_mm[s->trail_head];
    if (s->trail_n > 0 && hypotf(leader->x_mm - last[0], leader->y_mm - last[1]) < ROBOT_LF_TRAIL_MM)
        return;
    s->trail_head = (uint8_t)((s->trail_head + 1u) % ROBOT_LF_TRAIL);
    s->trail_mm[s->trail_head][0] = leader->x_mm;
    s->trail_mm[s->trail_head][1] = leader->y_mm;
    if (s->trail_n < ROBOT_LF_TRAIL)
        s->trail_n++;
}

/* COLUMN, follower number k ("the formation will follow the trajectory of
 * the leader without offset", paper 004; our reading): the point k x
 * column_mm back along the leader's recorded way from where it is now
 * (the oldest point if the record is shorter), as a state moving at the
 * leader's speed along the way, for eq 3's tracking with l^d 0. */
static void lfm_trail_point(const mode_lf_t *s, const robot_t *r, const lf_state_t *leader, uint8_t k, lf_state_t *p)
{
    float back_mm = (float)k * r->cfg->modes.lf.wedge_cfg.column_mm;
    float ax = leader->x_mm, ay = leader->y_mm;
    uint8_t i, idx = s->trail_head;
    *p = (lf_state_t){ ax, ay, leader->theta_rad, leader->v_mm_s, 0.0f };
    for (i = 0; i < s->trail_n; i++) {
        float bx = s->trail_mm[idx][0], by = s->trail_mm[idx][1], seg = hypotf(ax - bx, ay - by);
        if (seg > 0.0f) {
            float t = back_mm < seg ? back_mm / seg : 1.0f;
            p->x_mm = ax + t * (bx - ax);
            p->y_mm = ay + t * (by - ay);
            p->theta_rad = atan2f(ay - by, ax - bx);
            if (back_mm < seg)
                return;
            back_mm -= seg;
        }
        ax = bx;
        ay = by;
        idx = (uint8_t)((idx + ROBOT_LF_TRAIL - 1u) % ROBOT_LF_TRAIL);
    }
}

/* Follower number k's law in the wedge's mode: l-psi to its slot's robot. */
static void lfm_wedge_law(const mode_lf_cfg_t *c, uint8_t mode, uint8_t k, robot_lf_law_t *law)
{
    uint8_t lead = 0;
    (void)lfwedge_slot(&c->wedge_cfg, mode, k, &lead, &law->ld_mm, &law->phid_rad);
    law->law = ROBOT_LF_LAW_LPSI;
    law->leader_id = c->wedge_ids[lead];
}

/* A wedge leader's obstacle test (ours, as sim-lf's): a return within
 * wedge_obstacle_mm of itself, or of a follower's wedge slot, or a
 * follower's report heard within stale_ms. */
static uint8_t lfm_wedge_obstacle(const robot_t *r, uint32_t now_ms, const behav_range_t *ranges)
{
    const mode_lf_cfg_t *c = &r->cfg->modes.lf;
    const odom_t *o = &r->odom;
    uint8_t i;
    for (i = 0; i < r->cfg->modes.n_ranges; i++) {
        float d_mm = ranges[i].range_mm, a_rad = o->theta_rad + ranges[i].angle_rad;
        if (d_mm > 0.0f && (d_mm < c->wedge_obstacle_mm ||
                            lfwedge_point_near_slots(&c->wedge_cfg, c->n_wedge, o->x_mm, o->y_mm, o->theta_rad,
                                                     o->x_mm + d_mm * cosf(a_rad), o->y_mm + d_mm * sinf(a_rad),
                                                     c->wedge_obstacle_mm)))
            return 1;
    }
    for (i = 1; i <= c->n_wedge; i++) {
        neigh_msg_t m;
        uint32_t age_ms;
        if (neigh_get(&r->neigh, c->wedge_ids[i], now_ms, &m, &age_ms) == ERR_OK && age_ms <= c->stale_ms &&
            m.kind == NEIGH_KIND_STATE && m.arg == 1)
            return 1;
    }
    return 0;
}

/* Centralized mode, the leader's part (cfg centralized): each step the
 * command of the next follower of cfg central[] in turn, into
 * s->msg (KIND_COMMAND to it) and s->msg_cmd; none if its states
 * are stale. The follower's heard state is brought up to now with the
 * command last sent to it (it drives that, not yet what it measured; ours:
 * with its own measured speeds the loop's delay destabilises l-l). */
static void lfm_central(mode_lf_t *s, const robot_t *r, uint32_t now_ms)
{
    const mode_lf_cfg_t *c = &r->cfg->modes.lf;
    uint8_t k = s->next_central;
    robot_lf_law_t law_k = c->central[k];
    const robot_lf_law_t *law = &law_k;
    neigh_msg_t m;
    uint32_t age_ms;
    s->next_central = (uint8_t)((k + 1u) % c->n_central);
    if (c->wedge)
        lfm_wedge_law(c, s->wedge.mode, (uint8_t)(k + 1u), &law_k);   /* central[k]: number k + 1 */
    if (neigh_get(&r->neigh, law->id, now_ms, &m, &age_ms) != ERR_OK || age_ms > c->stale_ms)
        return;
    lf_state_t self = { (float)m.x_mm, (float)m.y_mm, 0.001f * (float)m.theta_mrad, s->sent[k].v_mm_s,
                        s->sent[k].w_rad_s };
    lf_predict(&self, 0.001f * (float)age_ms);
    if (c->wedge && s->wedge.mode == LFWEDGE_COLUMN) {
        /* the column: k + 1's point on the leader's own recorded way */
        lf_state_t own, point;
        (void)lfm_state(r, c->self_id, now_ms, &own);
        lfm_trail_point(s, r, &own, (uint8_t)(k + 1u), &point);
        lf_track(&c->law_cfg, &point, &self, 0.0f, 0.0f, &s->msg_cmd);
    } else if (lfm_law(r, now_ms, law, &self, &s->msg_cmd) != ERR_OK) {
        return;
    }
    s->sent[k] = s->msg_cmd;
    s->msg = (roles_msg_t){ NEIGH_KIND_COMMAND, (int16_t)c->self_id, (int16_t)law->id, NEIGH_ROLE_LEADER, 0 };
}

/* Drop the range returns that land within peer_mask_mm of a peer's place
 * as heard (brought up to now by its age): a teammate, not an obstacle
 * (ours, as a costmap masks its own team; no ground truth). */
static void lfm_mask_peers(const robot_t *r, uint32_t now_ms, behav_range_t *ranges)
{
    const mode_lf_cfg_t *c = &r->cfg->modes.lf;
    const odom_t *o = &r->odom;
    lf_state_t peer[NEIGH_MAX];
    uint8_t i, k, n = 0;
    for (k = 0; k < r->neigh.count; k++)
        if (lfm_heard(r, r->neigh.e[k].msg.from_id, now_ms, &peer[n]) == ERR_OK)
            n++;
    for (i = 0; i < r->cfg->modes.n_ranges; i++) {
        float a_rad = o->theta_rad + ranges[i].angle_rad;
        float hx_mm = o->x_mm + ranges[i].range_mm * cosf(a_rad), hy_mm = o->y_mm + ranges[i].range_mm * sinf(a_rad);
        for (k = 0; k < n && ranges[i].range_mm > 0.0f; k++)
            if (hypotf(hx_mm - peer[k].x_mm, hy_mm - peer[k].y_mm) < c->peer_mask_mm)
                ranges[i].range_mm = 0.0f;
    }
}

/* Role switching, one step (cfg switching): the roles machine on
 * "obstacle ahead" (a borrower: anything within d_obs_mm on any sensor, so
 * it keeps the lead until the obstacle is passed, not only out of the
 * sector: ours), its message into s->msg. 1 with the robot to follow
 * and the bearing in *leader_id, *phid_rad, or 0 if this robot leads. */
static uint8_t lfm_roles(mode_lf_t *s, const robot_t *r, uint32_t now_ms, const behav_range_t *ranges,
                              uint8_t *leader_id, float *phid_rad)
{
    const mode_lf_cfg_t *c = &r->cfg->modes.lf;
    behav_cfg_t ring = c->behav;
    int16_t id;
    if (s->roles.phase == ROLES_BORROW)
        ring.sector_rad = LF_TWO_PI_F;
    if (!roles_step(&s->roles, now_ms, behav_obstacle_ahead(&ring, ranges, r->cfg->modes.n_ranges, 0), &s->msg))
        s->msg.kind = ROLES_KIND_NONE;
    if (!roles_target(&s->roles, &id, phid_rad))
        return 0;
    *leader_id = (uint8_t)id;
    return 1;
}

/* Leader-follower mode, one step (mode_lf.h): the wheel speed set points
 * [mm/s] in *vl_mm_s, *vr_mm_s; 0 (stand still) for a follower that has
 * not heard its leader within stale_ms, else 1. */
static uint8_t lfm_step(mode_lf_t *s, const robot_t *r, uint32_t now_ms, uint16_t dt_ms, float *vl_mm_s,
                        float *vr_mm_s)
{
    const mode_lf_cfg_t *c = &r->cfg->modes.lf;
    behav_range_t ranges[ROBOT_MAX_RANGES];
    lf_cmd_t formation, cmd;
    uint8_t i, follows = c->role == ROBOT_LF_FOLLOWER, leader_id = c->leader_id;
    float phid_rad = c->phid_rad;

    for (i = 0; i < r->cfg->modes.n_ranges; i++) {
        ranges[i].angle_rad = r->cfg->modes.range_angle_rad[i];
        ranges[i].range_mm = r->range_mm[i] == ROBOT_RANGE_NONE ? 0.0f : (float)r->range_mm[i];
    }
    if (c->peer_mask_mm > 0.0f)
        lfm_mask_peers(r, now_ms, ranges);
    if (c->switching)
        follows = lfm_roles(s, r, now_ms, ranges, &leader_id, &phid_rad);
    s->role = follows ? NEIGH_ROLE_FOLLOWER : NEIGH_ROLE_LEADER;
    if (follows && c->centralized) {
        /* the leader's last command for this robot, while fresh */
        if (!s->has_central || (uint32_t)(now_ms - s->central_ms) > c->stale_ms) {
            s->behaviour = BEHAV_NONE;
            return 0;
        }
        formation = s->central;
    } else if (follows) {
        robot_lf_law_t law = { c->self_id, c->law, leader_id, c->leader2_id, c->ld_mm, phid_rad, c->ld2_mm };
        lf_state_t self;
        lf_state_t leader;
        uint8_t mode = LFWEDGE_WEDGE;
        if (c->wedge && lfm_heard(r, c->leader_id, now_ms, &leader) == ERR_OK) {
            lfm_trail(s, &leader);
            mode = lfm_heard_mode(r);
        }
        if (c->wedge)
            lfm_wedge_law(c, mode, c->wedge_k, &law);
        (void)lfm_state(r, c->self_id, now_ms, &self);   /* its own: never stale */
        if (c->wedge && mode == LFWEDGE_COLUMN) {
            lf_state_t point;
            lfm_trail_point(s, r, &leader, c->wedge_k, &point);
            lf_track(&c->law_cfg, &point, &self, 0.0f, 0.0f, &formation);
        } else if (lfm_law(r, now_ms, &law, &self, &formation) != ERR_OK) {
            s->behaviour = BEHAV_NONE;
            return 0;
        }
    } else {
        if (c->wedge) {
            lf_state_t own;
            (void)lfm_state(r, c->self_id, now_ms, &own);
            lfm_trail(s, &own);   /* centralized: the column's way */
            s->arg = lfwedge_step(&s->wedge, now_ms, lfm_wedge_obstacle(r, now_ms, ranges));
        }
        if (c->centralized && c->n_central > 0)
            lfm_central(s, r, now_ms);
    }
    if (follows && c->wedge) {
        behav_cfg_t ring = c->behav;
        ring.sector_rad = LF_TWO_PI_F;
        ring.d_obs_mm = c->wedge_obstacle_mm;
        s->arg = behav_obstacle_ahead(&ring, ranges, r->cfg->modes.n_ranges, 0);   /* report it to the leader */
    }
    s->behaviour = behav_step(&s->behav, now_ms, ranges, r->cfg->modes.n_ranges, follows ? &formation : 0, &cmd);
    if (!follows && c->n_path >= 2) {
        /* a leader with a path pursues it instead of its behaviours */
        lf_state_t self;
        (void)lfm_state(r, c->self_id, now_ms, &self);
        lf_pursuit((const float (*)[2])c->path_mm, c->n_path, &s->path_segment, &self, c->path_mm_s,
                   c->lookahead_mm, 300.0f, &cmd);
        if (c->path_max_rad_s > 0.0f)
            cmd.w_rad_s = lf_clamp(cmd.w_rad_s, c->path_max_rad_s);
        s->behaviour = BEHAV_NONE;
    }
    /* unicycle -> wheels, both scaled down together beyond the top speed
     * (the turn kept before the speed); each set point moves by at most
     * the motion layer's accel_mm_s2 per second from the last one (a step
     * reversal of both wheels slips a heavy robot's tyres: its odometry then
     * misleads the whole formation) */
    float vl, vr, dv_mm_s = r->cfg->motion.accel_mm_s2 * 0.001f * (float)dt_ms;
    mode_wheels(r->cfg->odom.wheel_base_mm, r->cfg->motion.max_speed_mm_s, cmd.v_mm_s, cmd.w_rad_s, &vl, &vr);
    s->vl_mm_s += lf_clamp(vl - s->vl_mm_s, dv_mm_s);
    s->vr_mm_s += lf_clamp(vr - s->vr_mm_s, dv_mm_s);
    *vl_mm_s = s->vl_mm_s;
    *vr_mm_s = s->vr_mm_s;
    return 1;
}

uint8_t mode_lf_step(mode_lf_t *s, const robot_t *r, const mode_step_t *in, float *vl_mm_s, float *vr_mm_s)
{
    uint8_t drive = 0;
    s->role = NEIGH_ROLE_NONE;
    s->msg.kind = ROLES_KIND_NONE;
    s->arg = 0;
    if (in->task == MODE_TASK_NONE && r->cfg->modes.lf.role != ROBOT_LF_OFF)
        drive = lfm_step(s, r, in->now_ms, in->dt_ms, vl_mm_s, vr_mm_s);
    if (!drive && in->task != MODE_TASK_DRIVES)
        s->vl_mm_s = s->vr_mm_s = 0.0f;   /* standing: the next ramp starts from rest */
    return drive;
}

/* The state broadcasts: this step's role and arg; at once: the message of
 * this step, a KIND_COMMAND with its v, w. */
uint8_t mode_lf_radio(const mode_lf_t *s, const robot_t *r, uint8_t now, mode_radio_t *b)
{
    (void)r;
    b->role = s->role;
    if (!now) {
        b->arg = s->arg;
        return 0;
    }
    if (s->msg.kind == ROLES_KIND_NONE)
        return 0;
    b->kind = s->msg.kind;
    b->peer_id = s->msg.peer_id;
    b->arg = s->msg.arg;
    b->has_twist = s->msg.kind == NEIGH_KIND_COMMAND;
    b->v_mm_s = s->msg_cmd.v_mm_s;
    b->w_rad_s = s->msg_cmd.w_rad_s;
    return 1;
}
