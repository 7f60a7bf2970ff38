/* fuzz_cc: every handler of the command center's bus input (SIM_TICK through
 * the lockstep participant, STATUS_Rnn, CAMERA_POSES) on arbitrary bytes,
 * followed by the command center's work of the tick (tasks, fixes), on the
 * camera master scenario over a real LCM (memq://, nothing leaves the
 * process).
 *
 * The input is cut into records: a selector byte, then the record's bytes.
 * Selector bit 7 clear: the bytes are the raw message (what a wrong type or
 * a truncated packet gives). Set: the bytes fill the fields of a message
 * that decodes (ints and the raw bits of floats, so NaN, inf and any range
 * come out), which reaches the field checks. Selector % 3: tick, status,
 * camera poses or (bit 6 set) a task request. Channel: from the selector
 * too, sometimes a wrong one. */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "bus.h"
#include "cc.h"
#include "ftb_camera_poses_t.h"
#include "ftb_task_request_t.h"

#define SCENARIO "tests/integration/scenarios/camera_master.yaml"

typedef struct {
    const uint8_t *p;
    size_t n;
} bytes_t;

static uint32_t take(bytes_t *b, int k)   /* k bytes little-endian, 0 past the end */
{
    uint32_t v = 0;
    for (int i = 0; i < k; i++, b->p++, b->n--)
        if (b->n)
            v |= (uint32_t)*b->p << (8 * i);
        else
            b->n = 1, b->p--;   /* stay at the end */
    return v;
}
static float take_f(bytes_t *b) { uint32_t u = take(b, 4); float f; memcpy(&f, &u, 4); return f; }

static cc_t c;   /* ~1 MB */

static void tick_record(bytes_t *b, int structured)
{
    uint8_t buf[512];
    if (!structured) {
        participant_on_tick(&c.part, "SIM_TICK", b->p, (int)b->n);
        return;
    }
    uint8_t mode = (uint8_t)take(b, 1);
    ftb_sim_tick_t t = { 0 };
    /* mostly the tick the command center waits for, sometimes any */
    int32_t next = c.part.acked_tick < 0 ? 0 : c.part.acked_tick + c.scn.status_period_ms / c.scn.tick_ms;
    t.tick = (mode & 3) ? next : (int32_t)take(b, 4);
    t.period_us = (mode & 4) ? (int32_t)take(b, 4) : c.scn.tick_ms * 1000;
    t.utime = (mode & 8) ? (int64_t)take(b, 4) : (int64_t)t.tick * t.period_us;
    t.run_id = (mode & 16) ? (int64_t)take(b, 4) : c.part.cfg.run_id;
    if (mode == 0xff)
        t.tick = -1;
    int n = ftb_sim_tick_t_encode(buf, 0, sizeof buf, &t);
    if (n > 0)
        participant_on_tick(&c.part, "SIM_TICK", buf, n);
}

static void status_record(bytes_t *b, int structured, const char *channel)
{
    uint8_t buf[256];
    if (!structured) {
        cc_on_status(&c, channel, b->p, (int)b->n);
        return;
    }
    uint8_t mode = (uint8_t)take(b, 1);
    ftb_robot_status_t m = { 0 };
    m.robot_id = (int16_t)(mode & 1 ? (int16_t)take(b, 2) : 1 + mode % 3);
    m.utime = mode & 2 ? (int64_t)(int32_t)take(b, 4) : c.part.latest_utime;
    m.x_mm = take_f(b); m.y_mm = take_f(b); m.theta_rad = take_f(b);
    m.v_left_mm_s = take_f(b); m.v_right_mm_s = take_f(b);
    m.duty_left_permille = (int16_t)take(b, 2); m.duty_right_permille = (int16_t)take(b, 2);
    m.next_task_seq = (int16_t)take(b, 2); m.tasks_done = (int16_t)take(b, 2);
    m.active_kind = (int8_t)take(b, 1); m.queued = (int8_t)take(b, 1);
    m.last_error = (int16_t)take(b, 2); m.rejected = (int16_t)take(b, 2);
    int n = ftb_robot_status_t_encode(buf, 0, sizeof buf, &m);
    if (n > 0)
        cc_on_status(&c, channel, buf, n);
}

