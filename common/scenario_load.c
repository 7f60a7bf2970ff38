/* scenario_load: the strict YAML scenario loader (scenario_load() in
 * scenario.h), on yamlcheck.h; the sections' loaders are scenario_load_*.c
 * (scenario_sections.h). */
#include "scenario.h"
#include "scenario_sections.h"

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <yaml.h>

#include "board.h"
#include "grid.h"
#include "robot.h"   /* ROBOT_MAX_RANGES, then modes/mode_table.h: the modes' names and ids */
#include "robot_profile.h"
#include "yamlcheck.h"

static int load_model_map(yc_t *L, const yaml_node_t *root, int named, scn_robot_model_t *m);

/* A model file (one mapping of robot_model fields) over m; its errors name
 * that file. f is open, and closed here. */
static int load_model_file(FILE *f, const char *path, char *err, int err_len, scn_robot_model_t *m)
{
    yaml_parser_t parser;
    yaml_document_t doc;
    yc_t M = { path, &doc, err, err_len, NULL, NULL };   /* its keys are robot_model's, noted there */
    int rc = -1;
    yaml_parser_initialize(&parser);
    yaml_parser_set_input_file(&parser, f);
    if (!yaml_parser_load(&parser, &doc)) {
        snprintf(err, (size_t)err_len, "%s:%lu: (yaml): %s", path, (unsigned long)parser.problem_mark.line + 1,
                 parser.problem ? parser.problem : "syntax error");
    } else {
        yaml_node_t *root = yaml_document_get_root_node(&doc);
        if (!root || root->type != YAML_MAPPING_NODE)
            rc = yc_fail(&M, root, "robot_model", "a model file is one mapping of robot_model fields");
        else
            rc = load_model_map(&M, root, 1, m);
        yaml_document_delete(&doc);
    }
    yaml_parser_delete(&parser);
    fclose(f);
    return rc;
}

/* robot_model: NAME -> the mapping of models/NAME.yaml next to the scenario
 * file (e.g. scenarios/models/p3dx.yaml); its errors name that file. */
static int load_named_model(yc_t *L, const yaml_node_t *name_node, scn_robot_model_t *m)
{
    const char *name = yc_scalar(name_node), *slash = strrchr(L->file, '/');
    char path[512];
    size_t i;
    for (i = 0; name[i]; i++)
        if (!((name[i] >= 'a' && name[i] <= 'z') || (name[i] >= '0' && name[i] <= '9') || name[i] == '_'))
            break;
    if (!name[0] || name[i] || i > 64)
        return yc_fail(L, name_node, "robot_model", "expected a mapping or a model name (a-z, 0-9, _), got '%s'",
                       name);
    snprintf(path, sizeof path, "%.*smodels/%s.yaml", slash ? (int)(slash - L->file + 1) : 0, L->file, name);
    FILE *f = fopen(path, "rb");
    if (!f)
        return yc_fail(L, name_node, "robot_model", "no model '%s' (%s: %s)", name, path, strerror(errno));
    return load_model_file(f, path, L->err, L->err_len, m);
}

/* the default robot (firmware/core/robot_profile.h) and the physics'
 * defaults of the fields the firmware does not know */
static void model_defaults(scn_robot_model_t *m)
{
    *m = (scn_robot_model_t){
        .wheel_radius_mm = ROBOT_P_WHEEL_RADIUS_MM, .wheel_base_mm = ROBOT_P_WHEEL_BASE_MM, .wheel_width_mm = 10,
        .chassis_length_mm = 150, .chassis_width_mm = 100, .chassis_height_mm = 40, .mass_kg = 0.5,
        .no_load_speed_mm_s = ROBOT_P_NO_LOAD_SPEED_MM_S, .stall_torque_mNm = 25, .wheel_mu = 1.0,
        .ticks_per_rev = ROBOT_P_TICKS_PER_REV, .cruise_speed_mm_s = ROBOT_P_CRUISE_MM_S,
    };
}

/* robot_model: absent (the default robot, firmware/core/robot_profile.h),
 * NAME (a profile: models/NAME.yaml next to the scenario), or a mapping of
 * fields, over the default robot or, with profile: NAME, over that
 * profile. */
static int load_model(yc_t *L, const yaml_node_t *root, scn_robot_model_t *m)
{
    yaml_node_t *n = yc_map_get(L, root, "robot_model");
    model_defaults(m);
    if (n && n->type == YAML_SCALAR_NODE)
        return load_named_model(L, n, m);
    yaml_node_t *prof = n && n->type == YAML_MAPPING_NODE ? yc_map_get(L, n, "profile") : NULL;
    if (prof) {
        if (prof->type != YAML_SCALAR_NODE)
            return yc_fail(L, prof, "robot_model.profile", "expected a profile name, got %s", yc_node_kind(prof));
        if (load_named_model(L, prof, m))
            return -1;
    }
    return load_model_map(L, root, 0, m);
}

/* root's robot_model mapping, or (named) root itself as the model's mapping;
 * a field not given keeps its value in m */
