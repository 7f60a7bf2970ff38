/* batch: a whole simulated run in one process, no bus in between.
 *
 * The arena (sim/arena/arena.c: its ODE or kinematic engine, the radio
 * medium, the validator), every robot's firmware (the same robots_host.c
 * and hal_host.c the robot process runs: robot_loop_step() over the host
 * HAL) and the command center (host/cc: cc_tick()) step in turn on one
 * in-process transport (common/transport.h): each message one of them
 * publishes reaches the others' handlers at once, as the very bytes the
 * bus would carry, checked as off the bus. Each tick keeps the lockstep's
 * order: SIM_TICK k out; the robots' steps (their statuses and radio, then
 * their ack); the command center's step if k is one of its ticks (its tasks,
 * fixes and formation commands, then its ack); the physics; k + 1. So a run
 * here has the truth hash of the same scenario and seed in the multi-process
 * lockstep (tests/integration/it_batch.py checks it).
 *
 * What cannot run in one process is refused before the run, naming it
 * (exit 2): a robot on its AVR image (firmware:, simavr) or behind a bridge
 * (link: mqtt), and the camera emulator (camera:, its own process with
 * OpenCV). --check does only that.
 *
 * --log FILE writes every message to an LCM event log (what lcm-logger
 * writes; make replay, export and the viewer read it), stamped with the
 * simulated time.
 *
 * SIGINT or SIGTERM ends the run after the tick in progress: summary.json
 * says interrupted, exit 130.
 *
 * Exit status: 0 run ok, 1 run failed, 2 bad arguments or a scenario it
 * cannot run, 10 a firmware fault (the run is also failed), 130 interrupted.
 */
#include <signal.h>
#include <stdio.h>
#include <string.h>

#include "arena.h"
#include "bus.h"
#include "cc.h"
#include "channel.h"
#include "cli.h"
#include "robots_host.h"

static const char USAGE[] =
    "usage: batch --scenario FILE [--duration S] [--seed N] [--summary FILE] [--log FILE] [--check]\n"
    "             [--quiet]\n"
    "A whole run in one process: the arena's engine, every robot's firmware and the command\n"
    "center stepped in turn with no bus in between; the same verdict, summary.json and truth hash\n"
    "as the multi-process run (tools/launch/run.py --in-process starts it).\n"
    "  --scenario FILE   scenario to run (YAML)\n"
    "  --duration S      override the scenario's duration_s [s]\n"
    "  --seed N          override the scenario's master seed\n"
    "  --summary FILE    write summary.json there\n"
    "  --log FILE        write every message to an LCM event log (bus.lcmlog)\n"
    "  --check           only say whether the scenario can run in one process (exit 0 or 2)\n"
    "  --quiet           no progress output\n"
    "Refused (exit 2, naming it): a robot on its AVR image (firmware:), the camera (camera:).\n"
    "SIGINT or SIGTERM ends the run after the current tick (summary: interrupted).\n"
    "Exit status: 0 run ok, 1 run failed, 2 bad arguments or scenario, 10 a firmware fault,\n"
    "130 interrupted.\n";

static volatile sig_atomic_t interrupted;
static void on_signal(int sig) { (void)sig; interrupted = 1; }

/* 0 if every part of s runs in this process, else 2 with why on stderr. */
static int refuse(const scenario_t *s)
{
    for (int i = 0; i < s->n_robots; i++)
        if (s->robots[i].link == SCN_LINK_MQTT) {
            fprintf(stderr, "batch: %s: robot R%02d is behind a bridge (link: mqtt: its AVR image's UART through "
                            "an ESP8266 relay, the MQTT broker and mqtt-bridge, on the wall clock): not in one "
                            "process (run it without --in-process)\n", s->file, s->robots[i].id);
            return 2;
        } else if (s->robots[i].firmware[0]) {
            fprintf(stderr, "batch: %s: robot R%02d runs its AVR image (firmware: %s) under simavr, "
                            "a process of its own: not in one process (run it without --in-process)\n",
                    s->file, s->robots[i].id, s->robots[i].firmware);
            return 2;
        }
    if (s->camera.enabled) {
        fprintf(stderr, "batch: %s: the camera (camera: section) is the emulator and tracker process "
                        "(sim/camera): not in one process (run it without --in-process)\n", s->file);
        return 2;
    }
    return 0;
}

