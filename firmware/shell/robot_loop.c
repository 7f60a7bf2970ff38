/* robot_loop: see robot_loop.h.
 *
 * The radio messages (radio_table.h) are packed and unpacked here field by
 * field, in LCM's wire format: the 8-byte type hash, then each field of the
 * .lcm in order, big-endian, floats as their IEEE 754 bits. That is byte for
 * byte what lcm-gen's ftb_robot_status_t_encode() / ftb_task_t_decode() do,
 * but those cost ~1.5 KB of the ATmega16's flash (a call and its checks per
 * field, 64-bit arithmetic). The type hashes still come from the generated
 * code, so a change to the .lcm changes the hash the peers check: on the
 * host from __<type>_get_hash(), on the AVR as the constants of
 * ftb_hashes.h, which the build prints from those same functions (mk/avr.mk),
 * so the image needs no 64-bit arithmetic and no generated code. The hash
 * is compared and written as two 32-bit halves. The field lists below must
 * follow the .lcm files; the host robot runs this same code against the
 * command center's and the arena's generated code, so every sim run checks
 * it, and test_robot_loop compares each message with lcm-gen's.
 */
#include "robot_loop.h"

#include <stddef.h>
#include <string.h>

#include "angle.h"
#include "err.h"
#include "hal.h"
#include "radio_table.h"
#if defined(__AVR__) || defined(__XTENSA__)   /* targets without lcm-gen's C */
#include "ftb_hashes.h"         /* generated: RADIO_HASH_<NAME> constants */
#define RADIO_HASH(name, type) RADIO_HASH_##name
#else
/* lcm-gen's hash functions of the table's types (ftb_<type>.h) */
#define RADIO_X_HASH_FN(name, prefix, type, dir, len, per_step, handler) \
    int64_t __ftb_##type##_get_hash(void);
RADIO_TABLE(RADIO_X_HASH_FN)
#undef RADIO_X_HASH_FN
#define RADIO_HASH(name, type) ((uint64_t)__ftb_##type##_get_hash())
#endif
/* high and low 32 bits of a hash (constants on the AVR) */
#define HASH_HI(h) ((uint32_t)((h) >> 32))
#define HASH_LO(h) ((uint32_t)(h))

/* encoded lengths [bytes], from the table: RADIO_LEN_<NAME> */
#define RADIO_X_LEN(name, prefix, type, dir, len, per_step, handler) RADIO_LEN_##name = (len),
enum { RADIO_TABLE(RADIO_X_LEN) RADIO_LEN_END_ };
#undef RADIO_X_LEN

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

/* A big-endian IEEE 754 float at p. */
static float get_float(const uint8_t *p)
{
    union { uint32_t u; float f; } v;
    v.u = get_be(p, 4);
    return v.f;
}

/* Write f big-endian at p as its IEEE 754 bits; returns p + 4. */
static uint8_t *put_float(uint8_t *p, float f)
{
    union { uint32_t u; float f; } v;
    v.f = f;
    return put_be(p, v.u, 4);
}

/* f * scale rounded into *out [units]; ERR_RANGE if that is not finite or
 * beyond +-32767 (nothing written). */
static int to_i16(float f, float scale, int16_t *out)
{
    float s = f * scale;
    if (!(s >= -32767.0f && s <= 32767.0f))   /* also NaN */
        return ERR_RANGE;
    *out = (int16_t)(s < 0.0f ? s - 0.5f : s + 0.5f);
    return ERR_OK;
}

static void count_error(robot_loop_t *lp, int16_t *counter, int err)
{
    (*counter)++;
    lp->last_error = (int16_t)err;
}

/* ---- handlers of the kinds the robot takes (radio_table.h) ----
 * buf holds a whole message of the row's length with the row's type hash.
 * They return ERR_OK, or the refusal's ERR_* (counted by the caller). */

/* ftb_task_t: utime 8 (not used by the robot), seq 2, kind 1, arg 4, speed 2.
 * Refusals are the robot's own (status rejected / last_error). */