static int load_model_map(yc_t *L, const yaml_node_t *root, int named, scn_robot_model_t *m)
{
    static const char *const keys[] = {
        "wheel_radius_mm", "wheel_base_mm", "wheel_width_mm", "chassis_length_mm",
        "chassis_width_mm", "chassis_height_mm", "mass_kg", "no_load_speed_mm_s",
        "stall_torque_mNm", "wheel_mu", "ticks_per_rev", "cruise_speed_mm_s", "range_sensors",
        "profile", NULL };
    yaml_node_t *n = (yaml_node_t *)root;
    const char *p = "robot_model";
    if (!named && yc_get_node(L, root, "", p, 0, YAML_MAPPING_NODE, &n))
        return -1;
    yaml_node_t empty = { .type = YAML_MAPPING_NODE };   /* no pairs: all defaults */
    if (!n)
        n = &empty;
    else if (yc_check_keys(L, n, p, keys))
        return -1;
    if (named && yc_map_get(L, n, "profile"))
        return yc_fail(L, yc_map_get(L, n, "profile"), "robot_model.profile", "a profile cannot name another");
    double tpr;
    if (yc_get_num(L, n, p, "wheel_radius_mm", 0, m->wheel_radius_mm, 5, 500, &m->wheel_radius_mm) ||
        yc_get_num(L, n, p, "wheel_base_mm", 0, m->wheel_base_mm, 20, 2000, &m->wheel_base_mm) ||
        yc_get_num(L, n, p, "wheel_width_mm", 0, m->wheel_width_mm, 1, 200, &m->wheel_width_mm) ||
        yc_get_num(L, n, p, "chassis_length_mm", 0, m->chassis_length_mm, 20, 2000, &m->chassis_length_mm) ||
        yc_get_num(L, n, p, "chassis_width_mm", 0, m->chassis_width_mm, 20, 2000, &m->chassis_width_mm) ||
        yc_get_num(L, n, p, "chassis_height_mm", 0, m->chassis_height_mm, 5, 1000, &m->chassis_height_mm) ||
        yc_get_num(L, n, p, "mass_kg", 0, m->mass_kg, 0.01, 100, &m->mass_kg) ||
        yc_get_num(L, n, p, "no_load_speed_mm_s", 0, m->no_load_speed_mm_s, 10, 5000, &m->no_load_speed_mm_s) ||
        yc_get_num(L, n, p, "stall_torque_mNm", 0, m->stall_torque_mNm, 1, 1e5, &m->stall_torque_mNm) ||
        yc_get_num(L, n, p, "wheel_mu", 0, m->wheel_mu, 0.05, 5, &m->wheel_mu) ||
        yc_get_int(L, n, p, "ticks_per_rev", 0, m->ticks_per_rev, 4, 65535, &tpr) ||
        yc_get_num(L, n, p, "cruise_speed_mm_s", 0, m->cruise_speed_mm_s, 5, 5000, &m->cruise_speed_mm_s))
        return -1;
    m->ticks_per_rev = (int)tpr;
    if (yc_map_get(L, n, "range_sensors") && scenario_load_ranges(L, n, p, m->ranges, &m->n_ranges))
        return -1;
    if (m->cruise_speed_mm_s > m->no_load_speed_mm_s)
        return yc_fail(L, yc_map_get(L, n, "cruise_speed_mm_s"), "robot_model.cruise_speed_mm_s",
                    "%g mm/s exceeds no_load_speed_mm_s %g", m->cruise_speed_mm_s,
                    m->no_load_speed_mm_s);
    if (m->wheel_base_mm <= m->wheel_width_mm)
        return yc_fail(L, n, "robot_model.wheel_base_mm", "must exceed wheel_width_mm");
    return 0;
}

/* One item of a task list into out[]: a primitive ({straight_mm: 1000},
 * {rotate_deg: 90}, {stop_ms: 500}) is one task; {grid: "FFLFR"} is one grid
 * task per letter. *n = tasks written (at most max). */
static int load_task(yc_t *L, const yaml_node_t *t, const char *path, scn_task_t out[], int max, int *n,
                     double no_load_mm_s)
{
    static const char *const keys[] = { "straight_mm", "rotate_deg", "stop_ms", "grid", "speed_mm_s",
                                        NULL };
    if (t->type != YAML_MAPPING_NODE)
        return yc_fail(L, t, path, "expected a mapping such as {straight_mm: 1000}, got %s", yc_node_kind(t));
    if (yc_check_keys(L, t, path, keys))
        return -1;
    int kinds = !!yc_map_get(L, t, "straight_mm") + !!yc_map_get(L, t, "rotate_deg") +
                !!yc_map_get(L, t, "stop_ms") + !!yc_map_get(L, t, "grid");
    if (kinds != 1)
        return yc_fail(L, t, path, "needs exactly one of straight_mm, rotate_deg, stop_ms, grid (got %d)",
                       kinds);
    double v, speed;
    if (yc_get_num(L, t, path, "speed_mm_s", 0, 0, 0, SCN_SPEED_MAX_MM_S, &speed))
        return -1;
    if (speed > no_load_mm_s) {   /* as robot_model.cruise_speed_mm_s: the wheels cannot go faster */
        char f[YC_PATH_LEN];
        yc_join(f, path, "speed_mm_s");
        return yc_fail(L, yc_map_get(L, t, "speed_mm_s"), f, "%g mm/s exceeds robot_model.no_load_speed_mm_s %g",
                       speed, no_load_mm_s);
    }
    *n = 1;
    if (max < 1)
        return yc_fail(L, t, path, "more than %d tasks", SCN_MAX_TASKS);
    out[0] = (scn_task_t){ .speed_mm_s = speed };
    if (yc_map_get(L, t, "grid")) {
        yaml_node_t *g;
        char field[YC_PATH_LEN];
        yc_join(field, path, "grid");
        if (yc_get_node(L, t, path, "grid", 1, YAML_SCALAR_NODE, &g))
            return -1;
        const char *cmds = yc_scalar(g);
        *n = (int)strlen(cmds);
        if (*n == 0 || strspn(cmds, "FLRS") != strlen(cmds))
            return yc_fail(L, g, field, "'%s' must be letters F (forward a cell), L, R (turn 90 deg) or S (stop)",
                           cmds);
        if (*n > max)
            return yc_fail(L, g, field, "more than %d tasks", SCN_MAX_TASKS);
        for (int i = 0; i < *n; i++)
            out[i] = (scn_task_t){ SCN_TASK_GRID, cmds[i], speed };
    } else if (yc_map_get(L, t, "straight_mm")) {
        out->kind = SCN_TASK_STRAIGHT;
        if (yc_get_num(L, t, path, "straight_mm", 1, 0, -SCN_STRAIGHT_MAX_MM, SCN_STRAIGHT_MAX_MM, &v)) return -1;
        out->value = v;
    } else if (yc_map_get(L, t, "rotate_deg")) {
        out->kind = SCN_TASK_ROTATE;
        if (yc_get_num(L, t, path, "rotate_deg", 1, 0, -SCN_ROTATE_MAX_DEG, SCN_ROTATE_MAX_DEG, &v)) return -1;
        out->value = v * M_PI / 180.0;
    } else {
        out->kind = SCN_TASK_STOP;
        if (yc_get_int(L, t, path, "stop_ms", 1, 0, 0, SCN_STOP_MAX_MS, &v)) return -1;
        out->value = v;
    }
    return 0;
}

