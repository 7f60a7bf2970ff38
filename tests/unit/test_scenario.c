/* test_scenario: the scenario loader (common/scenario.c) on worked cases:
 * values and defaults of a good file, task list expansion, the commanded end
 * pose, and the exact "file:line: field: what" of bad files. */
#include <math.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <unistd.h>
#include <string.h>
#include <cmocka.h>

#include "scenario.h"

static scenario_t scn;   /* ~450 KB: not on the stack */
static char err[512];

static const char *write_tmp(const char *text)
{
    static char path[64];
    snprintf(path, sizeof path, "/tmp/test_scenario_%d.yaml", (int)getpid());
    FILE *f = fopen(path, "w");
    assert_non_null(f);
    fputs(text, f);
    fclose(f);
    return path;
}

static int load(const char *text) { return scenario_load(&scn, write_tmp(text), err, sizeof err); }

/* The error text after "path:" so tests need not know the temp path. */
static const char *after_path(void)
{
    const char *p = strstr(err, ".yaml:");
    return p ? p + strlen(".yaml") : err;
}

#define HEAD "name: t\nseed: 5\nduration_s: 12.5\narena: {x_mm: [0, 2000], y_mm: [-500, 1500]}\n"

static void test_good_file_values_and_defaults(void **state)
{
    (void)state;
    /* GIVEN a minimal valid file WHEN loaded THEN values are read and the rest defaulted */
    assert_int_equal(load(HEAD "robots:\n  - {id: 7, start: {x_mm: 1000, y_mm: 500, theta_deg: 90}}\n"), 0);
    assert_string_equal(scn.name, "t");
    assert_int_equal(scn.seed, 5);
    assert_true(scn.duration_s == 12.5);
    assert_int_equal(scn.tick_ms, 10);
    assert_int_equal(scn.status_period_ms, 100);
    assert_true(scn.y_min_mm == -500 && scn.y_max_mm == 1500);
    assert_int_equal(scn.walls, 1);
    assert_true(scn.model.wheel_radius_mm == 30 && scn.model.ticks_per_rev == 1440);
    assert_int_equal(scn.n_robots, 1);
    assert_int_equal(scn.robots[0].id, 7);
    assert_true(fabs(scn.robots[0].theta_rad - M_PI / 2) < 1e-12);
    assert_int_equal(scn.robots[0].n_tasks, 0);
    assert_int_equal(scenario_robot_index(&scn, 7), 0);
    assert_int_equal(scenario_robot_index(&scn, 8), -1);
}

static void test_tasks_repeat_and_commanded_end(void **state)
{
    (void)state;
    /* GIVEN a 1 m square as 2 tasks x 4 WHEN loaded THEN 8 tasks and the end is the start */
    assert_int_equal(load(HEAD "robots:\n  - id: 1\n    start: {x_mm: 300, y_mm: 300}\n"
                               "    tasks_repeat: 4\n"
                               "    tasks: [{straight_mm: 1000, speed_mm_s: 80}, {rotate_deg: 90}]\n"), 0);
    const scn_robot_t *r = &scn.robots[0];
    assert_int_equal(r->n_tasks, 8);
    assert_int_equal(r->tasks[6].kind, SCN_TASK_STRAIGHT);
    assert_true(r->tasks[6].value == 1000 && r->tasks[6].speed_mm_s == 80);
    assert_int_equal(r->tasks[7].kind, SCN_TASK_ROTATE);
    double x, y, th;
    scenario_commanded_end(&scn, r, &x, &y, &th);
    assert_true(fabs(x - 300) < 1e-9 && fabs(y - 300) < 1e-9 && fabs(th) < 1e-12);
    /* WHEN only 3 sides (CCW) THEN it ends one metre above its start, heading 270 = -90 deg */
    scn.robots[0].n_tasks = 6;
    scenario_commanded_end(&scn, r, &x, &y, &th);
    assert_true(fabs(x - 300) < 1e-9 && fabs(y - 1300) < 1e-9);
    assert_true(fabs(th + M_PI / 2) < 1e-12);
}

