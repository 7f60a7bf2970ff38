/* cc_drill: paper 003's "The Drill" run by the command center (scenario
 * drill:, common/scenario_drill.h), the PC as the master as in the paper.
 *
 * Position source: the camera only (camera master mode: each robot's newest
 * settled camera pose, r->cam_used, and the object's rectangle marker). The
 * robots' statuses are used only to know when a robot has finished its
 * commands (tasks_done); their odometry is never read here.
 *
 * Phases:
 *   WAIT    every robot and the object seen: team split, role cells and the
 *           timed plan (host/planner/griddrill.h: D1 robot by robot, or the
 *           multi-robot planner), printed on stderr;
 *   PLACE   each robot follows its plan step by step: at each step, once it
 *           is idle and a camera frame taken after that shows it in the
 *           planned cell, it gets the turn (from its camera heading) and the
 *           F into the next cell, but only when that cell is free: no robot
 *           the camera sees in it or with its back reaching into it (the
 *           cell behind a robot), no busy robot driving into it or sweeping
 *           it with a turn (below), and every robot planned to hold it
 *           earlier has already moved on (it has arrived at a later step of
 *           its own plan). So a robot that is late is waited for, two robots
 *           never hold or enter one cell, and the plan's order is kept (no
 *           deadlock: the plan keeps one robot per cell at every step);
 *   Turns in place: a robot turns only when every cell its body sweeps is
 *           free in the same sense (griddrill_turn_sweep(): with the default
 *           chassis the back corners swing 123.1 mm from the axle, so in
 *           170 mm cells a 90 deg turn sweeps the back cells before and
 *           after and the diagonal cell between them), and holds those cells
 *           until it has finished: no robot enters them meanwhile. A 180 deg
 *           turn goes the way whose cells are free; a blocked turn waits
 *           (within WAIT_LIMIT_S);
 *   ORIENT  team A turns toward the edge, team B toward the corner;
 *   Before every F the camera must see the robot within TRIM_DEG of the
 *           move's direction, else it is trimmed (aligned(): L R); two robots
 *           side by side in 170 mm cells have 20 mm to spare each, which
 *           paper 003's turn error N(0, 3 deg) uses up in a few cells;
 *   PUSH_A  team A's two robots get F together, one row per push, until the
 *           camera shows the object in the edge row;
 *   PUSH_B  team B gets F until the camera shows the object at the corner;
 *   DONE, or FAILED with the cause on stderr (the run then fails: c->failed).
 * Commands are appended to the robot's task list in the command center's
 * copy of the scenario and go out through cc_feed() (cc_tasks.c).
 */
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <string.h>

#include "cc.h"
#include "err.h"
#include "grid.h"

#define PUSH_SPARE 1   /* pushes beyond the planned number before the phase fails */
#define TRIM_DEG 1.5   /* a robot more than this off its grid direction is trimmed before an F [deg] */
#define MAX_TRIMS 4    /* trims (L R pairs) before one F at most */
#define WAIT_LIMIT_S 30.0   /* a robot kept out of its next cell this long fails the Drill [sim s] */

static void fail(cc_t *c, double now_s, const char *fmt, ...) __attribute__((format(printf, 3, 4)));
static void fail(cc_t *c, double now_s, const char *fmt, ...)
{
    char why[200];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(why, sizeof why, fmt, ap);
    va_end(ap);
    fprintf(stderr, "drill: failed at %.2f s: %s\n", now_s, why);
    c->drill.phase = CC_DRILL_FAILED;
    c->failed = 1;
}

void cc_drill_object_seen(cc_t *c, const cc_cam_t *p)
{
    cc_drill_t *d = &c->drill;
    if (d->have_obj_new && d->obj_new.utime >= p->utime)
        return;
    d->obj_old = d->obj_new;
    d->have_obj_old = d->have_obj_new;
    d->obj_new = *p;
    d->have_obj_new = 1;
}

/* The object's newest settled camera pose (published before this tick), or NULL. */
static const cc_cam_t *object_pose(const cc_t *c)
{
    const cc_drill_t *d = &c->drill;
    if (d->have_obj_new && d->obj_new.publish_utime < c->utime)
        return &d->obj_new;
    return d->have_obj_old && d->obj_old.publish_utime < c->utime ? &d->obj_old : NULL;
}