/* A robot with grid tasks must start on a cell centre facing a grid
 * direction, and no F may leave the grid: walk the list now, so a bad
 * command is caught when the scenario loads (the robot refuses one that
 * arrives anyway). item_node[k] is the YAML item task k came from. */
static int check_grid_tasks(yc_t *L, const scenario_t *s, const scn_robot_t *r, const char *path,
                            const yaml_node_t *start, yaml_node_t *const item_node[], const int item_of[])
{
    grid_cfg_t g;
    grid_pose_t pose;
    float cx, cy;
    if (!scenario_grid_cfg(s, &g))
        return yc_fail(L, item_node[item_of[0]], path, "grid tasks need a grid section");
    char sp[YC_PATH_LEN];
    yc_join(sp, path, "start");
    if (grid_pose_from_world(&g, (float)r->x_mm, (float)r->y_mm, (float)r->theta_rad, &pose) != 0)
        return yc_fail(L, start, sp, "(%g, %g) mm is outside the grid", r->x_mm, r->y_mm);
    grid_cell_centre(&g, pose.col, pose.row, &cx, &cy);
    double herr = fabs(grid_heading_error_rad(pose.heading, (float)r->theta_rad)) * 180 / M_PI;
    if (hypot(cx - r->x_mm, cy - r->y_mm) > 10 || herr > 5)
        return yc_fail(L, start, sp, "a robot with grid tasks must start within 10 mm of a cell centre "
                       "and 5 deg of a grid direction: nearest is cell (%d, %d) at (%.0f, %.0f) mm",
                       pose.col, pose.row, cx, cy);
    for (int k = 0; k < r->n_tasks; k++) {
        if (r->tasks[k].kind != SCN_TASK_GRID)
            return yc_fail(L, item_node[item_of[k]], path, "grid tasks cannot be mixed with other tasks");
        grid_pose_t before = pose;
        if (grid_apply(&g, &pose, (uint8_t)r->tasks[k].value) != 0) {
            static const char heading[] = "NESW";
            char ip[YC_PATH_LEN];
            snprintf(ip, sizeof ip, "%s.tasks", path);
            return yc_fail(L, item_node[item_of[k]], ip, "grid command %d (%c) at cell (%d, %d) facing %c "
                           "leaves the %d x %d grid", k, (char)r->tasks[k].value, before.col, before.row,
                           heading[before.heading & 3], g.cols, g.rows);
        }
    }
    return 0;
}

/* Every controller mode of firmware/core/modes/ (mode_table.h: the host
 * build holds them all), by name and MODE_ID_* */
static const struct { const char *name; unsigned id; } scn_modes[] = {
#define SCN_X_MODE(name, id) { #name, id },
    MODE_TABLE(SCN_X_MODE)
#undef SCN_X_MODE
};
#define SCN_N_MODES ((int)(sizeof scn_modes / sizeof scn_modes[0]))

void scenario_mode_names(unsigned modes, char *out, size_t len)
{
    size_t at = 0;
    out[0] = 0;
    for (int k = 0; k < SCN_N_MODES; k++)
        if (modes & (1u << scn_modes[k].id))
            at += (size_t)snprintf(out + at, at < len ? len - at : 0, "%s%s", at ? "," : "", scn_modes[k].name);
}

/* modes: [formation, lf] of an AVR robot: the modes its image is built
 * with (ROBOT_MODES=); absent, the chip's default list of mk/avr.mk
 * (AVR_DEFAULT_MODES_*: formation on a chip beyond 16 KB, none on one of
 * 16 KB). A host robot holds every mode. */
static int load_robot_modes(yc_t *L, const yaml_node_t *rn, const char *path, scn_robot_t *r)
{
    yaml_node_t *n;
    char fp[YC_PATH_LEN], names[128];
    yc_join(fp, path, "modes");
    if (yc_get_node(L, rn, path, "modes", 0, YAML_SEQUENCE_NODE, &n))
        return -1;
    if (!r->firmware[0]) {
        r->modes = 0;
        for (int k = 0; k < SCN_N_MODES; k++)
            r->modes |= 1u << scn_modes[k].id;
        return n ? yc_fail(L, n, fp, "modes without firmware or board: a host robot holds every mode") : 0;
    }
    if (!n) {
        const avr_chip_t *c = avr_chip_find(r->firmware);
        r->modes = c && c->flash_b > 16384 ? 1u << MODE_ID_FORMATION : 0u;
        return 0;
    }
    r->modes = 0;
    scenario_mode_names(~0u, names, sizeof names);
    for (yaml_node_item_t *it = n->data.sequence.items.start; it < n->data.sequence.items.top; it++) {
        yaml_node_t *m = yaml_document_get_node(L->doc, *it);
        const char *v = yc_scalar(m);
        int k = 0;
        while (v && k < SCN_N_MODES && strcmp(v, scn_modes[k].name) != 0)
            k++;
        if (!v || k == SCN_N_MODES)
            return yc_fail(L, m, fp, "'%s' is not a controller mode (firmware/core/modes/mode_<name>.c: %s)",
                           v ? v : yc_node_kind(m), names);
        r->modes |= 1u << scn_modes[k].id;
    }
    return 0;
}

