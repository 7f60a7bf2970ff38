/* test_trigger: CMocka unit tests of firmware/core/trigger, paper 000's
 * coordination events (A6): TRAVEL every 10 cm of odometric travel, TAG on
 * a tag read, each resetting the accumulator; worked in millimetres.
 * Needs only the core and cmocka.
 */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <math.h>
#include <cmocka.h>

#include "trigger.h"
#include "err.h"

static const trigger_cfg_t cfg10 = { TRIGGER_DEFAULT_PERIOD_MM };

static void test_init(void **state)
{
    trigger_t t;
    trigger_cfg_t bad;
    (void)state;
    /* GIVEN periods 0, -1 mm and NaN WHEN trigger_init THEN ERR_INVAL */
    bad.period_mm = 0.0f;
    assert_int_equal(trigger_init(&t, &bad), ERR_INVAL);
    bad.period_mm = -1.0f;
    assert_int_equal(trigger_init(&t, &bad), ERR_INVAL);
    bad.period_mm = NAN;
    assert_int_equal(trigger_init(&t, &bad), ERR_INVAL);
    /* GIVEN the paper's 100 mm THEN ERR_OK, empty accumulator, no events */
    assert_int_equal(trigger_init(&t, &cfg10), ERR_OK);
    assert_true(t.travel_mm == 0.0f);
    assert_int_equal(t.travel_events, 0);
    assert_int_equal(t.tag_events, 0);
}

static void test_99_mm_no_event_100_mm_event(void **state)
{
    trigger_t t;
    int i;
    (void)state;
    assert_int_equal(trigger_init(&t, &cfg10), ERR_OK);
    /* GIVEN 99 steps of 1.0 mm (9.9 cm) THEN no event */
    for (i = 0; i < 99; i++)
        assert_int_equal(trigger_update(&t, 1.0f, 0), 0);
    assert_true(fabsf(t.travel_mm - 99.0f) < 1e-4f);
    /* WHEN the 100th mm is driven THEN TRAVEL, and the accumulator is reset */
    assert_int_equal(trigger_update(&t, 1.0f, 0), TRIGGER_TRAVEL);
    assert_true(t.travel_mm == 0.0f);
    assert_int_equal(t.travel_events, 1);
    /* AND the next 10 cm start from 0: 99 mm nothing, 1 more mm TRAVEL */
    assert_int_equal(trigger_update(&t, 99.0f, 0), 0);
    assert_int_equal(trigger_update(&t, 1.0f, 0), TRIGGER_TRAVEL);
    assert_int_equal(t.travel_events, 2);
    assert_int_equal(t.tag_events, 0);
}

static void test_tenths_of_mm_reach_100(void **state)
{
    trigger_t t;
    int i;
    (void)state;
    /* GIVEN steps of 0.1 mm (not exact in float)
     * THEN no event after 999 steps (99.9 mm) and TRAVEL on the 1000th */
    assert_int_equal(trigger_init(&t, &cfg10), ERR_OK);
    for (i = 0; i < 999; i++)
        assert_int_equal(trigger_update(&t, 0.1f, 0), 0);
    assert_int_equal(trigger_update(&t, 0.1f, 0), TRIGGER_TRAVEL);
}

static void test_one_big_step_and_overshoot(void **state)
{
    trigger_t t;
    (void)state;
    /* GIVEN 98.5 mm WHEN a 3 mm step crosses 100 mm THEN one TRAVEL, and the
     * 1.5 mm overshoot is dropped (the paper's reset) */
    assert_int_equal(trigger_init(&t, &cfg10), ERR_OK);
    assert_int_equal(trigger_update(&t, 98.5f, 0), 0);
    assert_int_equal(trigger_update(&t, 3.0f, 0), TRIGGER_TRAVEL);
    assert_true(t.travel_mm == 0.0f);
    /* GIVEN a single 250 mm step THEN one TRAVEL only, accumulator 0 */
    assert_int_equal(trigger_update(&t, 250.0f, 0), TRIGGER_TRAVEL);
    assert_true(t.travel_mm == 0.0f);
    assert_int_equal(t.travel_events, 2);
}

static void test_tag_read_resets(void **state)
{
    trigger_t t;
    (void)state;
    assert_int_equal(trigger_init(&t, &cfg10), ERR_OK);
    /* GIVEN 60 mm travelled WHEN a tag is read (no travel this step)
     * THEN TAG only, and the accumulator is reset */
    assert_int_equal(trigger_update(&t, 60.0f, 0), 0);
    assert_int_equal(trigger_update(&t, 0.0f, 1), TRIGGER_TAG);
    assert_true(t.travel_mm == 0.0f);
    assert_int_equal(t.tag_events, 1);
    /* THEN 60 mm more (120 since the start) is no event; 40 more is TRAVEL */
    assert_int_equal(trigger_update(&t, 60.0f, 0), 0);
    assert_int_equal(trigger_update(&t, 40.0f, 0), TRIGGER_TRAVEL);
    assert_int_equal(t.travel_events, 1);
    /* GIVEN 99 mm WHEN the step that reaches 100 mm also reads a tag
     * THEN both bits, both counts, one reset */
    assert_int_equal(trigger_update(&t, 99.0f, 0), 0);
    assert_int_equal(trigger_update(&t, 1.0f, 1), TRIGGER_TRAVEL | TRIGGER_TAG);
    assert_int_equal(t.travel_events, 2);
    assert_int_equal(t.tag_events, 2);
    assert_true(t.travel_mm == 0.0f);
    /* AND a tag read while standing still is a TAG event each time */
    assert_int_equal(trigger_update(&t, 0.0f, 1), TRIGGER_TAG);
    assert_int_equal(t.tag_events, 3);
}

static void test_reverse_spin_and_garbage(void **state)
{
    trigger_t t;
    (void)state;
    assert_int_equal(trigger_init(&t, &cfg10), ERR_OK);
    /* GIVEN backing up: -50 mm twice THEN the magnitude counts: TRAVEL */
    assert_int_equal(trigger_update(&t, -50.0f, 0), 0);
    assert_int_equal(trigger_update(&t, -50.0f, 0), TRIGGER_TRAVEL);
    /* GIVEN spins in place (0 mm) THEN nothing accumulates */
    assert_int_equal(trigger_update(&t, 0.0f, 0), 0);
    assert_true(t.travel_mm == 0.0f);
    /* GIVEN NaN or inf travel THEN it is ignored */
    assert_int_equal(trigger_update(&t, NAN, 0), 0);
    assert_int_equal(trigger_update(&t, INFINITY, 0), 0);
    assert_true(t.travel_mm == 0.0f);
}

static void test_custom_period(void **state)
{
    static const trigger_cfg_t cfg5 = { 50.0f };
    trigger_t t;
    (void)state;
    /* GIVEN a 5 cm period THEN 49.9 mm no event, 50.0 mm TRAVEL */
    assert_int_equal(trigger_init(&t, &cfg5), ERR_OK);
    assert_int_equal(trigger_update(&t, 49.9f, 0), 0);
    assert_int_equal(trigger_update(&t, 0.1f, 0), TRIGGER_TRAVEL);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_init),
        cmocka_unit_test(test_99_mm_no_event_100_mm_event),
        cmocka_unit_test(test_tenths_of_mm_reach_100),
        cmocka_unit_test(test_one_big_step_and_overshoot),
        cmocka_unit_test(test_tag_read_resets),
        cmocka_unit_test(test_reverse_spin_and_garbage),
        cmocka_unit_test(test_custom_period),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
