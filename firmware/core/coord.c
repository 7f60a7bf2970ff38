/* coord: paper 000's distributed loop (A10) for one follower. See coord.h. */
#include "coord.h"
#include "err.h"
#include "trigger.h"

#include <math.h>

void coord_default_cfg(coord_cfg_t *cfg, float wheel_base_mm, float v_max_mm_s, uint16_t cycle_ms,
                       float max_range_mm)
{
    const coord_cfg_t d = COORD_CFG_DEFAULTS(wheel_base_mm, v_max_mm_s, cycle_ms, max_range_mm);
    *cfg = d;   /* d_min: no spinning for a few mm; kappa "a little faster"; end slow-downs ~the
                   motors' 50 ms lag; d_safe ~1.5 robot diameters, |F| = d_safe/4 at d_safe */
}

int coord_init(coord_t *c, const coord_cfg_t *cfg)
{
    if (coordmove_check_cfg(&cfg->move) != ERR_OK || avoid_check_cfg(&cfg->avoid) != ERR_OK ||
        !(cfg->k_c_1_s >= 0.0f && cfg->k_c_1_s <= 10.0f) || cfg->peer_timeout_ms == 0u ||
        cfg->target_timeout_ms == 0u || !(cfg->done_mm >= 0.0f && cfg->done_mm < 1.0e4f) ||
        !(cfg->target_still_mm_s >= 0.0f && cfg->target_still_mm_s < 1.0e4f) || cfg->predict > 1u || cfg->guard > 1u ||
        cfg->track > 1u || cfg->trail > 1u ||
        (cfg->track && (!(cfg->track_h_mm >= 1.0f && cfg->track_h_mm <= 1000.0f) ||
                        !(cfg->track_k_1_s >= 0.0f && cfg->track_k_1_s <= 20.0f) ||
                        !(cfg->track_rep_1_s >= 0.0f && cfg->track_rep_1_s <= 50.0f))))
        return ERR_INVAL;
    c->cfg = cfg;
    c->has_formation = 0;
    c->slot = 0;
    c->rules = 0;
    c->cycle_running = 0;
    c->shape.kind = FORMATION_NONE;
    c->shape.n_slots = 0;
    c->dv_mm_s = 0.0f;
    c->cycle_start_ms = 0;
    c->cycles = 0;
    c->assessments = 0;
    c->trail_head = 0;
    c->trail_n = 0;
    coordmove_init(&c->move, &cfg->move);
    avoid_init(&c->avoid, &cfg->avoid);
    return ERR_OK;
}

int coord_set_formation(coord_t *c, const formation_shape_t *shape, uint8_t slot)
{
    if (slot >= shape->n_slots || shape->n_slots > FORMATION_MAX_SLOTS)
        return ERR_INVAL;
    c->shape = *shape;
    c->slot = slot;
    c->has_formation = 1;
    c->cycle_running = 0;          /* replan at once for the new slot */
    c->dv_mm_s = 0.0f;             /* the old net's comparison no longer holds */
    return ERR_OK;
}

float coord_delta_v(float k_c_1_s, float e_self_mm, const float *e_peer_mm, uint8_t n)
{
    float dv = 0.0f;
    uint8_t i;
    for (i = 0; i < n; i++)
        dv += k_c_1_s * (e_self_mm - e_peer_mm[i]);   /* f(e_i, e_j) = k_c (e_j - e_i) */
    return dv;
}

/* 1 if the peer was heard within the timeout at now_ms */
static uint8_t fresh(uint32_t now_ms, uint32_t heard_ms, uint32_t timeout_ms)
{
    return (uint8_t)((uint32_t)(now_ms - heard_ms) <= timeout_ms);
}

static void stand_still(coord_t *c, coord_output_t *out, uint8_t rule)
{
    out->v_left_mm_s = 0.0f;
    out->v_right_mm_s = 0.0f;
    out->rules = rule;
    c->cycle_running = 0;
}

/* Keep the target's heard position (x, y) [mm] on the trail when it is a
 * step away from the newest point. */
