/* test_speedctl: CMocka unit tests of firmware/core/speedctl: the
 * feed-forward term, convergence on a first-order wheel model simulated
 * here, saturation with anti-windup, and the dt = 0 case.
 *
 * Wheel model (voltage-driven DC motor with back-EMF, unloaded):
 *   dv/dt = (duty/1000 * v_noload - v) / tau,  tau = 20 ms,
 * integrated in 1 ms substeps; controller period 10 ms; the controller sees
 * the true speed. The plant's no-load speed is 140 mm/s while the
 * controller's cfg says 160, so feed-forward alone is 12.5 % short and the
 * PI must close the gap. Needs only the core and cmocka.
 */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <math.h>
#include <cmocka.h>

#include "speedctl.h"
#include "err.h"

static const speedctl_cfg_t cfg = {
    2.0f,    /* kp [permille per mm/s] */
    50.0f,   /* ki [permille per mm] */
    1.0f,    /* ff */
    160.0f,  /* no_load_speed_mm_s */
    1000,    /* duty_max_permille */
    0        /* ref_lag_ms: PI on the raw setpoint, keeps the worked numbers simple */
};

typedef struct {
    float v_mm_s;        /* wheel speed [mm/s] */
    float noload_mm_s;   /* at duty 1000 [mm/s] */
} wheel_t;

/* Advance the wheel model by 10 ms at duty [permille]. */
static void wheel_run_10ms(wheel_t *w, int16_t duty_permille)
{
    int i;
    for (i = 0; i < 10; i++)
        w->v_mm_s += ((float)duty_permille * 0.001f * w->noload_mm_s - w->v_mm_s) *
                     (0.001f / 0.020f);
}

static void test_init_rejects_bad_cfg(void **state)
{
    speedctl_t c;
    speedctl_cfg_t bad = cfg;
    (void)state;
    /* GIVEN a zero no-load speed, a duty limit over 1000, a negative gain
     * WHEN speedctl_init is called THEN ERR_INVAL */
    bad.no_load_speed_mm_s = 0.0f;
    assert_int_equal(speedctl_init(&c, &bad), ERR_INVAL);
    bad = cfg; bad.duty_max_permille = 1001;
    assert_int_equal(speedctl_init(&c, &bad), ERR_INVAL);
    bad = cfg; bad.kp_permille_per_mm_s = -1.0f;
    assert_int_equal(speedctl_init(&c, &bad), ERR_INVAL);
    assert_int_equal(speedctl_init(&c, &cfg), ERR_OK);
}

static void test_feed_forward_alone(void **state)
{
    speedctl_t c;
    (void)state;
    /* GIVEN a fresh controller
     * WHEN the setpoint is 80 mm/s and the wheel already turns at 80
     * THEN the duty is the feed-forward 80 / 160 * 1000 = 500 permille */
    assert_int_equal(speedctl_init(&c, &cfg), ERR_OK);
    assert_int_equal(speedctl_step(&c, 80.0f, 80.0f, 10), 500);
    /* AND -40 mm/s gives -250 */
    assert_int_equal(speedctl_step(&c, -40.0f, -40.0f, 10), -250);
    /* AND WHEN the wheel is 10 mm/s slow (80 set, 70 measured), dt 0
     * THEN only P adds: 500 + 2 * 10 = 520 */
    speedctl_reset(&c);
    assert_int_equal(speedctl_step(&c, 80.0f, 70.0f, 0), 520);
}

static void test_converges_on_wheel_model(void **state)
{
    speedctl_t c;
    wheel_t w = {0.0f, 140.0f};
    int k;
    int16_t duty = 0;
    (void)state;
    /* GIVEN a wheel at rest whose motor is 12.5 % weaker than the cfg says
     * WHEN the setpoint is 100 mm/s for 100 steps (1 s)
     * THEN the speed is within 0.5 mm/s of 100, and the duty near
     *      100 / 140 * 1000 = 714 permille (feed-forward alone: 625 -> 87.5 mm/s) */
    assert_int_equal(speedctl_init(&c, &cfg), ERR_OK);
    for (k = 0; k < 100; k++) {
        duty = speedctl_step(&c, 100.0f, w.v_mm_s, 10);
        wheel_run_10ms(&w, duty);
    }
    assert_true(fabsf(w.v_mm_s - 100.0f) < 0.5f);
    assert_in_range(duty, 705, 725);

    /* AND WHEN the setpoint reverses to -60 mm/s for another 100 steps
     * THEN the speed is within 0.5 mm/s of -60 */
    for (k = 0; k < 100; k++) {
        duty = speedctl_step(&c, -60.0f, w.v_mm_s, 10);
        wheel_run_10ms(&w, duty);
    }
    assert_true(fabsf(w.v_mm_s + 60.0f) < 0.5f);
}

