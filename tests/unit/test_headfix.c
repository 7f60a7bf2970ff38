/* test_headfix: heading correction from the way between RFID fixes. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <cmocka.h>

#include "assert_near.h"

#include "err.h"
#include "headfix.h"

#define DEG_F (3.14159265f / 180.0f)

static const headfix_cfg_t cfg = { 0.5f, 250.0f, 15.0f * DEG_F };

static void test_bad_cfg(void **state)
{
    headfix_t h;
    headfix_cfg_t bad = cfg;
    (void)state;
    bad.gain = 1.5f;
    assert_int_equal(headfix_init(&h, &bad), ERR_INVAL);
    bad = cfg;
    bad.min_chord_mm = 0.0f;
    assert_int_equal(headfix_init(&h, &bad), ERR_INVAL);
    assert_int_equal(headfix_init(&h, &cfg), ERR_OK);
}

static void test_first_fix_only_anchors(void **state)
{
    headfix_t h;
    (void)state;
    /* GIVEN no fix yet WHEN the first fix comes THEN no correction */
    assert_int_equal(headfix_init(&h, &cfg), ERR_OK);
    headfix_travel(&h, 100.0f, 0.0f);
    assert_near(headfix_at_fix(&h, 300.0f, 300.0f), 0.0f, 0.0f);
    assert_int_equal(h.corrections, 0);
}

static void test_rotated_way_gives_half_the_error(void **state)
{
    headfix_t h;
    float k;
    (void)state;
    assert_int_equal(headfix_init(&h, &cfg), ERR_OK);
    (void)headfix_at_fix(&h, 0.0f, 0.0f);
    /* GIVEN the odometry moved the estimate 300 mm along 0 deg in 10 steps
     * WHEN the next fix says the robot went to (300 cos 4, 300 sin 4)
     * THEN the heading error is +4 deg and half of it, +2 deg, is returned */
    for (k = 0; k < 10; k++)
        headfix_travel(&h, 30.0f, 0.0f);
    assert_near(headfix_at_fix(&h, 300.0f * cosf(4 * DEG_F), 300.0f * sinf(4 * DEG_F)), 2.0f * DEG_F, 1e-5f);
    assert_int_equal(h.corrections, 1);
    /* AND an L-shaped way rotated by -6 deg gives -3 deg (shape does not matter) */
    headfix_travel(&h, 200.0f, 0.0f);
    headfix_travel(&h, 0.0f, 200.0f);
    {
        float c = cosf(-6 * DEG_F), s = sinf(-6 * DEG_F);
        float x0 = 300.0f * cosf(4 * DEG_F), y0 = 300.0f * sinf(4 * DEG_F);
        assert_near(headfix_at_fix(&h, x0 + 200.0f * c - 200.0f * s, y0 + 200.0f * s + 200.0f * c),
                    -3.0f * DEG_F, 1e-5f);
    }
}

static void test_short_chord_skipped_and_clamped(void **state)
{
    headfix_t h;
    (void)state;
    assert_int_equal(headfix_init(&h, &cfg), ERR_OK);
    (void)headfix_at_fix(&h, 0.0f, 0.0f);
    /* GIVEN a fix 200 mm on (< 250) WHEN it comes THEN no correction, the
     *       anchor stays, and the chord grows to the next fix at 400 mm */
    headfix_travel(&h, 200.0f, 0.0f);
    assert_near(headfix_at_fix(&h, 200.0f, 10.0f), 0.0f, 0.0f);
    headfix_travel(&h, 200.0f, 0.0f);
    /* the tags say 400 mm at atan(40/400) = 5.71 deg: half is 2.86 deg */
    assert_near(headfix_at_fix(&h, 400.0f, 40.0f), 0.5f * atanf(0.1f), 1e-5f);
    /* GIVEN a way 60 deg off (a bad read) THEN the correction is clamped to 15/2 deg */
    headfix_travel(&h, 400.0f, 0.0f);
    assert_near(headfix_at_fix(&h, 400.0f + 400.0f * cosf(60 * DEG_F), 40.0f + 400.0f * sinf(60 * DEG_F)),
                7.5f * DEG_F, 1e-5f);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_bad_cfg),
        cmocka_unit_test(test_first_fix_only_anchors),
        cmocka_unit_test(test_rotated_way_gives_half_the_error),
        cmocka_unit_test(test_short_chord_skipped_and_clamped),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