int main(int argc, char **argv)
{
    static scenario_t scn;
    static cc_t c;                                  /* ~1 MB */
    static hosted_robot_t robots[HAL_HOST_MAX_ROBOTS];
    static int ids[SCN_MAX_ROBOTS];
    const char *log = NULL;
    int check = 0, n = 0;
    for (int i = 0; i < argc; i++)   /* --log, --check here, the common options (cli.h) there */
        if (strcmp(argv[i], "--log") == 0 && i + 1 < argc)
            log = argv[++i];
        else if (strcmp(argv[i], "--check") == 0)
            check = 1;
        else
            argv[n++] = argv[i];
    cli_t cli;
    cli_parse(&cli, n, argv, "batch", USAGE);
    cli_load_scenario(&cli, &scn, "batch");
    if (refuse(&scn))
        return 2;
    if (check)
        return 0;

    tx_t *tx = tx_inproc();
    if (!tx || (log && tx_log_open(tx, log))) {
        fprintf(stderr, "batch: cannot write the log %s\n", log ? log : "");
        return 2;
    }
    /* The robots: one host, as run.py's default layout (all in one process). */
    char name[24], owners[64 + 4 * SCN_MAX_ROBOTS];
    for (int i = 0; i < scn.n_robots; i++)
        ids[i] = scn.robots[i].id;
    channel_process(name, sizeof name, ids, scn.n_robots);
    int w = snprintf(owners, sizeof owners, "%s=", name);
    for (int i = 0; i < scn.n_robots && w < (int)sizeof owners; i++)
        w += snprintf(owners + w, sizeof owners - (size_t)w, "%s%d", i ? "," : "", ids[i]);
    int rc = arena_init(&scn, cli.run_id, owners, 0.0, tx);
    if (rc)
        return rc;
    if (robots_host_init(robots, &scn, ids, scn.n_robots, name) ||
        hal_host_setup(tx, name, ids, scn.n_robots, scn.tick_ms, 10.0 + scn.ack_timeout_s, cli.run_id)) {
        fprintf(stderr, "batch: the robots cannot be set up\n");
        return 2;
    }
    hal_host_set_bounds(scn.x_min_mm, scn.x_max_mm, scn.y_min_mm, scn.y_max_mm);
    c.scn = scn;
    cc_init(&c);
    c.quiet = cli.quiet;
    c.tx = tx;
    participant_cfg_t pcfg = { "cc", cli.run_id, scn.tick_ms, scn.status_period_ms };
    if (participant_init(&c.part, tx, "CC", &pcfg) || cc_subscribe(&c)) {
        fprintf(stderr, "batch: the command center cannot subscribe\n");
        return 2;
    }
    cc_progress_init(&c);

    signal(SIGINT, on_signal);
    signal(SIGTERM, on_signal);
    int fault = 0;
    while (!interrupted && arena_begin_tick() == 0) {   /* SIM_TICK k went to the robots and the command center */
        if (hal_host_poll_tick() == 0 && (fault = robots_host_step(robots, scn.n_robots)) != 0) {
            char why[96];
            snprintf(why, sizeof why, "%s: firmware stopped with error %d", name, fault);
            arena_failed(why);
            break;
        }
        if (participant_take(&c.part) == 1)
            cc_tick(&c);
        char missing[512];
        if (!arena_acks_in(missing, sizeof missing)) {   /* a participant that did not answer */
            arena_stalled(missing, 0.0);
            break;
        }
        if (arena_end_tick())
            break;
    }
    rc = arena_finish(interrupted, cli.summary, cli.quiet);   /* SIM_TICK -1: the others see the end */
    if (participant_take(&c.part) == 0)
        cc_progress_end(&c);
    bus_bad_print_totals("batch", stderr);
    if (log && !cli.quiet)
        fprintf(stderr, "batch: %ld messages in %s\n", tx_log_events(tx), log);
    participant_done(&c.part);
    tx_destroy(tx);
    return fault ? 10 : rc;
}
