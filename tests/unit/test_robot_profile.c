/* test_robot_profile: the formation mode's configuration an AVR image is
 * built with (robot-profile --header, tools/launch/robot_profile_main.c,
 * which prints mode_formation_cfg_t's fields one by one) is the one the
 * host robot takes from the same scenario (robot_cfg_formation_from_scenario):
 * byte for byte, so a field added to the struct and not to the header
 * writer fails here instead of reaching the image as 0. The header is
 * build/gen/test_profile_r02.h, written by the build from
 * scenarios/paper000_track.yaml for robot 2 (mk/host.mk). */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>
#include <cmocka.h>

#include "test_profile_r02.h"   /* generated: ROBOT_P_FORMATION_CFG (first: robot_profile.h takes its values) */

#include "robot_cfg_host.h"
#include "scenario.h"

static const mode_formation_cfg_t FROM_HEADER = ROBOT_P_FORMATION_CFG;

static void test_header_is_the_hosts(void **state)
{
    (void)state;
    static scenario_t s;
    static mode_formation_cfg_t host;   /* static: its padding zero, as the header's constant's */
    char err[512];
    assert_int_equal(scenario_load(&s, "scenarios/paper000_track.yaml", err, sizeof err), 0);
    robot_cfg_formation_from_scenario(&host, &s);
    /* GIVEN the scenario's road THEN its two walls reach the image */
    assert_int_equal(FROM_HEADER.n_walls, 2);
    assert_int_equal(FROM_HEADER.decide, 1);
    assert_true(FROM_HEADER.laws.move.v_max_mm_s > 0.0f);
    /* THEN every field equals the host robot's */
    assert_int_equal(FROM_HEADER.laws.move.cycle_ms, host.laws.move.cycle_ms);
    assert_int_equal(FROM_HEADER.column_within_mm, host.column_within_mm);
    assert_memory_equal(&FROM_HEADER, &host, sizeof host);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_header_is_the_hosts),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