static void test_wrap(void **state)
{
    (void)state;
    assert_true(fabs(scenario_wrap_rad(3 * M_PI / 2) + M_PI / 2) < 1e-12);
    assert_true(fabs(scenario_wrap_rad(-M_PI) - M_PI) < 1e-12);   /* (-pi, pi] */
    assert_true(fabs(scenario_wrap_rad(7 * M_PI) - M_PI) < 1e-9);
}

static void expect_error(const char *text, const char *want)
{
    assert_int_equal(load(text), -1);
    if (strncmp(after_path(), want, strlen(want)) != 0)
        fail_msg("got '%s', want '%s...'", after_path(), want);
}

static void test_errors_name_line_and_field(void **state)
{
    (void)state;
    const char *R = "robots:\n  - {id: 1, start: {x_mm: 500, y_mm: 500}}\n";
    char buf[1024];
    expect_error("name: t\nseed: 1\narena: {x_mm: [0, 1000], y_mm: [0, 1000]}\nrobots: []\n",
                 ":1: duration_s: missing (required)");
    snprintf(buf, sizeof buf, HEAD "tick_ms: 7.5\n%s", R);
    expect_error(buf, ":5: tick_ms: expected a whole number, got 7.5");
    snprintf(buf, sizeof buf, HEAD "status_period_ms: 105\n%s", R);
    expect_error(buf, ":5: status_period_ms: 105 ms is not a multiple of tick_ms 10");
    snprintf(buf, sizeof buf, HEAD "seed: 2\n%s", R);
    expect_error(buf, ":5: seed: given twice (first on line 2)");
    snprintf(buf, sizeof buf, HEAD "robot_model: {wheel_radius_mm: -3}\n%s", R);
    expect_error(buf, ":5: robot_model.wheel_radius_mm: -3 is out of range [5, 500]");
    snprintf(buf, sizeof buf, HEAD "robot_model: {cruise_speed_mm_s: 200}\n%s", R);
    expect_error(buf, ":5: robot_model.cruise_speed_mm_s: 200 mm/s exceeds no_load_speed_mm_s 160");
    expect_error(HEAD "robots:\n  - {id: 1, start: {x_mm: 500, y_mm: 500}}\n"
                      "  - {id: 2, start: {x_mm: 550, y_mm: 500}}\n",
                 ":7: robots[1].start: overlaps robot 1: centres 50 mm apart, need 180");
    expect_error(HEAD "robots:\n  - {id: 1, start: {x_mm: 500, y_mm: 500}, tasks: [{jump_mm: 3}]}\n",
                 ":6: robots[0].tasks[0].jump_mm: unknown key");
    expect_error(HEAD "robots:\n  - {id: 1, start: {x_mm: 500, y_mm: 500}, tasks: [5]}\n",
                 ":6: robots[0].tasks[0]: expected a mapping such as {straight_mm: 1000}, got a scalar");
    expect_error(HEAD "robots:\n  - {id: 256, start: {x_mm: 500, y_mm: 500}}\n",
                 ":6: robots[0].id: 256 is out of range [1, 255]");
    expect_error("", ":1: (top): expected a mapping of scenario fields");
    expect_error("- 1\n- 2\n", ":1: (top): expected a mapping of scenario fields, got a list");
    expect_error(HEAD "arena2: 1\n", ":5: arena2: unknown key");
}

