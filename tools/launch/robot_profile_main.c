/* robot-profile: the robot a scenario (or a robot model file) describes, as
 * the header an AVR or ESP8266 image is built with (make firmware PROFILE=,
 * mk/avr.mk; tools/launch/run.py passes the scenario of the run), so the image
 * and the simulated robots are the same robot: the geometry, encoders and
 * motor of its robot_model, the odometry's wheel base and diameter ratio
 * of its calibration section. The gains stay firmware/core/robot_profile.h's,
 * the one place they are written. The file is read by the scenario loader,
 * so a value out of range is refused with file:line: field (exit 2). */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "cli_table.h"
#include "robot_cfg_host.h"
#include "robot_profile.h"
#include "scenario.h"

static const char USAGE[] =
    "usage: robot-profile FILE [--header OUT.H [--id N]]\n"
    "The robot of FILE, a scenario (its robot_model and calibration) or a robot model file (one\n"
    "mapping of robot_model fields, e.g. scenarios/models/p3dx.yaml), checked by the scenario\n"
    "loader; prints one line with its values.\n"
    "  --header OUT.H   write the header an AVR / ESP8266 image is built with (make firmware PROFILE=FILE)\n"
    "  --id N           FILE a scenario: the header also carries robot N's controller-mode configuration\n"
    "                   from its sections (formation: paper 000's laws; leader_follower: papers 001/004's\n"
    "                   role, law, wedge, path and behaviours; each as the host robot takes it)\n"
    "Exit status: 0, 2 a bad file (file:line: field: why) or bad usage.\n";

/* a float constant C reads back exactly: 30 -> 30.0f, 0.1 -> 0.100000001f */
static void fconst(char *out, size_t len, double v)
{
    snprintf(out, len, "%.9g", (double)(float)v);
    if (!strpbrk(out, ".eEn"))
        strncat(out, ".0", len - strlen(out) - 1);
    strncat(out, "f", len - strlen(out) - 1);
}

/* ROBOT_P_FORMATION_CFG: the formation mode's configuration the host
 * robot takes from the scenario for robot id
 * (robot_cfg_formation_from_scenario: the laws, the switches the robots
 * decide, the column and wedge shapes, the road's walls), as the
 * initializer of a mode_formation_cfg_t (modes/mode_formation.h; the laws'
 * fields those of COORD_CFG_DEFAULTS), which that header then gives the
 * image; only for a robot the scenario's formation section names (none for
 * another robot). */
static void write_slots(FILE *f, const char *name, const mode_formation_slots_t *k)
{
    fprintf(f, "    .%s = { .offset = {", name);
    for (int i = 0; i < FORMATION_BUILTIN_SLOTS; i++)
        fprintf(f, "%s{ %d, %d }", i ? ", " : " ", k->offset[i].forward_mm, k->offset[i].left_mm);
    fprintf(f, " }, .net = {");
    for (int i = 0; i < FORMATION_BUILTIN_SLOTS; i++)
        fprintf(f, "%s%u", i ? ", " : " ", (unsigned)k->net[i]);
    fprintf(f, " } }, \\\n");
}

