/* cc_input: every message the command center takes from the bus, checked
 * before any field is used. A message that does not decode or fails a check
 * is counted on its channel and reported rate-limited (bus.h), and ignored:
 * nothing from the bus indexes an array or reaches a robot unchecked. */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "bus.h"
#include "cc.h"
#include "ftb_camera_poses_t.h"
#include "ftb_task_request_t.h"
#include "ftb_task_t.h"
#include "msg_robot_status_lcm.h"   /* generated (proto/msggen.py): the field checks */

#define CC_MAX_COORD_MM 1e6   /* |x|, |y| beyond this (1 km) is no pose of ours */
#define CC_ANGLE_SLACK  1e-3  /* theta may exceed pi by float rounding [rad] */

static int angle_ok(float a) { return fabsf(a) <= (float)(M_PI + CC_ANGLE_SLACK); }
static int coord_ok(float v) { return isfinite(v) && fabsf(v) <= CC_MAX_COORD_MM; }

/* Why m cannot be robot r's status, or NULL. why: room for the reason. */
static const char *status_problem(const cc_t *c, const char *channel, const ftb_robot_status_t *m,
                                  char *why, size_t n)
{
    int idx = scenario_robot_index(&c->scn, m->robot_id);
    int n_tasks = idx >= 0 ? c->scn.robots[idx].n_tasks : 0;
    int bad = msg_robot_status_check_lcm(m);   /* the type's: id, finite pose and speeds, duties */
    if (idx < 0)
        snprintf(why, n, "robot_id %d is not a robot of the scenario", m->robot_id);
    else if (strcmp(channel, c->robots[idx].ch_status))
        snprintf(why, n, "robot_id %d on another robot's channel (want %s)", m->robot_id,
                 c->robots[idx].ch_status);
    else if (bad)
        snprintf(why, n, "%s", msg_robot_status_why(bad));
    else if (!coord_ok(m->x_mm) || !coord_ok(m->y_mm) || !angle_ok(m->theta_rad))
        snprintf(why, n, "pose x %g y %g mm theta %g rad out of range", m->x_mm, m->y_mm, m->theta_rad);
    else if (m->utime < 0 || m->utime > c->part.latest_utime)
        snprintf(why, n, "utime %lld us is not a time of this run (newest tick %lld us)",
                 (long long)m->utime, (long long)c->part.latest_utime);
    else if (m->next_task_seq < 0 || m->next_task_seq > n_tasks)
        snprintf(why, n, "next_task_seq %d out of [0, %d]", m->next_task_seq, n_tasks);
    else if (m->tasks_done < 0 || m->tasks_done > m->next_task_seq)
        snprintf(why, n, "tasks_done %d out of [0, next_task_seq %d]", m->tasks_done, m->next_task_seq);
    else if (m->queued < 0 || m->queued > CC_ROBOT_QUEUE_LEN)
        snprintf(why, n, "queued %d out of [0, %d]", m->queued, CC_ROBOT_QUEUE_LEN);
    else if (m->active_kind < 0 || m->active_kind > FTB_TASK_T_KIND_GRID)
        snprintf(why, n, "active_kind %d is no task kind", m->active_kind);
    else if (m->rejected < 0)
        snprintf(why, n, "rejected %d is negative", m->rejected);
    else
        return NULL;
    return why;
}

void cc_on_status(cc_t *c, const char *channel, const void *data, int len)
{
    ftb_robot_status_t m;
    if (ftb_robot_status_t_decode(data, 0, len, &m) < 0) {
        bus_bad_message("cc", channel, len);
        return;
    }
    if (c->wall_clock)   /* a real robot's clock is its own: the period it was heard in */
        m.utime = c->part.latest_utime;
    char why[160];
    if (status_problem(c, channel, &m, why, sizeof why)) {
        bus_reject("cc", channel, why);
        return;
    }
    cc_robot_t *r = &c->robots[scenario_robot_index(&c->scn, m.robot_id)];
    if (r->have_pending && m.utime < r->pending.utime) {
        bus_reject("cc", channel, "utime older than the robot's last status");
        return;
    }
    if (r->have_pending && r->pending.utime < m.utime) {
        r->st = r->pending;
        r->have_status = 1;
    }
    r->pending = m;
    r->have_pending = 1;
    if (c->scn.camera.master)
        cc_fix_history_add(r, &m);
}

/* Why camera pose p of frame m cannot be used, or NULL; *skip = 1 for a pose
 * that is fine but not ours to use (no robot, low quality). */
