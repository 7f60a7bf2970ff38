/* scenario: strict YAML scenario loader (see scenario.h).
 *
 * Built on libyaml's document API: every node keeps its start mark, so each
 * error names the line of the offending value (or of the mapping that lacks
 * a field). Each mapping is checked against the list of keys it may hold
 * before any value is read, so a misspelt key is never silently ignored.
 */
#include "scenario.h"

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <yaml.h>

typedef struct {
    const char *file;
    yaml_document_t *doc;
    char *err;
    int err_len;
} ld_t;

#define PATH_LEN 96

static int fail(ld_t *L, const yaml_node_t *n, const char *field, const char *fmt, ...)
{
    char what[200];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(what, sizeof what, fmt, ap);
    va_end(ap);
    snprintf(L->err, (size_t)L->err_len, "%s:%lu: %s: %s", L->file,
             n ? (unsigned long)n->start_mark.line + 1 : 1UL, field, what);
    return -1;
}

static const char *node_kind(const yaml_node_t *n)
{
    switch (n->type) {
    case YAML_SCALAR_NODE: return "a scalar";
    case YAML_SEQUENCE_NODE: return "a list";
    case YAML_MAPPING_NODE: return "a mapping";
    default: return "nothing";
    }
}

static void join(char *out, const char *path, const char *key)
{
    if (path[0])
        snprintf(out, PATH_LEN, "%s.%s", path, key);
    else
        snprintf(out, PATH_LEN, "%s", key);
}

static const char *scalar(const yaml_node_t *n) { return (const char *)n->data.scalar.value; }

static int is_quoted(const yaml_node_t *n)
{
    return n->data.scalar.style == YAML_SINGLE_QUOTED_SCALAR_STYLE ||
           n->data.scalar.style == YAML_DOUBLE_QUOTED_SCALAR_STYLE;
}

/* Reject keys not in allowed[] (NULL-terminated) and repeated keys. */
static int check_keys(ld_t *L, const yaml_node_t *map, const char *path, const char *const allowed[])
{
    for (yaml_node_pair_t *p = map->data.mapping.pairs.start; p < map->data.mapping.pairs.top; p++) {
        yaml_node_t *k = yaml_document_get_node(L->doc, p->key);
        char field[PATH_LEN];
        if (k->type != YAML_SCALAR_NODE)
            return fail(L, k, path[0] ? path : "(top)", "keys must be plain names, got %s", node_kind(k));
        join(field, path, scalar(k));
        int known = 0;
        for (int i = 0; allowed[i]; i++)
            known |= strcmp(allowed[i], scalar(k)) == 0;
        if (!known) {
            char list[300] = "";
            for (int i = 0; allowed[i]; i++) {
                strncat(list, i ? ", " : "", sizeof list - strlen(list) - 1);
                strncat(list, allowed[i], sizeof list - strlen(list) - 1);
            }
            return fail(L, k, field, "unknown key (expected one of: %s)", list);
        }
        for (yaml_node_pair_t *q = map->data.mapping.pairs.start; q < p; q++) {
            yaml_node_t *k2 = yaml_document_get_node(L->doc, q->key);
            if (k2->type == YAML_SCALAR_NODE && strcmp(scalar(k2), scalar(k)) == 0)
                return fail(L, k, field, "given twice (first on line %lu)",
                            (unsigned long)k2->start_mark.line + 1);
        }
    }
    return 0;
}

static yaml_node_t *map_get(ld_t *L, const yaml_node_t *map, const char *key)
{
    for (yaml_node_pair_t *p = map->data.mapping.pairs.start; p < map->data.mapping.pairs.top; p++) {
        yaml_node_t *k = yaml_document_get_node(L->doc, p->key);
        if (k->type == YAML_SCALAR_NODE && strcmp(scalar(k), key) == 0)
            return yaml_document_get_node(L->doc, p->value);
    }
    return NULL;
}

/* Find key; *out = NULL if absent and optional. Checks the node type. */
static int get_node(ld_t *L, const yaml_node_t *map, const char *path, const char *key,
                    int required, yaml_node_type_t type, yaml_node_t **out)
{
    char field[PATH_LEN];
    join(field, path, key);
    *out = map_get(L, map, key);
    if (!*out) {
        if (required)
            return fail(L, map, field, "missing (required)");
        return 0;
    }
    if ((*out)->type != type) {
        const char *want = type == YAML_SCALAR_NODE ? "a scalar"
                         : type == YAML_SEQUENCE_NODE ? "a list" : "a mapping";
        return fail(L, *out, field, "expected %s, got %s", want, node_kind(*out));
    }
    return 0;
}

