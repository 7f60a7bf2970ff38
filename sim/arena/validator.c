/* validator: see validator.h. */
#include "validator.h"

#include <math.h>
#include <stdarg.h>
#include <stdlib.h>
#include <string.h>

#include "channel.h"

static void robot_name(const val_t *v, int i, char *out, size_t n)
{
    channel_robot(out, n, "", v->scn->robots[i].id);
}

/* Robot i's name in me[8], made the first time it is asked for (me[0] == 0
 * before): an snprintf only when an event is noted, not per robot and tick */
static const char *name_once(const val_t *v, int i, char me[8])
{
    if (!me[0])
        robot_name(v, i, me, 8);
    return me;
}

static void note(val_event_t *e, double t_s, const char *a, const char *b)
{
    if (e->have)
        return;
    e->have = 1;
    e->t_s = t_s;
    snprintf(e->a, sizeof e->a, "%s", a);
    snprintf(e->b, sizeof e->b, "%s", b);
}

static void footprint_centre(const val_t *v, const phys_pose_t *p, double *x, double *y)
{
    *x = p->x_mm - v->back_mm * cos(p->theta_rad);
    *y = p->y_mm - v->back_mm * sin(p->theta_rad);
}

static void update_separation(val_t *v, const phys_world_t *w, double t_s)
{
    const int n = v->scn->n_robots;
    double cx[SCN_MAX_ROBOTS], cy[SCN_MAX_ROBOTS];
    for (int i = 0; i < n; i++) {
        phys_pose_t p;
        phys_get_pose(w, i, &p);
        footprint_centre(v, &p, &cx[i], &cy[i]);
    }
    /* hypot() only for pairs that may be the closest: a pair farther than
     * the closest so far by more than rounding (squared distances) cannot
     * be, so the pair chosen is the one the plain loop would choose (at 200
     * robots, 20 000 hypot() a tick were a fifth of the arena's time) */
    double best = v->min_a < 0 ? INFINITY : v->min_sep_mm + 2 * v->radius_mm;
    for (int i = 0; i < n; i++)
        for (int j = i + 1; j < n; j++) {
            double dx = cx[i] - cx[j], dy = cy[i] - cy[j];
            if (dx * dx + dy * dy > best * best * (1 + 1e-9) + 1e-9)
                continue;
            double sep = hypot(dx, dy) - 2 * v->radius_mm;
            if (v->min_a < 0 || sep < v->min_sep_mm) {
                v->min_sep_mm = sep;
                v->min_sep_t_s = t_s;
                v->min_a = i;
                v->min_b = j;
                best = sep + 2 * v->radius_mm;
            }
        }
}

/* The grid cell of a point, -1 outside the grid. */
static int cell_of(const scn_grid_t *g, double x_mm, double y_mm)
{
    int col = (int)floor((x_mm - g->origin_x_mm) / g->cell_mm), row = (int)floor((y_mm - g->origin_y_mm) / g->cell_mm);
    return col >= 0 && col < g->cols && row >= 0 && row < g->rows ? row * g->cols + col : -1;
}

/* Cell conflicts: a pair of robots whose axle centres are in one cell, once per episode. */
static void update_cells(val_t *v, const phys_world_t *w, double t_s)
{
    const scn_grid_t *g = &v->scn->grid;
    const int n = v->scn->n_robots;
    int cell[SCN_MAX_ROBOTS];
    if (!g->enabled)
        return;
    for (int i = 0; i < n; i++) {
        phys_pose_t p;
        phys_get_pose(w, i, &p);
        cell[i] = cell_of(g, p.x_mm, p.y_mm);
    }
    for (int i = 0; i < n; i++)
        for (int j = i + 1; j < n; j++) {
            unsigned char now = cell[i] >= 0 && cell[i] == cell[j];
            if (now && !v->prev_cell[i][j]) {
                char a[8], b[8];
                v->cell_conflicts++;
                robot_name(v, i, a, sizeof a);
                robot_name(v, j, b, sizeof b);
                note(&v->first_cell, t_s, a, b);
            }
            v->prev_cell[i][j] = now;
        }
}