static const char *pose_problem(const cc_t *c, const ftb_camera_poses_t *m, const ftb_camera_pose_t *p,
                                int *skip, char *why, size_t n)
{
    *skip = 0;
    if (!isfinite(p->x_mm) || !isfinite(p->y_mm) || !isfinite(p->theta_rad) || !isfinite(p->quality))
        snprintf(why, n, "pose of robot_id %d has a NaN or infinite field", p->robot_id);
    else if (!coord_ok(p->x_mm) || !coord_ok(p->y_mm) || (p->has_heading && !angle_ok(p->theta_rad)))
        snprintf(why, n, "pose x %g y %g mm theta %g rad out of range", p->x_mm, p->y_mm, p->theta_rad);
    else if (p->quality < 0 || p->quality > 1)
        snprintf(why, n, "quality %g out of [0, 1]", p->quality);
    else if (p->has_heading != 0 && p->has_heading != 1)
        snprintf(why, n, "has_heading %d is not 0 or 1", p->has_heading);
    else if (p->col < -1 || p->row < -1)
        snprintf(why, n, "cell (%d, %d) below -1", p->col, p->row);
    else if (p->robot_id != 0 && scenario_robot_index(&c->scn, p->robot_id) < 0)
        snprintf(why, n, "robot_id %d is not a robot of the scenario", p->robot_id);
    else {
        *skip = p->robot_id == 0 || p->quality < CC_MIN_QUALITY;
        (void)m;
        return NULL;
    }
    return why;
}

void cc_on_camera(cc_t *c, const char *channel, const void *data, int len)
{
    ftb_camera_poses_t m;
    if (ftb_camera_poses_t_decode(data, 0, len, &m) < 0) {
        bus_bad_message("cc", channel, len);
        return;
    }
    char why[160] = "";
    if (m.utime < 0 || m.publish_utime < m.utime || m.publish_utime > c->part.latest_utime)
        snprintf(why, sizeof why, "frame utime %lld, publish_utime %lld us are not times of this run "
                 "(newest tick %lld us)", (long long)m.utime, (long long)m.publish_utime,
                 (long long)c->part.latest_utime);
    for (int i = 0; i < m.n_poses && !why[0]; i++) {
        int skip;
        pose_problem(c, &m, &m.poses[i], &skip, why, sizeof why);
    }
    if (why[0]) {          /* a frame with one bad pose is not trusted at all */
        bus_reject("cc", channel, why);
        ftb_camera_poses_t_decode_cleanup(&m);
        return;
    }
    for (int i = 0; i < m.n_poses; i++) {
        const ftb_camera_pose_t *p = &m.poses[i];
        int skip;
        pose_problem(c, &m, p, &skip, why, sizeof why);
        if (p->robot_id == 0 && p->shape == FTB_CAMERA_POSE_T_SHAPE_RECTANGLE && p->quality >= CC_MIN_QUALITY)
            cc_drill_object_seen(c, &(cc_cam_t){ m.utime, m.publish_utime, p->x_mm, p->y_mm, p->theta_rad,
                                                  p->has_heading, p->col, p->row });
        if (skip)
            continue;
        cc_fix_camera_add(&c->robots[scenario_robot_index(&c->scn, p->robot_id)], &(cc_cam_t){
            m.utime, m.publish_utime, p->x_mm, p->y_mm, p->theta_rad, p->has_heading, p->col, p->row });
    }
    ftb_camera_poses_t_decode_cleanup(&m);
}

/* The kinds a request may ask for, with the scenario loader's key and limits. */
typedef struct {
    int8_t kind;          /* task_t.KIND_* */
    const char *key;      /* as in a scenario's task list (value in its unit) */
    double lo, hi;
} request_kind_t;
static const request_kind_t REQUEST_KINDS[] = {
    { FTB_TASK_T_KIND_STRAIGHT, "straight_mm", -SCN_STRAIGHT_MAX_MM, SCN_STRAIGHT_MAX_MM },
    { FTB_TASK_T_KIND_ROTATE, "rotate_deg", -SCN_ROTATE_MAX_DEG, SCN_ROTATE_MAX_DEG },
    { FTB_TASK_T_KIND_STOP, "stop_ms", 0, SCN_STOP_MAX_MS },
};

