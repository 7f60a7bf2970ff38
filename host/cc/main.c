/* cc: the command center's process: the lockstep participant CC.
 *
 * It works on, and acks on SIM_ACK_CC, every tick that is a multiple of
 * status_period_ms (the arena waits for it on those ticks only; see
 * common/lockstep.h and common/participant.h). Tick 0 is the start barrier:
 * ack only. Each later tick runs cc_step() (cc.h: tasks, watching, fixes);
 * the ack carries FLAG_FAILED when a robot fell silent and FLAG_DONE when
 * every robot has finished its list, and the arena ends the run.
 *
 * Exit status: 0 the run ended, 1 a robot fell silent, 2 bad arguments or
 * scenario, 3 lost the arena or LCM. At the end it prints how many bad
 * messages it ignored on each channel (stderr). With --wall-clock it runs
 * for real robots instead, without an arena (cc_wall.c).
 */
#include <stdio.h>
#include <string.h>

#include "bus_auth.h"
#include "bus.h"
#include "cc.h"
#include "cli.h"

static const char USAGE[] =
    "usage: cc --scenario FILE [--wall-clock] [--lcm URL] [--quiet]\n"
    "The command center: feeds each robot its scenario tasks over TASK_Rnn, watches STATUS_Rnn,\n"
    "sends POSE_FIX_Rnn from CAMERA_POSES in camera master mode, appends the tasks asked for on\n"
    "TASK_REQUEST (task_request_t, e.g. from the viewer), runs paper 003's Drill (scenario drill:,\n"
    "its plan and phases as 'drill:' lines on stderr); a lockstep participant on\n"
    "SIM_ACK_CC at the status rate. Started by tools/launch/run.py. Every field from the bus is checked;\n"
    "bad messages are counted per channel and listed at the end (stderr).\n"
    "  --scenario FILE   scenario to run (YAML)\n"
    "  --lcm URL         LCM provider URL (default: LCM_DEFAULT_URL, else udpm://239.255.76.67:7667?ttl=0)\n"
    "  --wall-clock      real robots, no arena: a step every status period of wall time, statuses\n"
    "                    stamped when heard (docs/hardware.md); ends when every robot is done\n"
    "  --quiet           no progress output\n"
    "Exit status: 0 end of run, 1 a robot fell silent, 2 bad arguments or scenario, 3 LCM error,\n"
    "4 (--wall-clock) a signal or duration_s came first.\n";

int main(int argc, char **argv)
{
    static cc_t c;   /* ~1 MB: not on the stack */
    cli_t cli;
    int wall = 0, n = 0;
    for (int i = 0; i < argc; i++)   /* --wall-clock here, the common options (cli.h) there */
        if (strcmp(argv[i], "--wall-clock") == 0)
            wall = 1;
        else
            argv[n++] = argv[i];
    cli_parse(&cli, n, argv, "cc", USAGE);
    cli_load_scenario(&cli, &c.scn, "cc");
    cc_init(&c);
    c.quiet = cli.quiet;
    if (bus_auth_start("CC", "cc"))
        return 2;
    lcm_t *lcm = lcm_create(cli.lcm_url);
    c.tx = tx_lcm(lcm);
    if (!lcm || !c.tx) {
        fprintf(stderr, "cc: cannot open LCM at %s\n", cli.lcm_url);
        return 3;
    }
    if (wall) {
        if (cc_subscribe(&c)) {
            fprintf(stderr, "cc: cannot subscribe on %s\n", cli.lcm_url);
            return 3;
        }
        int wrc = cc_run_wall(&c);
        bus_bad_print_totals("cc", stderr);
        tx_destroy(c.tx);
        lcm_destroy(lcm);
        return wrc;
    }
    participant_cfg_t pcfg = { "cc", cli.run_id, c.scn.tick_ms, c.scn.status_period_ms };
    if (participant_init(&c.part, c.tx, "CC", &pcfg) || cc_subscribe(&c)) {
        fprintf(stderr, "cc: cannot subscribe on %s\n", cli.lcm_url);
        return 3;
    }
    cc_progress_init(&c);
    int rc;
    while ((rc = participant_wait(&c.part, 10.0 + c.scn.ack_timeout_s)) == 1)
        cc_tick(&c);
    if (rc == -1)
        fprintf(stderr, "cc: LCM receive failed\n");
    else if (rc == -2)
        fprintf(stderr, "cc: no SIM_TICK of this run for %.0f s: is the arena running?\n",
                10.0 + c.scn.ack_timeout_s);
    else
        cc_progress_end(&c);
    bus_bad_print_totals("cc", stderr);
    participant_done(&c.part);
    tx_destroy(c.tx);
    lcm_destroy(lcm);
    return rc < 0 ? 3 : c.failed ? 1 : 0;
}