static int parse_number(ld_t *L, const yaml_node_t *n, const char *field, double lo, double hi, double *out)
{
    if (n->type != YAML_SCALAR_NODE)
        return fail(L, n, field, "expected a number, got %s", node_kind(n));
    const char *s = scalar(n);
    char *end = NULL;
    errno = 0;
    double v = strtod(s, &end);
    if (is_quoted(n) || end == s || *end != '\0')
        return fail(L, n, field, "expected a number, got '%s'", s);
    if (errno == ERANGE || !isfinite(v))
        return fail(L, n, field, "'%s' is not a finite number", s);
    if (v < lo || v > hi)
        return fail(L, n, field, "%g is out of range [%g, %g]", v, lo, hi);
    *out = v;
    return 0;
}

static int get_num(ld_t *L, const yaml_node_t *map, const char *path, const char *key,
                   int required, double def, double lo, double hi, double *out)
{
    yaml_node_t *n;
    char field[PATH_LEN];
    join(field, path, key);
    if (get_node(L, map, path, key, required, YAML_SCALAR_NODE, &n))
        return -1;
    if (!n) {
        *out = def;
        return 0;
    }
    return parse_number(L, n, field, lo, hi, out);
}

static int get_int(ld_t *L, const yaml_node_t *map, const char *path, const char *key,
                   int required, double def, double lo, double hi, double *out)
{
    if (get_num(L, map, path, key, required, def, lo, hi, out))
        return -1;
    if (*out != floor(*out)) {
        char field[PATH_LEN];
        join(field, path, key);
        return fail(L, map_get(L, map, key), field, "expected a whole number, got %g", *out);
    }
    return 0;
}

static int get_bool(ld_t *L, const yaml_node_t *map, const char *path, const char *key,
                    int def, int *out)
{
    yaml_node_t *n;
    char field[PATH_LEN];
    join(field, path, key);
    if (get_node(L, map, path, key, 0, YAML_SCALAR_NODE, &n))
        return -1;
    if (!n) {
        *out = def;
        return 0;
    }
    const char *s = scalar(n);
    if (!is_quoted(n) && (!strcmp(s, "true") || !strcmp(s, "yes"))) *out = 1;
    else if (!is_quoted(n) && (!strcmp(s, "false") || !strcmp(s, "no"))) *out = 0;
    else return fail(L, n, field, "expected true or false, got '%s'", s);
    return 0;
}

/* A [min, max] pair of numbers. */
static int get_range(ld_t *L, const yaml_node_t *map, const char *path, const char *key,
                     double *lo, double *hi)
{
    yaml_node_t *n;
    char field[PATH_LEN];
    join(field, path, key);
    if (get_node(L, map, path, key, 1, YAML_SEQUENCE_NODE, &n))
        return -1;
    int count = (int)(n->data.sequence.items.top - n->data.sequence.items.start);
    if (count != 2)
        return fail(L, n, field, "expected [min, max], got %d values", count);
    yaml_node_t *a = yaml_document_get_node(L->doc, n->data.sequence.items.start[0]);
    yaml_node_t *b = yaml_document_get_node(L->doc, n->data.sequence.items.start[1]);
    if (parse_number(L, a, field, -1e6, 1e6, lo) || parse_number(L, b, field, -1e6, 1e6, hi))
        return -1;
    if (*hi - *lo < 100)
        return fail(L, n, field, "max must exceed min by at least 100 mm");
    return 0;
}

