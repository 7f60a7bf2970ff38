/* confirm: see confirm.h. */
#include "confirm.h"

#include <math.h>
#include <string.h>

static void set_target(confirm_t *c, int i)
{
    const scn_robot_t *r = &c->scn->robots[i];
    if (c->confirmed[i] < r->n_tasks)
        scenario_commanded_after(c->scn, r, c->confirmed[i] + 1, &c->target[i][0], &c->target[i][1],
                                 &c->target[i][2]);
}

void confirm_init(confirm_t *c, const scenario_t *s, const phys_world_t *w)
{
    memset(c, 0, sizeof *c);
    c->scn = s;
    c->enabled = s->world.goal == SCN_GOAL_TASKS && !s->drill.enabled;
    for (int i = 0; i < s->n_robots; i++) {
        phys_pose_t p;
        phys_get_pose(w, i, &p);
        c->last_xy[i][0] = p.x_mm;
        c->last_xy[i][1] = p.y_mm;
        set_target(c, i);
    }
}

/* Is the truth p where task confirmed + 1 leaves robot i, having driven it? */
static int reached(const confirm_t *c, int i, const phys_pose_t *p)
{
    const scn_limits_t *lim = &c->scn->world.limits;
    const scn_task_t *t = &c->scn->robots[i].tasks[c->confirmed[i]];
    const double *g = c->target[i];
    double err_deg = fabs(scenario_wrap_rad(p->theta_rad - g[2])) * 180.0 / M_PI;
    double need_mm = t->kind == SCN_TASK_STRAIGHT ? fabs(t->value) - lim->end_error_mm : 0.0;
    return hypot(p->x_mm - g[0], p->y_mm - g[1]) <= lim->end_error_mm && err_deg <= lim->end_error_deg &&
           c->driven_mm[i] >= need_mm;
}

void confirm_after_tick(confirm_t *c, const phys_world_t *w)
{
    if (!c->enabled)
        return;
    for (int i = 0; i < c->scn->n_robots; i++) {
        const scn_robot_t *r = &c->scn->robots[i];
        phys_pose_t p;
        phys_get_pose(w, i, &p);
        c->driven_mm[i] += hypot(p.x_mm - c->last_xy[i][0], p.y_mm - c->last_xy[i][1]);
        c->last_xy[i][0] = p.x_mm;
        c->last_xy[i][1] = p.y_mm;
        while (c->confirmed[i] < r->n_tasks && reached(c, i, &p)) {
            c->confirmed[i]++;
            c->driven_mm[i] = 0;
            set_target(c, i);
            if (c->claim[i].have && c->claim[i].task <= c->confirmed[i])
                c->claim[i].have = 0;   /* late, but backed now */
        }
    }
}

int confirm_claim(confirm_t *c, const phys_world_t *w, int i, int tasks_done, double t_s)
{
    const scn_robot_t *r = &c->scn->robots[i];
    int claimed = tasks_done < r->n_tasks ? tasks_done : r->n_tasks;
    if (!c->enabled || claimed <= c->confirmed[i])
        return 1;
    confirm_claim_t *k = &c->claim[i];
    if (!k->have) {
        phys_pose_t p;
        phys_get_pose(w, i, &p);
        k->have = 1;
        k->task = c->confirmed[i] + 1;
        k->t_s = t_s;
        memcpy(k->want, c->target[i], sizeof k->want);
        k->truth[0] = p.x_mm;
        k->truth[1] = p.y_mm;
        k->truth[2] = p.theta_rad;
    }
    return 0;
}

void confirm_check(const confirm_t *c, val_failures_t *f)
{
    if (!c->enabled)
        return;
    for (int i = 0; i < c->scn->n_robots; i++) {
        const scn_robot_t *r = &c->scn->robots[i];
        const confirm_claim_t *k = &c->claim[i];
        if (c->confirmed[i] < r->n_tasks && k->have)
            val_fail(f, "R%02d claims task %d done at %.2f s, which the truth does not back: commanded pose after "
                     "it (%.1f, %.1f) mm %.1f deg, true pose (%.1f, %.1f) mm %.1f deg", r->id, k->task, k->t_s,
                     k->want[0], k->want[1], k->want[2] * 180 / M_PI, k->truth[0], k->truth[1],
                     k->truth[2] * 180 / M_PI);
    }
}
