/* test_msg: the generated message code (build/proto/msg_<type>.h from
 * proto/msggen.py) against lcm-gen's (build/lcmtypes/c): for a sample of
 * every type a robot sends or takes, the same bytes out (fingerprint
 * included) and the same fields back; round trips; trailing bytes after a
 * message taken (an envelope's); and each field check refusing its bad
 * case (NaN, out of range, unknown kind, a count over its limit), on the
 * generated structs and on lcm-gen's (the _lcm.h side), with the names the
 * hosts print. Also the SIM_TICK count walk the participants run before
 * lcm-gen's decoder.
 */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <math.h>
#include <string.h>
#include <cmocka.h>

#include "msg_radio.h"
#include "msg_formation_cmd_lcm.h"
#include "msg_pose_fix_lcm.h"
#include "msg_radio_msg_lcm.h"
#include "msg_robot_status_lcm.h"
#include "msg_task_lcm.h"
#include "msg_motor_cmd_lcm.h"
#include "msg_encoder_lcm.h"
#include "msg_sim_tick_lcm.h"

/* the bytes of lcm-gen's encoder for one message */
#define LCM_BYTES(type, msg, buf)                                                         \
    ftb_##type##_t_encode((buf), 0, (int)sizeof(buf), (msg))

static void sample_radio(ftb_radio_msg_t *m)
{
    memset(m, 0, sizeof *m);
    *m = (ftb_radio_msg_t){ .utime = 1234567890123LL, .from_id = 200, .seq = -2, .kind = 5, .x_mm = -1234.5f,
                            .y_mm = 17.25f, .theta_rad = 3.1f, .v_mm_s = -88.0f, .w_rad_s = 1e-3f,
                            .formation = 3, .slot = -1, .role = 2, .peer_id = 255, .arg = -32768 };
}

static void test_fingerprints_are_lcm_gens(void **state)
{
    (void)state;
    assert_true((uint64_t)__ftb_radio_msg_t_get_hash() == MSG_RADIO_MSG_HASH);
    assert_true((uint64_t)__ftb_task_t_get_hash() == MSG_TASK_HASH);
    assert_true((uint64_t)__ftb_pose_fix_t_get_hash() == MSG_POSE_FIX_HASH);
    assert_true((uint64_t)__ftb_robot_status_t_get_hash() == MSG_ROBOT_STATUS_HASH);
    assert_true((uint64_t)__ftb_formation_cmd_t_get_hash() == MSG_FORMATION_CMD_HASH);
    assert_true((uint64_t)__ftb_motor_cmd_t_get_hash() == MSG_MOTOR_CMD_HASH);
    /* with nested types: the recursive hash */
    assert_true((uint64_t)__ftb_sim_tick_t_get_hash() == MSG_SIM_TICK_HASH);
    assert_true((uint64_t)__ftb_sim_radio_rx_t_get_hash() == MSG_SIM_RADIO_RX_HASH);
    /* the radio table's lengths are lcm-gen's encoded sizes */
    ftb_radio_msg_t r;
    sample_radio(&r);
    assert_int_equal(RADIO_LEN_PEER, ftb_radio_msg_t_encoded_size(&r));
    ftb_task_t t = { 0 };
    assert_int_equal(RADIO_LEN_TASK, ftb_task_t_encoded_size(&t));
    ftb_pose_fix_t f = { 0 };
    assert_int_equal(RADIO_LEN_POSE_FIX, ftb_pose_fix_t_encoded_size(&f));
    ftb_robot_status_t s = { 0 };
    assert_int_equal(RADIO_LEN_STATUS, ftb_robot_status_t_encoded_size(&s));
    ftb_formation_cmd_t c = { 0 };
    assert_int_equal(RADIO_LEN_FORMATION, ftb_formation_cmd_t_encoded_size(&c));
}

/* Both directions for one fixed type T whose generated struct has the
 * fields of lcm-gen's, in the same order and types: pack == lcm-gen's
 * bytes, decode(lcm-gen's bytes) == the sample, field by field (memcmp of
 * the structs: both are zeroed first, so padding compares equal). */
