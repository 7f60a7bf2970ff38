/* confirm: the verdict from the truth, task by task.
 *
 * A status saying "tasks_done: 8" is a claim; the truth says whether the
 * robot did them. For every robot with the scenario's tasks (goal tasks,
 * not the Drill, whose command center plans the tasks), after each tick's
 * physics:
 *   - the next task j of the robot's list is confirmed once its true pose
 *     is within the scenario's limits (end_error_mm, end_error_deg) of the
 *     commanded pose after task j (the start pose with tasks 1..j applied,
 *     scenario_commanded_after()), and, for a straight task, the axle
 *     centre has driven at least |length| - end_error_mm since task j-1
 *     was confirmed. Tasks are confirmed in order, so each corner of a
 *     square must be visited, and a robot that never moved confirms
 *     nothing even where its list ends where it starts.
 *   - a status claiming more tasks done than are confirmed is a claim the
 *     truth does not back (yet); the first such claim is kept with its
 *     time, the commanded pose after that task and the true pose then, and
 *     dropped again once the truth confirms that task.
 * The verdict (confirm_check()) needs every task confirmed, and names the
 * robot, the task and both poses of a claim still not backed at the end.
 * Tasks appended at run time (TASK_REQUEST) are beyond the scenario's
 * list: statuses may count them, only the scenario's are confirmed.
 *
 * State in a caller-allocated confirm_t; no allocation.
 */
#ifndef CONFIRM_H
#define CONFIRM_H

#include "physics.h"
#include "scenario.h"
#include "validator.h"

typedef struct {
    int have;
    int task;                    /* 1-based */
    double t_s;
    double want[3];              /* commanded pose after the task: x, y [mm], theta [rad] */
    double truth[3];             /* the true pose when it was claimed */
} confirm_claim_t;

typedef struct {
    const scenario_t *scn;       /* not owned */
    int enabled;                 /* goal tasks and not the Drill */
    int confirmed[SCN_MAX_ROBOTS];           /* tasks the truth has carried out, in order */
    double driven_mm[SCN_MAX_ROBOTS];        /* true path since the last confirmed task */
    double last_xy[SCN_MAX_ROBOTS][2];
    double target[SCN_MAX_ROBOTS][3];        /* commanded pose after task confirmed + 1 */
    confirm_claim_t claim[SCN_MAX_ROBOTS];   /* the first claim not backed, if any */
} confirm_t;

void confirm_init(confirm_t *c, const scenario_t *s, const phys_world_t *w);

/* After the physics of a tick ending at t_s [s]. */
void confirm_after_tick(confirm_t *c, const phys_world_t *w);

/* Robot index i reports tasks_done at t_s [s] (the physics state now is
 * the one its status was computed from). Returns 1 if the truth backs the
 * claim, 0 if not (kept for the verdict). */
int confirm_claim(confirm_t *c, const phys_world_t *w, int i, int tasks_done, double t_s);

/* Tasks of robot index i confirmed so far. */
static inline int confirm_count(const confirm_t *c, int i) { return c->confirmed[i]; }

/* A failure for every robot with a claim the truth does not back at the
 * end, naming the robot, the task and both poses (a robot that claims
 * fewer tasks than it has is the verdict's "reports n/m" already). */
void confirm_check(const confirm_t *c, val_failures_t *f);

#endif
