/* test_modes: the controller-mode interface of firmware/core (modes/mode.h,
 * mode_table.h) through robot_step(): the arbiter's precedence (a task
 * that runs drives or holds the robot, else the configured mode, else it
 * brakes), the one mode a configuration names is the one that runs and
 * takes messages, a configuration naming a mode the image does not hold is
 * refused, and the table the host image is built with. Needs only the
 * core and cmocka. */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <math.h>
#include <string.h>
#include <cmocka.h>

#include "err.h"
#include "robot.h"

#define DEG_F (3.14159265f / 180.0f)

/* The default robot as a leader of the leader-follower mode: SafeWander at
 * 60 mm/s and 4 deg/s, no range sensors. */
static robot_cfg_t leader_cfg(void)
{
    robot_cfg_t c = ROBOT_CFG_DEFAULTS;
    c.modes.id = MODE_ID_LF;
    c.modes.lf = (mode_lf_cfg_t){
        .role = ROBOT_LF_LEADER, .self_id = 1, .stale_ms = 1000,
        .law_cfg = { .h_mm = 100.0f, .k1_per_s = 0.5f, .k2_per_s = 0.5f, .v_max_mm_s = 140.0f, .w_max_rad_s = 5.0f },
        .behav = { .wander_v_mm_s = 60.0f, .wander_w_rad_s = 4.0f * DEG_F, .avoid_v_mm_s = 60.0f,
                   .avoid_w_rad_s = 30.0f * DEG_F, .d_obs_mm = 800.0f, .sector_rad = 45.0f * DEG_F,
                   .wander_time_ms = 5000 },
    };
    return c;
}

/* One 10 ms step at now_ms (encoders still: the duties are the point),
 * with one peer message if m; the state broadcast's mode fields in *b. */
static void step(robot_t *r, uint32_t now_ms, const robot_task_t *t, const neigh_msg_t *m, robot_output_t *out,
                 mode_radio_t *b)
{
    static robot_input_t in;
    mode_radio_t none = MODE_RADIO_NONE;
    memset(&in, 0, sizeof in);
    in.now_ms = now_ms;
    if (t) {
        in.has_task = 1;
        in.task = *t;
    }
    if (m) {
        in.n_radio = 1;
        in.radio[0] = *m;
    }
    robot_step(r, &in, out);
    *b = none;
    assert_int_equal(robot_mode_radio(r, 0, b), 0);
}

static void test_the_host_table(void **state)
{
    (void)state;
    robot_cfg_t c = ROBOT_CFG_DEFAULTS;
    /* the host image holds every mode; the defaults run the table's first, formation */
    assert_true(MODE_TABLE_COUNT >= 3);   /* formation, lf, init002, and any later one */
    assert_int_equal(MODE_TABLE_FIRST, MODE_ID_FORMATION);
    assert_int_equal(c.modes.id, MODE_ID_FORMATION);
    assert_int_equal(MODE_TABLE_ID(&c), MODE_ID_FORMATION);
}

static void test_task_before_mode_before_brake(void **state)
{
    (void)state;
    robot_t r;
    robot_output_t out;
    mode_radio_t b;
    robot_cfg_t c = leader_cfg();
    robot_task_t stop = { .seq = 0, .kind = ROBOT_TASK_STOP, .arg = 500 };
    robot_task_t straight = { .seq = 1, .kind = ROBOT_TASK_STRAIGHT, .arg = 1000 };
    uint32_t now = 10;
    assert_int_equal(robot_init(&r, &c, 0, 0, 0, 0, 0, 0), ERR_OK);
    /* GIVEN no task THEN the mode drives (a wander: both wheels forward)
     * and its broadcast says LEADER */
    for (; now <= 200; now += 10)
        step(&r, now, 0, 0, &out, &b);
    assert_true(out.duty_left_permille > 0 && out.duty_right_permille > 0);
    assert_int_equal(r.mode.lf.behaviour, BEHAV_WANDER);
    assert_int_equal(b.role, NEIGH_ROLE_LEADER);
    /* WHEN a 500 ms STOP comes THEN it holds the robot (duty 0) for 500 ms;
     * the mode does not run (role NONE, its ramp from rest) */
    step(&r, now, &stop, 0, &out, &b);
    for (now += 10; now < 700; now += 10) {
        step(&r, now, 0, 0, &out, &b);
        assert_int_equal(out.duty_left_permille, 0);
        assert_int_equal(out.duty_right_permille, 0);
        assert_int_equal(b.role, NEIGH_ROLE_NONE);
    }
    assert_float_equal(r.mode.lf.vl_mm_s, 0.0f, 0.0f);
    /* THEN the mode drives again once it is over */
    for (; now <= 800; now += 10)
        step(&r, now, 0, 0, &out, &b);
    assert_int_equal(r.tasks_done, 1);
    assert_int_equal(b.role, NEIGH_ROLE_LEADER);
    assert_true(out.duty_left_permille > 0);
    /* WHEN a straight comes THEN the task drives: equal duties (no wander
     * turn, whose right wheel is faster), the mode's broadcast role NONE */
    step(&r, now, &straight, 0, &out, &b);
    for (now += 10; now <= 1500; now += 10)
        step(&r, now, 0, 0, &out, &b);
    assert_int_equal(r.active_kind, ROBOT_TASK_STRAIGHT);
    assert_int_equal(out.duty_left_permille, out.duty_right_permille);
    assert_int_equal(b.role, NEIGH_ROLE_NONE);
}

