/* robot_loop: see robot_loop.h.
 *
 * The radio messages (radio_table.h) are packed and unpacked by the code
 * generated from the .lcm files (build/proto/msg_<type>.h, proto/msg.h): a
 * handler gets the row's message as its struct, with the field checks the
 * .lcm declares (ranges, finite floats, known kinds) run by the generated
 * msg_<type>_check(). On the AVR a message is decoded and encoded in place
 * (the struct is the wire layout there), so the buffers are the stack's
 * only cost. utime is written by proto_put_utime_ms(): now_ms * 1000
 * without 64-bit arithmetic. test_robot_loop and test_msg compare every
 * message with lcm-gen's.
 */
#include "robot_loop.h"

#include <stddef.h>
#include <string.h>

#include "angle.h"
#include "err.h"
#include "hal.h"
#include "msg_radio.h"          /* generated: RADIO_LEN_<NAME>, RADIO_HASH_HI/LO_<NAME>, msg_<type>.h */
#include "radio_table.h"

typedef char radio_ids_are_neigh_ids[MSG_RADIO_MSG_FROM_ID_MAX == NEIGH_ID_MAX ? 1 : -1];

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
 * buf holds a whole message of at least the row's length with the row's
 * type hash (the handler may decode it in place). They return ERR_OK, or
 * the refusal's ERR_* (counted by the caller). */

/* A task; its refusals are the robot's own (status rejected / last_error). */
static int rx_task(robot_loop_t *lp, robot_input_t *in, uint8_t *buf)
{
    msg_task_t mm;
    const msg_task_t *m = msg_task_unpack(&mm, buf);
    robot_task_t t;
    (void)in;
    t.seq = m->seq;
    t.kind = m->kind;
    t.arg = m->arg;
    t.speed_mm_s = m->speed_mm_s;
    (void)robot_offer_task(&lp->robot, &t);
    return ERR_OK;
}

/* A position fix. One that refers to the last status sent (ref_utime == its utime)
 * corrects the estimate by (fix - what that status reported); an older one
 * is stale: ignored. Refused when a value is not finite or has_heading is
 * not 0 or 1 (msg_pose_fix_check), and by robot_pose_fix when the robot is
 * not in camera master mode. */
typedef char fix_xy_theta_in_a_row[offsetof(msg_pose_fix_t, theta_rad) - offsetof(msg_pose_fix_t, x_mm) ==
                                   2 * sizeof(float) ? 1 : -1];
static int rx_pose_fix(robot_loop_t *lp, robot_input_t *in, uint8_t *buf)
{
    msg_pose_fix_t mm;
    const msg_pose_fix_t *m = msg_pose_fix_unpack(&mm, buf);
    const float *f = &m->x_mm;                 /* x_mm, y_mm, theta_rad */
    float d[3];
    uint8_t i;
    (void)in;
    /* ref_utime: its low 32 bits are enough to tell the last status from an
     * earlier one (they repeat every 71 minutes; a fix is one status period
     * old) */
    if ((uint32_t)m->ref_utime != lp->last_status_ms * 1000UL)
        return ERR_OK;
    int rc = msg_pose_fix_check(m);            /* has_heading 0 or 1, finite values */
    if (rc != 0)
        return rc == MSG_BAD_POSE_FIX_HAS_HEADING ? ERR_RANGE : ERR_INVAL;
    for (i = 0; i < 3; i++)   /* one loop, one float call */
        d[i] = f[i] - lp->reported[i];
    return robot_pose_fix(&lp->robot, d[0], d[1], d[2], (uint8_t)m->has_heading);
}

/* A peer's radio_msg_t, into in->radio[] (receive() keeps room: per_step) as integers;
 * refused if from_id is not a peer's (1..NEIGH_ID_MAX, not ours), the kind is
 * unknown, or a value is not finite or (a pose) beyond its integer's range.
 * A speed beyond it is taken as the limit (+-32.767 m/s, rad/s: paper
 * 002's robots turn at up to ~250 rad/s for a few ms). */
typedef char peer_floats_in_a_row[offsetof(msg_radio_msg_t, w_rad_s) - offsetof(msg_radio_msg_t, x_mm) ==
                                  4 * sizeof(float) ? 1 : -1];
