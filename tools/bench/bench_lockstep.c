/* bench_lockstep: the bare lockstep protocol, no physics and no control
 * (make bench-scale's baseline, tools/bench/bench_scale.py starts it).
 *
 *   bench-lockstep arena --scenario FILE [--lcm URL] [--duration S]
 *   bench-lockstep echo  --scenario FILE [--lcm URL] --id 1,2,3
 *   bench-lockstep cc    --scenario FILE [--lcm URL]
 *
 * The arena side publishes SIM_TICK of the scenario's shape (every robot's
 * sensors and truth, zeros) and waits for every participant's ack exactly
 * as the arena does (acks.h, the same owners from FTB_ACK_OWNERS, the same
 * retransmission); an echo process answers each tick at once on
 * SIM_ACK_<R01 or R01-R03> with duty 0 for the robots it hosts (the
 * participant of common/participant.h), the cc echo on SIM_ACK_CC in the
 * command center's ticks. What is left is the cost of the messages: the
 * upper bound a run of that layout can reach. The arena prints one JSON
 * line: {"robots": n, "ticks": k, "wall_s": s (from the end of tick 0),
 * "realtime_factor": x, "retransmits": r}.
 */
#include <lcm/lcm.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "acks.h"
#include "bus.h"
#include "bus_filter.h"
#include "cli.h"
#include "participant.h"
#include "rejects.h"

#define RETRANSMIT_S 0.2          /* as sim/arena/main.c */

static const char USAGE[] =
    "usage: bench-lockstep arena|echo|cc --scenario FILE [--lcm URL] [--duration S] [--id N,N...]\n"
    "The bare lockstep protocol (no physics, no control), the baseline of make bench-scale:\n"
    "  arena  publishes SIM_TICK of the scenario's shape, waits for every ack (FTB_ACK_OWNERS as\n"
    "         the arena), for duration_s (or --duration); prints one JSON line of its speed\n"
    "  echo   acks every tick at once for the robots of --id (duty 0)\n"
    "  cc     acks the command center's ticks (SIM_ACK_CC)\n"
    "Exit status: 0 done, 1 a participant stopped acking, 2 bad arguments, 3 LCM error.\n";

static acks_t acks;
static rejects_t rejects;
static scenario_t scn;
static int32_t cur_tick;

static void on_ack(const lcm_recv_buf_t *rb, const char *channel, void *user)
{
    (void)user;
    acks_take(&acks, channel, rb->data, (int)rb->data_size, cur_tick);
}

static void publish(lcm_t *lcm, int64_t run_id, int32_t tick)
{
    static ftb_sim_robot_sensors_t sensors[SCN_MAX_ROBOTS];
    static ftb_truth_pose_t truth[SCN_MAX_ROBOTS];
    static float ranges[SCN_MAX_RANGES];
    for (int i = 0; i < scn.n_robots; i++) {
        sensors[i].robot_id = truth[i].robot_id = (int16_t)scn.robots[i].id;
        sensors[i].n_ranges = (int16_t)scn.model.n_ranges;
        sensors[i].range_mm = ranges;
    }
    int32_t period_us = scn.tick_ms * 1000;
    ftb_sim_tick_t m = { .utime = tick < 0 ? 0 : (int64_t)tick * period_us, .run_id = run_id, .tick = tick,
                         .period_us = period_us, .n_robots = (int16_t)scn.n_robots, .robots = sensors,
                         .truth = truth };
    ftb_sim_tick_t_publish(lcm, "SIM_TICK", &m);
}

