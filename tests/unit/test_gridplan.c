/* test_gridplan: paper 003's path tracing (D1), the BFS reference, the
 * multi-robot planner and command generation (host/planner/gridplan.c).
 *
 * The D1 cases T1-T3 and S003-1's paths are paper 003's reconstruction
 * (docs/paper003.md) written with row 0 at the top of the camera image;
 * here every row is mirrored to the testbed's grid (row' = 6 - row), so
 * the expected paths below are the mirrored ones, worked by hand from the
 * tracing rules. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <cmocka.h>

#include "err.h"
#include "grid.h"
#include "gridplan.h"
#include "rng.h"

#define ROWS 7
/* a cell given in paper 003's rows (row 0 at the top), in the testbed's rows */
#define P(c, r) ((gridplan_cell_t){ (c), (ROWS - 1 - (r)) })

static gridplan_map_t map;
static gridplan_cell_t path[256];

static void assert_path(const gridplan_cell_t *got, int n, const gridplan_cell_t *want, int n_want)
{
    assert_int_equal(n, n_want);
    for (int i = 0; i < n; i++)
        if (got[i].col != want[i].col || got[i].row != want[i].row)
            fail_msg("cell %d: got (%d, %d), want (%d, %d)", i, got[i].col, got[i].row, want[i].col,
                     want[i].row);
}

static void empty_map(void) { assert_int_equal(gridplan_map_init(&map, 7, ROWS), 0); }
static void block(gridplan_cell_t c) { map.blocked[c.row][c.col] = 1; }

static void test_t1_length_breadth_length(void **state)
{
    (void)state;
    /* GIVEN T1: (0,0) -> (4,2), (2,0) restricted WHEN traced THEN length, blocked and not in
     * dst's row so breadth, then length again in dst's row */
    empty_map();
    block(P(2, 0));
    const gridplan_cell_t want[] = { P(0, 0), P(1, 0), P(1, 1), P(1, 2), P(2, 2), P(3, 2), P(4, 2) };
    int n = gridplan_trace(&map, P(0, 0), P(4, 2), path, 256);
    assert_path(path, n, want, 7);
}

static void test_t2_overtake_first_side(void **state)
{
    (void)state;
    /* GIVEN T2: (0,3) -> (6,3), (3,3) restricted: the blocker sits in dst's row, so the robot
     * over-takes, on the paper's row+1 side first (row-1 here), and rejoins 2 cells beyond */
    empty_map();
    block(P(3, 3));
    const gridplan_cell_t want[] = { P(0, 3), P(1, 3), P(2, 3), P(2, 4), P(3, 4),
                                     P(4, 4), P(4, 3), P(5, 3), P(6, 3) };
    int n = gridplan_trace(&map, P(0, 3), P(6, 3), path, 256);
    assert_path(path, n, want, 9);
}

static void test_overtake_other_side_when_first_is_closed(void **state)
{
    (void)state;
    /* GIVEN T2 with the first side also blocked at (2,4) THEN the detour goes the other way */
    empty_map();
    block(P(3, 3));
    block(P(2, 4));
    const gridplan_cell_t want[] = { P(0, 3), P(1, 3), P(2, 3), P(2, 2), P(3, 2),
                                     P(4, 2), P(4, 3), P(5, 3), P(6, 3) };
    int n = gridplan_trace(&map, P(0, 3), P(6, 3), path, 256);
    assert_path(path, n, want, 9);
}

static void test_t3_straight_column(void **state)
{
    (void)state;
    /* GIVEN T3: (0,0) -> (0,5) on an empty grid THEN a straight column, 6 cells */
    empty_map();
    int n = gridplan_trace(&map, P(0, 0), P(0, 5), path, 256);
    assert_int_equal(n, 6);
    for (int i = 0; i < n; i++) {
        assert_int_equal(path[i].col, 0);
        assert_int_equal(path[i].row, ROWS - 1 - i);
    }
}

static void test_s003_paths(void **state)
{
    (void)state;
    /* GIVEN S003-1's layout (object on (2,3),(3,3), reference at (6,6), the other robots'
     * cells restricted) THEN D1 gives the paths scenarios S003-1 expects */
    const gridplan_cell_t r1[] = { P(1, 6), P(2, 6), P(2, 5), P(2, 4) };
    const gridplan_cell_t r2[] = { P(5, 6), P(4, 6), P(3, 6), P(3, 5), P(3, 4) };
    const gridplan_cell_t r3[] = { P(6, 3), P(5, 3), P(4, 3), P(4, 2), P(4, 1), P(4, 0) };
    empty_map();
    block(P(2, 3)); block(P(3, 3)); block(P(6, 6));
    block(P(5, 6)); block(P(6, 3));
    assert_path(path, gridplan_trace(&map, P(1, 6), P(2, 4), path, 256), r1, 4);
    map.blocked[P(5, 6).row][P(5, 6).col] = 0;
    block(P(2, 4));   /* R1 placed */
    assert_path(path, gridplan_trace(&map, P(5, 6), P(3, 4), path, 256), r2, 5);
    map.blocked[P(6, 3).row][P(6, 3).col] = 0;
    block(P(3, 4));
    assert_path(path, gridplan_trace(&map, P(6, 3), P(4, 0), path, 256), r3, 6);
}

