/* hal_host: see hal_host.h. One process, so the port's state is one
 * file-scope struct (allowed in port/, never in core/). */
#include "hal.h"
#include "hal_host.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "bus.h"
#include "err.h"
#include "ftb_pose_fix_t.h"
#include "ftb_sim_ack_t.h"
#include "ftb_sim_tick_t.h"
#include "ftb_task_t.h"

#define RX_SLOTS 16
#define RX_BYTES 64

typedef struct {
    uint8_t data[RX_SLOTS][RX_BYTES];
    int len[RX_SLOTS];
    int head, count;
} rx_queue_t;

typedef struct {               /* one hosted robot */
    int id;
    char name[8];              /* "R03" */
    char ch_status[16];
    int32_t enc_left, enc_right;
    uint16_t rfid_tag_id;      /* read during the last tick, 0 = none */
    double fault_exit_s;       /* < 0: none */
    rx_queue_t rx_task;
    rx_queue_t rx_fix;         /* POSE_FIX_Rnn */
} hosted_t;

static struct {
    lcm_t *lcm;
    char name[24];             /* process name */
    char ch_ack[32];
    int n, cur;
    hosted_t r[HAL_HOST_MAX_ROBOTS];
    double idle_timeout_s;
    int have_tick;             /* a new tick arrived and waits to be run */
    int32_t tick;              /* last tick run (-1 before the first) */
    int64_t utime;
    int ended;                 /* the arena said the run is over */
    int exit_status;
    int acked;                 /* ack for .tick already sent */
    int16_t ack_ids[HAL_HOST_MAX_ROBOTS];
    ftb_motor_cmd_t ack_motors[HAL_HOST_MAX_ROBOTS];
    ftb_sim_ack_t ack;
} H;

static void on_tick(const lcm_recv_buf_t *rb, const char *channel, void *user)
{
    (void)user;
    ftb_sim_tick_t t;
    if (ftb_sim_tick_t_decode(rb->data, 0, (int)rb->data_size, &t) < 0) {
        bus_bad_message(H.name, channel, (int)rb->data_size);
        return;
    }
    if (t.tick < 0) {
        H.ended = 1;
    } else if (t.tick == H.tick && H.acked) {
        ftb_sim_ack_t_publish(H.lcm, H.ch_ack, &H.ack);   /* our ack went missing */
    } else if (t.tick > H.tick) {
        int found = 0;
        for (int k = 0; k < H.n; k++) {
            for (int i = 0; i < t.n_robots; i++) {
                if (t.robots[i].robot_id == H.r[k].id) {
                    H.r[k].enc_left = t.robots[i].encoder.left_ticks;
                    H.r[k].enc_right = t.robots[i].encoder.right_ticks;
                    H.r[k].rfid_tag_id = (uint16_t)t.robots[i].rfid_tag_id;
                    found++;
                    break;
                }
            }
        }
        if (found < H.n) {
            fprintf(stderr, "%s: SIM_TICK %d lacks the sensors of %d of our robots\n",
                    H.name, (int)t.tick, H.n - found);
            H.exit_status = 3;
            H.ended = 1;
        } else {
            H.tick = t.tick;
            H.utime = t.utime;
            H.have_tick = 1;
            H.acked = 0;
        }
    }
    ftb_sim_tick_t_decode_cleanup(&t);
}

static void enqueue(hosted_t *r, rx_queue_t *q, const lcm_recv_buf_t *rb, const char *channel)
{
    if (q->count == RX_SLOTS || rb->data_size > RX_BYTES) {
        fprintf(stderr, "%s: %s: dropped a %u-byte message (queue full or too long)\n",
                r->name, channel, (unsigned)rb->data_size);
        return;
    }
    int slot = (q->head + q->count) % RX_SLOTS;
    memcpy(q->data[slot], rb->data, rb->data_size);
    q->len[slot] = (int)rb->data_size;
    q->count++;
}

static void on_task(const lcm_recv_buf_t *rb, const char *channel, void *user)
{
    hosted_t *r = user;
    enqueue(r, &r->rx_task, rb, channel);
}

static void on_fix(const lcm_recv_buf_t *rb, const char *channel, void *user)
{
    hosted_t *r = user;
    enqueue(r, &r->rx_fix, rb, channel);
}

int hal_host_setup(lcm_t *lcm, const char *name, const int ids[], int n, double idle_timeout_s)
{
    if (n < 1 || n > HAL_HOST_MAX_ROBOTS)
        return -1;
    memset(&H, 0, sizeof H);
    H.lcm = lcm;
    H.n = n;
    H.tick = -1;
    H.idle_timeout_s = idle_timeout_s;
    snprintf(H.name, sizeof H.name, "%s", name);
    snprintf(H.ch_ack, sizeof H.ch_ack, "SIM_ACK_%s", name);
    lcm_subscribe(lcm, "SIM_TICK", on_tick, NULL);
    for (int k = 0; k < n; k++) {
        hosted_t *r = &H.r[k];
        char env[32], ch_task[16], ch_fix[16];
        r->id = ids[k];
        snprintf(r->name, sizeof r->name, "R%02d", ids[k]);
        snprintf(r->ch_status, sizeof r->ch_status, "STATUS_R%02d", ids[k]);
        snprintf(ch_task, sizeof ch_task, "TASK_R%02d", ids[k]);
        snprintf(env, sizeof env, "FTB_FAULT_EXIT_R%02d", ids[k]);
        r->fault_exit_s = getenv(env) ? atof(getenv(env)) : -1.0;
        lcm_subscribe(lcm, ch_task, on_task, r);
        snprintf(ch_fix, sizeof ch_fix, "POSE_FIX_R%02d", ids[k]);
        lcm_subscribe(lcm, ch_fix, on_fix, r);
        H.ack_ids[k] = (int16_t)ids[k];
    }
    H.ack.n_robots = (int16_t)n;
    H.ack.robot_ids = H.ack_ids;
    H.ack.motors = H.ack_motors;
    return 0;
}

