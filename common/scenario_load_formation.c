/* scenario_formation: the formation section (see scenario_formation.h). */
#include "scenario_sections.h"

#include <stdio.h>
#include <math.h>
#include <string.h>

#include "formation.h"
#include "scenario.h"

typedef char scn_slots_fit_formation[SCN_MAX_SLOTS == FORMATION_MAX_SLOTS ? 1 : -1];

static const char *const shape_names[] = { "line", "column", "wedge", "diamond", "custom", NULL };

/* The ids of a list of robots, each a robot of s, no repeats. */
static int load_followers(yc_t *L, const yaml_node_t *n, const scenario_t *s, scn_formation_t *f)
{
    int count = (int)(n->data.sequence.items.top - n->data.sequence.items.start);
    if (count < 1 || count > SCN_MAX_SLOTS)
        return yc_fail(L, n, "formation.followers", "%d followers given, need 1 to %d", count, SCN_MAX_SLOTS);
    for (int i = 0; i < count; i++) {
        double id;
        if (yc_parse_number(L, yaml_document_get_node(L->doc, n->data.sequence.items.start[i]),
                            "formation.followers", 1, SCN_MAX_ROBOT_ID, &id))
            return -1;
        if (id != (int)id || scenario_robot_index(s, (int)id) < 0)
            return yc_fail(L, n, "formation.followers", "%g is not the id of a robot of the scenario", id);
        if ((int)id == f->target_id)
            return yc_fail(L, n, "formation.followers", "robot %d is the target", (int)id);
        for (int j = 0; j < i; j++)
            if (f->follower_id[j] == (int)id)
                return yc_fail(L, n, "formation.followers", "robot %d is listed twice", (int)id);
        f->follower_id[i] = (int)id;
    }
    f->n_followers = count;
    return 0;
}

/* custom offsets: one [forward, left] pair per follower, each within int16 mm */
static int load_offsets(yc_t *L, const yaml_node_t *n, scn_formation_t *f)
{
    int count = (int)(n->data.sequence.items.top - n->data.sequence.items.start);
    if (count != f->n_followers)
        return yc_fail(L, n, "formation.offsets_mm", "%d offsets for %d followers", count, f->n_followers);
    for (int i = 0; i < count; i++) {
        yaml_node_t *p = yaml_document_get_node(L->doc, n->data.sequence.items.start[i]);
        if (!p || p->type != YAML_SEQUENCE_NODE || p->data.sequence.items.top - p->data.sequence.items.start != 2)
            return yc_fail(L, p, "formation.offsets_mm", "expected [forward, left] in mm");
        for (int k = 0; k < 2; k++)
            if (yc_parse_number(L, yaml_document_get_node(L->doc, p->data.sequence.items.start[k]),
                                "formation.offsets_mm", -30000, 30000, &f->offset_mm[i][k]))
                return -1;
    }
    return 0;
}

/* The robots decide the column switch on the walls they know: at most
 * SCN_SWITCH_MAX_WALLS, each in the firmware's int16 mm */
static int check_walls(yc_t *L, const yaml_node_t *sw, const scenario_t *s)
{
    int n = 0;
    for (int i = 0; i < s->world.n_obstacles; i++) {
        const scn_obstacle_t *o = &s->world.obstacles[i];
        if (o->kind != SCN_OBST_WALL)
            continue;
        if (++n > SCN_SWITCH_MAX_WALLS)
            return yc_fail(L, sw, "formation.switch", "the robots know at most %d walls of the road (obstacles "
                           "of kind wall): the scenario has more (switch.by: command_center takes any)",
                           SCN_SWITCH_MAX_WALLS);
        double hx, hy;   /* the robots hold its ends in int16 mm */
        scenario_obstacle_extent(o, &hx, &hy);
        if (fabs(o->x_mm) + hx > 32767 || fabs(o->y_mm) + hy > 32767)
            return yc_fail(L, sw, "formation.switch", "obstacles[%d] (a wall at (%g, %g) mm) reaches beyond the "
                           "robots' +-32767 mm (int16)", i, o->x_mm, o->y_mm);
        if (fabs(sin(2.0 * o->theta_rad)) > 1e-6)
            return yc_fail(L, sw, "formation.switch", "obstacles[%d] (a wall at (%g, %g) mm) is not along x or y: "
                           "the robots know axis-aligned walls (switch.by: command_center takes any)",
                           i, o->x_mm, o->y_mm);
    }
    return 0;
}

