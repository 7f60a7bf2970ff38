/* test_grid: CMocka unit tests of firmware/core/grid, paper 003's 7 x 7
 * grid of 170 mm cells: every command from every heading (F moves one
 * cell, L/R cycle the headings, S changes nothing, F off each edge refused
 * with ERR_RANGE and the pose unchanged), cell centres, the grid pose of a
 * world pose (centres, borders, outside, heading rounding), the command ->
 * motion primitive translation, and re-centring (straight distance to the
 * cell centre, turn onto the grid direction), worked in mm and rad.
 *
 * Grid of every case unless stated: 7 x 7 cells of 170 mm from origin
 * (0, 0), so cell (c, r) spans [170 c, 170 c + 170) x [170 r, 170 r + 170)
 * and its centre is (170 c + 85, 170 r + 85). Needs only the core and cmocka.
 */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <math.h>
#include <cmocka.h>

#include "assert_near.h"

#include "grid.h"
#include "err.h"

#define PI_F 3.14159265f

static const grid_cfg_t cfg = { 7, 7, 170, 0, 0 };

static grid_pose_t pose(uint8_t col, uint8_t row, uint8_t heading)
{
    grid_pose_t p;
    p.col = col;
    p.row = row;
    p.heading = heading;
    return p;
}

static void assert_pose(grid_pose_t p, uint8_t col, uint8_t row, uint8_t heading)
{
    if (p.col != col || p.row != row || p.heading != heading)
        fail_msg("pose (%u, %u, %u), want (%u, %u, %u)", p.col, p.row, p.heading,
                 col, row, heading);
}

static void test_check_cfg(void **state)
{
    grid_cfg_t bad = cfg;
    grid_pose_t p = pose(0, 0, GRID_N);
    (void)state;
    /* GIVEN 0 cols, 0 rows, 0 mm cells THEN ERR_INVAL from the check and the users */
    assert_int_equal(grid_check_cfg(&cfg), ERR_OK);
    bad.cols = 0;
    assert_int_equal(grid_check_cfg(&bad), ERR_INVAL);
    bad = cfg; bad.rows = 0;
    assert_int_equal(grid_check_cfg(&bad), ERR_INVAL);
    bad = cfg; bad.cell_mm = 0;
    assert_int_equal(grid_check_cfg(&bad), ERR_INVAL);
    assert_int_equal(grid_apply(&bad, &p, GRID_CMD_F), ERR_INVAL);
    assert_int_equal(grid_pose_from_world(&bad, 85.0f, 85.0f, 0.0f, &p), ERR_INVAL);
}

static void test_forward_from_every_heading(void **state)
{
    grid_pose_t p;
    (void)state;
    /* GIVEN (3, 3) facing N, E, S, W WHEN F THEN (3, 4), (4, 3), (3, 2), (2, 3), heading kept */
    p = pose(3, 3, GRID_N);
    assert_int_equal(grid_apply(&cfg, &p, GRID_CMD_F), ERR_OK);
    assert_pose(p, 3, 4, GRID_N);
    p = pose(3, 3, GRID_E);
    assert_int_equal(grid_apply(&cfg, &p, GRID_CMD_F), ERR_OK);
    assert_pose(p, 4, 3, GRID_E);
    p = pose(3, 3, GRID_S);
    assert_int_equal(grid_apply(&cfg, &p, GRID_CMD_F), ERR_OK);
    assert_pose(p, 3, 2, GRID_S);
    p = pose(3, 3, GRID_W);
    assert_int_equal(grid_apply(&cfg, &p, GRID_CMD_F), ERR_OK);
    assert_pose(p, 2, 3, GRID_W);
}

