/* test_odom: CMocka unit tests of firmware/core/odom against hand-worked
 * poses: straight lines, an arc, a spin in place, 16-bit counter wrap,
 * heading wrap, per-wheel sign and the window-filtered wheel speed.
 *
 * Robot of every case: wheel radius 30 mm, wheel base 120 mm, 1440 ticks per
 * revolution, so one tick is 2*pi*30/1440 = 0.1308997 mm and one wheel turn
 * is 188.4956 mm. Needs only the core and cmocka.
 */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <math.h>
#include <cmocka.h>

#include "assert_near.h"

#include "angle.h"
#include "odom.h"
#include "err.h"

#define PI_F 3.14159265f
#define MM_PER_TICK (2.0f * PI_F * 30.0f / 1440.0f)

static const odom_cfg_t cfg = {
    30.0f,   /* wheel_radius_mm */
    120.0f,  /* wheel_base_mm */
    1440,    /* ticks_per_rev */
    1, 1,    /* left_sign, right_sign */
    4,       /* speed_window [updates] */
    1.0f     /* diameter_ratio */
};

static void test_init_rejects_bad_cfg(void **state)
{
    odom_t o;
    odom_cfg_t bad = cfg;
    (void)state;
    /* GIVEN configurations with a zero radius, zero ticks, a bad sign, a bad window
     * WHEN odom_init is called THEN each is refused with ERR_INVAL */
    bad.wheel_radius_mm = 0.0f;
    assert_int_equal(odom_init(&o, &bad, 0, 0, 0), ERR_INVAL);
    bad = cfg; bad.ticks_per_rev = 0;
    assert_int_equal(odom_init(&o, &bad, 0, 0, 0), ERR_INVAL);
    bad = cfg; bad.left_sign = 0;
    assert_int_equal(odom_init(&o, &bad, 0, 0, 0), ERR_INVAL);
    bad = cfg; bad.speed_window = ODOM_SPEED_WINDOW_MAX + 1;
    assert_int_equal(odom_init(&o, &bad, 0, 0, 0), ERR_INVAL);
    bad = cfg; bad.diameter_ratio = 2.5f;      /* beyond 0.5..2 */
    assert_int_equal(odom_init(&o, &bad, 0, 0, 0), ERR_INVAL);
    bad = cfg; bad.diameter_ratio = 0.0f;      /* not set: equal wheels */
    assert_int_equal(odom_init(&o, &bad, 0, 0, 0), ERR_OK);
    assert_true(o.gain_left == 1.0f && o.gain_right == 1.0f);
    assert_int_equal(odom_init(&o, &cfg, 0, 0, 0), ERR_OK);
}

static void test_straight_one_turn(void **state)
{
    odom_t o;
    (void)state;
    /* GIVEN a robot at the origin facing +x
     * WHEN both wheels turn once (1440 ticks) in one update
     * THEN it is 2*pi*30 = 188.50 mm further along x, heading unchanged */
    assert_int_equal(odom_init(&o, &cfg, 0, 0, 0), ERR_OK);
    odom_update(&o, 1440, 1440, 1000);
    assert_near(o.x_mm, 188.4956f, 0.01f);
    assert_near(o.y_mm, 0.0f, 1e-4f);
    assert_near(o.theta_rad, 0.0f, 1e-6f);
    assert_near(odom_distance_mm(&o), 188.4956f, 0.01f);
    assert_near(odom_heading_acc_rad(&o), 0.0f, 1e-6f);
}

static void test_diameter_ratio(void **state)
{
    odom_t o;
    odom_cfg_t c = cfg;
    (void)state;
    /* GIVEN a calibrated right wheel 2 % larger than the left (E_d = 1.02)
     * WHEN both wheels count one turn (1440 ticks)
     * THEN the left travelled 188.50 * 2 / 2.02 = 186.63 mm, the right
     *      188.50 * 2.04 / 2.02 = 190.36 mm: the mean 188.50 mm ahead, turned
     *      (190.36 - 186.63) / 120 = 0.03110 rad to the left, and the wheel
     *      speeds differ by the same 2 % */
    c.diameter_ratio = 1.02f;
    assert_int_equal(odom_init(&o, &c, 0, 0, 0), ERR_OK);
    odom_update(&o, 1440, 1440, 1000);
    assert_near(odom_distance_mm(&o), 188.4956f, 0.01f);
    assert_near(odom_heading_acc_rad(&o), 0.031104f, 1e-5f);
    assert_near(o.theta_rad, 0.031104f, 1e-5f);
    assert_near(o.x_mm, 188.4956f * cosf(0.015552f) * (1.0f - 0.015552f * 0.015552f / 6.0f), 0.01f);
    assert_near(o.v_right_mm_s / o.v_left_mm_s, 1.02f, 1e-5f);
}