/* The object's left cell (it lies along the rows on col, col + 1) from its marker centre. */
static gridplan_cell_t object_cell(const cc_t *c, const cc_cam_t *o)
{
    const scn_grid_t *g = &c->scn.grid;
    double xc = (o->x_mm - g->origin_x_mm) / g->cell_mm, yc = (o->y_mm - g->origin_y_mm) / g->cell_mm;
    return (gridplan_cell_t){ (int8_t)floor(xc - 0.5), (int8_t)floor(yc) };
}

/* Grid heading (GRID_N..GRID_W) nearest a world angle. */
static uint8_t heading_of(double theta_rad)
{
    long k = lround(theta_rad / (M_PI / 2));   /* 1 N, 0 E, -1 S, +-2 W */
    return (uint8_t)(((1 - k) % 4 + 4) % 4);
}

/* Robot i has finished every command; d->idle_since[i] is when it was first seen so. */
static int idle(cc_t *c, int i)
{
    const cc_robot_t *r = &c->robots[i];
    int now = cc_robot_done(r) && r->st.queued == 0;
    if (!now)
        c->drill.idle_since[i] = 0;
    else if (!c->drill.idle_since[i]) {
        c->drill.idle_since[i] = r->st.utime;
        c->drill.fix_mark[i] = 0;
    }
    return now;
}

/* Idle, a camera frame taken since shows it with its heading, and the
 * robot has applied a position fix from such a frame (so its own estimate,
 * from which it sizes its next F and turn, is the camera's). */
static int settled(cc_t *c, int i)
{
    const cc_robot_t *r = &c->robots[i];
    cc_drill_t *d = &c->drill;
    int64_t since = d->idle_since[i];
    if (!idle(c, i) || !r->have_cam || !r->cam_used.has_heading || r->cam_used.utime <= since ||
        r->last_fix_frame <= since)
        return 0;
    if (!d->fix_mark[i])   /* fixes_sent counts the first fix from a frame after it stopped, or a later one */
        d->fix_mark[i] = r->fixes_sent;
    return r->st.pose_fixes >= d->fix_mark[i];
}

static void send(cc_t *c, int i, char cmd, double now_s)
{
    scn_robot_t *sr = &c->scn.robots[i];
    if (sr->n_tasks >= SCN_MAX_TASKS) {
        fail(c, now_s, "R%02d: more than %d commands", sr->id, SCN_MAX_TASKS);
        return;
    }
    sr->tasks[sr->n_tasks++] = (scn_task_t){ .kind = SCN_TASK_GRID, .value = cmd, .speed_mm_s = 0 };
    c->drill.commands++;
    c->drill.idle_since[i] = 0;
}

static gridplan_cell_t cam_cell(const cc_t *c, int i);
static int same(gridplan_cell_t a, gridplan_cell_t b) { return a.col == b.col && a.row == b.row; }
static const char *held(const cc_t *c, int i, gridplan_cell_t x, char *why, size_t n);

/* Robot i now holds cells[0..n-1] (beyond its camera cell and back) until it is idle again. */
static void claim(cc_t *c, int i, const gridplan_cell_t *cells, int n)
{
    memcpy(c->drill.claim[i], cells, (size_t)n * sizeof *cells);
    c->drill.n_claim[i] = n;
}

/* Why robot i, in its camera cell facing h0, may not turn in place by
 * quarters (griddrill_turn_sweep()) now (into why), or NULL: a cell the
 * turn sweeps is held by another robot (held()). cells, n: the swept cells. */
static const char *sweep_held(const cc_t *c, int i, uint8_t h0, int quarters, gridplan_cell_t cells[GRIDDRILL_SWEEP_MAX],
                              int *n, char *why, size_t len)
{
    char what[80];
    *n = griddrill_turn_sweep(cam_cell(c, i), h0, quarters, c->drill.back_reach_mm, c->drill.front_reach_mm,
                              c->scn.grid.cell_mm, cells);
    if (*n < 0) {
        snprintf(why, len, "no sweep rule for its footprint");
        return why;
    }
    for (int k = 0; k < *n; k++)
        if (held(c, i, cells[k], what, sizeof what)) {
            snprintf(why, len, "its turn sweeps (%d, %d): %s", cells[k].col, cells[k].row, what);
            return why;
        }
    return NULL;
}

/* The turns (R, L, or R R / L L) that bring robot i from its camera
 * heading to heading h, sent if every cell they sweep is free (180 deg: R R,
 * else L L), the cells claimed; NULL, or why the turn waits (into why). */