static int rx_task(robot_loop_t *lp, robot_input_t *in, const uint8_t *buf)
{
    robot_task_t t;
    (void)in;
    t.seq = (int16_t)get_be(buf + 16, 2);
    t.kind = (int8_t)buf[18];
    t.arg = (int32_t)get_be(buf + 19, 4);
    t.speed_mm_s = (int16_t)get_be(buf + 23, 2);
    (void)robot_offer_task(&lp->robot, &t);
    return ERR_OK;
}

/* ftb_pose_fix_t: utime 8, ref_utime 8, x_mm, y_mm, theta_rad, has_heading 1.
 * One that refers to the last status sent (ref_utime == its utime)
 * corrects the estimate by (fix - what that status reported); an older one
 * is stale: ignored. Refused (robot_pose_fix) when the robot is not in
 * camera master mode or a value is not finite. */
static int rx_pose_fix(robot_loop_t *lp, robot_input_t *in, const uint8_t *buf)
{
    float d[3];
    uint8_t i;
    (void)in;
    /* ref_utime: its low 32 bits are enough to tell the last status from an
     * earlier one (they repeat every 71 minutes; a fix is one status period
     * old) */
    if (get_be(buf + 20, 4) != lp->last_status_ms * 1000UL)
        return ERR_OK;
    if (buf[36] > 1u)
        return ERR_RANGE;                      /* has_heading is 0 or 1 */
    for (i = 0; i < 3; i++)   /* x_mm, y_mm, theta_rad: one loop, one float call */
        d[i] = get_float(buf + 24 + 4 * i) - lp->reported[i];
    return robot_pose_fix(&lp->robot, d[0], d[1], d[2], buf[36]);
}

/* ftb_radio_msg_t from a peer: utime 8, from_id 2, seq 2, kind 1, x_mm,
 * y_mm, theta_rad, v_mm_s, w_rad_s, formation 1, slot 1, role 1, peer_id 2,
 * arg 2. Into in->radio[] (receive() keeps room: per_step) as integers;
 * refused if from_id is not a peer's (1..NEIGH_ID_MAX, not ours), the kind is
 * unknown, or a value is not finite or (a pose) beyond its integer's range.
 * A speed beyond it is taken as the limit (+-32.767 m/s, rad/s: paper
 * 002's robots turn at up to ~250 rad/s for a few ms). */
static int rx_peer(robot_loop_t *lp, robot_input_t *in, const uint8_t *buf)
{
    neigh_msg_t *m = &in->radio[in->n_radio];
    int16_t v[5];
    uint16_t from = (uint16_t)get_be(buf + 16, 2);
    uint8_t i;
    (void)lp;
    if (from < 1u || from > NEIGH_ID_MAX || from == hal_robot_id())
        return ERR_RANGE;
    if ((int8_t)buf[20] < NEIGH_KIND_STATE || (int8_t)buf[20] > NEIGH_KIND_FORMATION)
        return ERR_KIND;
    for (i = 0; i < 5; i++) {                  /* x, y, theta, v, w */
        float f = get_float(buf + 21 + 4 * i);
        if (i == 2)
            f = angle_wrap_rad(f);             /* non-finite: unchanged, refused below */
        else if (i > 2) {                      /* v [mm/s], w [rad/s]: saturated; NaN refused below */
            float lim = i == 4 ? 32.767f : 32767.0f;
            f = f > lim ? lim : f < -lim ? -lim : f;
        }
        if (to_i16(f, (i == 2 || i == 4) ? 1000.0f : 1.0f, &v[i]) != ERR_OK)   /* rad -> mrad */
            return ERR_RANGE;
    }
    m->from_id = (uint8_t)from;
    m->seq = (int16_t)get_be(buf + 18, 2);
    m->kind = (int8_t)buf[20];
    m->x_mm = v[0];
    m->y_mm = v[1];
    m->theta_mrad = v[2];
    m->v_mm_s = v[3];
    m->w_mrad_s = v[4];
    m->formation = (int8_t)buf[41];
    m->slot = (int8_t)buf[42];
    m->role = (int8_t)buf[43];
    m->peer_id = (int16_t)get_be(buf + 44, 2);
    m->arg = (int16_t)get_be(buf + 46, 2);
    in->n_radio++;
    return ERR_OK;
}