static void trail_add(coord_t *c, float x_mm, float y_mm)
{
    if (c->trail_n > 0) {
        float dx = x_mm - (float)c->trail_mm[c->trail_head][0], dy = y_mm - (float)c->trail_mm[c->trail_head][1];
        if (dx * dx + dy * dy < COORD_TRAIL_STEP_MM * COORD_TRAIL_STEP_MM)
            return;
        c->trail_head = (uint8_t)((c->trail_head + 1u) % COORD_TRAIL_LEN);
    }
    c->trail_mm[c->trail_head][0] = (int16_t)x_mm;
    c->trail_mm[c->trail_head][1] = (int16_t)y_mm;
    if (c->trail_n < COORD_TRAIL_LEN)
        c->trail_n++;
}

/* The point back_mm behind (x, y) along the trail in *px, *py and the
 * path's direction there (unit, the way the target went) in *dx, *dy: 1, or
 * 0 if the trail is shorter than that. */
static uint8_t trail_back(const coord_t *c, float x, float y, float back_mm, float *px, float *py, float *dx,
                          float *dy)
{
    uint8_t i, k = c->trail_head;
    for (i = 0; i < c->trail_n; i++) {
        float qx = (float)c->trail_mm[k][0], qy = (float)c->trail_mm[k][1];
        float ex = x - qx, ey = y - qy, len = sqrtf(ex * ex + ey * ey);
        if (len > 0.5f) {
            if (len >= back_mm) {
                *dx = ex / len;
                *dy = ey / len;
                *px = x - back_mm * *dx;
                *py = y - back_mm * *dy;
                return 1;
            }
            back_mm -= len;
            x = qx;
            y = qy;
        }
        k = (uint8_t)((k + COORD_TRAIL_LEN - 1u) % COORD_TRAIL_LEN);
    }
    return 0;
}

/* Our guard of the tracking law (coord.h): 0 if driving the axle at
 * forward speed v [mm/s] along the heading would close on a robot heard
 * within d_safe (the potential field's points) or an obstacle point seen
 * within obstacle_safe (a range reading short of the maximum), else v; ch,
 * sh: the cosine and sine of the robot's heading. */
static float coord_clear(const coord_cfg_t *cfg, const coord_input_t *in, const avoid_point_t *pts, uint8_t n_pts,
                         float ch, float sh, float v)
{
    uint8_t i;
    for (i = 0; i < n_pts + in->n_ranges; i++) {
        float qx, qy, safe;
        if (i < n_pts) {
            qx = pts[i].x_mm;
            qy = pts[i].y_mm;
            safe = cfg->avoid.robot_safe_mm;
        } else {
            const avoid_range_t *r = &in->ranges[i - n_pts];
            if (r->dist_mm >= cfg->avoid.max_range_mm)
                continue;
            qx = in->x_mm + r->dist_mm * cosf(in->theta_rad + r->angle_rad);
            qy = in->y_mm + r->dist_mm * sinf(in->theta_rad + r->angle_rad);
            safe = cfg->avoid.obstacle_safe_mm;
        }
        float dx = qx - in->x_mm, dy = qy - in->y_mm, along = dx * ch + dy * sh;
        if (dx * dx + dy * dy < safe * safe && along * v > 0.0f)
            return 0.0f;                               /* towards it: no further */
    }
    return v;
}

/* Our tracking law, one tick (coord.h): the slot's reference (p_d in
 * out->x_d_mm, y_d_mm and the unit direction (ex, ey) of its frame: the
 * target's heading, or the trail's), its velocity (vx, vy) [mm/s], the
 * frame's turn rate w [rad/s] about the target's (tx, ty) [mm]; wheel set
 * points into out. */
