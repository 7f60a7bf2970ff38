/* test_kinematic: the kinematic physics backend through physics.h.
 * Expected numbers are worked by hand in the comments: wheel rim speed =
 * duty * 160 mm/s, v = (v_l + v_r) / 2, w = (v_r - v_l) / 120 mm. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <string.h>
#include <cmocka.h>

#include "assert_near.h"

#include "kinematic.h"
#include "physics.h"

static const phys_robot_cfg_t model = { 30, 120, 10, 150, 100, 40, 0.5, 160, 25, 1.0, 1440 };

static phys_world_t *world(int n, const phys_pose_t start[], int walls)
{
    phys_robot_cfg_t cfg[8];
    phys_arena_cfg_t arena = { 0, 3000, 0, 3000, walls, 100, 20, 0.001, 1, PHYS_SPACE_AUTO };
    char err[200];
    for (int i = 0; i < n; i++)
        cfg[i] = model;
    phys_world_t *w = phys_create(&arena, n, cfg, start, err, sizeof err);
    if (!w)
        fail_msg("phys_create: %s", err);
    return w;
}

static void test_straight_and_encoders(void **state)
{
    /* duty 0.5 both: v = 80 mm/s; after 1 s x = 500 + 80. Wheel angle
     * 80 / 30 = 2.6667 rad = 611.15 ticks of 1440 per rev -> 611 */
    phys_pose_t s = { 500, 1500, 0, 0, 0 }, p;
    phys_world_t *w = world(1, &s, 1);
    uint16_t l, r;
    (void)state;
    phys_set_duty(w, 0, 0.5, 0.5);
    phys_advance(w, 1.0);
    phys_get_pose(w, 0, &p);
    assert_near((float)p.x_mm, 580.0f, 1e-3f);
    assert_near((float)p.y_mm, 1500.0f, 1e-6f);
    assert_near((float)p.v_mm_s, 80.0f, 1e-6f);
    phys_get_encoders(w, 0, &l, &r);
    assert_int_equal(l, 611);
    assert_int_equal(r, 611);
    /* AND backwards the counters wrap below 0: -1 s more -> 0 ticks, -1 more -> 65536 - 611 */
    phys_set_duty(w, 0, -0.5, -0.5);
    phys_advance(w, 2.0);
    phys_get_encoders(w, 0, &l, &r);
    assert_int_equal(l, 65536 - 611);
    phys_destroy(w);
}

static void test_turn_and_arc(void **state)
{
    /* duty (-0.5, 0.5): w = 160 / 120 = 1.3333 rad/s, v = 0: after 1 s theta = 1.3333 */
    phys_pose_t s[2] = { { 500, 500, 0, 0, 0 }, { 1500, 1500, 0, 0, 0 } }, p;
    phys_world_t *w = world(2, s, 1);
    (void)state;
    phys_set_duty(w, 0, -0.5, 0.5);
    /* duty (0.25, 0.75): v = 80, w = 80 / 120 = 0.6667: an arc of radius 120 mm;
     * after 1 s x = 1500 + 120 sin(2/3) = 1574.204, y = 1500 + 120 (1 - cos(2/3)) = 1525.694 */
    phys_set_duty(w, 1, 0.25, 0.75);
    phys_advance(w, 1.0);
    phys_get_pose(w, 0, &p);
    assert_near((float)p.theta_rad, 1.33333f, 1e-4f);
    assert_near((float)p.x_mm, 500.0f, 1e-6f);
    phys_get_pose(w, 1, &p);
    assert_near((float)p.x_mm, 1574.204f, 0.01f);
    assert_near((float)p.y_mm, 1525.694f, 0.01f);
    assert_near((float)p.w_rad_s, 0.66667f, 1e-4f);
    phys_destroy(w);
}

