/* scenario_world: see scenario_world.h. */
#include "scenario_sections.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "scenario.h"

static int seq_len(const yaml_node_t *n)
{
    return (int)(n->data.sequence.items.top - n->data.sequence.items.start);
}

/* A [a, b] pair of numbers in [lo, hi]. */
static int get_pair(yc_t *L, const yaml_node_t *map, const char *path, const char *key, double lo,
                    double hi, double *a, double *b)
{
    yaml_node_t *n;
    char field[YC_PATH_LEN];
    yc_join(field, path, key);
    if (yc_get_node(L, map, path, key, 1, YAML_SEQUENCE_NODE, &n))
        return -1;
    if (seq_len(n) != 2)
        return yc_fail(L, n, field, "expected two numbers [a, b], got %d values", seq_len(n));
    return yc_parse_number(L, yaml_document_get_node(L->doc, n->data.sequence.items.start[0]), field, lo, hi, a) ||
           yc_parse_number(L, yaml_document_get_node(L->doc, n->data.sequence.items.start[1]), field, lo, hi, b)
               ? -1 : 0;
}

static const char *obstacle_kind_name(scn_obstacle_kind_t k)
{
    return k == SCN_OBST_BOX ? "box" : k == SCN_OBST_CYLINDER ? "cylinder" : "wall";
}

int scenario_check_start(yc_t *L, const scenario_t *s, double x_mm, double y_mm, double theta_rad,
                         const yaml_node_t *at, const char *path)
{
    double back, rad;
    scenario_footprint(s, &back, &rad);
    double cx = x_mm - back * cos(theta_rad), cy = y_mm - back * sin(theta_rad);
    const scn_world_t *w = &s->world;
    for (int k = 0; k < w->n_obstacles; k++) {
        const scn_obstacle_t *o = &w->obstacles[k];
        double d = scenario_obstacle_distance_mm(o, cx, cy);
        if (d < rad)
            return yc_fail(L, at, path, "robot at (%g, %g) mm overlaps obstacles[%d] (a %s at (%g, %g)): "
                           "its footprint (radius %.0f mm) is %.0f mm from it", x_mm, y_mm, k,
                           obstacle_kind_name(o->kind), o->x_mm, o->y_mm, rad, d);
    }
    for (int k = 0; k < w->n_objects; k++) {
        const scn_object_t *b = &w->objects[k];
        scn_obstacle_t box = { SCN_OBST_BOX, b->x_mm, b->y_mm, b->length_mm, b->width_mm, b->theta_rad, 0, b->height_mm };
        double d = scenario_obstacle_distance_mm(&box, cx, cy);
        if (d < rad)
            return yc_fail(L, at, path, "robot at (%g, %g) mm overlaps object '%s': its footprint "
                           "(radius %.0f mm) is %.0f mm from it", x_mm, y_mm, b->name, rad, d);
    }
    return 0;
}