/* firmware: a chip of boards/chips.h, board: a board of boards/ (the
 * registry, common/board.h); either names the other: a board alone runs on
 * its chip, a chip alone on its row's default board. link: direct | mqtt
 * (the AVR's UART behind an ESP8266 relay and a broker) */
static int load_robot_firmware(yc_t *L, const yaml_node_t *rn, const char *path, scn_robot_t *r)
{
    static const char *const keys[] = { "firmware", "board", "link" };
    char link[SCN_FIRMWARE_LEN];
    char *out[] = { r->firmware, r->board, link };
    yaml_node_t *node[3];
    char fp[3][YC_PATH_LEN], names[1024];
    for (int k = 0; k < 3; k++) {
        yaml_node_t *n = node[k] = yc_map_get(L, rn, keys[k]);
        out[k][0] = 0;
        yc_join(fp[k], path, keys[k]);
        if (!n)
            continue;
        const char *v = yc_scalar(n);
        size_t len = v ? strlen(v) : 0;
        if (!v || len == 0 || len >= SCN_FIRMWARE_LEN || strspn(v, "abcdefghijklmnopqrstuvwxyz0123456789_") != len)
            return yc_fail(L, n, fp[k], "expected a name (a-z, 0-9, _; at most %d characters)", SCN_FIRMWARE_LEN - 1);
        if (k == 0 && !avr_chip_find(v)) {
            avr_chip_names(names, sizeof names);
            return yc_fail(L, n, fp[k], "'%s' is not a firmware target (a chip of boards/chips.h: %s)", v, names);
        }
        if (k == 1 && avr_board_find(v) < 0) {
            avr_board_names(names, sizeof names);
            return yc_fail(L, n, fp[k], "'%s' is not a board (boards/%s.h does not exist; boards: %s)", v, v, names);
        }
        if (k == 2 && strcmp(v, "direct") != 0 && strcmp(v, "mqtt") != 0)
            return yc_fail(L, n, fp[k], "'%s' is not a link (direct, mqtt)", v);
        memcpy(out[k], v, len + 1);
    }
    if (r->board[0]) {
        const char *mcu = avr_board_mcu(avr_board_find(r->board));
        if (r->firmware[0] && strcmp(mcu, r->firmware) != 0)
            return yc_fail(L, node[1], fp[1], "board %s is an %s (boards/%s.h: BOARD_MCU), not %s (firmware)",
                           r->board, mcu, r->board, r->firmware);
        snprintf(r->firmware, SCN_FIRMWARE_LEN, "%s", mcu);
    } else if (r->firmware[0]) {
        const avr_chip_t *c = avr_chip_find(r->firmware);
        if (!c->board[0])
            return yc_fail(L, node[0], fp[0], "%s has no default board (boards/chips.h): name one with board:",
                           r->firmware);
        snprintf(r->board, SCN_FIRMWARE_LEN, "%s", c->board);
    }
    r->link = strcmp(link, "mqtt") == 0 ? SCN_LINK_MQTT : SCN_LINK_DIRECT;
    if (r->link == SCN_LINK_MQTT && !r->firmware[0])
        return yc_fail(L, node[2], path, "link: mqtt without firmware or board: the relay carries an AVR's UART");
    return load_robot_modes(L, rn, path, r);
}

