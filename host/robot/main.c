/* robot (host port): simulated robots' firmware as a process.
 *
 * The same core and the same robot_loop as on the ATmega run here; only the
 * HAL differs (hal_host.c: LCM in lockstep with the arena). One process
 * hosts one robot (--id 3) or several (--id 1,2,3), each with its own
 * firmware state; each robot's configuration comes from the scenario's
 * robot_model, as it would be compiled into a real robot's flash.
 *
 * Exit status: 0 when the arena ends the run, 2 bad arguments or scenario,
 * 3 lost the arena or LCM, 10 a firmware fault.
 */
#include <stdio.h>
#include <stdlib.h>

#include "bus_auth.h"
#include "bus.h"
#include "channel.h"
#include "cli.h"
#include "robots_host.h"

static const char USAGE[] =
    "usage: robot --scenario FILE --id N[,N...] [--lcm URL] [--quiet]\n"
    "The robots' firmware (firmware/core + robot_loop) on the host, one or several robots per\n"
    "process, in lockstep with the arena over LCM. Started by tools/launch/run.py.\n"
    "  --scenario FILE   scenario to run (YAML); each robot's robot_model is its flash config\n"
    "  --id N[,N...]     robot id(s) this process hosts\n"
    "  --lcm URL         LCM provider URL (default: LCM_DEFAULT_URL, else udpm://239.255.76.67:7667?ttl=0)\n"
    "  --quiet           no progress output\n"
    "Exit status: 0 when the arena ends the run, 2 bad arguments or scenario,\n"
    "3 lost the arena or LCM, 10 a firmware fault.\n";

int main(int argc, char **argv)
{
    static scenario_t scn;                          /* ~60 KB: not on the stack */
    static hosted_robot_t robots[HAL_HOST_MAX_ROBOTS];
    cli_t cli;
    char name[24] = "robot";
    cli_parse(&cli, argc, argv, name, USAGE);
    if (cli.n_ids == 0) {
        fprintf(stderr, "robot: --id is required\n");
        return 2;
    }
    channel_process(name, sizeof name, cli.ids, cli.n_ids);
    cli_load_scenario(&cli, &scn, name);
    if (robots_host_init(robots, &scn, cli.ids, cli.n_ids, name))
        return 2;
    if (bus_auth_start(name, name))
        return 2;
    lcm_t *lcm = lcm_create(cli.lcm_url);
    if (!lcm) {
        fprintf(stderr, "%s: cannot open LCM at %s\n", name, cli.lcm_url);
        return 3;
    }
    tx_t *tx = tx_lcm(lcm);
    if (!tx || hal_host_setup(tx, name, cli.ids, cli.n_ids, scn.tick_ms, 10.0 + scn.ack_timeout_s, cli.run_id)) {
        fprintf(stderr, "%s: cannot subscribe on %s\n", name, cli.lcm_url);
        return 3;
    }
    hal_host_set_bounds(scn.x_min_mm, scn.x_max_mm, scn.y_min_mm, scn.y_max_mm);
    int rc = 0;
    while (rc == 0 && hal_host_wait_tick() == 0)
        rc = robots_host_step(robots, cli.n_ids);
    tx_destroy(tx);
    lcm_destroy(lcm);
    bus_bad_print_totals(name, stderr);   /* the bus input refused, per channel */
    if (rc != 0) {
        fprintf(stderr, "%s: firmware stopped with error %d\n", name, rc);
        return 10;
    }
    return hal_host_exit_status();
}
