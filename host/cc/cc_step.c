/* cc_step: one step of the command center, above its parts.
 *
 * Each robot's status is settled and watched, its tasks fed (cc_tasks.c) and
 * its camera fix sent (cc_fix.c); then the formation (cc_formation.c) and the
 * Drill (cc_drill.c) take their step. The parts below do not call back up
 * here, so the Drill may use the task feeder without a circle. */
#include "cc.h"

int cc_step(cc_t *c, double now_s)
{
    int all_done = 1;
    for (int i = 0; i < c->scn.n_robots; i++) {
        cc_robot_t *r = &c->robots[i];
        cc_settle_status(c, r);
        cc_watch(c, r, now_s);
        cc_feed(c, r, now_s);
        if (c->scn.camera.master)
            cc_send_fix(c, r);
        all_done &= cc_robot_done(r);
    }
    cc_formation_step(c, now_s);
    if (c->scn.drill.enabled)
        all_done &= cc_drill_step(c, now_s);
    return all_done;
}
