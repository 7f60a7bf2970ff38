/* control: see control.h. */
#include "control.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "bus.h"
#include "ftb_sim_control_t.h"

#define HOLD_REPEAT_S 2.0   /* while paused, the current tick is said again this often */

void control_init(control_t *c, int64_t run_id, double speed, double pause_max_s, rejects_t *r)
{
    memset(c, 0, sizeof *c);
    c->run_id = run_id;
    c->speed = speed;
    c->pause_max_s = pause_max_s > 0 ? pause_max_s : 600.0;
    c->rejects = r;
    control_anchor(c, 0.0);
}

void control_anchor(control_t *c, double sim_s)
{
    c->wall0_s = bus_wall_s();
    c->anchor_sim_s = sim_s;
    c->changed = 0;
}

void control_take(control_t *c, const char *channel, const void *data, int len)
{
    ftb_sim_control_t m;
    char detail[64];
    if (ftb_sim_control_t_decode(data, 0, len, &m) < 0) {
        rejects_add(c->rejects, channel, "undecodable", NULL);
        return;
    }
    if (m.run_id != c->run_id) {
        snprintf(detail, sizeof detail, "run_id %lld", (long long)m.run_id);
        rejects_add(c->rejects, channel, "another run_id", detail);
        return;
    }
    switch (m.action) {
    case FTB_SIM_CONTROL_T_ACTION_PAUSE:
        c->pause_heard_s = bus_wall_s();   /* a repeat while paused keeps the pause */
        if (c->paused)
            return;
        if (c->bound_ended) {   /* its repeats must not start the pause over: a RESUME first */
            rejects_add(c->rejects, channel, "pause after pause_max_s ended the last one (resume first)", NULL);
            return;
        }
        c->paused = 1;
        break;
    case FTB_SIM_CONTROL_T_ACTION_RESUME:
        c->paused = 0;
        c->bound_ended = 0;
        break;
    case FTB_SIM_CONTROL_T_ACTION_SPEED:
        if (!(m.speed >= CONTROL_SPEED_MIN && m.speed <= CONTROL_SPEED_MAX)) {   /* NaN fails too */
            snprintf(detail, sizeof detail, "%g", (double)m.speed);
            rejects_add(c->rejects, channel, "speed out of [0.01, 1000]", detail);
            return;
        }
        c->speed = m.speed;
        break;
    default:
        snprintf(detail, sizeof detail, "%d", m.action);
        rejects_add(c->rejects, channel, "unknown action", detail);
        return;
    }
    c->changed = 1;
    c->taken++;
}

void control_pace(control_t *c, lcm_t *lcm, double sim_s, volatile sig_atomic_t *stop,
                  void (*hold_cb)(void *), void *user)
{
    if (c->changed)          /* a new speed (or a pause) counts from now */
        control_anchor(c, sim_s);
    if (c->paused) {
        double t0 = bus_wall_s(), said = t0;
        while (c->paused && !*stop) {
            lcm_handle_timeout(lcm, 50);
            double now = bus_wall_s();
            if (c->paused && now - c->pause_heard_s > CONTROL_SILENT_S) {
                c->paused = 0;
                c->ended_silent++;
                fprintf(stderr, "arena: pause ended at %.2f s simulated: no PAUSE from its controller for %.1f s "
                                "(a pause lasts while it is said again)\n", sim_s, now - c->pause_heard_s);
            } else if (c->paused && now - t0 > c->pause_max_s) {
                c->paused = 0;
                c->ended_bound++;
                c->bound_ended = 1;
                fprintf(stderr, "arena: pause ended at %.2f s simulated after %.0f s: the scenario's pause_max_s\n",
                        sim_s, now - t0);
            }
            if (bus_wall_s() - said >= HOLD_REPEAT_S) {
                hold_cb(user);
                said = bus_wall_s();
            }
        }
        c->paused_s += bus_wall_s() - t0;
        control_anchor(c, sim_s);
        return;
    }
    if (c->speed > 0)
        bus_sleep_s(c->wall0_s + (sim_s - c->anchor_sim_s) / c->speed - bus_wall_s());
}