static int load_model(ld_t *L, const yaml_node_t *root, scn_robot_model_t *m)
{
    static const char *const keys[] = {
        "wheel_radius_mm", "wheel_base_mm", "wheel_width_mm", "chassis_length_mm",
        "chassis_width_mm", "chassis_height_mm", "mass_kg", "no_load_speed_mm_s",
        "stall_torque_mNm", "wheel_mu", "ticks_per_rev", "cruise_speed_mm_s", NULL };
    yaml_node_t *n;
    const char *p = "robot_model";
    if (get_node(L, root, "", p, 0, YAML_MAPPING_NODE, &n))
        return -1;
    yaml_node_t empty = { .type = YAML_MAPPING_NODE };   /* no pairs: all defaults */
    if (!n)
        n = &empty;
    else if (check_keys(L, n, p, keys))
        return -1;
    double tpr;
    if (get_num(L, n, p, "wheel_radius_mm", 0, 30, 5, 500, &m->wheel_radius_mm) ||
        get_num(L, n, p, "wheel_base_mm", 0, 120, 20, 2000, &m->wheel_base_mm) ||
        get_num(L, n, p, "wheel_width_mm", 0, 10, 1, 200, &m->wheel_width_mm) ||
        get_num(L, n, p, "chassis_length_mm", 0, 150, 20, 2000, &m->chassis_length_mm) ||
        get_num(L, n, p, "chassis_width_mm", 0, 100, 20, 2000, &m->chassis_width_mm) ||
        get_num(L, n, p, "chassis_height_mm", 0, 40, 5, 1000, &m->chassis_height_mm) ||
        get_num(L, n, p, "mass_kg", 0, 0.5, 0.01, 100, &m->mass_kg) ||
        get_num(L, n, p, "no_load_speed_mm_s", 0, 160, 10, 5000, &m->no_load_speed_mm_s) ||
        get_num(L, n, p, "stall_torque_mNm", 0, 25, 1, 1e5, &m->stall_torque_mNm) ||
        get_num(L, n, p, "wheel_mu", 0, 1.0, 0.05, 5, &m->wheel_mu) ||
        get_int(L, n, p, "ticks_per_rev", 0, 1440, 4, 65535, &tpr) ||
        get_num(L, n, p, "cruise_speed_mm_s", 0, 120, 5, 5000, &m->cruise_speed_mm_s))
        return -1;
    m->ticks_per_rev = (int)tpr;
    if (m->cruise_speed_mm_s > m->no_load_speed_mm_s)
        return fail(L, map_get(L, n, "cruise_speed_mm_s"), "robot_model.cruise_speed_mm_s",
                    "%g mm/s exceeds no_load_speed_mm_s %g", m->cruise_speed_mm_s,
                    m->no_load_speed_mm_s);
    if (m->wheel_base_mm <= m->wheel_width_mm)
        return fail(L, n, "robot_model.wheel_base_mm", "must exceed wheel_width_mm");
    return 0;
}

static int load_task(ld_t *L, const yaml_node_t *t, const char *path, scn_task_t *out)
{
    static const char *const keys[] = { "straight_mm", "rotate_deg", "stop_ms", "speed_mm_s", NULL };
    if (t->type != YAML_MAPPING_NODE)
        return fail(L, t, path, "expected a mapping such as {straight_mm: 1000}, got %s", node_kind(t));
    if (check_keys(L, t, path, keys))
        return -1;
    int kinds = !!map_get(L, t, "straight_mm") + !!map_get(L, t, "rotate_deg") + !!map_get(L, t, "stop_ms");
    if (kinds != 1)
        return fail(L, t, path, "needs exactly one of straight_mm, rotate_deg, stop_ms (got %d)", kinds);
    double v;
    if (map_get(L, t, "straight_mm")) {
        out->kind = SCN_TASK_STRAIGHT;
        if (get_num(L, t, path, "straight_mm", 1, 0, -100000, 100000, &v)) return -1;
        out->value = v;
    } else if (map_get(L, t, "rotate_deg")) {
        out->kind = SCN_TASK_ROTATE;
        if (get_num(L, t, path, "rotate_deg", 1, 0, -3600, 3600, &v)) return -1;
        out->value = v * M_PI / 180.0;
    } else {
        out->kind = SCN_TASK_STOP;
        if (get_int(L, t, path, "stop_ms", 1, 0, 0, 600000, &v)) return -1;
        out->value = v;
    }
    return get_num(L, t, path, "speed_mm_s", 0, 0, 0, 1000, &out->speed_mm_s);
}