static int load_robot(yc_t *L, const yaml_node_t *rn, const char *path, scenario_t *s, scn_robot_t *r)
{
    static const char *const keys[] = { "id", "start", "tasks", "tasks_repeat", "firmware", "board", "link", "modes",
                                        NULL };
    static const char *const start_keys[] = { "x_mm", "y_mm", "theta_deg", NULL };
    if (rn->type != YAML_MAPPING_NODE)
        return yc_fail(L, rn, path, "expected a mapping, got %s", yc_node_kind(rn));
    if (yc_check_keys(L, rn, path, keys))
        return -1;
    double id, x, y, th, rep;
    yaml_node_t *st, *tasks;
    char sp[YC_PATH_LEN], tp[YC_PATH_LEN];
    yc_join(sp, path, "start");
    yc_join(tp, path, "tasks");
    if (yc_get_int(L, rn, path, "id", 1, 0, 1, SCN_MAX_ROBOT_ID, &id) ||
        yc_get_node(L, rn, path, "start", 1, YAML_MAPPING_NODE, &st) ||
        yc_check_keys(L, st, sp, start_keys) ||
        yc_get_num(L, st, sp, "x_mm", 1, 0, -1e6, 1e6, &x) ||
        yc_get_num(L, st, sp, "y_mm", 1, 0, -1e6, 1e6, &y) ||
        yc_get_num(L, st, sp, "theta_deg", 0, 0, -360, 360, &th) ||
        yc_get_node(L, rn, path, "tasks", 0, YAML_SEQUENCE_NODE, &tasks) ||
        yc_get_int(L, rn, path, "tasks_repeat", 0, 1, 1, 1000, &rep))
        return -1;
    if (load_robot_firmware(L, rn, path, r))
        return -1;
    r->id = (int)id;
    r->x_mm = x;
    r->y_mm = y;
    r->theta_rad = scenario_wrap_rad(th * M_PI / 180.0);
    double margin = 0.5 * hypot(s->model.chassis_length_mm, s->model.chassis_width_mm);
    if (x - margin < s->x_min_mm || x + margin > s->x_max_mm ||
        y - margin < s->y_min_mm || y + margin > s->y_max_mm)
        return yc_fail(L, st, sp, "robot at (%g, %g) mm does not fit inside the arena "
                    "x [%g, %g], y [%g, %g] (needs %.0f mm clearance)", x, y,
                    s->x_min_mm, s->x_max_mm, s->y_min_mm, s->y_max_mm, margin);
    for (int i = 0; i < s->n_robots; i++) {
        const scn_robot_t *o = &s->robots[i];
        if (o->id == r->id)
            return yc_fail(L, yc_map_get(L, rn, "id"), path, "id %d is used twice", r->id);
        double d = hypot(o->x_mm - x, o->y_mm - y);
        if (d < 2 * margin)
            return yc_fail(L, st, sp, "overlaps robot %d: centres %.0f mm apart, need %.0f",
                        o->id, d, 2 * margin);
    }
    if (scenario_check_start(L, s, x, y, r->theta_rad, st, sp))
        return -1;
    r->n_tasks = 0;
    if (!tasks)
        return 0;
    int n = (int)(tasks->data.sequence.items.top - tasks->data.sequence.items.start);
    if (n > SCN_MAX_TASKS)
        return yc_fail(L, tasks, tp, "%d tasks exceed the limit of %d", n, SCN_MAX_TASKS);
    static yaml_node_t *item_node[SCN_MAX_TASKS];   /* loader scratch: the item of each task */
    static int item_of[SCN_MAX_TASKS];
    int count = 0, grid = 0;
    for (int i = 0; i < n; i++) {
        char ip[YC_PATH_LEN];
        int got = 0;
        snprintf(ip, sizeof ip, "%s[%d]", tp, i);
        item_node[i] = yaml_document_get_node(L->doc, tasks->data.sequence.items.start[i]);
        if (load_task(L, item_node[i], ip, &r->tasks[count], SCN_MAX_TASKS - count, &got,
                      s->model.no_load_speed_mm_s))
            return -1;
        for (int k = 0; k < got; k++)
            item_of[count + k] = i;
        grid |= r->tasks[count].kind == SCN_TASK_GRID;
        count += got;
    }
    if (count * (int)rep > SCN_MAX_TASKS)
        return yc_fail(L, tasks, tp, "%d tasks x %d repeats exceeds the limit of %d",
                    count, (int)rep, SCN_MAX_TASKS);
    for (int k = 1; k < (int)rep; k++) {
        memcpy(&r->tasks[k * count], &r->tasks[0], (size_t)count * sizeof r->tasks[0]);
        memcpy(&item_of[k * count], &item_of[0], (size_t)count * sizeof item_of[0]);
    }
    r->n_tasks = count * (int)rep;
    return grid ? check_grid_tasks(L, s, r, path, st, item_node, item_of) : 0;
}

/* physics: {engine: ode | kinematic, step_ms: N} (optional; default ode).
 * step_ms is the kinematic engine's step (default 1 ms); ODE keeps
 * arena.substep_ms. */
static int load_physics(yc_t *L, const yaml_node_t *root, scenario_t *s)
{
    static const char *const keys[] = { "engine", "step_ms", NULL };
    yaml_node_t *n, *engine;
    s->physics_kinematic = 0;
    s->physics_step_ms = 1.0;
    if (yc_get_node(L, root, "", "physics", 0, YAML_MAPPING_NODE, &n))
        return -1;
    if (!n)
        return 0;
    if (yc_check_keys(L, n, "physics", keys) ||
        yc_get_node(L, n, "physics", "engine", 1, YAML_SCALAR_NODE, &engine))
        return -1;
    if (strcmp(yc_scalar(engine), "kinematic") == 0)
        s->physics_kinematic = 1;
    else if (strcmp(yc_scalar(engine), "ode") != 0)
        return yc_fail(L, engine, "physics.engine", "'%s' must be ode or kinematic", yc_scalar(engine));
    if (!s->physics_kinematic && yc_map_get(L, n, "step_ms"))
        return yc_fail(L, yc_map_get(L, n, "step_ms"), "physics.step_ms",
                       "only for engine kinematic (ODE uses arena.substep_ms)");
    if (yc_get_num(L, n, "physics", "step_ms", 0, 1.0, 0.01, 10, &s->physics_step_ms))
        return -1;
    double steps = s->tick_ms / s->physics_step_ms;
    if (fabs(steps - floor(steps + 0.5)) > 1e-9)
        return yc_fail(L, yc_map_get(L, n, "step_ms"), "physics.step_ms", "%g ms does not divide tick_ms %d",
                       s->physics_step_ms, s->tick_ms);
    return 0;
}

/* A robot on a real image (firmware:) is built from this scenario's
 * robot_model and calibration (tools/launch/run.py: make firmware PROFILE=, the
 * header robot-profile writes, firmware/core/robot_profile.h) and with its
 * robots[i].modes (ROBOT_MODES=), so its geometry, encoders and motor are
 * the scenario's. A section that asks the robot for a controller mode its
 * image is not built with (formation: its target and followers,
 * leader_follower: its leader and followers, init002: every robot) is
 * refused naming the robot and the mode. What an AVR image cannot carry
 * is refused too, naming the field, rather than run as a robot other than
 * the scenario says: the AVR HAL reads no RFID tag and no range sensor
 * (firmware/port/avr/hal_avr.c), its leader-follower tables hold 4
 * followers and 4 waypoints (its configuration is built in from the
 * scenario: robot-profile --id, ROBOT_P_LF_CFG), its image takes no
 * paper 002 configuration from the scenario (firmware/port/avr/main_avr.c),
 * and a 16 KB chip's image cannot hold paper 000's formation mode. */
