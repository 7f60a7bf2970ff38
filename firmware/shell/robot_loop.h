/* robot_loop: the shell every port runs (host, AVR, ESP8266) around the
 * functional core (robot.h).
 *
 * Each control tick it reads the sensors with hal_read_inputs() into a
 * robot_input_t, takes the radio messages of radio_table.h (LCM-encoded
 * bytes, the same on a real radio as on the bus) and unpacks them: tasks
 * (ftb_task_t) are offered to the robot, a position fix (ftb_pose_fix_t)
 * that refers to the last status sent corrects the estimate by (fix -
 * estimate reported in that status) (robot_pose_fix(); older ones are
 * stale and ignored), peers' broadcasts (ftb_radio_msg_t) go into
 * robot_input_t.radio[] for the neighbour table. Then robot_step(), the
 * motor duties to the HAL, every status period an ftb_robot_status_t and
 * every radio period an ftb_radio_msg_t KIND_STATE broadcast. No heap; the
 * state lives in the caller's robot_loop_t.
 *
 * Bad input (a message that does not decode, a peer message with a bad id
 * or a non-finite value, a refused position fix) is counted in
 * decode_errors and shows in the status (rejected, last_error ERR_DECODE
 * or the refusal's code); a send the HAL refused (ERR_FULL: its queue is
 * full) in send_errors (last_error ERR_FULL).
 */
#ifndef ROBOT_LOOP_H
#define ROBOT_LOOP_H

#include <stdint.h>
#include "robot.h"

typedef struct {
    float start_x_mm, start_y_mm, start_theta_rad;  /* initial pose, world frame */
    uint16_t status_period_ms;                      /* how often to send a status */
    uint16_t radio_period_ms;                       /* how often to broadcast the state
                                                       (RADIO_Rnn), the first half a period
                                                       after the first status; 0 = never */
} robot_loop_cfg_t;

typedef struct {
    robot_t robot;
    uint32_t last_status_ms;
    uint32_t last_radio_ms;     /* robot clock of the last state broadcast [ms] */
    int16_t decode_errors;      /* radio messages refused (see above) */
    int16_t send_errors;        /* sends the HAL refused */
    int16_t last_error;         /* ERR_* of the last of those, 0 = none */
    int16_t radio_seq;          /* radio_msg_t.seq of the next broadcast, wraps */
    uint8_t started;
    float reported[3];          /* x_mm, y_mm, theta_rad of the last status sent (at
                                   last_status_ms): what a pose fix refers to */
} robot_loop_t;

/* Run until hal_wait_tick() says stop. Returns 0, or a negative ERR_*. */
int robot_loop_run(robot_loop_t *lp, const robot_cfg_t *cfg, const robot_loop_cfg_t *lcfg);

/* The pieces of robot_loop_run(), for a port that hosts several robots in
 * one thread (the simulator): reset once, then one step per tick, after the
 * tick has started. The first step initialises the robot from the HAL. */
void robot_loop_reset(robot_loop_t *lp);
int robot_loop_step(robot_loop_t *lp, const robot_cfg_t *cfg, const robot_loop_cfg_t *lcfg);

#endif
