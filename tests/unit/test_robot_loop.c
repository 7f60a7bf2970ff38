/* test_robot_loop: the port shell (firmware/shell/robot_loop.c) on the
 * host build, through a fake HAL written here: inputs in (clock, encoders
 * from an ideal plant driven by the motor duties, range readings, radio
 * messages as LCM bytes made with lcm-gen's encoders), outputs checked
 * (motor duties, statuses and state broadcasts decoded with lcm-gen's
 * decoders, at their periods; a task taken and run; a position fix applied
 * or refused; peers' broadcasts in the neighbour table; a refused send
 * counted). Also holds radio_table.h's encoded lengths to lcm-gen's.
 */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <math.h>
#include <string.h>
#include <cmocka.h>

#include "assert_near.h"

#include "err.h"
#include "hal.h"
#include "robot_loop.h"
#include "ftb_formation_cmd_t.h"
#include "ftb_pose_fix_t.h"
#include "ftb_radio_msg_t.h"
#include "ftb_robot_status_t.h"
#include "ftb_task_t.h"

#define PI_F 3.14159265f
#define MM_PER_TICK (2.0f * PI_F * 30.0f / 1440.0f)   /* ROBOT_CFG_DEFAULTS' wheels */

/* ---- the fake HAL: one robot, id 5 ---- */
#define FAKE_ID 5
#define FAKE_SLOTS 16
typedef struct {
    uint8_t data[FAKE_SLOTS][96];
    int len[FAKE_SLOTS];
    int n, head;
} fake_queue_t;

static struct {
    uint32_t now_ms;
    float pos_left_mm, pos_right_mm;      /* wheel travel of the ideal plant [mm] */
    int16_t duty_left, duty_right;        /* last hal_motors_set() */
    uint8_t n_ranges;
    uint16_t range_mm[ROBOT_MAX_RANGES];
    fake_queue_t rx[HAL_CH_COUNT];        /* what the robot will receive */
    fake_queue_t tx[HAL_CH_COUNT];        /* what it sent */
    int send_rc;                          /* what hal_radio_send() returns */
} F;

int hal_init(void) { return 0; }
uint8_t hal_robot_id(void) { return FAKE_ID; }
int hal_wait_tick(void) { return 0; }
void hal_read_inputs(robot_input_t *in)
{
    in->now_ms = F.now_ms;
    in->enc_left_ticks = (uint16_t)(int32_t)floorf(F.pos_left_mm / MM_PER_TICK);
    in->enc_right_ticks = (uint16_t)(int32_t)floorf(F.pos_right_mm / MM_PER_TICK);
    in->n_ranges = F.n_ranges;
    memcpy(in->range_mm, F.range_mm, sizeof in->range_mm);
}
void hal_motors_set(int16_t l, int16_t r)
{
    F.duty_left = l;
    F.duty_right = r;
}
int hal_radio_recv(hal_channel_t ch, uint8_t *buf, uint16_t max_len)
{
    fake_queue_t *q = &F.rx[ch];
    if (q->head == q->n)
        return 0;
    int len = q->len[q->head];
    if (len > max_len)
        len = -1;
    else
        memcpy(buf, q->data[q->head], (size_t)len);
    q->head++;
    return len;
}
int hal_radio_send(hal_channel_t ch, const uint8_t *buf, uint16_t len)
{
    fake_queue_t *q = &F.tx[ch];
    if (F.send_rc != ERR_OK)
        return F.send_rc;
    if (q->n < FAKE_SLOTS) {
        memcpy(q->data[q->n], buf, len);
        q->len[q->n] = len;
    }
    q->n++;   /* counted even beyond the slots kept */
    return ERR_OK;
}
void hal_tick_done(void) {}
void hal_fault(int16_t err) { (void)err; }

static void push(hal_channel_t ch, const uint8_t *buf, int len)
{
    fake_queue_t *q = &F.rx[ch];
    assert_true(q->n < FAKE_SLOTS && len <= 96);
    memcpy(q->data[q->n], buf, (size_t)len);
    q->len[q->n++] = len;
}