static int load_robot(ld_t *L, const yaml_node_t *rn, const char *path, scenario_t *s, scn_robot_t *r)
{
    static const char *const keys[] = { "id", "start", "tasks", "tasks_repeat", NULL };
    static const char *const start_keys[] = { "x_mm", "y_mm", "theta_deg", NULL };
    if (rn->type != YAML_MAPPING_NODE)
        return fail(L, rn, path, "expected a mapping, got %s", node_kind(rn));
    if (check_keys(L, rn, path, keys))
        return -1;
    double id, x, y, th, rep;
    yaml_node_t *st, *tasks;
    char sp[PATH_LEN], tp[PATH_LEN];
    join(sp, path, "start");
    join(tp, path, "tasks");
    if (get_int(L, rn, path, "id", 1, 0, 1, 99, &id) ||
        get_node(L, rn, path, "start", 1, YAML_MAPPING_NODE, &st) ||
        check_keys(L, st, sp, start_keys) ||
        get_num(L, st, sp, "x_mm", 1, 0, -1e6, 1e6, &x) ||
        get_num(L, st, sp, "y_mm", 1, 0, -1e6, 1e6, &y) ||
        get_num(L, st, sp, "theta_deg", 0, 0, -360, 360, &th) ||
        get_node(L, rn, path, "tasks", 0, YAML_SEQUENCE_NODE, &tasks) ||
        get_int(L, rn, path, "tasks_repeat", 0, 1, 1, 1000, &rep))
        return -1;
    r->id = (int)id;
    r->x_mm = x;
    r->y_mm = y;
    r->theta_rad = scenario_wrap_rad(th * M_PI / 180.0);
    double margin = 0.5 * hypot(s->model.chassis_length_mm, s->model.chassis_width_mm);
    if (x - margin < s->x_min_mm || x + margin > s->x_max_mm ||
        y - margin < s->y_min_mm || y + margin > s->y_max_mm)
        return fail(L, st, sp, "robot at (%g, %g) mm does not fit inside the arena "
                    "x [%g, %g], y [%g, %g] (needs %.0f mm clearance)", x, y,
                    s->x_min_mm, s->x_max_mm, s->y_min_mm, s->y_max_mm, margin);
    for (int i = 0; i < s->n_robots; i++) {
        const scn_robot_t *o = &s->robots[i];
        if (o->id == r->id)
            return fail(L, map_get(L, rn, "id"), path, "id %d is used twice", r->id);
        double d = hypot(o->x_mm - x, o->y_mm - y);
        if (d < 2 * margin)
            return fail(L, st, sp, "overlaps robot %d: centres %.0f mm apart, need %.0f",
                        o->id, d, 2 * margin);
    }
    r->n_tasks = 0;
    if (!tasks)
        return 0;
    int n = (int)(tasks->data.sequence.items.top - tasks->data.sequence.items.start);
    if (n * (int)rep > SCN_MAX_TASKS)
        return fail(L, tasks, tp, "%d tasks x %d repeats exceeds the limit of %d",
                    n, (int)rep, SCN_MAX_TASKS);
    for (int i = 0; i < n; i++) {
        char ip[PATH_LEN];
        snprintf(ip, sizeof ip, "%s[%d]", tp, i);
        if (load_task(L, yaml_document_get_node(L->doc, tasks->data.sequence.items.start[i]),
                      ip, &r->tasks[i]))
            return -1;
    }
    for (int k = 1; k < (int)rep; k++)
        memcpy(&r->tasks[k * n], &r->tasks[0], (size_t)n * sizeof r->tasks[0]);
    r->n_tasks = n * (int)rep;
    return 0;
}

