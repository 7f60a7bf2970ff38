/* cc_fix: camera master mode (scenario camera.master: paper 003's PC as
 * master).
 *
 * The command center keeps, per robot, the camera poses of its marker
 * (robot_id, quality >= CC_MIN_QUALITY) and a short history of the robot's
 * statuses. At each of its ticks, for a robot with a camera frame newer than
 * the last one used, of a time F at or before the robot's latest settled
 * status S (time t_s), it sends POSE_FIX_Rnn with the robot's pose at t_s:
 * camera(F) + (est(t_s) - est(F)), the odometric displacement from F to t_s
 * (est(F) interpolated between the two statuses around F; the heading
 * likewise if the camera saw the heading dot), and ref_utime = t_s: at most
 * one fix per robot per status period, each for a status of its own. The
 * robot adds (fix - its estimate at t_s) to its estimate. A pose message
 * counts from the tick after its publish_utime on (the settle rule of the
 * statuses), so every run sends the same fixes. Without master mode
 * CAMERA_POSES is not subscribed to. */
#include "cc.h"
#include "ftb_pose_fix_t.h"
#include "angle.h"  /* angle_wrap_rad(): the one float angle wrap */

/* Statuses arrive in order; a repeat or an older one is not kept. */
void cc_fix_history_add(cc_robot_t *r, const ftb_robot_status_t *m)
{
    if (r->hist_n && r->hist[(r->hist_head + r->hist_n - 1) % CC_HIST_LEN].utime >= m->utime)
        return;
    if (r->hist_n == CC_HIST_LEN) {
        r->hist_head = (r->hist_head + 1) % CC_HIST_LEN;
        r->hist_n--;
    }
    r->hist[(r->hist_head + r->hist_n++) % CC_HIST_LEN] = (cc_est_t){ m->utime, m->x_mm, m->y_mm, m->theta_rad };
}

void cc_fix_camera_add(cc_robot_t *r, const cc_cam_t *p)
{
    if (r->cam_n == CC_CAM_LEN) {
        r->cam_head = (r->cam_head + 1) % CC_CAM_LEN;
        r->cam_n--;
    }
    r->cam[(r->cam_head + r->cam_n++) % CC_CAM_LEN] = *p;
}

/* The robot's estimate at time t from its settled statuses (before `before`),
 * interpolated between the two around t. 0, or -1 if t is outside them. */
static int estimate_at(const cc_robot_t *r, int64_t t, int64_t before, cc_est_t *e)
{
    for (int i = r->hist_n - 1; i >= 0; i--) {
        const cc_est_t *a = &r->hist[(r->hist_head + i) % CC_HIST_LEN];
        if (a->utime >= before || a->utime > t)
            continue;
        if (a->utime == t) {
            *e = *a;
            return 0;
        }
        if (i == r->hist_n - 1)
            return -1;
        const cc_est_t *b = &r->hist[(r->hist_head + i + 1) % CC_HIST_LEN];
        if (b->utime >= before)
            return -1;
        float f = (float)(t - a->utime) / (float)(b->utime - a->utime);
        *e = (cc_est_t){ t, a->x_mm + f * (b->x_mm - a->x_mm), a->y_mm + f * (b->y_mm - a->y_mm),
                         angle_wrap_rad(a->theta_rad + f * angle_wrap_rad(b->theta_rad - a->theta_rad)) };
        return 0;
    }
    return -1;
}

/* The fix for the robot's latest settled status, if there is a new one. */
void cc_send_fix(cc_t *c, cc_robot_t *r)
{
    int64_t t_s = r->have_status ? r->st.utime : -1;
    const cc_cam_t *best = NULL;
    for (int i = 0; i < r->cam_n; i++) {   /* settled: published before this tick */
        const cc_cam_t *cam = &r->cam[(r->cam_head + i) % CC_CAM_LEN];
        if (cam->publish_utime >= c->utime)
            continue;
        r->cam_used = *cam;
        r->have_cam = 1;
        if (cam->utime <= t_s && cam->utime > r->last_fix_frame)
            best = cam;
    }
    cc_est_t at_f, at_s;
    if (!r->have_status || t_s == r->last_fix_ref || !best || estimate_at(r, best->utime, c->utime, &at_f) ||
        estimate_at(r, t_s, c->utime, &at_s))
        return;
    ftb_pose_fix_t m = {
        .utime = c->utime, .ref_utime = t_s,
        .x_mm = best->x_mm + (at_s.x_mm - at_f.x_mm),
        .y_mm = best->y_mm + (at_s.y_mm - at_f.y_mm),
        .theta_rad = best->has_heading ? angle_wrap_rad(best->theta_rad + angle_wrap_rad(at_s.theta_rad - at_f.theta_rad))
                                       : at_s.theta_rad,
        .has_heading = best->has_heading };
    TX_PUBLISH(c->tx, ftb_pose_fix_t, r->ch_fix, &m);
    r->last_fix_frame = best->utime;
    r->last_fix_ref = t_s;
    r->fixes_sent++;
}