static void test_straight_along_heading_in_steps(void **state)
{
    odom_t o;
    uint16_t k;
    (void)state;
    /* GIVEN a robot at (100, -50) heading 60 deg
     * WHEN both wheels advance 1440 ticks in 144 updates of 10 ticks
     * THEN it moved 188.50 mm along 60 deg: (100 + 94.25, -50 + 163.24) */
    assert_int_equal(odom_init(&o, &cfg, 0, 0, 0), ERR_OK);
    odom_set_pose(&o, 100.0f, -50.0f, PI_F / 3.0f);
    for (k = 1; k <= 144; k++)
        odom_update(&o, (uint16_t)(k * 10u), (uint16_t)(k * 10u), (uint32_t)k * 10u);
    assert_near(o.x_mm, 100.0f + 94.2478f, 0.02f);
    assert_near(o.y_mm, -50.0f + 163.2423f, 0.02f);
    assert_near(o.theta_rad, PI_F / 3.0f, 1e-5f);
}

/* 540 000 updates of one tick on each wheel, 0.05 mm each, from x0 along
 * theta (the N = 50 run of paper 002: 1 ms ticks, 9 min, 27 m): the sum of
 * the float32 steps [mm] in double, i.e. the exact position odom should end
 * at, and where plain float32 += would end. */
#define LONG_STEPS 540000u
static void long_run(odom_t *o, const odom_cfg_t *c, float x0_mm, float theta_rad,
                     double *exact_x_mm, double *exact_y_mm, float *plain_x_mm)
{
    uint32_t k;
    float plain = x0_mm;
    assert_int_equal(odom_init(o, c, 0, 0, 0), ERR_OK);
    odom_set_pose(o, x0_mm, 0.0f, theta_rad);
    float step_mm = 2.0f * o->half_mm_per_tick;     /* this cfg's tick, ~0.05 mm */
    for (k = 1; k <= LONG_STEPS; k++) {
        odom_update(o, (uint16_t)k, (uint16_t)k, k);
        plain += step_mm * cosf(theta_rad);
    }
    *exact_x_mm = x0_mm + (double)LONG_STEPS * (double)(step_mm * cosf(theta_rad));
    *exact_y_mm = (double)LONG_STEPS * (double)(step_mm * sinf(theta_rad));
    *plain_x_mm = plain;
}

static void test_long_run_does_not_drift(void **state)
{
    /* a wheel of radius 0.05 * 1440 / (2 pi) = 11.459156 mm: one tick of
     * both wheels moves the axle 0.05 mm */
    odom_cfg_t c = cfg;
    odom_t o;
    double ex_mm, ey_mm;
    float plain_mm;
    (void)state;
    c.wheel_radius_mm = 11.459156f;
    /* GIVEN a robot at x = 300 mm heading +x
     * WHEN it takes 540 000 steps of 0.05 mm (27 000 mm)
     * THEN it ends at 27 300 mm within 0.1 mm (plain float32 sums went to
     * 27 424.5 mm: at 27 m a float32 step is 0.002 mm and each 0.05 mm add
     * rounds) */
    long_run(&o, &c, 300.0f, 0.0f, &ex_mm, &ey_mm, &plain_mm);
    assert_near((float)ex_mm, 27300.0f, 0.01f);    /* the steps themselves are 0.05 mm */
#if ODOM_COMPENSATED
    assert_near(o.x_mm, (float)ex_mm, 0.05f + 0.002f);  /* the carried error's bound + a float32 step */
    assert_near(o.x_mm, 27300.0f, 0.1f);
    assert_near(o.y_mm, 0.0f, 0.1f);
#endif
    assert_true(fabsf(plain_mm - 27300.0f) > 100.0f);  /* the drift this guards against */
    /* GIVEN heading 60 deg WHEN the same THEN (300 + 13 500, 23 382.7) within
     * 0.1 mm each */
    long_run(&o, &c, 300.0f, PI_F / 3.0f, &ex_mm, &ey_mm, &plain_mm);
    assert_near((float)ex_mm, 13800.0f, 0.01f);
    assert_near((float)ey_mm, 23382.686f, 0.02f);
#if ODOM_COMPENSATED
    assert_near(o.x_mm, (float)ex_mm, 0.052f);
    assert_near(o.y_mm, (float)ey_mm, 0.052f);
    /* a new pose clears the carried error: one step from it is exact */
    odom_set_pose(&o, 1000.0f, 0.0f, 0.0f);
    odom_update(&o, (uint16_t)(LONG_STEPS + 1u), (uint16_t)(LONG_STEPS + 1u), LONG_STEPS + 1u);
    assert_near(o.x_mm, 1000.05f, 1e-4f);
#endif
}