static void test_head_on_robots_touch_and_stop(void **state)
{
    /* two robots 1000 mm apart (axles) drive at each other at 160 mm/s for 5 s.
     * Disc radius: max(hypot(75, 50) = 90.14, hypot(37.5 + 30, 65) = 93.71) = 93.71 mm,
     * chassis centres 37.5 mm behind the axles: they may come no closer than
     * 2 * 93.71 = 187.4 mm centre to centre; one contact */
    phys_pose_t s[2] = { { 1000, 1500, 0, 0, 0 }, { 2000, 1500, M_PI, 0, 0 } }, a, b;
    phys_world_t *w = world(2, s, 1);
    (void)state;
    phys_set_duty(w, 0, 1, 1);
    phys_set_duty(w, 1, 1, 1);
    for (int t = 0; t < 500; t++)
        phys_advance(w, 0.01);
    phys_get_pose(w, 0, &a);
    phys_get_pose(w, 1, &b);
    double ca = a.x_mm - 37.5, cb = b.x_mm + 37.5;
    assert_near((float)(cb - ca), 187.42f, 0.1f);
    assert_near((float)(a.x_mm + b.x_mm), 3000.0f, 1e-3f);   /* symmetric */
    assert_near((float)a.y_mm, 1500.0f, 1e-6f);
    /* AND the validator's queries see them pressed together, not touching a wall */
    phys_touch_t t;
    phys_advance(w, 0.01);
    assert_int_equal(phys_robots_touched(w, 0, 1), 1);
    assert_int_equal(phys_robots_touched(w, 1, 0), 1);
    assert_int_equal(phys_robots_touched(w, 0, 0), 0);
    phys_get_touch(w, 0, &t);
    assert_int_equal(t.wall, -1);
    /* WHEN they back off for a tick THEN no touch in that tick */
    phys_set_duty(w, 0, -1, -1);
    phys_set_duty(w, 1, -1, -1);
    phys_advance(w, 0.01);
    phys_advance(w, 0.01);
    assert_int_equal(phys_robots_touched(w, 0, 1), 0);
    phys_destroy(w);
}

static void test_walls_and_ray(void **state)
{
    /* a robot facing +x at x = 2800: its chassis centre is at 2762.5, so a
     * ray from it hits the wall at 3000 after 237.5 mm; another robot at
     * (2200, 1500) is seen by a ray at 180 deg: 2762.5 - (2200 - 37.5) - 93.71 = 506.3 mm */
    phys_pose_t s[2] = { { 2800, 1500, 0, 0, 0 }, { 2200, 1500, 0, 0, 0 } }, p;
    phys_world_t *w = world(2, s, 1);
    (void)state;
    assert_near((float)phys_ray_mm(w, 0, 0.0, 800), 237.5f, 1e-3f);
    assert_near((float)phys_ray_mm(w, 0, M_PI, 800), 506.29f, 0.01f);
    assert_near((float)phys_ray_mm(w, 0, M_PI / 2, 800), 800.0f, 0.0f);
    /* WHEN it drives into the wall for 5 s THEN its disc stays inside: centre <= 3000 - 93.71 */
    phys_set_duty(w, 0, 1, 1);
    phys_advance(w, 5.0);
    phys_get_pose(w, 0, &p);
    assert_near((float)(p.x_mm - 37.5), 2906.29f, 0.01f);
    phys_touch_t t;
    phys_get_touch(w, 0, &t);
    assert_int_equal(t.wall, -2);      /* pressed against the wall in the last advance */
    phys_destroy(w);
}