static void test_turns_cycle_headings(void **state)
{
    grid_pose_t p = pose(2, 5, GRID_N);
    (void)state;
    /* GIVEN (2, 5) facing N WHEN L four times THEN W, S, E, N; the cell never changes */
    assert_int_equal(grid_apply(&cfg, &p, GRID_CMD_L), ERR_OK);
    assert_pose(p, 2, 5, GRID_W);
    assert_int_equal(grid_apply(&cfg, &p, GRID_CMD_L), ERR_OK);
    assert_pose(p, 2, 5, GRID_S);
    assert_int_equal(grid_apply(&cfg, &p, GRID_CMD_L), ERR_OK);
    assert_pose(p, 2, 5, GRID_E);
    assert_int_equal(grid_apply(&cfg, &p, GRID_CMD_L), ERR_OK);
    assert_pose(p, 2, 5, GRID_N);
    /* WHEN R four times THEN E, S, W, N */
    assert_int_equal(grid_apply(&cfg, &p, GRID_CMD_R), ERR_OK);
    assert_pose(p, 2, 5, GRID_E);
    assert_int_equal(grid_apply(&cfg, &p, GRID_CMD_R), ERR_OK);
    assert_pose(p, 2, 5, GRID_S);
    assert_int_equal(grid_apply(&cfg, &p, GRID_CMD_R), ERR_OK);
    assert_pose(p, 2, 5, GRID_W);
    assert_int_equal(grid_apply(&cfg, &p, GRID_CMD_R), ERR_OK);
    assert_pose(p, 2, 5, GRID_N);
    /* AND turns work on an edge cell facing out (they never leave the grid) */
    p = pose(0, 0, GRID_S);
    assert_int_equal(grid_apply(&cfg, &p, GRID_CMD_R), ERR_OK);
    assert_pose(p, 0, 0, GRID_W);
}

static void test_stop_changes_nothing(void **state)
{
    uint8_t h;
    (void)state;
    /* GIVEN (6, 0) facing each heading WHEN S THEN the pose is unchanged */
    for (h = GRID_N; h <= GRID_W; h++) {
        grid_pose_t p = pose(6, 0, h);
        assert_int_equal(grid_apply(&cfg, &p, GRID_CMD_S), ERR_OK);
        assert_pose(p, 6, 0, h);
    }
}

static void test_forward_off_each_edge_refused(void **state)
{
    grid_pose_t p;
    (void)state;
    /* GIVEN a robot on each edge facing out WHEN F THEN ERR_RANGE, pose unchanged */
    p = pose(3, 6, GRID_N);
    assert_int_equal(grid_apply(&cfg, &p, GRID_CMD_F), ERR_RANGE);
    assert_pose(p, 3, 6, GRID_N);
    p = pose(6, 3, GRID_E);
    assert_int_equal(grid_apply(&cfg, &p, GRID_CMD_F), ERR_RANGE);
    assert_pose(p, 6, 3, GRID_E);
    p = pose(3, 0, GRID_S);
    assert_int_equal(grid_apply(&cfg, &p, GRID_CMD_F), ERR_RANGE);
    assert_pose(p, 3, 0, GRID_S);
    p = pose(0, 3, GRID_W);
    assert_int_equal(grid_apply(&cfg, &p, GRID_CMD_F), ERR_RANGE);
    assert_pose(p, 0, 3, GRID_W);
    /* AND along an edge F is fine: (0, 0) facing N -> (0, 1); (6, 6) facing W -> (5, 6) */
    p = pose(0, 0, GRID_N);
    assert_int_equal(grid_apply(&cfg, &p, GRID_CMD_F), ERR_OK);
    assert_pose(p, 0, 1, GRID_N);
    p = pose(6, 6, GRID_W);
    assert_int_equal(grid_apply(&cfg, &p, GRID_CMD_F), ERR_OK);
    assert_pose(p, 5, 6, GRID_W);
}