static int load_obstacle(yc_t *L, const yaml_node_t *item, const char *path, scn_obstacle_t *o)
{
    static const char *const kinds[] = { "box", "cylinder", "wall", NULL };
    static const char *const box_keys[] = { "x_mm", "y_mm", "size_mm", "theta_deg", "height_mm", NULL };
    static const char *const cyl_keys[] = { "x_mm", "y_mm", "radius_mm", "height_mm", NULL };
    static const char *const wall_keys[] = { "from_mm", "to_mm", "thickness_mm", NULL };
    if (item->type != YAML_MAPPING_NODE)
        return yc_fail(L, item, path, "expected {box: ...}, {cylinder: ...} or {wall: ...}, got %s",
                       yc_node_kind(item));
    if (yc_check_keys(L, item, path, kinds))
        return -1;
    int n = !!yc_map_get(L, item, "box") + !!yc_map_get(L, item, "cylinder") + !!yc_map_get(L, item, "wall");
    if (n != 1)
        return yc_fail(L, item, path, "needs exactly one of box, cylinder, wall (got %d)", n);
    yaml_node_t *b;
    char p[YC_PATH_LEN];
    double th = 0;
    *o = (scn_obstacle_t){ 0 };
    if (yc_map_get(L, item, "box")) {
        yc_join(p, path, "box");
        o->kind = SCN_OBST_BOX;
        if (yc_get_node(L, item, path, "box", 1, YAML_MAPPING_NODE, &b) || yc_check_keys(L, b, p, box_keys) ||
            yc_get_num(L, b, p, "x_mm", 1, 0, -1e6, 1e6, &o->x_mm) ||
            yc_get_num(L, b, p, "y_mm", 1, 0, -1e6, 1e6, &o->y_mm) ||
            get_pair(L, b, p, "size_mm", 1, 1e5, &o->length_mm, &o->width_mm) ||
            yc_get_num(L, b, p, "theta_deg", 0, 0, -360, 360, &th) ||
            yc_get_num(L, b, p, "height_mm", 0, SCN_OBSTACLE_HEIGHT_MM, 10, 5000, &o->height_mm))
            return -1;
        o->theta_rad = scenario_wrap_rad(th * M_PI / 180);
    } else if (yc_map_get(L, item, "cylinder")) {
        yc_join(p, path, "cylinder");
        o->kind = SCN_OBST_CYLINDER;
        if (yc_get_node(L, item, path, "cylinder", 1, YAML_MAPPING_NODE, &b) || yc_check_keys(L, b, p, cyl_keys) ||
            yc_get_num(L, b, p, "x_mm", 1, 0, -1e6, 1e6, &o->x_mm) ||
            yc_get_num(L, b, p, "y_mm", 1, 0, -1e6, 1e6, &o->y_mm) ||
            yc_get_num(L, b, p, "radius_mm", 1, 0, 1, 1e5, &o->radius_mm) ||
            yc_get_num(L, b, p, "height_mm", 0, SCN_OBSTACLE_HEIGHT_MM, 10, 5000, &o->height_mm))
            return -1;
    } else {
        double x0, y0, x1, y1;
        yc_join(p, path, "wall");
        o->kind = SCN_OBST_WALL;
        o->height_mm = SCN_OBSTACLE_HEIGHT_MM;
        if (yc_get_node(L, item, path, "wall", 1, YAML_MAPPING_NODE, &b) || yc_check_keys(L, b, p, wall_keys) ||
            get_pair(L, b, p, "from_mm", -1e6, 1e6, &x0, &y0) ||
            get_pair(L, b, p, "to_mm", -1e6, 1e6, &x1, &y1) ||
            yc_get_num(L, b, p, "thickness_mm", 0, 20, 1, 1e4, &o->width_mm))
            return -1;
        o->length_mm = hypot(x1 - x0, y1 - y0);
        if (o->length_mm < 1) {
            char f[YC_PATH_LEN];
            yc_join(f, p, "to_mm");
            return yc_fail(L, yc_map_get(L, b, "to_mm"), f, "the wall is %.2f mm long (from_mm = to_mm?)",
                           o->length_mm);
        }
        o->x_mm = 0.5 * (x0 + x1);
        o->y_mm = 0.5 * (y0 + y1);
        o->theta_rad = atan2(y1 - y0, x1 - x0);
    }
    return 0;
}

static int load_obstacles(yc_t *L, const yaml_node_t *root, scenario_t *s)
{
    yaml_node_t *list;
    scn_world_t *w = &s->world;
    if (yc_get_node(L, root, "", "obstacles", 0, YAML_SEQUENCE_NODE, &list))
        return -1;
    if (!list)
        return 0;
    if (seq_len(list) > SCN_MAX_OBSTACLES)
        return yc_fail(L, list, "obstacles", "%d obstacles, at most %d", seq_len(list), SCN_MAX_OBSTACLES);
    for (int i = 0; i < seq_len(list); i++) {
        char p[YC_PATH_LEN];
        snprintf(p, sizeof p, "obstacles[%d]", i);
        if (load_obstacle(L, yaml_document_get_node(L->doc, list->data.sequence.items.start[i]), p,
                          &w->obstacles[w->n_obstacles]))
            return -1;
        const scn_obstacle_t *o = &w->obstacles[w->n_obstacles];
        double hx, hy;   /* its half extents along x and y */
        scenario_obstacle_extent(o, &hx, &hy);
        if (o->x_mm + hx <= s->x_min_mm || o->x_mm - hx >= s->x_max_mm ||
            o->y_mm + hy <= s->y_min_mm || o->y_mm - hy >= s->y_max_mm)
            return yc_fail(L, yaml_document_get_node(L->doc, list->data.sequence.items.start[i]), p,
                           "the %s at (%g, %g) mm lies wholly outside the arena x [%g, %g], y [%g, %g] mm",
                           obstacle_kind_name(o->kind), o->x_mm, o->y_mm, s->x_min_mm, s->x_max_mm,
                           s->y_min_mm, s->y_max_mm);
        w->n_obstacles++;
    }
    return 0;
}

