/* robot_cfg_host: see robot_cfg_host.h. Gains and limits of the robot
 * profile (firmware/core/robot_profile.h, through ROBOT_CFG_DEFAULTS);
 * geometry, encoder resolution and motor from the scenario's robot_model. */
#include "robot_cfg_host.h"

#include "err.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

int robot_cfg_from_scenario(robot_cfg_t *cfg, tagmap_t *tags, tagmap_entry_t *storage,
                            const scenario_t *s)
{
    const scn_robot_model_t *m = &s->model;
    /* the gains and limits of robot_profile.h (ROBOT_CFG_DEFAULTS), the
     * geometry, encoders and motor of the scenario's robot_model */
    *cfg = (robot_cfg_t)ROBOT_CFG_DEFAULTS;
    cfg->odom.wheel_radius_mm = (float)m->wheel_radius_mm;
    cfg->odom.wheel_base_mm = (float)m->wheel_base_mm;
    cfg->odom.ticks_per_rev = (uint16_t)m->ticks_per_rev;
    cfg->odom.diameter_ratio = 1.0f;
    cfg->speed.no_load_speed_mm_s = (float)m->no_load_speed_mm_s;
    cfg->motion.cruise_mm_s = (float)m->cruise_speed_mm_s;
    cfg->motion.max_speed_mm_s = (float)(0.875 * m->no_load_speed_mm_s);   /* ROBOT_P_MAX_SPEED_MM_S, in double */
    /* our heading-from-fixes extension (headfix.h), if the scenario asks */
    cfg->headfix.gain = s->rfid.heading_fix ? 0.5f : 0.0f;
    cfg->reader_offset_mm = (float)s->rfid.reader_offset_mm;
    cfg->tag_entry_mm = s->rfid.fix_at_entry ? (float)s->rfid.radius_mm : 0.0f;
    /* position fixes only in camera master mode (paper 003's PC as master) */
    cfg->pose_fix_enabled = s->camera.enabled && s->camera.master;
    /* end tolerances no finer than one encoder tick can resolve (robot_profile.h) */
    float mm_per_tick = (float)(2.0 * M_PI * m->wheel_radius_mm / m->ticks_per_rev);
    cfg->motion.tol_dist_mm = ROBOT_P_TOL_DIST_MM(mm_per_tick);
    cfg->motion.tol_angle_rad = ROBOT_P_TOL_ANGLE_RAD(mm_per_tick, (float)m->wheel_base_mm);
    if (s->calibration.enabled) {     /* what make calibrate fitted (UMBmark) */
        cfg->odom.wheel_base_mm = (float)s->calibration.wheel_base_mm;
        cfg->odom.diameter_ratio = (float)s->calibration.wheel_diameter_ratio;
    }
    if (!scenario_grid_cfg(s, &cfg->grid))
        cfg->grid.cols = 0;   /* no grid: grid tasks are refused */
    /* the range sensors' directions (the LF and formation modes) */
    cfg->modes.n_ranges = (uint8_t)(m->n_ranges < ROBOT_MAX_RANGES ? m->n_ranges : ROBOT_MAX_RANGES);
    for (int i = 0; i < cfg->modes.n_ranges; i++)
        cfg->modes.range_angle_rad[i] = (float)(m->ranges[i].angle_deg * M_PI / 180.0);
    robot_cfg_formation_from_scenario(&cfg->modes.formation, s);
    cfg->modes.id = MODE_ID_FORMATION;   /* unless the scenario gives it another mode (below) */
    if (!s->rfid.enabled)
        return 0;
    tagmap_init(tags, storage, TAGMAP_CAPACITY);
    for (int i = 0; i < s->rfid.n_tags; i++) {
        const scn_tag_t *t = &s->rfid.tags[i];
        if (tagmap_add(tags, (uint16_t)t->id, (int32_t)lround(t->x_mm), (int32_t)lround(t->y_mm)) != 0) {
            fprintf(stderr, "robot: %s: tag %d at (%g, %g) does not fit the firmware's tag map\n",
                    s->file, t->id, t->x_mm, t->y_mm);
            return -1;
        }
    }
    cfg->tags = tags;
    return 0;
}