static const request_kind_t *request_kind(int8_t kind)
{
    for (size_t i = 0; i < sizeof REQUEST_KINDS / sizeof REQUEST_KINDS[0]; i++)
        if (REQUEST_KINDS[i].kind == kind)
            return &REQUEST_KINDS[i];
    return NULL;
}

/* Why request m cannot be appended, or NULL. */
static const char *request_problem(const cc_t *c, const ftb_task_request_t *m, char *why, size_t n)
{
    int idx = scenario_robot_index(&c->scn, m->robot_id);
    const request_kind_t *k = request_kind(m->kind);
    if (m->run_id != c->part.cfg.run_id)
        snprintf(why, n, "run_id %lld is not this run's", (long long)m->run_id);
    else if (c->scn.drill.enabled)
        snprintf(why, n, "the Drill plans every task of this run: a request would break its plan");
    else if (idx < 0)
        snprintf(why, n, "robot_id %d is not a robot of the scenario", m->robot_id);
    else if (!k)
        snprintf(why, n, "kind %d is not straight (%d), rotate (%d) or stop (%d)", m->kind,
                 FTB_TASK_T_KIND_STRAIGHT, FTB_TASK_T_KIND_ROTATE, FTB_TASK_T_KIND_STOP);
    else if (!isfinite(m->value) || m->value < k->lo || m->value > k->hi)
        snprintf(why, n, "value %g out of [%g, %g] (%s)", m->value, k->lo, k->hi, k->key);
    else if (!isfinite(m->speed_mm_s) || m->speed_mm_s < 0 || m->speed_mm_s > SCN_SPEED_MAX_MM_S)
        snprintf(why, n, "speed_mm_s %g out of [0, %d]", m->speed_mm_s, SCN_SPEED_MAX_MM_S);
    else if (m->speed_mm_s > c->scn.model.no_load_speed_mm_s)
        snprintf(why, n, "speed_mm_s %g exceeds the robot's no_load_speed_mm_s %g", m->speed_mm_s,
                 c->scn.model.no_load_speed_mm_s);
    else if (c->scn.robots[idx].n_tasks >= SCN_MAX_TASKS)
        snprintf(why, n, "robot R%02d already has %d tasks, the limit", m->robot_id, SCN_MAX_TASKS);
    else
        return NULL;
    return why;
}

void cc_on_task_request(cc_t *c, const char *channel, const void *data, int len)
{
    ftb_task_request_t m;
    if (ftb_task_request_t_decode(data, 0, len, &m) < 0) {
        bus_bad_message("cc", channel, len);
        return;
    }
    char why[160];
    if (request_problem(c, &m, why, sizeof why)) {
        bus_reject("cc", channel, why);
        return;
    }
    scn_robot_t *r = &c->scn.robots[scenario_robot_index(&c->scn, m.robot_id)];
    r->tasks[r->n_tasks++] = (scn_task_t){ (scn_task_kind_t)m.kind,
        m.kind == FTB_TASK_T_KIND_ROTATE ? m.value * M_PI / 180.0 : m.value, m.speed_mm_s };
    if (!c->quiet)
        printf("cc: task %d appended for R%02d on request (%s %g)\n", r->n_tasks - 1, m.robot_id,
               request_kind(m.kind)->key, m.value);
}

static void on_request_msg(void *user, const char *channel, const void *data, int len)
{
    cc_on_task_request(user, channel, data, len);
}

static void on_status_msg(void *user, const char *channel, const void *data, int len)
{
    cc_on_status(user, channel, data, len);
}

static void on_camera_msg(void *user, const char *channel, const void *data, int len)
{
    cc_on_camera(user, channel, data, len);
}

static void on_formation_msg(void *user, const char *channel, const void *data, int len)
{
    cc_on_formation(user, channel, data, len);
}

int cc_subscribe(cc_t *c)
{
    /* Every robot sends a status per status period, all within one tick: the
     * queue (LCM's default is 30) must hold them all, with room for repeats. */
    if (tx_subscribe(c->tx, "STATUS_R.*", on_status_msg, c, 4 * SCN_MAX_ROBOTS + 30))
        return -1;
    if (c->scn.camera.enabled && c->scn.camera.master && tx_subscribe(c->tx, "CAMERA_POSES", on_camera_msg, c, 0))
        return -1;
    if (c->has_plan && tx_subscribe(c->tx, "FORMATION_CMD", on_formation_msg, c, 0))
        return -1;
    if (tx_subscribe(c->tx, "TASK_REQUEST", on_request_msg, c, 0))
        return -1;
    return 0;
}