static void test_trace_fails_and_bad_input(void **state)
{
    (void)state;
    /* GIVEN dst walled in on three sides and the over-take impossible THEN ERR_NOPATH, and
     * restricted or outside cells are ERR_RANGE, a short buffer ERR_FULL */
    empty_map();
    for (int r = 0; r < ROWS; r++)
        block((gridplan_cell_t){ 3, (int8_t)r });
    assert_int_equal(gridplan_trace(&map, P(0, 3), P(6, 3), path, 256), ERR_NOPATH);
    assert_int_equal(gridplan_bfs(&map, P(0, 3), P(6, 3), path, 256), ERR_NOPATH);
    assert_int_equal(gridplan_trace(&map, P(3, 3), P(6, 3), path, 256), ERR_RANGE);
    assert_int_equal(gridplan_trace(&map, (gridplan_cell_t){ 7, 0 }, P(0, 0), path, 256), ERR_RANGE);
    empty_map();
    assert_int_equal(gridplan_trace(&map, P(0, 0), P(0, 5), path, 3), ERR_FULL);
    assert_int_equal(gridplan_map_init(&map, GRIDPLAN_MAX_COLS + 1, 7), ERR_RANGE);
}

static void test_bfs_shortest(void **state)
{
    (void)state;
    /* GIVEN T1 and T2 WHEN BFS THEN Manhattan-optimal lengths: 7 cells and 9 cells (the
     * detour around one blocker costs 2 moves), so D1 is optimal on these */
    empty_map();
    block(P(2, 0));
    assert_int_equal(gridplan_bfs(&map, P(0, 0), P(4, 2), path, 256), 7);
    empty_map();
    block(P(3, 3));
    assert_int_equal(gridplan_bfs(&map, P(0, 3), P(6, 3), path, 256), 9);
    /* a U-shaped wall D1's greedy line runs into: BFS goes round it */
    empty_map();
    for (int c = 1; c <= 5; c++)
        block(P(c, 2));
    block(P(1, 3)); block(P(5, 3));
    int n = gridplan_bfs(&map, P(3, 3), P(3, 0), path, 256);
    /* out of the U's mouth to col 0 (3 + 1 moves), up to row 6 (4), across to col 3 (3) */
    assert_int_equal(n, 1 + 3 + 1 + 4 + 3);
    assert_true(path[n - 1].col == 3 && path[n - 1].row == P(3, 0).row);
}

static gridplan_multi_t plan;

static void test_multi_swap_corridor(void **state)
{
    (void)state;
    /* GIVEN two robots that must swap ends of a row with one bay below it (at col 3) WHEN
     * planned THEN the plan is valid (one robot per cell, no following, no swap) and one
     * robot waits in the bay */
    assert_int_equal(gridplan_map_init(&map, 5, 2), 0);
    for (int c = 0; c < 5; c++)
        if (c != 3)
            map.blocked[0][c] = 1;   /* row 0 is wall except a bay at col 2 */
    gridplan_cell_t start[2] = { { 0, 1 }, { 4, 1 } }, goal[2] = { { 4, 1 }, { 0, 1 } };
    assert_int_equal(gridplan_multi(&map, 2, start, goal, &plan), 0);
    assert_true(gridplan_multi_valid(&plan));
    int bay = 0;
    for (int i = 0; i < 2; i++)
        for (int t = 0; t < plan.path_len[i]; t++)
            bay |= plan.path[i][t].row == 0;
    assert_true(bay);
    assert_int_equal(plan.path[0][plan.path_len[0] - 1].col, 4);
    assert_int_equal(plan.path[1][plan.path_len[1] - 1].col, 0);
    /* without the bay there is no plan */
    map.blocked[0][3] = 1;
    assert_int_equal(gridplan_multi(&map, 2, start, goal, &plan), ERR_NOPATH);
}

static void test_multi_rejects_bad_input_and_validator_catches_conflicts(void **state)
{
    (void)state;
    empty_map();
    gridplan_cell_t s[2] = { { 0, 0 }, { 0, 0 } }, g[2] = { { 1, 1 }, { 2, 2 } };
    assert_int_equal(gridplan_multi(&map, 2, s, g, &plan), ERR_RANGE);
    s[1] = (gridplan_cell_t){ 3, 3 };
    assert_int_equal(gridplan_multi(&map, 2, s, g, &plan), 0);
    assert_true(gridplan_multi_valid(&plan));
    /* a forged plan where robot 1 steps into the cell robot 0 holds is refused */
    plan.path[1][1] = plan.path[0][1];
    assert_false(gridplan_multi_valid(&plan));
}