static void coord_track(coord_t *c, const coord_input_t *in, float tx, float ty, float ex, float ey, float vx,
                        float vy, float w, const avoid_point_t *pts, uint8_t n_pts, coord_output_t *out)
{
    const coord_cfg_t *cfg = c->cfg;
    float ch = cosf(in->theta_rad), sh = sinf(in->theta_rad), h = cfg->track_h_mm;
    /* the reference point h ahead of the slot along its frame, from the frame's origin the target */
    float rx = out->x_d_mm + h * ex, ry = out->y_d_mm + h * ey;
    /* u: that point's velocity (the slot's, plus w x its offset from the
     * target), plus k times the error of our point h ahead [mm/s] */
    float ux = vx - w * (ry - ty) + cfg->track_k_1_s * (rx - in->x_mm - h * ch);
    float uy = vy + w * (rx - tx) + cfg->track_k_1_s * (ry - in->y_mm - h * sh);
    float fx, fy, heading, speed;
    out->rules = 0;
    if (avoid_repulsion(&cfg->avoid, in->x_mm, in->y_mm, pts, n_pts, &fx, &fy)) {
        ux += cfg->track_rep_1_s * fx;                 /* A7 every tick, as a velocity */
        uy += cfg->track_rep_1_s * fy;
        out->rules |= COORD_RULE_REPULSE;
    }
    speed = sqrtf(ux * ux + uy * uy);
    heading = atan2f(uy, ux);
    if (speed > 1.0f &&
        avoid_edge(&c->avoid, in->x_mm, in->y_mm, in->theta_rad, in->ranges, in->n_ranges, pts, n_pts,
                   out->x_d_mm, out->y_d_mm, fminf(out->e_mm, cfg->move.v_max_mm_s * 0.001f *
                   (float)cfg->move.cycle_ms), &heading)) {
        ux = speed * cosf(heading);                    /* A8: along the edge */
        uy = speed * sinf(heading);
        out->rules |= COORD_RULE_EDGE;
    }
    /* [v, w] = M^-1 u (no closing in on a robot or obstacle near by), then
     * the wheels, scaled together to v_max */
    float v = coord_clear(cfg, in, pts, n_pts, ch, sh, ux * ch + uy * sh);
    float half = 0.5f * cfg->move.wheel_base_mm * (uy * ch - ux * sh) / h;
    float vl = v - half, vr = v + half, top = fmaxf(fabsf(vl), fabsf(vr));
    float scale = top > cfg->move.v_max_mm_s ? cfg->move.v_max_mm_s / top : 1.0f;
    if (scale < 1.0f)
        out->rules |= COORD_RULE_SAT;
    out->v_left_mm_s = vl * scale;
    out->v_right_mm_s = vr * scale;
}

