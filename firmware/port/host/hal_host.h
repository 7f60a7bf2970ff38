/* hal_host: the HAL of a simulated robot, over LCM (see hal.h).
 *
 * Lockstep: hal_wait_tick() blocks on SIM_TICK; hal_tick_done() publishes
 * SIM_ACK_Rnn carrying the motor command. A repeated tick (the arena lost an
 * ack) is answered with the stored ack and does not run the loop again.
 * Radio: TASK_Rnn in, STATUS_Rnn out, LCM-encoded bytes as on hardware.
 *
 * Fault injection (tests): FTB_FAULT_EXIT_R<nn>=<sim seconds> makes robot nn
 * exit with status 42 at that simulated time, as a crashing robot would.
 */
#ifndef HAL_HOST_H
#define HAL_HOST_H

#include <lcm/lcm.h>

/* Bind the HAL to an LCM instance (owned by the caller) for robot id.
 * idle_timeout_s: wall time without SIM_TICK after which the arena is taken
 * to be gone and hal_wait_tick() returns an error. */
int hal_host_setup(lcm_t *lcm, int robot_id, double idle_timeout_s);

/* Why the loop stopped: 0 = the arena ended the run, else an exit status. */
int hal_host_exit_status(void);

#endif
