/* test_griddrill: paper 003's team split and Drill plan (host/planner/griddrill.c)
 * on S003-1, whose cells (written with row 0 at the top of the camera image)
 * are mirrored to the testbed's rows (row' = 6 - row). */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdlib.h>
#include <string.h>
#include <cmocka.h>
#include <math.h>

#include "err.h"
#include "grid.h"
#include "griddrill.h"

#define ROWS 7
#define P(c, r) ((gridplan_cell_t){ (c), (ROWS - 1 - (r)) })

static gridplan_multi_t plan;

static void assert_cell(gridplan_cell_t got, gridplan_cell_t want)
{
    if (got.col != want.col || got.row != want.row)
        fail_msg("got (%d, %d), want (%d, %d)", got.col, got.row, want.col, want.row);
}

/* S003-1: R1 (1,6), R2 (5,6), R3 (6,3); object (2,3),(3,3); reference (6,6). */
static const gridplan_cell_t start[3] = { P(1, 6), P(5, 6), P(6, 3) };

static void test_s003_roles(void **state)
{
    (void)state;
    griddrill_t d;
    /* GIVEN S003-1 WHEN the roles are chosen THEN the top edge and corner (0,0), team B = R3 at
     * (4,0), team A = R1 at (2,4) and R2 at (3,4); 3 pushes north, then 2 west */
    assert_int_equal(griddrill_roles(7, ROWS, P(2, 3), P(6, 6), start, &d), 0);
    assert_int_equal(d.edge_row, P(0, 0).row);
    assert_int_equal(d.corner_col, 0);
    assert_int_equal(d.robot_of_role[GRIDDRILL_B], 2);
    assert_int_equal(d.robot_of_role[GRIDDRILL_A0], 0);
    assert_int_equal(d.robot_of_role[GRIDDRILL_A1], 1);
    assert_cell(d.cell[0], P(2, 4));
    assert_cell(d.cell[1], P(3, 4));
    assert_cell(d.cell[2], P(4, 0));
    assert_int_equal(d.push_a, GRID_N);
    assert_int_equal(d.push_b, GRID_W);
    assert_int_equal(d.pushes_a, 3);
    assert_int_equal(d.pushes_b, 2);
}

static void test_s003_d1_plan(void **state)
{
    (void)state;
    griddrill_t d;
    assert_int_equal(griddrill_roles(7, ROWS, P(2, 3), P(6, 6), start, &d), 0);
    /* WHEN planned with D1 THEN S003-1's paths, one robot moving at a time (R1, R2, R3: increasing
     * distance), 3 + 4 + 5 moves = 12 steps, a valid timed plan; BFS no shorter here */
    assert_int_equal(griddrill_plan(7, ROWS, P(6, 6), start, &d, GRIDDRILL_D1, &plan), 0);
    const gridplan_cell_t r3[] = { P(6, 3), P(5, 3), P(4, 3), P(4, 2), P(4, 1), P(4, 0) };
    assert_int_equal(d.d1_len[0], 4);
    assert_int_equal(d.d1_len[1], 5);
    assert_int_equal(d.d1_len[2], 6);
    for (int i = 0; i < 3; i++)
        assert_int_equal(d.bfs_len[i], d.d1_len[i]);
    assert_int_equal(plan.len, 13);
    for (int t = 0; t < 6; t++)
        assert_cell(plan.path[2][7 + t], r3[t]);
    assert_cell(plan.path[2][6], P(6, 3));   /* R3 waits while R1 and R2 move */
    assert_cell(plan.path[1][3], P(5, 6));   /* R2 waits while R1 moves */
    assert_cell(plan.path[1][4], P(4, 6));
    assert_true(gridplan_multi_valid(&plan));
}

static void test_s003_multi_plan(void **state)
{
    (void)state;
    griddrill_t d;
    assert_int_equal(griddrill_roles(7, ROWS, P(2, 3), P(6, 6), start, &d), 0);
    /* WHEN planned by the multi-robot planner THEN all three move at once: 6 steps (R3's 5 moves + 1) */
    assert_int_equal(griddrill_plan(7, ROWS, P(6, 6), start, &d, GRIDDRILL_MULTI, &plan), 0);
    assert_true(gridplan_multi_valid(&plan));
    assert_int_equal(plan.len, 6);
    for (int i = 0; i < 3; i++)
        assert_cell(plan.path[i][plan.len - 1], d.cell[i]);
}