static void test_apply_refuses_bad_input(void **state)
{
    grid_pose_t p = pose(3, 3, GRID_N);
    static const grid_cfg_t wide = { 3, 2, 100, 0, 0 };
    (void)state;
    /* GIVEN an unknown command 'X' or 'f' THEN ERR_INVAL, pose unchanged */
    assert_int_equal(grid_apply(&cfg, &p, 'X'), ERR_INVAL);
    assert_int_equal(grid_apply(&cfg, &p, 'f'), ERR_INVAL);
    assert_pose(p, 3, 3, GRID_N);
    /* GIVEN a pose outside the grid or a bad heading THEN ERR_INVAL */
    p = pose(7, 0, GRID_N);
    assert_int_equal(grid_apply(&cfg, &p, GRID_CMD_L), ERR_INVAL);
    assert_pose(p, 7, 0, GRID_N);
    p = pose(0, 0, 4);
    assert_int_equal(grid_apply(&cfg, &p, GRID_CMD_S), ERR_INVAL);
    /* GIVEN a 3 x 2 grid THEN (2, 1) is its NE corner: F north and east are refused */
    p = pose(2, 0, GRID_N);
    assert_int_equal(grid_apply(&wide, &p, GRID_CMD_F), ERR_OK);
    assert_pose(p, 2, 1, GRID_N);
    assert_int_equal(grid_apply(&wide, &p, GRID_CMD_F), ERR_RANGE);
    p.heading = GRID_E;
    assert_int_equal(grid_apply(&wide, &p, GRID_CMD_F), ERR_RANGE);
    assert_pose(p, 2, 1, GRID_E);
}

static void test_command_sequence(void **state)
{
    static const uint8_t cmds[] = { 'F', 'F', 'L', 'F', 'R', 'F', 'R', 'R', 'F', 'S' };
    grid_pose_t p = pose(0, 0, GRID_E);
    unsigned i;
    (void)state;
    /* GIVEN (0, 0) facing E WHEN F F L F R F R R F S (paper 003 style)
     * THEN (2,0,E) (2,1,N) (3,1,E) then a U-turn to W and back to (2, 1, W) */
    for (i = 0; i < sizeof cmds; i++)
        assert_int_equal(grid_apply(&cfg, &p, cmds[i]), ERR_OK);
    assert_pose(p, 2, 1, GRID_W);
}

static void test_cell_centre(void **state)
{
    static const grid_cfg_t centred = { 7, 7, 170, -595, -595 };
    float x = -1.0f, y = -1.0f;
    (void)state;
    /* GIVEN origin (0, 0) THEN (0,0) -> (85, 85), (6,6) -> (1105, 1105), (3,2) -> (595, 425) */
    assert_int_equal(grid_cell_centre(&cfg, 0, 0, &x, &y), ERR_OK);
    assert_near(x, 85.0f, 1e-4f);
    assert_near(y, 85.0f, 1e-4f);
    assert_int_equal(grid_cell_centre(&cfg, 6, 6, &x, &y), ERR_OK);
    assert_near(x, 1105.0f, 1e-3f);
    assert_near(y, 1105.0f, 1e-3f);
    assert_int_equal(grid_cell_centre(&cfg, 3, 2, &x, &y), ERR_OK);
    assert_near(x, 595.0f, 1e-3f);
    assert_near(y, 425.0f, 1e-3f);
    /* GIVEN the grid centred on the world origin (origin -595, -595) THEN (3,3) -> (0, 0) */
    assert_int_equal(grid_cell_centre(&centred, 3, 3, &x, &y), ERR_OK);
    assert_near(x, 0.0f, 1e-4f);
    assert_near(y, 0.0f, 1e-4f);
    /* GIVEN a cell outside THEN ERR_RANGE, outputs untouched */
    x = 42.0f;
    assert_int_equal(grid_cell_centre(&cfg, 7, 0, &x, &y), ERR_RANGE);
    assert_int_equal(grid_cell_centre(&cfg, 0, 7, &x, &y), ERR_RANGE);
    assert_near(x, 42.0f, 0.0f);
}