static void test_radio_section(void **state)
{
    (void)state;
    /* GIVEN no radio section THEN the radio is off */
    assert_int_equal(load(HEAD "robots:\n  - {id: 1, start: {x_mm: 500, y_mm: 500}}\n"), 0);
    assert_int_equal(scn.radio.enabled, 0);
    /* GIVEN a radio section WHEN loaded THEN values are read and period defaults to 200 ms */
    assert_int_equal(load(HEAD "radio: {range_mm: 1000, loss_probability: 0.2, latency_ms: 20}\n"
                          "robots:\n  - {id: 1, start: {x_mm: 500, y_mm: 500}}\n"), 0);
    assert_int_equal(scn.radio.enabled, 1);
    assert_true(scn.radio.range_mm == 1000 && scn.radio.loss_probability == 0.2);
    assert_true(scn.radio.latency_ms == 20 && scn.radio.period_ms == 200);
    /* a period shorter than one tick cannot be kept */
    expect_error(HEAD "radio: {range_mm: 1000, period_ms: 5}\n",
                 ":5: radio.period_ms: 5 is out of range [10, 60000]");
    expect_error(HEAD "radio: {period_ms: 100}\n", ":5: radio.range_mm: missing");
}

static void test_world_sections(void **state)
{
    (void)state;
    /* GIVEN obstacles of each kind, an object, limits and a goal WHEN loaded THEN read in mm and rad */
    assert_int_equal(load(HEAD "goal: duration\n"
                          "limits: {robot_robot_contacts: 2, min_separation_mm: 50}\n"
                          "obstacles:\n"
                          "  - box: {x_mm: 1500, y_mm: 0, size_mm: [200, 180], theta_deg: 90}\n"
                          "  - cylinder: {x_mm: 1500, y_mm: 1000, radius_mm: 40, height_mm: 400}\n"
                          "  - wall: {from_mm: [0, 1200], to_mm: [300, 1600], thickness_mm: 20}\n"
                          "objects:\n"
                          "  - {name: drill, box: {size_mm: [300, 140], height_mm: 60}, x_mm: 800, y_mm: 800,"
                          " mass_kg: 0.4, floor_mu: 0.2}\n"
                          "robots:\n  - {id: 1, start: {x_mm: 400, y_mm: 400}}\n"), 0);
    const scn_world_t *w = &scn.world;
    assert_int_equal(w->goal, SCN_GOAL_DURATION);
    assert_int_equal(w->limits.robot_robot_contacts, 2);
    assert_int_equal(w->limits.robot_wall_contacts, 0);        /* defaults */
    assert_true(w->limits.end_error_mm == 20 && w->limits.end_error_deg == 2);
    assert_true(w->limits.min_separation_mm == 50 && w->limits.saturation_s < 0);
    assert_int_equal(w->n_obstacles, 3);
    assert_int_equal(w->obstacles[0].kind, SCN_OBST_BOX);
    assert_true(fabs(w->obstacles[0].theta_rad - M_PI / 2) < 1e-12 && w->obstacles[0].length_mm == 200);
    assert_true(w->obstacles[1].kind == SCN_OBST_CYLINDER && w->obstacles[1].radius_mm == 40);
    /* height_mm: given 400, else SCN_OBSTACLE_HEIGHT_MM (100) */
    assert_true(w->obstacles[1].height_mm == 400 && w->obstacles[0].height_mm == SCN_OBSTACLE_HEIGHT_MM &&
                w->obstacles[2].height_mm == SCN_OBSTACLE_HEIGHT_MM);
    /* the wall is a 500 mm segment centred at (150, 1400), at atan2(400, 300) */
    assert_int_equal(w->obstacles[2].kind, SCN_OBST_WALL);
    assert_true(fabs(w->obstacles[2].length_mm - 500) < 1e-9 && w->obstacles[2].width_mm == 20);
    assert_true(w->obstacles[2].x_mm == 150 && w->obstacles[2].y_mm == 1400);
    assert_true(fabs(w->obstacles[2].theta_rad - atan2(400, 300)) < 1e-12);
    assert_int_equal(w->n_objects, 1);
    assert_string_equal(w->objects[0].name, "drill");
    assert_true(w->objects[0].mass_kg == 0.4 && w->objects[0].floor_mu == 0.2 && w->objects[0].height_mm == 60);
    /* distances to shapes: inside 0, off a box corner, off a cylinder */
    assert_true(scenario_obstacle_distance_mm(&w->obstacles[0], 1500, 0) == 0);
    assert_true(fabs(scenario_obstacle_distance_mm(&w->obstacles[0], 1500 + 90 + 30, 100 + 40) - 50) < 1e-9);
    assert_true(fabs(scenario_obstacle_distance_mm(&w->obstacles[1], 1500, 1100) - 60) < 1e-9);
    /* the default footprint: 150 x 130 mm rectangle (chassis and wheels) */
    double back, rad;
    scenario_footprint(&scn, &back, &rad);
    assert_true(fabs(back - 37.5) < 1e-9 && fabs(rad - hypot(75, 65)) < 1e-9);
    /* seen from the axle, for a turn in place: the back corners at hypot(112.5, 50) = 123.1 mm,
     * ahead the wheel boxes' outer corners at hypot(30, 65) = 71.6 mm (front corners 62.5 mm) */
    double back_reach, front_reach;
    scenario_turn_reach(&scn, &back_reach, &front_reach);
    assert_true(fabs(back_reach - hypot(112.5, 50)) < 1e-9 && fabs(back_reach - 123.1) < 0.05);
    assert_true(fabs(front_reach - hypot(30, 65)) < 1e-9 && fabs(front_reach - 71.6) < 0.05);

    /* and without the sections: goal tasks, 0 contacts allowed, no obstacles */
    assert_int_equal(load(HEAD "robots:\n  - {id: 1, start: {x_mm: 400, y_mm: 400}}\n"), 0);
    assert_int_equal(scn.world.goal, SCN_GOAL_TASKS);
    assert_int_equal(scn.world.n_obstacles + scn.world.n_objects, 0);
    assert_int_equal(scn.world.limits.robot_obstacle_contacts, 0);
}

