/* hal_host: see hal_host.h. One robot per process, so the port's state is
 * one file-scope struct (allowed in port/, never in core/). */
#include "hal.h"
#include "hal_host.h"

#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "bus.h"
#include "err.h"
#include "ftb_sim_ack_t.h"
#include "ftb_sim_tick_t.h"
#include "ftb_task_t.h"

#define RX_SLOTS 16
#define RX_BYTES 64

typedef struct {
    uint8_t data[RX_SLOTS][RX_BYTES];
    int len[RX_SLOTS];
    int head, count;
    long overflow;
} rx_queue_t;

static struct {
    lcm_t *lcm;
    int id;
    char name[8];              /* "R03" */
    char ch_tick_ack[24], ch_task[24], ch_status[24];
    double idle_timeout_s;
    double fault_exit_s;       /* < 0: none */
    int have_tick;             /* a new tick arrived and waits to be run */
    int32_t tick;              /* last tick run (-1 before the first) */
    int64_t utime;
    int32_t enc_left, enc_right;
    int ended;                 /* arena said the run is over */
    int exit_status;
    int acked;                 /* ack for .tick already sent */
    ftb_sim_ack_t ack;
    rx_queue_t rx_task;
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
        ftb_sim_ack_t_publish(H.lcm, H.ch_tick_ack, &H.ack);   /* our ack went missing */
    } else if (t.tick > H.tick) {
        int found = 0;
        for (int i = 0; i < t.n_robots; i++) {
            if (t.robots[i].robot_id == H.id) {
                H.enc_left = t.robots[i].encoder.left_ticks;
                H.enc_right = t.robots[i].encoder.right_ticks;
                found = 1;
            }
        }
        if (!found) {
            fprintf(stderr, "%s: SIM_TICK %d has no sensor entry for robot %d\n",
                    H.name, (int)t.tick, H.id);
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

static void on_task(const lcm_recv_buf_t *rb, const char *channel, void *user)
{
    (void)channel;
    rx_queue_t *q = user;
    if (q->count == RX_SLOTS || rb->data_size > RX_BYTES) {
        q->overflow++;
        fprintf(stderr, "%s: %s: dropped a %u-byte message (queue full or too long)\n",
                H.name, channel, (unsigned)rb->data_size);
        return;
    }
    int slot = (q->head + q->count) % RX_SLOTS;
    memcpy(q->data[slot], rb->data, rb->data_size);
    q->len[slot] = (int)rb->data_size;
    q->count++;
}

int hal_host_setup(lcm_t *lcm, int robot_id, double idle_timeout_s)
{
    memset(&H, 0, sizeof H);
    H.lcm = lcm;
    H.id = robot_id;
    H.tick = -1;
    H.idle_timeout_s = idle_timeout_s;
    snprintf(H.name, sizeof H.name, "R%02d", robot_id);
    snprintf(H.ch_tick_ack, sizeof H.ch_tick_ack, "SIM_ACK_R%02d", robot_id);
    snprintf(H.ch_task, sizeof H.ch_task, "TASK_R%02d", robot_id);
    snprintf(H.ch_status, sizeof H.ch_status, "STATUS_R%02d", robot_id);
    char env[32];
    snprintf(env, sizeof env, "FTB_FAULT_EXIT_R%02d", robot_id);
    H.fault_exit_s = getenv(env) ? atof(getenv(env)) : -1.0;
    lcm_subscribe(lcm, "SIM_TICK", on_tick, NULL);
    lcm_subscribe(lcm, H.ch_task, on_task, &H.rx_task);
    return 0;
}

int hal_host_exit_status(void) { return H.exit_status; }

int hal_init(void) { return H.lcm ? 0 : ERR_INVAL; }

uint8_t hal_robot_id(void) { return (uint8_t)H.id; }

int hal_wait_tick(void)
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
    if (H.fault_exit_s >= 0 && (double)H.utime * 1e-6 >= H.fault_exit_s) {
        fprintf(stderr, "%s: fault injection: exiting with status 42 at t=%.2f s\n",
                H.name, (double)H.utime * 1e-6);
        exit(42);
    }
    return 0;
}

uint32_t hal_time_ms(void) { return (uint32_t)(H.utime / 1000); }

void hal_encoders_read(uint16_t *left_ticks, uint16_t *right_ticks)
{
    *left_ticks = (uint16_t)H.enc_left;
    *right_ticks = (uint16_t)H.enc_right;
}

void hal_motors_set(int16_t duty_left_permille, int16_t duty_right_permille)
{
    H.ack.motor.duty_left_permille = duty_left_permille;
    H.ack.motor.duty_right_permille = duty_right_permille;
}

/* Lockstep rule: at tick k the robot sees only the tasks the command center
 * sent before k (task.utime < tick k's utime). One sent during k may or may
 * not have arrived yet, depending on scheduling; it waits for tick k+1, so
 * every run sees every task at the same tick. */
static int sent_before_this_tick(const uint8_t *data, int len)
{
    ftb_task_t t;
    if (ftb_task_t_decode(data, 0, len, &t) < 0)
        return 1;   /* undecodable: let the firmware count and drop it */
    return t.utime < H.utime;
}

int hal_radio_recv(hal_channel_t ch, uint8_t *buf, uint16_t max_len)
{
    if (ch != HAL_CH_TASK)
        return 0;
    rx_queue_t *q = &H.rx_task;
    if (q->count == 0 || !sent_before_this_tick(q->data[q->head], q->len[q->head]))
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
    return lcm_publish(H.lcm, H.ch_status, buf, len) == 0 ? 0 : ERR_INVAL;
}

void hal_tick_done(void)
{
    H.ack.utime = H.utime;
    H.ack.tick = H.tick;
    H.ack.flags = 0;
    H.ack.motor.utime = H.utime;
    ftb_sim_ack_t_publish(H.lcm, H.ch_tick_ack, &H.ack);
    H.acked = 1;
}

void hal_fault(int16_t err)
{
    fprintf(stderr, "%s: firmware fault %d\n", H.name, (int)err);
}
