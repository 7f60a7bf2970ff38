/* test_hal_host: the host HAL (host/robot/hal_host.c) over a real
 * LCM in process (memq://): the SIM_TICK it takes and the ones it counts and
 * ignores (another run's, forged sensors, bad radio deliveries, counts that
 * do not fit the message), each robot's sensors through hal_read_inputs(),
 * the peers' radio deliveries handed to the robots whose bit their receiver
 * mask sets (a mask of the wrong size or with a bit beyond the robots: dropped)
 * as LCM bytes, the command center's messages checked per channel, the
 * sends and the ack (run_id, robot ids). Bad messages are counted per
 * channel by common/bus (bus_bad_on()). */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <math.h>
#include <string.h>
#include <cmocka.h>

#include "assert_near.h"

#include "bus.h"
#include "err.h"
#include "hal.h"
#include "hal_host.h"
#include "ftb_pose_fix_t.h"
#include "ftb_radio_msg_t.h"
#include "ftb_sim_ack_t.h"
#include "ftb_sim_tick_t.h"
#include "ftb_task_t.h"

#define RUN_ID 77

static lcm_t *lcm;
static tx_t *tx;   /* the HAL on the memq bus, as the robot process on udpm */
static ftb_sim_ack_t last_ack;
static int n_acks;
static int n_radio_out;
static char radio_out_channel[32];

static void on_ack(const lcm_recv_buf_t *rb, const char *ch, const ftb_sim_ack_t *a, void *u)
{
    (void)rb; (void)ch; (void)u;
    n_acks++;
    last_ack.run_id = a->run_id;
    last_ack.tick = a->tick;
    last_ack.n_robots = a->n_robots;
}

static void on_radio_out(const lcm_recv_buf_t *rb, const char *ch, void *u)
{
    (void)rb; (void)u;
    n_radio_out++;
    snprintf(radio_out_channel, sizeof radio_out_channel, "%s", ch);
}

static int setup(void **state)
{
    static const int ids[2] = { 1, 2 };
    (void)state;
    lcm = lcm_create("memq://");
    assert_non_null(lcm);
    tx = tx_lcm(lcm);
    assert_non_null(tx);
    assert_int_equal(hal_host_setup(tx, "T", ids, 2, 10, 0.5, RUN_ID), 0);
    ftb_sim_ack_t_subscribe(lcm, "SIM_ACK_T", on_ack, NULL);
    lcm_subscribe(lcm, "RADIO_R.*", on_radio_out, NULL);
    n_acks = 0;
    n_radio_out = 0;
    return 0;
}

static int teardown(void **state)
{
    (void)state;
    tx_destroy(tx);
    lcm_destroy(lcm);
    return 0;
}

/* A tick for robots 1 and 2: robot 1 reads tag 9 at 5 ms before the tick,
 * two ranges; robot 2's encoders at 300/301. */
typedef struct {
    ftb_sim_tick_t t;
    ftb_sim_robot_sensors_t s[3];
    ftb_truth_pose_t truth[3];
    float ranges[2];
    ftb_sim_radio_rx_t rx[4];
    int16_t to[4][2];   /* receiver masks: a bit per entry of robots[] */
} tick_t;

static void make_tick(tick_t *k, int32_t tick)
{
    memset(k, 0, sizeof *k);
    k->ranges[0] = 512.4f;
    k->ranges[1] = 2000.0f;
    k->s[0] = (ftb_sim_robot_sensors_t){ .robot_id = 1, .encoder = { .left_ticks = 100, .right_ticks = 65535 },
                                         .rfid_tag_id = 9, .rfid_read_utime = tick * 10000LL - 5000,
                                         .n_ranges = 2, .range_mm = k->ranges };
    k->s[1] = (ftb_sim_robot_sensors_t){ .robot_id = 2, .encoder = { .left_ticks = 300, .right_ticks = 301 } };
    k->truth[0].robot_id = 1;
    k->truth[1].robot_id = 2;
    k->t = (ftb_sim_tick_t){ .utime = tick * 10000LL, .run_id = RUN_ID, .tick = tick, .period_us = 10000,
                             .n_robots = 2, .robots = k->s, .truth = k->truth };
}

