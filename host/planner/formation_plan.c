/* formation_plan: A9 decisions and the FORMATION_CMD message. See formation_plan.h. */
#include "formation_plan.h"

#include <math.h>
#include <string.h>

#include "err.h"
#include "formation.h"

int formation_plan_init(formation_plan_t *p, const scenario_t *s)
{
    if (!s->formation.enabled)
        return -1;
    p->scn = s;
    p->formation = s->formation.start;
    p->seq = 1;
    return 0;
}

/* distance [mm] from (x, y) to the nearest wall obstacle, HUGE_VAL if none */
static double wall_distance_mm(const scenario_t *s, double x, double y)
{
    double best = HUGE_VAL;
    for (int i = 0; i < s->world.n_obstacles; i++)
        if (s->world.obstacles[i].kind == SCN_OBST_WALL)
            best = fmin(best, scenario_obstacle_distance_mm(&s->world.obstacles[i], x, y));
    return best;
}

int formation_plan_update(formation_plan_t *p, const double *x_mm, const double *y_mm, const int *valid)
{
    const scn_formation_t *f = &p->scn->formation;
    int next = p->formation, last = f->n_followers - 1;
    if (p->formation == f->start && f->column_within_mm > 0)
        for (int i = 0; i < f->n_followers; i++)
            if (valid[i] && wall_distance_mm(p->scn, x_mm[i], y_mm[i]) < f->column_within_mm)
                next = FORMATION_COLUMN;
    if (p->formation == FORMATION_COLUMN && f->wedge_switch && valid[last] && y_mm[last] < f->wedge_below_y_mm)
        next = FORMATION_WEDGE;
    if (next == p->formation)
        return 0;
    p->formation = next;
    p->seq++;
    return 1;
}

int formation_plan_command(const formation_plan_t *p, int64_t utime, ftb_formation_cmd_t *out)
{
    const scn_formation_t *f = &p->scn->formation;
    formation_shape_t shape;
    memset(out, 0, sizeof *out);
    if (p->formation == FORMATION_CUSTOM) {
        formation_offset_t offs[FORMATION_MAX_SLOTS];
        for (int i = 0; i < f->n_followers; i++) {
            offs[i].forward_mm = (int16_t)lround(f->offset_mm[i][0]);
            offs[i].left_mm = (int16_t)lround(f->offset_mm[i][1]);
        }
        if (formation_make_custom(&shape, offs, (uint8_t)f->n_followers, NULL) != ERR_OK)
            return -1;
    } else {
        const formation_cfg_t cfg = { (float)f->spacing_mm, (float)f->column_spacing_mm };
        if (formation_make(&shape, (uint8_t)p->formation, &cfg) != ERR_OK)
            return -1;
    }
    out->utime = utime;
    out->seq = p->seq;
    out->target_id = (int16_t)f->target_id;
    out->formation = (int8_t)p->formation;
    out->n_slots = (int8_t)f->n_followers;
    for (int i = 0; i < f->n_followers; i++) {
        out->robot_id[i] = (int16_t)f->follower_id[i];
        out->forward_mm[i] = shape.offset[i].forward_mm;
        out->left_mm[i] = shape.offset[i].left_mm;
        out->net[i] = (int8_t)(shape.net[i] & ((1u << f->n_followers) - 1u));   /* only slots in use */
    }
    return 0;
}
