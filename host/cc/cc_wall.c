/* cc_wall: the command center on the wall clock, for real robots: no arena,
 * no SIM_TICK, no acks. Every status period of wall time it does the work
 * of one of its lockstep ticks (cc_step: settle the statuses, watch for
 * silence, feed the tasks, formation and fixes as the scenario says) at
 * c->utime = the wall time since it started [us].
 *
 * A real robot's status carries its own clock (time since its boot), which
 * has nothing to do with ours, so in this mode a status is stamped with the
 * time of the period it was heard in (cc_input.c), and the rules of the
 * lockstep hold in that time: a status heard during period k is used at
 * k+1; a robot not heard for CC_SILENT_S fails the run. The positions are
 * the robots' own estimates (their statuses), or the camera's in camera
 * master mode as in a simulated run.
 */
#include <signal.h>
#include <stdio.h>
#include <unistd.h>

#include "bus.h"
#include "cc.h"

static volatile sig_atomic_t cc_stop;
static void on_signal(int sig) { (void)sig; cc_stop = 1; }

int cc_run_wall(cc_t *c)
{
    const double period_s = c->scn.status_period_ms * 1e-3;
    const double t0 = bus_wall_s();
    int tty = isatty(STDOUT_FILENO), all_done = 0;
    double next_print_s = 0;
    c->wall_clock = 1;
    signal(SIGINT, on_signal);
    signal(SIGTERM, on_signal);
    long last = (long)(c->scn.duration_s / period_s);
    for (long k = 1; !cc_stop && !all_done && !c->failed && k <= last; k++) {
        double due = t0 + k * period_s, now;
        while (!cc_stop && (now = bus_wall_s()) < due) {
            if (lcm_handle_timeout(tx_lcm_of(c->tx), (int)((due - now) * 1000.0) + 1) < 0) {
                fprintf(stderr, "cc: LCM receive failed\n");
                return 3;
            }
        }
        c->utime = (int64_t)(k * period_s * 1e6);
        c->part.latest_utime = c->utime;   /* what cc_input.c checks times against */
        all_done = cc_step(c, k * period_s);
        if (!c->quiet && (k * period_s >= next_print_s || all_done)) {
            cc_print_progress(c, tty, k * period_s);
            next_print_s = k * period_s + (tty ? 0.1 : CC_PRINT_EVERY_S);
        }
    }
    if (cc_stop)
        fprintf(stderr, "cc: stopped by a signal after %.1f s\n", bus_wall_s() - t0);
    else if (!all_done && !c->failed)
        fprintf(stderr, "cc: duration_s %.0f s reached before every robot was done\n", c->scn.duration_s);
    else if (all_done)
        fprintf(stderr, "cc: every robot has done its tasks (%.1f s of wall time)\n", bus_wall_s() - t0);
    return c->failed ? 1 : all_done ? 0 : 4;
}