typedef char scn_lf_laws_are_robot_lf_laws[SCN_LF_EQ3 == ROBOT_LF_LAW_EQ3 && SCN_LF_LPSI == ROBOT_LF_LAW_LPSI &&
                                            SCN_LF_LL == ROBOT_LF_LAW_LL ? 1 : -1];

void robot_cfg_lf_from_scenario(robot_cfg_t *cfg, const scenario_t *s, int id)
{
    const scn_lf_t *lf = &s->lf;
    const scn_lf_follower_t *f = scenario_lf_follower(lf, id);
    mode_lf_cfg_t *c = &cfg->modes.lf;
    *c = (mode_lf_cfg_t){ .role = ROBOT_LF_OFF };
    if (!lf->enabled || (id != lf->leader_id && !f))
        return;
    cfg->modes.id = MODE_ID_LF;
    c->role = f ? ROBOT_LF_FOLLOWER : ROBOT_LF_LEADER;
    c->leader_id = (uint8_t)lf->leader_id;
    c->predict = (uint8_t)lf->predict;
    c->stale_ms = (uint16_t)lf->stale_ms;
    /* a leader that lends its role keeps the followers' l^d to the borrower */
    c->ld_mm = (float)(f ? f->l_mm : lf->followers[0].l_mm);
    c->phid_rad = f ? (float)f->phi_rad : 0.0f;
    c->law = f ? (uint8_t)f->law : ROBOT_LF_LAW_EQ3;   /* SCN_LF_* = ROBOT_LF_LAW_* */
    c->leader2_id = f ? (uint8_t)f->leader2_id : 0;
    c->ld2_mm = f ? (float)f->l2_mm : 0.0f;
    /* the laws' limits: max_mm_s (default the motion layer's top speed), max_deg_s (default 300, the P3-DX's) */
    c->law_cfg = (lf_cfg_t){ .h_mm = (float)lf->h_mm, .k1_per_s = (float)lf->k_per_s,
                         .k2_per_s = (float)lf->k_per_s,
                         .v_max_mm_s = lf->max_mm_s > 0 ? (float)lf->max_mm_s : cfg->motion.max_speed_mm_s,
                         .w_max_rad_s = (float)lf->max_rad_s };
    /* AvoidObstacle at the wander speed, watching +-45 deg (ours); paper
     * 001's order: the formation law is never pre-empted (guard 0), but
     * with role switching a follower may be refused the lead (another one
     * has it) or follow a borrower past the obstacle: then AvoidObstacle
     * pre-empts the formation at the avoidance distance (ours: 400 mm was
     * too late for a P3-DX at 160 mm/s in paper001_two_requests) */
    c->behav = (behav_cfg_t){ .wander_v_mm_s = (float)lf->wander_mm_s, .wander_w_rad_s = (float)lf->wander_rad_s,
                              .avoid_v_mm_s = (float)lf->wander_mm_s, .avoid_w_rad_s = (float)lf->avoid_rad_s,
                              .d_obs_mm = (float)lf->avoid_mm, .sector_rad = (float)(M_PI / 4.0),
                              .wander_time_ms = 5000,
                              .guard_mm = lf->role_switching ? (float)lf->avoid_mm : (float)lf->guard_mm,
                              .guard_sector_rad = lf->role_switching ? (float)(100.0 * M_PI / 180.0) : 0.0f };
    c->self_id = (uint8_t)id;
    c->centralized = (uint8_t)lf->centralized;
    for (int i = 0; !f && lf->centralized && i < lf->n_followers && i < ROBOT_LF_CENTRAL_MAX; i++) {
        const scn_lf_follower_t *g = &lf->followers[i];
        c->central[c->n_central++] = (robot_lf_law_t){ (uint8_t)g->id, (uint8_t)g->law, (uint8_t)lf->leader_id,
                                                       (uint8_t)g->leader2_id, (float)g->l_mm, (float)g->phi_rad,
                                                       (float)g->l2_mm };
    }
    c->wedge = (uint8_t)lf->wedge;
    c->n_wedge = (uint8_t)lf->n_followers;
    c->wedge_ids[0] = (uint8_t)lf->leader_id;
    for (int i = 0; i < lf->n_followers && i < ROBOT_LF_CENTRAL_MAX; i++) {
        c->wedge_ids[i + 1] = (uint8_t)lf->followers[i].id;
        if (f == &lf->followers[i])
            c->wedge_k = (uint8_t)(i + 1);
    }
    c->wedge_cfg = (lfwedge_cfg_t){ (float)lf->back_mm, (float)lf->side_mm, (float)lf->column_mm,
                                    (uint16_t)lf->wedge_clear_ms };
    c->wedge_obstacle_mm = (float)lf->wedge_obstacle_mm;
    c->n_path = (uint8_t)lf->n_path;
    for (int i = 0; i < lf->n_path; i++) {
        c->path_mm[i][0] = (float)lf->path_mm[i][0];
        c->path_mm[i][1] = (float)lf->path_mm[i][1];
    }
    c->path_mm_s = (float)lf->path_mm_s;
    c->lookahead_mm = (float)lf->lookahead_mm;
    c->path_max_rad_s = (float)lf->path_max_rad_s;
    c->switching = (uint8_t)lf->role_switching;
    c->roles = (roles_cfg_t){ .id = (int16_t)id, .reply_timeout_ms = (uint16_t)lf->reply_timeout_ms,
                              .retry_ms = (uint16_t)lf->retry_ms, .clear_ms = (uint16_t)lf->clear_ms };
    /* a teammate's return lands within its footprint's reach from its axle
     * (the footprint circle's radius plus its centre's offset behind the
     * axle: 410 mm on the P3-DX) of its heard place, give or take the two
     * estimates' drift (150 mm, ours) */
    double back_mm, radius_mm;
    scenario_footprint(s, &back_mm, &radius_mm);
    c->peer_mask_mm = (float)(radius_mm + fabs(back_mm) + 150.0);
}

