/* robot_loop: see robot_loop.h.
 *
 * The three radio messages are packed and unpacked here field by field, in
 * LCM's wire format: the 8-byte type hash, then each field of the .lcm in
 * order, big-endian, floats as their IEEE 754 bits. That is byte for byte
 * what lcm-gen's ftb_robot_status_t_encode() / ftb_task_t_decode() do, but
 * those cost ~1.5 KB of the ATmega16's 8 KB budget (a call and its checks
 * per field, 64-bit arithmetic). The type hashes still come from the
 * generated code, so a change to the .lcm changes the hash the peers check:
 * on the host from __<type>_get_hash(), on the AVR as the constants of
 * ftb_hashes.h, which the build prints from those same functions (mk/avr.mk),
 * so the image needs no 64-bit arithmetic and no generated code. The hash
 * is compared and written as two 32-bit halves. The field lists below must
 * follow lcmtypes/robot_status_t.lcm, lcmtypes/task_t.lcm and
 * lcmtypes/pose_fix_t.lcm. The host robot runs this same code against the
 * command center's generated decoder/encoder, so every sim run checks it.
 */
#include "robot_loop.h"

#include <stddef.h>
#include <string.h>

#include "err.h"
#include "hal.h"
#ifdef __AVR__
#include "ftb_hashes.h"         /* generated: FTB_*_HASH constants */
#else
#include "ftb_pose_fix_t.h"
#include "ftb_robot_status_t.h"
#include "ftb_task_t.h"
#define FTB_TASK_T_HASH ((uint64_t)__ftb_task_t_get_hash())
#define FTB_ROBOT_STATUS_T_HASH ((uint64_t)__ftb_robot_status_t_get_hash())
#define FTB_POSE_FIX_T_HASH ((uint64_t)__ftb_pose_fix_t_get_hash())
#endif
/* high and low 32 bits of a hash (constants on the AVR) */
#define HASH_HI(h) ((uint32_t)((h) >> 32))
#define HASH_LO(h) ((uint32_t)(h))

/* Encoded ftb_task_t [bytes]: hash 8, utime 8, seq 2, kind 1, arg 4, speed 2. */
#define TASK_MSG_LEN 25
/* Encoded ftb_robot_status_t [bytes]: hash 8, utime 8, robot_id 2, 5 floats
 * 20, 4 int16 8, 2 int8 2, 4 int16 8, 3 int8 3, 1 int16 2. */
#define STATUS_MSG_LEN 61
/* Encoded ftb_pose_fix_t [bytes]: hash 8, utime 8, ref_utime 8, 3 floats 12,
 * has_heading 1. */
#define FIX_MSG_LEN 37
/* Largest radio message we take [bytes] (longer ones count as decode errors). */
#define RADIO_BUF_LEN 48

/* Write the low n bytes of v at p, most significant first; returns p + n. */
static uint8_t *put_be(uint8_t *p, uint32_t v, uint8_t n)
{
    while (n-- > 0)
        *p++ = (uint8_t)(v >> (8u * n));
    return p;
}

/* utime [us] = now_ms * 1000 as LCM's 8-byte big-endian int64, without
 * 64-bit arithmetic: long multiplication by 1000, one byte of now_ms at a
 * time from the least significant; the carry stays below 2^18. */
static uint8_t *put_utime_us(uint8_t *p, uint32_t now_ms)
{
    uint32_t carry = 0;
    uint8_t i = 8;
    while (i-- > 0) {
        carry += (uint16_t)((uint8_t)now_ms) * 1000UL;
        now_ms >>= 8;
        p[i] = (uint8_t)carry;
        carry >>= 8;
    }
    return p + 8;
}

/* Read n bytes at p, most significant first. */
static uint32_t get_be(const uint8_t *p, uint8_t n)
{
    uint32_t v = 0;
    while (n-- > 0)
        v = (v << 8) | *p++;
    return v;
}