static int load_root(ld_t *L, yaml_node_t *root, scenario_t *s)
{
    static const char *const keys[] = { "name", "seed", "duration_s", "tick_ms", "status_period_ms",
                                        "ack_timeout_s", "arena", "robot_model", "robots", NULL };
    static const char *const arena_keys[] = { "x_mm", "y_mm", "walls", "substep_ms", NULL };
    if (!root || root->type != YAML_MAPPING_NODE)
        return fail(L, root, "(top)", "expected a mapping of scenario fields, got %s",
                    root ? node_kind(root) : "an empty file");
    if (check_keys(L, root, "", keys))
        return -1;
    yaml_node_t *name, *arena, *robots;
    double seed, tick, status, substep;
    if (get_node(L, root, "", "name", 1, YAML_SCALAR_NODE, &name))
        return -1;
    if (strlen(scalar(name)) == 0 || strlen(scalar(name)) >= SCN_NAME_LEN ||
        strspn(scalar(name), "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-") !=
            strlen(scalar(name)))
        return fail(L, name, "name", "'%s' must be 1-%d letters, digits, '_' or '-'",
                    scalar(name), SCN_NAME_LEN - 1);
    snprintf(s->name, sizeof s->name, "%s", scalar(name));
    if (get_int(L, root, "", "seed", 1, 0, 0, 4294967295.0, &seed) ||
        get_num(L, root, "", "duration_s", 1, 0, 0.01, 86400, &s->duration_s) ||
        get_int(L, root, "", "tick_ms", 0, 10, 1, 100, &tick) ||
        get_int(L, root, "", "status_period_ms", 0, 100, 1, 10000, &status) ||
        get_num(L, root, "", "ack_timeout_s", 0, 2.0, 0.05, 600, &s->ack_timeout_s) ||
        get_node(L, root, "", "arena", 1, YAML_MAPPING_NODE, &arena) ||
        check_keys(L, arena, "arena", arena_keys) ||
        get_range(L, arena, "arena", "x_mm", &s->x_min_mm, &s->x_max_mm) ||
        get_range(L, arena, "arena", "y_mm", &s->y_min_mm, &s->y_max_mm) ||
        get_bool(L, arena, "arena", "walls", 1, &s->walls) ||
        get_num(L, arena, "arena", "substep_ms", 0, 1, 0.1, 10, &substep))
        return -1;
    s->seed = (uint64_t)seed;
    s->tick_ms = (int)tick;
    s->status_period_ms = (int)status;
    s->substep_ms = substep;
    double steps = s->tick_ms / s->substep_ms;
    if (fabs(steps - floor(steps + 0.5)) > 1e-9)
        return fail(L, map_get(L, arena, "substep_ms"), "arena.substep_ms",
                    "%g ms does not divide tick_ms %d", substep, s->tick_ms);
    if (s->status_period_ms % s->tick_ms)
        return fail(L, map_get(L, root, "status_period_ms"), "status_period_ms",
                    "%d ms is not a multiple of tick_ms %d", s->status_period_ms, s->tick_ms);
    if (load_model(L, root, &s->model))
        return -1;
    if (get_node(L, root, "", "robots", 1, YAML_SEQUENCE_NODE, &robots))
        return -1;
    int n = (int)(robots->data.sequence.items.top - robots->data.sequence.items.start);
    if (n < 1 || n > SCN_MAX_ROBOTS)
        return fail(L, robots, "robots", "%d robots given, need 1 to %d", n, SCN_MAX_ROBOTS);
    s->n_robots = 0;
    for (int i = 0; i < n; i++) {
        char path[PATH_LEN];
        snprintf(path, sizeof path, "robots[%d]", i);
        if (load_robot(L, yaml_document_get_node(L->doc, robots->data.sequence.items.start[i]),
                       path, s, &s->robots[i]))
            return -1;
        s->n_robots++;
    }
    return 0;
}

int scenario_load(scenario_t *s, const char *path, char *err, int err_len)
{
    memset(s, 0, sizeof *s);
    snprintf(s->file, sizeof s->file, "%s", path);
    FILE *f = fopen(path, "rb");
    if (!f) {
        snprintf(err, (size_t)err_len, "%s: cannot open: %s", path, strerror(errno));
        return -1;
    }
    yaml_parser_t parser;
    yaml_document_t doc;
    ld_t L = { path, &doc, err, err_len };
    int rc = -1;
    yaml_parser_initialize(&parser);
    yaml_parser_set_input_file(&parser, f);
    if (!yaml_parser_load(&parser, &doc)) {
        snprintf(err, (size_t)err_len, "%s:%lu: (yaml): %s%s%s", path,
                 (unsigned long)parser.problem_mark.line + 1,
                 parser.problem ? parser.problem : "syntax error",
                 parser.context ? " " : "", parser.context ? parser.context : "");
        goto out_parser;
    }
    rc = load_root(&L, yaml_document_get_root_node(&doc), s);
    yaml_document_delete(&doc);
out_parser:
    yaml_parser_delete(&parser);
    fclose(f);
    return rc;
}

int scenario_robot_index(const scenario_t *s, int id)
{
    for (int i = 0; i < s->n_robots; i++)
        if (s->robots[i].id == id)
            return i;
    return -1;
}

double scenario_wrap_rad(double a)
{
    a = fmod(a, 2 * M_PI);
    if (a <= -M_PI) a += 2 * M_PI;
    if (a > M_PI) a -= 2 * M_PI;
    return a;
}

void scenario_commanded_end(const scn_robot_t *r, double *x_mm, double *y_mm, double *theta_rad)
{
    double x = r->x_mm, y = r->y_mm, th = r->theta_rad;
    for (int i = 0; i < r->n_tasks; i++) {
        const scn_task_t *t = &r->tasks[i];
        if (t->kind == SCN_TASK_STRAIGHT) {
            x += t->value * cos(th);
            y += t->value * sin(th);
        } else if (t->kind == SCN_TASK_ROTATE) {
            th = scenario_wrap_rad(th + t->value);
        }
    }
    *x_mm = x;
    *y_mm = y;
    *theta_rad = th;
}
