/* griddrill: paper 003's team split and "The Drill" (D2 of docs/paper003.md)
 * for three robots and a 1 x 2 object lying along the rows, on the
 * testbed's grid (row grows with +y; paper 003's top edge, its row 0, is
 * our row rows - 1).
 *
 * Rules (paper, with the placements docs/paper003.md gives):
 *  - goal edge: the nearer of the top (row rows-1) and bottom (row 0) rows,
 *    a tie to the top; goal corner: the nearer end of that row, a tie to
 *    column 0;
 *  - team A (2 robots) behind the object, away from the edge, one behind
 *    each of its cells, pushes it to the edge; team B (1 robot) in the edge
 *    row beside where the object arrives, on the far side from the corner,
 *    pushes it along the edge into the corner;
 *  - roles by the least total Manhattan distance (3 choices of team B, then
 *    2 orders in team A; ties to the first in that order);
 *  - paths: D1 (gridplan_trace) robot by robot in increasing distance, the
 *    object, the reference cell and the other robots' cells restricted (the
 *    robots already placed at their role cells), executed one after the
 *    other (a timed plan in which one robot moves at a time); or, to
 *    compare, gridplan_multi() for all three at once.
 * No heap; the plan lives in the caller's gridplan_multi_t.
 */
#ifndef GRIDDRILL_H
#define GRIDDRILL_H

#include "gridplan.h"

#define GRIDDRILL_ROBOTS 3
enum { GRIDDRILL_A0 = 0, GRIDDRILL_A1 = 1, GRIDDRILL_B = 2 };   /* roles: A behind the object's left
                                                                   and right cell, B along the edge */
enum { GRIDDRILL_D1 = 0, GRIDDRILL_MULTI = 1 };                 /* planners */

typedef struct {
    gridplan_cell_t object;        /* the object's left cell (it also covers col + 1) */
    int edge_row, corner_col;      /* the goal: the object on (corner_col .. + 1, edge_row) */
    uint8_t push_a, push_b;        /* headings of the two pushes (GRID_N/GRID_S, GRID_W/GRID_E) */
    int pushes_a, pushes_b;        /* F commands of phase 1 (team A) and phase 2 (team B) */
    int robot_of_role[GRIDDRILL_ROBOTS];     /* robot index (into the caller's arrays) per role */
    gridplan_cell_t cell[GRIDDRILL_ROBOTS];  /* role cells, by robot index */
    int d1_len[GRIDDRILL_ROBOTS];  /* D1 path cells per robot (with its start), -1 = D1 failed */
    int bfs_len[GRIDDRILL_ROBOTS]; /* shortest path cells in the same restricted set, -1 = none */
} griddrill_t;

/* Goal, roles and role cells for robots at start[] (their cells) and the
 * object with its left cell at object, on a cols x rows grid with the
 * reference marker's cell ref (restricted). 0, or ERR_RANGE if the object
 * or a role cell does not fit on the grid, or a robot stands on the object. */
int griddrill_roles(int cols, int rows, gridplan_cell_t object, gridplan_cell_t ref,
                    const gridplan_cell_t start[GRIDDRILL_ROBOTS], griddrill_t *d);

/* The timed plan to the role cells with planner GRIDDRILL_D1 or
 * GRIDDRILL_MULTI into plan (path[i][t] for robot index i, every t below
 * plan->len filled); also fills
 * d->d1_len and d->bfs_len. 0, or ERR_NOPATH (D1 gave up for a robot, or
 * the multi-robot planner found no plan), ERR_RANGE for bad input. */
int griddrill_plan(int cols, int rows, gridplan_cell_t ref, const gridplan_cell_t start[GRIDDRILL_ROBOTS],
                   griddrill_t *d, int planner, gridplan_multi_t *plan);

/* The cells a robot's body sweeps while it turns in place at cell at from
 * heading (GRID_N..GRID_W) by quarters quarter turns (+1 R, -1 L, +2 R R,
 * -2 L L), the axle on the cell's centre; into out (own cell not listed:
 * back cell at the start, then per quarter the diagonal cell and the next
 * back cell), returns their number, or ERR_RANGE (quarters not +-1 or +-2,
 * a bad heading, or a front reaching over half a cell).
 *
 * Geometry: back_reach_mm is the body's farthest point from the axle behind
 * it (the chassis' back corners: the default chassis, 150 x 100 mm with the
 * axle a quarter length ahead of its centre, reaches 112.5 mm back and
 * 50 mm aside, hypot = 123.1 mm); front_reach_mm the farthest point ahead
 * of the axle (front corners hypot(37.5, 50) = 62.5 mm, wheel boxes
 * hypot(30, 65) = 71.6 mm), which must stay inside the cell (at most
 * cell_mm / 2; 85 mm for 170 mm cells). Turning, each back corner swings
 * through 90 deg per quarter at back_reach_mm, so it points straight at the
 * back cell of the start, of every quarter's end, and at the diagonal cell
 * between two of them:
 *  - a back cell (side neighbour) is swept if back_reach_mm > cell_mm / 2
 *    (123.1 > 85: 38.1 mm deep, more than the 27.5 mm of the back at rest);
 *  - the diagonal cell if back_reach_mm > cell_mm / sqrt(2), the distance
 *    to the cells' shared corner (123.1 > 120.2: 2.9 mm deep);
 *  - the other neighbours are not: a grid-aligned body stays within its
 *    half width (50 mm) of the axis it faces, 35 mm short of the cell edge.
 * So a 90 deg turn sweeps 3 cells (R from N: S, SW, W), a 180 deg turn 5. */
#define GRIDDRILL_SWEEP_MAX 5
int griddrill_turn_sweep(gridplan_cell_t at, uint8_t heading, int quarters, double back_reach_mm,
                         double front_reach_mm, double cell_mm, gridplan_cell_t out[GRIDDRILL_SWEEP_MAX]);

#endif