static int write_modes(FILE *f, const scenario_t *s, int id)
{
    const scn_formation_t *fo = &s->formation;
    if (!fo->enabled || (id != fo->target_id && scenario_formation_slot(fo, id) < 0))
        return 0;
    static mode_formation_cfg_t mc;
    robot_cfg_formation_from_scenario(&mc, s);
    const coord_cfg_t *c = &mc.laws;
    const coordmove_cfg_t *m = &c->move;
    const avoid_cfg_t *a = &c->avoid;
    double v[] = { m->wheel_base_mm, m->v_max_mm_s, m->d_min_mm, m->kappa, m->tol_rad, m->tol_mm, m->kp_rot_1_s,
                   m->kp_dist_1_s, m->kp_heading_mm_s_rad, m->min_speed_mm_s, a->robot_safe_mm, a->k_eps,
                   a->obstacle_safe_mm, a->slant_rad, a->max_range_mm, a->peer_radius_mm, c->k_c_1_s, c->done_mm,
                   c->target_still_mm_s, c->track_h_mm, c->track_k_1_s, c->track_rep_1_s };
    char k[sizeof v / sizeof v[0]][40];
    for (size_t i = 0; i < sizeof v / sizeof v[0]; i++)
        fconst(k[i], sizeof k[i], v[i]);
    fprintf(f, "/* robot %d's formation mode (%s: formation, robot_model, its walls), for\n"
               " * modes/mode_formation.h */\n"
               "#if defined(MODE_FORMATION_MAX_WALLS) && MODE_FORMATION_MAX_WALLS < %u   /* else the default, 4 */\n"
               "#error \"the scenario's road has %u walls, beyond this build's MODE_FORMATION_MAX_WALLS\"\n"
               "#endif\n"
               "#define ROBOT_P_FORMATION_CFG { .laws = { \\\n"
               "    .move = { .wheel_base_mm = %s, .v_max_mm_s = %s, .cycle_ms = %u, .d_min_mm = %s, .kappa = %s, \\\n"
               "              .tol_rad = %s, .tol_mm = %s, .kp_rot_1_s = %s, .kp_dist_1_s = %s, \\\n"
               "              .kp_heading_mm_s_rad = %s, .min_speed_mm_s = %s }, \\\n"
               "    .avoid = { .robot_safe_mm = %s, .k_eps = %s, .exponent = %u, .obstacle_safe_mm = %s, \\\n"
               "               .slant_rad = %s, .max_range_mm = %s, .peer_radius_mm = %s }, \\\n"
               "    .k_c_1_s = %s, .peer_timeout_ms = %luUL, .target_timeout_ms = %luUL, .done_mm = %s, \\\n"
               "    .target_still_mm_s = %s, .predict = %u, .guard = %u, .track = %u, .track_h_mm = %s, \\\n"
               "    .track_k_1_s = %s, .track_rep_1_s = %s, .trail = %u }, \\\n"
               "    .decide = %u, .shapes = %u, .start_kind = %u, .n_walls = %u, .wedge_switch = %u, \\\n"
               "    .column_within_mm = %d, .wedge_below_y_mm = %d, \\\n",
            id, s->file, (unsigned)mc.n_walls, (unsigned)mc.n_walls, k[0], k[1], (unsigned)m->cycle_ms, k[2], k[3],
            k[4], k[5], k[6], k[7], k[8], k[9], k[10], k[11], (unsigned)a->exponent, k[12], k[13], k[14], k[15], k[16],
            (unsigned long)c->peer_timeout_ms, (unsigned long)c->target_timeout_ms, k[17], k[18], (unsigned)c->predict,
            (unsigned)c->guard, (unsigned)c->track, k[19], k[20], k[21], (unsigned)c->trail, (unsigned)mc.decide,
            (unsigned)mc.shapes, (unsigned)mc.start_kind, (unsigned)mc.n_walls, (unsigned)mc.wedge_switch,
            mc.column_within_mm, mc.wedge_below_y_mm);
    write_slots(f, "column", &mc.column);
    write_slots(f, "wedge", &mc.wedge);
    fprintf(f, "    .wall = {");
    for (int i = 0; i < mc.n_walls; i++)
        fprintf(f, "%s{ %d, %d, %d, %d }", i ? ", " : " ", mc.wall[i].x0_mm, mc.wall[i].x1_mm, mc.wall[i].y0_mm,
                mc.wall[i].y1_mm);
    fprintf(f, "%s } }\n", mc.n_walls ? "" : " { 0, 0, 0, 0 }");   /* none: C99 has no empty braces */
    return 0;
}

/* ROBOT_P_LF_CFG: the leader-follower mode's configuration the host
 * robot takes from the scenario for robot id (robot_cfg_lf_from_scenario:
 * its role, law, the wedge, the centralized mode's followers, the path, the
 * behaviours), as the initializer of a mode_lf_cfg_t (modes/mode_lf.h),
 * which that header then gives the image; only for the leader and the
 * followers of the scenario's leader_follower section. Its tables must fit
 * the image's (ROBOT_LF_CENTRAL_MAX, ROBOT_LF_PATH_MAX: mk/avr.mk sets
 * them smaller on the AVR; the loader refuses a section beyond them for an
 * AVR robot, the #error below is the build's own check). */
static void fc(char *out, double v)
{
    fconst(out, 40, v);
}