static void test_pose_from_world_cells(void **state)
{
    static const grid_cfg_t centred = { 7, 7, 170, -595, -595 };
    grid_pose_t p = pose(9, 9, 9);
    uint8_t c, r;
    (void)state;
    /* GIVEN every cell centre THEN that cell */
    for (c = 0; c < 7; c++)
        for (r = 0; r < 7; r++) {
            float x, y;
            assert_int_equal(grid_cell_centre(&cfg, c, r, &x, &y), ERR_OK);
            assert_int_equal(grid_pose_from_world(&cfg, x, y, 0.0f, &p), ERR_OK);
            assert_pose(p, c, r, GRID_E);
        }
    /* GIVEN points near the borders THEN the cell containing them (half-open cells) */
    assert_int_equal(grid_pose_from_world(&cfg, 0.0f, 0.0f, 0.0f, &p), ERR_OK);
    assert_pose(p, 0, 0, GRID_E);
    assert_int_equal(grid_pose_from_world(&cfg, 169.9f, 0.1f, 0.0f, &p), ERR_OK);
    assert_pose(p, 0, 0, GRID_E);
    assert_int_equal(grid_pose_from_world(&cfg, 170.0f, 339.9f, 0.0f, &p), ERR_OK);
    assert_pose(p, 1, 1, GRID_E);
    assert_int_equal(grid_pose_from_world(&cfg, 1189.9f, 1189.9f, 0.0f, &p), ERR_OK);
    assert_pose(p, 6, 6, GRID_E);
    /* GIVEN the centred grid THEN (0, 0) is cell (3, 3) and (-596, 594) is outside */
    assert_int_equal(grid_pose_from_world(&centred, 0.0f, 0.0f, 0.0f, &p), ERR_OK);
    assert_pose(p, 3, 3, GRID_E);
    assert_int_equal(grid_pose_from_world(&centred, -595.0f, 594.9f, 0.0f, &p), ERR_OK);
    assert_pose(p, 0, 6, GRID_E);
    assert_int_equal(grid_pose_from_world(&centred, -596.0f, 0.0f, 0.0f, &p), ERR_RANGE);
}

static void test_pose_from_world_outside(void **state)
{
    grid_pose_t p = pose(1, 2, GRID_S);
    (void)state;
    /* GIVEN points outside the 1190 x 1190 mm grid, or NaN THEN ERR_RANGE, pose untouched */
    assert_int_equal(grid_pose_from_world(&cfg, 1190.0f, 500.0f, 0.0f, &p), ERR_RANGE);
    assert_int_equal(grid_pose_from_world(&cfg, 500.0f, 1190.0f, 0.0f, &p), ERR_RANGE);
    assert_int_equal(grid_pose_from_world(&cfg, -0.1f, 500.0f, 0.0f, &p), ERR_RANGE);
    assert_int_equal(grid_pose_from_world(&cfg, 500.0f, -0.1f, 0.0f, &p), ERR_RANGE);
    assert_int_equal(grid_pose_from_world(&cfg, NAN, 500.0f, 0.0f, &p), ERR_RANGE);
    assert_int_equal(grid_pose_from_world(&cfg, 500.0f, INFINITY, 0.0f, &p), ERR_RANGE);
    /* GIVEN a NaN or absurd heading THEN ERR_INVAL */
    assert_int_equal(grid_pose_from_world(&cfg, 85.0f, 85.0f, NAN, &p), ERR_INVAL);
    assert_int_equal(grid_pose_from_world(&cfg, 85.0f, 85.0f, 2000.0f, &p), ERR_INVAL);
    assert_pose(p, 1, 2, GRID_S);
}

static uint8_t heading_of(float theta_rad)
{
    grid_pose_t p = pose(0, 0, 9);
    assert_int_equal(grid_pose_from_world(&cfg, 85.0f, 85.0f, theta_rad, &p), ERR_OK);
    return p.heading;
}