/* the AVR image's leader-follower tables (mk/avr.mk AVR_MODE_D_lf:
 * ROBOT_LF_CENTRAL_MAX, ROBOT_LF_PATH_MAX) */
#define SCN_AVR_LF_MAX 4
#define SCN_STR_(x) #x
#define SCN_STR(x) SCN_STR_(x)

static int check_avr_robots(yc_t *L, const yaml_node_t *root, const scenario_t *s)
{
    yaml_node_t *robots = yc_map_get(L, root, "robots");
    for (int i = 0; i < s->n_robots; i++) {
        const scn_robot_t *r = &s->robots[i];
        if (!r->firmware[0])
            continue;
        const avr_chip_t *c = avr_chip_find(r->firmware);
        yaml_node_t *m = yc_map_get(L, root, "robot_model");
        yaml_node_t *rn = yaml_document_get_node(L->doc, robots->data.sequence.items.start[i]);
        int in_lf = s->lf.enabled && r->id == s->lf.leader_id;
        for (int k = 0; s->lf.enabled && k < s->lf.n_followers; k++)
            in_lf |= s->lf.followers[k].id == r->id;
        int in_formation = s->formation.enabled && (r->id == s->formation.target_id ||
                                                    scenario_formation_slot(&s->formation, r->id) >= 0);
        /* the modes the scenario's sections ask of this robot */
        const struct { int asks; unsigned id; const char *section, *mode; } ask[] = {
            { in_formation, MODE_ID_FORMATION, "formation", "formation" },
            { in_lf, MODE_ID_LF, "leader_follower", "lf" },
            { s->init002.enabled, MODE_ID_INIT002, "init002", "init002" },
        };
        char fp[YC_PATH_LEN], names[128];
        snprintf(fp, sizeof fp, "robots[%d].modes", i);
        scenario_mode_names(r->modes, names, sizeof names);
        for (int k = 0; k < (int)(sizeof ask / sizeof ask[0]); k++)
            if (ask[k].asks && !(r->modes & (1u << ask[k].id))) {
                yaml_node_t *at = yc_map_get(L, rn, "modes");
                char hint[96];
                if (ask[k].id == MODE_ID_FORMATION && c && c->flash_b <= 16384)
                    snprintf(hint, sizeof hint, "a 16 KB chip's image cannot hold it: run robot %d on a larger chip",
                             r->id);
                else
                    snprintf(hint, sizeof hint, "add %s to robots[%d].modes", ask[k].mode, i);
                return yc_fail(L, at ? at : rn, fp, "robot %d: its %s image is not built with mode %s, which %s "
                               "asks of it (its modes: %s%s); %s", r->id, r->firmware, ask[k].mode, ask[k].section,
                               names[0] ? names : "none", at ? "" : ", the chip's default", hint);
            }
        const char *field = NULL, *why = NULL;
        const yaml_node_t *at = NULL;
        if (s->rfid.enabled) {
            field = "rfid", at = yc_map_get(L, root, "rfid");
            why = "the AVR HAL reads no RFID tag (firmware/port/avr/hal_avr.c)";
        } else if (s->model.n_ranges > 0) {
            field = "robot_model.range_sensors", at = m && m->type == YAML_MAPPING_NODE ? yc_map_get(L, m, "range_sensors") : m;
            why = "the AVR HAL reads no range sensor (firmware/port/avr/hal_avr.c)";
        } else if (in_lf && (s->lf.n_followers > SCN_AVR_LF_MAX || s->lf.n_path > SCN_AVR_LF_MAX)) {
            field = "leader_follower", at = yc_map_get(L, root, "leader_follower");
            why = "its image's leader-follower tables hold " SCN_STR(SCN_AVR_LF_MAX) " followers and "
                  SCN_STR(SCN_AVR_LF_MAX) " waypoints (mk/avr.mk, AVR_MODE_D_lf)";
        } else if (s->init002.enabled) {
            field = "init002", at = yc_map_get(L, root, "init002");
            why = "its image takes no paper 002 configuration from the scenario (firmware/port/avr/main_avr.c)";
        } else if ((r->modes & (1u << MODE_ID_FORMATION)) && c && c->flash_b <= 16384) {
            field = fp, at = yc_map_get(L, rn, "modes");
            why = "a 16 KB chip's image cannot hold paper 000's formation mode (docs/paper000.md, \"Memory\")";
        }
        if (field)
            return yc_fail(L, at ? at : root, field, "robot %d runs its %s image (robots[%d].firmware), but %s: "
                           "it would not be the robot this scenario describes", r->id, r->firmware, i, why);
    }
    return 0;
}

