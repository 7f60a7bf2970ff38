/* test_mode_formation: paper 000's switching decided by the robots
 * (firmware/core/modes/mode_formation.h) through robot_step(): a follower
 * in the start line that finds itself within column_within_mm of a known
 * wall decides the column (decision 2) and tells it at once on the radio
 * (KIND_FORMATION, arg 2, peer_id 0: itself), once; the column's last slot
 * below wedge_below_y_mm decides the wedge; a follower that hears a newer
 * decision takes it (the column's offsets at the configured spacing, its
 * slot kept) and relays it once naming who decided; an older or equal one
 * and a robot configured not to decide (the command center's option) do
 * nothing. Needs only the core and cmocka. */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <math.h>
#include <string.h>
#include <cmocka.h>

#include "err.h"
#include "robot.h"

/* Robot 2's configuration: the formation mode deciding, one wall
 * [500, 1500] x [1700, 1900] (centre (1000, 1800), 1000 mm long, 200 mm
 * thick), column within 300 mm, wedge below y 1750 mm, s 400, s_c 300. */
static robot_cfg_t cfg_deciding(uint8_t decide)
{
    robot_cfg_t c = ROBOT_CFG_DEFAULTS;
    mode_formation_cfg_t *f = &c.modes.formation;
    c.modes.id = MODE_ID_FORMATION;
    f->decide = decide;
    f->start_kind = FORMATION_LINE;
    const formation_cfg_t sp = { 400.0f, 300.0f };
    formation_shape_t col, wedge;
    f->n_walls = 1;
    f->wall[0] = (mode_formation_wall_t){ 500, 1500, 1700, 1900 };
    f->column_within_mm = 300;
    f->wedge_switch = 1;
    f->wedge_below_y_mm = 1750;
    assert_int_equal(formation_make(&col, FORMATION_COLUMN, &sp), ERR_OK);
    assert_int_equal(formation_make(&wedge, FORMATION_WEDGE, &sp), ERR_OK);
    for (int i = 0; i < FORMATION_BUILTIN_SLOTS; i++) {
        f->column.offset[i] = col.offset[i];
        f->column.net[i] = col.net[i];
        f->wedge.offset[i] = wedge.offset[i];
        f->wedge.net[i] = wedge.net[i];
    }
    f->shapes = 1;
    return c;
}

/* The command center's start: the built-in line, this robot in slot, seq
 * 1; robot_mode_msg()'s answer */
static int send_line(robot_t *r, int8_t slot)
{
    const formation_cfg_t sp = { 400.0f, 300.0f };
    mode_formation_msg_t f = { .seq = 1, .target_id = 1, .slot = slot, .self_is_target = 0 };
    mode_msg_t m = { MODE_MSG_FORMATION, 0, 0, &f };
    assert_int_equal(formation_make(&f.shape, FORMATION_LINE, &sp), ERR_OK);
    return robot_mode_msg(r, &m);
}

/* A test's robot: its state, its configuration, its last message at once */
typedef struct {
    robot_t r;
    robot_cfg_t c;
    mode_radio_t b;
} bot_t;

/* Robot 2 at (x, y, theta) on cfg_deciding(decide) (changed by edit if
 * given, before the start), started in the line in slot */
static bot_t *follower_at(uint8_t decide, void (*edit)(robot_cfg_t *), float x_mm, float y_mm, float theta_rad,
                          int8_t slot)
{
    static bot_t t;
    memset(&t, 0, sizeof t);
    t.c = cfg_deciding(decide);
    if (edit)
        edit(&t.c);
    assert_int_equal(robot_init(&t.r, &t.c, x_mm, y_mm, theta_rad, 0, 0, 0), ERR_OK);
    assert_int_equal(send_line(&t.r, slot), ERR_OK);
    assert_int_equal(t.r.mode.formation.role, MODE_FORMATION_FOLLOWER);
    return &t;
}

/* Robot from's KIND_FORMATION: decision arg (formation kind) decided by peer (0: from itself) */
static neigh_msg_t decision(uint8_t from, int8_t kind, int16_t peer, int16_t arg)
{
    neigh_msg_t m = { .from_id = from, .kind = NEIGH_KIND_FORMATION, .formation = kind, .slot = 1,
                      .role = NEIGH_ROLE_FOLLOWER, .peer_id = peer, .arg = arg };
    return m;
}

/* Robot 3's own decision 2: the column */
static const neigh_msg_t R3_COLUMN = { .from_id = 3, .kind = NEIGH_KIND_FORMATION, .formation = FORMATION_COLUMN,
                                       .slot = 1, .role = NEIGH_ROLE_FOLLOWER, .peer_id = 0, .arg = 2 };

/* One 10 ms step at now_ms with one radio message if m; returns 1 if the
 * robot sends a message at once (in *b) */
