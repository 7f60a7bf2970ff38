/* hal: the seam between the robot logic and its hardware.
 *
 * One implementation per target (firmware/port/<target>/hal_*.c), chosen at
 * link time. The shared control loop (firmware/shell/robot_loop.c) is
 * the only caller; firmware/core/ never includes this header.
 *
 * Timing: hal_wait_tick() blocks until the next control period starts (a
 * timer on hardware, SIM_TICK in simulation), so the loop runs in lockstep
 * with the simulated clock and never reads the wall clock.
 */
#ifndef HAL_H
#define HAL_H

#include <stdint.h>

#include "radio_table.h"
#include "robot.h"

/* Radio channels a robot uses: hal_channel_t (HAL_CH_TASK, ...), one per
 * row of radio_table.h, which defines it (proto/, below the firmware); the
 * port maps them to LCM channel names (TASK_Rnn, ...) or, on a serial
 * radio, uses the value as the frame's channel byte. */

int      hal_init(void);                 /* 0 or negative ERR_* */
uint8_t  hal_robot_id(void);             /* robot number nn */
int      hal_wait_tick(void);            /* 0 = tick started; <0 = stop the loop */
/* The sensors at the start of this tick, in one call: now_ms (robot clock
 * [ms]), the encoder counters, the RFID tag read since the last tick and
 * the robot clock when it was read, the range readings. The caller zeroes
 * *in first; the shell fills the radio part from hal_radio_recv(). */
void     hal_read_inputs(robot_input_t *in);
void     hal_motors_set(int16_t duty_left_permille, int16_t duty_right_permille);
/* Copy one received radio message for ch into buf (LCM-encoded bytes);
 * returns its length, 0 if none is waiting, <0 if it did not fit. */
int      hal_radio_recv(hal_channel_t ch, uint8_t *buf, uint16_t max_len);
/* Send one message on ch: ERR_OK, or ERR_FULL (no room: dropped whole),
 * ERR_INVAL (not a channel this robot sends on, or too long). */
int      hal_radio_send(hal_channel_t ch, const uint8_t *buf, uint16_t len);
void     hal_tick_done(void);            /* outputs for this tick are final */
void     hal_fault(int16_t err);         /* report a fault (LED, log line) */

#endif
