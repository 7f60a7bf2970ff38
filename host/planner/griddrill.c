/* griddrill: see griddrill.h. */
#include "griddrill.h"

#include <math.h>
#include <stddef.h>
#include <stdlib.h>
#include <string.h>

#include "err.h"
#include "grid.h"

static int manhattan(gridplan_cell_t a, gridplan_cell_t b) { return abs(a.col - b.col) + abs(a.row - b.row); }

static int inside(int cols, int rows, int col, int row) { return col >= 0 && col < cols && row >= 0 && row < rows; }

int griddrill_roles(int cols, int rows, gridplan_cell_t object, gridplan_cell_t ref,
                    const gridplan_cell_t start[GRIDDRILL_ROBOTS], griddrill_t *d)
{
    memset(d, 0, sizeof *d);
    int c = object.col, r = object.row;
    if (!inside(cols, rows, c, r) || !inside(cols, rows, c + 1, r))
        return ERR_RANGE;
    d->object = object;
    int top = rows - 1;
    d->edge_row = top - r <= r ? top : 0;                 /* a tie to the top */
    d->push_a = d->edge_row == top ? GRID_N : GRID_S;
    int behind = d->edge_row == top ? r - 1 : r + 1;
    d->corner_col = c <= cols - 1 - (c + 1) ? 0 : cols - 2;   /* a tie to column 0 */
    d->push_b = d->corner_col == 0 ? GRID_W : GRID_E;
    int b_col = d->corner_col == 0 ? c + 2 : c - 1;
    d->pushes_a = abs(d->edge_row - r);
    d->pushes_b = abs(d->corner_col - c);
    gridplan_cell_t role[GRIDDRILL_ROBOTS] = { { (int8_t)c, (int8_t)behind }, { (int8_t)(c + 1), (int8_t)behind },
                                               { (int8_t)b_col, (int8_t)d->edge_row } };
    for (int k = 0; k < GRIDDRILL_ROBOTS; k++) {
        if (!inside(cols, rows, role[k].col, role[k].row) || (role[k].col == ref.col && role[k].row == ref.row))
            return ERR_RANGE;
        if (start[k].row == r && (start[k].col == c || start[k].col == c + 1))
            return ERR_RANGE;
    }
    int best = -1;
    for (int b = 0; b < GRIDDRILL_ROBOTS; b++)      /* team B first, then the order of team A */
        for (int o = 0; o < 2; o++) {
            int a0 = (b + 1 + o) % 3, a1 = (b + 2 - o) % 3;
            int cost = manhattan(start[a0], role[GRIDDRILL_A0]) + manhattan(start[a1], role[GRIDDRILL_A1]) +
                       manhattan(start[b], role[GRIDDRILL_B]);
            if (best < 0 || cost < best) {
                best = cost;
                d->robot_of_role[GRIDDRILL_A0] = a0;
                d->robot_of_role[GRIDDRILL_A1] = a1;
                d->robot_of_role[GRIDDRILL_B] = b;
            }
        }
    for (int k = 0; k < GRIDDRILL_ROBOTS; k++)
        d->cell[d->robot_of_role[k]] = role[k];
    return 0;
}

/* The map with the object and the reference restricted. */
static void static_map(int cols, int rows, gridplan_cell_t ref, const griddrill_t *d, gridplan_map_t *m)
{
    gridplan_map_init(m, cols, rows);
    m->blocked[d->object.row][d->object.col] = m->blocked[d->object.row][d->object.col + 1] = 1;
    m->blocked[ref.row][ref.col] = 1;
}

int griddrill_plan(int cols, int rows, gridplan_cell_t ref, const gridplan_cell_t start[GRIDDRILL_ROBOTS],
                   griddrill_t *d, int planner, gridplan_multi_t *plan)
{
    gridplan_map_t m;
    static_map(cols, rows, ref, d, &m);
    /* D1 robot by robot in increasing distance, the others' cells restricted
     * (where they are now: the start, or the role cell once placed) */
    int order[GRIDDRILL_ROBOTS] = { 0, 1, 2 };
    for (int i = 1; i < GRIDDRILL_ROBOTS; i++)
        for (int j = i; j > 0 && manhattan(start[order[j]], d->cell[order[j]]) <
                                     manhattan(start[order[j - 1]], d->cell[order[j - 1]]); j--) {
            int t = order[j];
            order[j] = order[j - 1];
            order[j - 1] = t;
        }
    gridplan_cell_t at[GRIDDRILL_ROBOTS], path[GRIDPLAN_HORIZON], scratch[GRIDPLAN_HORIZON];
    memcpy(at, start, sizeof at);
    memset(plan, 0, offsetof(gridplan_multi_t, held));
    plan->n = GRIDDRILL_ROBOTS;
    int t0 = 0, d1_ok = 1;
    for (int k = 0; k < GRIDDRILL_ROBOTS; k++) {
        int i = order[k];
        gridplan_map_t mk = m;
        for (int j = 0; j < GRIDDRILL_ROBOTS; j++)
            if (j != i)
                mk.blocked[at[j].row][at[j].col] = 1;
        int b = gridplan_bfs(&mk, at[i], d->cell[i], scratch, GRIDPLAN_HORIZON);
        int n = gridplan_trace(&mk, at[i], d->cell[i], path, GRIDPLAN_HORIZON);
        d->bfs_len[i] = b > 0 ? b : -1;
        d->d1_len[i] = n > 0 ? n : -1;
        if (n <= 0 || t0 + n > GRIDPLAN_HORIZON) {
            d1_ok = 0;
            continue;
        }
        /* robot i moves in steps t0 .. t0 + n - 1; before, it waits at its start; after, at its cell */
        for (int t = 0; t < GRIDPLAN_HORIZON; t++)
            plan->path[i][t] = t < t0 ? start[i] : t < t0 + n ? path[t - t0] : d->cell[i];
        plan->path_len[i] = t0 + n;
        plan->order[k] = i;
        t0 += n - 1;
        at[i] = d->cell[i];
    }
    if (planner == GRIDDRILL_MULTI) {
        int rc = gridplan_multi(&m, GRIDDRILL_ROBOTS, start, d->cell, plan);
        for (int i = 0; rc == 0 && i < GRIDDRILL_ROBOTS; i++)   /* at its goal after its path */
            for (int t = plan->path_len[i]; t < plan->len; t++)
                plan->path[i][t] = d->cell[i];
        return rc;
    }
    if (!d1_ok)
        return ERR_NOPATH;
    plan->len = t0 + 1;
    return 0;
}

int griddrill_turn_sweep(gridplan_cell_t at, uint8_t heading, int quarters, double back_reach_mm,
                         double front_reach_mm, double cell_mm, gridplan_cell_t out[GRIDDRILL_SWEEP_MAX])
{
    int q = abs(quarters), step = quarters > 0 ? 1 : 3, n = 0;
    if (q < 1 || q > 2 || heading > GRID_W || !(cell_mm > 0) || front_reach_mm > 0.5 * cell_mm)
        return ERR_RANGE;
    int side = back_reach_mm > 0.5 * cell_mm, diag = back_reach_mm > cell_mm * M_SQRT1_2;
    uint8_t back = (uint8_t)((heading + 2) % 4);
    if (side)
        out[n++] = gridplan_next(at, back);
    for (int k = 0; k < q; k++) {
        uint8_t next = (uint8_t)((back + step) % 4);
        if (diag)
            out[n++] = gridplan_next(gridplan_next(at, back), next);
        if (side)
            out[n++] = gridplan_next(at, next);
        back = next;
    }
    return n;
}