static void test_pose_from_world_heading(void **state)
{
    (void)state;
    /* GIVEN the four grid directions THEN E, N, W, S (both -pi and pi are W) */
    assert_int_equal(heading_of(0.0f), GRID_E);
    assert_int_equal(heading_of(PI_F / 2.0f), GRID_N);
    assert_int_equal(heading_of(PI_F), GRID_W);
    assert_int_equal(heading_of(-PI_F), GRID_W);
    assert_int_equal(heading_of(-PI_F / 2.0f), GRID_S);
    /* GIVEN headings off the grid THEN the nearest: 40 deg E, 46 deg N,
     * 135.5 deg W, -44 deg E, -46 deg S, 3.0 rad W, -3.0 rad W */
    assert_int_equal(heading_of(0.6981f), GRID_E);
    assert_int_equal(heading_of(0.8029f), GRID_N);
    assert_int_equal(heading_of(2.3649f), GRID_W);
    assert_int_equal(heading_of(-0.7679f), GRID_E);
    assert_int_equal(heading_of(-0.8029f), GRID_S);
    assert_int_equal(heading_of(3.0f), GRID_W);
    assert_int_equal(heading_of(-3.0f), GRID_W);
    /* GIVEN unwrapped angles THEN the same: 2 pi + 0.1 E, -3 pi/2 N, 5 pi/2 N, 7 pi/2 S */
    assert_int_equal(heading_of(2.0f * PI_F + 0.1f), GRID_E);
    assert_int_equal(heading_of(-1.5f * PI_F), GRID_N);
    assert_int_equal(heading_of(2.5f * PI_F), GRID_N);
    assert_int_equal(heading_of(3.5f * PI_F), GRID_S);
}

static void test_heading_rad_and_error(void **state)
{
    (void)state;
    /* GIVEN each heading THEN E 0, N pi/2, W pi, S -pi/2 */
    assert_near(grid_heading_rad(GRID_E), 0.0f, 0.0f);
    assert_near(grid_heading_rad(GRID_N), PI_F / 2.0f, 1e-6f);
    assert_near(grid_heading_rad(GRID_W), PI_F, 1e-6f);
    assert_near(grid_heading_rad(GRID_S), -PI_F / 2.0f, 1e-6f);
    /* GIVEN a robot exactly on a grid direction THEN L/R turns are +-pi/2 */
    assert_near(grid_heading_error_rad(GRID_N, 0.0f), PI_F / 2.0f, 1e-6f);    /* E, L */
    assert_near(grid_heading_error_rad(GRID_S, 0.0f), -PI_F / 2.0f, 1e-6f);   /* E, R */
    assert_near(grid_heading_error_rad(GRID_S, PI_F), PI_F / 2.0f, 1e-5f);    /* W, L */
    assert_near(grid_heading_error_rad(GRID_N, PI_F), -PI_F / 2.0f, 1e-5f);   /* W, R */
    assert_near(grid_heading_error_rad(GRID_S, -PI_F), PI_F / 2.0f, 1e-5f);   /* W as -pi, L */
    /* GIVEN a robot off the grid direction THEN the turn lands on it:
     * N at pi/2 + 0.05 -> -0.05; W from -pi + 0.02 -> -0.02 (wrapped);
     * E from 2 pi (unwrapped) -> 0; W from E -> +pi (the (-pi, pi] end) */
    assert_near(grid_heading_error_rad(GRID_N, PI_F / 2.0f + 0.05f), -0.05f, 1e-5f);
    assert_near(grid_heading_error_rad(GRID_W, -PI_F + 0.02f), -0.02f, 1e-5f);
    assert_near(grid_heading_error_rad(GRID_E, 2.0f * PI_F), 0.0f, 1e-5f);
    assert_near(grid_heading_error_rad(GRID_W, 0.0f), PI_F, 1e-5f);
}

