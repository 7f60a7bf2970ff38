/* test_scenario_formation: the scenario's formation section
 * (common/scenario_formation.c): values and defaults of a good section, a
 * custom shape, and the exact "file:line: field: what" of bad ones. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <string.h>
#include <unistd.h>
#include <cmocka.h>

#include "formation.h"
#include "scenario.h"

#include "scenario_text.h"

#define HEAD "name: t\nseed: 1\nduration_s: 10\narena: {x_mm: [0, 3000], y_mm: [0, 3000], walls: false}\n" \
             "radio: {range_mm: 5000, loss_probability: 0.05, latency_ms: 20, period_ms: 100}\n"
#define ROBOTS "robots:\n" \
    "  - {id: 1, start: {x_mm: 1200, y_mm: 2880, theta_deg: -90}}\n" \
    "  - {id: 2, start: {x_mm: 800, y_mm: 2400, theta_deg: -90}}\n" \
    "  - {id: 3, start: {x_mm: 2000, y_mm: 2800, theta_deg: -90}}\n"

static void test_good_section(void **state)
{
    (void)state;
    /* GIVEN a target, two followers, line start and both switches
     * THEN the values, and the defaults of what is not given */
    assert_int_equal(load(HEAD ROBOTS
        "formation:\n"
        "  target: 1\n"
        "  followers: [3, 2]\n"
        "  start: line\n"
        "  switch: {column_within_mm: 300, wedge_below_y_mm: 1750}\n"), 0);
    assert_int_equal(scn.formation.enabled, 1);
    assert_int_equal(scn.formation.target_id, 1);
    assert_int_equal(scn.formation.n_followers, 2);
    assert_int_equal(scn.formation.follower_id[0], 3);
    assert_int_equal(scn.formation.start, FORMATION_LINE);
    assert_true(scn.formation.spacing_mm == 400.0 && scn.formation.column_spacing_mm == 300.0);
    assert_true(scn.formation.column_within_mm == 300.0);
    assert_int_equal(scn.formation.wedge_switch, 1);
    assert_true(scn.formation.wedge_below_y_mm == 1750.0);
    assert_int_equal(scn.formation.switch_by_cc, 0);       /* the robots decide unless told */
    assert_int_equal(scn.formation.cycle_ms, 1000);
    assert_true(scn.formation.v_max_mm_s == 125.0);
    assert_int_equal(scn.formation.self_assessment, 1);
    assert_int_equal(scn.formation.repulsion, 1);
    assert_int_equal(scn.formation.predict, 0);
    assert_int_equal(scn.formation.footprint_d_safe, 0);
    assert_int_equal(scenario_formation_slot(&scn.formation, 2), 1);
    assert_int_equal(scenario_formation_slot(&scn.formation, 1), -1);
    /* GIVEN no section THEN disabled */
    assert_int_equal(load(HEAD ROBOTS), 0);
    assert_int_equal(scn.formation.enabled, 0);
}

static void test_custom_and_ablations(void **state)
{
    (void)state;
    assert_int_equal(load(HEAD ROBOTS
        "formation: {target: 1, followers: [2, 3], start: custom, offsets_mm: [[-300, -250], [-300, 250]],\n"
        "            self_assessment: false, repulsion: false, predict: true, cycle_ms: 500,\n"
        "            footprint_d_safe: true}\n"), 0);
    assert_int_equal(scn.formation.footprint_d_safe, 1);
    assert_int_equal(scn.formation.start, FORMATION_CUSTOM);
    assert_true(scn.formation.offset_mm[1][0] == -300.0 && scn.formation.offset_mm[1][1] == 250.0);
    assert_int_equal(scn.formation.self_assessment, 0);
    assert_int_equal(scn.formation.repulsion, 0);
    assert_int_equal(scn.formation.predict, 1);
    assert_int_equal(scn.formation.cycle_ms, 500);
    assert_int_equal(scn.formation.wedge_switch, 0);
}

