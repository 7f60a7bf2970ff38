/* hal: the seam between the robot logic and its hardware.
 *
 * One implementation per target (firmware/port/<target>/hal_*.c), chosen at
 * link time. The shared control loop (firmware/port/robot_loop.c) is the only
 * caller; firmware/core/ never includes this header.
 *
 * Timing: hal_wait_tick() blocks until the next control period starts (a
 * timer on hardware, SIM_TICK in simulation), so the loop runs in lockstep
 * with the simulated clock and never reads the wall clock.
 */
#ifndef HAL_H
#define HAL_H

#include <stdint.h>

/* Radio channels a robot uses; the port maps them to LCM channel names
 * (TASK_Rnn, STATUS_Rnn, POSE_FIX_Rnn) or to frame ids on a serial radio. */
typedef enum { HAL_CH_TASK = 0, HAL_CH_STATUS = 1, HAL_CH_POSE_FIX = 2 } hal_channel_t;

int      hal_init(void);                 /* 0 or negative ERR_* */
uint8_t  hal_robot_id(void);             /* robot number nn */
int      hal_wait_tick(void);            /* 0 = tick started; <0 = stop the loop */
uint32_t hal_time_ms(void);              /* robot clock at the start of this tick [ms] */
void     hal_encoders_read(uint16_t *left_ticks, uint16_t *right_ticks);
void     hal_motors_set(int16_t duty_left_permille, int16_t duty_right_permille);
uint16_t hal_rfid_read(void);            /* tag id read since the last tick, 0 = none */
/* Copy one received radio message for ch into buf (LCM-encoded bytes);
 * returns its length, 0 if none is waiting, <0 if it did not fit. */
int      hal_radio_recv(hal_channel_t ch, uint8_t *buf, uint16_t max_len);
int      hal_radio_send(hal_channel_t ch, const uint8_t *buf, uint16_t len);
void     hal_tick_done(void);            /* outputs for this tick are final */
void     hal_fault(int16_t err);         /* report a fault (LED, log line) */

#endif
