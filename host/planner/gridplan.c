/* gridplan: see gridplan.h. */
#include "gridplan.h"

#include <string.h>

#include "err.h"
#include "grid.h"

enum { MODE_LENGTH = 0, MODE_BREADTH = 1 };   /* paper 003: length = the column changes */

static int same(gridplan_cell_t a, gridplan_cell_t b) { return a.col == b.col && a.row == b.row; }
static int sgn(int d) { return (d > 0) - (d < 0); }
static gridplan_cell_t cell(int col, int row) { return (gridplan_cell_t){ (int8_t)col, (int8_t)row }; }

int gridplan_map_init(gridplan_map_t *m, int cols, int rows)
{
    memset(m, 0, sizeof *m);
    if (cols < 1 || rows < 1 || cols > GRIDPLAN_MAX_COLS || rows > GRIDPLAN_MAX_ROWS)
        return ERR_RANGE;
    m->cols = (uint8_t)cols;
    m->rows = (uint8_t)rows;
    return ERR_OK;
}

int gridplan_free(const gridplan_map_t *m, int col, int row)
{
    return col >= 0 && row >= 0 && col < m->cols && row < m->rows && !m->blocked[row][col];
}

static int free_cell(const gridplan_map_t *m, gridplan_cell_t c) { return gridplan_free(m, c.col, c.row); }

typedef struct {            /* a path being written into the caller's array */
    gridplan_cell_t *cells;
    int n, max;
} out_t;

static int push(out_t *o, gridplan_cell_t c)
{
    if (o->n >= o->max)
        return ERR_FULL;
    o->cells[o->n++] = c;
    return ERR_OK;
}

/* One unit step toward dst along mode's axis. */
static gridplan_cell_t step_toward(gridplan_cell_t cur, gridplan_cell_t dst, int mode)
{
    if (mode == MODE_LENGTH)
        return cell(sgn(dst.col - cur.col), 0);
    return cell(0, sgn(dst.row - cur.row));
}

/* Over-take (paper 003): the cell ahead along st is restricted and cur is
 * already in dst's row (or column). Side-step, run alongside the blocking
 * cells, and come back once past them (at least 2 cells beyond cur).
 * Paper 003 tries row+1 of its image rows first, which is row-1 here; for
 * a side-step in columns it tries col+1 first. Appends the detour to o;
 * ERR_NOPATH if neither side works. */
static int overtake(const gridplan_map_t *m, gridplan_cell_t cur, gridplan_cell_t st, out_t *o)
{
    static const int8_t first_side[2] = { -1, +1 };
    for (int s = 0; s < 2; s++) {
        gridplan_cell_t perp = st.col ? cell(0, first_side[s]) : cell(-first_side[s], 0);
        gridplan_cell_t c = cell(cur.col + perp.col, cur.row + perp.row);
        if (!free_cell(m, c))
            continue;
        int start = o->n;
        if (push(o, c))
            return ERR_FULL;
        for (;;) {
            c = cell(c.col + st.col, c.row + st.row);
            if (!free_cell(m, c))
                break;
            if (push(o, c))
                return ERR_FULL;
            gridplan_cell_t back = cell(c.col - perp.col, c.row - perp.row);
            int beyond = st.col ? (back.col - cur.col) * st.col : (back.row - cur.row) * st.row;
            if (free_cell(m, back) && beyond >= 2)
                return push(o, back);
        }
        o->n = start;   /* this side is closed: forget it and try the other */
    }
    return ERR_NOPATH;
}

