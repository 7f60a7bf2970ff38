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
 * Radio (radio_table.h): TASK_Rnn and POSE_FIX_Rnn in, STATUS_Rnn and
 * RADIO_Rnn out, LCM-encoded bytes as on hardware; the peers' RADIO_Rnn
 * come in SIM_TICK.radio[] (the arena is the medium), each handed to the
 * robots whose bit its receiver mask sets. Every field is checked (hal_host.c).
 *
 * Fault injection (tests): FTB_FAULT_EXIT_R<nn>=<sim seconds> makes the
 * process hosting robot nn exit with status 42 at that simulated time, as a
 * crashing robot would.
 */
#ifndef HAL_HOST_H
#define HAL_HOST_H

#include <stdint.h>

#include "scenario.h"
#include "transport.h"

#define HAL_HOST_MAX_ROBOTS SCN_MAX_ROBOTS   /* one process may host every robot */

/* Bind the HAL to a transport (owned by the caller: the bus, or one
 * process) for n robots.
 * name: process name for messages and the ack channel (R03, or R01-R03).
 * tick_ms: the scenario's tick (a SIM_TICK of another period is refused).
 * idle_timeout_s: wall time without SIM_TICK after which the arena is taken
 * to be gone. run_id: this run's identity (cli.run_id, FTB_RUN_ID): a
 * SIM_TICK of another run is counted and ignored; the acks carry it.
 * The lockstep is common/participant.h's, as the command center's.
 * Returns 0 or -1 (n or tick_ms out of range, a subscription failed). */
int hal_host_setup(tx_t *tx, const char *name, const int ids[], int n, int tick_ms, double idle_timeout_s,
                   int64_t run_id);

/* After hal_host_setup(): a pose fix more than HAL_HOST_FIX_MARGIN_MM outside
 * this arena, or with a heading beyond +-4 pi, is refused and counted (a
 * finite absurd fix such as 3e38 mm threw the robot's estimate away). */
#define HAL_HOST_FIX_MARGIN_MM 100.0
void hal_host_set_bounds(double x_min_mm, double x_max_mm, double y_min_mm, double y_max_mm);

/* Wait for the next tick on the bus: 0 = run it, -1 = stop (see
 * hal_host_exit_status). */
int hal_host_wait_tick(void);

/* In one process, after SIM_TICK was delivered: 0 = run it, 1 = nothing to
 * run (none came, or it was the start barrier, acked here), -1 = the run
 * has ended. */
int hal_host_poll_tick(void);

/* Make robot i (index into the ids given to setup) the one the HAL serves. */
void hal_host_select(int i);

/* Publish this tick's ack with every hosted robot's motor command. */
void hal_host_send_ack(void);

/* Why the loop stopped: 0 = the arena ended the run, else an exit status. */
int hal_host_exit_status(void);

#endif