static int rx_peer(robot_loop_t *lp, robot_input_t *in, uint8_t *buf)
{
    neigh_msg_t *m = &in->radio[in->n_radio];
    msg_radio_msg_t pp;
    const msg_radio_msg_t *p = msg_radio_msg_unpack(&pp, buf);
    const float *pf = &p->x_mm;                /* x, y, theta, v, w */
    int16_t v[5];
    uint8_t i;
    int rc = msg_radio_msg_check(p);           /* from_id 1..NEIGH_ID_MAX, a known kind, finite */
    (void)lp;
    if (rc == MSG_BAD_RADIO_MSG_KIND)
        return ERR_KIND;
    if (rc != 0 || p->from_id == hal_robot_id())
        return ERR_RANGE;
    for (i = 0; i < 5; i++) {
        float f = pf[i];
        if (i == 2)
            f = angle_wrap_rad(f);             /* finite: msg_radio_msg_check refused the rest */
        else if (i > 2) {                      /* v [mm/s], w [rad/s]: saturated */
            float lim = i == 4 ? 32.767f : 32767.0f;
            f = f > lim ? lim : f < -lim ? -lim : f;
        }
        if (to_i16(f, (i == 2 || i == 4) ? 1000.0f : 1.0f, &v[i]) != ERR_OK)   /* rad -> mrad; a pose beyond int16 */
            return ERR_RANGE;
    }
    m->from_id = (uint8_t)p->from_id;
    m->seq = p->seq;
    m->kind = p->kind;
    m->x_mm = v[0];
    m->y_mm = v[1];
    m->theta_mrad = v[2];
    m->v_mm_s = v[3];
    m->w_mrad_s = v[4];
    m->formation = p->formation;
    m->slot = p->slot;
    m->role = p->role;
    m->peer_id = p->peer_id;
    m->arg = p->arg;
    in->n_radio++;
    return ERR_OK;
}

/* A formation command. This robot's slot is the i with robot_id[i] == its
 * id. Refused if the formation kind, the slot count, the target or an id is
 * bad (msg_formation_cmd_check()), or the shape or net (the formation mode,
 * mode_formation.h). Its row is the formation mode's (radio_table.h's
 * RADIO_IF_FORMATION, where mode_table.h's MODE_IF_formation holds the
 * mode): an image without the mode has no use for it. */
typedef char formation_row_where_the_mode_is[(0 MODE_IF_formation(+1)) == RADIO_FORMATION ? 1 : -1];
typedef char formation_kinds_are_the_commands[FORMATION_LINE == MSG_FORMATION_CMD_LINE &&
                                              FORMATION_CUSTOM == MSG_FORMATION_CMD_CUSTOM &&
                                              MSG_FORMATION_CMD_N_SLOTS_MAX == FORMATION_MAX_SLOTS ? 1 : -1];
__attribute__((unused))
static int rx_formation(robot_loop_t *lp, robot_input_t *in, uint8_t *buf)
{
    formation_offset_t off[FORMATION_MAX_SLOTS];
    mode_formation_msg_t f;
    mode_msg_t m = { MODE_MSG_FORMATION, 0, 0, &f };
    msg_formation_cmd_t cc;
    const msg_formation_cmd_t *c = msg_formation_cmd_unpack(&cc, buf);
    uint8_t i, id = hal_robot_id();
    (void)in;
    if (msg_formation_cmd_check(c) != 0)
        return ERR_RANGE;
    f.slot = -1;
    for (i = 0; i < (uint8_t)c->n_slots; i++) {
        if (c->robot_id[i] == id)
            f.slot = (int8_t)i;
        off[i].forward_mm = c->forward_mm[i];
        off[i].left_mm = c->left_mm[i];
    }
    if (formation_make_custom(&f.shape, off, (uint8_t)c->n_slots, (const uint8_t *)c->net) != ERR_OK)
        return ERR_RANGE;
    f.shape.kind = (uint8_t)c->formation;      /* the command's kind: what the peers compare */
    f.seq = c->seq;
    f.target_id = (uint8_t)c->target_id;       /* 1..255 (checked) */
    f.self_is_target = c->target_id == id;
    return robot_mode_msg(&lp->robot, &m) < 0 ? ERR_RANGE : ERR_OK;
}

typedef int (*radio_handler_t)(robot_loop_t *lp, robot_input_t *in, uint8_t *buf);