int gridplan_trace(const gridplan_map_t *m, gridplan_cell_t src, gridplan_cell_t dst,
                   gridplan_cell_t *path, int max_len)
{
    if (!free_cell(m, src) || !free_cell(m, dst))
        return ERR_RANGE;
    out_t o = { path, 0, max_len };
    if (push(&o, src))
        return ERR_FULL;
    /* the "easier case": in one row or column, move along the axis that differs */
    int mode = src.col == dst.col ? MODE_BREADTH : MODE_LENGTH;
    int limit = 4 * m->cols * m->rows;
    gridplan_cell_t cur = src;
    for (int iters = 1; !same(cur, dst); iters++) {
        if (iters > limit)
            return ERR_NOPATH;
        if (mode == MODE_LENGTH && cur.col == dst.col)
            mode = MODE_BREADTH;
        if (mode == MODE_BREADTH && cur.row == dst.row)
            mode = MODE_LENGTH;
        gridplan_cell_t st = step_toward(cur, dst, mode);
        gridplan_cell_t nxt = cell(cur.col + st.col, cur.row + st.row);
        if (free_cell(m, nxt)) {
            cur = nxt;
            if (push(&o, cur))
                return ERR_FULL;
            continue;
        }
        int aligned = mode == MODE_LENGTH ? cur.row == dst.row : cur.col == dst.col;
        if (!aligned) {
            mode = !mode;   /* blocked: switch length <-> breadth */
            continue;
        }
        int rc = overtake(m, cur, st, &o);
        if (rc)
            return rc;
        cur = o.cells[o.n - 1];
    }
    return o.n;
}

/* The 4-connected neighbours in the fixed tie-break order. */
static const int8_t NB[4][2] = { { 1, 0 }, { -1, 0 }, { 0, 1 }, { 0, -1 } };

int gridplan_bfs(const gridplan_map_t *m, gridplan_cell_t src, gridplan_cell_t dst,
                 gridplan_cell_t *path, int max_len)
{
    if (!free_cell(m, src) || !free_cell(m, dst))
        return ERR_RANGE;
    int16_t parent[GRIDPLAN_MAX_CELLS];
    uint8_t queue[GRIDPLAN_MAX_CELLS];
    int head = 0, tail = 0, w = m->cols;
    for (int i = 0; i < GRIDPLAN_MAX_CELLS; i++)
        parent[i] = -1;
    int s = src.row * w + src.col, d = dst.row * w + dst.col;
    parent[s] = (int16_t)s;
    queue[tail++] = (uint8_t)s;
    while (head < tail && parent[d] < 0) {
        int c = queue[head++];
        for (int k = 0; k < 4; k++) {
            int col = c % w + NB[k][0], row = c / w + NB[k][1];
            if (!gridplan_free(m, col, row) || parent[row * w + col] >= 0)
                continue;
            parent[row * w + col] = (int16_t)c;
            queue[tail++] = (uint8_t)(row * w + col);
        }
    }
    if (parent[d] < 0)
        return ERR_NOPATH;
    int n = 1;
    for (int c = d; c != s; c = parent[c])
        n++;
    if (n > max_len)
        return ERR_FULL;
    int i = n;
    for (int c = d;; c = parent[c]) {
        path[--i] = cell(c % w, c / w);
        if (c == s)
            break;
    }
    return n;
}

/* ---- several robots: prioritised planning, space-time BFS ---- */

/* Who is at (c) at step t: robot index + 1, 0 = nobody. */
static int held_by(const gridplan_multi_t *p, int t, gridplan_cell_t c)
{
    return p->held[t < GRIDPLAN_HORIZON ? t : GRIDPLAN_HORIZON - 1][c.row][c.col];
}

/* 1 if nobody but robot me holds c at step t. */
static int mine_or_free(const gridplan_multi_t *p, int me, int t, gridplan_cell_t c)
{
    int h = held_by(p, t, c);
    return h == 0 || h == me + 1;
}

/* 1 if robot me may go from a (step t) to b (step t+1; a == b is a wait):
 * nobody else holds b at t+1, nor at t (no following), nor a at t+1 (no
 * one following me), so a late robot is never run into. */
static int may_move(const gridplan_multi_t *p, int me, int t, gridplan_cell_t a, gridplan_cell_t b)
{
    return mine_or_free(p, me, t + 1, b) && mine_or_free(p, me, t, b) && mine_or_free(p, me, t + 1, a);
}