static void test_commands(void **state)
{
    (void)state;
    /* GIVEN T1's mirrored path from (0,6) facing N: E, S, S, E, E, E in world terms */
    const gridplan_cell_t p[] = { P(0, 0), P(1, 0), P(1, 1), P(1, 2), P(2, 2), P(3, 2), P(4, 2) };
    char cmds[32];
    uint8_t end;
    int n = gridplan_commands(p, 7, GRID_N, cmds, sizeof cmds, &end);
    /* N -> E: R F; E -> S: R F; S: F; S -> E: L F; F; F; then S */
    assert_int_equal(n, 10);
    assert_memory_equal(cmds, "RFRFFLFFFS", 10);
    assert_int_equal(end, GRID_E);
    /* a 180 deg turn is R R; a wait is S */
    const gridplan_cell_t q[] = { { 2, 2 }, { 2, 2 }, { 2, 1 } };
    n = gridplan_commands(q, 3, GRID_N, cmds, sizeof cmds, &end);
    assert_int_equal(n, 5);
    assert_memory_equal(cmds, "SRRFS", 5);
    const gridplan_cell_t jump[] = { { 0, 0 }, { 2, 0 } };
    assert_int_equal(gridplan_commands(jump, 2, GRID_N, cmds, sizeof cmds, NULL), ERR_RANGE);
    assert_int_equal(gridplan_commands(p, 7, GRID_N, cmds, 4, NULL), ERR_FULL);
}

static void test_random_grids_properties(void **state)
{
    (void)state;
    /* GIVEN 300 seeded random 7x7 grids (20 % restricted) THEN whenever D1 returns a path it
     * is 4-connected over free cells from src to dst and never shorter than BFS, D1 never
     * finds a way where BFS finds none, and every 3-robot plan keeps one robot per cell */
    rng_t r;
    rng_init(&r, 7, 3003);
    static gridplan_cell_t q[256];
    int d1_ok = 0;
    for (int g = 0; g < 300; g++) {
        empty_map();
        for (int row = 0; row < ROWS; row++)
            for (int col = 0; col < 7; col++)
                map.blocked[row][col] = rng_uniform(&r) < 0.2;
        gridplan_cell_t c[6];
        for (int i = 0; i < 6; i++) {
            do
                c[i] = (gridplan_cell_t){ (int8_t)(rng_u64(&r) % 7), (int8_t)(rng_u64(&r) % 7) };
            while (!gridplan_free(&map, c[i].col, c[i].row));
        }
        int nb = gridplan_bfs(&map, c[0], c[1], q, 256);
        int nd = gridplan_trace(&map, c[0], c[1], path, 256);
        if (nb < 0) {
            assert_true(nd < 0);
            continue;
        }
        if (nd < 0)
            continue;
        d1_ok++;
        assert_true(nd >= nb);
        assert_true(path[0].col == c[0].col && path[0].row == c[0].row);
        assert_true(path[nd - 1].col == c[1].col && path[nd - 1].row == c[1].row);
        for (int i = 0; i < nd; i++) {
            assert_true(gridplan_free(&map, path[i].col, path[i].row));
            if (i)
                assert_int_equal(abs(path[i].col - path[i - 1].col) + abs(path[i].row - path[i - 1].row), 1);
        }
        gridplan_cell_t s3[3] = { c[0], c[2], c[3] }, g3[3] = { c[1], c[4], c[5] };
        int distinct = 1;
        for (int i = 0; i < 3; i++)
            for (int j = 0; j < i; j++)
                distinct &= !(s3[i].col == s3[j].col && s3[i].row == s3[j].row) &&
                            !(g3[i].col == g3[j].col && g3[i].row == g3[j].row);
        if (distinct && gridplan_multi(&map, 3, s3, g3, &plan) == 0)
            assert_true(gridplan_multi_valid(&plan));
    }
    assert_true(d1_ok > 200);   /* the property was exercised on most grids */
}

/* gridplan_next: the four neighbours, and gridplan_heading's inverse */
static void test_next_cell(void **state)
{
    (void)state;
    gridplan_cell_t at = { 3, 3 };
    static const int8_t want[4][2] = { { 3, 4 }, { 4, 3 }, { 3, 2 }, { 2, 3 } };   /* N E S W */
    for (uint8_t h = 0; h < 4; h++) {
        gridplan_cell_t n = gridplan_next(at, h);
        assert_int_equal(n.col, want[h][0]);
        assert_int_equal(n.row, want[h][1]);
        assert_int_equal(gridplan_heading(at, n), h);
        assert_int_equal(gridplan_next(at, (uint8_t)(h + 4)).col, n.col);   /* mod 4 */
    }
    /* off the grid is allowed: the caller checks */
    assert_int_equal(gridplan_next((gridplan_cell_t){ 0, 0 }, GRID_W).col, -1);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_t1_length_breadth_length),
        cmocka_unit_test(test_t2_overtake_first_side),
        cmocka_unit_test(test_overtake_other_side_when_first_is_closed),
        cmocka_unit_test(test_t3_straight_column),
        cmocka_unit_test(test_s003_paths),
        cmocka_unit_test(test_trace_fails_and_bad_input),
        cmocka_unit_test(test_bfs_shortest),
        cmocka_unit_test(test_multi_swap_corridor),
        cmocka_unit_test(test_multi_rejects_bad_input_and_validator_catches_conflicts),
        cmocka_unit_test(test_commands),
        cmocka_unit_test(test_random_grids_properties),
        cmocka_unit_test(test_next_cell),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
