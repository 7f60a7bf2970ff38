/* robot_loop: see robot_loop.h. */
#include "robot_loop.h"

#include "err.h"
#include "hal.h"
#include "ftb_robot_status_t.h"
#include "ftb_task_t.h"

/* Largest radio message: an encoded ftb_task_t is 8 (hash) + 17 bytes. */
#define RADIO_BUF_LEN 48

static void receive_tasks(robot_loop_t *lp)
{
    uint8_t buf[RADIO_BUF_LEN];
    int len;
    while ((len = hal_radio_recv(HAL_CH_TASK, buf, sizeof buf)) != 0) {
        ftb_task_t msg;
        if (len < 0 || ftb_task_t_decode(buf, 0, len, &msg) < 0) {
            lp->decode_errors++;
            continue;
        }
        robot_task_t t = { msg.seq, msg.kind, msg.arg, msg.speed_mm_s };
        (void)robot_offer_task(&lp->robot, &t);   /* refusals show in the status */
    }
}

static void send_status(robot_loop_t *lp, uint32_t now_ms)
{
    robot_status_t s;
    robot_get_status(&lp->robot, &s);
    ftb_robot_status_t m = {
        .utime = (int64_t)now_ms * 1000,
        .robot_id = hal_robot_id(),
        .x_mm = s.x_mm, .y_mm = s.y_mm, .theta_rad = s.theta_rad,
        .v_left_mm_s = s.v_left_mm_s, .v_right_mm_s = s.v_right_mm_s,
        .duty_left_permille = s.duty_left_permille, .duty_right_permille = s.duty_right_permille,
        .next_task_seq = s.next_task_seq, .tasks_done = s.tasks_done,
        .active_kind = s.active_kind, .queued = s.queued,
        .last_error = lp->decode_errors && !s.last_error ? ERR_DECODE : s.last_error,
        .rejected = (int16_t)(s.rejected + lp->decode_errors),
    };
    uint8_t buf[64];
    int len = ftb_robot_status_t_encode(buf, 0, sizeof buf, &m);
    if (len > 0)
        hal_radio_send(HAL_CH_STATUS, buf, (uint16_t)len);
}

int robot_loop_run(robot_loop_t *lp, const robot_cfg_t *cfg, const robot_loop_cfg_t *lcfg)
{
    lp->started = 0;
    lp->decode_errors = 0;
    while (hal_wait_tick() == 0) {
        robot_input_t in = { 0 };
        robot_output_t out;
        in.now_ms = hal_time_ms();
        hal_encoders_read(&in.enc_left_ticks, &in.enc_right_ticks);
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
        robot_step(&lp->robot, &in, &out);
        hal_motors_set(out.duty_left_permille, out.duty_right_permille);
        if ((uint32_t)(in.now_ms - lp->last_status_ms) >= lcfg->status_period_ms) {
            send_status(lp, in.now_ms);
            lp->last_status_ms = in.now_ms;
        }
        hal_tick_done();
    }
    return ERR_OK;
}
