/* arena (the process): the world of arena.c on the bus, in lockstep with
 * the robot processes, the command center and the camera over LCM.
 *
 * Each tick: arena_begin_tick() publishes SIM_TICK; the acks are waited
 * for here, handling LCM; a participant that does not answer within
 * ack_timeout_s of wall time is named and the run fails; the tick is
 * published again every RETRANSMIT_S while acks are missing, so one lost
 * UDP packet never stalls a run; then arena_end_tick() and the pacing
 * (SPEED, SIM_CONTROL's pause and speed). arena.c's header lists the keys
 * of summary.json.
 *
 * Exit status: 0 run ok, 1 run failed, 2 bad arguments or scenario,
 * 3 LCM error, 130 interrupted.
 */
#include <lcm/lcm.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>

#include "bus_auth.h"
#include "arena.h"
#include "bus.h"
#include "cli.h"

#define RETRANSMIT_S 0.2

static volatile sig_atomic_t interrupted;
static void on_signal(int sig) { (void)sig; interrupted = 1; }

static const char USAGE[] =
    "usage: arena --scenario FILE [--lcm URL] [--speed max|FACTOR] [--duration S] [--seed N]\n"
    "             [--summary FILE] [--quiet]\n"
    "The ODE arena and the owner of simulated time: publishes SIM_TICK, waits for every\n"
    "participant's SIM_ACK_*, integrates the physics. Started by tools/launch/run.py.\n"
    "  --scenario FILE   scenario to run (YAML)\n"
    "  --lcm URL         LCM provider URL (default: LCM_DEFAULT_URL, else udpm://239.255.76.67:7667?ttl=0)\n"
    "  --speed S         max (as fast as the lockstep goes) or a factor of real time (default max)\n"
    "  --duration S      override the scenario's duration_s [s]\n"
    "  --seed N          override the scenario's master seed\n"
    "  --summary FILE    write summary.json there\n"
    "  --quiet           no progress output\n"
    "Environment: FTB_RUN_ID (the run's identity; acks of another run are ignored), FTB_ACK_OWNERS\n"
    "(which process hosts which robot, e.g. \"R01-R02=1,2;R03=3\"; default: from the ack channel's name),\n"
    "FTB_ODE_THREADS (N >= 2: ODE steps the robots' islands on N threads, any CPU; same results).\n"
    "Exit status: 0 run ok, 1 run failed, 2 bad arguments or scenario, 3 LCM error, 130 interrupted.\n";

int main(int argc, char **argv)
{
    static scenario_t scn;
    cli_t cli;
    cli_parse(&cli, argc, argv, "arena", USAGE);
    cli_load_scenario(&cli, &scn, "arena");
    if (bus_auth_start("ARENA", "arena"))
        return 2;
    lcm_t *lcm = lcm_create(cli.lcm_url);
    tx_t *tx = lcm ? tx_lcm(lcm) : NULL;
    if (!tx) {
        fprintf(stderr, "arena: cannot open LCM at %s\n", cli.lcm_url);
        return 3;
    }
    int rc = arena_init(&scn, cli.run_id, getenv("FTB_ACK_OWNERS"), cli.speed, tx);
    if (rc)
        return rc;
    signal(SIGINT, on_signal);
    signal(SIGTERM, on_signal);
    int stop = 0;
    while (!stop && !interrupted && arena_begin_tick() == 0) {
        double t0 = bus_wall_s(), sent = t0;
        char missing[512];
        /* The first tick also waits for every process to come up. */
        double timeout = arena_tick() == 0 ? 10.0 + scn.ack_timeout_s : scn.ack_timeout_s;
        while (!arena_acks_in(missing, sizeof missing) && !interrupted) {
            if (lcm_handle_timeout(lcm, 20) < 0 && !interrupted) {
                fprintf(stderr, "arena: LCM receive failed\n");
                return 3;
            }
            double now = bus_wall_s();
            if (now - t0 > timeout) {
                arena_stalled(missing, now - t0);
                stop = 1;
                break;
            }
            if (now - sent > RETRANSMIT_S) {
                arena_republish();
                sent = now;
            }
        }
        if (stop || interrupted)
            break;
        stop = arena_end_tick();
        control_pace(arena_control(), lcm, arena_sim_s(), &interrupted, arena_hold_repeat, NULL);
    }
    rc = arena_finish(interrupted, cli.summary, cli.quiet);
    tx_destroy(tx);
    lcm_destroy(lcm);
    return rc;
}