static void test_bottom_edge_and_right_corner(void **state)
{
    (void)state;
    /* GIVEN the object on (4,1),(5,1) (our rows) THEN the bottom edge, the right corner: team A above
     * it pushing S once, team B at (3,0) pushing E once */
    const gridplan_cell_t s[3] = { { 0, 6 }, { 3, 5 }, { 1, 0 } };
    griddrill_t d;
    assert_int_equal(griddrill_roles(7, ROWS, (gridplan_cell_t){ 4, 1 }, (gridplan_cell_t){ 0, 0 }, s, &d), 0);
    assert_int_equal(d.edge_row, 0);
    assert_int_equal(d.corner_col, 5);
    assert_int_equal(d.push_a, GRID_S);
    assert_int_equal(d.push_b, GRID_E);
    assert_int_equal(d.pushes_a, 1);
    assert_int_equal(d.pushes_b, 1);
    assert_cell(d.cell[d.robot_of_role[GRIDDRILL_A0]], (gridplan_cell_t){ 4, 2 });
    assert_cell(d.cell[d.robot_of_role[GRIDDRILL_B]], (gridplan_cell_t){ 3, 0 });
    assert_int_equal(d.robot_of_role[GRIDDRILL_B], 2);   /* the nearest to (3,0) */
}

static void test_refusals(void **state)
{
    (void)state;
    griddrill_t d;
    /* an object off the grid, a robot on the object, a role cell on the reference */
    assert_int_equal(griddrill_roles(7, ROWS, (gridplan_cell_t){ 6, 3 }, P(6, 6), start, &d), ERR_RANGE);
    const gridplan_cell_t on[3] = { P(2, 3), P(5, 6), P(6, 3) };
    assert_int_equal(griddrill_roles(7, ROWS, P(2, 3), P(6, 6), on, &d), ERR_RANGE);
    assert_int_equal(griddrill_roles(7, ROWS, P(2, 3), P(4, 0), start, &d), ERR_RANGE);
}

/* The default chassis (150 x 100 mm, the axle 37.5 mm ahead of its centre)
 * seen from the axle: back corners at hypot(112.5, 50) = 123.1 mm, front
 * corners hypot(37.5, 50) = 62.5 mm, wheel boxes (r 30, 120 + 10 mm track)
 * hypot(30, 65) = 71.6 mm; 170 mm cells: half a cell 85 mm, the corner
 * hypot(85, 85) = 120.2 mm away. */
#define BACK_MM 123.1
#define FRONT_MM 71.6
#define CELL_MM 170.0

static void assert_cells(const gridplan_cell_t *got, int n, const gridplan_cell_t *want, int n_want)
{
    assert_int_equal(n, n_want);
    for (int k = 0; k < n; k++)
        assert_cell(got[k], want[k]);
}

