/* hal_host: the HAL of simulated robots, over LCM (see hal.h).
 *
 * One process may host several robots (each with its own firmware state,
 * which the core's no-globals rule allows): fewer processes on the bus means
 * fewer wakeups per tick. The HAL functions act on the robot chosen with
 * hal_host_select().
 *
 * Lockstep: hal_host_wait_tick() blocks on SIM_TICK; after every hosted
 * robot has run its step, hal_host_send_ack() publishes one SIM_ACK_<name>
 * carrying each robot's motor command. A repeated tick (the arena lost the
 * ack) is answered with the stored ack and runs nothing.
 * Radio: TASK_Rnn in, STATUS_Rnn out, LCM-encoded bytes as on hardware.
 *
 * Fault injection (tests): FTB_FAULT_EXIT_R<nn>=<sim seconds> makes the
 * process hosting robot nn exit with status 42 at that simulated time, as a
 * crashing robot would.
 */
#ifndef HAL_HOST_H
#define HAL_HOST_H

#include <lcm/lcm.h>

#define HAL_HOST_MAX_ROBOTS 32

/* Bind the HAL to an LCM instance (owned by the caller) for n robots.
 * name: process name for messages and the ack channel (R03, or R01-R03).
 * idle_timeout_s: wall time without SIM_TICK after which the arena is taken
 * to be gone. Returns 0 or -1 (n out of range). */
int hal_host_setup(lcm_t *lcm, const char *name, const int ids[], int n, double idle_timeout_s);

/* Wait for the next tick: 0 = run it, -1 = stop (see hal_host_exit_status). */
int hal_host_wait_tick(void);

/* Make robot i (index into the ids given to setup) the one the HAL serves. */
void hal_host_select(int i);

/* Publish this tick's ack with every hosted robot's motor command. */
void hal_host_send_ack(void);

/* Why the loop stopped: 0 = the arena ended the run, else an exit status. */
int hal_host_exit_status(void);

#endif