static int step(robot_t *r, uint32_t now_ms, const neigh_msg_t *m, mode_radio_t *b)
{
    static robot_input_t in;
    robot_output_t out;
    mode_radio_t none = MODE_RADIO_NONE;
    memset(&in, 0, sizeof in);
    in.now_ms = now_ms;
    if (m) {
        in.n_radio = 1;
        in.radio[0] = *m;
    }
    robot_step(r, &in, &out);
    *b = none;
    return robot_mode_radio(r, 1, b);
}

/* No step from from_ms to to_ms (10 ms apart) sends a message at once */
static void quiet(bot_t *t, uint32_t from_ms, uint32_t to_ms)
{
    for (uint32_t now = from_ms; now <= to_ms; now += 10)
        assert_int_equal(step(&t->r, now, 0, &t->b), 0);
}

static void test_near_the_wall_it_decides_the_column_and_tells_once(void **state)
{
    (void)state;
    bot_t *t = follower_at(1, NULL, 1000.0f, 2250.0f, -1.5708f, 0);
    /* GIVEN 350 mm from the wall (2250 - 1900) THEN no decision, nothing told */
    quiet(t, 10, 100);
    assert_int_equal(t->r.mode.formation.coord.shape.kind, FORMATION_LINE);
    assert_int_equal(t->r.mode.formation.seq, 1);
    /* WHEN its estimate is 250 mm from the wall THEN it decides the column
     * as decision 2 and tells it in the same step: KIND_FORMATION, column,
     * arg 2, peer_id 0 (itself), its slot 0 */
    odom_set_pose(&t->r.odom, 1000.0f, 2150.0f, -1.5708f);
    assert_int_equal(step(&t->r, 110, 0, &t->b), 1);
    assert_int_equal(t->b.kind, NEIGH_KIND_FORMATION);
    assert_int_equal(t->b.formation, FORMATION_COLUMN);
    assert_int_equal(t->b.arg, 2);
    assert_int_equal(t->b.peer_id, 0);
    assert_int_equal(t->b.slot, 0);
    assert_int_equal(t->r.mode.formation.seq, 2);
    /* THEN its slot is the column's first: 300 mm behind the target */
    assert_int_equal(t->r.mode.formation.coord.shape.offset[0].forward_mm, -300);
    assert_int_equal(t->r.mode.formation.coord.shape.offset[0].left_mm, 0);
    assert_int_equal(t->r.mode.formation.coord.shape.n_slots, 4);
    /* THEN it tells it once; its state broadcast says column, arg its e again */
    assert_int_equal(step(&t->r, 120, 0, &t->b), 0);
    t->b = (mode_radio_t)MODE_RADIO_NONE;
    assert_int_equal(robot_mode_radio(&t->r, 0, &t->b), 0);
    assert_int_equal(t->b.kind, NEIGH_KIND_STATE);
    assert_int_equal(t->b.formation, FORMATION_COLUMN);
    assert_int_equal(t->b.peer_id, 0);
    /* THEN nearer still: no second decision (the column is not the start) */
    odom_set_pose(&t->r.odom, 1000.0f, 1950.0f, -1.5708f);
    assert_int_equal(step(&t->r, 130, 0, &t->b), 0);
    assert_int_equal(t->r.mode.formation.seq, 2);
    /* WHEN the start shape is the column itself (start: column) THEN near
     * the wall it decides nothing: the column in force is not decided again
     * each step (no decision 3, nothing told) */
    t->c.modes.formation.start_kind = FORMATION_COLUMN;
    assert_int_equal(step(&t->r, 140, 0, &t->b), 0);
    assert_int_equal(step(&t->r, 150, 0, &t->b), 0);
    assert_int_equal(t->r.mode.formation.seq, 2);
}

static void test_the_last_slot_decides_the_wedge(void **state)
{
    (void)state;
    /* slot 3, the last of four, 1000 mm beside the wall's end (x 2500): no column of its own */
    bot_t *t = follower_at(1, NULL, 2600.0f, 2000.0f, -1.5708f, 3);
    assert_int_equal(step(&t->r, 10, &R3_COLUMN, &t->b), 1);  /* robot 3's column taken, relayed */
    assert_int_equal(t->b.peer_id, 3);
    /* GIVEN y 1760 (not below 1750) THEN no wedge */
    odom_set_pose(&t->r.odom, 1600.0f, 1760.0f, -1.5708f);
    assert_int_equal(step(&t->r, 20, 0, &t->b), 0);
    /* WHEN y 1740 THEN the wedge, decision 3, told at once by itself */
    odom_set_pose(&t->r.odom, 1600.0f, 1740.0f, -1.5708f);
    assert_int_equal(step(&t->r, 30, 0, &t->b), 1);
    assert_int_equal(t->b.formation, FORMATION_WEDGE);
    assert_int_equal(t->b.arg, 3);
    assert_int_equal(t->b.peer_id, 0);
    /* THEN slot 3's wedge offset: (-2 s, +2 s) = (-800, 800) mm */
    assert_int_equal(t->r.mode.formation.coord.shape.offset[3].forward_mm, -800);
    assert_int_equal(t->r.mode.formation.coord.shape.offset[3].left_mm, 800);
}