static void add_radio(tick_t *k, int16_t from, int16_t to, float x_mm)
{
    int j = k->t.n_radio++;
    memset(k->to[j], 0, sizeof k->to[j]);
    for (int i = 0; i < k->t.n_robots; i++)   /* the receiver's bit: its entry in robots[] */
        if (k->s[i].robot_id == to)
            k->to[j][i / 16] = (int16_t)((uint16_t)k->to[j][i / 16] | (1u << (i % 16)));
    k->rx[j] = (ftb_sim_radio_rx_t){ .msg = { .utime = k->t.utime - 10000, .from_id = from, .seq = 3,
                                              .kind = FTB_RADIO_MSG_T_KIND_STATE, .x_mm = x_mm,
                                              .slot = -1 },
                                     .n_mask = (int16_t)((k->t.n_robots + 15) / 16), .to_mask = k->to[j] };
    k->t.radio = k->rx;
}

static void publish(tick_t *k)
{
    assert_int_equal(ftb_sim_tick_t_publish(lcm, "SIM_TICK", &k->t), 0);
}

/* ticks 0 (the barrier, acked inside) and 1, and run tick 1 */
static void start(void)
{
    tick_t k;
    make_tick(&k, 0);
    publish(&k);
    make_tick(&k, 1);
    publish(&k);
    assert_int_equal(hal_host_wait_tick(), 0);
}

static void test_good_ticks_and_sensors(void **state)
{
    (void)state;
    robot_input_t in;
    /* GIVEN ticks 0 and 1 of this run WHEN waited for THEN tick 0 is acked
     * with the run id, and tick 1 is run */
    start();
    while (lcm_handle_timeout(lcm, 0) > 0)
        ;
    assert_int_equal(n_acks, 1);
    assert_int_equal(last_ack.run_id, RUN_ID);
    assert_int_equal(last_ack.tick, 0);
    assert_int_equal(last_ack.n_robots, 2);
    /* AND robot 1's sensors: time 10 ms, encoders, tag 9 read at 5 ms, ranges */
    memset(&in, 0, sizeof in);
    hal_host_select(0);
    hal_read_inputs(&in);
    assert_int_equal(in.now_ms, 10);
    assert_int_equal(in.enc_left_ticks, 100);
    assert_int_equal(in.enc_right_ticks, 65535);
    assert_int_equal(in.rfid_tag_id, 9);
    assert_int_equal(in.rfid_read_ms, 5);
    assert_int_equal(in.n_ranges, 2);
    assert_int_equal(in.range_mm[0], 512);
    assert_int_equal(in.range_mm[1], 2000);
    /* AND robot 2's */
    memset(&in, 0, sizeof in);
    hal_host_select(1);
    hal_read_inputs(&in);
    assert_int_equal(in.enc_left_ticks, 300);
    assert_int_equal(in.rfid_tag_id, 0);
    assert_int_equal(in.n_ranges, 0);
    /* WHEN the ack for tick 1 goes out THEN it says tick 1 */
    hal_host_send_ack();
    while (lcm_handle_timeout(lcm, 0) > 0)
        ;
    assert_int_equal(last_ack.tick, 1);
}