static int load_root(yc_t *L, yaml_node_t *root, scenario_t *s)
{
    static const char *const keys[] = { "name", "seed", "duration_s", "tick_ms", "status_period_ms",
                                        "ack_timeout_s", "pause_max_s", "arena", "robot_model", "robots", "grid", "rfid",
                                        "faults", "calibration", "camera", "radio", "physics", "formation",
                                        "leader_follower", "obstacles", "objects", "goal", "limits", "init002", "drill",
                                        NULL };
    static const char *const arena_keys[] = { "x_mm", "y_mm", "walls", "substep_ms", NULL };
    if (!root || root->type != YAML_MAPPING_NODE)
        return yc_fail(L, root, "(top)", "expected a mapping of scenario fields, got %s",
                    root ? yc_node_kind(root) : "an empty file");
    if (yc_check_keys(L, root, "", keys))
        return -1;
    yaml_node_t *name, *arena, *robots;
    double seed, tick, status, substep;
    if (yc_get_node(L, root, "", "name", 1, YAML_SCALAR_NODE, &name))
        return -1;
    if (strlen(yc_scalar(name)) == 0 || strlen(yc_scalar(name)) >= SCN_NAME_LEN ||
        strspn(yc_scalar(name), "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-") !=
            strlen(yc_scalar(name)))
        return yc_fail(L, name, "name", "'%s' must be 1-%d letters, digits, '_' or '-'",
                    yc_scalar(name), SCN_NAME_LEN - 1);
    snprintf(s->name, sizeof s->name, "%s", yc_scalar(name));
    if (yc_get_int(L, root, "", "seed", 1, 0, 0, 4294967295.0, &seed) ||
        yc_get_num(L, root, "", "duration_s", 1, 0, 0.01, 86400, &s->duration_s) ||
        yc_get_int(L, root, "", "tick_ms", 0, 10, 1, 100, &tick) ||
        yc_get_int(L, root, "", "status_period_ms", 0, 100, 1, 10000, &status) ||
        yc_get_num(L, root, "", "ack_timeout_s", 0, 2.0, 0.05, 600, &s->ack_timeout_s) ||
        yc_get_num(L, root, "", "pause_max_s", 0, 600, 1, 86400, &s->pause_max_s) ||
        yc_get_node(L, root, "", "arena", 1, YAML_MAPPING_NODE, &arena) ||
        yc_check_keys(L, arena, "arena", arena_keys) ||
        yc_get_range(L, arena, "arena", "x_mm", 100, &s->x_min_mm, &s->x_max_mm) ||
        yc_get_range(L, arena, "arena", "y_mm", 100, &s->y_min_mm, &s->y_max_mm) ||
        yc_get_bool(L, arena, "arena", "walls", 1, &s->walls) ||
        yc_get_num(L, arena, "arena", "substep_ms", 0, 1, 0.1, 10, &substep))
        return -1;
    s->seed = (uint64_t)seed;
    s->tick_ms = (int)tick;
    s->status_period_ms = (int)status;
    s->substep_ms = substep;
    double steps = s->tick_ms / s->substep_ms;
    if (fabs(steps - floor(steps + 0.5)) > 1e-9)
        return yc_fail(L, yc_map_get(L, arena, "substep_ms"), "arena.substep_ms",
                    "%g ms does not divide tick_ms %d", substep, s->tick_ms);
    if (load_physics(L, root, s))
        return -1;
    if (s->status_period_ms % s->tick_ms)
        return yc_fail(L, yc_map_get(L, root, "status_period_ms"), "status_period_ms",
                    "%d ms is not a multiple of tick_ms %d", s->status_period_ms, s->tick_ms);
    if (s->status_period_ms > SCN_STATUS_PERIOD_MAX_MS)
        return yc_fail(L, yc_map_get(L, root, "status_period_ms"), "status_period_ms",
                       "%d ms is too slow: the command center calls a robot silent after %d ms without a "
                       "status, so at most %d ms (%d statuses in that time)", s->status_period_ms,
                       SCN_SILENCE_LIMIT_MS, SCN_STATUS_PERIOD_MAX_MS, SCN_SILENCE_LIMIT_MS / SCN_STATUS_PERIOD_MAX_MS);
    if (s->tick_ms > SCN_TICK_MS_STABLE_MAX)
        return yc_fail(L, yc_map_get(L, root, "tick_ms"), "tick_ms",
                       "%d ms is beyond the controller's stable range: above %d ms the wheel speed control "
                       "limit-cycles at the end of a straight", s->tick_ms, SCN_TICK_MS_STABLE_MAX);
    if (load_model(L, root, &s->model))
        return -1;
    /* The firmware takes the change of a 16-bit encoder counter per tick as
     * an int16: at full speed it must stay below 2^15 counts. */
    double counts = s->model.no_load_speed_mm_s * s->tick_ms * 1e-3 /
                    (2 * M_PI * s->model.wheel_radius_mm) * s->model.ticks_per_rev;
    if (counts >= 32768) {
        yaml_node_t *m = yc_map_get(L, root, "robot_model");
        return yc_fail(L, m ? yc_map_get(L, m, "ticks_per_rev") : root, "robot_model.ticks_per_rev",
                       "%d ticks per revolution at %g mm/s (no_load_speed_mm_s) and %d ms ticks make %.0f encoder "
                       "counts per tick, which wraps the 16-bit counter (at most 32767)", s->model.ticks_per_rev,
                       s->model.no_load_speed_mm_s, s->tick_ms, counts);
    }
    if (scenario_load_sensors(L, root, s) || scenario_load_world(L, root, s) ||
        yc_get_node(L, root, "", "robots", 1, YAML_SEQUENCE_NODE, &robots))
        return -1;
    int n = (int)(robots->data.sequence.items.top - robots->data.sequence.items.start);
    if (n < 1 || n > SCN_MAX_ROBOTS)
        return yc_fail(L, robots, "robots", "%d robots given, need 1 to %d", n, SCN_MAX_ROBOTS);
    s->n_robots = 0;
    for (int i = 0; i < n; i++) {
        char path[YC_PATH_LEN];
        snprintf(path, sizeof path, "robots[%d]", i);
        if (load_robot(L, yaml_document_get_node(L->doc, robots->data.sequence.items.start[i]),
                       path, s, &s->robots[i]))
            return -1;
        s->n_robots++;
    }
    if (scenario_load_formation(L, root, s) || scenario_load_init002(L, root, s) || scenario_load_lf(L, root, s))
        return -1;
    if (scenario_load_camera(L, root, s) || scenario_load_drill(L, root, s))
        return -1;
    return check_avr_robots(L, root, s);
}

