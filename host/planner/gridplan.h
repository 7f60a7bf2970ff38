/* gridplan: paths on paper 003's cell grid, for the command center (the PC
 * is the master in paper 003; the robots only run F/L/R/S commands).
 *
 * Three planners over the same grid, so their paths can be compared:
 *  - gridplan_trace(): paper 003's path tracing (D1 of docs/paper003.md):
 *    length-first / breadth-first switching with over-take, the authors'
 *    adaptation of Soukup's fast maze router. Greedy: it may fail, or take
 *    a longer way, where a path exists.
 *  - gridplan_bfs(): a shortest 4-connected path (breadth-first search),
 *    the optimal single-robot reference.
 *  - gridplan_multi(): prioritised planning with a space-time reservation
 *    table for several robots at once: one robot per cell at every step,
 *    and never a robot entering a cell another one occupied in the step
 *    before (so a late robot cannot be run into), nor swapping.
 * gridplan_commands() turns a cell path into F/L/R/S commands (paper 003,
 * section 3.1 of docs/paper003.md).
 *
 * Frame: the testbed's grid (firmware/core/grid.h): col grows with +x,
 * row with +y; headings GRID_N (+y), GRID_E, GRID_S, GRID_W. Paper 003
 * counts rows from the top of the camera image: its row r is our
 * rows - 1 - r.
 *
 * Memory: no heap. Grids are at most GRIDPLAN_MAX_COLS x GRIDPLAN_MAX_ROWS;
 * paths are caller-allocated arrays of gridplan_cell_t. gridplan_multi()
 * keeps its reservation table and search scratch in the caller's
 * gridplan_multi_t (about 66 KB: allocate it statically or on the heap).
 */
#ifndef GRIDPLAN_H
#define GRIDPLAN_H

#include <stdint.h>

#define GRIDPLAN_MAX_COLS   16
#define GRIDPLAN_MAX_ROWS   16
#define GRIDPLAN_MAX_CELLS  (GRIDPLAN_MAX_COLS * GRIDPLAN_MAX_ROWS)
#define GRIDPLAN_MAX_ROBOTS 8
#define GRIDPLAN_HORIZON    128   /* steps gridplan_multi() plans ahead, at most */

typedef struct {
    int8_t col, row;
} gridplan_cell_t;

/* The grid and its static obstacles ("restricted set": other robots'
 * cells, the object's, the reference marker's). */
typedef struct {
    uint8_t cols, rows;                       /* 1..GRIDPLAN_MAX_* */
    uint8_t blocked[GRIDPLAN_MAX_ROWS][GRIDPLAN_MAX_COLS];   /* 1 = restricted */
} gridplan_map_t;

/* An empty cols x rows map; 0, or ERR_RANGE if too large. */
int gridplan_map_init(gridplan_map_t *m, int cols, int rows);
/* 1 if (col, row) is inside the map and not restricted. */
int gridplan_free(const gridplan_map_t *m, int col, int row);

/* Paper 003's D1 from src to dst. Writes the cells (src first, dst last)
 * into path (max_len cells) and returns their number, or ERR_RANGE if src
 * or dst is not free, ERR_FULL if max_len is too small, ERR_NOPATH if the
 * tracing gives up (it is greedy: see gridplan_bfs()). */
int gridplan_trace(const gridplan_map_t *m, gridplan_cell_t src, gridplan_cell_t dst,
                   gridplan_cell_t *path, int max_len);

/* A shortest path src..dst; returns its cell count, or ERR_RANGE / ERR_FULL
 * as above, or ERR_NOPATH if no path exists. Ties broken in the fixed order
 * +col, -col, +row, -row, so the result is deterministic. */
int gridplan_bfs(const gridplan_map_t *m, gridplan_cell_t src, gridplan_cell_t dst,
                 gridplan_cell_t *path, int max_len);

/* Several robots: starts and goals in, per robot a timed path out, where
 * path[i][t] is robot i's cell at step t (one step = one F, or a wait;
 * turns are taken inside a step) for t = 0..len-1, and the robot stays at
 * its goal after len-1. */
typedef struct {
    int n;                                        /* robots */
    int len;                                      /* steps of the plan (the longest path) */
    gridplan_cell_t path[GRIDPLAN_MAX_ROBOTS][GRIDPLAN_HORIZON];
    int path_len[GRIDPLAN_MAX_ROBOTS];            /* steps until robot i is at its goal, + 1 */
    int order[GRIDPLAN_MAX_ROBOTS];               /* priority order that succeeded */
    /* the reservation table, scratch: who holds a cell at a step (0 = nobody) */
    uint8_t held[GRIDPLAN_HORIZON][GRIDPLAN_MAX_ROWS][GRIDPLAN_MAX_COLS];
    /* scratch of the space-time search: the move that reached (t, cell), 0xff = not reached */
    uint8_t from[GRIDPLAN_HORIZON][GRIDPLAN_MAX_ROWS][GRIDPLAN_MAX_COLS];
} gridplan_multi_t;

/* Plan n robots from start[] to goal[] on m (whose restricted cells stay
 * restricted; robots' own cells must not be marked in m). Tries priority
 * orders (robot index order first, then every other order for n <= 5, or
 * n*n rotations otherwise) until every robot has a path. 0, or ERR_RANGE
 * for bad input (a start or goal not free, two equal starts or goals),
 * ERR_NOPATH if no order works within GRIDPLAN_HORIZON steps. */
int gridplan_multi(const gridplan_map_t *m, int n, const gridplan_cell_t start[],
                   const gridplan_cell_t goal[], gridplan_multi_t *out);

/* 1 if the plan keeps one robot per cell at every step, no robot enters a
 * cell another held in the step before, and every step is a wait or one
 * 4-connected move; 0 otherwise (the validator of the plan). */
int gridplan_multi_valid(const gridplan_multi_t *p);

/* F/L/R/S commands for a robot that starts at path[0] facing heading
 * (GRID_N..GRID_W of grid.h) and follows path[0..len-1]: per step the turn
 * (L, R, or R R for 180 deg), then F; a repeated cell (a wait) gives S;
 * the list ends with S. Writes at most max_cmds letters into cmds (no
 * terminator) and returns their number, or ERR_RANGE for a step that is
 * not 4-connected, ERR_FULL if max_cmds is too small. *end_heading gets
 * the final heading (may be NULL). */
int gridplan_commands(const gridplan_cell_t *path, int len, uint8_t heading, char *cmds,
                      int max_cmds, uint8_t *end_heading);

/* Heading of the move a -> b (4-connected), or -1. */
int gridplan_heading(gridplan_cell_t a, gridplan_cell_t b);

/* The cell next to at in heading (GRID_N row + 1, GRID_E col + 1, GRID_S
 * row - 1, GRID_W col - 1; heading taken mod 4); it may lie off the grid. */
gridplan_cell_t gridplan_next(gridplan_cell_t at, uint8_t heading);

#endif
