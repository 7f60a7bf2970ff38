/* hal_host: see hal_host.h. One process, so the port's state is one
 * file-scope struct (allowed in port/, never in core/).
 *
 * Every field taken from the bus is checked here before the firmware sees
 * it; a bad message is counted per channel, reported rate-limited (a line
 * a second per channel at most) and ignored:
 *   SIM_TICK    the lockstep participant's rules (common/participant.h, as
 *               the command center's and avrsim's): it decodes; run_id is this
 *               run's (FTB_RUN_ID); period and utime fit the scenario's tick;
 *               no tick we have not acked is skipped; then, when the tick is
 *               taken, each hosted robot's sensors appear once, with
 *               16-bit encoder counters, a 16-bit tag id, finite ranges; a
 *               radio delivery's receiver mask has a bit per robot of the
 *               tick and none beyond, and it comes from a robot 1..255 other
 *               than the receiver, with a known kind and finite values (a
 *               bad delivery is dropped alone, the rest of the tick is used)
 *   TASK_Rnn, POSE_FIX_Rnn, FORMATION_CMD (radio_table.h's RADIO_FROM_CC
 *               and RADIO_FROM_CC_ALL rows): at least the row's length (a
 *               trailer after the message is not passed on) and its type
 *               hash; a task robot_task_check() accepts; a fix with finite
 *               values and has_heading 0 or 1; a formation command with a
 *               known kind, 1..8 slots, a target 1..255 and robot ids 0..255
 *               (the robot checks its shape and net)
 */
#include "hal.h"
#include "hal_host.h"

#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "bus.h"
#include "channel.h"
#include "err.h"
#include "ftb_sim_ack_t.h"
#include "msg_formation_cmd_lcm.h"   /* generated (proto/msggen.py): the field checks */
#include "msg_pose_fix_lcm.h"
#include "msg_sim_tick_lcm.h"
#include "msg_task_lcm.h"
#include "participant.h"
#include "radio_channel.h"

/* Messages one robot's channel holds between two steps: every peer's
 * broadcast of one tick fits (SCN_MAX_ROBOTS). RAM: RX_SLOTS * RX_BYTES
 * per channel and robot. */
#define RX_SLOTS 64
#define RX_BYTES 80
/* LCM's queue per subscription (1.3.1 keeps 30 by default and drops the
 * rest silently): room for a burst of every robot's messages. */
#define SUB_QUEUE 256

typedef struct {
    uint8_t data[RX_SLOTS][RX_BYTES];
    int len[RX_SLOTS];
    int head, count;
} rx_queue_t;

typedef struct {               /* one hosted robot */
    int id;
    char name[8];              /* "R03" */
    char ch[HAL_CH_COUNT][16]; /* its channel of each radio_table.h row: TASK_R03, ... */
    int32_t enc_left, enc_right;
    uint16_t rfid_tag_id;      /* read during the last tick, 0 = none */
    uint32_t rfid_read_ms;     /* when, on the robot clock [ms] */
    uint8_t n_ranges;
    uint16_t range_mm[ROBOT_MAX_RANGES];
    double fault_exit_s;       /* < 0: none */
    rx_queue_t rx[HAL_CH_COUNT];   /* per channel it takes */
} hosted_t;

/* radio_table.h as data: channel prefix, direction, encoded length, type
 * fingerprint (the generated RADIO_HASH_HI/LO_<NAME>) */