int scenario_load_formation(yc_t *L, const yaml_node_t *root, scenario_t *s)
{
    static const char *const keys[] = { "target", "followers", "start", "offsets_mm", "spacing_mm",
                                        "column_spacing_mm", "switch", "cycle_ms", "v_max_mm_s",
                                        "self_assessment", "repulsion", "predict", "guard", "track", "trail",
                                        "footprint_d_safe", NULL };
    static const char *const switch_keys[] = { "by", "column_within_mm", "wedge_below_y_mm", NULL };
    scn_formation_t *f = &s->formation;
    yaml_node_t *n, *followers, *start, *offsets, *sw;
    double target, cycle;
    memset(f, 0, sizeof *f);
    if (yc_get_node(L, root, "", "formation", 0, YAML_MAPPING_NODE, &n))
        return -1;
    if (!n)
        return 0;
    if (yc_check_keys(L, n, "formation", keys) ||
        yc_get_int(L, n, "formation", "target", 1, 0, 1, SCN_MAX_ROBOT_ID, &target) ||
        yc_get_node(L, n, "formation", "followers", 1, YAML_SEQUENCE_NODE, &followers) ||
        yc_get_node(L, n, "formation", "start", 1, YAML_SCALAR_NODE, &start) ||
        yc_get_node(L, n, "formation", "offsets_mm", 0, YAML_SEQUENCE_NODE, &offsets) ||
        yc_get_num(L, n, "formation", "spacing_mm", 0, FORMATION_DEFAULT_SPACING_MM, 1, 8000, &f->spacing_mm) ||
        yc_get_num(L, n, "formation", "column_spacing_mm", 0, FORMATION_DEFAULT_COLUMN_SPACING_MM, 1, 8000,
                   &f->column_spacing_mm) ||
        yc_get_node(L, n, "formation", "switch", 0, YAML_MAPPING_NODE, &sw) ||
        yc_get_int(L, n, "formation", "cycle_ms", 0, 1000, 10, 60000, &cycle) ||
        yc_get_num(L, n, "formation", "v_max_mm_s", 0, 125, 1, 5000, &f->v_max_mm_s) ||
        yc_get_bool(L, n, "formation", "self_assessment", 1, &f->self_assessment) ||
        yc_get_bool(L, n, "formation", "repulsion", 1, &f->repulsion) ||
        yc_get_bool(L, n, "formation", "predict", 0, &f->predict) ||
        yc_get_bool(L, n, "formation", "guard", 0, &f->guard) ||
        yc_get_bool(L, n, "formation", "track", 0, &f->track) ||
        yc_get_bool(L, n, "formation", "trail", 0, &f->trail) ||
        yc_get_bool(L, n, "formation", "footprint_d_safe", 0, &f->footprint_d_safe))
        return -1;
    f->target_id = (int)target;
    f->cycle_ms = (int)cycle;
    if (scenario_robot_index(s, f->target_id) < 0)
        return yc_fail(L, yc_map_get(L, n, "target"), "formation.target",
                       "%d is not the id of a robot of the scenario", f->target_id);
    if (load_followers(L, followers, s, f))
        return -1;
    f->start = 0;
    for (int k = 0; shape_names[k]; k++)
        if (strcmp(yc_scalar(start), shape_names[k]) == 0)
            f->start = FORMATION_LINE + k;
    if (!f->start)
        return yc_fail(L, start, "formation.start", "'%s' is not line, column, wedge, diamond or custom",
                       yc_scalar(start));
    if ((f->start == FORMATION_CUSTOM) != (offsets != NULL))
        return yc_fail(L, offsets ? offsets : start, "formation.offsets_mm",
                       offsets ? "only a custom start takes offsets" : "a custom start needs offsets_mm");
    if (offsets && load_offsets(L, offsets, f))
        return -1;
    if (f->start != FORMATION_CUSTOM && f->n_followers > FORMATION_BUILTIN_SLOTS)
        return yc_fail(L, followers, "formation.followers", "%d followers: the built-in shapes have %d slots",
                       f->n_followers, FORMATION_BUILTIN_SLOTS);
    if (f->v_max_mm_s > s->model.no_load_speed_mm_s)
        return yc_fail(L, yc_map_get(L, n, "v_max_mm_s"), "formation.v_max_mm_s",
                       "%g mm/s exceeds the motors' no-load speed %g mm/s", f->v_max_mm_s,
                       s->model.no_load_speed_mm_s);
    if (f->cycle_ms % s->tick_ms)
        return yc_fail(L, yc_map_get(L, n, "cycle_ms"), "formation.cycle_ms",
                       "%d ms is not a multiple of tick_ms %d", f->cycle_ms, s->tick_ms);
    f->switch_by_cc = 0;
    if (sw) {
        yaml_node_t *by;
        if (yc_check_keys(L, sw, "formation.switch", switch_keys) ||
            yc_get_node(L, sw, "formation.switch", "by", 0, YAML_SCALAR_NODE, &by) ||
            yc_get_num(L, sw, "formation.switch", "column_within_mm", 0, 0, 0, 30000, &f->column_within_mm))
            return -1;
        f->wedge_switch = yc_map_get(L, sw, "wedge_below_y_mm") != NULL;
        if (yc_get_num(L, sw, "formation.switch", "wedge_below_y_mm", 0, 0, -30000, 30000, &f->wedge_below_y_mm))
            return -1;
        if (by && strcmp(yc_scalar(by), "robots") && strcmp(yc_scalar(by), "command_center"))
            return yc_fail(L, by, "formation.switch.by", "'%s' is not robots or command_center", yc_scalar(by));
        f->switch_by_cc = by && !strcmp(yc_scalar(by), "command_center");
        if (f->start == FORMATION_CUSTOM && (f->column_within_mm > 0 || f->wedge_switch))
            return yc_fail(L, sw, "formation.switch", "switches go to built-in shapes: not with a custom start");
        if (!f->switch_by_cc && f->column_within_mm > 0 && check_walls(L, sw, s))
            return -1;
    }
    if (!s->radio.enabled)
        return yc_fail(L, n, "formation", "needs a radio section: the followers hear the target on the radio");
    f->enabled = 1;
    return 0;
}