static int load_objects(yc_t *L, const yaml_node_t *root, scenario_t *s)
{
    static const char *const keys[] = { "name", "box", "x_mm", "y_mm", "theta_deg", "mass_kg", "floor_mu", NULL };
    static const char *const box_keys[] = { "size_mm", "height_mm", NULL };
    yaml_node_t *list;
    scn_world_t *w = &s->world;
    if (yc_get_node(L, root, "", "objects", 0, YAML_SEQUENCE_NODE, &list))
        return -1;
    if (!list)
        return 0;
    if (seq_len(list) > SCN_MAX_OBJECTS)
        return yc_fail(L, list, "objects", "%d objects, at most %d", seq_len(list), SCN_MAX_OBJECTS);
    for (int i = 0; i < seq_len(list); i++) {
        yaml_node_t *it = yaml_document_get_node(L->doc, list->data.sequence.items.start[i]), *name, *box;
        scn_object_t *b = &w->objects[i];
        char p[YC_PATH_LEN], bp[YC_PATH_LEN];
        double th;
        snprintf(p, sizeof p, "objects[%d]", i);
        yc_join(bp, p, "box");
        if (it->type != YAML_MAPPING_NODE)
            return yc_fail(L, it, p, "expected {name, box, x_mm, y_mm, ...}, got %s", yc_node_kind(it));
        if (yc_check_keys(L, it, p, keys) || yc_get_node(L, it, p, "name", 1, YAML_SCALAR_NODE, &name) ||
            yc_get_node(L, it, p, "box", 1, YAML_MAPPING_NODE, &box) || yc_check_keys(L, box, bp, box_keys) ||
            get_pair(L, box, bp, "size_mm", 10, 1e4, &b->length_mm, &b->width_mm) ||
            yc_get_num(L, box, bp, "height_mm", 0, 60, 5, 1e4, &b->height_mm) ||
            yc_get_num(L, it, p, "x_mm", 1, 0, -1e6, 1e6, &b->x_mm) ||
            yc_get_num(L, it, p, "y_mm", 1, 0, -1e6, 1e6, &b->y_mm) ||
            yc_get_num(L, it, p, "theta_deg", 0, 0, -360, 360, &th) ||
            yc_get_num(L, it, p, "mass_kg", 0, 0.5, 0.01, 100, &b->mass_kg) ||
            yc_get_num(L, it, p, "floor_mu", 0, 0.3, 0, 5, &b->floor_mu))
            return -1;
        char np[YC_PATH_LEN];
        yc_join(np, p, "name");
        size_t len = strlen(yc_scalar(name));
        if (len == 0 || len >= SCN_OBJECT_NAME_LEN ||
            strspn(yc_scalar(name), "abcdefghijklmnopqrstuvwxyzABCDEFGHIJKLMNOPQRSTUVWXYZ0123456789_-") != len)
            return yc_fail(L, name, np, "'%s' must be 1-%d letters, digits, '_' or '-'", yc_scalar(name),
                           SCN_OBJECT_NAME_LEN - 1);
        snprintf(b->name, sizeof b->name, "%s", yc_scalar(name));
        for (int k = 0; k < i; k++)
            if (strcmp(w->objects[k].name, b->name) == 0)
                return yc_fail(L, name, np, "'%s' is used twice", b->name);
        b->theta_rad = scenario_wrap_rad(th * M_PI / 180);
        double half = 0.5 * hypot(b->length_mm, b->width_mm);
        if (b->x_mm - half < s->x_min_mm || b->x_mm + half > s->x_max_mm ||
            b->y_mm - half < s->y_min_mm || b->y_mm + half > s->y_max_mm)
            return yc_fail(L, it, p, "object '%s' at (%g, %g) mm does not fit inside the arena", b->name,
                           b->x_mm, b->y_mm);
        for (int k = 0; k < w->n_obstacles; k++)
            if (scenario_obstacle_distance_mm(&w->obstacles[k], b->x_mm, b->y_mm) < half)
                return yc_fail(L, it, p, "object '%s' at (%g, %g) mm overlaps obstacles[%d]", b->name,
                               b->x_mm, b->y_mm, k);
        w->n_objects++;
    }
    return 0;
}

