/* fuzz_arena: the arena's handlers of bus input (sim/arena/acks.c for
 * SIM_ACK_*, medium.c for RADIO_R*) on arbitrary bytes. Each input is fed
 * raw on every channel of a small list, and also as a mask XORed from the
 * tail over a valid ack and a valid radio message (so the type hash often
 * survives and the fields decode with any value); then the open tick is closed and its deliveries taken, as the
 * arena's loop does. The scenario is tests/integration/scenarios/radio.yaml
 * (three robots, a radio with loss and latency): run from the repository. */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "acks.h"
#include "ftb_sim_ack_t.h"
#include "medium.h"
#include "physics.h"
#include "scenario.h"

#define SCENARIO "tests/integration/scenarios/radio.yaml"

static scenario_t scn;
static rejects_t rejects;
static acks_t acks;
static medium_t medium;
static phys_world_t *world;
static int32_t tick;

static void setup(void)
{
    char err[512];
    if (scenario_load(&scn, SCENARIO, err, sizeof err)) {
        fprintf(stderr, "fuzz_arena: %s\n", err);
        exit(2);
    }
    phys_robot_cfg_t cfg[SCN_MAX_ROBOTS];
    phys_pose_t start[SCN_MAX_ROBOTS];
    for (int i = 0; i < scn.n_robots; i++) {
        const scn_robot_model_t *m = &scn.model;
        cfg[i] = (phys_robot_cfg_t){ m->wheel_radius_mm, m->wheel_base_mm, m->wheel_width_mm, m->chassis_length_mm,
                                     m->chassis_width_mm, m->chassis_height_mm, m->mass_kg, m->no_load_speed_mm_s,
                                     m->stall_torque_mNm, m->wheel_mu, (uint16_t)m->ticks_per_rev };
        start[i] = (phys_pose_t){ scn.robots[i].x_mm, scn.robots[i].y_mm, scn.robots[i].theta_rad, 0, 0 };
    }
    phys_arena_cfg_t arena = { scn.x_min_mm, scn.x_max_mm, scn.y_min_mm, scn.y_max_mm, 1, 100, 20, 0.002 };
    world = phys_create(&arena, scn.n_robots, cfg, start, err, sizeof err);
    if (!world) {
        fprintf(stderr, "fuzz_arena: %s\n", err);
        exit(2);
    }
    rejects_init(&rejects, "fuzz_arena");
    if (acks_init(&acks, &scn, 7, "R01-R02=1,2;R03=3", &rejects, err, sizeof err)) {
        fprintf(stderr, "fuzz_arena: %s\n", err);
        exit(2);
    }
    medium_init(&medium, &scn, &rejects);
}

static int valid_ack(uint8_t *buf, int max)
{
    int16_t ids[2] = { 1, 2 };
    ftb_motor_cmd_t motors[2] = { { 0, 100, -100 }, { 0, 1000, 1000 } };
    ftb_sim_ack_t a = { .utime = 0, .run_id = 7, .tick = tick, .flags = 1, .n_robots = 2, .robot_ids = ids,
                        .motors = motors };
    return ftb_sim_ack_t_encode(buf, 0, max, &a);
}

static int valid_radio(uint8_t *buf, int max)
{
    ftb_radio_msg_t r = { .utime = 0, .from_id = 1, .seq = (int16_t)tick, .kind = 1, .x_mm = 1, .slot = -1 };
    return ftb_radio_msg_t_encode(buf, 0, max, &r);
}

static void feed(const uint8_t *d, int n)
{
    static const char *const ack_ch[] = { "SIM_ACK_R01-R02", "SIM_ACK_R03", "SIM_ACK_CC", "SIM_ACK_CAMERA",
                                          "SIM_ACK_EVIL", "SIM_ACK_", "NOT_AN_ACK" };
    static const char *const radio_ch[] = { "RADIO_R01", "RADIO_R02", "RADIO_R03", "RADIO_R98", "RADIO_R1",
                                            "RADIO_R01x", "RADIO_" };
    for (size_t k = 0; k < sizeof ack_ch / sizeof ack_ch[0]; k++)
        acks_take(&acks, ack_ch[k], d, n, tick);
    for (size_t k = 0; k < sizeof radio_ch / sizeof radio_ch[0]; k++)
        medium_receive(&medium, radio_ch[k], d, n, tick);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    if (!world)
        setup();
    uint8_t buf[4096];
    int n = size < sizeof buf ? (int)size : (int)sizeof buf;
    feed(data, n);
    for (int kind = 0; kind < 2; kind++) {
        int len = kind == 0 ? valid_ack(buf, sizeof buf) : valid_radio(buf, sizeof buf);
        for (int i = 0; i < len && i < (int)size; i++)   /* from the tail: short inputs keep the type hash */
            buf[len - 1 - i] ^= data[i];
        feed(buf, len);
    }
    medium_close_tick(&medium, tick, world);
    ftb_sim_radio_rx_t *rx;
    int nrx = medium_deliveries(&medium, tick, &rx);
    for (int k = 0; k < nrx; k++) {   /* what the arena would publish: a bit per robot, none beyond */
        if (rx[k].n_mask != (scn.n_robots + 15) / 16)
            abort();
        if (scn.n_robots % 16 && (uint16_t)rx[k].to_mask[rx[k].n_mask - 1] >> (scn.n_robots % 16))
            abort();
        int from = scenario_robot_index(&scn, rx[k].msg.from_id);
        if (from < 0 || ((uint16_t)rx[k].to_mask[from / 16] >> (from % 16)) & 1)   /* a known sender, never to itself */
            abort();
    }
    for (int i = 0; i < acks.n_parts; i++)   /* an accepted duty is always in range */
        if (acks.parts[i].duty_l < -1000 || acks.parts[i].duty_l > 1000 || acks.parts[i].duty_r < -1000 ||
            acks.parts[i].duty_r > 1000)
            abort();
    tick++;
    return 0;
}