void val_init(val_t *v, const scenario_t *s, const phys_world_t *w)
{
    memset(v, 0, sizeof *v);
    v->scn = s;
    scenario_footprint(s, &v->back_mm, &v->radius_mm);
    v->min_a = v->min_b = -1;
    v->min_sep_mm = 0;
    for (int i = 0; i < s->n_robots; i++)
        v->prev_touch[i] = (phys_touch_t){ -1, -1 };
    update_separation(v, w, 0);
    update_cells(v, w, 0);
}

void val_after_tick(val_t *v, const phys_world_t *w, double t_s, double tick_s, const int16_t duty_l[],
                    const int16_t duty_r[])
{
    const scenario_t *s = v->scn;
    const int n = s->n_robots;
    for (int i = 0; i < n; i++) {
        char me[8], other[32];
        me[0] = '\0';   /* its name only when an event is noted: no snprintf per robot and tick */
        phys_touch_t t;
        phys_get_touch(w, i, &t);
        if (t.wall != -1 && v->prev_touch[i].wall == -1) {
            v->robot_wall++;
            if (t.wall == -2)
                snprintf(other, sizeof other, "wall");
            else
                snprintf(other, sizeof other, "wall obstacles[%d]", t.wall);
            note(&v->first_wall, t_s, name_once(v, i, me), other);
            note(&v->first_contact, t_s, name_once(v, i, me), other);
        }
        if (t.obstacle != -1 && v->prev_touch[i].obstacle == -1) {
            v->robot_obstacle++;
            snprintf(other, sizeof other, "obstacles[%d]", t.obstacle);
            note(&v->first_obstacle, t_s, name_once(v, i, me), other);
            note(&v->first_contact, t_s, name_once(v, i, me), other);
        }
        v->prev_touch[i] = t;
        for (int j = i + 1; j < n; j++) {
            unsigned char now = (unsigned char)phys_robots_touched(w, i, j);
            if (now && !v->prev_rr[i][j]) {
                v->robot_robot++;
                robot_name(v, j, other, sizeof other);
                note(&v->first_rr, t_s, name_once(v, i, me), other);
                note(&v->first_contact, t_s, name_once(v, i, me), other);
            }
            v->prev_rr[i][j] = now;
        }
        phys_pose_t p;
        phys_get_pose(w, i, &p);
        unsigned char out = p.x_mm < s->x_min_mm || p.x_mm > s->x_max_mm || p.y_mm < s->y_min_mm ||
                            p.y_mm > s->y_max_mm;
        if (out && !v->prev_out[i]) {
            v->out_of_arena++;
            note(&v->first_out, t_s, name_once(v, i, me), "arena border");
        }
        v->prev_out[i] = out;
        if (abs(duty_l[i]) >= 1000 || abs(duty_r[i]) >= 1000)
            v->saturation_s[i] += tick_s;
    }
    update_separation(v, w, t_s);
    update_cells(v, w, t_s);
}

void val_fail(val_failures_t *f, const char *fmt, ...)
{
    if (f->n == VAL_MAX_FAILURES)
        return;
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(f->text[f->n++], VAL_TEXT_LEN, fmt, ap);
    va_end(ap);
}

static void check_count(val_failures_t *f, const char *what, long got, long limit, const val_event_t *first)
{
    if (limit == SCN_NO_LIMIT || got <= limit)
        return;
    val_fail(f, "%s %ld > limit %ld (first: %s and %s at %.2f s)", what, got, limit, first->a, first->b,
             first->t_s);
}

