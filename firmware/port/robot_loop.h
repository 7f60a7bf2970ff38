/* robot_loop: the control loop every port runs (host, AVR, ESP8266).
 *
 * It is the imperative shell around the functional core: each control tick
 * it reads the HAL into a robot_input_t, decodes radio task messages
 * (LCM-encoded ftb_task_t, the same bytes on a real radio as on the bus),
 * calls robot_step(), writes the motor duties, and every status period
 * sends an LCM-encoded ftb_robot_status_t. A position fix (ftb_pose_fix_t)
 * that refers to the last status sent corrects the estimate by (fix -
 * estimate reported in that status): robot_pose_fix(); others are stale
 * and ignored. No heap; the robot state lives
 * in the caller's robot_loop_t.
 */
#ifndef ROBOT_LOOP_H
#define ROBOT_LOOP_H

#include <stdint.h>
#include "robot.h"

typedef struct {
    float start_x_mm, start_y_mm, start_theta_rad;  /* initial pose, world frame */
    uint16_t status_period_ms;                      /* how often to send a status */
} robot_loop_cfg_t;

typedef struct {
    robot_t robot;
    uint32_t last_status_ms;
    int16_t decode_errors;      /* radio messages that did not decode */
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