static void push_task(int16_t seq, int8_t kind, int32_t arg)
{
    ftb_task_t t = { .utime = 0, .seq = seq, .kind = kind, .arg = arg, .speed_mm_s = 0 };
    uint8_t buf[64];
    int n = ftb_task_t_encode(buf, 0, sizeof buf, &t);
    assert_true(n > 0);
    push(HAL_CH_TASK, buf, n);
}

static void push_peer(ftb_radio_msg_t m)
{
    uint8_t buf[64];
    int n = ftb_radio_msg_t_encode(buf, 0, sizeof buf, &m);
    assert_true(n > 0);
    push(HAL_CH_PEER, buf, n);
}

static ftb_radio_msg_t peer(int16_t from, int16_t seq, float x_mm)
{
    ftb_radio_msg_t m = { .utime = 1000, .from_id = from, .seq = seq,
                          .kind = FTB_RADIO_MSG_T_KIND_STATE, .x_mm = x_mm, .y_mm = -250.0f,
                          .theta_rad = 1.0f, .v_mm_s = 80.0f, .w_rad_s = -0.5f, .slot = 2,
                          .role = FTB_RADIO_MSG_T_ROLE_FOLLOWER };
    return m;
}

static ftb_robot_status_t status_sent(int i)
{
    ftb_robot_status_t s;
    assert_true(i < F.tx[HAL_CH_STATUS].n && i < FAKE_SLOTS);
    assert_int_equal(ftb_robot_status_t_decode(F.tx[HAL_CH_STATUS].data[i], 0,
                                               F.tx[HAL_CH_STATUS].len[i], &s),
                     F.tx[HAL_CH_STATUS].len[i]);
    return s;
}

static robot_loop_t lp;
static robot_cfg_t cfg = ROBOT_CFG_DEFAULTS;
static const robot_loop_cfg_t lcfg = { .start_x_mm = 100.0f, .start_y_mm = 200.0f,
                                       .start_theta_rad = 0.0f, .status_period_ms = 100,
                                       .radio_period_ms = 200 };

static int setup(void **state)
{
    (void)state;
    memset(&F, 0, sizeof F);
    F.now_ms = 1000;
    robot_cfg_t d = ROBOT_CFG_DEFAULTS;
    cfg = d;
    robot_loop_reset(&lp);
    return 0;
}

/* One 10 ms control step, then the plant moves the wheels at the duty
 * (160 mm/s at full duty, no lag). */
static void step(void)
{
    assert_int_equal(robot_loop_step(&lp, &cfg, &lcfg), ERR_OK);
    F.pos_left_mm += (float)F.duty_left * 0.16f * 0.010f;
    F.pos_right_mm += (float)F.duty_right * 0.16f * 0.010f;
    F.now_ms += 10;
}