void coord_step(coord_t *c, const coord_input_t *in, coord_output_t *out)
{
    const coord_cfg_t *cfg = c->cfg;
    avoid_point_t near_pts[COORD_MAX_PEERS + 1];
    float e_net[COORD_MAX_PEERS];
    float tx, ty, tth, dx, dy, fx, fy, dist, heading;
    uint8_t i, n_pts = 0, n_net = 0, faster = 0, inside;
    coordmove_plan_t plan;

    out->assessed = 0;
    out->e_mm = 0.0f;
    out->x_d_mm = in->x_mm;
    out->y_d_mm = in->y_mm;
    if (!c->has_formation || !in->has_target ||
        !fresh(in->now_ms, in->target_heard_ms, cfg->target_timeout_ms)) {
        stand_still(c, out, COORD_RULE_NOTARGET);
        return;
    }

    /* step 2: p_d by eq 9, from the target pose heard (or carried forward) */
    tx = in->target_x_mm;
    ty = in->target_y_mm;
    tth = in->target_theta_rad;
    float ahead_mm = 0.0f;
    if (cfg->predict || cfg->track) {
        /* to the end of the coming cycle; tracking: to now, turning too */
        float ahead_s = 0.001f * (float)((uint32_t)(in->now_ms - in->target_heard_ms) +
                                         (cfg->track ? 0u : cfg->move.cycle_ms));
        ahead_mm = in->target_v_mm_s * ahead_s;
        if (cfg->track)
            tth += in->target_w_rad_s * ahead_s;
    }
    /* the one cosine and sine of the target's heading this step: the
     * prediction, eq 9 and the tracking frame share them */
    float ex = cosf(tth), ey = sinf(tth);
    if (cfg->predict || cfg->track) {
        tx += ahead_mm * ex;
        ty += ahead_mm * ey;
    }
    (void)formation_desired_cs(&c->shape, c->slot, tx, ty, ex, ey, &out->x_d_mm, &out->y_d_mm);
    /* tracking: the slot's frame and velocity; with the trail, a slot
     * behind the target on its path (coord.h) */
    float vx = in->target_v_mm_s * ex, vy = in->target_v_mm_s * ey;
    float w = in->target_w_rad_s;
    if (cfg->track && cfg->trail) {
        const formation_offset_t *o = &c->shape.offset[c->slot];
        float px, py;
        trail_add(c, in->target_x_mm, in->target_y_mm);
        if (o->forward_mm < 0 && trail_back(c, tx, ty, -(float)o->forward_mm, &px, &py, &ex, &ey)) {
            out->x_d_mm = px - (float)o->left_mm * ey;
            out->y_d_mm = py + (float)o->left_mm * ex;
            vx = fabsf(in->target_v_mm_s) * ex;
            vy = fabsf(in->target_v_mm_s) * ey;
            w = 0.0f;
        }
    }
    dx = out->x_d_mm - in->x_mm;
    dy = out->y_d_mm - in->y_mm;
    out->e_mm = sqrtf(dx * dx + dy * dy);

    /* the robots around: fresh peers and the target (A7, and A8's filter) */
    for (i = 0; i < in->n_peers && n_pts < COORD_MAX_PEERS; i++) {
        const coord_peer_t *p = &in->peers[i];
        if (!fresh(in->now_ms, p->heard_ms, cfg->peer_timeout_ms))
            continue;
        near_pts[n_pts].x_mm = p->x_mm;
        near_pts[n_pts].y_mm = p->y_mm;
        n_pts++;
        if (p->formation == c->shape.kind && p->slot >= 0 && p->e_mm >= 0.0f &&
            formation_acquainted(&c->shape, c->slot, (uint8_t)p->slot))
            e_net[n_net++] = p->e_mm;
    }
    near_pts[n_pts].x_mm = in->target_x_mm;
    near_pts[n_pts].y_mm = in->target_y_mm;
    n_pts++;

    /* step 3: on a coordination event, assess and compare (eq 11) */
    if (in->events & (TRIGGER_TRAVEL | TRIGGER_TAG)) {
        c->dv_mm_s = coord_delta_v(cfg->k_c_1_s, out->e_mm, e_net, n_net);
        c->assessments++;
        out->assessed = 1;
    }

    if (cfg->track) {
        coord_track(c, in, tx, ty, ex, ey, vx, vy, w, near_pts, n_pts, out);
        return;
    }

    /* step 6: complete */
    if (fabsf(in->target_v_mm_s) <= cfg->target_still_mm_s && out->e_mm < cfg->done_mm) {
        stand_still(c, out, COORD_RULE_DONE);
        return;
    }

    /* a new cycle every T (or at once when guarded and a robot came inside
     * d_safe): steps 2, 4, 5 */
    out->rules = 0;
    inside = avoid_repulsion(&cfg->avoid, in->x_mm, in->y_mm, near_pts, n_pts, &fx, &fy);
    if (!c->cycle_running || (uint32_t)(in->now_ms - c->cycle_start_ms) >= cfg->move.cycle_ms ||
        (cfg->guard && inside && !(c->rules & COORD_RULE_REPULSE))) {
        c->rules = 0;
        if (inside) {
            dx += fx;                                  /* step 4: D' = D + F */
            dy += fy;
            faster = 1;
            c->rules |= COORD_RULE_REPULSE;
        }
        dist = sqrtf(dx * dx + dy * dy);
        heading = dist > 0.0f ? atan2f(dy, dx) : in->theta_rad;
        if (avoid_edge(&c->avoid, in->x_mm, in->y_mm, in->theta_rad, in->ranges, in->n_ranges,
                       near_pts, n_pts, out->x_d_mm, out->y_d_mm,
                       fminf(dist, cfg->move.v_max_mm_s * 0.001f * (float)cfg->move.cycle_ms),
                       &heading)) {
            faster = 1;                                /* step 5 */
            c->rules |= COORD_RULE_EDGE;
        }
        coordmove_plan(&cfg->move, dist, heading, in->theta_rad, c->dv_mm_s, faster, &plan);
        if (plan.saturated)
            c->rules |= COORD_RULE_SAT;
        coordmove_start(&c->move, &plan, in->x_mm, in->y_mm, in->theta_rad, in->now_ms);
        c->cycle_start_ms = in->now_ms;
        c->cycle_running = 1;
        c->cycles++;
        out->rules |= COORD_RULE_PLAN;
    }
    out->rules |= c->rules;
    (void)coordmove_step(&c->move, in->x_mm, in->y_mm, in->theta_rad, in->now_ms,
                         &out->v_left_mm_s, &out->v_right_mm_s);
}