/* 1 if robot me can stay at c from step t on: nobody else holds it later. */
static int may_stay(const gridplan_multi_t *p, int me, int t, gridplan_cell_t c)
{
    for (int k = t; k < GRIDPLAN_HORIZON; k++) {
        int h = p->held[k][c.row][c.col];
        if (h && h != me + 1)
            return 0;
    }
    return 1;
}

/* Plan robot `me` through the reservations made so far; on success
 * reserve its cells (and its goal for ever after). */
static int plan_one(const gridplan_map_t *m, gridplan_multi_t *p, int me, gridplan_cell_t start,
                    gridplan_cell_t goal)
{
    static const int8_t MOVES[5][2] = { { 0, 0 }, { 1, 0 }, { -1, 0 }, { 0, 1 }, { 0, -1 } };
    uint8_t (*from)[GRIDPLAN_MAX_ROWS][GRIDPLAN_MAX_COLS] = p->from;
    memset(p->from, 0xff, sizeof p->from);
    gridplan_cell_t frontier[GRIDPLAN_MAX_CELLS], next[GRIDPLAN_MAX_CELLS];
    int nf = 1, t_end = -1;
    frontier[0] = start;
    from[0][start.row][start.col] = 0;
    for (int t = 0; t < GRIDPLAN_HORIZON && nf > 0; t++) {
        for (int i = 0; i < nf; i++)
            if (same(frontier[i], goal) && may_stay(p, me, t, goal)) {
                t_end = t;
                break;
            }
        if (t_end >= 0 || t + 1 == GRIDPLAN_HORIZON)
            break;
        int nn = 0;
        for (int i = 0; i < nf; i++)
            for (int k = 0; k < 5; k++) {
                gridplan_cell_t c = cell(frontier[i].col + MOVES[k][0], frontier[i].row + MOVES[k][1]);
                if (!free_cell(m, c) || from[t + 1][c.row][c.col] != 0xff || !may_move(p, me, t, frontier[i], c))
                    continue;
                from[t + 1][c.row][c.col] = (uint8_t)k;
                next[nn++] = c;
            }
        memcpy(frontier, next, (size_t)nn * sizeof next[0]);
        nf = nn;
    }
    if (t_end < 0)
        return ERR_NOPATH;
    gridplan_cell_t c = goal;
    for (int t = t_end;; t--) {
        p->path[me][t] = c;
        if (t == 0)
            break;
        int k = from[t][c.row][c.col];
        c = cell(c.col - MOVES[k][0], c.row - MOVES[k][1]);
    }
    p->path_len[me] = t_end + 1;
    for (int t = 0; t < GRIDPLAN_HORIZON; t++) {
        gridplan_cell_t at = p->path[me][t <= t_end ? t : t_end];
        p->held[t][at.row][at.col] = (uint8_t)(me + 1);
    }
    return ERR_OK;
}

/* Next permutation of a[0..n-1] in lexicographic order; 0 after the last. */
static int next_order(int *a, int n)
{
    int i = n - 2;
    while (i >= 0 && a[i] >= a[i + 1])
        i--;
    if (i < 0)
        return 0;
    int j = n - 1;
    while (a[j] <= a[i])
        j--;
    int t = a[i]; a[i] = a[j]; a[j] = t;
    for (int l = i + 1, r = n - 1; l < r; l++, r--) {
        t = a[l]; a[l] = a[r]; a[r] = t;
    }
    return 1;
}

static int try_order(const gridplan_map_t *m, int n, const gridplan_cell_t start[],
                     const gridplan_cell_t goal[], const int *order, gridplan_multi_t *p)
{
    memset(p->held, 0, sizeof p->held);
    /* every robot is at its start at step 0, planned or not yet */
    for (int i = 0; i < n; i++)
        p->held[0][start[i].row][start[i].col] = (uint8_t)(i + 1);
    for (int k = 0; k < n; k++)
        if (plan_one(m, p, order[k], start[order[k]], goal[order[k]]))
            return ERR_NOPATH;
    return ERR_OK;
}