static void camera_record(bytes_t *b, int structured)
{
    uint8_t buf[2048];
    if (!structured) {
        cc_on_camera(&c, "CAMERA_POSES", b->p, (int)b->n);
        return;
    }
    ftb_camera_pose_t poses[8];
    ftb_camera_poses_t m = { 0 };
    uint8_t mode = (uint8_t)take(b, 1);
    m.utime = mode & 1 ? (int64_t)(int32_t)take(b, 4) : c.part.latest_utime - 30000;
    m.publish_utime = mode & 2 ? (int64_t)(int32_t)take(b, 4) : c.part.latest_utime;
    m.n_poses = (int16_t)(mode >> 5);
    m.poses = poses;
    for (int i = 0; i < m.n_poses; i++) {
        ftb_camera_pose_t *p = &poses[i];
        memset(p, 0, sizeof *p);
        p->utime = m.utime;
        p->robot_id = (int16_t)(mode & 4 ? (int16_t)take(b, 2) : 1 + i % 3);
        p->x_mm = take_f(b); p->y_mm = take_f(b); p->theta_rad = take_f(b);
        p->has_heading = (int8_t)take(b, 1); p->quality = take_f(b);
        p->col = (int16_t)take(b, 2); p->row = (int16_t)take(b, 2);
    }
    int n = ftb_camera_poses_t_encode(buf, 0, sizeof buf, &m);
    if (n > 0)
        cc_on_camera(&c, "CAMERA_POSES", buf, n);
}

static void request_record(bytes_t *b, int structured)
{
    uint8_t buf[128];
    if (!structured) {
        cc_on_task_request(&c, "TASK_REQUEST", b->p, (int)b->n);
        return;
    }
    uint8_t mode = (uint8_t)take(b, 1);
    ftb_task_request_t m = { 0 };
    m.run_id = mode & 1 ? (int64_t)take(b, 4) : c.part.cfg.run_id;
    m.robot_id = (int16_t)(mode & 2 ? (int16_t)take(b, 2) : 1 + mode % 3);
    m.kind = (int8_t)(mode & 4 ? (int8_t)take(b, 1) : 1 + (mode >> 3) % 3);
    uint64_t u = (uint64_t)take(b, 4) | (uint64_t)take(b, 4) << 32;
    memcpy(&m.value, &u, 8);
    m.speed_mm_s = take_f(b);
    int n = ftb_task_request_t_encode(buf, 0, sizeof buf, &m);
    if (n > 0)
        cc_on_task_request(&c, "TASK_REQUEST", buf, n);
}

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static scenario_t scn;
    static int loaded;
    if (!loaded) {
        char err[512];
        if (scenario_load(&scn, SCENARIO, err, sizeof err)) {
            fprintf(stderr, "fuzz_cc: %s (run from the repository root)\n", err);
            exit(2);
        }
        loaded = 1;
    }
    if (c.tx)
        tx_destroy(c.tx);
    memset(&c, 0, sizeof c);
    c.scn = scn;
    cc_init(&c);
    c.quiet = 1;   /* no line per appended task */
    c.tx = tx_inproc();   /* the messages it sends go nowhere */
    participant_cfg_t pcfg = { "cc", 0x1234, c.scn.tick_ms, c.scn.status_period_ms };
    if (!c.tx || participant_init(&c.part, c.tx, "CC", &pcfg) || cc_subscribe(&c))
        abort();
    bytes_t b = { data, size };
    for (int k = 0; b.n > 0 && k < 64; k++) {
        uint8_t sel = (uint8_t)take(&b, 1);
        size_t len = take(&b, 1);
        bytes_t rec = { b.p, len < b.n ? len : b.n };
        b.p += rec.n;
        b.n -= rec.n;
        static const char *status_ch[] = { "STATUS_R01", "STATUS_R02", "STATUS_R03", "STATUS_R99" };
        switch (sel % 3) {
        case 0: tick_record(&rec, sel & 0x80); break;
        case 1: status_record(&rec, sel & 0x80, status_ch[(sel >> 2) & 3]); break;
        default:
            if (sel & 0x40)
                request_record(&rec, sel & 0x80);
            else
                camera_record(&rec, sel & 0x80);
            break;
        }
        if (participant_take(&c.part) == 1)   /* what main.c does with a tick */
            cc_tick(&c);
    }
    participant_done(&c.part);
    return 0;
}