/* Unpack an encoded ftb_task_t; ERR_DECODE if it is short or not a task_t. */
static int task_unpack(const uint8_t *buf, int len, robot_task_t *t)
{
    if (len < TASK_MSG_LEN || get_be(buf, 4) != HASH_HI(FTB_TASK_T_HASH) ||
        get_be(buf + 4, 4) != HASH_LO(FTB_TASK_T_HASH))
        return ERR_DECODE;
    /* buf + 8: utime, not used by the robot */
    t->seq = (int16_t)get_be(buf + 16, 2);
    t->kind = (int8_t)buf[18];
    t->arg = (int32_t)get_be(buf + 19, 4);
    t->speed_mm_s = (int16_t)get_be(buf + 23, 2);
    return ERR_OK;
}

/* A big-endian IEEE 754 float at p. */
static float get_float(const uint8_t *p)
{
    union { uint32_t u; float f; } v;
    v.u = get_be(p, 4);
    return v.f;
}

/* Position fixes: one that refers to the last status sent (ref_utime ==
 * its utime) corrects the estimate
 * by (fix - what that status reported); an older one is stale: ignored. */
static void receive_fixes(robot_loop_t *lp)
{
    uint8_t buf[RADIO_BUF_LEN], i;
    float d[3];
    int len;
    while ((len = hal_radio_recv(HAL_CH_POSE_FIX, buf, sizeof buf)) != 0) {
        if (len < FIX_MSG_LEN || get_be(buf, 4) != HASH_HI(FTB_POSE_FIX_T_HASH) ||
            get_be(buf + 4, 4) != HASH_LO(FTB_POSE_FIX_T_HASH)) {
            lp->decode_errors++;
            continue;
        }
        /* buf + 8: utime, not used by the robot. ref_utime: its low 32 bits
         * are enough to tell the last status from an earlier one (they
         * repeat every 71 minutes; a fix is one status period old) */
        if (get_be(buf + 20, 4) != lp->last_status_ms * 1000UL)
            continue;
        for (i = 0; i < 3; i++)   /* x_mm, y_mm, theta_rad: one loop, one float call */
            d[i] = get_float(buf + 24 + 4 * i) - lp->reported[i];
        robot_pose_fix(&lp->robot, d[0], d[1], d[2], buf[36]);
    }
}

static void receive_tasks(robot_loop_t *lp)
{
    uint8_t buf[RADIO_BUF_LEN];
    int len;
    while ((len = hal_radio_recv(HAL_CH_TASK, buf, sizeof buf)) != 0) {
        robot_task_t t;
        if (len < 0 || task_unpack(buf, len, &t) != ERR_OK) {
            lp->decode_errors++;
            continue;
        }
        (void)robot_offer_task(&lp->robot, &t);   /* refusals show in the status */
    }
}

/* robot_status_t, x_mm to pose_fixes, has the same fields in the same
 * order as lcmtypes/robot_status_t.lcm after robot_id: 5 float, 4 int16,
 * 2 int8, 4 int16, 3 int8, 1 int16. send_status() writes each one byte-reversed from memory:
 * big-endian on the wire from a little-endian CPU, floats as their IEEE
 * 754 bits. One loop instead of a call per field. The checks below hold
 * the struct to that layout: no padding before any field but the last,
 * pose_fixes, which the host ABIs align to 2 bytes (offset 42; one byte of
 * padding after grid_heading) and the AVR's does not (offset 41);
 * STATUS_PAD skips that byte. */
#define STATUS_N_FIELDS 19
/* size of field i [bytes] */
#define STATUS_FIELD_LEN(i) ((i) < 5 ? 4u : ((i) == 9 || (i) == 10 || ((i) >= 15 && (i) <= 17)) ? 1u : 2u)
#define STATUS_POSE_FIXES_OFFSET (offsetof(robot_status_t, grid_heading) + 1u + STATUS_PAD)
#ifdef __AVR__
#define STATUS_PAD 0u
#else
#define STATUS_PAD 1u
#endif
#if !defined(__BYTE_ORDER__) || __BYTE_ORDER__ != __ORDER_LITTLE_ENDIAN__
#error "send_status() packs robot_status_t from little-endian memory"
#endif
typedef char status_is_packed[offsetof(robot_status_t, duty_left_permille) == 20 &&
                              offsetof(robot_status_t, active_kind) == 28 &&
                              offsetof(robot_status_t, last_error) == 30 &&
                              offsetof(robot_status_t, rejected) == 32 &&
                              offsetof(robot_status_t, coord_events) == 36 &&
                              offsetof(robot_status_t, grid_heading) == 40 &&
                              offsetof(robot_status_t, pose_fixes) == STATUS_POSE_FIXES_OFFSET
                              ? 1 : -1];