static void test_table_lengths_match_lcm_gen(void **state)
{
    (void)state;
    /* GIVEN radio_table.h's rows THEN each length is the generated one
     * (test_msg holds those to lcm-gen's) and the receive buffer takes the
     * longest a robot takes */
#define X(name, prefix, type, dir, len, per_step, handler)                          \
    assert_int_equal((len), RADIO_LEN_##name);                                    \
    assert_true((dir) == RADIO_TO_CC || RADIO_RX_MAX_LEN >= (len));
    RADIO_TABLE(X)
#undef X
    assert_int_equal(FORMATION_LINE, FTB_FORMATION_CMD_T_LINE);
    assert_int_equal(FORMATION_CUSTOM, FTB_FORMATION_CMD_T_CUSTOM);
    /* AND the firmware's names for the .lcm constants are the same numbers */
    assert_int_equal(ROBOT_TASK_STRAIGHT, FTB_TASK_T_KIND_STRAIGHT);
    assert_int_equal(ROBOT_TASK_ROTATE, FTB_TASK_T_KIND_ROTATE);
    assert_int_equal(ROBOT_TASK_STOP, FTB_TASK_T_KIND_STOP);
    assert_int_equal(ROBOT_TASK_GRID, FTB_TASK_T_KIND_GRID);
    assert_int_equal(NEIGH_KIND_STATE, FTB_RADIO_MSG_T_KIND_STATE);
    assert_int_equal(NEIGH_KIND_LEAD_REQUEST, FTB_RADIO_MSG_T_KIND_LEAD_REQUEST);
    assert_int_equal(NEIGH_KIND_LEAD_GRANT, FTB_RADIO_MSG_T_KIND_LEAD_GRANT);
    assert_int_equal(NEIGH_KIND_LEAD_RELEASE, FTB_RADIO_MSG_T_KIND_LEAD_RELEASE);
    assert_int_equal(NEIGH_KIND_COMMAND, FTB_RADIO_MSG_T_KIND_COMMAND);
    assert_int_equal(NEIGH_KIND_FORMATION, FTB_RADIO_MSG_T_KIND_FORMATION);
    assert_int_equal(NEIGH_ROLE_NONE, FTB_RADIO_MSG_T_ROLE_NONE);
    assert_int_equal(NEIGH_ROLE_LEADER, FTB_RADIO_MSG_T_ROLE_LEADER);
    assert_int_equal(NEIGH_ROLE_FOLLOWER, FTB_RADIO_MSG_T_ROLE_FOLLOWER);
    assert_int_equal(NEIGH_ROLE_TARGET, FTB_RADIO_MSG_T_ROLE_TARGET);
}

static void test_status_and_broadcast_at_their_periods(void **state)
{
    (void)state;
    /* GIVEN status every 100 ms and state broadcast every 200 ms
     * WHEN 100 steps of 10 ms (t = 1.00 .. 1.99 s)
     * THEN 10 statuses at 1.00, 1.10, ... and 5 broadcasts at 1.10, 1.30, ...
     * (half a radio period after the first status) */
    for (int k = 0; k < 100; k++)
        step();
    assert_int_equal(F.tx[HAL_CH_STATUS].n, 10);
    assert_int_equal(F.tx[HAL_CH_PEER].n, 5);
    for (int i = 0; i < 10; i++) {
        ftb_robot_status_t s = status_sent(i);
        assert_int_equal(s.robot_id, FAKE_ID);
        assert_int_equal(s.utime, (int64_t)(1000 + 100 * i) * 1000);
        assert_near(s.x_mm, 100.0f, 1e-4f);
        assert_near(s.y_mm, 200.0f, 1e-4f);
        assert_int_equal(s.next_task_seq, 0);
    }
    for (int i = 0; i < 5; i++) {
        ftb_radio_msg_t m;
        assert_int_equal(ftb_radio_msg_t_decode(F.tx[HAL_CH_PEER].data[i], 0, F.tx[HAL_CH_PEER].len[i], &m), 48);
        assert_int_equal(m.utime, (int64_t)(1100 + 200 * i) * 1000);
        assert_int_equal(m.from_id, FAKE_ID);
        assert_int_equal(m.seq, i);
        assert_int_equal(m.kind, FTB_RADIO_MSG_T_KIND_STATE);
        assert_int_equal(m.formation, 0);
        assert_int_equal(m.slot, -1);
        assert_int_equal(m.role, FTB_RADIO_MSG_T_ROLE_NONE);
        assert_near(m.x_mm, 100.0f, 1e-4f);
        assert_near(m.y_mm, 200.0f, 1e-4f);
        assert_near(m.v_mm_s, 0.0f, 1e-6f);
    }
    /* AND idle: the duties are 0 (brake) */
    assert_int_equal(F.duty_left, 0);
    assert_int_equal(F.duty_right, 0);
}

/* A formation command: line of slots (0, -400) for robot 2 and (0, +400)
 * for robot 5 (this one), nets 0 <-> 1, around target 1. */
static void push_formation(int16_t seq, int8_t net1)
{
    ftb_formation_cmd_t c = { .utime = 0, .seq = seq, .target_id = 1, .formation = FTB_FORMATION_CMD_T_LINE,
                              .n_slots = 2, .robot_id = { 2, FAKE_ID }, .forward_mm = { 0, 0 },
                              .left_mm = { -400, 400 }, .net = { 2, net1 } };
    uint8_t buf[96];
    int n = ftb_formation_cmd_t_encode(buf, 0, sizeof buf, &c);
    assert_int_equal(n, 78);
    push(HAL_CH_FORMATION, buf, n);
}

static void test_formation_command_makes_a_follower(void **state)
{
    (void)state;
    coord_default_cfg(&cfg.modes.formation.laws, 120.0f, 125.0f, 1000, 600.0f);
    /* GIVEN a command with a bad net (slot 1 does not hear slot 0 back)
     * WHEN the loop steps THEN it is refused and counted, no role */
    push_formation(1, 0);
    step();
    assert_int_equal(lp.decode_errors, 1);
    assert_int_equal(lp.robot.mode.formation.role, MODE_FORMATION_NONE);
    /* GIVEN a good command (seq 2) and the target 1 heard at (100, 200)
     * heading +x WHEN the loop steps THEN the robot keeps slot 1 as a
     * follower of target 1: its slot is (100, 600), 400 mm to its left,
     * so after 1.9 s (a 0.75 s turn of 90 deg at 125 mm/s, then straight)
     * it has driven more than 50 mm toward +y */
    push_formation(2, 1);
    ftb_radio_msg_t t = peer(1, 0, 100.0f);
    t.y_mm = 200.0f;
    t.theta_rad = 0.0f;
    t.v_mm_s = 0.0f;
    t.w_rad_s = 0.0f;
    t.role = FTB_RADIO_MSG_T_ROLE_TARGET;
    push_peer(t);
    step();
    assert_int_equal(lp.robot.mode.formation.role, MODE_FORMATION_FOLLOWER);
    assert_int_equal(lp.robot.mode.formation.target_id, 1);
    assert_int_equal(lp.robot.mode.formation.coord.slot, 1);
    /* AND an older command (seq 1, good) is ignored */
    push_formation(1, 1);
    for (int k = 0; k < 190; k++)
        step();
    assert_int_equal(lp.robot.mode.formation.seq, 2);
    assert_true(lp.robot.odom.y_mm > 250.0f);
    /* AND its broadcasts say line, slot 1, follower, with e [mm] as arg */
    ftb_radio_msg_t m;
    int last = F.tx[HAL_CH_PEER].n - 1;
    assert_true(last >= 0 && last < FAKE_SLOTS);
    assert_int_equal(ftb_radio_msg_t_decode(F.tx[HAL_CH_PEER].data[last], 0, F.tx[HAL_CH_PEER].len[last], &m), 48);
    assert_int_equal(m.formation, FTB_FORMATION_CMD_T_LINE);
    assert_int_equal(m.slot, 1);
    assert_int_equal(m.role, FTB_RADIO_MSG_T_ROLE_FOLLOWER);
    assert_true(m.arg == -1 || (m.arg > 0 && m.arg <= 400));
}

static void test_no_broadcast_without_radio(void **state)
{
    (void)state;
    robot_loop_cfg_t quiet = lcfg;
    quiet.radio_period_ms = 0;
    /* GIVEN radio_period_ms 0 (no radio section) WHEN 1 s THEN no broadcast */
    for (int k = 0; k < 100; k++)
        assert_int_equal(robot_loop_step(&lp, &cfg, &quiet), ERR_OK), F.now_ms += 10;
    assert_int_equal(F.tx[HAL_CH_PEER].n, 0);
    assert_int_equal(F.tx[HAL_CH_STATUS].n, 10);
}

static void test_task_taken_and_run(void **state)
{
    (void)state;
    /* GIVEN a 100 mm straight in the radio queue WHEN the loop steps
     * THEN it is taken (next seq 1), the motors drive forward, and the robot
     * ends it within 3 s, its estimate 100 mm ahead (+- 1 mm) */
    push_task(0, FTB_TASK_T_KIND_STRAIGHT, 100);
    step();
    step();
    assert_true(F.duty_left > 0 && F.duty_right > 0);
    for (int k = 0; k < 300; k++)
        step();
    ftb_robot_status_t s = status_sent(F.tx[HAL_CH_STATUS].n > FAKE_SLOTS ? FAKE_SLOTS - 1 : F.tx[HAL_CH_STATUS].n - 1);
    robot_status_t now;
    robot_get_status(&lp.robot, &now);
    assert_int_equal(now.next_task_seq, 1);
    assert_int_equal(now.tasks_done, 1);
    assert_near(now.x_mm, 200.0f, 1.0f);
    assert_near(now.y_mm, 200.0f, 1.0f);
    assert_int_equal(s.next_task_seq, 1);
    /* AND a malformed task (kind 9) is refused and shows in the status */
    push_task(1, 9, 100);
    for (int k = 0; k < 10; k++)
        step();
    robot_get_status(&lp.robot, &now);
    assert_int_equal(now.rejected, 1);
    assert_int_equal(now.last_error, ERR_KIND);
    assert_int_equal(now.next_task_seq, 1);
}

static void fix(int64_t ref_utime, float x, float y, float th, int8_t has_heading)
{
    ftb_pose_fix_t f = { .utime = 0, .ref_utime = ref_utime, .x_mm = x, .y_mm = y,
                         .theta_rad = th, .has_heading = has_heading };
    uint8_t buf[64];
    int n = ftb_pose_fix_t_encode(buf, 0, sizeof buf, &f);
    push(HAL_CH_POSE_FIX, buf, n);
}

static void test_pose_fix_applied_or_refused(void **state)
{
    (void)state;
    robot_status_t s;
    step();                                   /* status at t = 1.000 s */
    /* GIVEN the status of 1.000 s reported (100, 200) WHEN a fix for it says
     * (130, 190) THEN the estimate moves by (+30, -10) */
    fix(1000000, 130.0f, 190.0f, 0.0f, 0);
    step();
    robot_get_status(&lp.robot, &s);
    assert_near(s.x_mm, 130.0f, 1e-3f);
    assert_near(s.y_mm, 190.0f, 1e-3f);
    assert_int_equal(s.pose_fixes, 1);
    /* WHEN a stale fix (another status) THEN ignored, not counted as bad */
    fix(900000, 0.0f, 0.0f, 0.0f, 0);
    step();
    robot_get_status(&lp.robot, &s);
    assert_near(s.x_mm, 130.0f, 1e-3f);
    assert_int_equal(lp.decode_errors, 0);
    /* WHEN a NaN fix for the last status THEN refused, counted, pose kept */
    fix(1000000, NAN, 0.0f, 0.0f, 0);
    step();
    robot_get_status(&lp.robot, &s);
    assert_near(s.x_mm, 130.0f, 1e-3f);
    assert_int_equal(s.pose_fixes, 1);
    assert_int_equal(lp.decode_errors, 1);
    assert_int_equal(lp.last_error, ERR_INVAL);
    /* WHEN the robot is not in camera master mode THEN a good fix is refused */
    cfg.pose_fix_enabled = 0;
    fix(1000000, 0.0f, 0.0f, 0.0f, 0);
    step();
    robot_get_status(&lp.robot, &s);
    assert_near(s.x_mm, 130.0f, 1e-3f);
    assert_int_equal(lp.decode_errors, 2);
    /* AND the next status shows the refusals */
    for (int k = 0; k < 10; k++)
        step();
    ftb_robot_status_t st = status_sent(F.tx[HAL_CH_STATUS].n - 1);
    assert_int_equal(st.rejected, 2);
    assert_int_equal(st.last_error, ERR_INVAL);
}

static void test_peer_broadcasts_reach_the_neighbour_table(void **state)
{
    (void)state;
    neigh_msg_t m;
    uint32_t age_ms;
    /* GIVEN robot 2's state broadcast WHEN the loop steps at t = 1.000 s
     * THEN the table holds it in integers (mm, mrad), heard 0 ms ago */
    push_peer(peer(2, 7, 1234.4f));
    step();
    assert_int_equal(neigh_get(&lp.robot.neigh, 2, F.now_ms, &m, &age_ms), ERR_OK);
    assert_int_equal(age_ms, 10);
    assert_int_equal(m.seq, 7);
    assert_int_equal(m.x_mm, 1234);
    assert_int_equal(m.y_mm, -250);
    assert_int_equal(m.theta_mrad, 1000);
    assert_int_equal(m.v_mm_s, 80);
    assert_int_equal(m.w_mrad_s, -500);
    assert_int_equal(m.slot, 2);
    assert_int_equal(m.role, NEIGH_ROLE_FOLLOWER);
    /* WHEN one from our own id, one with a NaN, one from id 0, one from
     * 150 km away (beyond int16 mm) THEN all refused and counted */
    push_peer(peer(FAKE_ID, 1, 0.0f));
    push_peer(peer(3, 1, NAN));
    push_peer(peer(0, 1, 0.0f));
    push_peer(peer(4, 1, 1.5e8f));
    for (int k = 0; k < 4; k++)
        step();
    assert_int_equal(lp.decode_errors, 4);
    assert_int_equal(neigh_get(&lp.robot.neigh, FAKE_ID, F.now_ms, NULL, NULL), ERR_RANGE);
    assert_int_equal(neigh_get(&lp.robot.neigh, 3, F.now_ms, NULL, NULL), ERR_RANGE);
    assert_int_equal(neigh_get(&lp.robot.neigh, 4, F.now_ms, NULL, NULL), ERR_RANGE);
    assert_int_equal(lp.robot.neigh.count, 1);
}

static void test_failed_send_counted(void **state)
{
    (void)state;
    /* GIVEN a HAL whose send queue is full WHEN a status is due
     * THEN the loop counts it (send_errors, last_error ERR_FULL) */
    F.send_rc = ERR_FULL;
    for (int k = 0; k < 11; k++)               /* 1.00 .. 1.10 s */
        step();
    assert_int_equal(lp.send_errors, 3);       /* statuses of 1.00 and 1.10, broadcast of 1.10 */
    assert_int_equal(lp.last_error, ERR_FULL);
    /* AND WHEN the queue has room again THEN the next status says so */
    F.send_rc = ERR_OK;
    for (int k = 0; k < 10; k++)
        step();
    ftb_robot_status_t s = status_sent(0);
    assert_int_equal(s.last_error, ERR_FULL);
}

static void test_ranges_reach_the_core(void **state)
{
    (void)state;
    /* GIVEN two range sensors reading 500 and 731 mm WHEN a step
     * THEN the robot holds both, the rest none */
    F.n_ranges = 2;
    F.range_mm[0] = 500;
    F.range_mm[1] = 731;
    step();
    assert_int_equal(lp.robot.range_mm[0], 500);
    assert_int_equal(lp.robot.range_mm[1], 731);
    assert_int_equal(lp.robot.range_mm[2], ROBOT_RANGE_NONE);
}

static void test_garbage_counted(void **state)
{
    (void)state;
    uint8_t junk[30];
    memset(junk, 0x5a, sizeof junk);
    /* GIVEN 30 bytes that are no task (wrong hash) and a 10-byte message
     * WHEN stepped THEN both are counted as decode errors, no task taken */
    push(HAL_CH_TASK, junk, sizeof junk);
    push(HAL_CH_TASK, junk, 10);
    step();
    assert_int_equal(lp.decode_errors, 2);
    assert_int_equal(lp.last_error, ERR_DECODE);
    assert_int_equal(lp.robot.next_task_seq, 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_table_lengths_match_lcm_gen),
        cmocka_unit_test_setup(test_status_and_broadcast_at_their_periods, setup),
        cmocka_unit_test_setup(test_no_broadcast_without_radio, setup),
        cmocka_unit_test_setup(test_formation_command_makes_a_follower, setup),
        cmocka_unit_test_setup(test_task_taken_and_run, setup),
        cmocka_unit_test_setup(test_pose_fix_applied_or_refused, setup),
        cmocka_unit_test_setup(test_peer_broadcasts_reach_the_neighbour_table, setup),
        cmocka_unit_test_setup(test_failed_send_counted, setup),
        cmocka_unit_test_setup(test_ranges_reach_the_core, setup),
        cmocka_unit_test_setup(test_garbage_counted, setup),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
