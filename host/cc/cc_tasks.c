/* cc_tasks: feeding each robot its task list and watching its statuses.
 *
 * Tasks go out over TASK_Rnn, flow-controlled by the robot's own status: the
 * command center sends only the tasks the robot says it can take (from
 * status.next_task_seq, as many as its queue has room for) and sends a task
 * again if the status still asks for it after CC_RESEND_PERIODS status
 * periods, so lost messages are repaired and none is duplicated. A robot
 * silent for CC_SILENT_S of simulated time is named and fails the run; a
 * refused task is reported with the robot's error code. */
#include <math.h>
#include <stdio.h>

#include "cc.h"
#include "ftb_task_t.h"

void cc_init(cc_t *c)
{
    for (int i = 0; i < c->scn.n_robots; i++) {
        cc_robot_t *r = &c->robots[i];
        r->r = &c->scn.robots[i];
        channel_robot(r->ch_task, sizeof r->ch_task, "TASK_", r->r->id);
        channel_robot(r->ch_status, sizeof r->ch_status, "STATUS_", r->r->id);
        channel_robot(r->ch_fix, sizeof r->ch_fix, "POSE_FIX_", r->r->id);
        for (int k = 0; k < SCN_MAX_TASKS; k++)
            r->sent_at_s[k] = -1;
        r->last_fix_frame = r->last_fix_ref = -1;
    }
    cc_formation_init(c);
}

/* Robots answer tick k in parallel with us, so a status sent during tick k
 * may or may not have arrived yet when we handle k. To act the same way on
 * every run, tick k sees only statuses from before k (all of which are
 * queued here before the arena sends k). */
void cc_settle_status(const cc_t *c, cc_robot_t *r)
{
    if (r->have_pending && r->pending.utime < c->utime) {
        r->st = r->pending;
        r->have_status = 1;
        r->have_pending = 0;
    }
}

void cc_watch(cc_t *c, cc_robot_t *r, double now_s)
{
    double since = r->have_status ? now_s - (double)r->st.utime * 1e-6 : now_s;
    if (!r->silent && since > CC_SILENT_S) {
        fprintf(stderr, "cc: robot R%02d stopped reporting: no %s for %.1f s (t=%.2f s)\n",
                r->r->id, r->ch_status, since, now_s);
        r->silent = 1;
        c->failed = 1;
    }
    /* at most one line a second per robot */
    if (r->have_status && r->st.rejected != r->rejected_seen && now_s >= r->next_reject_report_s) {
        fprintf(stderr, "cc: robot R%02d refused a task (error %d, %d refused so far)\n",
                r->r->id, r->st.last_error, r->st.rejected);
        r->rejected_seen = r->st.rejected;
        r->next_reject_report_s = now_s + 1.0;
    }
}

static void send_task(cc_t *c, cc_robot_t *r, int seq, double now_s)
{
    const scn_task_t *t = &r->r->tasks[seq];
    double arg = t->kind == SCN_TASK_ROTATE ? t->value * 1000.0 : t->value;   /* rad -> mrad */
    ftb_task_t m = { .utime = c->utime, .seq = (int16_t)seq, .kind = (int8_t)t->kind,
                     .arg = (int32_t)lround(arg), .speed_mm_s = (int16_t)lround(t->speed_mm_s) };
    TX_PUBLISH(c->tx, ftb_task_t, r->ch_task, &m);
    r->sent_at_s[seq] = now_s;
}

/* Send what the robot's last status asks for. next_task_seq and queued were
 * checked against the task list and the queue length in cc_input.c. */
void cc_feed(cc_t *c, cc_robot_t *r, double now_s)
{
    if (!r->have_status)
        return;
    int next = r->st.next_task_seq;
    int room = CC_ROBOT_QUEUE_LEN - r->st.queued;
    double resend_s = CC_RESEND_PERIODS * c->scn.status_period_ms * 1e-3;
    for (int seq = next; seq < r->r->n_tasks && seq < next + room; seq++)
        if (r->sent_at_s[seq] < 0 || now_s - r->sent_at_s[seq] > resend_s)
            send_task(c, r, seq, now_s);
}

int cc_robot_done(const cc_robot_t *r)
{
    return r->have_status && r->st.tasks_done >= r->r->n_tasks && r->st.active_kind == 0;
}
