/* scenario_init002: see scenario_init002.h. */
#include "scenario_sections.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "err.h"
#include "init002.h"

#include "scenario.h"

typedef char scn_init002_fits[SCN_MAX_ROBOTS <= SCN_INIT002_MAX_ROBOTS ? 1 : -1];

/* A robot id that must be in the scenario; its index in *idx. */
static int robot_id(yc_t *L, const scenario_t *s, const yaml_node_t *at, const char *field, double id, int *idx)
{
    *idx = scenario_robot_index(s, (int)id);
    if (*idx < 0)
        return yc_fail(L, at, field, "robot %d is not in the scenario", (int)id);
    return 0;
}

/* Fixed 3PLL leaders (paper 5.1) get priority 1 (the group leader) or 2 (the
 * follower activated first: scenario_init002_law): each named robot must be
 * one of those two. The first activated is the parked robot nearest its slot
 * at the start (init002_order on the start poses, rounded to 1 mm as the
 * robots hear them at their first tick). */
static int check_fixed_leaders(yc_t *L, const yaml_node_t *fl, const scenario_t *s)
{
    const scn_init002_t *c = &s->init002;
    init002_cand_t cand[SCN_MAX_ROBOTS];
    int idx[SCN_MAX_ROBOTS], m = 0;
    uint8_t order[SCN_MAX_ROBOTS];
    int lead = scenario_robot_index(s, c->leader_id);
    vhrt_pose_t lp = { (float)round(s->robots[lead].x_mm), (float)round(s->robots[lead].y_mm),
                       (float)s->robots[lead].theta_rad };
    for (int i = 0; i < s->n_robots; i++)
        if (i != lead) {
            cand[m].pose.x_mm = (float)round(s->robots[i].x_mm);
            cand[m].pose.y_mm = (float)round(s->robots[i].y_mm);
            cand[m].pose.theta_rad = (float)s->robots[i].theta_rad;
            cand[m].slot.right_mm = (float)c->slot_right_mm[i];
            cand[m].slot.back_mm = (float)c->slot_back_mm[i];
            idx[m++] = i;
        }
    if (m == 0 || init002_order(&lp, cand, (uint16_t)m, order) != ERR_OK)
        return 0;   /* no follower: nothing to check */
    int first = s->robots[idx[order[0]]].id;
    for (int j = 0; j < 2; j++)
        if (c->fixed_ids[j] != c->leader_id && c->fixed_ids[j] != first)
            return yc_fail(L, fl, "init002.fixed_leaders", "robot %d is neither the group leader (%d) nor the "
                           "follower activated first (%d, the nearest its slot at the start)", c->fixed_ids[j],
                           c->leader_id, first);
    return 0;
}

static int load_points(yc_t *L, const yaml_node_t *n, scn_init002_t *c)
{
    yaml_node_t *pts;
    if (yc_get_node(L, n, "init002", "points_mm", 0, YAML_SEQUENCE_NODE, &pts))
        return -1;
    if (!pts)
        return 0;
    int count = (int)(pts->data.sequence.items.top - pts->data.sequence.items.start);
    if (count < 1 || count > SCN_INIT002_POINTS)
        return yc_fail(L, pts, "init002.points_mm", "expected 1 to %d points [right_mm, ahead_mm], got %d",
                       SCN_INIT002_POINTS, count);
    memset(c->points_mm, 0, sizeof c->points_mm);
    for (int k = 0; k < count; k++) {
        yaml_node_t *p = yaml_document_get_node(L->doc, pts->data.sequence.items.start[k]);
        char field[YC_PATH_LEN];
        snprintf(field, sizeof field, "init002.points_mm[%d]", k);
        if (p->type != YAML_SEQUENCE_NODE || p->data.sequence.items.top - p->data.sequence.items.start != 2)
            return yc_fail(L, p, field, "expected [right_mm, ahead_mm]");
        if (yc_parse_number(L, yaml_document_get_node(L->doc, p->data.sequence.items.start[0]), field, -1000, 1000,
                            &c->points_mm[k][0]) ||
            yc_parse_number(L, yaml_document_get_node(L->doc, p->data.sequence.items.start[1]), field, 1, 1000,
                            &c->points_mm[k][1]))
            return -1;
    }
    return 0;
}

static int load_slots(yc_t *L, const yaml_node_t *n, scenario_t *s)
{
    static const char *const keys[] = { "id", "right_mm", "back_mm", NULL };
    scn_init002_t *c = &s->init002;
    yaml_node_t *slots;
    int have[SCN_MAX_ROBOTS] = { 0 };
    if (yc_get_node(L, n, "init002", "slots", 1, YAML_SEQUENCE_NODE, &slots))
        return -1;
    int count = (int)(slots->data.sequence.items.top - slots->data.sequence.items.start);
    if (s->n_robots > SCN_INIT002_FIRMWARE_MAX)
        return yc_fail(L, n, "init002", "%d robots: the robots' mode holds at most %d (ROBOT002_MAX, "
                       "firmware/core/robot002.h)", s->n_robots, SCN_INIT002_FIRMWARE_MAX);
    for (int k = 0; k < count; k++) {
        yaml_node_t *e = yaml_document_get_node(L->doc, slots->data.sequence.items.start[k]);
        char path[YC_PATH_LEN];
        double id;
        int idx;
        snprintf(path, sizeof path, "init002.slots[%d]", k);
        if (e->type != YAML_MAPPING_NODE)
            return yc_fail(L, e, path, "expected {id, right_mm, back_mm}, got %s", yc_node_kind(e));
        if (yc_check_keys(L, e, path, keys) || yc_get_int(L, e, path, "id", 1, 0, 1, SCN_MAX_ROBOT_ID, &id) ||
            robot_id(L, s, yc_map_get(L, e, "id"), path, id, &idx))
            return -1;
        if ((int)id == c->leader_id)
            return yc_fail(L, e, path, "robot %d is the group leader: it has no slot", (int)id);
        if (have[idx])
            return yc_fail(L, e, path, "robot %d has a second slot", (int)id);
        if (yc_get_num(L, e, path, "right_mm", 1, 0, -1e5, 1e5, &c->slot_right_mm[idx]) ||
            yc_get_num(L, e, path, "back_mm", 1, 0, -1e5, 1e5, &c->slot_back_mm[idx]))
            return -1;
        have[idx] = 1;
    }
    for (int i = 0; i < s->n_robots; i++)
        if (s->robots[i].id != c->leader_id && !have[i])
            return yc_fail(L, slots, "init002.slots", "robot %d has no slot", s->robots[i].id);
    return 0;
}