static void test_bad_ticks_counted_and_ignored(void **state)
{
    (void)state;
    tick_t k;
    robot_input_t in;
    uint8_t buf[2048];
    long before = bus_bad_on("SIM_TICK");
    start();
    hal_host_send_ack();   /* tick 1's: the arena sends tick 2 only then */
    /* GIVEN, before a good tick 2: tick 5 of another run, a tick 3 with
     * an encoder of 70000, one with robot 2 twice, one without robot 1, one
     * with a NaN range, one with utime going back, a good tick cut short
     * (its counts do not fit), a good tick 3 (it skips tick 2, not yet run
     * and acked) and a tick 2 whose period is not the scenario's 10 ms */
    make_tick(&k, 5);
    k.t.run_id = RUN_ID + 1;
    k.s[0].encoder.left_ticks = 4444;
    publish(&k);
    make_tick(&k, 3);
    k.s[0].encoder.left_ticks = 70000;
    publish(&k);
    make_tick(&k, 3);
    k.s[2] = k.s[1];
    k.truth[2] = k.truth[1];
    k.t.n_robots = 3;
    publish(&k);
    make_tick(&k, 3);
    k.s[0] = k.s[1];
    k.t.n_robots = 1;
    publish(&k);
    make_tick(&k, 3);
    k.ranges[1] = NAN;
    publish(&k);
    make_tick(&k, 3);
    k.t.utime = 0;
    publish(&k);
    make_tick(&k, 3);
    int n = ftb_sim_tick_t_encode(buf, 0, sizeof buf, &k.t);
    assert_true(n > 0);
    lcm_publish(lcm, "SIM_TICK", buf, (unsigned)(n - 1));
    make_tick(&k, 3);
    k.s[0].encoder.left_ticks = 333;
    publish(&k);
    make_tick(&k, 2);
    k.t.period_us = 20000;
    k.t.utime = 40000;
    publish(&k);
    make_tick(&k, 2);
    k.s[0].encoder.left_ticks = 222;
    publish(&k);
    /* WHEN waited for THEN tick 2 is run with its own values, and the nine
     * others are counted on SIM_TICK */
    assert_int_equal(hal_host_wait_tick(), 0);
    memset(&in, 0, sizeof in);
    hal_host_select(0);
    hal_read_inputs(&in);
    assert_int_equal(in.now_ms, 20);
    assert_int_equal(in.enc_left_ticks, 222);
    assert_int_equal(bus_bad_on("SIM_TICK") - before, 9);
    /* AND the end of the run (tick -1) of another run does not end ours */
    hal_host_send_ack();
    make_tick(&k, -1);
    k.t.run_id = 5;
    publish(&k);
    make_tick(&k, 3);
    publish(&k);
    assert_int_equal(hal_host_wait_tick(), 0);
    assert_int_equal(hal_host_exit_status(), 0);
}

static void test_radio_deliveries(void **state)
{
    (void)state;
    tick_t k;
    uint8_t buf[RADIO_RX_MAX_LEN];
    ftb_radio_msg_t m;
    long before = bus_bad_on("SIM_TICK");
    start();
    hal_host_send_ack();
    /* GIVEN tick 2 delivering robot 1's broadcast to robot 2, a NaN one
     * from 3 to 2, one whose receiver mask has 2 words for the 2 robots and
     * one with a bit beyond robots[1] */
    make_tick(&k, 2);
    add_radio(&k, 1, 2, 640.0f);
    add_radio(&k, 3, 2, NAN);
    add_radio(&k, 1, 2, 650.0f);
    k.rx[2].n_mask = 2;
    add_radio(&k, 1, 2, 660.0f);
    k.to[3][0] |= 0x04;
    publish(&k);
    assert_int_equal(hal_host_wait_tick(), 0);
    /* THEN robot 2 receives exactly robot 1's, as LCM bytes; robot 1 none */
    hal_host_select(1);
    int n = hal_radio_recv(HAL_CH_PEER, buf, sizeof buf);
    assert_int_equal(n, 48);
    assert_int_equal(ftb_radio_msg_t_decode(buf, 0, n, &m), 48);
    assert_int_equal(m.from_id, 1);
    assert_near(m.x_mm, 640.0f, 0.0f);
    assert_int_equal(hal_radio_recv(HAL_CH_PEER, buf, sizeof buf), 0);
    hal_host_select(0);
    assert_int_equal(hal_radio_recv(HAL_CH_PEER, buf, sizeof buf), 0);
    assert_int_equal(bus_bad_on("SIM_TICK") - before, 3);
    /* AND a robot's own broadcast goes out on RADIO_R01; it cannot send on
     * a channel it only takes */
    memset(buf, 0, sizeof buf);
    assert_int_equal(hal_radio_send(HAL_CH_PEER, buf, 48), ERR_OK);
    assert_int_equal(hal_radio_send(HAL_CH_TASK, buf, 25), ERR_INVAL);
    while (lcm_handle_timeout(lcm, 0) > 0)
        ;
    assert_int_equal(n_radio_out, 1);
    assert_string_equal(radio_out_channel, "RADIO_R01");
}