/* FORMATION_CMD of a line, this robot (2) in slot 1, target 1 */
static int formation_cmd(robot_t *r, int16_t seq)
{
    static const formation_offset_t off[2] = { { 0, -400 }, { 0, 400 } };
    static const uint8_t net[2] = { 2, 1 };
    mode_formation_msg_t f = { .seq = seq, .target_id = 1, .slot = 1, .self_is_target = 0 };
    mode_msg_t m = { MODE_MSG_FORMATION, 0, 0, &f };
    assert_int_equal(formation_make_custom(&f.shape, off, 2, net), ERR_OK);
    f.shape.kind = FORMATION_LINE;
    return robot_mode_msg(r, &m);
}

static void test_only_the_configured_mode_runs(void **state)
{
    (void)state;
    robot_t r;
    robot_output_t out;
    mode_radio_t b;
    robot_cfg_t c = ROBOT_CFG_DEFAULTS;
    neigh_msg_t cmd = { .from_id = 1, .kind = NEIGH_KIND_COMMAND, .peer_id = 2, .slot = -1, .v_mm_s = 50 };
    /* GIVEN the formation mode (the default) THEN a formation command is
     * taken, the robot a follower of 1 in slot 1, and its broadcast says so */
    assert_int_equal(robot_init(&r, &c, 0, 0, 0, 0, 0, 0), ERR_OK);
    assert_int_equal(formation_cmd(&r, 1), ERR_OK);
    assert_int_equal(r.mode.formation.role, MODE_FORMATION_FOLLOWER);
    assert_int_equal(formation_cmd(&r, 1), 1);            /* a repeat: ignored */
    step(&r, 10, 0, &cmd, &out, &b);
    assert_int_equal(b.formation, FORMATION_LINE);
    assert_int_equal(b.slot, 1);
    assert_int_equal(b.role, NEIGH_ROLE_FOLLOWER);
    assert_int_equal(r.neigh.count, 0);                    /* a KIND_COMMAND is never a state (neigh.h) */
    /* GIVEN the leader-follower mode (a centralized follower of 1) THEN a
     * formation command is not taken (1), the broadcast is the mode's, and
     * the mode takes the leader's KIND_COMMAND */
    c = leader_cfg();
    c.modes.lf.role = ROBOT_LF_FOLLOWER;
    c.modes.lf.self_id = 2;
    c.modes.lf.leader_id = 1;
    c.modes.lf.centralized = 1;
    assert_int_equal(robot_init(&r, &c, 0, 0, 0, 0, 0, 0), ERR_OK);
    assert_int_equal(formation_cmd(&r, 1), 1);
    step(&r, 10, 0, &cmd, &out, &b);
    assert_int_equal(b.formation, 0);
    assert_int_equal(b.slot, -1);
    assert_int_equal(b.role, NEIGH_ROLE_FOLLOWER);
    assert_int_equal(r.neigh.count, 0);
    assert_int_equal(r.mode.lf.has_central, 1);
    assert_float_equal(r.mode.lf.central.v_mm_s, 50.0f, 0.0f);
    /* GIVEN no mode THEN nothing is taken, the broadcast is the defaults',
     * the robot brakes without a task */
    c.modes.id = MODE_ID_NONE;
    assert_int_equal(robot_init(&r, &c, 0, 0, 0, 0, 0, 0), ERR_OK);
    assert_int_equal(formation_cmd(&r, 1), 1);
    step(&r, 10, 0, &cmd, &out, &b);
    assert_int_equal(b.role, NEIGH_ROLE_NONE);
    assert_int_equal(b.arg, 0);
    assert_int_equal(out.duty_left_permille, 0);
    assert_int_equal(r.neigh.count, 0);
}

static void test_a_mode_the_image_lacks_is_refused(void **state)
{
    (void)state;
    robot_t r;
    robot_cfg_t c = ROBOT_CFG_DEFAULTS;
    /* GIVEN a configuration naming mode 99 THEN robot_init refuses it */
    c.modes.id = 99;
    assert_int_equal(robot_init(&r, &c, 0, 0, 0, 0, 0, 0), ERR_INVAL);
    /* AND a mode's bad configuration is the mode's refusal */
    c = leader_cfg();
    c.modes.lf.law_cfg.h_mm = 0.0f;
    assert_int_equal(robot_init(&r, &c, 0, 0, 0, 0, 0, 0), ERR_INVAL);
    c.modes.id = MODE_ID_FORMATION;   /* the same cfg with the formation mode: the lf part unused */
    assert_int_equal(robot_init(&r, &c, 0, 0, 0, 0, 0, 0), ERR_OK);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_the_host_table),
        cmocka_unit_test(test_task_before_mode_before_brake),
        cmocka_unit_test(test_only_the_configured_mode_runs),
        cmocka_unit_test(test_a_mode_the_image_lacks_is_refused),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