static void test_turn_sweep_quarter(void **state)
{
    (void)state;
    gridplan_cell_t out[GRIDDRILL_SWEEP_MAX];
    /* GIVEN the worked numbers above and a robot in (2, 1) facing N (its back in (2, 0))
     * WHEN it turns L (to W; seed 1's trim that hit R02 driving into (3, 1))
     * THEN its back corners, 123.1 > 85 mm from the axle, sweep the back cell (2, 0) and
     * the right (3, 1) 38.1 mm deep, and, 123.1 > 120.2 mm, the diagonal (3, 0) between */
    const gridplan_cell_t left[3] = { { 2, 0 }, { 3, 0 }, { 3, 1 } };
    assert_cells(out, griddrill_turn_sweep((gridplan_cell_t){ 2, 1 }, GRID_N, -1, BACK_MM, FRONT_MM, CELL_MM, out),
                 left, 3);
    /* R from N: back S -> W: (2, 0), (1, 0), (1, 1) */
    const gridplan_cell_t right[3] = { { 2, 0 }, { 1, 0 }, { 1, 1 } };
    assert_cells(out, griddrill_turn_sweep((gridplan_cell_t){ 2, 1 }, GRID_N, 1, BACK_MM, FRONT_MM, CELL_MM, out),
                 right, 3);
    /* facing E (back W) turning R to S: back W -> N: (1, 1), (1, 2), (2, 2) */
    const gridplan_cell_t e_r[3] = { { 1, 1 }, { 1, 2 }, { 2, 2 } };
    assert_cells(out, griddrill_turn_sweep((gridplan_cell_t){ 2, 1 }, GRID_E, 1, BACK_MM, FRONT_MM, CELL_MM, out),
                 e_r, 3);
    /* the threshold is the corner's distance: a back reach of 118 mm (< 120.2) sweeps no diagonal */
    const gridplan_cell_t no_diag[2] = { { 2, 0 }, { 3, 1 } };
    assert_cells(out, griddrill_turn_sweep((gridplan_cell_t){ 2, 1 }, GRID_N, -1, 118, FRONT_MM, CELL_MM, out),
                 no_diag, 2);
    assert_true(118 < CELL_MM * M_SQRT1_2 && CELL_MM * M_SQRT1_2 < BACK_MM);
    /* and a body within 85 mm of the axle (a 160 mm disc) sweeps nothing beyond its cell */
    assert_int_equal(griddrill_turn_sweep((gridplan_cell_t){ 2, 1 }, GRID_N, -1, 80, FRONT_MM, CELL_MM, out), 0);
}

static void test_turn_sweep_half(void **state)
{
    (void)state;
    gridplan_cell_t out[GRIDDRILL_SWEEP_MAX];
    /* GIVEN a robot in (3, 3) facing S (back in (3, 4)) WHEN it turns R R to N THEN its back
     * goes N -> E -> S: 5 cells, the front cell (3, 2) last; L L the other side */
    const gridplan_cell_t rr[5] = { { 3, 4 }, { 4, 4 }, { 4, 3 }, { 4, 2 }, { 3, 2 } };
    assert_cells(out, griddrill_turn_sweep((gridplan_cell_t){ 3, 3 }, GRID_S, 2, BACK_MM, FRONT_MM, CELL_MM, out), rr,
                 5);
    const gridplan_cell_t ll[5] = { { 3, 4 }, { 2, 4 }, { 2, 3 }, { 2, 2 }, { 3, 2 } };
    assert_cells(out, griddrill_turn_sweep((gridplan_cell_t){ 3, 3 }, GRID_S, -2, BACK_MM, FRONT_MM, CELL_MM, out), ll,
                 5);
}

static void test_turn_sweep_refusals(void **state)
{
    (void)state;
    gridplan_cell_t out[GRIDDRILL_SWEEP_MAX];
    gridplan_cell_t at = { 2, 1 };
    /* no turn, three quarters, a bad heading, a front past half a cell (86 > 85 mm) */
    assert_int_equal(griddrill_turn_sweep(at, GRID_N, 0, BACK_MM, FRONT_MM, CELL_MM, out), ERR_RANGE);
    assert_int_equal(griddrill_turn_sweep(at, GRID_N, 3, BACK_MM, FRONT_MM, CELL_MM, out), ERR_RANGE);
    assert_int_equal(griddrill_turn_sweep(at, 4, 1, BACK_MM, FRONT_MM, CELL_MM, out), ERR_RANGE);
    assert_int_equal(griddrill_turn_sweep(at, GRID_N, 1, BACK_MM, 86, CELL_MM, out), ERR_RANGE);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_s003_roles),
        cmocka_unit_test(test_s003_d1_plan),
        cmocka_unit_test(test_s003_multi_plan),
        cmocka_unit_test(test_bottom_edge_and_right_corner),
        cmocka_unit_test(test_refusals),
        cmocka_unit_test(test_turn_sweep_quarter),
        cmocka_unit_test(test_turn_sweep_half),
        cmocka_unit_test(test_turn_sweep_refusals),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
