/* robots_host: the robots one host process (or the batch runner) hosts:
 * each one's firmware configuration from the scenario and its loop state,
 * and the step of all of them in one tick. The robot process (main.c) and
 * the in-process batch runner (sim/batch) share it; the HAL under it is
 * hal_host.c's, over whichever transport hal_host_setup() was given. */
#ifndef ROBOTS_HOST_H
#define ROBOTS_HOST_H

#include "hal_host.h"
#include "robot_cfg_host.h"
#include "robot_loop.h"

typedef struct {
    robot_cfg_t cfg;
    tagmap_t tags;                               /* the scenario's tags, if any */
    tagmap_entry_t tag_storage[TAGMAP_CAPACITY];
    robot_loop_cfg_t lcfg;
    robot_loop_t loop;
} hosted_robot_t;

/* Configure robots[0..n-1] as the scenario's robots ids[] (each one's
 * robot_model is its flash config). 0, or 2 with a message on stderr
 * naming who (an id not in the scenario, a bad configuration). */
int robots_host_init(hosted_robot_t robots[], const scenario_t *scn, const int ids[], int n, const char *who);

/* Run every hosted robot's step of the current tick (hal_host_wait_tick()
 * or hal_host_poll_tick() said run it), then send the tick's ack. 0, or
 * the firmware's error. */
int robots_host_step(hosted_robot_t robots[], int n);

#endif