static void test_bad_sections(void **state)
{
    (void)state;
    /* GIVEN each mistake THEN exit -1 and the line and field named */
    assert_int_equal(load(HEAD ROBOTS "formation: {target: 9, followers: [2], start: line}\n"), -1);
    assert_string_equal(after_path(), ":10: formation.target: 9 is not the id of a robot of the scenario");
    assert_int_equal(load(HEAD ROBOTS "formation: {target: 1, followers: [2, 1], start: line}\n"), -1);
    assert_string_equal(after_path(), ":10: formation.followers: robot 1 is the target");
    assert_int_equal(load(HEAD ROBOTS "formation: {target: 1, followers: [2, 2], start: line}\n"), -1);
    assert_string_equal(after_path(), ":10: formation.followers: robot 2 is listed twice");
    assert_int_equal(load(HEAD ROBOTS "formation: {target: 1, followers: [2], start: circle}\n"), -1);
    assert_string_equal(after_path(),
                        ":10: formation.start: 'circle' is not line, column, wedge, diamond or custom");
    assert_int_equal(load(HEAD ROBOTS "formation: {target: 1, followers: [2], start: custom}\n"), -1);
    assert_string_equal(after_path(), ":10: formation.offsets_mm: a custom start needs offsets_mm");
    assert_int_equal(load(HEAD ROBOTS
        "formation: {target: 1, followers: [2, 3], start: custom, offsets_mm: [[0, 300]]}\n"), -1);
    assert_string_equal(after_path(), ":10: formation.offsets_mm: 1 offsets for 2 followers");
    assert_int_equal(load(HEAD ROBOTS "formation: {target: 1, followers: [2], start: line, v_max_mm_s: 200}\n"),
                     -1);
    assert_string_equal(after_path(),
                        ":10: formation.v_max_mm_s: 200 mm/s exceeds the motors' no-load speed 160 mm/s");
    assert_int_equal(load(HEAD ROBOTS "formation: {target: 1, followers: [2], start: line, cycle_ms: 1005}\n"),
                     -1);
    assert_string_equal(after_path(), ":10: formation.cycle_ms: 1005 ms is not a multiple of tick_ms 10");
    assert_int_equal(load(HEAD ROBOTS "formation: {target: 1, followers: [2], start: line, speed: 3}\n"), -1);
    assert_non_null(strstr(after_path(), "formation.speed"));
    /* GIVEN switch.by: who decides, robots or command_center, nothing else */
    assert_int_equal(load(HEAD ROBOTS "formation: {target: 1, followers: [2], start: line,\n"
                          "            switch: {by: command_center, column_within_mm: 300}}\n"), 0);
    assert_int_equal(scn.formation.switch_by_cc, 1);
    assert_int_equal(load(HEAD ROBOTS "formation: {target: 1, followers: [2], start: line,\n"
                          "            switch: {by: robots}}\n"), 0);
    assert_int_equal(scn.formation.switch_by_cc, 0);
    assert_int_equal(load(HEAD ROBOTS "formation: {target: 1, followers: [2], start: line,\n"
                          "            switch: {by: upper, column_within_mm: 300}}\n"), -1);
    assert_string_equal(after_path(), ":11: formation.switch.by: 'upper' is not robots or command_center");
    assert_int_equal(load(HEAD ROBOTS "formation: {target: 1, followers: [2], start: line,\n"
                          "            switch: {column_within_mm: 40000}}\n"), -1);
    assert_non_null(strstr(after_path(), "formation.switch.column_within_mm"));
    /* GIVEN a road wall whose end lies beyond the robots' int16 mm (centre
     * 30000, 6000 long: its end at 33000) THEN refused, not wrapped */
    assert_int_equal(load("name: t\nseed: 1\nduration_s: 10\narena: {x_mm: [0, 40000], y_mm: [0, 3000], walls: false}\n"
                          "radio: {range_mm: 5000, loss_probability: 0.05, latency_ms: 20, period_ms: 100}\n"
                          ROBOTS "obstacles:\n  - wall: {from_mm: [27000, 1800], to_mm: [33000, 1800], thickness_mm: 200}\n"
                          "formation: {target: 1, followers: [2], start: line, switch: {column_within_mm: 300}}\n"), -1);
    assert_string_equal(after_path(), ":12: formation.switch: obstacles[0] (a wall at (30000, 1800) mm) reaches "
                                      "beyond the robots' +-32767 mm (int16)");
    /* GIVEN no radio THEN refused: the followers could not hear the target */
    assert_int_equal(load("name: t\nseed: 1\nduration_s: 10\narena: {x_mm: [0, 3000], y_mm: [0, 3000]}\n"
                          ROBOTS "formation: {target: 1, followers: [2], start: line}\n"), -1);
    assert_string_equal(after_path(),
                        ":9: formation: needs a radio section: the followers hear the target on the radio");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_good_section),
        cmocka_unit_test(test_custom_and_ablations),
        cmocka_unit_test(test_bad_sections),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