typedef struct {
    const char *prefix;
    int dir;
    int len;
    uint32_t hash_hi, hash_lo;
} row_t;
#define HOST_X_ROW(name, prefix, type, dir, len, per_step, handler) \
    [HAL_CH_##name] = { prefix, dir, len, RADIO_HASH_HI_##name, RADIO_HASH_LO_##name },
static const row_t ROWS[HAL_CH_COUNT] = { RADIO_TABLE(HOST_X_ROW) };
#undef HOST_X_ROW

/* a row the command center sends (to one robot or to all) */
static int from_cc(hal_channel_t ch) { return ROWS[ch].dir == RADIO_FROM_CC || ROWS[ch].dir == RADIO_FROM_CC_ALL; }

static struct {
    tx_t *tx;                  /* the bus, or one process (transport.h) */
    char name[24];             /* process name */
    participant_t part;        /* the lockstep: SIM_TICK in, SIM_ACK_<name> out, repeats answered */
    int n, cur;
    hosted_t r[HAL_HOST_MAX_ROBOTS];
    int16_t hosted_by_id[NEIGH_ID_MAX + 1];   /* robot id -> index into r, -1 not hosted */
    double idle_timeout_s;
    int32_t tick;              /* last tick run (-1 before the first) */
    int64_t utime;
    int exit_status;
    int16_t ack_ids[HAL_HOST_MAX_ROBOTS];
    ftb_motor_cmd_t ack_motors[HAL_HOST_MAX_ROBOTS];
    ftb_sim_ack_t ack;
    int have_bounds;           /* pose fixes are held to the arena (hal_host_set_bounds) */
    double bounds[4];          /* x_min, x_max, y_min, y_max [mm] */
} H;

/* Count a bad message on channel and report it, rate-limited (bus.h). */
static void reject(const char *channel, const char *fmt, ...)
    __attribute__((format(printf, 2, 3)));
static void reject(const char *channel, const char *fmt, ...)
{
    char why[120];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(why, sizeof why, fmt, ap);
    va_end(ap);
    bus_reject(H.name, channel, why);
}

typedef char limits_agree[MSG_RADIO_MSG_FROM_ID_MAX == NEIGH_ID_MAX &&
                          MSG_SIM_ROBOT_SENSORS_N_RANGES_MAX == ROBOT_MAX_RANGES ? 1 : -1];

/* Why a peer's radio message cannot be used by robot `to`, or NULL: the
 * type's checks (from_id, kind, finite values), and not its own. */
static const char *radio_msg_bad(const ftb_radio_msg_t *m, int to)
{
    int bad = msg_radio_msg_check_lcm(m);
    if (bad)
        return msg_radio_msg_why(bad);
    return m->from_id == to ? "delivered to its own sender" : NULL;
}

static void enqueue(rx_queue_t *q, const void *data, int len, const char *channel)
{
    if (q->count == RX_SLOTS || len > RX_BYTES) {
        reject(channel, "%d-byte message dropped: the robot's queue is full or it is too long", len);
        return;
    }
    int slot = (q->head + q->count) % RX_SLOTS;
    memcpy(q->data[slot], data, (size_t)len);
    q->len[slot] = len;
    q->count++;
}

/* The radio deliveries of tick t for our robots (idx[k]: robot k's entry
 * in t->robots[], whose bit in a delivery's receiver mask says it hears it),
 * as the LCM bytes the firmware decodes (the same as a serial radio hands it). */
static void take_radio(const ftb_sim_tick_t *t, const int idx[])
{
    for (int j = 0; j < t->n_radio; j++) {
        const ftb_sim_radio_rx_t *rx = &t->radio[j];
        uint8_t buf[RX_BYTES];
        int len = -1;
        if (rx->n_mask == 0)
            continue;   /* no receiver */
        if (!participant_mask_fits(rx, t->n_robots)) {
            reject("SIM_TICK", "radio[%d] from %d: a receiver mask of %d words for %d robots", j,
                   (int)rx->msg.from_id, (int)rx->n_mask, (int)t->n_robots);
            continue;
        }
        for (int k = 0; k < H.n; k++) {
            if (!participant_mask_has(rx, idx[k]))
                continue;   /* not for robot k */
            const char *why = radio_msg_bad(&rx->msg, H.r[k].id);
            if (why) {
                reject("SIM_TICK", "radio[%d] from %d to %s: %s", j, (int)rx->msg.from_id, H.r[k].name, why);
                continue;
            }
            if (len < 0)
                len = ftb_radio_msg_t_encode(buf, 0, sizeof buf, &rx->msg);
            if (len > 0)
                enqueue(&H.r[k].rx[HAL_CH_PEER], buf, len, H.r[k].ch[HAL_CH_PEER]);
        }
    }
}

/* Check the sensors of our robots in t; 0 and the index of each one's
 * entry in idx[], or -1 (reported). */
static int check_sensors(const ftb_sim_tick_t *t, int idx[])
{
    for (int k = 0; k < H.n; k++)
        idx[k] = -1;
    for (int i = 0; i < t->n_robots; i++) {   /* one pass: the id table says whose entry it is */
        int id = t->robots[i].robot_id, k = id >= 0 && id <= NEIGH_ID_MAX ? H.hosted_by_id[id] : -1;
        if (k < 0)
            continue;
        if (idx[k] >= 0) {
            reject("SIM_TICK", "tick %d: robot %d appears twice", (int)t->tick, id);
            return -1;
        }
        idx[k] = i;
    }
    for (int k = 0; k < H.n; k++) {
        if (idx[k] < 0) {
            reject("SIM_TICK", "tick %d: no sensors for %s", (int)t->tick, H.r[k].name);
            return -1;
        }
        const ftb_sim_robot_sensors_t *s = &t->robots[idx[k]];
        int bad = msg_encoder_check_lcm(&s->encoder);   /* 16-bit counters, tag, ranges */
        const char *why = bad ? msg_encoder_why(bad) : msg_sim_robot_sensors_why(msg_sim_robot_sensors_check_lcm(s));
        if (why) {
            reject("SIM_TICK", "tick %d: %s: %s", (int)t->tick, H.r[k].name, why);
            return -1;
        }
    }
    return 0;
}

/* Tick t, handed over by the participant: each hosted robot's sensors and
 * radio deliveries into its state. 0, or -1 if its sensors are bad (reported:
 * the tick is not run and not acked). */
static int take_sensors(const ftb_sim_tick_t *t)
{
    int idx[HAL_HOST_MAX_ROBOTS];
    if (check_sensors(t, idx) != 0)
        return -1;
    for (int k = 0; k < H.n; k++) {
        const ftb_sim_robot_sensors_t *s = &t->robots[idx[k]];
        hosted_t *r = &H.r[k];
        r->enc_left = s->encoder.left_ticks;
        r->enc_right = s->encoder.right_ticks;
        r->rfid_tag_id = (uint16_t)s->rfid_tag_id;
        /* outside [0, utime]: the core takes it as now */
        r->rfid_read_ms = s->rfid_read_utime >= 0 && s->rfid_read_utime <= t->utime
                          ? (uint32_t)(s->rfid_read_utime / 1000) : (uint32_t)(t->utime / 1000);
        r->n_ranges = (uint8_t)s->n_ranges;
        for (int i = 0; i < s->n_ranges; i++)   /* [mm], 0..65534 */
            r->range_mm[i] = (uint16_t)lrintf(fminf(fmaxf(s->range_mm[i], 0.0f), 65534.0f));
    }
    take_radio(t, idx);
    H.tick = t->tick;
    H.utime = t->utime;
    return 0;
}

/* Why a message for ch (exact length and hash already checked) is bad, or
 * NULL; writes the reason into why. */
static const char *message_bad(hal_channel_t ch, const void *data, int len, char *why, size_t n)
{
    if (ch == HAL_CH_TASK) {
        ftb_task_t m;
        if (ftb_task_t_decode(data, 0, len, &m) < 0)
            return "does not decode";
        robot_task_t t = { .seq = m.seq, .kind = m.kind, .arg = m.arg, .speed_mm_s = m.speed_mm_s };
        int rc = robot_task_check(&t);
        if (rc == ERR_KIND)
            snprintf(why, n, "seq %d: kind %d unknown", (int)m.seq, (int)m.kind);
        else if (rc != ERR_OK)
            snprintf(why, n, "seq %d kind %d arg %ld speed %d mm/s out of range", (int)m.seq,
                     (int)m.kind, (long)m.arg, (int)m.speed_mm_s);
        return rc == ERR_OK ? NULL : why;
    }
    if (ch == HAL_CH_POSE_FIX) {
        ftb_pose_fix_t f;
        if (ftb_pose_fix_t_decode(data, 0, len, &f) < 0)
            return "does not decode";
        const char *bad = msg_pose_fix_why(msg_pose_fix_check_lcm(&f));   /* finite, has_heading 0 or 1 */
        if (bad)
            return bad;
        const double *b = H.bounds, m = HAL_HOST_FIX_MARGIN_MM;
        if (H.have_bounds && (f.x_mm < b[0] - m || f.x_mm > b[1] + m || f.y_mm < b[2] - m || f.y_mm > b[3] + m)) {
            snprintf(why, n, "(%g, %g) mm outside the arena [%g, %g] x [%g, %g] mm", (double)f.x_mm,
                     (double)f.y_mm, b[0], b[1], b[2], b[3]);
            return why;
        }
        if (f.has_heading && fabsf(f.theta_rad) > 4.0f * (float)M_PI) {
            snprintf(why, n, "theta_rad %g beyond +-4 pi", (double)f.theta_rad);
            return why;
        }
    }
    if (ch == HAL_CH_FORMATION) {
        ftb_formation_cmd_t m;
        if (ftb_formation_cmd_t_decode(data, 0, len, &m) < 0)
            return "does not decode";
        int bad = msg_formation_cmd_check_lcm(&m);   /* kind, slots, target, ids */
        if (!bad)
            return NULL;
        snprintf(why, n, "seq %d: %s", (int)m.seq, msg_formation_cmd_why(bad));
        return why;
    }
    return NULL;
}

/* A message from the command center (a RADIO_FROM_CC or _ALL row) for robot user. */
static void on_message(void *user, const char *channel, const void *data, int size)
{
    hosted_t *r = user;
    char why[120];
    for (int ch = 0; ch < HAL_CH_COUNT; ch++) {
        if (strcmp(channel, r->ch[ch]) != 0)
            continue;
        const uint8_t *d = data;
        int len = size;
        const char *bad = NULL;
        if (len < ROWS[ch].len)   /* a trailer after the message (an envelope's) is not ours */
            snprintf(why, sizeof why, "%d bytes, not %d", len, ROWS[ch].len), bad = why;
        else if (!proto_hash_is(d, ROWS[ch].hash_hi, ROWS[ch].hash_lo))
            bad = "not the channel's type (hash)";
        else
            bad = message_bad(ch, d, len, why, sizeof why);
        if (bad)
            reject(channel, "%s", bad);
        else
            enqueue(&r->rx[ch], d, ROWS[ch].len, channel);
        return;
    }
}

void hal_host_set_bounds(double x_min_mm, double x_max_mm, double y_min_mm, double y_max_mm)
{
    H.bounds[0] = x_min_mm;
    H.bounds[1] = x_max_mm;
    H.bounds[2] = y_min_mm;
    H.bounds[3] = y_max_mm;
    H.have_bounds = 1;
}

int hal_host_setup(tx_t *tx, const char *name, const int ids[], int n, int tick_ms, double idle_timeout_s,
                   int64_t run_id)
{
    if (n < 1 || n > HAL_HOST_MAX_ROBOTS || tick_ms < 1)
        return -1;
    memset(&H, 0, sizeof H);
    H.tx = tx;
    H.n = n;
    H.tick = -1;
    H.idle_timeout_s = idle_timeout_s;
    for (int id = 0; id <= NEIGH_ID_MAX; id++)
        H.hosted_by_id[id] = -1;
    snprintf(H.name, sizeof H.name, "%s", name);
    participant_cfg_t pcfg = { H.name, run_id, tick_ms, tick_ms };   /* a robot takes part in every tick */
    if (participant_init(&H.part, tx, name, &pcfg))
        return -1;
    for (int k = 0; k < n; k++) {
        hosted_t *r = &H.r[k];
        char env[32];
        r->id = ids[k];
        if (ids[k] >= 1 && ids[k] <= NEIGH_ID_MAX)
            H.hosted_by_id[ids[k]] = (int16_t)k;
        channel_robot(r->name, sizeof r->name, "", ids[k]);
        for (int ch = 0; ch < HAL_CH_COUNT; ch++) {
            radio_channel_name(r->ch[ch], sizeof r->ch[ch], (hal_channel_t)ch, ids[k]);   /* FORMATION_CMD: one for all */
            if (from_cc(ch) && tx_subscribe(tx, r->ch[ch], on_message, r, SUB_QUEUE))
                return -1;
        }
        channel_robot(env, sizeof env, "FTB_FAULT_EXIT_", ids[k]);
        r->fault_exit_s = getenv(env) ? atof(getenv(env)) : -1.0;
        H.ack_ids[k] = (int16_t)ids[k];
    }
    H.ack.n_robots = (int16_t)n;
    H.ack.robot_ids = H.ack_ids;
    H.ack.motors = H.ack_motors;
    return 0;
}

int hal_host_exit_status(void) { return H.exit_status; }

void hal_host_select(int i) { H.cur = i; }

/* The tick that came: 1 run it, 0 none (yet, or the start barrier, acked
 * here), -1 the run has ended. */
static int take_tick(void)
{
    int got = participant_take(&H.part);
    if (got == 0)
        return -1;
    if (got != 1 || take_sensors(participant_tick(&H.part)) != 0)
        return 0;
    if (H.tick == 0) {
        /* Tick 0 is the start barrier: ack only. Until everyone has acked
         * it, some process may not be listening yet, so nothing sent then
         * can be relied on to reach it. The firmware starts at tick 1. */
        hal_host_send_ack();
        return 0;
    }
    for (int k = 0; k < H.n; k++) {
        if (H.r[k].fault_exit_s >= 0 && (double)H.utime * 1e-6 >= H.r[k].fault_exit_s) {
            fprintf(stderr, "%s: fault injection: exiting with status 42 at t=%.2f s\n",
                    H.r[k].name, (double)H.utime * 1e-6);
            exit(42);
        }
    }
    return 1;
}

int hal_host_poll_tick(void)
{
    int rc = take_tick();
    return rc == 1 ? 0 : rc < 0 ? -1 : 1;
}

int hal_host_wait_tick(void)
{
    int got;
    while ((got = take_tick()) == 0) {
        int rc = participant_wait(&H.part, H.idle_timeout_s);   /* the lockstep's one wait and idle rule */
        if (rc == -1) {
            fprintf(stderr, "%s: LCM receive failed\n", H.name);
            H.exit_status = 3;
            return -1;
        }
        if (rc == -2) {   /* no tick of our run for that long (another run's messages do not count) */
            fprintf(stderr, "%s: no SIM_TICK for %.0f s after tick %d: is the arena running?\n",
                    H.name, H.idle_timeout_s, (int)H.tick);
            H.exit_status = 3;
            return -1;
        }
    }
    return got == 1 ? 0 : -1;
}

void hal_host_send_ack(void)
{
    H.ack.flags = 0;
    for (int k = 0; k < H.n; k++)
        H.ack_motors[k].utime = H.utime;
    participant_ack(&H.part, &H.ack);   /* utime, run_id and tick: the tick's; kept for a repeat */
}

/* ---- hal.h, for the selected robot ---- */

int hal_init(void) { return H.tx ? 0 : ERR_INVAL; }

uint8_t hal_robot_id(void) { return (uint8_t)H.r[H.cur].id; }

/* Single-robot loops (robot_loop_run) wait here; the multi-robot host calls
 * hal_host_wait_tick() once for all. */
int hal_wait_tick(void)
{
    if (H.part.acked_tick != H.tick && H.tick >= 0)
        hal_host_send_ack();
    return hal_host_wait_tick();
}

void hal_read_inputs(robot_input_t *in)
{
    const hosted_t *r = &H.r[H.cur];
    in->now_ms = (uint32_t)(H.utime / 1000);
    in->enc_left_ticks = (uint16_t)r->enc_left;
    in->enc_right_ticks = (uint16_t)r->enc_right;
    in->rfid_tag_id = r->rfid_tag_id;
    in->rfid_read_ms = r->rfid_read_ms;
    in->n_ranges = r->n_ranges;
    memcpy(in->range_mm, r->range_mm, sizeof in->range_mm);
}

void hal_motors_set(int16_t duty_left_permille, int16_t duty_right_permille)
{
    H.ack_motors[H.cur].duty_left_permille = duty_left_permille;
    H.ack_motors[H.cur].duty_right_permille = duty_right_permille;
}

/* Lockstep rule: at tick k a robot sees only the tasks (and pose fixes) the
 * command center sent before k (message utime < tick k's utime). One sent
 * during k may or may not have arrived yet, depending on scheduling; it
 * waits for tick k+1, so every run sees every message at the same tick.
 * Every type starts with int64 utime after the 8-byte hash. Radio from the
 * peers was scheduled by the arena for this tick: taken at once. */
static int sent_before_this_tick(hal_channel_t ch, const uint8_t *data)
{
    return !from_cc(ch) || proto_get_utime(data) < H.utime;
}

int hal_radio_recv(hal_channel_t ch, uint8_t *buf, uint16_t max_len)
{
    if ((unsigned)ch >= HAL_CH_COUNT || ROWS[ch].dir == RADIO_TO_CC)
        return 0;
    rx_queue_t *q = &H.r[H.cur].rx[ch];
    if (q->count == 0 || !sent_before_this_tick(ch, q->data[q->head]))
        return 0;
    int len = q->len[q->head];
    if (len <= max_len)
        memcpy(buf, q->data[q->head], (size_t)len);
    q->head = (q->head + 1) % RX_SLOTS;
    q->count--;
    return len <= max_len ? len : -1;
}

int hal_radio_send(hal_channel_t ch, const uint8_t *buf, uint16_t len)
{
    if ((unsigned)ch >= HAL_CH_COUNT || from_cc(ch))
        return ERR_INVAL;
    return tx_publish(H.tx, H.r[H.cur].ch[ch], buf, len) == 0 ? ERR_OK : ERR_INVAL;
}

/* The ack goes out once per tick for all hosted robots: hal_host_send_ack(). */
void hal_tick_done(void) {}

void hal_fault(int16_t err)
{
    fprintf(stderr, "%s: firmware fault %d\n", H.r[H.cur].name, (int)err);
}