static const char *turn_to(cc_t *c, int i, uint8_t h, double now_s, char *why, size_t len)
{
    uint8_t h0 = heading_of(c->robots[i].cam_used.theta_rad);
    int diff = (h - h0 + 4) % 4, n;
    gridplan_cell_t cells[GRIDDRILL_SWEEP_MAX];
    if (diff == 0)
        return NULL;
    int q = diff == 3 ? -1 : diff;
    if (sweep_held(c, i, h0, q, cells, &n, why, len) && (diff != 2 || sweep_held(c, i, h0, q = -2, cells, &n, why, len)))
        return why;
    for (int k = 0; k < (q < 0 ? -q : q); k++)
        send(c, i, q < 0 ? 'L' : 'R', now_s);
    claim(c, i, cells, n);
    return NULL;
}

/* 1 if the camera sees robot i within TRIM_DEG of grid heading h; else, at
 * most MAX_TRIMS times per F, it turns away and back: each turn ends on the
 * grid direction of the robot's estimate, which the camera's fix has just
 * corrected, so the pair leaves only the last turn's own error. The pair
 * sweeps one quarter turn's cells twice (griddrill_turn_sweep(): L first
 * sweeps the back and the right, R first the back and the left): L R if
 * those cells are free, else R L, else no trim (the F goes as it is). */
static int aligned(cc_t *c, int i, uint8_t h, double now_s)
{
    cc_drill_t *d = &c->drill;
    double err = c->robots[i].cam_used.theta_rad - (M_PI / 2 - h * (M_PI / 2));
    err = fabs(atan2(sin(err), cos(err))) * 180 / M_PI;
    if (err <= TRIM_DEG || d->trims_now[i] >= MAX_TRIMS)
        return 1;
    char why[120];
    gridplan_cell_t cells[GRIDDRILL_SWEEP_MAX];
    int n, q = -1;
    if (sweep_held(c, i, h, q, cells, &n, why, sizeof why) && sweep_held(c, i, h, q = 1, cells, &n, why, sizeof why))
        return 1;
    send(c, i, q < 0 ? 'L' : 'R', now_s);
    send(c, i, q < 0 ? 'R' : 'L', now_s);
    claim(c, i, cells, n);
    d->trims_now[i]++;
    d->trims++;
    return 0;
}

/* The cell behind robot b by the camera (its back reaches 112.5 mm behind
 * the axle with the default chassis, 27.5 mm into that cell). */
static gridplan_cell_t behind(const cc_t *c, int b)
{
    gridplan_cell_t at = { (int8_t)c->robots[b].cam_used.col, (int8_t)c->robots[b].cam_used.row };
    return gridplan_next(at, (uint8_t)((heading_of(c->robots[b].cam_used.theta_rad) + 2) % 4));
}

/* Why cell x is held by a robot other than i (into why), or NULL: the
 * camera sees a robot in it or a robot's back reaching into it, or a busy
 * robot claimed it (it drives into it, or sweeps it turning). */
static const char *held(const cc_t *c, int i, gridplan_cell_t x, char *why, size_t n)
{
    const cc_drill_t *d = &c->drill;
    for (int b = 0; b < GRIDDRILL_ROBOTS; b++) {
        const cc_robot_t *r = &c->robots[b];
        if (b == i)
            continue;
        int busy = !(cc_robot_done(r) && r->st.queued == 0), claimed = 0;
        for (int k = 0; busy && k < d->n_claim[b]; k++)
            claimed |= same(d->claim[b][k], x);
        if (r->have_cam && same(cam_cell(c, b), x))
            snprintf(why, n, "R%02d is in it", c->scn.robots[b].id);
        else if (r->have_cam && r->cam_used.has_heading && same(behind(c, b), x))
            snprintf(why, n, "R%02d's back reaches into it", c->scn.robots[b].id);
        else if (claimed)
            snprintf(why, n, "R%02d drives into it or sweeps it turning", c->scn.robots[b].id);
        else
            continue;
        return why;
    }
    return NULL;
}

/* Why robot i may not enter cell x at plan step j yet (into why), or NULL:
 * the cell is held (held()), or a robot planned to hold it before step j
 * has not arrived at a later step. */
