/* robots_host: see robots_host.h. */
#include "robots_host.h"

#include <math.h>
#include <stdio.h>

int robots_host_init(hosted_robot_t robots[], const scenario_t *scn, const int ids[], int n, const char *who)
{
    for (int k = 0; k < n; k++) {
        int idx = scenario_robot_index(scn, ids[k]);
        if (idx < 0) {
            fprintf(stderr, "%s: --id %d is not a robot of %s\n", who, ids[k], scn->file);
            return 2;
        }
        const scn_robot_t *me = &scn->robots[idx];
        hosted_robot_t *h = &robots[k];
        if (robot_cfg_from_scenario(&h->cfg, &h->tags, h->tag_storage, scn))
            return 2;
        robot_cfg_lf_from_scenario(&h->cfg, scn, ids[k]);
        robot_cfg_i002_from_scenario(&h->cfg, scn, ids[k]);
        h->lcfg = (robot_loop_cfg_t){
            .start_x_mm = (float)me->x_mm, .start_y_mm = (float)me->y_mm,
            .start_theta_rad = (float)me->theta_rad,
            .status_period_ms = (uint16_t)scn->status_period_ms,
            /* with a radio section each robot broadcasts its state every period_ms */
            .radio_period_ms = scn->radio.enabled ? (uint16_t)lround(scn->radio.period_ms) : 0 };
        robot_loop_reset(&h->loop);
    }
    return 0;
}

int robots_host_step(hosted_robot_t robots[], int n)
{
    int rc = 0;
    for (int k = 0; k < n && rc == 0; k++) {
        hal_host_select(k);
        rc = robot_loop_step(&robots[k].loop, &robots[k].cfg, &robots[k].lcfg);
    }
    hal_host_send_ack();
    return rc;
}