static void test_nominal_primitives(void **state)
{
    grid_prim_t pr;
    (void)state;
    /* GIVEN each command THEN F straight 170 mm, L rotate +pi/2, R rotate -pi/2, S stop 0 ms */
    assert_int_equal(grid_primitive(&cfg, GRID_CMD_F, &pr), ERR_OK);
    assert_int_equal(pr.kind, GRID_PRIM_STRAIGHT);
    assert_near(pr.arg, 170.0f, 0.0f);
    assert_int_equal(grid_primitive(&cfg, GRID_CMD_L, &pr), ERR_OK);
    assert_int_equal(pr.kind, GRID_PRIM_ROTATE);
    assert_near(pr.arg, PI_F / 2.0f, 1e-6f);
    assert_int_equal(grid_primitive(&cfg, GRID_CMD_R, &pr), ERR_OK);
    assert_int_equal(pr.kind, GRID_PRIM_ROTATE);
    assert_near(pr.arg, -PI_F / 2.0f, 1e-6f);
    assert_int_equal(grid_primitive(&cfg, GRID_CMD_S, &pr), ERR_OK);
    assert_int_equal(pr.kind, GRID_PRIM_STOP);
    assert_near(pr.arg, 0.0f, 0.0f);
    /* GIVEN 'X' THEN ERR_INVAL, prim untouched */
    assert_int_equal(grid_primitive(&cfg, 'X', &pr), ERR_INVAL);
    assert_int_equal(pr.kind, GRID_PRIM_STOP);
}

static void test_recentre_distance(void **state)
{
    (void)state;
    /* Target cell (3, 4): centre (595, 765). */
    /* GIVEN the robot on the centre of (3, 3) facing N THEN exactly one cell, 170 mm */
    assert_near(grid_recentre_mm(&cfg, 3, 4, 595.0f, 595.0f, PI_F / 2.0f), 170.0f, 1e-3f);
    /* GIVEN a tag fix put it at (590, 610) THEN 155 mm (the 5 mm lateral error stays) */
    assert_near(grid_recentre_mm(&cfg, 3, 4, 590.0f, 610.0f, PI_F / 2.0f), 155.0f, 1e-3f);
    /* GIVEN it heads 0.05 rad left of N from (595, 595) THEN 170 cos 0.05 = 169.788 mm */
    assert_near(grid_recentre_mm(&cfg, 3, 4, 595.0f, 595.0f, PI_F / 2.0f + 0.05f), 169.788f, 1e-3f);
    /* GIVEN it overshot to (595, 780) THEN -15 mm (back up) */
    assert_near(grid_recentre_mm(&cfg, 3, 4, 595.0f, 780.0f, PI_F / 2.0f), -15.0f, 1e-3f);
    /* GIVEN heading W from (600, 425) to cell (2, 2), centre (425, 425) THEN 175 mm */
    assert_near(grid_recentre_mm(&cfg, 2, 2, 600.0f, 425.0f, PI_F), 175.0f, 1e-3f);
}

