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
#include <math.h>
#include <stdio.h>
#include <stdlib.h>

#include "bus.h"
#include "cli.h"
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

static const char USAGE[] =
    "usage: robot --scenario FILE --id N[,N...] [--lcm URL] [--quiet]\n"
    "The robots' firmware (firmware/core + robot_loop) on the host, one or several robots per\n"
    "process, in lockstep with the arena over LCM. Started by tools/run.py.\n"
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
    if (cli.n_ids == 1)
        snprintf(name, sizeof name, "R%02d", cli.ids[0]);
    else
        snprintf(name, sizeof name, "R%02d-R%02d", cli.ids[0], cli.ids[cli.n_ids - 1]);
    cli_load_scenario(&cli, &scn, name);
    for (int k = 0; k < cli.n_ids; k++) {
        int idx = scenario_robot_index(&scn, cli.ids[k]);
        if (idx < 0) {
            fprintf(stderr, "%s: --id %d is not a robot of %s\n", name, cli.ids[k], scn.file);
            return 2;
        }
        const scn_robot_t *me = &scn.robots[idx];
        hosted_robot_t *h = &robots[k];
        if (robot_cfg_from_scenario(&h->cfg, &h->tags, h->tag_storage, &scn))
            return 2;
        robot_cfg_lf_from_scenario(&h->cfg, &scn, cli.ids[k]);
        robot_cfg_i002_from_scenario(&h->cfg, &scn, cli.ids[k]);
        h->lcfg = (robot_loop_cfg_t){
            .start_x_mm = (float)me->x_mm, .start_y_mm = (float)me->y_mm,
            .start_theta_rad = (float)me->theta_rad,
            .status_period_ms = (uint16_t)scn.status_period_ms,
            /* with a radio section each robot broadcasts its state every period_ms */
            .radio_period_ms = scn.radio.enabled ? (uint16_t)lround(scn.radio.period_ms) : 0 };
        robot_loop_reset(&h->loop);
    }
    lcm_t *lcm = lcm_create(cli.lcm_url);
    if (!lcm) {
        fprintf(stderr, "%s: cannot open LCM at %s\n", name, cli.lcm_url);
        return 3;
    }
    hal_host_setup(lcm, name, cli.ids, cli.n_ids, 10.0 + scn.ack_timeout_s, cli.run_id);
    int rc = 0;
    while (rc == 0 && hal_host_wait_tick() == 0) {
        for (int k = 0; k < cli.n_ids && rc == 0; k++) {
            hal_host_select(k);
            rc = robot_loop_step(&robots[k].loop, &robots[k].cfg, &robots[k].lcfg);
        }
        hal_host_send_ack();
    }
    lcm_destroy(lcm);
    bus_bad_print_totals(name, stderr);   /* the bus input refused, per channel */
    if (rc != 0) {
        fprintf(stderr, "%s: firmware stopped with error %d\n", name, rc);
        return 10;
    }
    return hal_host_exit_status();
}