/* ftb_formation_cmd_t: utime 8, seq 2, target_id 2, formation 1, n_slots 1,
 * robot_id 8 x 2, forward_mm 8 x 2, left_mm 8 x 2, net 8 x 1. This robot's
 * slot is the i with robot_id[i] == its id. Refused if the formation kind,
 * the slot count, the target or the net is bad (the formation mode,
 * mode_formation.h). Its row is the formation mode's (radio_table.h,
 * MODE_IF_formation): an image without the mode has no use for it. */
__attribute__((unused))
static int rx_formation(robot_loop_t *lp, robot_input_t *in, const uint8_t *buf)
{
    formation_offset_t off[FORMATION_MAX_SLOTS];
    mode_formation_msg_t f;
    mode_msg_t m = { MODE_MSG_FORMATION, 0, 0, &f };
    uint8_t i, n = buf[21], id = hal_robot_id();
    uint16_t target = (uint16_t)get_be(buf + 18, 2);
    (void)in;
    if (buf[20] < FORMATION_LINE || buf[20] > FORMATION_CUSTOM || n < 1u || n > FORMATION_MAX_SLOTS)
        return ERR_RANGE;
    f.slot = -1;
    for (i = 0; i < n; i++) {
        if (get_be(buf + 22 + 2 * i, 2) == id)
            f.slot = (int8_t)i;
        off[i].forward_mm = (int16_t)get_be(buf + 38 + 2 * i, 2);
        off[i].left_mm = (int16_t)get_be(buf + 54 + 2 * i, 2);
    }
    if (formation_make_custom(&f.shape, off, n, buf + 70) != ERR_OK)
        return ERR_RANGE;
    f.shape.kind = buf[20];                    /* the command's kind: what the peers compare */
    f.seq = (int16_t)get_be(buf + 16, 2);
    f.target_id = (uint8_t)(target > NEIGH_ID_MAX ? 0u : target);
    f.self_is_target = target == id;
    return robot_mode_msg(&lp->robot, &m) < 0 ? ERR_RANGE : ERR_OK;
}

typedef int (*radio_handler_t)(robot_loop_t *lp, robot_input_t *in, const uint8_t *buf);

/* Take up to per_step messages of channel ch: check length and type hash,
 * then the handler. noinline: one copy for every row (AVR flash). */
__attribute__((noinline))
static void receive(robot_loop_t *lp, robot_input_t *in, hal_channel_t ch, uint32_t hash_hi,
                    uint32_t hash_lo, uint8_t len, uint8_t per_step, radio_handler_t handle)
{
    uint8_t buf[RADIO_RX_MAX_LEN];
    int n, rc;
    while (per_step-- > 0 && (n = hal_radio_recv(ch, buf, sizeof buf)) != 0) {
        if (n < len || get_be(buf, 4) != hash_hi || get_be(buf + 4, 4) != hash_lo)
            rc = ERR_DECODE;
        else
            rc = handle(lp, in, buf);
        if (rc != ERR_OK)
            count_error(lp, &lp->decode_errors, rc);
    }
}

/* Every kind the robot takes, in table order. */
static void receive_all(robot_loop_t *lp, robot_input_t *in)
{
#define RADIO_X_RECEIVE(name, prefix, type, dir, len, per_step, handler)               \
    if ((dir) != RADIO_TO_CC)                                                          \
        receive(lp, in, HAL_CH_##name, HASH_HI(RADIO_HASH(name, type)),                \
                HASH_LO(RADIO_HASH(name, type)), (len), (per_step), (handler));
    RADIO_TABLE(RADIO_X_RECEIVE)
#undef RADIO_X_RECEIVE
}