static void publish_task(const char *ch, int64_t utime, int16_t seq, int8_t kind, int32_t arg)
{
    ftb_task_t t = { .utime = utime, .seq = seq, .kind = kind, .arg = arg };
    assert_int_equal(ftb_task_t_publish(lcm, ch, &t), 0);
}

static void test_command_center_messages_checked(void **state)
{
    (void)state;
    tick_t k;
    uint8_t buf[RADIO_RX_MAX_LEN];
    long before_task = bus_bad_on("TASK_R01"), before_fix = bus_bad_on("POSE_FIX_R02");
    start();
    /* GIVEN on TASK_R01: kind 9, seq -1, 12 garbage bytes, then a good task
     * sent at 5 ms and one sent at 20 ms; on POSE_FIX_R02 a NaN fix */
    publish_task("TASK_R01", 5000, 0, 9, 100);
    publish_task("TASK_R01", 5000, -1, FTB_TASK_T_KIND_STRAIGHT, 100);
    memset(buf, 0x33, 12);
    lcm_publish(lcm, "TASK_R01", buf, 12);
    publish_task("TASK_R01", 5000, 0, FTB_TASK_T_KIND_STRAIGHT, 100);
    publish_task("TASK_R01", 20000, 1, FTB_TASK_T_KIND_STRAIGHT, 100);
    ftb_pose_fix_t f = { .utime = 5000, .x_mm = NAN, .has_heading = 0 };
    ftb_pose_fix_t_publish(lcm, "POSE_FIX_R02", &f);
    hal_host_send_ack();
    make_tick(&k, 2);
    publish(&k);
    assert_int_equal(hal_host_wait_tick(), 0);
    /* THEN three are counted on TASK_R01 and one on POSE_FIX_R02; at tick 2
     * (20 ms) robot 1 gets only the task sent before it */
    assert_int_equal(bus_bad_on("TASK_R01") - before_task, 3);
    assert_int_equal(bus_bad_on("POSE_FIX_R02") - before_fix, 1);
    hal_host_select(0);
    assert_int_equal(hal_radio_recv(HAL_CH_TASK, buf, sizeof buf), 25);
    assert_int_equal(hal_radio_recv(HAL_CH_TASK, buf, sizeof buf), 0);
    hal_host_select(1);
    assert_int_equal(hal_radio_recv(HAL_CH_POSE_FIX, buf, sizeof buf), 0);
    /* AND at tick 3 the second one */
    hal_host_send_ack();
    make_tick(&k, 3);
    publish(&k);
    assert_int_equal(hal_host_wait_tick(), 0);
    hal_host_select(0);
    assert_int_equal(hal_radio_recv(HAL_CH_TASK, buf, sizeof buf), 25);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test_setup_teardown(test_good_ticks_and_sensors, setup, teardown),
        cmocka_unit_test_setup_teardown(test_bad_ticks_counted_and_ignored, setup, teardown),
        cmocka_unit_test_setup_teardown(test_radio_deliveries, setup, teardown),
        cmocka_unit_test_setup_teardown(test_command_center_messages_checked, setup, teardown),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