int scenario_load_init002(yc_t *L, const yaml_node_t *root, scenario_t *s)
{
    static const char *const keys[] = {
        "leader", "head_mm", "lambda_per_s", "radius_mm", "points_mm", "ramp_s", "s_min", "s_hysteresis",
        "k_l_per_s", "deltas_mm", "fixed_leaders", "fixed_l_des_mm", "step_s", "settle_mm", "min_step_s",
        "group_size", "guard", "slots", NULL };
    const char *p = "init002";
    scn_init002_t *c = &s->init002;
    yaml_node_t *n;
    double leader, group;
    memset(c, 0, sizeof *c);
    if (yc_get_node(L, root, "", "init002", 0, YAML_MAPPING_NODE, &n))
        return -1;
    if (!n)
        return 0;
    /* defaults: paper 002, 5.1 (point C ours) */
    c->lambda_per_s[0] = 1;
    c->lambda_per_s[1] = 2;
    c->points_mm[0][1] = 120;
    c->points_mm[1][1] = 60;
    c->points_mm[2][0] = 60;
    c->points_mm[2][1] = 90;
    c->deltas_mm[0] = c->deltas_mm[1] = 60;
    int leader_idx;
    if (yc_check_keys(L, n, p, keys) ||
        yc_get_int(L, n, p, "leader", 1, 0, 1, SCN_MAX_ROBOT_ID, &leader) ||
        robot_id(L, s, yc_map_get(L, n, "leader"), "init002.leader", leader, &leader_idx) ||
        yc_get_num(L, n, p, "head_mm", 0, 10, 0.1, 1000, &c->head_mm) ||
        yc_get_pair(L, n, p, "lambda_per_s", 0, 0.001, 1000, c->lambda_per_s) ||
        yc_get_num(L, n, p, "radius_mm", 0, 130, 1, 10000, &c->radius_mm) ||
        load_points(L, n, c) ||
        yc_get_num(L, n, p, "ramp_s", 0, 3, 0.01, 1000, &c->ramp_s) ||
        yc_get_num(L, n, p, "s_min", 0, 0.2, 0, 1, &c->s_min) ||
        yc_get_num(L, n, p, "s_hysteresis", 0, 0.1, 0, 1, &c->s_hysteresis) ||
        yc_get_num(L, n, p, "k_l_per_s", 0, 0, 0, 1000, &c->k_l_per_s) ||
        yc_get_pair(L, n, p, "deltas_mm", 0, 0, 10000, c->deltas_mm) ||
        yc_get_num(L, n, p, "step_s", 0, 0, 0, 86400, &c->step_s) ||
        yc_get_num(L, n, p, "settle_mm", 0, 10, 0.01, 10000, &c->settle_mm) ||
        yc_get_num(L, n, p, "min_step_s", 0, 5, 0, 86400, &c->min_step_s) ||
        yc_get_int(L, n, p, "group_size", 0, 2, 1, 2, &group) ||
        yc_get_bool(L, n, p, "guard", 0, &c->guard))
        return -1;
    c->leader_id = (int)leader;
    c->group_size = (int)group;
    yaml_node_t *fl = yc_map_get(L, n, "fixed_leaders"), *fd = yc_map_get(L, n, "fixed_l_des_mm");
    if (!fl != !fd)
        return yc_fail(L, fl ? fl : fd, fl ? "init002.fixed_leaders" : "init002.fixed_l_des_mm",
                       "fixed_leaders and fixed_l_des_mm go together");
    if (fl) {
        double ids[2];
        int idx;
        if (yc_get_pair(L, n, p, "fixed_leaders", 1, 1, SCN_MAX_ROBOT_ID, ids) ||
            yc_get_pair(L, n, p, "fixed_l_des_mm", 1, 0, 1e5, c->fixed_l_des_mm) ||
            robot_id(L, s, fl, "init002.fixed_leaders", ids[0], &idx) ||
            robot_id(L, s, fl, "init002.fixed_leaders", ids[1], &idx))
            return -1;
        if ((int)ids[0] == (int)ids[1])
            return yc_fail(L, fl, "init002.fixed_leaders", "needs two different robots");
        c->fixed_leaders = 1;
        c->fixed_ids[0] = (int)ids[0];
        c->fixed_ids[1] = (int)ids[1];
    }
    if (load_slots(L, n, s) || (fl && check_fixed_leaders(L, fl, s)))
        return -1;
    c->enabled = 1;
    return 0;
}