static void test_world_refusals(void **state)
{
    (void)state;
    /* a robot's footprint (radius 99 mm around a point 37.5 mm behind its
     * axle) on a cylinder, an object placed in a box, a zero-length wall */
    assert_int_equal(load(HEAD "obstacles: [{cylinder: {x_mm: 480, y_mm: 400, radius_mm: 30.5}}]\n"
                          "robots:\n  - {id: 1, start: {x_mm: 400, y_mm: 400}}\n"), -1);
    assert_string_equal(after_path(), ":7: robots[0].start: robot at (400, 400) mm overlaps obstacles[0] "
                        "(a cylinder at (480, 400)): its footprint (radius 99 mm) is 87 mm from it");
    assert_int_equal(load(HEAD "obstacles: [{box: {x_mm: 1000, y_mm: 500, size_mm: [400, 400]}}]\n"
                          "objects: [{name: o, box: {size_mm: [100, 100]}, x_mm: 1000, y_mm: 500}]\n"
                          "robots:\n  - {id: 1, start: {x_mm: 400, y_mm: 400}}\n"), -1);
    assert_string_equal(after_path(), ":6: objects[0]: object 'o' at (1000, 500) mm overlaps obstacles[0]");
    assert_int_equal(load(HEAD "obstacles: [{wall: {from_mm: [5, 5], to_mm: [5, 5]}}]\n"
                          "robots:\n  - {id: 1, start: {x_mm: 400, y_mm: 400}}\n"), -1);
    assert_string_equal(after_path(), ":5: obstacles[0].wall.to_mm: the wall is 0.00 mm long (from_mm = to_mm?)");
}