static int write_lf(FILE *f, const scenario_t *s, int id)
{
    const scn_lf_t *lf = &s->lf;
    if (!lf->enabled || (id != lf->leader_id && !scenario_lf_follower(lf, id)))
        return 0;
    static robot_cfg_t cfg;
    static tagmap_t tags;
    static tagmap_entry_t storage[TAGMAP_CAPACITY];
    if (robot_cfg_from_scenario(&cfg, &tags, storage, s))
        return -1;
    robot_cfg_lf_from_scenario(&cfg, s, id);
    const mode_lf_cfg_t *c = &cfg.modes.lf;
    char k[24][40];
    fc(k[0], c->ld2_mm), fc(k[1], c->ld_mm), fc(k[2], c->phid_rad);
    fc(k[3], c->law_cfg.h_mm), fc(k[4], c->law_cfg.k1_per_s), fc(k[5], c->law_cfg.k2_per_s);
    fc(k[6], c->law_cfg.v_max_mm_s), fc(k[7], c->law_cfg.w_max_rad_s);
    fc(k[8], c->behav.wander_v_mm_s), fc(k[9], c->behav.wander_w_rad_s), fc(k[10], c->behav.avoid_v_mm_s);
    fc(k[11], c->behav.avoid_w_rad_s), fc(k[12], c->behav.d_obs_mm), fc(k[13], c->behav.sector_rad);
    fc(k[14], c->behav.guard_mm), fc(k[15], c->behav.guard_sector_rad);
    fc(k[16], c->wedge_cfg.back_mm), fc(k[17], c->wedge_cfg.side_mm), fc(k[18], c->wedge_cfg.column_mm);
    fc(k[19], c->wedge_obstacle_mm), fc(k[20], c->path_mm_s), fc(k[21], c->lookahead_mm);
    fc(k[22], c->path_max_rad_s), fc(k[23], c->peer_mask_mm);
    int n_ids = c->n_wedge + 1 > ROBOT_LF_CENTRAL_MAX + 1 ? ROBOT_LF_CENTRAL_MAX + 1 : c->n_wedge + 1;
    fprintf(f, "/* robot %d's leader-follower mode (%s: leader_follower, robot_model), for\n"
               " * modes/mode_lf.h */\n"
               "#if ROBOT_LF_CENTRAL_MAX < %u || ROBOT_LF_PATH_MAX < %u\n"
               "#error \"the scenario's leader_follower section has %u followers and %u waypoints, beyond this "
               "build's ROBOT_LF_CENTRAL_MAX or ROBOT_LF_PATH_MAX\"\n"
               "#endif\n"
               "#define ROBOT_P_LF_CFG { .role = %u, .self_id = %u, .leader_id = %u, .predict = %u, .law = %u, \\\n"
               "    .leader2_id = %u, .ld2_mm = %s, .stale_ms = %u, .ld_mm = %s, .phid_rad = %s, \\\n"
               "    .law_cfg = { .h_mm = %s, .k1_per_s = %s, .k2_per_s = %s, .v_max_mm_s = %s, .w_max_rad_s = %s }, \\\n"
               "    .behav = { .wander_v_mm_s = %s, .wander_w_rad_s = %s, .avoid_v_mm_s = %s, .avoid_w_rad_s = %s, \\\n"
               "               .d_obs_mm = %s, .sector_rad = %s, .wander_time_ms = %u, .guard_mm = %s, \\\n"
               "               .guard_sector_rad = %s }, \\\n"
               "    .switching = %u, .roles = { .id = %d, .reply_timeout_ms = %u, .retry_ms = %u, .clear_ms = %u }, \\\n"
               "    .centralized = %u, .n_central = %u, .central = {",
            id, s->file, (unsigned)(lf->n_followers), (unsigned)lf->n_path, (unsigned)lf->n_followers,
            (unsigned)lf->n_path, (unsigned)c->role, (unsigned)c->self_id, (unsigned)c->leader_id,
            (unsigned)c->predict, (unsigned)c->law, (unsigned)c->leader2_id, k[0], (unsigned)c->stale_ms, k[1], k[2],
            k[3], k[4], k[5], k[6], k[7], k[8], k[9], k[10], k[11], k[12], k[13], (unsigned)c->behav.wander_time_ms,
            k[14], k[15], (unsigned)c->switching, (int)c->roles.id, (unsigned)c->roles.reply_timeout_ms,
            (unsigned)c->roles.retry_ms, (unsigned)c->roles.clear_ms, (unsigned)c->centralized,
            (unsigned)c->n_central);
    for (int i = 0; i < c->n_central; i++) {
        const robot_lf_law_t *g = &c->central[i];
        char a[3][40];
        fc(a[0], g->ld_mm), fc(a[1], g->phid_rad), fc(a[2], g->ld2_mm);
        fprintf(f, "%s{ %u, %u, %u, %u, %s, %s, %s }", i ? ", " : " ", (unsigned)g->id, (unsigned)g->law,
                (unsigned)g->leader_id, (unsigned)g->leader2_id, a[0], a[1], a[2]);
    }
    fprintf(f, "%s }, \\\n    .wedge = %u, .wedge_k = %u, .n_wedge = %u, .wedge_ids = {",
            c->n_central ? "" : " { 0 }", (unsigned)c->wedge, (unsigned)c->wedge_k, (unsigned)c->n_wedge);
    for (int i = 0; i < n_ids; i++)
        fprintf(f, "%s%u", i ? ", " : " ", (unsigned)c->wedge_ids[i]);
    fprintf(f, " }, \\\n    .wedge_cfg = { %s, %s, %s, %u }, .wedge_obstacle_mm = %s, \\\n    .n_path = %u, .path_mm = {",
            k[16], k[17], k[18], (unsigned)c->wedge_cfg.clear_ms, k[19], (unsigned)c->n_path);
    for (int i = 0; i < c->n_path; i++) {
        char a[2][40];
        fc(a[0], c->path_mm[i][0]), fc(a[1], c->path_mm[i][1]);
        fprintf(f, "%s{ %s, %s }", i ? ", " : " ", a[0], a[1]);
    }
    fprintf(f, "%s }, .path_mm_s = %s, .lookahead_mm = %s, .path_max_rad_s = %s, \\\n    .peer_mask_mm = %s }\n",
            c->n_path ? "" : " { 0.0f, 0.0f }", k[20], k[21], k[22], k[23]);
    return 0;
}

