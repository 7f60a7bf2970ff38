/* robot (host port): one simulated robot's firmware as a process.
 *
 * The same core and the same robot_loop as on the ATmega run here; only the
 * HAL differs (hal_host.c: LCM in lockstep with the arena). The robot's
 * configuration comes from the scenario's robot_model, as it would be
 * compiled into a real robot's flash.
 *
 * Exit status: 0 when the arena ends the run, 2 bad arguments or scenario,
 * 3 lost the arena or LCM, other values = firmware faults.
 */
#include <stdio.h>
#include <stdlib.h>

#include "cli.h"
#include "hal_host.h"
#include "robot_cfg_host.h"
#include "robot_loop.h"

int main(int argc, char **argv)
{
    static scenario_t scn;        /* ~60 KB: not on the stack */
    static robot_cfg_t cfg;
    static robot_loop_t loop;
    cli_t cli;
    char prog[16] = "robot";
    cli_parse(&cli, argc, argv, prog);
    snprintf(prog, sizeof prog, "R%02d", cli.id);
    cli_load_scenario(&cli, &scn, prog);
    int idx = scenario_robot_index(&scn, cli.id);
    if (cli.id == 0 || idx < 0) {
        fprintf(stderr, "%s: --id %d is not a robot of %s\n", prog, cli.id, scn.file);
        return 2;
    }
    const scn_robot_t *me = &scn.robots[idx];
    robot_cfg_from_model(&cfg, &scn.model, scn.tick_ms);
    robot_loop_cfg_t lcfg = { (float)me->x_mm, (float)me->y_mm, (float)me->theta_rad,
                              (uint16_t)scn.status_period_ms };
    lcm_t *lcm = lcm_create(cli.lcm_url);
    if (!lcm) {
        fprintf(stderr, "%s: cannot open LCM at %s\n", prog, cli.lcm_url);
        return 3;
    }
    hal_host_setup(lcm, cli.id, 10.0 + scn.ack_timeout_s);
    int rc = robot_loop_run(&loop, &cfg, &lcfg);
    lcm_destroy(lcm);
    if (rc != 0) {
        fprintf(stderr, "%s: firmware stopped with error %d\n", prog, rc);
        return 10;
    }
    return hal_host_exit_status();
}