static void send_status(robot_loop_t *lp, uint32_t now_ms)
{
    robot_status_t s;
    uint8_t buf[STATUS_MSG_LEN];
    uint8_t *p = buf;
    const uint8_t *f = (const uint8_t *)&s;
    uint8_t i;

    robot_get_status(&lp->robot, &s);
    if (lp->decode_errors) {
        if (!s.last_error)
            s.last_error = ERR_DECODE;
        s.rejected = (int16_t)(s.rejected + lp->decode_errors);
    }
    /* fields in the order of lcmtypes/robot_status_t.lcm */
    p = put_be(p, HASH_HI(FTB_ROBOT_STATUS_T_HASH), 4);
    p = put_be(p, HASH_LO(FTB_ROBOT_STATUS_T_HASH), 4);
    p = put_utime_us(p, now_ms);                               /* utime [us] */
    p = put_be(p, hal_robot_id(), 2);                          /* robot_id */
    for (i = 0; i < STATUS_N_FIELDS; i++) {                    /* x_mm .. pose_fixes */
        const uint8_t *end, *next;
        if (STATUS_PAD && i == STATUS_N_FIELDS - 1)
            f += STATUS_PAD;                                   /* padding before pose_fixes */
        end = f + STATUS_FIELD_LEN(i);
        next = end;
        while (end != f)
            *p++ = *--end;
        f = next;
    }
    hal_radio_send(HAL_CH_STATUS, buf, (uint16_t)(p - buf));
    memcpy(lp->reported, &s.x_mm, sizeof lp->reported);       /* what a fix will refer to */
}

void robot_loop_reset(robot_loop_t *lp)
{
    lp->started = 0;
    lp->decode_errors = 0;
}

int robot_loop_step(robot_loop_t *lp, const robot_cfg_t *cfg, const robot_loop_cfg_t *lcfg)
{
    robot_input_t in = { 0 };
    robot_output_t out;
    in.now_ms = hal_time_ms();
    hal_encoders_read(&in.enc_left_ticks, &in.enc_right_ticks);
    in.rfid_tag_id = hal_rfid_read();
    if (!lp->started) {
        int rc = robot_init(&lp->robot, cfg, lcfg->start_x_mm, lcfg->start_y_mm,
                            lcfg->start_theta_rad, in.enc_left_ticks, in.enc_right_ticks,
                            in.now_ms);
        if (rc != ERR_OK) {
            hal_fault((int16_t)rc);
            return rc;
        }
        lp->started = 1;
        lp->last_status_ms = in.now_ms - lcfg->status_period_ms;   /* report at once */
    }
    receive_tasks(lp);
    receive_fixes(lp);
    robot_step(&lp->robot, &in, &out);
    hal_motors_set(out.duty_left_permille, out.duty_right_permille);
    if ((uint32_t)(in.now_ms - lp->last_status_ms) >= lcfg->status_period_ms) {
        send_status(lp, in.now_ms);
        lp->last_status_ms = in.now_ms;
    }
    hal_tick_done();
    return ERR_OK;
}

int robot_loop_run(robot_loop_t *lp, const robot_cfg_t *cfg, const robot_loop_cfg_t *lcfg)
{
    robot_loop_reset(lp);
    while (hal_wait_tick() == 0) {
        int rc = robot_loop_step(lp, cfg, lcfg);
        if (rc != ERR_OK)
            return rc;
    }
    return ERR_OK;
}