static void test_short_run_is_plain_float(void **state)
{
    /* GIVEN a robot at x = 300 mm heading +x
     * WHEN it takes 1000 steps of one tick (0.1309 mm)
     * THEN x is the plain float32 sum bit for bit (the rounding never adds up
     * to the 0.05 mm at which odom takes it back), 430.90 mm */
    odom_t o;
    float plain_mm = 300.0f;
    uint32_t k;
    (void)state;
    assert_int_equal(odom_init(&o, &cfg, 0, 0, 0), ERR_OK);
    odom_set_pose(&o, 300.0f, 0.0f, 0.0f);
    for (k = 1; k <= 1000u; k++) {
        odom_update(&o, (uint16_t)k, (uint16_t)k, k * 10u);
        plain_mm += 2.0f * o.half_mm_per_tick;
    }
    assert_true(o.x_mm == plain_mm);
    assert_near(o.x_mm, 300.0f + 130.8997f, 0.01f);
}

static void test_arc(void **state)
{
    odom_t o;
    uint16_t k;
    (void)state;
    /* GIVEN a robot at the origin facing +x
     * WHEN the left wheel turns 720 ticks (94.248 mm) and the right 1440 (188.496 mm)
     * THEN ds = 141.372 mm, dth = (188.496 - 94.248) / 120 = pi/4, radius
     *      R = ds/dth = 180 mm about (0, 180): x = R sin(pi/4) = 127.279,
     *      y = R (1 - cos(pi/4)) = 52.721, theta = pi/4 */
    assert_int_equal(odom_init(&o, &cfg, 0, 0, 0), ERR_OK);
    odom_update(&o, 720, 1440, 1000);
    assert_near(o.x_mm, 127.2792f, 0.01f);
    assert_near(o.y_mm, 52.7208f, 0.01f);
    assert_near(o.theta_rad, PI_F / 4.0f, 1e-5f);

    /* AND WHEN the same arc is driven in 72 updates of (10, 20) ticks
     * THEN the exact arc integration gives the same pose */
    assert_int_equal(odom_init(&o, &cfg, 0, 0, 0), ERR_OK);
    for (k = 1; k <= 72; k++)
        odom_update(&o, (uint16_t)(k * 10u), (uint16_t)(k * 20u), (uint32_t)k * 10u);
    assert_near(o.x_mm, 127.2792f, 0.02f);
    assert_near(o.y_mm, 52.7208f, 0.02f);
    assert_near(o.theta_rad, PI_F / 4.0f, 1e-5f);
}

static void test_spin_in_place(void **state)
{
    odom_t o;
    (void)state;
    /* GIVEN a robot at (10, 20) facing +x, counters at 0
     * WHEN the left wheel goes back 720 ticks (counter wraps to 64816) and the
     *      right forward 720
     * THEN dth = (94.248 + 94.248) / 120 = pi/2, position unchanged */
    assert_int_equal(odom_init(&o, &cfg, 0, 0, 0), ERR_OK);
    odom_set_pose(&o, 10.0f, 20.0f, 0.0f);
    odom_update(&o, (uint16_t)(65536u - 720u), 720, 1000);
    assert_near(o.theta_rad, PI_F / 2.0f, 1e-5f);
    assert_near(o.x_mm, 10.0f, 1e-4f);
    assert_near(o.y_mm, 20.0f, 1e-4f);
    assert_near(odom_distance_mm(&o), 0.0f, 1e-6f);
    assert_near(odom_heading_acc_rad(&o), PI_F / 2.0f, 1e-5f);
}

static void test_heading_wraps_but_accumulated_does_not(void **state)
{
    odom_t o;
    uint16_t k;
    (void)state;
    /* GIVEN a robot facing +x
     * WHEN it spins CCW by 1.5 turns (dth = 3*pi) in 40 updates of -/+108 ticks
     *      (each 2*108*0.1309/120 = 0.2356 rad)
     * THEN theta is wrapped to pi (in (-pi, pi]) and the accumulated
     *      heading is 3*pi = 9.4248 rad */
    assert_int_equal(odom_init(&o, &cfg, 0, 0, 0), ERR_OK);
    for (k = 1; k <= 40; k++)
        odom_update(&o, (uint16_t)(0u - k * 108u), (uint16_t)(k * 108u), (uint32_t)k * 10u);
    assert_near(odom_heading_acc_rad(&o), 3.0f * PI_F, 1e-4f);
    assert_near(fabsf(o.theta_rad), PI_F, 1e-4f);
    assert_true(o.theta_rad > -PI_F && o.theta_rad <= PI_F);
    assert_near(angle_wrap_rad(-PI_F), PI_F, 1e-6f);
    assert_near(angle_wrap_rad(7.0f), 7.0f - 2.0f * PI_F, 1e-5f);
}