void val_check_limits(const val_t *v, val_failures_t *f)
{
    const scn_limits_t *lim = &v->scn->world.limits;
    check_count(f, "robot_robot_contacts", v->robot_robot, lim->robot_robot_contacts, &v->first_rr);
    check_count(f, "robot_wall_contacts", v->robot_wall, lim->robot_wall_contacts, &v->first_wall);
    check_count(f, "robot_obstacle_contacts", v->robot_obstacle, lim->robot_obstacle_contacts,
                &v->first_obstacle);
    check_count(f, "out_of_arena", v->out_of_arena, lim->out_of_arena, &v->first_out);
    if (lim->min_separation_mm > -1e8 && v->min_a >= 0 && v->min_sep_mm < lim->min_separation_mm)
        val_fail(f, "min_separation_mm %.1f < limit %.1f (R%02d and R%02d at %.2f s)", v->min_sep_mm,
                 lim->min_separation_mm, v->scn->robots[v->min_a].id, v->scn->robots[v->min_b].id,
                 v->min_sep_t_s);
    if (v->scn->drill.enabled && v->cell_conflicts > 0)
        val_fail(f, "cell_conflicts %ld > 0: two robots in one cell (first: %s and %s at %.2f s)", v->cell_conflicts,
                 v->first_cell.a, v->first_cell.b, v->first_cell.t_s);
    for (int i = 0; lim->saturation_s >= 0 && i < v->scn->n_robots; i++)
        if (v->saturation_s[i] > lim->saturation_s + 1e-9)
            val_fail(f, "R%02d saturation_s %.2f > limit %.2f", v->scn->robots[i].id, v->saturation_s[i],
                     lim->saturation_s);
}

void val_check_drill(const val_t *v, const phys_world_t *w, val_failures_t *f)
{
    const scn_drill_t *d = &v->scn->drill;
    double gx, gy, x, y, th;
    scenario_cell_centre(&v->scn->grid, d->goal_col, d->goal_row, &gx, &gy);
    gx += 0.5 * v->scn->grid.cell_mm;   /* the middle of the goal cell and the next one in +col */
    phys_get_object_pose(w, d->object, &x, &y, &th);
    if (fabs(x - gx) > d->tolerance_mm || fabs(y - gy) > d->tolerance_mm)
        val_fail(f, "drill: object '%s' ends at (%.0f, %.0f) mm, not within %.0f mm of its goal cells (%d..%d, %d) "
                 "centred at (%.0f, %.0f) mm", v->scn->world.objects[d->object].name, x, y, d->tolerance_mm,
                 d->goal_col, d->goal_col + 1, d->goal_row, gx, gy);
}

static void write_event(FILE *f, const val_event_t *e)
{
    if (e->have)
        fprintf(f, "{\"t_s\": %.3f, \"a\": \"%s\", \"b\": \"%s\"}", e->t_s, e->a, e->b);
    else
        fprintf(f, "null");
}

void val_write_json(const val_t *v, FILE *f)
{
    double sat = 0;
    for (int i = 0; i < v->scn->n_robots; i++)
        sat += v->saturation_s[i];
    fprintf(f, "{\"robot_robot_contacts\": %ld, \"robot_wall_contacts\": %ld, \"robot_obstacle_contacts\": %ld, "
               "\"out_of_arena\": %ld, ",
            v->robot_robot, v->robot_wall, v->robot_obstacle, v->out_of_arena);
    if (v->min_a >= 0)
        fprintf(f, "\"min_separation_mm\": %.2f, \"min_separation\": {\"t_s\": %.3f, \"a\": \"R%02d\", "
                   "\"b\": \"R%02d\", \"footprint_radius_mm\": %.1f}, ",
                v->min_sep_mm, v->min_sep_t_s, v->scn->robots[v->min_a].id, v->scn->robots[v->min_b].id,
                v->radius_mm);
    else
        fprintf(f, "\"min_separation_mm\": null, \"min_separation\": null, ");
    if (v->scn->grid.enabled) {
        fprintf(f, "\"cell_conflicts\": %ld, \"first_cell_conflict\": ", v->cell_conflicts);
        write_event(f, &v->first_cell);
        fprintf(f, ", ");
    } else {
        fprintf(f, "\"cell_conflicts\": null, ");
    }
    fprintf(f, "\"first_contact\": ");
    write_event(f, &v->first_contact);
    fprintf(f, ", \"first_out_of_arena\": ");
    write_event(f, &v->first_out);
    /* both engines record contacts (ODE's geoms; the kinematic engine's discs, walls and
     * obstacles): kept for the readers of older summaries */
    fprintf(f, ", \"saturation_s\": %.3f, \"contacts_recorded\": true}", sat);
}