typedef char scn_walls_fit_mode_formation[SCN_SWITCH_MAX_WALLS == MODE_FORMATION_MAX_WALLS ? 1 : -1];

static void robot_cfg_coord_from_scenario(coord_cfg_t *c, const scenario_t *s);

/* A built-in shape's slots for the n in use, nets masked to them (as the
 * command center's FORMATION_CMD has them) */
static void switch_slots(mode_formation_slots_t *k, uint8_t kind, const formation_cfg_t *spacing, int n)
{
    formation_shape_t shape;
    memset(k, 0, sizeof *k);
    if (formation_make(&shape, kind, spacing) != ERR_OK)
        return;               /* a loaded scenario's spacings are in range */
    for (int i = 0; i < n && i < FORMATION_BUILTIN_SLOTS; i++) {
        k->offset[i] = shape.offset[i];
        k->net[i] = (uint8_t)(shape.net[i] & ((1u << n) - 1u));
    }
}

void robot_cfg_formation_from_scenario(mode_formation_cfg_t *c, const scenario_t *s)
{
    const scn_formation_t *f = &s->formation;
    const formation_cfg_t spacing = { (float)f->spacing_mm, (float)f->column_spacing_mm };
    robot_cfg_coord_from_scenario(&c->laws, s);
    c->decide = (uint8_t)(f->enabled && !f->switch_by_cc);
    c->shapes = (uint8_t)(f->enabled && f->start != FORMATION_CUSTOM);
    c->start_kind = (uint8_t)f->start;
    c->column_within_mm = (int16_t)lround(f->column_within_mm);
    c->wedge_switch = (uint8_t)f->wedge_switch;
    c->wedge_below_y_mm = (int16_t)lround(f->wedge_below_y_mm);
    switch_slots(&c->column, FORMATION_COLUMN, &spacing, f->n_followers);
    switch_slots(&c->wedge, FORMATION_WEDGE, &spacing, f->n_followers);
    /* the road's walls, as the loader checked them (at most MODE_FORMATION_MAX_WALLS, axis-aligned, in
     * int16 mm): each one's extent along x and y */
    c->n_walls = 0;
    for (int i = 0; i < s->world.n_obstacles && c->n_walls < MODE_FORMATION_MAX_WALLS; i++) {
        const scn_obstacle_t *o = &s->world.obstacles[i];
        double hx, hy;
        scenario_obstacle_extent(o, &hx, &hy);
        if (o->kind == SCN_OBST_WALL)
            c->wall[c->n_walls++] = (mode_formation_wall_t){ (int16_t)lround(o->x_mm - hx), (int16_t)lround(o->x_mm + hx),
                                                             (int16_t)lround(o->y_mm - hy), (int16_t)lround(o->y_mm + hy) };
    }
}