static void test_counter_wrap(void **state)
{
    odom_t a, b;
    uint16_t k;
    (void)state;
    /* GIVEN one robot whose counters start at 65500 and one whose start at 0
     * WHEN both go forward 100 ticks in 10 updates (the first wraps through 65535)
     * THEN both are at x = 100 * 0.1309 = 13.090 mm with the same speed */
    assert_int_equal(odom_init(&a, &cfg, 65500, 65500, 0), ERR_OK);
    assert_int_equal(odom_init(&b, &cfg, 0, 0, 0), ERR_OK);
    for (k = 1; k <= 10; k++) {
        odom_update(&a, (uint16_t)(65500u + k * 10u), (uint16_t)(65500u + k * 10u),
                    (uint32_t)k * 10u);
        odom_update(&b, (uint16_t)(k * 10u), (uint16_t)(k * 10u), (uint32_t)k * 10u);
    }
    assert_near(a.x_mm, 13.0900f, 0.001f);
    assert_near(a.x_mm, b.x_mm, 1e-6f);
    assert_near(a.y_mm, 0.0f, 1e-6f);
    assert_int_equal(a.total_left_ticks, 100);
    assert_near(a.v_left_mm_s, b.v_left_mm_s, 1e-6f);
    /* 10 ticks per 10 ms = 130.90 mm/s */
    assert_near(a.v_left_mm_s, 130.8997f, 0.01f);
}

static void test_wheel_sign(void **state)
{
    odom_t o;
    odom_cfg_t c = cfg;
    (void)state;
    /* GIVEN a left encoder mounted mirrored (counts down going forward)
     * WHEN the left counter goes 0 -> -1440 and the right 0 -> +1440
     * THEN the robot went straight forward 188.50 mm */
    c.left_sign = -1;
    assert_int_equal(odom_init(&o, &c, 0, 0, 0), ERR_OK);
    odom_update(&o, (uint16_t)(65536u - 1440u), 1440, 1000);
    assert_near(o.x_mm, 188.4956f, 0.01f);
    assert_near(o.theta_rad, 0.0f, 1e-6f);
}

static void test_speed_window_filters_quantisation(void **state)
{
    odom_t o;
    uint32_t k;
    float worst_mm_s = 0.0f;
    (void)state;
    /* GIVEN wheels at exactly 120 mm/s (0.9167 ticks/ms), encoders counting
     *       whole ticks, 10 ms updates, window 4 (40 ms)
     * WHEN the speed is read after the window has filled
     * THEN it is within one tick per window (0.1309 mm / 40 ms = 3.27 mm/s)
     *      of 120, where one 10 ms period alone is quantised to 13.09 mm/s */
    assert_int_equal(odom_init(&o, &cfg, 0, 0, 0), ERR_OK);
    for (k = 1; k <= 200; k++) {
        uint16_t ticks = (uint16_t)floorf(120.0f * (float)k * 0.01f / MM_PER_TICK);
        odom_update(&o, ticks, ticks, k * 10u);
        if (k >= 4 && fabsf(o.v_left_mm_s - 120.0f) > worst_mm_s)
            worst_mm_s = fabsf(o.v_left_mm_s - 120.0f);
    }
    assert_true(worst_mm_s <= 3.28f);
    assert_true(worst_mm_s > 0.0f);
    assert_near(o.v_left_mm_s, o.v_right_mm_s, 1e-6f);

    /* AND GIVEN the window has filled at 120 mm/s, WHEN the wheels stop dead
     * THEN the speed reads 0 exactly after 4 updates (the window's length) */
    {
        uint16_t t = o.last_left_ticks;
        for (k = 201; k <= 204; k++)
            odom_update(&o, t, t, k * 10u);
        assert_near(o.v_left_mm_s, 0.0f, 1e-6f);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_init_rejects_bad_cfg),
        cmocka_unit_test(test_straight_one_turn),
        cmocka_unit_test(test_straight_along_heading_in_steps),
        cmocka_unit_test(test_long_run_does_not_drift),
        cmocka_unit_test(test_short_run_is_plain_float),
        cmocka_unit_test(test_arc),
        cmocka_unit_test(test_spin_in_place),
        cmocka_unit_test(test_heading_wraps_but_accumulated_does_not),
        cmocka_unit_test(test_counter_wrap),
        cmocka_unit_test(test_wheel_sign),
        cmocka_unit_test(test_diameter_ratio),
        cmocka_unit_test(test_speed_window_filters_quantisation),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
