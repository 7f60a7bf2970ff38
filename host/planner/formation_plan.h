/* formation_plan: the command center's formation decisions (paper 000's
 * upper computer, A9) from a scenario's formation section, and the
 * FORMATION_CMD message that carries them (lcmtypes/formation_cmd_t.lcm).
 *
 * The plan starts in the section's start shape. It decides only from what
 * the command center hears (the followers' reported estimates), never
 * from ground truth:
 *   -> COLUMN once any follower's estimate is within switch.column_within_mm
 *      of an obstacle of kind wall (the narrow road), from the start shape;
 *   -> WEDGE once, in the column, the last slot's robot reports y below
 *      switch.wedge_below_y_mm ("almost passes" the road).
 * Each change numbers a new command (seq from 1, so a robot can tell a new
 * decision from a repeat). Built-in shapes come from formation_make()
 * (firmware/core/formation.h), a custom start from the section's offsets
 * with the chain net; the robot takes offsets and nets as sent.
 *
 * Plain data, caller-allocated; the scenario must outlive the plan.
 */
#ifndef FORMATION_PLAN_H
#define FORMATION_PLAN_H

#include <stdint.h>

#include "ftb_formation_cmd_t.h"
#include "scenario.h"

typedef struct {
    const scenario_t *scn;   /* not owned */
    int formation;           /* FORMATION_* in force */
    int16_t seq;             /* of the command in force, from 1 */
} formation_plan_t;

/* Start in the section's start shape (seq 1). 0, or -1 if the scenario has
 * no formation section. */
int formation_plan_init(formation_plan_t *p, const scenario_t *s);

/* The followers' reported estimates by slot [mm, world]; valid[i] = 0 for
 * a slot not heard yet. Returns 1 if the formation changed (a new seq). */
int formation_plan_update(formation_plan_t *p, const double *x_mm, const double *y_mm, const int *valid);

/* The command in force, stamped utime [us]. 0, or -1 if a custom shape
 * does not fit the message (cannot happen for a loaded scenario). */
int formation_plan_command(const formation_plan_t *p, int64_t utime, ftb_formation_cmd_t *out);

#endif