static void robot_cfg_coord_from_scenario(coord_cfg_t *c, const scenario_t *s)
{
    const scn_formation_t *f = &s->formation;
    /* paper 000's defaults (coord.h); without a formation section its T and
     * v_max (1 s, 125 mm/s) for a command sent by hand */
    coord_default_cfg(c, (float)s->model.wheel_base_mm, f->enabled ? (float)f->v_max_mm_s : 125.0f,
                      (uint16_t)(f->enabled ? f->cycle_ms : 1000),
                      s->model.n_ranges > 0 ? (float)s->model.ranges[0].max_range_mm : 1000.0f);
    if (!f->enabled)
        return;
    if (!f->self_assessment)
        c->k_c_1_s = 0.0f;                  /* ablation: eq 11 off */
    if (!f->repulsion)
        c->avoid.k_eps = 1e-6f;             /* ablation: ~0 push (the field still counts for "faster") */
    c->predict = (uint8_t)f->predict;
    c->guard = (uint8_t)f->guard;
    c->track = (uint8_t)f->track;
    c->trail = (uint8_t)f->trail;
    if (f->track || f->footprint_d_safe) {
        /* ours: the safe distances sized to the footprint (a disc of radius
         * r touches another at 2 r): between robots 2 r + 60 mm, below the
         * column's spacing; to obstacles r + 70 mm, so the column fits the
         * 500 mm road without edge following */
        double back_mm, r_mm;
        scenario_footprint(s, &back_mm, &r_mm);
        c->avoid.robot_safe_mm = (float)(2.0 * r_mm + 60.0);
        c->avoid.k_eps = 0.25f * c->avoid.robot_safe_mm * c->avoid.robot_safe_mm;
        c->avoid.obstacle_safe_mm = (float)(r_mm + 70.0);
        if (!f->repulsion)
            c->avoid.k_eps = 1e-6f;
    }
}

typedef char scn_init002_fits_robot002[SCN_INIT002_FIRMWARE_MAX == ROBOT002_MAX ? 1 : -1];

void robot_cfg_i002_from_scenario(robot_cfg_t *cfg, const scenario_t *s, int id)
{
    const scn_init002_t *c = &s->init002;
    robot002_cfg_t *r = &cfg->modes.init002;
    memset(r, 0, sizeof *r);
    if (!c->enabled)
        return;
    cfg->modes.id = MODE_ID_INIT002;
    r->n = (uint8_t)s->n_robots;
    r->self_id = (uint8_t)id;
    r->leader_id = (uint8_t)c->leader_id;
    r->group_size = (uint8_t)c->group_size;
    for (int i = 0; i < s->n_robots; i++) {
        r->id[i] = (uint8_t)s->robots[i].id;
        r->slot[i] = (vhrt_slot_t){ (float)c->slot_right_mm[i], (float)c->slot_back_mm[i] };
    }
    r->step_ms = (uint32_t)lround(c->step_s * 1000.0);
    r->min_step_ms = (uint32_t)lround(c->min_step_s * 1000.0);
    r->settle_mm = (float)c->settle_mm;
    r->stale_ms = 100;                        /* ten 10 ms radio periods */
    scenario_init002_law(c, &r->law);
    if (s->physics_kinematic) {
        cfg->speed.kp_permille_per_mm_s = 0.0f;
        cfg->speed.ki_permille_per_mm = 0.0f;
        cfg->speed.ref_lag_ms = 0;
    }
}