/* Take up to per_step messages of channel ch: check length and type hash,
 * then the handler. noinline: one copy for every row (AVR flash). */
__attribute__((noinline))
static void receive(robot_loop_t *lp, robot_input_t *in, hal_channel_t ch, uint32_t hash_hi,
                    uint32_t hash_lo, uint8_t len, uint8_t per_step, radio_handler_t handle)
{
    uint8_t buf[RADIO_RX_MAX_LEN];
    int n, rc;
    while (per_step-- > 0 && (n = hal_radio_recv(ch, buf, sizeof buf)) != 0) {
        if (n < len || !proto_hash_is(buf, hash_hi, hash_lo))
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
        receive(lp, in, HAL_CH_##name, RADIO_HASH_HI_##name, RADIO_HASH_LO_##name,    \
                RADIO_LEN_##name, (per_step), (handler));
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

/* The core's robot_status_t is the message's tail, x_mm to pose_fixes (the
 * fields of lcmtypes/robot_status_t.lcm after utime and robot_id, in that
 * order): robot_get_status() fills it in the message's struct, which is
 * then packed (in place on the AVR). */
#define STATUS_AT(f) (offsetof(msg_robot_status_t, f) - offsetof(msg_robot_status_t, x_mm))
typedef char status_is_the_tail[sizeof(robot_status_t) == sizeof(msg_robot_status_t) - offsetof(msg_robot_status_t, x_mm) &&
                                offsetof(robot_status_t, duty_left_permille) == STATUS_AT(duty_left_permille) &&
                                offsetof(robot_status_t, active_kind) == STATUS_AT(active_kind) &&
                                offsetof(robot_status_t, last_error) == STATUS_AT(last_error) &&
                                offsetof(robot_status_t, coord_events) == STATUS_AT(coord_events) &&
                                offsetof(robot_status_t, grid_heading) == STATUS_AT(grid_heading) &&
                                offsetof(robot_status_t, pose_fixes) == STATUS_AT(pose_fixes) ? 1 : -1];

/* noinline (and send_state): their buffers stay out of robot_loop_step()'s
 * frame, which is on the stack under robot_step()'s deepest calls (AVR) */
__attribute__((noinline))
static void send_status(robot_loop_t *lp, uint32_t now_ms)
{
    uint8_t buf[RADIO_LEN_STATUS];
    msg_robot_status_t mm, *m = msg_robot_status_out(&mm, buf);
    robot_status_t *s = (robot_status_t *)(void *)&m->x_mm;

    robot_get_status(&lp->robot, s);
    s->rejected = (int16_t)(s->rejected + lp->decode_errors);   /* the shell's refusals too */
    if (!s->last_error)
        s->last_error = lp->last_error;
    memcpy(lp->reported, &s->x_mm, sizeof lp->reported);     /* what a fix will refer to */
    m->robot_id = hal_robot_id();
    msg_robot_status_pack(buf, m);
    proto_put_utime_ms(buf + MSG_ROBOT_STATUS_AT_UTIME, now_ms);   /* utime [us] */
    send(lp, HAL_CH_STATUS, buf, RADIO_LEN_STATUS);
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
    msg_radio_msg_t rr, *r = msg_radio_msg_out(&rr, buf);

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
    r->from_id = hal_robot_id();
    r->seq = lp->radio_seq;
    r->kind = m.kind;
    r->x_mm = o->x_mm;
    r->y_mm = o->y_mm;
    r->theta_rad = o->theta_rad;
    /* v [mm/s], w [rad/s]: the robot's own, or a KIND_COMMAND's */
    r->v_mm_s = m.has_twist ? m.v_mm_s : 0.5f * (o->v_left_mm_s + o->v_right_mm_s);
    r->w_rad_s = m.has_twist ? m.w_rad_s : (o->v_right_mm_s - o->v_left_mm_s) / lp->robot.cfg->odom.wheel_base_mm;
    r->formation = m.formation;                /* 0: none */
    r->slot = m.slot;                          /* -1: none */
    r->role = m.role;
    r->peer_id = m.peer_id;
    r->arg = m.arg;
    lp->radio_seq++;
    msg_radio_msg_pack(buf, r);
    proto_put_utime_ms(buf + MSG_RADIO_MSG_AT_UTIME, now_ms);  /* utime [us] */
    send(lp, HAL_CH_PEER, buf, RADIO_LEN_PEER);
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