int gridplan_multi(const gridplan_map_t *m, int n, const gridplan_cell_t start[],
                   const gridplan_cell_t goal[], gridplan_multi_t *out)
{
    memset(out, 0, sizeof *out);
    if (n < 1 || n > GRIDPLAN_MAX_ROBOTS)
        return ERR_RANGE;
    for (int i = 0; i < n; i++) {
        if (!free_cell(m, start[i]) || !free_cell(m, goal[i]))
            return ERR_RANGE;
        for (int j = 0; j < i; j++)
            if (same(start[i], start[j]) || same(goal[i], goal[j]))
                return ERR_RANGE;
    }
    out->n = n;
    int order[GRIDPLAN_MAX_ROBOTS];
    for (int i = 0; i < n; i++)
        order[i] = i;
    int found = 0;
    if (n <= 5) {
        do
            found = try_order(m, n, start, goal, order, out) == ERR_OK;
        while (!found && next_order(order, n));
    } else {
        for (int r = 0; r < n * n && !found; r++) {   /* rotations, then shifted rotations */
            for (int i = 0; i < n; i++)
                order[i] = (i * (1 + r / n) + r) % n;
            found = try_order(m, n, start, goal, order, out) == ERR_OK;
        }
    }
    if (!found)
        return ERR_NOPATH;
    memcpy(out->order, order, sizeof order);
    out->len = 0;
    for (int i = 0; i < n; i++)
        if (out->path_len[i] > out->len)
            out->len = out->path_len[i];
    return ERR_OK;
}

static gridplan_cell_t at_step(const gridplan_multi_t *p, int i, int t)
{
    return p->path[i][t < p->path_len[i] ? t : p->path_len[i] - 1];
}

int gridplan_multi_valid(const gridplan_multi_t *p)
{
    for (int t = 0; t < p->len; t++)
        for (int i = 0; i < p->n; i++) {
            gridplan_cell_t a = at_step(p, i, t), b = at_step(p, i, t + 1);
            int d = (a.col - b.col) * (a.col - b.col) + (a.row - b.row) * (a.row - b.row);
            if (d > 1)
                return 0;
            for (int j = 0; j < p->n; j++)
                if (j != i && (same(a, at_step(p, j, t)) || same(b, at_step(p, j, t))))
                    return 0;
        }
    return 1;
}

gridplan_cell_t gridplan_next(gridplan_cell_t at, uint8_t heading)
{
    static const int8_t dc[4] = { 0, 1, 0, -1 }, dr[4] = { 1, 0, -1, 0 };   /* N E S W */
    return (gridplan_cell_t){ (int8_t)(at.col + dc[heading % 4]), (int8_t)(at.row + dr[heading % 4]) };
}

int gridplan_heading(gridplan_cell_t a, gridplan_cell_t b)
{
    int dc = b.col - a.col, dr = b.row - a.row;
    if (dc == 0 && dr == 1)
        return GRID_N;
    if (dc == 1 && dr == 0)
        return GRID_E;
    if (dc == 0 && dr == -1)
        return GRID_S;
    if (dc == -1 && dr == 0)
        return GRID_W;
    return -1;
}

int gridplan_commands(const gridplan_cell_t *path, int len, uint8_t heading, char *cmds,
                      int max_cmds, uint8_t *end_heading)
{
    int n = 0;
#define EMIT(ch) do { if (n >= max_cmds) return ERR_FULL; cmds[n++] = (ch); } while (0)
    for (int i = 1; i < len; i++) {
        if (same(path[i - 1], path[i])) {
            EMIT(GRID_CMD_S);
            continue;
        }
        int h = gridplan_heading(path[i - 1], path[i]);
        if (h < 0)
            return ERR_RANGE;
        int turn = (h - heading + 4) % 4;   /* compass order: +1 = R */
        if (turn == 3)
            EMIT(GRID_CMD_L);
        for (int k = 0; k < turn && turn < 3; k++)
            EMIT(GRID_CMD_R);
        heading = (uint8_t)h;
        EMIT(GRID_CMD_F);
    }
    EMIT(GRID_CMD_S);
#undef EMIT
    if (end_heading)
        *end_heading = heading;
    return n;
}