static void test_saturation_and_anti_windup(void **state)
{
    speedctl_t c;
    wheel_t w = {0.0f, 140.0f};
    int k, first_unsat = -1;
    (void)state;
    /* GIVEN a setpoint of 300 mm/s, beyond the wheel's 140 mm/s
     * WHEN the controller runs 300 steps (3 s)
     * THEN the duty stays at duty_max = 1000 every step from the first and the
     *      integrator has not wound up (it is at most what it was before
     *      saturation: 0 here) */
    assert_int_equal(speedctl_init(&c, &cfg), ERR_OK);
    for (k = 0; k < 300; k++) {
        int16_t duty = speedctl_step(&c, 300.0f, w.v_mm_s, 10);
        assert_int_equal(duty, 1000);
        wheel_run_10ms(&w, duty);
    }
    assert_true(fabsf(w.v_mm_s - 140.0f) < 0.1f);
    assert_true(c.integ_permille <= 0.0f);

    /* AND WHEN the setpoint drops back to 100 mm/s
     * THEN the output leaves saturation within 1 step and the speed is within
     *      0.5 mm/s of 100 after 100 steps (no wound-up integrator to unwind) */
    for (k = 0; k < 100; k++) {
        int16_t duty = speedctl_step(&c, 100.0f, w.v_mm_s, 10);
        if (first_unsat < 0 && duty < 1000)
            first_unsat = k;
        wheel_run_10ms(&w, duty);
    }
    assert_int_equal(first_unsat, 0);
    assert_true(fabsf(w.v_mm_s - 100.0f) < 0.5f);
}

static void test_duty_limit_below_full(void **state)
{
    speedctl_t c;
    speedctl_cfg_t lim = cfg;
    (void)state;
    /* GIVEN duty_max 600
     * WHEN the setpoint is -150 mm/s (feed-forward -937.5) from rest
     * THEN the duty is clamped to -600 */
    lim.duty_max_permille = 600;
    assert_int_equal(speedctl_init(&c, &lim), ERR_OK);
    assert_int_equal(speedctl_step(&c, -150.0f, 0.0f, 10), -600);
    assert_true(c.integ_permille >= -600.0f && c.integ_permille <= 0.0f);
}

static void test_dt_zero_no_integration(void **state)
{
    speedctl_t c;
    int k;
    (void)state;
    /* GIVEN a constant error of 20 mm/s (setpoint 50, measured 30)
     * WHEN stepped 10 times with dt 0
     * THEN the integrator stays 0 and the duty is 312.5 + 40 -> 353 */
    assert_int_equal(speedctl_init(&c, &cfg), ERR_OK);
    for (k = 0; k < 10; k++)
        assert_int_equal(speedctl_step(&c, 50.0f, 30.0f, 0), 353);
    assert_true(c.integ_permille == 0.0f);
    /* AND one step of 10 ms adds ki * e * dt = 50 * 20 * 0.01 = 10 permille */
    assert_int_equal(speedctl_step(&c, 50.0f, 30.0f, 10), 363);
}

static void test_reference_model_lag(void **state)
{
    speedctl_t c;
    speedctl_cfg_t lag = cfg;
    wheel_t w = {0.0f, 160.0f};
    float peak_mm_s = 0.0f;
    int k;
    (void)state;
    /* GIVEN a reference lag of 30 ms and a wheel at rest
     * WHEN the setpoint steps to 100 mm/s, dt 10 ms
     * THEN the PI compares with ref = 100 * 10 / (30 + 10) = 25 mm/s:
     *      duty = 625 (ff) + 2 * 25 (P) + 50 * 25 * 0.01 (I) = 687.5 -> 688 */
    lag.ref_lag_ms = 30;
    assert_int_equal(speedctl_init(&c, &lag), ERR_OK);
    assert_int_equal(speedctl_step(&c, 100.0f, 0.0f, 10), 688);
    assert_true(fabsf(c.ref_mm_s - 25.0f) < 1e-4f);

    /* AND WHEN a true-to-cfg wheel follows a 400 mm/s^2 ramp to 120 mm/s
     * THEN it overshoots 120 by less than 2 mm/s and settles within 0.5 */
    speedctl_reset(&c);
    for (k = 1; k <= 150; k++) {
        float sp_mm_s = 4.0f * (float)k;
        int16_t duty;
        if (sp_mm_s > 120.0f)
            sp_mm_s = 120.0f;
        duty = speedctl_step(&c, sp_mm_s, w.v_mm_s, 10);
        wheel_run_10ms(&w, duty);
        if (w.v_mm_s > peak_mm_s)
            peak_mm_s = w.v_mm_s;
    }
    assert_true(peak_mm_s < 122.0f);
    assert_true(fabsf(w.v_mm_s - 120.0f) < 0.5f);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_init_rejects_bad_cfg),
        cmocka_unit_test(test_feed_forward_alone),
        cmocka_unit_test(test_converges_on_wheel_model),
        cmocka_unit_test(test_saturation_and_anti_windup),
        cmocka_unit_test(test_duty_limit_below_full),
        cmocka_unit_test(test_dt_zero_no_integration),
        cmocka_unit_test(test_reference_model_lag),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