static void test_step_recentred(void **state)
{
    grid_pose_t p = pose(3, 3, GRID_N);
    grid_prim_t pr;
    const float th = PI_F / 2.0f - 0.03f;   /* 0.03 rad right of N */
    (void)state;
    /* GIVEN (3, 3) facing N and an estimate (598, 612, pi/2 - 0.03) after a tag fix
     * WHEN F THEN pose (3, 4, N), straight (595-598) cos th + (765-612) sin th = 152.841 mm */
    assert_int_equal(grid_step(&cfg, &p, GRID_CMD_F, 598.0f, 612.0f, th, &pr), ERR_OK);
    assert_pose(p, 3, 4, GRID_N);
    assert_int_equal(pr.kind, GRID_PRIM_STRAIGHT);
    assert_near(pr.arg, 152.841f, 2e-3f);
    /* WHEN L with the heading still pi/2 - 0.03 THEN (3, 4, W), rotate pi/2 + 0.03 = 1.60080 */
    assert_int_equal(grid_step(&cfg, &p, GRID_CMD_L, 595.0f, 765.0f, th, &pr), ERR_OK);
    assert_pose(p, 3, 4, GRID_W);
    assert_int_equal(pr.kind, GRID_PRIM_ROTATE);
    assert_near(pr.arg, 1.60080f, 1e-5f);
    /* GIVEN (3, 4, N) again WHEN R THEN (3, 4, E), rotate -(pi/2 - 0.03) = -1.54080 */
    p = pose(3, 4, GRID_N);
    assert_int_equal(grid_step(&cfg, &p, GRID_CMD_R, 595.0f, 765.0f, th, &pr), ERR_OK);
    assert_pose(p, 3, 4, GRID_E);
    assert_near(pr.arg, -1.54080f, 1e-5f);
    /* WHEN S THEN stop 0 ms, pose unchanged */
    assert_int_equal(grid_step(&cfg, &p, GRID_CMD_S, 595.0f, 765.0f, 0.0f, &pr), ERR_OK);
    assert_pose(p, 3, 4, GRID_E);
    assert_int_equal(pr.kind, GRID_PRIM_STOP);
    assert_near(pr.arg, 0.0f, 0.0f);
    /* GIVEN (3, 6) facing N WHEN F THEN ERR_RANGE; pose and prim unchanged */
    p = pose(3, 6, GRID_N);
    assert_int_equal(grid_step(&cfg, &p, GRID_CMD_F, 595.0f, 1105.0f, PI_F / 2.0f, &pr), ERR_RANGE);
    assert_pose(p, 3, 6, GRID_N);
    assert_int_equal(pr.kind, GRID_PRIM_STOP);
    /* GIVEN 'Q' THEN ERR_INVAL */
    assert_int_equal(grid_step(&cfg, &p, 'Q', 595.0f, 1105.0f, PI_F / 2.0f, &pr), ERR_INVAL);
    assert_pose(p, 3, 6, GRID_N);
}

static void test_recentring_closes_an_offset(void **state)
{
    static const uint8_t cmds[] = { 'F', 'L', 'F', 'R', 'F' };
    grid_pose_t p = pose(0, 0, GRID_E);
    float x = 92.0f, y = 81.0f, th = 0.04f;   /* 7 mm east, 4 mm south of (85, 85), 0.04 rad off E */
    unsigned i;
    (void)state;
    /* GIVEN an ideal robot that executes each primitive exactly (straight along
     * its heading, rotate in place), starting off the centre of (0, 0) and off E
     * WHEN F L F R F THEN it ends on the centre of (2, 1), (425, 255), heading E:
     * each F ends at the centre along the heading, each turn lands on the grid
     * direction, so two perpendicular Fs remove both offsets */
    for (i = 0; i < sizeof cmds; i++) {
        grid_prim_t pr;
        assert_int_equal(grid_step(&cfg, &p, cmds[i], x, y, th, &pr), ERR_OK);
        if (pr.kind == GRID_PRIM_STRAIGHT) {
            x += pr.arg * cosf(th);
            y += pr.arg * sinf(th);
        } else if (pr.kind == GRID_PRIM_ROTATE) {
            th += pr.arg;
        }
    }
    assert_pose(p, 2, 1, GRID_E);
    assert_near(x, 425.0f, 1e-2f);
    assert_near(y, 255.0f, 1e-2f);
    assert_near(th, 0.0f, 1e-5f);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_check_cfg),
        cmocka_unit_test(test_forward_from_every_heading),
        cmocka_unit_test(test_turns_cycle_headings),
        cmocka_unit_test(test_stop_changes_nothing),
        cmocka_unit_test(test_forward_off_each_edge_refused),
        cmocka_unit_test(test_apply_refuses_bad_input),
        cmocka_unit_test(test_command_sequence),
        cmocka_unit_test(test_cell_centre),
        cmocka_unit_test(test_pose_from_world_cells),
        cmocka_unit_test(test_pose_from_world_outside),
        cmocka_unit_test(test_pose_from_world_heading),
        cmocka_unit_test(test_heading_rad_and_error),
        cmocka_unit_test(test_nominal_primitives),
        cmocka_unit_test(test_recentre_distance),
        cmocka_unit_test(test_step_recentred),
        cmocka_unit_test(test_recentring_closes_an_offset),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