int hal_host_exit_status(void) { return H.exit_status; }

void hal_host_select(int i) { H.cur = i; }

int hal_host_wait_tick(void)
{
    double last = bus_wall_s();
    while (!H.have_tick && !H.ended) {
        int rc = lcm_handle_timeout(H.lcm, 100);
        if (rc < 0) {
            fprintf(stderr, "%s: LCM receive failed\n", H.name);
            H.exit_status = 3;
            return -1;
        }
        if (rc > 0)
            last = bus_wall_s();
        else if (bus_wall_s() - last > H.idle_timeout_s) {
            fprintf(stderr, "%s: no SIM_TICK for %.0f s after tick %d: is the arena running?\n",
                    H.name, H.idle_timeout_s, (int)H.tick);
            H.exit_status = 3;
            return -1;
        }
    }
    if (H.ended)
        return -1;
    H.have_tick = 0;
    if (H.tick == 0) {
        /* Tick 0 is the start barrier: ack only. Until everyone has acked
         * it, some process may not be listening yet, so nothing sent then
         * can be relied on to reach it. The firmware starts at tick 1. */
        hal_host_send_ack();
        return hal_host_wait_tick();
    }
    for (int k = 0; k < H.n; k++) {
        if (H.r[k].fault_exit_s >= 0 && (double)H.utime * 1e-6 >= H.r[k].fault_exit_s) {
            fprintf(stderr, "%s: fault injection: exiting with status 42 at t=%.2f s\n",
                    H.r[k].name, (double)H.utime * 1e-6);
            exit(42);
        }
    }
    return 0;
}

void hal_host_send_ack(void)
{
    H.ack.utime = H.utime;
    H.ack.tick = H.tick;
    H.ack.flags = 0;
    for (int k = 0; k < H.n; k++)
        H.ack_motors[k].utime = H.utime;
    ftb_sim_ack_t_publish(H.lcm, H.ch_ack, &H.ack);
    H.acked = 1;
}

/* ---- hal.h, for the selected robot ---- */

int hal_init(void) { return H.lcm ? 0 : ERR_INVAL; }

uint8_t hal_robot_id(void) { return (uint8_t)H.r[H.cur].id; }

/* Single-robot loops (robot_loop_run) wait here; the multi-robot host calls
 * hal_host_wait_tick() once for all. */
int hal_wait_tick(void)
{
    if (H.acked == 0 && H.tick >= 0)
        hal_host_send_ack();
    return hal_host_wait_tick();
}

uint32_t hal_time_ms(void) { return (uint32_t)(H.utime / 1000); }

void hal_encoders_read(uint16_t *left_ticks, uint16_t *right_ticks)
{
    *left_ticks = (uint16_t)H.r[H.cur].enc_left;
    *right_ticks = (uint16_t)H.r[H.cur].enc_right;
}

uint16_t hal_rfid_read(void) { return H.r[H.cur].rfid_tag_id; }

void hal_motors_set(int16_t duty_left_permille, int16_t duty_right_permille)
{
    H.ack_motors[H.cur].duty_left_permille = duty_left_permille;
    H.ack_motors[H.cur].duty_right_permille = duty_right_permille;
}

/* Lockstep rule: at tick k a robot sees only the tasks (and pose fixes) the
 * command center sent before k (message utime < tick k's utime). One sent
 * during k may or may not have arrived yet, depending on scheduling; it
 * waits for tick k+1, so every run sees every message at the same tick. */
static int sent_before_this_tick(hal_channel_t ch, const uint8_t *data, int len)
{
    int64_t utime;
    if (ch == HAL_CH_TASK) {
        ftb_task_t t;
        if (ftb_task_t_decode(data, 0, len, &t) < 0)
            return 1;   /* undecodable: let the firmware count and drop it */
        utime = t.utime;
    } else {
        ftb_pose_fix_t f;
        if (ftb_pose_fix_t_decode(data, 0, len, &f) < 0)
            return 1;
        utime = f.utime;
    }
    return utime < H.utime;
}

int hal_radio_recv(hal_channel_t ch, uint8_t *buf, uint16_t max_len)
{
    if (ch != HAL_CH_TASK && ch != HAL_CH_POSE_FIX)
        return 0;
    rx_queue_t *q = ch == HAL_CH_TASK ? &H.r[H.cur].rx_task : &H.r[H.cur].rx_fix;
    if (q->count == 0 || !sent_before_this_tick(ch, q->data[q->head], q->len[q->head]))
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
    if (ch != HAL_CH_STATUS)
        return ERR_INVAL;
    return lcm_publish(H.lcm, H.r[H.cur].ch_status, buf, len) == 0 ? 0 : ERR_INVAL;
}

/* The ack goes out once per tick for all hosted robots: hal_host_send_ack(). */
void hal_tick_done(void) {}

void hal_fault(int16_t err)
{
    fprintf(stderr, "%s: firmware fault %d\n", H.r[H.cur].name, (int)err);
}