static int get_count_limit(yc_t *L, const yaml_node_t *n, const char *key, long def, long *out)
{
    double v;
    if (yc_get_int(L, n, "limits", key, 0, (double)def, 0, 1e9, &v))
        return -1;
    *out = (long)v;
    return 0;
}

static int load_limits(yc_t *L, const yaml_node_t *root, scenario_t *s)
{
    static const char *const keys[] = { "robot_robot_contacts", "robot_wall_contacts", "robot_obstacle_contacts",
                                        "out_of_arena", "min_separation_mm", "end_error_mm", "end_error_deg",
                                        "saturation_s", NULL };
    scn_limits_t *lim = &s->world.limits;
    yaml_node_t *n, *goal;
    yaml_node_t empty = { .type = YAML_MAPPING_NODE };   /* no pairs: all defaults */
    if (yc_get_node(L, root, "", "limits", 0, YAML_MAPPING_NODE, &n))
        return -1;
    if (!n)
        n = &empty;
    else if (yc_check_keys(L, n, "limits", keys))
        return -1;
    if (get_count_limit(L, n, "robot_robot_contacts", 0, &lim->robot_robot_contacts) ||
        get_count_limit(L, n, "robot_wall_contacts", 0, &lim->robot_wall_contacts) ||
        get_count_limit(L, n, "robot_obstacle_contacts", 0, &lim->robot_obstacle_contacts) ||
        get_count_limit(L, n, "out_of_arena", 0, &lim->out_of_arena) ||
        yc_get_num(L, n, "limits", "min_separation_mm", 0, -1e9, -1e6, 1e6, &lim->min_separation_mm) ||
        yc_get_num(L, n, "limits", "end_error_mm", 0, 20, 0, 1e6, &lim->end_error_mm) ||
        yc_get_num(L, n, "limits", "end_error_deg", 0, 2, 0, 360, &lim->end_error_deg) ||
        yc_get_num(L, n, "limits", "saturation_s", 0, -1, 0, 1e6, &lim->saturation_s))
        return -1;
    s->world.goal = SCN_GOAL_TASKS;
    if (yc_get_node(L, root, "", "goal", 0, YAML_SCALAR_NODE, &goal))
        return -1;
    if (goal) {
        if (!yc_is_quoted(goal) && strcmp(yc_scalar(goal), "duration") == 0)
            s->world.goal = SCN_GOAL_DURATION;
        else if (yc_is_quoted(goal) || strcmp(yc_scalar(goal), "tasks") != 0)
            return yc_fail(L, goal, "goal", "'%s' must be tasks or duration", yc_scalar(goal));
    }
    return 0;
}

int scenario_load_world(yc_t *L, const yaml_node_t *root, scenario_t *s)
{
    memset(&s->world, 0, sizeof s->world);
    if (load_obstacles(L, root, s) || load_objects(L, root, s) || load_limits(L, root, s))
        return -1;
    if (s->physics_kinematic && s->world.n_objects)   /* static obstacles it has; pushable objects not */
        return yc_fail(L, yc_map_get(L, root, "objects"), "objects",
                       "needs the ODE engine (physics: {engine: ode}); the kinematic one has none");
    return 0;
}