static void run_crowd(int n_side, double out[], int n_out)
{
    /* n_side^2 robots on a 200 mm lattice, each turning its own way */
    phys_pose_t s[64];
    int n = n_side * n_side;
    for (int i = 0; i < n; i++)
        s[i] = (phys_pose_t){ 600 + 200.0 * (i % n_side), 600 + 200.0 * (i / n_side), 0.7 * i, 0, 0 };
    phys_robot_cfg_t cfg[64];
    phys_arena_cfg_t arena = { 0, 3000, 0, 3000, 1, 100, 20, 0.001, 1, PHYS_SPACE_AUTO };
    for (int i = 0; i < n; i++)
        cfg[i] = model;
    phys_world_t *w = phys_create(&arena, n, cfg, s, NULL, 0);
    for (int t = 0; t < 300; t++) {
        for (int i = 0; i < n; i++)
            phys_set_duty(w, i, ((i * 7 + t / 50) % 5) / 4.0, ((i * 3 + t / 30) % 5) / 4.0 - 0.25);
        phys_advance(w, 0.01);
    }
    for (int i = 0; i < n && 3 * i + 2 < n_out; i++) {
        phys_pose_t p;
        phys_get_pose(w, i, &p);
        out[3 * i] = p.x_mm;
        out[3 * i + 1] = p.y_mm;
        out[3 * i + 2] = p.theta_rad;
    }
    /* no two discs overlap by more than a rounding error at the end */
    double worst = 0;
    for (int i = 0; i < n; i++)
        for (int j = i + 1; j < n; j++) {
            double d = hypot(out[3 * i] - 37.5 * cos(out[3 * i + 2]) - out[3 * j] + 37.5 * cos(out[3 * j + 2]),
                             out[3 * i + 1] - 37.5 * sin(out[3 * i + 2]) - out[3 * j + 1] + 37.5 * sin(out[3 * j + 2]));
            worst = fmax(worst, 2 * 93.71 - d);
        }
    assert_true(worst < 5.0);   /* one pass per step: neighbours pushed into each other, a few mm */
    phys_destroy(w);
}

static void test_crowd_deterministic_and_apart(void **state)
{
    /* GIVEN 49 robots milling about THEN two runs agree bit for bit */
    static double a[147], b[147];
    (void)state;
    run_crowd(7, a, 147);
    run_crowd(7, b, 147);
    assert_memory_equal(a, b, sizeof a);
}

static void test_kin_contacts_counted(void **state)
{
    /* the kinematic world counts each touching spell once */
    phys_robot_cfg_t cfg[2] = { model, model };
    phys_pose_t s[2] = { { 1000, 1500, 0, 0, 0 }, { 1400, 1500, M_PI, 0, 0 } };
    phys_arena_cfg_t arena = { 0, 3000, 0, 3000, 1, 100, 20, 0.001, 1, PHYS_SPACE_AUTO };
    kin_world_t *k = kin_create(&arena, 2, cfg, s);
    (void)state;
    assert_non_null(k);
    assert_near((float)kin_radius_mm(k, 0), 93.71f, 0.01f);
    kin_set_duty(k, 0, 1, 1);
    kin_set_duty(k, 1, 1, 1);
    kin_advance(k, 2.0);     /* they meet after (400 - 187.4) / 320 = 0.66 s and stay pressed */
    assert_int_equal(kin_robot_contacts(k), 1);
    kin_set_duty(k, 0, -1, -1);
    kin_set_duty(k, 1, -1, -1);
    kin_advance(k, 1.0);     /* apart */
    kin_set_duty(k, 0, 1, 1);
    kin_set_duty(k, 1, 1, 1);
    kin_advance(k, 2.0);     /* and again */
    assert_int_equal(kin_robot_contacts(k), 2);
    assert_int_equal(kin_wall_contacts(k), 0);
    kin_destroy(k);
}