#define SAME_BOTH_WAYS(T, sample)                                                         \
    do {                                                                                  \
        uint8_t want[128], got[128];                                                      \
        msg_##T##_t ours, back;                                                           \
        memset(&ours, 0, sizeof ours);                                                    \
        memset(&back, 0xa5, sizeof back);                                                 \
        assert_int_equal(sizeof ours, sizeof(sample));                                    \
        memcpy(&ours, &(sample), sizeof ours);                                            \
        int n = ftb_##T##_t_encode(want, 0, (int)sizeof want, &(sample));                 \
        assert_int_equal(n, MSG_##T##_SIZE_CHECK);                                        \
        memset(got, 0x5a, sizeof got);                                                    \
        assert_int_equal(msg_##T##_pack(got, &ours), n);                                  \
        assert_memory_equal(got, want, (size_t)n);                                        \
        assert_int_equal(got[n], 0x5a);                  /* nothing written beyond */     \
        assert_int_equal(msg_##T##_decode(&back, want, n), msg_##T##_check(&ours));       \
        ftb_##T##_t lcm_back;                            /* the fields, by lcm-gen's bytes */ \
        memcpy(&lcm_back, &back, sizeof back);                                            \
        memset(got, 0, sizeof got);                                                       \
        assert_int_equal(ftb_##T##_t_encode(got, 0, (int)sizeof got, &lcm_back), n);      \
        assert_memory_equal(got, want, (size_t)n);                                        \
    } while (0)
#define MSG_radio_msg_SIZE_CHECK MSG_RADIO_MSG_SIZE
#define MSG_task_SIZE_CHECK MSG_TASK_SIZE
#define MSG_pose_fix_SIZE_CHECK MSG_POSE_FIX_SIZE
#define MSG_robot_status_SIZE_CHECK MSG_ROBOT_STATUS_SIZE
#define MSG_formation_cmd_SIZE_CHECK MSG_FORMATION_CMD_SIZE
#define MSG_motor_cmd_SIZE_CHECK MSG_MOTOR_CMD_SIZE
#define MSG_encoder_SIZE_CHECK MSG_ENCODER_SIZE

static void test_bytes_equal_lcm_gens(void **state)
{
    (void)state;
    ftb_radio_msg_t r;
    sample_radio(&r);
    SAME_BOTH_WAYS(radio_msg, r);

    ftb_task_t t;
    memset(&t, 0, sizeof t);
    t = (ftb_task_t){ .utime = -5, .seq = 31000, .kind = 4, .arg = -2000000000, .speed_mm_s = 250 };
    SAME_BOTH_WAYS(task, t);

    ftb_pose_fix_t f;
    memset(&f, 0, sizeof f);
    f = (ftb_pose_fix_t){ .utime = 9007199254740993LL, .ref_utime = -1, .x_mm = 1e9f, .y_mm = -0.0f,
                          .theta_rad = -3.14159f, .has_heading = 1 };
    SAME_BOTH_WAYS(pose_fix, f);

    ftb_robot_status_t s;
    memset(&s, 0, sizeof s);
    s = (ftb_robot_status_t){ .utime = 4000000, .robot_id = 7, .x_mm = 1.5f, .y_mm = -2.5f, .theta_rad = 0.5f,
                              .v_left_mm_s = 100.0f, .v_right_mm_s = -100.0f, .duty_left_permille = -1000,
                              .duty_right_permille = 999, .next_task_seq = 12, .tasks_done = 11,
                              .active_kind = 2, .queued = 3, .last_error = -7, .rejected = 4, .tags_read = 5,
                              .coord_events = 600, .grid_col = -1, .grid_row = 6, .grid_heading = 3,
                              .pose_fixes = 32767 };
    SAME_BOTH_WAYS(robot_status, s);

    ftb_formation_cmd_t c;
    memset(&c, 0, sizeof c);
    c.utime = 77;
    c.seq = 3;
    c.target_id = 1;
    c.formation = 5;
    c.n_slots = 8;
    for (int i = 0; i < 8; i++) {
        c.robot_id[i] = (int16_t)(i * 30);
        c.forward_mm[i] = (int16_t)(-300 * i);
        c.left_mm[i] = (int16_t)(100 * i - 350);
        c.net[i] = (int8_t)(0xff ^ (1 << i));
    }
    SAME_BOTH_WAYS(formation_cmd, c);

    ftb_motor_cmd_t mc = { .utime = 1, .duty_left_permille = -3, .duty_right_permille = 1000 };
    SAME_BOTH_WAYS(motor_cmd, mc);
    ftb_encoder_t e = { .utime = 2, .left_ticks = 65535, .right_ticks = 0 };
    SAME_BOTH_WAYS(encoder, e);
}

/* in place (what the AVR does, PROTO_IN_PLACE): unpack then pack in one
 * buffer gives the bytes back where the layout has no padding */
static void test_unpack_pack_round_trip(void **state)
{
    (void)state;
    ftb_radio_msg_t r;
    sample_radio(&r);
    uint8_t wire[64], again[64], in_place[64];
    int n = LCM_BYTES(radio_msg, &r, wire);
    memcpy(in_place, wire, sizeof wire);
    msg_radio_msg_t m, *p = msg_radio_msg_unpack(&m, in_place);
    assert_int_equal(p->from_id, 200);
    assert_int_equal(p->kind, 5);
    assert_true(p->x_mm == -1234.5f && p->w_rad_s == 1e-3f && p->arg == -32768);
    assert_int_equal(msg_radio_msg_pack(again, p), n);
    assert_memory_equal(again, wire, (size_t)n);
    /* the AVR's utime without 64-bit arithmetic */
    uint8_t u[8];
    const uint32_t ms[] = { 0, 1, 999, 4294967295u, 123456789u };
    for (unsigned i = 0; i < sizeof ms / sizeof ms[0]; i++) {
        uint64_t want = (uint64_t)ms[i] * 1000u, got = 0;
        assert_ptr_equal(proto_put_utime_ms(u, ms[i]), u + 8);
        for (int k = 0; k < 8; k++)
            got = got << 8 | u[k];
        assert_true(got == want);
    }
}

static void test_length_hash_and_trailing_bytes(void **state)
{
    (void)state;
    ftb_radio_msg_t r;
    sample_radio(&r);
    uint8_t wire[80];
    int n = LCM_BYTES(radio_msg, &r, wire);
    msg_radio_msg_t m;
    /* a trailer after the payload (a MAC, an envelope) is not the decoder's business */
    memset(wire + n, 0xee, 16);
    assert_int_equal(msg_radio_msg_decode(&m, wire, n + 16), 0);
    assert_int_equal(m.peer_id, 255);
    assert_int_equal(msg_radio_msg_decode(&m, wire, n - 1), PROTO_BAD_LENGTH);
    assert_int_equal(msg_radio_msg_decode(&m, wire, 0), PROTO_BAD_LENGTH);
    wire[7] ^= 1;
    assert_int_equal(msg_radio_msg_decode(&m, wire, n), PROTO_BAD_HASH);
    /* a task's bytes are no radio message (same length as nothing else: hash) */
    ftb_task_t t = { 0 };
    uint8_t tw[64];
    int tn = LCM_BYTES(task, &t, tw);
    msg_task_t task;
    assert_int_equal(msg_task_decode(&task, tw, tn), 0);
    memset(tw + tn, 0, 40);
    assert_int_equal(msg_radio_msg_decode(&m, tw, 48), PROTO_BAD_HASH);
}

/* Each radio_msg check refuses its case, on both structs, with its name. */
static void test_radio_msg_checks(void **state)
{
    (void)state;
    ftb_radio_msg_t r;
    msg_radio_msg_t m;
    sample_radio(&r);
    memcpy(&m, &r, sizeof m);
    assert_int_equal(msg_radio_msg_check(&m), 0);
    assert_int_equal(msg_radio_msg_check_lcm(&r), 0);
#define BAD(field, value, code)                                                 \
    do {                                                                        \
        sample_radio(&r);                                                       \
        r.field = (value);                                                      \
        memcpy(&m, &r, sizeof m);                                               \
        assert_int_equal(msg_radio_msg_check(&m), (code));                      \
        assert_int_equal(msg_radio_msg_check_lcm(&r), (code));                  \
        uint8_t w[64];                                                          \
        msg_radio_msg_t d;                                                      \
        int n = LCM_BYTES(radio_msg, &r, w);                                    \
        assert_int_equal(msg_radio_msg_decode(&d, w, n), (code));               \
    } while (0)
    BAD(from_id, 0, MSG_BAD_RADIO_MSG_FROM_ID);
    BAD(from_id, 256, MSG_BAD_RADIO_MSG_FROM_ID);
    BAD(from_id, -1, MSG_BAD_RADIO_MSG_FROM_ID);
    BAD(kind, 0, MSG_BAD_RADIO_MSG_KIND);
    BAD(kind, MSG_RADIO_MSG_KIND_FORMATION + 1, MSG_BAD_RADIO_MSG_KIND);
    BAD(x_mm, NAN, MSG_BAD_RADIO_MSG_X_MM);
    BAD(y_mm, INFINITY, MSG_BAD_RADIO_MSG_Y_MM);
    BAD(theta_rad, -INFINITY, MSG_BAD_RADIO_MSG_THETA_RAD);
    BAD(v_mm_s, NAN, MSG_BAD_RADIO_MSG_V_MM_S);
    BAD(w_rad_s, NAN, MSG_BAD_RADIO_MSG_W_RAD_S);
#undef BAD
    /* the kinds: one definition, the .lcm's constants */
    assert_int_equal(MSG_RADIO_MSG_KIND_MIN, FTB_RADIO_MSG_T_KIND_STATE);
    assert_int_equal(MSG_RADIO_MSG_KIND_MAX, FTB_RADIO_MSG_T_KIND_FORMATION);
    assert_int_equal(MSG_RADIO_MSG_FROM_ID_MAX, 255);
    assert_string_equal(msg_radio_msg_why(MSG_BAD_RADIO_MSG_KIND), "radio_msg_t: kind not one of 1 2 3 4 5 6");
    assert_string_equal(msg_radio_msg_why(MSG_BAD_RADIO_MSG_FROM_ID), "radio_msg_t: from_id out of 1..255");
    assert_null(msg_radio_msg_why(0));
    assert_null(msg_radio_msg_why(MSG_BAD_RADIO_MSG_W_RAD_S + 1));   /* no such check */
    assert_null(msg_radio_msg_why(MSG_BAD_POSE_FIX_X_MM));           /* another type's: codes are unique */
}

static void test_formation_and_pose_fix_checks(void **state)
{
    (void)state;
    msg_formation_cmd_t c;
    memset(&c, 0, sizeof c);
    c.target_id = 3;
    c.formation = MSG_FORMATION_CMD_WEDGE;
    c.n_slots = 2;
    assert_int_equal(msg_formation_cmd_check(&c), 0);
    c.n_slots = 9;                                           /* count over its limit */
    assert_int_equal(msg_formation_cmd_check(&c), MSG_BAD_FORMATION_CMD_N_SLOTS);
    c.n_slots = 0;
    assert_int_equal(msg_formation_cmd_check(&c), MSG_BAD_FORMATION_CMD_N_SLOTS);
    c.n_slots = 8;
    c.robot_id[7] = 256;                                     /* each element of an array */
    assert_int_equal(msg_formation_cmd_check(&c), MSG_BAD_FORMATION_CMD_ROBOT_ID);
    c.robot_id[7] = 0;
    c.formation = MSG_FORMATION_CMD_CUSTOM + 1;              /* unknown kind */
    assert_int_equal(msg_formation_cmd_check(&c), MSG_BAD_FORMATION_CMD_FORMATION);
    c.formation = MSG_FORMATION_CMD_LINE;
    c.target_id = 0;
    assert_int_equal(msg_formation_cmd_check(&c), MSG_BAD_FORMATION_CMD_TARGET_ID);

    msg_pose_fix_t f = { .x_mm = 1, .y_mm = 2, .theta_rad = NAN, .has_heading = 0 };
    assert_int_equal(msg_pose_fix_check(&f), 0);             /* theta only counts with a heading */
    f.has_heading = 1;
    assert_int_equal(msg_pose_fix_check(&f), MSG_BAD_POSE_FIX_THETA_RAD);
    f.theta_rad = 0;
    f.has_heading = 2;
    assert_int_equal(msg_pose_fix_check(&f), MSG_BAD_POSE_FIX_HAS_HEADING);
    f.has_heading = 0;
    f.y_mm = INFINITY;
    assert_int_equal(msg_pose_fix_check(&f), MSG_BAD_POSE_FIX_Y_MM);

    msg_robot_status_t s;
    memset(&s, 0, sizeof s);
    s.robot_id = 1;
    assert_int_equal(msg_robot_status_check(&s), 0);
    s.duty_right_permille = 1001;
    assert_int_equal(msg_robot_status_check(&s), MSG_BAD_ROBOT_STATUS_DUTY_RIGHT_PERMILLE);
    assert_true(proto_finite(3.4e38f) && !proto_finite(NAN) && !proto_finite(-INFINITY) && proto_finite(-0.0f));
}

/* A SIM_TICK of two robots, one radio delivery and one object, as the arena sends it. */
static int tick_bytes(uint8_t *buf, int size, int16_t n_ranges, int16_t n_mask)
{
    ftb_sim_robot_sensors_t rs[2];
    ftb_truth_pose_t truth[2];
    float ranges[16] = { 0 };
    int16_t to[300] = { 0 };
    memset(rs, 0, sizeof rs);
    memset(truth, 0, sizeof truth);
    for (int i = 0; i < 2; i++) {
        rs[i].robot_id = (int16_t)(i + 1);
        rs[i].n_ranges = i ? n_ranges : 0;
        rs[i].range_mm = ranges;
    }
    to[0] = 2;   /* robots[1] */
    ftb_sim_radio_rx_t rx;
    memset(&rx, 0, sizeof rx);
    rx.msg.from_id = 1;
    rx.msg.kind = 1;
    rx.n_mask = n_mask;
    rx.to_mask = to;
    ftb_object_pose_t obj;
    memset(&obj, 0, sizeof obj);
    ftb_sim_tick_t t = { .utime = 1000, .run_id = 9, .tick = 1, .period_us = 1000, .n_robots = 2,
                         .robots = rs, .truth = truth, .n_radio = 1, .radio = &rx, .n_objects = 1, .objects = &obj };
    return ftb_sim_tick_t_encode(buf, 0, size, &t);
}

static void test_sim_tick_counts(void **state)
{
    (void)state;
    static uint8_t buf[8192];
    int n = tick_bytes(buf, sizeof buf, 3, 1);
    assert_true(n > 0);
    assert_true(msg_sim_tick_fits(buf, n));
    assert_true(msg_sim_tick_fits(buf, n + 20));            /* a trailer is not a count's business */
    for (int cut = 0; cut < n; cut += 7)                     /* truncated anywhere: refused */
        assert_false(msg_sim_tick_fits(buf, cut));
    assert_false(msg_sim_tick_fits(buf, n - 1));
    /* counts over the type's own limits, though the bytes are there */
    n = tick_bytes(buf, sizeof buf, 9, 1);                   /* n_ranges [max 8] */
    assert_true(n > 0);
    assert_false(msg_sim_tick_fits(buf, n));
    n = tick_bytes(buf, sizeof buf, 8, 14);                  /* n_mask [max 13] */
    assert_true(n > 0);
    assert_false(msg_sim_tick_fits(buf, n));
    n = tick_bytes(buf, sizeof buf, 8, 13);
    assert_true(msg_sim_tick_fits(buf, n));
    /* n_robots negative (bytes 8+8+8+4+4 = 32 on: the hash, utime, run_id, tick, period) */
    buf[32] = 0xff;
    assert_false(msg_sim_tick_fits(buf, n));
    buf[32] = 0x00;
    buf[33] = 201;                                           /* n_robots [max 200] */
    assert_false(msg_sim_tick_fits(buf, n));
    buf[33] = 2;
    assert_true(msg_sim_tick_fits(buf, n));
    buf[0] ^= 1;                                             /* another type */
    assert_false(msg_sim_tick_fits(buf, n));

    /* the sensors' checks on lcm-gen's struct */
    float r[2] = { 1, NAN };
    ftb_sim_robot_sensors_t s;
    memset(&s, 0, sizeof s);
    s.robot_id = 1;
    s.range_mm = r;
    s.n_ranges = 1;
    assert_int_equal(msg_sim_robot_sensors_check_lcm(&s), 0);
    s.n_ranges = 2;
    assert_int_equal(msg_sim_robot_sensors_check_lcm(&s), MSG_BAD_SIM_ROBOT_SENSORS_RANGE_MM);
    s.n_ranges = 9;
    assert_int_equal(msg_sim_robot_sensors_check_lcm(&s), MSG_BAD_SIM_ROBOT_SENSORS_N_RANGES);
    s.n_ranges = 0;
    s.rfid_tag_id = 65536;
    assert_int_equal(msg_sim_robot_sensors_check_lcm(&s), MSG_BAD_SIM_ROBOT_SENSORS_RFID_TAG_ID);
    ftb_encoder_t e = { .left_ticks = 65536 };
    assert_int_equal(msg_encoder_check_lcm(&e), MSG_BAD_ENCODER_LEFT_TICKS);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_fingerprints_are_lcm_gens),
        cmocka_unit_test(test_bytes_equal_lcm_gens),
        cmocka_unit_test(test_unpack_pack_round_trip),
        cmocka_unit_test(test_length_hash_and_trailing_bytes),
        cmocka_unit_test(test_radio_msg_checks),
        cmocka_unit_test(test_formation_and_pose_fix_checks),
        cmocka_unit_test(test_sim_tick_counts),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