static const char *blocked(const cc_t *c, int i, int j, gridplan_cell_t x, char *why, size_t n)
{
    const cc_drill_t *d = &c->drill;
    if (held(c, i, x, why, n))
        return why;
    for (int b = 0; b < GRIDDRILL_ROBOTS; b++)
        for (int k = 0; b != i && k < j; k++)
            if (same(d->plan.path[b][k], x) && d->at[b] < k + 1) {
                snprintf(why, n, "R%02d, planned there before, has not moved on", c->scn.robots[b].id);
                return why;
            }
    return NULL;
}

static gridplan_cell_t cam_cell(const cc_t *c, int i)
{
    return (gridplan_cell_t){ (int8_t)c->robots[i].cam_used.col, (int8_t)c->robots[i].cam_used.row };
}

static void plan(cc_t *c, double now_s)
{
    cc_drill_t *d = &c->drill;
    const cc_cam_t *o = object_pose(c);
    gridplan_cell_t start[GRIDDRILL_ROBOTS];
    for (int i = 0; i < GRIDDRILL_ROBOTS; i++)
        if (!settled(c, i) || !o)
            return;
    for (int i = 0; i < GRIDDRILL_ROBOTS; i++)
        start[i] = cam_cell(c, i);
    gridplan_cell_t swept[GRIDDRILL_SWEEP_MAX];
    scenario_turn_reach(&c->scn, &d->back_reach_mm, &d->front_reach_mm);
    if (griddrill_turn_sweep(start[0], GRID_N, 1, d->back_reach_mm, d->front_reach_mm, c->scn.grid.cell_mm, swept) < 0) {
        fail(c, now_s, "the robot's front reaches %.1f mm from the axle, over half a %.0f mm cell: no rule for its turns",
             d->front_reach_mm, c->scn.grid.cell_mm);
        return;
    }
    const scn_camera_t *k = &c->scn.camera;
    gridplan_cell_t ref = { (int8_t)k->ref_col, (int8_t)k->ref_row }, obj = object_cell(c, o);
    const scn_grid_t *g = &c->scn.grid;
    if (griddrill_roles(g->cols, g->rows, obj, ref, start, &d->d)) {
        fail(c, now_s, "no Drill for the object at (%d..%d, %d) and robots at (%d, %d) (%d, %d) (%d, %d)", obj.col,
             obj.col + 1, obj.row, start[0].col, start[0].row, start[1].col, start[1].row, start[2].col,
             start[2].row);
        return;
    }
    /* both planners, for the record; the scenario's runs */
    int other = c->scn.drill.planner == SCN_DRILL_MULTI ? GRIDDRILL_D1 : GRIDDRILL_MULTI;
    int rc_other = griddrill_plan(g->cols, g->rows, ref, start, &d->d, other, &d->plan);
    int len_other = rc_other ? -1 : d->plan.len - 1;
    int rc = griddrill_plan(g->cols, g->rows, ref, start, &d->d,
                            c->scn.drill.planner == SCN_DRILL_MULTI ? GRIDDRILL_MULTI : GRIDDRILL_D1, &d->plan);
    const char *name = c->scn.drill.planner == SCN_DRILL_MULTI ? "multi" : "d1";
    fprintf(stderr, "drill: object (%d..%d, %d) -> (%d..%d, %d); team A R%02d -> (%d, %d), R%02d -> (%d, %d); "
            "team B R%02d -> (%d, %d); pushes %d + %d\n", obj.col, obj.col + 1, obj.row, d->d.corner_col,
            d->d.corner_col + 1, d->d.edge_row, c->scn.robots[d->d.robot_of_role[0]].id,
            d->d.cell[d->d.robot_of_role[0]].col, d->d.cell[d->d.robot_of_role[0]].row,
            c->scn.robots[d->d.robot_of_role[1]].id, d->d.cell[d->d.robot_of_role[1]].col,
            d->d.cell[d->d.robot_of_role[1]].row, c->scn.robots[d->d.robot_of_role[2]].id,
            d->d.cell[d->d.robot_of_role[2]].col, d->d.cell[d->d.robot_of_role[2]].row, d->d.pushes_a,
            d->d.pushes_b);
    for (int i = 0; i < GRIDDRILL_ROBOTS; i++)
        fprintf(stderr, "drill: R%02d d1_moves %d bfs_moves %d\n", c->scn.robots[i].id,
                d->d.d1_len[i] > 0 ? d->d.d1_len[i] - 1 : -1, d->d.bfs_len[i] > 0 ? d->d.bfs_len[i] - 1 : -1);
    fprintf(stderr, "drill: planner %s makespan %d steps; %s makespan %d steps\n", name, rc ? -1 : d->plan.len - 1,
            other == GRIDDRILL_MULTI ? "multi" : "d1", len_other);
    if (rc) {
        fail(c, now_s, "the %s planner found no plan to the role cells (error %d)", name, rc);
        return;
    }
    memset(d->at, 0, sizeof d->at);
    memset(d->moving_to, 0, sizeof d->moving_to);
    d->t_start_s = now_s;
    d->phase = CC_DRILL_PLACE;
}

