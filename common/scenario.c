/* scenario: what a loaded scenario says, asked of it by every host process
 * (the types are in scenario.h and the section headers it includes; the
 * loader is scenario_load.c). Pure functions of the scenario's values. */
#include "scenario.h"

#include <math.h>
#include <string.h>

#include "grid.h"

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

int scenario_grid_cfg(const scenario_t *s, grid_cfg_t *g)
{
    if (!s->grid.enabled)
        return 0;
    *g = (grid_cfg_t){ (uint8_t)s->grid.cols, (uint8_t)s->grid.rows, (uint16_t)lround(s->grid.cell_mm),
                       (int32_t)lround(s->grid.origin_x_mm), (int32_t)lround(s->grid.origin_y_mm) };
    return 1;
}

void scenario_commanded_after(const scenario_t *s, const scn_robot_t *r, int n_tasks, double *x_mm, double *y_mm,
                              double *theta_rad)
{
    double x = r->x_mm, y = r->y_mm, th = r->theta_rad;
    grid_cfg_t g;
    grid_pose_t pose;
    int grid = r->n_tasks > 0 && r->tasks[0].kind == SCN_TASK_GRID && scenario_grid_cfg(s, &g) &&
               grid_pose_from_world(&g, (float)x, (float)y, (float)th, &pose) == 0;
    for (int i = 0; i < n_tasks && i < r->n_tasks; i++) {
        const scn_task_t *t = &r->tasks[i];
        if (t->kind == SCN_TASK_STRAIGHT) {
            x += t->value * cos(th);
            y += t->value * sin(th);
        } else if (t->kind == SCN_TASK_ROTATE) {
            th = scenario_wrap_rad(th + t->value);
        } else if (t->kind == SCN_TASK_GRID && grid) {
            float cx, cy;
            grid_apply(&g, &pose, (uint8_t)t->value);
            grid_cell_centre(&g, pose.col, pose.row, &cx, &cy);
            x = cx;
            y = cy;
            th = grid_heading_rad(pose.heading);
        }
    }
    *x_mm = x;
    *y_mm = y;
    *theta_rad = th;
}

int scenario_formation_slot(const scn_formation_t *f, int id)
{
    for (int i = 0; i < f->n_followers; i++)
        if (f->follower_id[i] == id)
            return i;
    return -1;
}

void scenario_init002_law(const scn_init002_t *c, init002_cfg_t *g)
{
    memset(g, 0, sizeof *g);
    g->vhrt = (vhrt_cfg_t){ (float)c->head_mm, (float)c->lambda_per_s[0], (float)c->lambda_per_s[1] };
    for (int p = 0; p < PLL3_POINTS; p++)
        g->pll3.point[p] = (pll3_point_t){ (float)c->points_mm[p][0], (float)c->points_mm[p][1] };
    g->pll3.ramp_s = (float)c->ramp_s;
    g->pll3.s_min = (float)c->s_min;
    g->pll3.s_hysteresis = (float)c->s_hysteresis;
    g->pll3.k_l_per_s = (float)c->k_l_per_s;
    g->radius_mm = (float)c->radius_mm;
    g->delta1_mm = (float)c->deltas_mm[0];
    g->delta2_mm = (float)c->deltas_mm[1];
    g->guard = (uint8_t)c->guard;
    g->fixed_leaders = (uint8_t)c->fixed_leaders;
    for (int j = 0; c->fixed_leaders && j < 2; j++) {
        g->lead_priority[j] = (uint8_t)(c->fixed_ids[j] == c->leader_id ? 1 : 2);
        g->fixed_l_des_mm[j] = (float)c->fixed_l_des_mm[j];
    }
}

const scn_lf_follower_t *scenario_lf_follower(const scn_lf_t *lf, int id)
{
    for (int i = 0; i < lf->n_followers; i++)
        if (lf->followers[i].id == id)
            return &lf->followers[i];
    return NULL;
}

void scenario_cell_centre(const scn_grid_t *g, int col, int row, double *x_mm, double *y_mm)
{
    *x_mm = g->origin_x_mm + (col + 0.5) * g->cell_mm;
    *y_mm = g->origin_y_mm + (row + 0.5) * g->cell_mm;
}

void scenario_obstacle_extent(const scn_obstacle_t *o, double *hx_mm, double *hy_mm)
{
    if (o->kind == SCN_OBST_CYLINDER) {
        *hx_mm = *hy_mm = o->radius_mm;
        return;
    }
    double c = fabs(cos(o->theta_rad)), sn = fabs(sin(o->theta_rad));
    *hx_mm = 0.5 * (o->length_mm * c + o->width_mm * sn);
    *hy_mm = 0.5 * (o->length_mm * sn + o->width_mm * c);
}

double scenario_obstacle_distance_mm(const scn_obstacle_t *o, double px, double py)
{
    double dx = px - o->x_mm, dy = py - o->y_mm;
    if (o->kind == SCN_OBST_CYLINDER)
        return fmax(0, hypot(dx, dy) - o->radius_mm);
    /* box or wall: into the shape's own frame */
    double c = cos(o->theta_rad), s = sin(o->theta_rad);
    double lx = fabs(c * dx + s * dy) - 0.5 * o->length_mm;
    double ly = fabs(-s * dx + c * dy) - 0.5 * o->width_mm;
    return hypot(fmax(lx, 0), fmax(ly, 0));
}

void scenario_footprint(const scenario_t *s, double *centre_back_mm, double *radius_mm)
{
    const scn_robot_model_t *m = &s->model;
    /* physics.c: the axle sits a quarter chassis length ahead of the chassis
     * centre; wheel boxes are 2 r long and wheel_width wide at +-wheel_base/2 */
    double ax = 0.25 * m->chassis_length_mm;
    double back = fmax(ax + 0.5 * m->chassis_length_mm, m->wheel_radius_mm);
    double front = fmax(0.5 * m->chassis_length_mm - ax, m->wheel_radius_mm);
    double half_w = fmax(0.5 * m->chassis_width_mm, 0.5 * (m->wheel_base_mm + m->wheel_width_mm));
    *centre_back_mm = 0.5 * (back - front);
    *radius_mm = hypot(0.5 * (back + front), half_w);
}

void scenario_turn_reach(const scenario_t *s, double *back_reach_mm, double *front_reach_mm)
{
    const scn_robot_model_t *m = &s->model;
    double ax = 0.25 * m->chassis_length_mm, half_w = 0.5 * m->chassis_width_mm;   /* as scenario_footprint() */
    double wheel = hypot(m->wheel_radius_mm, 0.5 * (m->wheel_base_mm + m->wheel_width_mm));
    *back_reach_mm = fmax(hypot(ax + 0.5 * m->chassis_length_mm, half_w), wheel);
    *front_reach_mm = fmax(hypot(0.5 * m->chassis_length_mm - ax, half_w), wheel);
}

void scenario_commanded_end(const scenario_t *s, const scn_robot_t *r, double *x_mm, double *y_mm,
                            double *theta_rad)
{
    scenario_commanded_after(s, r, r->n_tasks, x_mm, y_mm, theta_rad);
}
