/* arena: the world and the owner of simulated time, as steps (arena.c).
 *
 * One tick k, in the lockstep's order (docs/architecture.md section 4):
 *   arena_begin_tick()   publish SIM_TICK k (encoders, truth, the radio
 *                        deliveries due) on the transport
 *   ...                  every participant works on k and acks; over the
 *                        bus main.c waits for them (arena_acks_in(),
 *                        arena_republish() when one is missing for a
 *                        while, arena_stalled() when one never comes); in
 *                        one process sim/batch steps them in turn
 *   arena_end_tick()     the radio sent during k, the motor commands of
 *                        the acks, the physics of one tick, the validator;
 *                        1 when the command center's ack ends the run
 * and at the end arena_finish(): SIM_TICK -1, the verdict, summary.json.
 * One arena per process (its state is this file's).
 */
#ifndef ARENA_H
#define ARENA_H

#include <stddef.h>
#include <stdint.h>

#include "control.h"
#include "scenario.h"
#include "transport.h"

/* Set up the world of scn (copied) for the run run_id, acks owned as
 * ack_owners says (FTB_ACK_OWNERS; NULL: from the channel names), paced at
 * speed (0: max), subscribed on tx. 0, 2 (bad scenario, printed) or 3 (a
 * subscription failed). */
int arena_init(const scenario_t *scn, int64_t run_id, const char *ack_owners, double speed, tx_t *tx);

/* Publish the next tick; 1 if the duration is reached (nothing sent). */
int arena_begin_tick(void);
/* Every participant's ack of the current tick is in? missing: who is not. */
int arena_acks_in(char *missing, size_t n);
/* Publish the current tick again (an ack went missing). */
void arena_republish(void);
/* The current tick's acks did not come: the run fails naming missing. */
void arena_stalled(const char *missing, double waited_s);
/* The run fails at the current tick for reason (a participant's own
 * failure in one process). */
void arena_failed(const char *reason);
/* Radio, motors, physics and checks of the current tick, then the next
 * tick is current. 1: the command center ended the run (done or failed). */
int arena_end_tick(void);
/* While paused: the last tick said again (control_pace()'s hold_cb). */
void arena_hold_repeat(void *user);
/* The end: SIM_TICK -1, the verdict, summary (if not NULL), a line on
 * stderr unless quiet and ok. Returns the exit status (arena's main.c). */
int arena_finish(int interrupted, const char *summary, int quiet);

const scenario_t *arena_scenario(void);
int32_t arena_tick(void);          /* the current tick */
double arena_sim_s(void);          /* simulated time at the end of the last tick [s] */
control_t *arena_control(void);

#endif