/* Robot i waits for cell x of its step j (j = the plan's length: for its
 * turn toward the push) because of why: said once per step; the Drill
 * fails after WAIT_LIMIT_S. */
static void wait_for(cc_t *c, int i, int j, gridplan_cell_t x, const char *why, double now_s)
{
    cc_drill_t *d = &c->drill;
    if (d->waiting[i] != j) {   /* once per step */
        fprintf(stderr, "drill: R%02d waits at %.2f s: cell (%d, %d) is not free yet: %s\n", c->scn.robots[i].id,
                now_s, x.col, x.row, why);
        d->wait_since_s[i] = now_s;
    }
    d->waiting[i] = j;
    if (now_s - d->wait_since_s[i] > WAIT_LIMIT_S)
        fail(c, now_s, "R%02d waited %.0f s for cell (%d, %d): %s", c->scn.robots[i].id, WAIT_LIMIT_S, x.col, x.row,
             why);
}

/* One plan step for robot i; 1 if it is at the end of its plan. */
static int place(cc_t *c, int i, double now_s)
{
    cc_drill_t *d = &c->drill;
    if (!idle(c, i))
        return 0;
    d->at[i] = d->moving_to[i];
    if (!settled(c, i))
        return 0;
    gridplan_cell_t here = d->plan.path[i][d->at[i]];
    if (!same(cam_cell(c, i), here)) {
        fail(c, now_s, "R%02d is in cell (%d, %d) by the camera, its plan says (%d, %d)", c->scn.robots[i].id,
             c->robots[i].cam_used.col, c->robots[i].cam_used.row, here.col, here.row);
        return 0;
    }
    int j = d->at[i] + 1;
    while (j < d->plan.len && same(d->plan.path[i][j], here))
        j++;
    if (j >= d->plan.len)
        return 1;
    char why[160];
    gridplan_cell_t next = d->plan.path[i][j];
    if (blocked(c, i, j, next, why, sizeof why)) {
        wait_for(c, i, j, next, why, now_s);
        return 0;
    }
    uint8_t h = (uint8_t)gridplan_heading(here, next);
    if (heading_of(c->robots[i].cam_used.theta_rad) != h) {   /* the turn first, the F once settled again */
        if (turn_to(c, i, h, now_s, why, sizeof why))
            wait_for(c, i, j, next, why, now_s);
        return 0;
    }
    if (!aligned(c, i, h, now_s))
        return 0;
    send(c, i, 'F', now_s);
    claim(c, i, &next, 1);
    d->trims_now[i] = 0;
    d->moving_to[i] = j;
    return 0;
}