static void test_a_newer_decision_heard_is_taken_and_relayed(void **state)
{
    (void)state;
    neigh_msg_t col = decision(4, FORMATION_COLUMN, 5, 2);
    neigh_msg_t old = col;
    old.arg = 1;
    old.formation = FORMATION_WEDGE;
    /* far from the wall (1200 mm): it decides nothing itself */
    bot_t *t = follower_at(1, NULL, 1000.0f, 3100.0f, -1.5708f, 1);
    /* WHEN robot 4 relays robot 5's decision 2 (column) THEN it is taken:
     * slot 1's column offset (-600, 0), relayed at once naming robot 5 */
    assert_int_equal(step(&t->r, 10, &col, &t->b), 1);
    assert_int_equal(t->b.kind, NEIGH_KIND_FORMATION);
    assert_int_equal(t->b.formation, FORMATION_COLUMN);
    assert_int_equal(t->b.arg, 2);
    assert_int_equal(t->b.peer_id, 5);
    assert_int_equal(t->r.mode.formation.decided_by, 5);
    assert_int_equal(t->r.mode.formation.coord.shape.offset[1].forward_mm, -600);
    /* THEN the same decision again, or an older one: nothing taken, nothing told */
    assert_int_equal(step(&t->r, 20, &col, &t->b), 0);
    assert_int_equal(step(&t->r, 30, &old, &t->b), 0);
    assert_int_equal(t->r.mode.formation.coord.shape.kind, FORMATION_COLUMN);
    assert_int_equal(t->r.mode.formation.seq, 2);
    /* THEN a KIND_FORMATION is never a state of the neighbour table */
    assert_int_equal(t->r.neigh.count, 0);
    /* THEN a command center's repeat of the start (seq 1) is ignored */
    assert_int_equal(send_line(&t->r, 1), 1);
    assert_int_equal(t->r.mode.formation.coord.shape.kind, FORMATION_COLUMN);
}

static void test_not_deciding_it_only_listens(void **state)
{
    (void)state;
    /* 100 mm from the wall, decide 0 (switch.by command_center): no decision */
    bot_t *t = follower_at(0, NULL, 1000.0f, 2000.0f, -1.5708f, 0);
    quiet(t, 10, 200);
    assert_int_equal(t->r.mode.formation.coord.shape.kind, FORMATION_LINE);
    /* THEN a robot's decision heard is still taken (news of a decision) */
    assert_int_equal(step(&t->r, 210, &R3_COLUMN, &t->b), 1);
    assert_int_equal(t->r.mode.formation.coord.shape.kind, FORMATION_COLUMN);
}

/* the wall along y: [900, 1100] x [1300, 2300] */
static void wall_along_y(robot_cfg_t *c)
{
    c->modes.formation.wall[0] = (mode_formation_wall_t){ 900, 1100, 1300, 2300 };
}

static void no_shapes(robot_cfg_t *c)
{
    c->modes.formation.shapes = 0;
}

static void test_a_wall_along_y_and_no_shapes(void **state)
{
    (void)state;
    bot_t *t = follower_at(1, wall_along_y, 1450.0f, 1800.0f, 0.0f, 2);
    quiet(t, 10, 10);                                    /* 350 mm from its face */
    odom_set_pose(&t->r.odom, 1350.0f, 1800.0f, 0.0f);  /* 250 mm */
    assert_int_equal(step(&t->r, 20, 0, &t->b), 1);
    assert_int_equal(t->b.formation, FORMATION_COLUMN);
    /* GIVEN no shapes configured (the defaults: an image without the road's
     * configuration) THEN neither decided nor taken */
    t = follower_at(1, no_shapes, 1000.0f, 2000.0f, -1.5708f, 0);
    quiet(t, 10, 10);
    assert_int_equal(step(&t->r, 20, &R3_COLUMN, &t->b), 0);
    assert_int_equal(t->r.mode.formation.coord.shape.kind, FORMATION_LINE);
    assert_int_equal(t->r.mode.formation.seq, 1);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_near_the_wall_it_decides_the_column_and_tells_once),
        cmocka_unit_test(test_the_last_slot_decides_the_wedge),
        cmocka_unit_test(test_a_newer_decision_heard_is_taken_and_relayed),
        cmocka_unit_test(test_not_deciding_it_only_listens),
        cmocka_unit_test(test_a_wall_along_y_and_no_shapes),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