static void test_obstacles_stop_and_ray(void **state)
{
    /* disc radius: max(hypot(75, 50), hypot(37.5 + 30, 65)) = 93.71 mm around the chassis centre,
     * 37.5 mm behind the axle. A box over x 900..1100 ahead: the ray from the centre (462.5) sees its
     * face 437.5 mm away; driving at 80 mm/s for 10 s the disc stops on the face, axle at
     * 900 - 93.71 + 37.5 = 843.79. A cylinder of 50 mm at (500, 700) ahead of a robot at (500, 400)
     * heading +y: 700 - 50 - 362.5 = 287.5 mm. */
    phys_pose_t s[2] = { { 500, 1500, 0, 0, 0 }, { 500, 400, M_PI / 2, 0, 0 } }, p;
    phys_world_t *w = world(2, s, 1);
    phys_obstacle_cfg_t box = { PHYS_SHAPE_BOX, 1000, 1500, 0, 200, 400, 0, 100, 0 };
    phys_obstacle_cfg_t cyl = { PHYS_SHAPE_CYLINDER, 500, 700, 0, 0, 0, 50, 100, 1 };
    phys_touch_t t;
    (void)state;
    assert_int_equal(phys_add_obstacle(w, &box), 0);
    assert_int_equal(phys_add_obstacle(w, &cyl), 1);
    assert_near((float)phys_ray_mm(w, 0, 0.0, 2000.0), 437.5f, 1e-3f);
    assert_near((float)phys_ray_mm(w, 1, 0.0, 2000.0), 287.5f, 1e-3f);
    assert_near((float)phys_ray_mm(w, 0, M_PI, 2000.0), 462.5f, 1e-3f);   /* the arena wall at x = 0 */
    phys_set_duty(w, 0, 0.5, 0.5);
    phys_set_duty(w, 1, 0.5, 0.5);
    phys_advance(w, 1.0);
    phys_get_touch(w, 0, &t);
    assert_int_equal(t.obstacle, -1);
    phys_advance(w, 9.0);
    phys_get_pose(w, 0, &p);
    assert_near((float)p.x_mm, 843.79f, 0.01f);
    assert_near((float)p.y_mm, 1500.0f, 1e-6f);
    phys_get_touch(w, 0, &t);
    assert_int_equal(t.obstacle, 0);   /* the box, an obstacle */
    assert_int_equal(t.wall, -1);
    phys_get_pose(w, 1, &p);           /* the cylinder counts as a wall (is_wall) */
    assert_near((float)(p.y_mm - 37.5), 700.0f - 50.0f - 93.71f, 0.01f);
    phys_get_touch(w, 1, &t);
    assert_int_equal(t.wall, 1);
    phys_destroy(w);
}

static void test_obstacle_turned_box(void **state)
{
    /* A box 200 x 200 turned 45 deg around (1000, 1500): its corner points at the robot, 141.42 mm
     * from the centre; the ray from the robot's centre (462.5) meets it at 1000 - 141.42 - 462.5. A
     * robot started inside it is pushed out by its nearest face. */
    phys_pose_t s[2] = { { 500, 1500, 0, 0, 0 }, { 1010, 1500, 0, 0, 0 } }, p;
    phys_world_t *w = world(2, s, 1);
    phys_obstacle_cfg_t box = { PHYS_SHAPE_BOX, 1000, 1500, M_PI / 4, 200, 200, 0, 100, 0 };
    (void)state;
    assert_int_equal(phys_add_obstacle(w, &box), 0);
    assert_near((float)phys_ray_mm(w, 0, 0.0, 2000.0), (float)(1000 - 100 * M_SQRT2 - 462.5), 1e-3f);
    phys_advance(w, 0.001);
    phys_get_pose(w, 1, &p);
    double cx = p.x_mm - 37.5 - 1000, cy = p.y_mm - 1500;
    /* in the box frame the disc centre is at least 100 + 93.71 from the centre along one axis */
    double u = fabs(cx * cos(M_PI / 4) + cy * sin(M_PI / 4)), v = fabs(-cx * sin(M_PI / 4) + cy * cos(M_PI / 4));
    assert_true(fmax(u, v) >= 100 + 93.70);
    phys_destroy(w);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_straight_and_encoders),
        cmocka_unit_test(test_turn_and_arc),
        cmocka_unit_test(test_head_on_robots_touch_and_stop),
        cmocka_unit_test(test_walls_and_ray),
        cmocka_unit_test(test_crowd_deterministic_and_apart),
        cmocka_unit_test(test_kin_contacts_counted),
        cmocka_unit_test(test_obstacles_stop_and_ray),
        cmocka_unit_test(test_obstacle_turned_box),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