/* Robots of team (roles lo..hi) settled and the object seen since: push once more, or the phase is over. */
static void push(cc_t *c, int lo, int hi, int planned, int next_phase, double now_s)
{
    cc_drill_t *d = &c->drill;
    const cc_cam_t *o = object_pose(c);
    int64_t since = 0;
    for (int k = lo; k <= hi; k++) {
        int i = d->d.robot_of_role[k];
        if (!settled(c, i))
            return;
        since = d->idle_since[i] > since ? d->idle_since[i] : since;
    }
    if (!o || o->utime <= since)
        return;
    gridplan_cell_t oc = object_cell(c, o);
    int arrived = next_phase == CC_DRILL_PUSH_B ? oc.row == d->d.edge_row : oc.col == d->d.corner_col;
    if (arrived) {
        fprintf(stderr, "drill: phase %s done at %.2f s after %d pushes: object at (%d..%d, %d)\n",
                next_phase == CC_DRILL_PUSH_B ? "1 (team A to the edge)" : "2 (team B to the corner)", now_s,
                d->pushes, oc.col, oc.col + 1, oc.row);
        d->pushes = 0;
        d->phase = next_phase;
        return;
    }
    if (d->pushes >= planned + PUSH_SPARE) {
        fail(c, now_s, "the object is at (%d..%d, %d) after %d pushes (%d planned)", oc.col, oc.col + 1, oc.row,
             d->pushes, planned);
        return;
    }
    int ready = 1;
    for (int k = lo; k <= hi; k++)   /* each pusher along its push direction, within TRIM_DEG */
        ready &= aligned(c, d->d.robot_of_role[k], k == GRIDDRILL_B ? d->d.push_b : d->d.push_a, now_s);
    if (!ready)
        return;
    for (int k = lo; k <= hi; k++) {   /* team A's robots together */
        int i = d->d.robot_of_role[k];
        uint8_t h = k == GRIDDRILL_B ? d->d.push_b : d->d.push_a;
        gridplan_cell_t at = { (int8_t)c->robots[i].cam_used.col, (int8_t)c->robots[i].cam_used.row };
        gridplan_cell_t next = gridplan_next(at, h);
        send(c, i, 'F', now_s);
        claim(c, i, &next, 1);
        d->trims_now[i] = 0;
    }
    d->pushes++;
}

int cc_drill_step(cc_t *c, double now_s)
{
    cc_drill_t *d = &c->drill;
    /* A robot that refuses a command of the Drill (only the Drill commands it) fails it: sent
     * again, the command would be refused again at every status, the Drill stuck until the
     * run's end (seen with paper 003's camera method: an F off the grid by the robot's own,
     * camera-fixed pose) */
    for (int i = 0; i < GRIDDRILL_ROBOTS && d->phase != CC_DRILL_DONE && d->phase != CC_DRILL_FAILED; i++) {
        const cc_robot_t *r = &c->robots[i];
        if (r->have_status && r->st.rejected > 0)
            fail(c, now_s, "R%02d refused a command (error %d%s)", c->scn.robots[i].id, r->st.last_error,
                 r->st.last_error == ERR_RANGE ? ": outside what it can do, e.g. an F off the grid by its own pose" : "");
    }
    switch (d->phase) {
    case CC_DRILL_WAIT:
        plan(c, now_s);
        break;
    case CC_DRILL_PLACE: {
        int placed = 0;
        for (int i = 0; i < GRIDDRILL_ROBOTS && d->phase == CC_DRILL_PLACE; i++)
            placed += place(c, i, now_s);
        if (placed == GRIDDRILL_ROBOTS) {
            fprintf(stderr, "drill: placed at %.2f s (%.2f s after planning)\n", now_s, now_s - d->t_start_s);
            d->phase = CC_DRILL_ORIENT;
        }
        break;
    }
    case CC_DRILL_ORIENT: {
        int ready = 0;
        for (int k = 0; k < GRIDDRILL_ROBOTS; k++) {
            int i = d->d.robot_of_role[k];
            uint8_t want = k == GRIDDRILL_B ? d->d.push_b : d->d.push_a;
            if (!settled(c, i))
                continue;
            char why[160];
            if (heading_of(c->robots[i].cam_used.theta_rad) == want)
                ready++;
            else if (turn_to(c, i, want, now_s, why, sizeof why))
                wait_for(c, i, d->plan.len, cam_cell(c, i), why, now_s);
        }
        if (ready == GRIDDRILL_ROBOTS)
            d->phase = CC_DRILL_PUSH_A;
        break;
    }
    case CC_DRILL_PUSH_A:
        push(c, GRIDDRILL_A0, GRIDDRILL_A1, d->d.pushes_a, CC_DRILL_PUSH_B, now_s);
        break;
    case CC_DRILL_PUSH_B:
        push(c, GRIDDRILL_B, GRIDDRILL_B, d->d.pushes_b, CC_DRILL_DONE, now_s);
        if (d->phase == CC_DRILL_DONE)
            fprintf(stderr, "drill: done at %.2f s: %ld commands (%ld heading trims), makespan %.2f s from planning\n",
                    now_s, d->commands, d->trims, now_s - d->t_start_s);
        break;
    default:
        break;
    }
    for (int i = 0; i < c->scn.n_robots; i++)   /* what was just appended goes out now */
        cc_feed(c, &c->robots[i], now_s);
    return d->phase == CC_DRILL_DONE || d->phase == CC_DRILL_FAILED;
}
