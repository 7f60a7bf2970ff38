/* scenario_drill: the optional `drill:` section (paper 003's Drill, issue 16).
 *
 *   drill:
 *     object: drill            the pushable object (objects:) the Drill moves
 *     planner: d1              d1 (paper 003's path tracing, one robot moving
 *                              at a time) or multi (the multi-robot planner)
 *     goal_cell: [0, 6]        the verdict: the object ends with its centre
 *     tolerance_mm: 85         within tolerance_mm (x and y) of the middle of
 *                              goal_cell and the cell after it in +col
 *
 * With a drill the command center plans and sends every robot's F/L/R/S
 * commands itself (host/cc/cc_drill.c), so the robots have no tasks; it needs
 * a grid, exactly 3 robots, and the camera in master mode (the camera is the
 * command center's only position source). The arena then counts a cell
 * conflict (two robots' axle centres in one cell) as a failure and judges
 * the run by the object's end (sim/arena/validator.h).
 */
#ifndef SCENARIO_DRILL_H
#define SCENARIO_DRILL_H

#include "yamlcheck.h"

struct scenario;

enum { SCN_DRILL_D1 = 0, SCN_DRILL_MULTI = 1 };

typedef struct {
    int enabled;
    int object;                 /* index into world.objects */
    int planner;                /* SCN_DRILL_* */
    int goal_col, goal_row;     /* the object's left cell at the end */
    double tolerance_mm;
} scn_drill_t;

#endif