static void test_calibration_and_turn_error(void **state)
{
    (void)state;
    /* GIVEN no calibration section THEN the firmware keeps the nominal model */
    assert_int_equal(load(HEAD "robots:\n  - {id: 1, start: {x_mm: 500, y_mm: 500}}\n"), 0);
    assert_int_equal(scn.calibration.enabled, 0);
    assert_true(scn.faults.turn_error_std_deg == 0);
    /* GIVEN a calibration and a turn error WHEN loaded THEN both are read */
    assert_int_equal(load(HEAD "calibration: {wheel_base_mm: 121.5, wheel_diameter_ratio: 0.98}\n"
                          "faults: {turn_error_std_deg: 3}\n"
                          "robots:\n  - {id: 1, start: {x_mm: 500, y_mm: 500}}\n"), 0);
    assert_int_equal(scn.calibration.enabled, 1);
    assert_true(scn.calibration.wheel_base_mm == 121.5 && scn.calibration.wheel_diameter_ratio == 0.98);
    assert_true(scn.faults.turn_error_std_deg == 3);
    /* a half-given calibration, an absurd ratio, the removed oracle */
    expect_error(HEAD "calibration: {wheel_base_mm: 121}\n", ":5: calibration.wheel_diameter_ratio: missing");
    expect_error(HEAD "calibration: {wheel_base_mm: 121, wheel_diameter_ratio: 3}\n",
                 ":5: calibration.wheel_diameter_ratio: 3 is out of range [0.5, 2]");
    expect_error(HEAD "faults: {turns_calibrated: true}\n", ":5: faults.turns_calibrated: unknown key");
}

static void test_camera_method(void **state)
{
    (void)state;
    const char *R = "robots:\n  - {id: 1, start: {x_mm: 500, y_mm: 500}}\n";
    char buf[512];
    /* GIVEN a camera without a method THEN the calibrated method, self-calibrated */
    snprintf(buf, sizeof buf, HEAD "%scamera: {fps: 30}\n", R);
    assert_int_equal(load(buf), 0);
    assert_int_equal(scn.camera.paper_method, 0);
    assert_int_equal(scn.camera.oracle, 0);
    /* GIVEN method: paper THEN paper 003's own method */
    snprintf(buf, sizeof buf, HEAD "%scamera: {fps: 30, method: paper}\n", R);
    assert_int_equal(load(buf), 0);
    assert_int_equal(scn.camera.paper_method, 1);
    snprintf(buf, sizeof buf, HEAD "%scamera: {method: calibrated, calibration: oracle}\n", R);
    assert_int_equal(load(buf), 0);
    assert_true(scn.camera.paper_method == 0 && scn.camera.oracle == 1);
    /* an unknown method; the paper's with a calibration, or with AprilTags: refused, line and field named */
    snprintf(buf, sizeof buf, HEAD "%scamera: {method: bbox}\n", R);
    expect_error(buf, ":7: camera.method: 'bbox' must be calibrated or paper");
    snprintf(buf, sizeof buf, HEAD "%scamera: {method: paper, calibration: self}\n", R);
    expect_error(buf, ":7: camera.calibration: 'self' with method: paper: that method calibrates from the reference");
    snprintf(buf, sizeof buf, HEAD "%scamera: {method: paper, markers: apriltag}\n", R);
    expect_error(buf, ":7: camera.method: 'paper' with markers: apriltag: paper 003's method tracks its shape");
}

static void test_missing_file(void **state)
{
    (void)state;
    assert_int_equal(scenario_load(&scn, "/nonexistent/x.yaml", err, sizeof err), -1);
    assert_string_equal(err, "/nonexistent/x.yaml: cannot open: No such file or directory");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_good_file_values_and_defaults),
        cmocka_unit_test(test_calibration_and_turn_error),
        cmocka_unit_test(test_tasks_repeat_and_commanded_end),
        cmocka_unit_test(test_wrap),
        cmocka_unit_test(test_errors_name_line_and_field),
        cmocka_unit_test(test_radio_section),
        cmocka_unit_test(test_world_sections),
        cmocka_unit_test(test_world_refusals),
        cmocka_unit_test(test_camera_method),
        cmocka_unit_test(test_missing_file),
    };
    int rc = cmocka_run_group_tests(tests, NULL, NULL);
    char path[64];
    snprintf(path, sizeof path, "/tmp/test_scenario_%d.yaml", (int)getpid());
    remove(path);
    return rc;
}