static int run_arena(lcm_t *lcm, const cli_t *cli)
{
    char err[256], missing[512];
    rejects_init(&rejects, "bench-lockstep");
    if (acks_init(&acks, &scn, cli->run_id, getenv("FTB_ACK_OWNERS"), &rejects, err, sizeof err)) {
        fprintf(stderr, "bench-lockstep: %s\n", err);
        return 2;
    }
    lcm_subscription_set_queue_capacity(bus_subscribe(lcm, "SIM_ACK_.*", on_ack, NULL), 4 * ACKS_MAX_PARTS);
    long ticks = (long)(scn.duration_s * 1000.0 / scn.tick_ms + 0.5), retransmits = 0;
    double wall0 = 0;
    for (cur_tick = 0; cur_tick < ticks; cur_tick++) {
        double t0 = bus_wall_s(), sent = t0;
        publish(lcm, cli->run_id, cur_tick);
        while (!acks_all_in(&acks, cur_tick, missing, sizeof missing)) {
            if (lcm_handle_timeout(lcm, 20) < 0)
                return 3;
            double now = bus_wall_s();
            if (now - t0 > (cur_tick == 0 ? 10.0 : 0.0) + scn.ack_timeout_s) {
                fprintf(stderr, "bench-lockstep: tick %d: no ack from %s\n", (int)cur_tick, missing);
                return 1;
            }
            if (now - sent > RETRANSMIT_S) {
                publish(lcm, cli->run_id, cur_tick);
                sent = now;
                retransmits++;
            }
        }
        if (cur_tick == 0)
            wall0 = bus_wall_s();
    }
    double wall = bus_wall_s() - wall0, sim = (ticks - 1) * scn.tick_ms * 1e-3;
    for (int i = 0; i < 3; i++)
        publish(lcm, cli->run_id, -1);
    printf("{\"robots\": %d, \"ticks\": %ld, \"wall_s\": %.4f, \"realtime_factor\": %.1f, \"retransmits\": %ld}\n",
           scn.n_robots, ticks, wall, wall > 0 ? sim / wall : 0.0, retransmits);
    return 0;
}

static int run_echo(lcm_t *lcm, const cli_t *cli, int is_cc)
{
    char name[16];
    if (is_cc)
        snprintf(name, sizeof name, "CC");
    else
        channel_process(name, sizeof name, cli->ids, cli->n_ids);
    participant_cfg_t cfg = { "bench-lockstep", cli->run_id, scn.tick_ms,
                              is_cc ? scn.status_period_ms : scn.tick_ms };
    static participant_t p;
    if (participant_init(&p, tx_lcm(lcm), name, &cfg))
        return 3;
    static int16_t ids[SCN_MAX_ROBOTS];
    static ftb_motor_cmd_t motors[SCN_MAX_ROBOTS];
    int n = is_cc ? 0 : cli->n_ids;
    for (int k = 0; k < n; k++)
        ids[k] = (int16_t)cli->ids[k];
    int rc;
    while ((rc = participant_wait(&p, 10.0 + scn.ack_timeout_s)) == 1) {
        ftb_sim_ack_t ack = { .n_robots = (int16_t)n, .robot_ids = ids, .motors = motors };
        participant_ack(&p, &ack);
    }
    participant_done(&p);
    return rc == 0 ? 0 : rc == -1 ? 3 : 1;
}

int main(int argc, char **argv)
{
    const char *mode = argc > 1 ? argv[1] : "";
    if (!strcmp(mode, "--help") || !strcmp(mode, "-h")) {
        fputs(USAGE, stdout);
        return 0;
    }
    if (strcmp(mode, "arena") && strcmp(mode, "echo") && strcmp(mode, "cc")) {
        fprintf(stderr, "bench-lockstep: first argument '%s': expected arena, echo or cc\n%s", mode, USAGE);
        return 2;
    }
    cli_t cli;
    cli_parse(&cli, argc - 1, argv + 1, "bench-lockstep", USAGE);
    cli_load_scenario(&cli, &scn, "bench-lockstep");
    if (!strcmp(mode, "echo") && cli.n_ids == 0) {
        fprintf(stderr, "bench-lockstep: echo needs --id\n");
        return 2;
    }
    lcm_t *lcm = lcm_create(cli.lcm_url);
    if (!lcm) {
        fprintf(stderr, "bench-lockstep: cannot open LCM at %s\n", cli.lcm_url);
        return 3;
    }
    int rc = !strcmp(mode, "arena") ? run_arena(lcm, &cli) : run_echo(lcm, &cli, !strcmp(mode, "cc"));
    lcm_destroy(lcm);
    return rc;
}