/* Hand a packed message to the HAL; a refused send is counted. */
static void send(robot_loop_t *lp, hal_channel_t ch, const uint8_t *buf, uint8_t len)
{
    int rc = hal_radio_send(ch, buf, len);
    if (rc != ERR_OK)
        count_error(lp, &lp->send_errors, rc);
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

/* A status message built in place (AVR stack): the 18 header bytes lie
 * right before the status struct, whose fields are then byte-reversed where
 * they are; s at offset 20 keeps its floats aligned on the host. */
typedef struct {
    uint8_t unused[2];
    uint8_t head[18];                                          /* hash 8, utime 8, robot_id 2 */
    robot_status_t s;
} status_msg_t;
typedef char head_just_before_s[offsetof(status_msg_t, s) == 20 &&
                                offsetof(status_msg_t, head) == 2 ? 1 : -1];

/* noinline (and send_state): their buffers stay out of robot_loop_step()'s
 * frame, which is on the stack under robot_step()'s deepest calls (AVR) */
__attribute__((noinline))
static void send_status(robot_loop_t *lp, uint32_t now_ms)
{
    status_msg_t m;
    uint8_t *p = m.head, *f = (uint8_t *)&m.s;
    uint8_t i, j, n;

    robot_get_status(&lp->robot, &m.s);
    m.s.rejected = (int16_t)(m.s.rejected + lp->decode_errors);   /* the shell's refusals too */
    if (!m.s.last_error)
        m.s.last_error = lp->last_error;
    memcpy(lp->reported, &m.s.x_mm, sizeof lp->reported);     /* what a fix will refer to */
    /* fields in the order of lcmtypes/robot_status_t.lcm */
    p = put_be(p, HASH_HI(RADIO_HASH(STATUS, robot_status_t)), 4);
    p = put_be(p, HASH_LO(RADIO_HASH(STATUS, robot_status_t)), 4);
    p = put_utime_us(p, now_ms);                               /* utime [us] */
    p = put_be(p, hal_robot_id(), 2);                          /* robot_id; p == f now */
    for (i = 0; i < STATUS_N_FIELDS; i++) {                    /* x_mm .. pose_fixes */
        n = STATUS_FIELD_LEN(i);
        if (STATUS_PAD && i == STATUS_N_FIELDS - 1)
            f += STATUS_PAD;                                   /* padding before pose_fixes */
        for (j = 0; j < n / 2u; j++) {                         /* big-endian, in place */
            uint8_t t = f[j];
            f[j] = f[n - 1u - j];
            f[n - 1u - j] = t;
        }
        if (p != f)
            memmove(p, f, n);                                  /* close the padding up */
        p += n;
        f += n;
    }
    send(lp, HAL_CH_STATUS, m.head, (uint8_t)(p - m.head));
}

/* Broadcast the robot's state (now 0): ftb_radio_msg_t with its pose
 * estimate, forward speed and yaw rate (from the measured wheel speeds)
 * and the mode's fields (robot_mode_radio(): formation, slot, role,
 * peer_id, arg; kind STATE). Or (now 1) the message the mode sends at once,
 * if it has one: its kind and fields, and its v, w if it has them (a
 * KIND_COMMAND). */
__attribute__((noinline))
static void send_state(robot_loop_t *lp, uint32_t now_ms, uint8_t now)
{
    const odom_t *o = &lp->robot.odom;
    mode_radio_t m;
    uint8_t buf[RADIO_LEN_PEER];
    uint8_t *p = buf;
    const mode_radio_t *b = &m;

    /* MODE_RADIO_NONE, field by field: no copy of a template (AVR RAM) */
    m.kind = NEIGH_KIND_STATE;
    m.formation = 0;
    m.slot = -1;
    m.role = NEIGH_ROLE_NONE;
    m.peer_id = 0;
    m.arg = 0;
    m.has_twist = 0;
    m.v_mm_s = m.w_rad_s = 0.0f;
    if (!robot_mode_radio(&lp->robot, now, &m) && now)
        return;
    p = put_be(p, HASH_HI(RADIO_HASH(PEER, radio_msg_t)), 4);
    p = put_be(p, HASH_LO(RADIO_HASH(PEER, radio_msg_t)), 4);
    p = put_utime_us(p, now_ms);                               /* utime [us] */
    p = put_be(p, hal_robot_id(), 2);                          /* from_id */
    p = put_be(p, (uint16_t)lp->radio_seq, 2);                 /* seq */
    *p++ = (uint8_t)b->kind;                                   /* kind */
    p = put_float(p, o->x_mm);
    p = put_float(p, o->y_mm);
    p = put_float(p, o->theta_rad);
    /* v [mm/s], w [rad/s]: the robot's own, or a KIND_COMMAND's */
    p = put_float(p, b->has_twist ? b->v_mm_s : 0.5f * (o->v_left_mm_s + o->v_right_mm_s));
    p = put_float(p, b->has_twist ? b->w_rad_s : (o->v_right_mm_s - o->v_left_mm_s) / lp->robot.cfg->odom.wheel_base_mm);
    *p++ = (uint8_t)b->formation;                              /* formation, 0: none */
    *p++ = (uint8_t)b->slot;                                   /* slot, -1: none */
    *p++ = (uint8_t)b->role;                                   /* role */
    p = put_be(p, (uint16_t)b->peer_id, 2);                    /* peer_id */
    p = put_be(p, (uint16_t)b->arg, 2);                        /* arg */
    lp->radio_seq++;
    send(lp, HAL_CH_PEER, buf, (uint8_t)(p - buf));
}

void robot_loop_reset(robot_loop_t *lp)
{
    lp->started = 0;
    lp->decode_errors = 0;
    lp->send_errors = 0;
    lp->last_error = 0;
    lp->radio_seq = 0;
}

int robot_loop_step(robot_loop_t *lp, const robot_cfg_t *cfg, const robot_loop_cfg_t *lcfg)
{
    robot_input_t in;
    robot_output_t out;
    memset(&in, 0, sizeof in);
    hal_read_inputs(&in);
    if (!lp->started) {
        int rc = robot_init(&lp->robot, cfg, lcfg->start_x_mm, lcfg->start_y_mm,
                            lcfg->start_theta_rad, in.enc_left_ticks, in.enc_right_ticks,
                            in.now_ms);
        if (rc != ERR_OK) {
            hal_fault((int16_t)rc);
            return rc;
        }
        lp->started = 1;
        /* the first status and the first broadcast half a period apart:
         * with equal periods the two never share a tick (the AVR's TX ring
         * holds one frame of either). On the bus the status comes at once.
         * Behind the AVR's serial link the status comes half a period in and
         * the broadcast a period in: the command center answers a status at its
         * next status-period tick (a camera fix refers to that status and
         * counts only before the robot's next one, rx_pose_fix), and a fix
         * takes 10.4 ms over the 38400-baud line; with the status on the
         * command center's phase (at once) every fix came 0.4 ms late and
         * none counted (paper 003's Drill never started); half a period
         * leaves room for the status's 17 ms before the command center's
         * tick and for the fix's 10 ms before the next status
         * (docs/hardware.md, "The Drill on Spark V images"). */
#ifdef __AVR__
        lp->last_status_ms = in.now_ms - lcfg->status_period_ms / 2u;
        lp->last_radio_ms = in.now_ms;
#else
        lp->last_status_ms = in.now_ms - lcfg->status_period_ms;   /* report at once */
        lp->last_radio_ms = in.now_ms - (uint32_t)(lcfg->radio_period_ms - lcfg->radio_period_ms / 2u);
#endif
    }
    receive_all(lp, &in);
    robot_step(&lp->robot, &in, &out);
    hal_motors_set(out.duty_left_permille, out.duty_right_permille);
    /* a message of the mode at once (with the pose): the role switching's,
     * a centralized leader's command (an image without modes has none) */
    if (MODE_TABLE_COUNT > 0)
        send_state(lp, in.now_ms, 1);
    if ((uint32_t)(in.now_ms - lp->last_status_ms) >= lcfg->status_period_ms) {
        send_status(lp, in.now_ms);
        lp->last_status_ms = in.now_ms;
    }
    if (lcfg->radio_period_ms != 0 &&
        (uint32_t)(in.now_ms - lp->last_radio_ms) >= lcfg->radio_period_ms) {
        send_state(lp, in.now_ms, 0);
        lp->last_radio_ms = in.now_ms;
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