static int is_scenario(const char *path)
{
    char line[512];
    FILE *f = fopen(path, "r");
    int yes = 0;
    while (f && !yes && fgets(line, sizeof line, f))
        yes = strncmp(line, "robots:", 7) == 0;
    if (f)
        fclose(f);
    return yes;
}

int main(int argc, char **argv)
{
    const char *path = NULL, *header = NULL;
    int id = 0;
    const cli_opt_t opts[] = {
        {.name = "--header", .str = &header},
        {.name = "--id", .num = &id, .lo = 1, .hi = SCN_MAX_ROBOT_ID},
        {.name = "FILE", .str = &path},
        {0},
    };
    int rc = cli_options(argc, argv, "robot-profile", USAGE, opts);
    if (rc >= 0)
        return rc;
    if (!path)
        return cli_refuse("robot-profile", USAGE, "FILE is missing");
    static scenario_t s;
    char err[1024];
    scn_robot_model_t m;
    double odom_base, ratio = 0.0;
    if (is_scenario(path)) {
        if (scenario_load(&s, path, err, sizeof err)) {
            fprintf(stderr, "%s\n", err);
            return 2;
        }
        m = s.model;
        odom_base = s.calibration.enabled ? s.calibration.wheel_base_mm : m.wheel_base_mm;
        ratio = s.calibration.enabled ? s.calibration.wheel_diameter_ratio : 0.0;
    } else {
        if (scenario_load_model(&m, path, err, sizeof err)) {
            fprintf(stderr, "%s\n", err);
            return 2;
        }
        odom_base = m.wheel_base_mm;
    }
    printf("robot profile %s: wheel radius %g mm, wheel base %g mm (odometry %g mm, E_d %g), %d ticks/rev, "
           "no-load %g mm/s, cruise %g mm/s\n", path, m.wheel_radius_mm, m.wheel_base_mm, odom_base,
           ratio == 0.0 ? 1.0 : ratio, m.ticks_per_rev, m.no_load_speed_mm_s, m.cruise_speed_mm_s);
    if (!header)
        return 0;
    char tmp[600], v[6][40];
    snprintf(tmp, sizeof tmp, "%s.tmp", header);
    FILE *f = fopen(tmp, "w");
    if (!f) {
        fprintf(stderr, "robot-profile: cannot write %s\n", tmp);
        return 2;
    }
    fconst(v[0], sizeof v[0], m.wheel_radius_mm);
    fconst(v[1], sizeof v[1], m.wheel_base_mm);
    fconst(v[2], sizeof v[2], odom_base);
    fconst(v[3], sizeof v[3], ratio);
    fconst(v[4], sizeof v[4], m.no_load_speed_mm_s);
    fconst(v[5], sizeof v[5], m.cruise_speed_mm_s);
    fprintf(f, "/* generated by robot-profile from %s: the robot it describes (its\n"
               " * robot_model and calibration), for firmware/core/robot_profile.h. Do not edit. */\n"
               "#define ROBOT_P_WHEEL_RADIUS_MM %s\n#define ROBOT_P_WHEEL_BASE_MM %s\n"
               "#define ROBOT_P_ODOM_WHEEL_BASE_MM %s\n#define ROBOT_P_DIAMETER_RATIO %s\n"
               "#define ROBOT_P_TICKS_PER_REV %d\n#define ROBOT_P_NO_LOAD_SPEED_MM_S %s\n"
               "#define ROBOT_P_CRUISE_MM_S %s\n",
            path, v[0], v[1], v[2], v[3], m.ticks_per_rev, v[4], v[5]);
    if (id && is_scenario(path) && (write_modes(f, &s, id) || write_lf(f, &s, id))) {
        fclose(f);
        remove(tmp);
        return 2;
    }
    if (fclose(f) || rename(tmp, header)) {
        fprintf(stderr, "robot-profile: cannot write %s\n", header);
        return 2;
    }
    return 0;
}
