/* control: live controls of a simulated run (channel SIM_CONTROL,
 * lcmtypes/sim_control_t.lcm): pause, resume, change the speed. Sent by the
 * viewer or any tool; checked here (run id, action, speed range) before
 * use, a refused one counted in the arena's rejects.
 *
 * Timing: the arena calls control_pace() after the physics of each tick.
 * It sleeps until that tick is due at the current speed, and while paused
 * it keeps handling the bus (so a resume or a new speed arrives) without
 * publishing a new tick. Time held in a pause is not run time: it is kept
 * in paused_s, and the pacing starts afresh from the moment of a resume or
 * a speed change, so no burst follows.
 *
 * A pause is bounded: it lasts while its controller says PAUSE again at
 * least every CONTROL_SILENT_S of wall time (the viewer repeats it every
 * second while paused), and at most the scenario's pause_max_s; then the
 * run goes on by itself, with a line on stderr saying why. So a controller
 * that dies, or one PAUSE and nothing after it, never holds a run forever.
 * After pause_max_s ended a pause, PAUSE is refused (counted) until a
 * RESUME: the controller's repeats do not start it over.
 */
#ifndef CONTROL_H
#define CONTROL_H

#include <lcm/lcm.h>
#include <signal.h>
#include <stdint.h>

#include "rejects.h"

#define CONTROL_SPEED_MIN 0.01
#define CONTROL_SPEED_MAX 1000.0
#define CONTROL_SILENT_S  3.0      /* a pause without a repeated PAUSE for this long ends [s] */

typedef struct {
    int64_t run_id;        /* controls of another run are refused */
    double speed;          /* factor of real time; 0 = as fast as the lockstep goes */
    int paused;
    int changed;           /* a speed or pause arrived since control_pace() last anchored */
    double wall0_s;        /* wall time [s] at which simulated time anchor_sim_s is due */
    double anchor_sim_s;
    double paused_s;       /* wall time spent paused [s] */
    double pause_max_s;    /* the scenario's bound on one pause [s] */
    double pause_heard_s;  /* wall time of the last PAUSE [s] */
    long ended_silent, ended_bound;   /* pauses ended by the controller's silence, by pause_max_s */
    int bound_ended;       /* the last pause ended by pause_max_s: no PAUSE taken before a RESUME */
    long taken;            /* controls obeyed */
    rejects_t *rejects;
} control_t;

void control_init(control_t *c, int64_t run_id, double speed, double pause_max_s, rejects_t *r);

/* Simulated time sim_s is due now (the start, or after tick 0's barrier). */
void control_anchor(control_t *c, double sim_s);

/* A SIM_CONTROL message (raw bytes from the bus): decode, check, obey. */
void control_take(control_t *c, const char *channel, const void *data, int len);

/* After the tick that ends at simulated time sim_s: sleep until it is due,
 * hold while paused (handling lcm; *stop ends the hold). While paused,
 * hold_cb(user) is called every 2 s so participants see the run alive. */
void control_pace(control_t *c, lcm_t *lcm, double sim_s, volatile sig_atomic_t *stop,
                  void (*hold_cb)(void *), void *user);

#endif