/* Bounds on what the loader reads: a scenario is a small hand-written file. */
#define MAX_FILE_BYTES (4L << 20)
#define MAX_DEPTH      32     /* nested lists and mappings */

/* Read the whole file at path into a buffer of ours; refuse what is not a
 * regular file before opening it (a FIFO would block in open()). */
static char *read_file(const char *path, long *len, char *err, int err_len)
{
    struct stat st;
    if (stat(path, &st) != 0) {
        snprintf(err, (size_t)err_len, "%s: cannot open: %s", path, strerror(errno));
        return NULL;
    }
    if (S_ISDIR(st.st_mode) || !S_ISREG(st.st_mode)) {
        snprintf(err, (size_t)err_len, "%s: cannot open: %s", path,
                 S_ISDIR(st.st_mode) ? "is a directory" : "not a regular file (a FIFO, device or socket)");
        return NULL;
    }
    if (st.st_size > MAX_FILE_BYTES) {
        snprintf(err, (size_t)err_len, "%s: cannot open: %ld bytes, a scenario is at most %ld", path,
                 (long)st.st_size, MAX_FILE_BYTES);
        return NULL;
    }
    FILE *f = fopen(path, "rb");
    if (!f) {
        snprintf(err, (size_t)err_len, "%s: cannot open: %s", path, strerror(errno));
        return NULL;
    }
    char *buf = malloc((size_t)st.st_size + 1);
    *len = buf ? (long)fread(buf, 1, (size_t)st.st_size, f) : 0;
    fclose(f);
    if (!buf) {
        snprintf(err, (size_t)err_len, "%s: cannot open: out of memory", path);
        return NULL;
    }
    buf[*len] = '\0';
    return buf;
}

static void yaml_error(const yaml_parser_t *p, const char *path, char *err, int err_len)
{
    snprintf(err, (size_t)err_len, "%s:%lu: (yaml): %s%s%s", path, (unsigned long)p->problem_mark.line + 1,
             p->problem ? p->problem : "syntax error", p->context ? " " : "", p->context ? p->context : "");
}

/* A first pass over the events: one document, nested at most MAX_DEPTH
 * deep. It stops at the first excess, so 100k '[' cost microseconds, not
 * the parser's quadratic time. */
static int check_structure(const char *text, long len, const char *path, char *err, int err_len)
{
    yaml_parser_t p;
    yaml_event_t ev;
    int depth = 0, docs = 0, rc = 0, done = 0;
    yaml_parser_initialize(&p);
    yaml_parser_set_input_string(&p, (const unsigned char *)text, (size_t)len);
    while (!done && rc == 0) {
        if (!yaml_parser_parse(&p, &ev)) {
            yaml_error(&p, path, err, err_len);
            rc = -1;
            break;
        }
        unsigned long line = (unsigned long)ev.start_mark.line + 1;
        switch (ev.type) {
        case YAML_DOCUMENT_START_EVENT:
            if (++docs > 1) {
                snprintf(err, (size_t)err_len, "%s:%lu: (yaml): a second document: a scenario file holds "
                         "exactly one", path, line);
                rc = -1;
            }
            break;
        case YAML_SEQUENCE_START_EVENT:
        case YAML_MAPPING_START_EVENT:
            if (++depth > MAX_DEPTH) {
                snprintf(err, (size_t)err_len, "%s:%lu: (yaml): nested deeper than %d levels", path, line,
                         MAX_DEPTH);
                rc = -1;
            }
            break;
        case YAML_SEQUENCE_END_EVENT:
        case YAML_MAPPING_END_EVENT:
            depth--;
            break;
        case YAML_STREAM_END_EVENT:
            done = 1;
            break;
        default:
            break;
        }
        yaml_event_delete(&ev);
    }
    yaml_parser_delete(&p);
    return rc;
}

int scenario_load(scenario_t *s, const char *path, char *err, int err_len)
{
    return scenario_load_noting(s, path, err, err_len, NULL, NULL);
}

int scenario_load_noting(scenario_t *s, const char *path, char *err, int err_len,
                         void (*note)(void *ctx, const yc_note_t *n), void *note_ctx)
{
    memset(s, 0, sizeof *s);
    snprintf(s->file, sizeof s->file, "%s", path);
    long len = 0;
    char *text = read_file(path, &len, err, err_len);
    if (!text)
        return -1;
    if (check_structure(text, len, path, err, err_len)) {
        free(text);
        return -1;
    }
    yaml_parser_t parser;
    yaml_document_t doc;
    yc_t L = { path, &doc, err, err_len, note, note_ctx };
    int rc = -1;
    yaml_parser_initialize(&parser);
    yaml_parser_set_input_string(&parser, (const unsigned char *)text, (size_t)len);
    if (!yaml_parser_load(&parser, &doc)) {
        yaml_error(&parser, path, err, err_len);
        goto out_parser;
    }
    rc = load_root(&L, yaml_document_get_root_node(&doc), s);
    yaml_document_delete(&doc);
out_parser:
    yaml_parser_delete(&parser);
    free(text);
    return rc;
}


int scenario_load_model(scn_robot_model_t *m, const char *path, char *err, int err_len)
{
    FILE *f = fopen(path, "rb");
    if (!f) {
        snprintf(err, (size_t)err_len, "%s: cannot open: %s", path, strerror(errno));
        return -1;
    }
    model_defaults(m);
    return load_model_file(f, path, err, err_len, m);
}
