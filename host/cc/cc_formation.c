/* cc_formation: paper 000's formation on the bus: the start (the paper's
 * upper computer assigns the slots) and, only with switch.by
 * command_center (our labelled option), the switches (A9).
 *
 * By default (switch.by robots, the paper) the followers decide the
 * switches themselves and tell one another on the radio
 * (firmware/core/modes/mode_formation.h): the command center then sends
 * only the start command (seq 1) and repeats it; the robots' newer
 * decisions make the repeats harmless.
 *
 * With a formation section the command center keeps a formation_plan_t
 * (host/planner/formation_plan.h) fed with the followers' reported estimates
 * (their statuses from before this tick: never ground truth) and sends the
 * command in force on FORMATION_CMD: at once when it changes, and again
 * every CC_FORMATION_REPEAT_S (a robot takes a command only if its seq is
 * newer than the last it took, so a repeat is harmless and a lost one is
 * repaired). A command someone else sent (a user by hand, any LCM tool)
 * with a newer seq is adopted: the plan continues from its seq and
 * formation, and the command center stops repeating until its plan makes
 * the next decision (numbered after the user's), so it never undoes the
 * user's switch by repeating an older one. */
#include <stdio.h>

#include "bus.h"
#include "cc.h"
#include "ftb_formation_cmd_t.h"
#include "msg_formation_cmd_lcm.h"   /* build/proto: the field checks the robots apply too */

#define CC_FORMATION_REPEAT_S 1.0   /* the command in force is repeated this often [sim s] */

static const char *const SHAPE[] = { "none", "line", "column", "wedge", "diamond", "custom" };

void cc_formation_init(cc_t *c)
{
    c->has_plan = formation_plan_init(&c->plan, &c->scn) == 0;
    c->formation_next_s = 0.0;
    c->formation_quiet = 0;
}

void cc_on_formation(cc_t *c, const char *channel, const void *data, int len)
{
    ftb_formation_cmd_t m;
    if (ftb_formation_cmd_t_decode(data, 0, len, &m) < 0) {
        bus_bad_message("cc", channel, len);
        return;
    }
    /* adopt only what the robots take: a command they refuse (a bad kind, slot count, target or
     * robot id) would leave the command center repeating nothing while no robot moved */
    int bad = msg_formation_cmd_check_lcm(&m);
    if (bad) {
        bus_reject("cc", channel, msg_formation_cmd_why(bad));
        return;
    }
    if (!c->has_plan || (int16_t)(m.seq - c->plan.seq) <= 0)
        return;                                   /* ours (the echo), or older */
    fprintf(stderr, "cc: t=%.2f s: formation command %d (%s) from the bus adopted\n",
            (double)c->utime * 1e-6, (int)m.seq, SHAPE[m.formation]);
    c->plan.seq = m.seq;
    c->plan.formation = m.formation;
    c->formation_quiet = 1;
}

void cc_formation_step(cc_t *c, double now_s)
{
    double x[SCN_MAX_SLOTS], y[SCN_MAX_SLOTS];
    int valid[SCN_MAX_SLOTS];
    const scn_formation_t *f = &c->scn.formation;
    if (!c->has_plan)
        return;
    for (int i = 0; i < f->n_followers; i++) {
        const cc_robot_t *r = &c->robots[scenario_robot_index(&c->scn, f->follower_id[i])];
        valid[i] = r->have_status;
        x[i] = r->st.x_mm;
        y[i] = r->st.y_mm;
    }
    int changed = f->switch_by_cc && formation_plan_update(&c->plan, x, y, valid);
    if (changed) {
        c->formation_quiet = 0;
        fprintf(stderr, "cc: t=%.2f s: formation %s (command %d)\n", now_s, SHAPE[c->plan.formation],
                (int)c->plan.seq);
    }
    if (c->formation_quiet || (!changed && now_s < c->formation_next_s))
        return;
    ftb_formation_cmd_t m;
    if (formation_plan_command(&c->plan, c->utime, &m) == 0)
        TX_PUBLISH(c->tx, ftb_formation_cmd_t, "FORMATION_CMD", &m);
    c->formation_next_s = now_s + CC_FORMATION_REPEAT_S;
}
