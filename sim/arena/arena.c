/* arena: the ODE world and the owner of simulated time (lockstep); the
 * work of each tick (arena.h). main.c is the process around it on the bus,
 * sim/batch the runner that steps it with every participant in one process.
 *
 * Per tick k (docs/architecture.md section 4): publish SIM_TICK k with every
 * robot's encoder counters and the ground truth; wait until every
 * participant (each robot, the command center) has answered on
 * SIM_ACK_<name>; apply the robots' motor commands; integrate tick_ms of
 * physics. Ground truth rides in SIM_TICK rather than in a message of its
 * own: a second arena message per tick woke every process again and doubled
 * the time per tick (measured 470 -> 244 us for 3 robots). A participant
 * that does not answer within ack_timeout_s of wall time is named and the
 * run fails. The tick is published again every RETRANSMIT_S while acks are
 * missing, so one lost UDP packet never stalls a run.
 *
 * It is also the robots' radio medium (medium.h: RADIO_Rnn in, deliveries
 * in SIM_TICK.radio[]), holds the scenario's obstacles and pushable objects
 * (true object poses in SIM_TICK.objects[]), checks every ack (acks.h: run
 * id, owner, duties, tick) and records what the truth says (validator.h).
 *
 * At the end it publishes SIM_TICK with tick -1 (participants exit) and
 * writes summary.json. Its keys (tools/launch/run.py and the tests read them;
 * keep them stable):
 *   result        "ok" | "failed" | "interrupted": the verdict. ok only if
 *                 goal tasks: every robot reports all its tasks done
 *                 (STATUS tasks_done), the truth confirms each of them
 *                 when claimed (confirm.h), AND its true end pose is within
 *                 limits.end_error_mm / end_error_deg of the commanded end;
 *                 goal duration: the duration was reached; and in both no
 *                 limit of the scenario is broken (validator.h).
 *   end_reason    what ended the run ("all tasks done" as the command
 *                 center says, "duration reached", "tick N: no ack from
 *                 R03 after 2.0 s", ...), then ": " and the failures
 *   failures      [text, ...] each naming what failed, who and when
 *   stalled       {who, tick} of a participant that stopped acking, or null
 *   goal          "tasks" | "duration"
 *   validator     {robot_robot_contacts, robot_wall_contacts,
 *                 robot_obstacle_contacts, out_of_arena, min_separation_mm,
 *                 min_separation {t_s, a, b, footprint_radius_mm},
 *                 first_contact {t_s, a, b} | null, first_out_of_arena,
 *                 saturation_s (sum over robots)}
 *   radio         {links: [{from, to, delivered, lost}], transmissions} or null
 *   objects       [{name, start_mm: [x, y, theta_deg], end_mm: [...], moved_mm}]
 *   rejected_messages  [{channel, why, count}] of the checks above;
 *                 bad_messages counts them and the undecodable ones
 *   robots        per robot: true_end, commanded_end, end_error_mm/_deg,
 *                 rfid counts, odom_error_mm/_deg, tasks_done/_total,
 *                 tasks_confirmed (goal tasks: those the truth backs, confirm.h),
 *                 rejected, saturation_s
 *   controls      {taken, pauses_ended_silent, pauses_ended_bound, paused_s}:
 *                 SIM_CONTROL obeyed, and pauses the arena ended (control.h)
 *   retransmits   ticks published again because an ack was missing after
 *                 RETRANSMIT_S (0 when no ack is lost)
 *   and scenario, seed, ticks, tick_ms, sim_time_s, wall_time_s,
 *   realtime_factor, startup_s, time_per_tick_us, truth_hash.
 *
 * Exit status: 0 run ok, 1 run failed, 2 bad arguments or scenario,
 * 3 LCM error, 130 interrupted.
 */
#include "arena.h"

#include <math.h>
#include <stdio.h>
#include <errno.h>
#include <stdlib.h>
#include <string.h>

#include "acks.h"
#include "bus_filter.h"
#include "confirm.h"
#include "control.h"
#include "bus.h"
#include "ftb_robot_status_t.h"
#include "ftb_sim_ack_t.h"
#include "ftb_sim_tick_t.h"
#include "ftb_sim_validator_t.h"
#include "medium.h"
#include "physics.h"
#include "rejects.h"
#include "scenario.h"
#include "sensors.h"
#include "walls.h"
#include "validator.h"

/* LCM keeps this many messages per subscription before it drops: room for
 * an ack of every participant (64 robots, one process each) and repeats. */
#define ACK_QUEUE    (4 * ACKS_MAX_PARTS)

typedef struct {                 /* what the arena knows of a robot's own view */
    int have;
    ftb_robot_status_t last;
    double odom_err_mm, odom_err_deg;   /* estimate vs truth at the status time */
} robot_view_t;

typedef struct {
    double sim_s, wall_s, wait_s, physics_s;   /* [s]; wall_s from the end of tick 0 */
    double startup_s;                         /* until every participant acked tick 0 [s] */
    long ticks;
    long retransmits;                         /* ticks published again for want of an ack */
    uint64_t hash;
    const char *result;
    char reason[1024];
    int stalled_tick;                         /* -1: none */
    char stalled_who[256];
    val_failures_t failures;
} run_stats_t;

static struct {
    scenario_t scn;
    phys_world_t *world;
    sens_t sens;               /* sensor readings and faults on top of the physics */
    tx_t *tx;                  /* the bus, or one process (transport.h) */
    int64_t run_id;            /* the run's identity (cli.run_id, FTB_RUN_ID); 0 if none */
    rejects_t rejects;         /* refused bus messages */
    acks_t acks;               /* the lockstep participants */
    medium_t medium;           /* the radio */
    control_t control;         /* pause, resume, speed (SIM_CONTROL) */
    val_t val;                 /* the validator */
    confirm_t confirm;         /* the tasks the truth has carried out */
    robot_view_t views[SCN_MAX_ROBOTS];
    int32_t tick;
    int n_rx;                  /* radio deliveries of the tick being published */
    ftb_sim_radio_rx_t *rx;
    double object_start[SCN_MAX_OBJECTS][3];   /* x, y [mm], theta [rad] */
    run_stats_t st;
    part_t *cc;                /* the command center's ack */
    int32_t period_us;
    long max_ticks;
    int exit_code;
    double wall0, t0;          /* run start (after tick 0), this tick's start [wall s] */
    int16_t duty_l[SCN_MAX_ROBOTS], duty_r[SCN_MAX_ROBOTS];
} A;

/* The validator's counts so far on SIM_VALIDATOR (the viewer's panel). */
static void publish_validator(int64_t utime)
{
    const val_t *v = &A.val;
    ftb_sim_validator_t m = { .utime = utime, .run_id = A.run_id,
        .contacts_recorded = 1, .robot_robot = (int32_t)v->robot_robot,
        .robot_wall = (int32_t)v->robot_wall, .robot_obstacle = (int32_t)v->robot_obstacle,
        .out_of_arena = (int32_t)v->out_of_arena,
        .min_separation_mm = v->min_a >= 0 ? (float)v->min_sep_mm : NAN };
    TX_PUBLISH(A.tx, ftb_sim_validator_t, "SIM_VALIDATOR", &m);
}

static void on_ack(void *user, const char *channel, const void *data, int len)
{
    (void)user;
    acks_take(&A.acks, channel, data, len, A.tick);
}

static void on_radio(void *user, const char *channel, const void *data, int len)
{
    (void)user;
    medium_receive(&A.medium, channel, data, len, A.tick);
}

static void on_control(void *user, const char *channel, const void *data, int len)
{
    (void)user;
    control_take(&A.control, channel, data, len);
}

/* bus_subscribe()'s drops (unsigned, bad signature, replayed, not the owner) into the tally */
static void on_drop(void *user, const char *channel, const char *reason, const char *detail)
{
    rejects_add(user, channel, reason, detail);
}

static void on_status(void *user, const char *channel, const void *data, int len)
{
    (void)user;
    ftb_robot_status_t m;
    char detail[64];
    int nn = -1, used = 0;
    if (ftb_robot_status_t_decode(data, 0, len, &m) < 0) {
        bus_bad_message("arena", channel, len);
        return;
    }
    int idx = scenario_robot_index(&A.scn, m.robot_id);
    snprintf(detail, sizeof detail, "robot_id %d", m.robot_id);
    if (sscanf(channel, "STATUS_R%3d%n", &nn, &used) != 1 || channel[used] || nn != m.robot_id || idx < 0) {
        rejects_add(&A.rejects, channel, "robot_id not the channel's or not in the scenario", detail);
        return;
    }
    /* in the Drill the command center makes up the task lists, and a TASK_REQUEST appends to a
     * robot's list (up to SCN_MAX_TASKS in all): only the scenario's tasks are confirmed (confirm.h) */
    int n_tasks = SCN_MAX_TASKS;
    if (!isfinite(m.x_mm) || !isfinite(m.y_mm) || !isfinite(m.theta_rad) || m.tasks_done < 0 || m.tasks_done > n_tasks) {
        snprintf(detail, sizeof detail, "tasks_done %d of %d", m.tasks_done, n_tasks);
        rejects_add(&A.rejects, channel, "NaN pose or tasks_done out of range", detail);
        return;
    }
    /* The robot computed this status from the encoders of this very tick,
     * i.e. from the physics state that is current now. */
    phys_pose_t t;
    phys_get_pose(A.world, idx, &t);
    robot_view_t *v = &A.views[idx];
    v->have = 1;
    v->last = m;
    confirm_claim(&A.confirm, A.world, idx, m.tasks_done, (double)m.utime * 1e-6);
    v->odom_err_mm = hypot(m.x_mm - t.x_mm, m.y_mm - t.y_mm);
    v->odom_err_deg = fabs(scenario_wrap_rad(m.theta_rad - t.theta_rad)) * 180.0 / M_PI;
}

static uint64_t fnv1a(uint64_t h, const void *data, size_t n)
{
    const unsigned char *p = data;
    for (size_t i = 0; i < n; i++) {
        h ^= p[i];
        h *= 0x100000001b3ULL;
    }
    return h;
}

/* Publish SIM_TICK with sensors and truth; fold the truth into *hash
 * (NULL: a retransmission, already hashed). */
static void publish_tick(int32_t tick, int64_t utime, int32_t period_us, uint64_t *hash)
{
    ftb_sim_robot_sensors_t sensors[SCN_MAX_ROBOTS];
    ftb_truth_pose_t truth[SCN_MAX_ROBOTS];
    static float ranges[SCN_MAX_ROBOTS][SCN_MAX_RANGES];
    for (int i = 0; i < A.scn.n_robots; i++) {
        uint16_t l, r;
        phys_pose_t p;
        const sens_robot_t *sr = &A.sens.robots[i];
        sens_encoders(&A.sens, i, &l, &r);
        if (hash)   /* a retransmission repeats the same readings */
            sens_ranges(&A.sens, A.world, i, ranges[i]);
        phys_get_pose(A.world, i, &p);
        int16_t id = (int16_t)A.scn.robots[i].id;
        sensors[i] = (ftb_sim_robot_sensors_t){
            .robot_id = id, .encoder = { .utime = utime, .left_ticks = l, .right_ticks = r },
            .rfid_tag_id = sr->tag_id, .rfid_read_utime = sr->tag_utime,
            .n_ranges = (int16_t)A.scn.model.n_ranges, .range_mm = ranges[i] };
        truth[i] = (ftb_truth_pose_t){ id, p.x_mm, p.y_mm, p.theta_rad, p.v_mm_s, p.w_rad_s };
        if (hash) {
            double h[3] = { p.x_mm, p.y_mm, p.theta_rad };
            *hash = fnv1a(*hash, h, sizeof h);
        }
    }
    ftb_object_pose_t objects[SCN_MAX_OBJECTS];
    for (int k = 0; k < A.scn.world.n_objects; k++) {
        objects[k].object_id = (int16_t)(k + 1);
        phys_get_object_pose(A.world, k, &objects[k].x_mm, &objects[k].y_mm, &objects[k].theta_rad);
        if (hash) {
            double h[3] = { objects[k].x_mm, objects[k].y_mm, objects[k].theta_rad };
            *hash = fnv1a(*hash, h, sizeof h);
        }
    }
    ftb_sim_tick_t m = { .utime = utime, .run_id = A.run_id, .tick = tick, .period_us = period_us,
                         .n_robots = (int16_t)A.scn.n_robots, .robots = sensors, .truth = truth,
                         .n_radio = (int16_t)(tick >= 0 ? A.n_rx : 0), .radio = A.rx,
                         .n_objects = (int16_t)A.scn.world.n_objects, .objects = objects };
    TX_PUBLISH(A.tx, ftb_sim_tick_t, "SIM_TICK", &m);
}

static void json_string(FILE *f, const char *s)
{
    fputc('"', f);
    for (; *s; s++)
        if (*s == '"' || *s == '\\')
            fprintf(f, "\\%c", *s);
        else if ((unsigned char)*s < 0x20)
            fputc(' ', f);
        else
            fputc(*s, f);
    fputc('"', f);
}

static void robot_end_error(int i, double *err_mm, double *err_deg)
{
    phys_pose_t t;
    double cx, cy, cth;
    phys_get_pose(A.world, i, &t);
    scenario_commanded_end(&A.scn, &A.scn.robots[i], &cx, &cy, &cth);
    *err_mm = hypot(t.x_mm - cx, t.y_mm - cy);
    *err_deg = fabs(scenario_wrap_rad(t.theta_rad - cth)) * 180 / M_PI;
}

/* summary.json is written to path.tmp and renamed over path when whole: a
 * full disk leaves no half file, only the one line saying so. */
static void write_summary_to(FILE *f, const run_stats_t *st);

static void write_summary(const char *path, const run_stats_t *st)
{
    char tmp[4096];
    snprintf(tmp, sizeof tmp, "%s.tmp", path);
    FILE *f = fopen(tmp, "w");
    if (!f) {
        fprintf(stderr, "arena: cannot write %s: %s\n", path, strerror(errno));
        return;
    }
    write_summary_to(f, st);
    int failed = ferror(f) || fflush(f) != 0;
    int err = errno;
    if (fclose(f) != 0 && !failed) {
        failed = 1;
        err = errno;
    }
    if (failed || rename(tmp, path) != 0) {
        fprintf(stderr, "arena: cannot write %s: %s\n", path, strerror(failed ? err : errno));
        remove(tmp);
    }
}

static void write_summary_to(FILE *f, const run_stats_t *st)
{
    double per_tick = st->ticks ? 1e6 / (double)st->ticks : 0;
    fprintf(f, "{\n  \"scenario\": \"%s\",\n  \"result\": \"%s\",\n  \"end_reason\": ", A.scn.name, st->result);
    json_string(f, st->reason);
    fprintf(f, ",\n  \"goal\": \"%s\",\n  \"failures\": [", A.scn.world.goal == SCN_GOAL_DURATION ? "duration" : "tasks");
    for (int k = 0; k < st->failures.n; k++) {
        fprintf(f, "%s", k ? ", " : "");
        json_string(f, st->failures.text[k]);
    }
    fprintf(f, "],\n  \"stalled\": ");
    if (st->stalled_tick >= 0) {
        fprintf(f, "{\"who\": ");
        json_string(f, st->stalled_who);
        fprintf(f, ", \"tick\": %d}", st->stalled_tick);
    } else {
        fprintf(f, "null");
    }
    fprintf(f, ",\n  \"controls\": {\"taken\": %ld, \"pauses_ended_silent\": %ld, \"pauses_ended_bound\": %ld, "
               "\"paused_s\": %.3f}", A.control.taken, A.control.ended_silent, A.control.ended_bound,
            A.control.paused_s);
    fprintf(f, ",\n  \"seed\": %llu,\n  \"ticks\": %ld,\n  \"retransmits\": %ld,\n  \"tick_ms\": %d,\n",
            (unsigned long long)A.scn.seed, st->ticks, st->retransmits, A.scn.tick_ms);
    fprintf(f, "  \"sim_time_s\": %.3f,\n  \"wall_time_s\": %.3f,\n  \"realtime_factor\": %.1f,\n"
               "  \"startup_s\": %.3f,\n",
            st->sim_s, st->wall_s, st->wall_s > 0 ? st->sim_s / st->wall_s : 0.0, st->startup_s);
    fprintf(f, "  \"time_per_tick_us\": {\"publish_and_wait_for_acks\": %.1f, \"physics\": %.1f, "
               "\"other\": %.1f, \"total\": %.1f},\n",
            st->wait_s * per_tick, st->physics_s * per_tick,
            (st->wall_s - st->wait_s - st->physics_s) * per_tick, st->wall_s * per_tick);
    fprintf(f, "  \"truth_hash\": \"%016llx\",\n  \"bad_messages\": %ld,\n  \"rejected_messages\": ",
            (unsigned long long)st->hash, bus_bad_total());
    rejects_write_json(&A.rejects, f);
    fprintf(f, ",\n  \"validator\": ");
    val_write_json(&A.val, f);
    fprintf(f, ",\n  \"radio\": ");
    if (A.scn.radio.enabled) {
        fprintf(f, "{\"transmissions\": %ld, \"in_flight\": %d, \"overflow\": %ld, \"links\": [",
                A.medium.heard, A.medium.n_pending, A.medium.overflow);
        int first = 1;
        for (int a = 0; a < A.scn.n_robots; a++)
            for (int b = 0; b < A.scn.n_robots; b++) {
                int i = A.medium.by_id[a], j = A.medium.by_id[b];
                if (i == j)
                    continue;
                fprintf(f, "%s\n    {\"from\": %d, \"to\": %d, \"delivered\": %ld, \"lost\": %ld}", first ? "" : ",",
                        A.scn.robots[i].id, A.scn.robots[j].id, A.medium.links[i][j].delivered,
                        A.medium.links[i][j].lost);
                first = 0;
            }
        fprintf(f, "]}");
    } else {
        fprintf(f, "null");
    }
    fprintf(f, ",\n  \"objects\": [");
    for (int k = 0; k < A.scn.world.n_objects; k++) {
        double x, y, th;
        const double *s0 = A.object_start[k];
        phys_get_object_pose(A.world, k, &x, &y, &th);
        fprintf(f, "%s\n    {\"name\": \"%s\", \"start_mm\": [%.2f, %.2f, %.3f], \"end_mm\": [%.2f, %.2f, %.3f], "
                   "\"moved_mm\": %.2f}", k ? "," : "", A.scn.world.objects[k].name, s0[0], s0[1],
                s0[2] * 180 / M_PI, x, y, th * 180 / M_PI, hypot(x - s0[0], y - s0[1]));
    }
    fprintf(f, "],\n  \"robots\": [\n");
    for (int i = 0; i < A.scn.n_robots; i++) {
        const scn_robot_t *r = &A.scn.robots[i];
        const robot_view_t *v = &A.views[i];
        phys_pose_t t;
        double cx, cy, cth, err_mm, err_deg;
        phys_get_pose(A.world, i, &t);
        scenario_commanded_end(&A.scn, r, &cx, &cy, &cth);
        robot_end_error(i, &err_mm, &err_deg);
        fprintf(f, "    {\"id\": %d, \"true_end\": [%.2f, %.2f, %.3f], "
                   "\"commanded_end\": [%.2f, %.2f, %.3f], "
                   "\"end_error_mm\": %.2f, \"end_error_deg\": %.3f, \"saturation_s\": %.3f, ",
                r->id, t.x_mm, t.y_mm, t.theta_rad * 180 / M_PI, cx, cy, cth * 180 / M_PI,
                err_mm, err_deg, A.val.saturation_s[i]);
        const sens_robot_t *sr = &A.sens.robots[i];
        fprintf(f, "\"rfid_reads\": %ld, \"rfid_misses\": %ld, \"rfid_false_reads\": %ld, ",
                sr->reads, sr->misses, sr->false_reads);
        if (A.confirm.enabled)
            fprintf(f, "\"tasks_confirmed\": %d, ", confirm_count(&A.confirm, i));
        if (v->have)
            fprintf(f, "\"odom_error_mm\": %.2f, \"odom_error_deg\": %.3f, "
                       "\"tasks_done\": %d, \"tasks_total\": %d, \"rejected\": %d}",
                    v->odom_err_mm, v->odom_err_deg, v->last.tasks_done, r->n_tasks,
                    v->last.rejected);
        else
            fprintf(f, "\"odom_error_mm\": null, \"odom_error_deg\": null, "
                       "\"tasks_done\": 0, \"tasks_total\": %d, \"rejected\": 0}", r->n_tasks);
        fprintf(f, "%s\n", i + 1 < A.scn.n_robots ? "," : "");
    }
    fprintf(f, "  ]\n}\n");
}

/* The honest verdict (see the header comment): failures into st. */
static void judge(run_stats_t *st, int reached_duration)
{
    const scn_limits_t *lim = &A.scn.world.limits;
    if (A.scn.world.goal == SCN_GOAL_DURATION) {
        if (!reached_duration && !strcmp(st->result, "ok"))
            val_fail(&st->failures, "goal duration: ended at %.2f s of %.2f s", st->sim_s, A.scn.duration_s);
    } else if (A.scn.drill.enabled) {   /* the command center plans the tasks: judge the object */
        val_check_drill(&A.val, A.world, &st->failures);
    } else {
        for (int i = 0; i < A.scn.n_robots; i++) {
            const scn_robot_t *r = &A.scn.robots[i];
            const robot_view_t *v = &A.views[i];
            int done = v->have ? (v->last.tasks_done < r->n_tasks ? v->last.tasks_done : r->n_tasks) : 0;
            double err_mm, err_deg;
            robot_end_error(i, &err_mm, &err_deg);
            if (done < r->n_tasks)
                val_fail(&st->failures, "R%02d reports %d/%d tasks done at %.2f s", r->id, done, r->n_tasks,
                         v->have ? (double)v->last.utime * 1e-6 : 0.0);
            else if (err_mm > lim->end_error_mm || err_deg > lim->end_error_deg)
                val_fail(&st->failures, "R%02d reports %d/%d tasks done but its true end is %.1f mm, %.2f deg "
                         "from the commanded end (limits %g mm, %g deg)", r->id, done, r->n_tasks, err_mm,
                         err_deg, lim->end_error_mm, lim->end_error_deg);
        }
    }
    if (A.scn.world.goal == SCN_GOAL_TASKS)
        confirm_check(&A.confirm, &st->failures);   /* ok needs every task confirmed by the truth */
    val_check_limits(&A.val, &st->failures);
    if (st->failures.n && !strcmp(st->result, "ok"))
        st->result = "failed";
    for (int k = 0; k < st->failures.n; k++) {
        size_t n = strlen(st->reason);
        snprintf(st->reason + n, sizeof st->reason - n, "%s%s", k ? "; " : ": ", st->failures.text[k]);
    }
}

static int setup_world(void)
{
    const scn_robot_model_t *m = &A.scn.model;
    phys_robot_cfg_t cfg[SCN_MAX_ROBOTS];
    phys_pose_t start[SCN_MAX_ROBOTS];
    for (int i = 0; i < A.scn.n_robots; i++) {
        cfg[i] = (phys_robot_cfg_t){ m->wheel_radius_mm, m->wheel_base_mm, m->wheel_width_mm,
                                     m->chassis_length_mm, m->chassis_width_mm,
                                     m->chassis_height_mm, m->mass_kg, m->no_load_speed_mm_s,
                                     m->stall_torque_mNm, m->wheel_mu, (uint16_t)m->ticks_per_rev };
        start[i] = (phys_pose_t){ A.scn.robots[i].x_mm, A.scn.robots[i].y_mm,
                                  A.scn.robots[i].theta_rad, 0, 0 };
    }
    phys_arena_cfg_t arena = { A.scn.x_min_mm, A.scn.x_max_mm, A.scn.y_min_mm, A.scn.y_max_mm,
                               A.scn.walls, WALLS_HEIGHT_MM, WALLS_THICKNESS_MM, A.scn.substep_ms * 1e-3, A.scn.physics_kinematic,
                               PHYS_SPACE_AUTO };
    if (A.scn.physics_kinematic)
        arena.substep_s = A.scn.physics_step_ms * 1e-3;
    char err[256];
    A.world = phys_create(&arena, A.scn.n_robots, cfg, start, err, sizeof err);
    if (!A.world) {
        fprintf(stderr, "arena: %s: %s\n", A.scn.file, err);
        return -1;
    }
    const scn_world_t *w = &A.scn.world;
    for (int k = 0; k < w->n_obstacles; k++) {
        const scn_obstacle_t *o = &w->obstacles[k];
        phys_obstacle_cfg_t c = { o->kind == SCN_OBST_CYLINDER ? PHYS_SHAPE_CYLINDER : PHYS_SHAPE_BOX,
                                  o->x_mm, o->y_mm, o->theta_rad, o->length_mm, o->width_mm, o->radius_mm,
                                  o->height_mm, o->kind == SCN_OBST_WALL };
        if (phys_add_obstacle(A.world, &c) < 0) {
            fprintf(stderr, "arena: %s: obstacles[%d]: ODE refused it\n", A.scn.file, k);
            return -1;
        }
    }
    for (int k = 0; k < w->n_objects; k++) {
        const scn_object_t *o = &w->objects[k];
        phys_object_cfg_t c = { o->length_mm, o->width_mm, o->height_mm, o->x_mm, o->y_mm, o->theta_rad,
                                o->mass_kg, o->floor_mu };
        if (phys_add_object(A.world, &c) < 0) {
            fprintf(stderr, "arena: %s: objects[%d]: ODE refused it\n", A.scn.file, k);
            return -1;
        }
        A.object_start[k][0] = o->x_mm;
        A.object_start[k][1] = o->y_mm;
        A.object_start[k][2] = o->theta_rad;
    }
    return 0;
}

int arena_init(const scenario_t *scn, int64_t run_id, const char *ack_owners, double speed, tx_t *tx)
{
    A.scn = *scn;
    A.run_id = run_id;
    A.tx = tx;
    if (setup_world())
        return 2;
    const char *threads = getenv("FTB_ODE_THREADS");   /* opt-in: docs/scale.md */
    if (threads && atoi(threads) > 1 && phys_set_threads(A.world, atoi(threads)))
        fprintf(stderr, "arena: FTB_ODE_THREADS=%s: ODE steps on one thread\n", threads);
    sens_init(&A.sens, &A.scn, A.world);
    rejects_init(&A.rejects, "arena");
    char err[256];
    if (acks_init(&A.acks, &A.scn, A.run_id, ack_owners, &A.rejects, err, sizeof err)) {
        fprintf(stderr, "arena: %s\n", err);
        return 2;
    }
    medium_init(&A.medium, &A.scn, &A.rejects);
    val_init(&A.val, &A.scn, A.world);
    confirm_init(&A.confirm, &A.scn, A.world);
    A.cc = acks_part(&A.acks, "CC");
    bus_set_drop_hook(on_drop, &A.rejects);
    if (tx_subscribe(tx, "SIM_ACK_.*", on_ack, NULL, ACK_QUEUE) ||
        tx_subscribe(tx, "STATUS_R.*", on_status, NULL, ACK_QUEUE) ||
        tx_subscribe(tx, "RADIO_R.*", on_radio, NULL, MEDIUM_MAX_PER_TICK) ||
        tx_subscribe(tx, "SIM_CONTROL", on_control, NULL, 0))
        return 3;
    control_init(&A.control, A.run_id, speed, A.scn.pause_max_s, &A.rejects);
    A.period_us = A.scn.tick_ms * 1000;
    A.max_ticks = (long)ceil(A.scn.duration_s * 1000.0 / A.scn.tick_ms - 1e-9);
    A.st = (run_stats_t){ .hash = 0xcbf29ce484222325ULL, .result = "ok", .stalled_tick = -1 };
    snprintf(A.st.reason, sizeof A.st.reason, "duration reached");
    A.exit_code = 0;
    A.tick = 0;
    A.wall0 = bus_wall_s();
    return 0;
}

const scenario_t *arena_scenario(void) { return &A.scn; }
int32_t arena_tick(void) { return A.tick; }
double arena_sim_s(void) { return A.st.sim_s; }
control_t *arena_control(void) { return &A.control; }

int arena_begin_tick(void)
{
    if (A.tick >= A.max_ticks)
        return 1;
    int64_t utime = (int64_t)A.tick * A.period_us;
    A.t0 = bus_wall_s();
    A.n_rx = medium_deliveries(&A.medium, A.tick, &A.rx);
    tx_set_utime(A.tx, utime);
    publish_tick(A.tick, utime, A.period_us, &A.st.hash);
    return 0;
}

void arena_republish(void)
{
    publish_tick(A.tick, (int64_t)A.tick * A.period_us, A.period_us, NULL);
    A.st.retransmits++;
}

/* While paused: the tick last worked on, said again (participants answer a
 * repeat with their stored ack), so none of them takes the pause for a
 * dead arena. */
void arena_hold_repeat(void *user)
{
    (void)user;
    publish_tick(A.tick - 1, (int64_t)(A.tick - 1) * A.period_us, A.period_us, NULL);
}

int arena_acks_in(char *missing, size_t n) { return acks_all_in(&A.acks, A.tick, missing, n); }

void arena_stalled(const char *missing, double waited_s)
{
    fprintf(stderr, "arena: tick %d: no ack from %s after %.1f s\n", (int)A.tick, missing, waited_s);
    A.st.result = "failed";
    snprintf(A.st.reason, sizeof A.st.reason, "tick %d: no ack from %s after %.1f s", (int)A.tick, missing,
             waited_s);
    A.st.stalled_tick = (int)A.tick;
    snprintf(A.st.stalled_who, sizeof A.st.stalled_who, "%s", missing);
    A.exit_code = 1;
}

void arena_failed(const char *reason)
{
    fprintf(stderr, "arena: tick %d: %s\n", (int)A.tick, reason);
    A.st.result = "failed";
    snprintf(A.st.reason, sizeof A.st.reason, "tick %d: %s", (int)A.tick, reason);
    A.exit_code = 1;
}

int arena_end_tick(void)
{
    run_stats_t *st = &A.st;
    int64_t utime = (int64_t)A.tick * A.period_us;
    double t0 = A.t0, t1 = bus_wall_s();
    if (A.tick == 0) {   /* tick 0 waited for the processes to start: not run time */
        st->startup_s = t1 - t0;
        A.wall0 = t0 = t1;
        control_anchor(&A.control, 0.0);
    }
    medium_close_tick(&A.medium, A.tick, A.world);   /* send time: the state of this tick */
    for (int i = 0; i < A.scn.n_robots; i++) {
        const part_t *p = &A.acks.parts[i];
        A.duty_l[i] = p->duty_l;
        A.duty_r[i] = p->duty_r;
        phys_set_duty(A.world, i, p->duty_l / 1000.0, p->duty_r / 1000.0);
    }
    phys_advance(A.world, A.scn.tick_ms * 1e-3);
    sens_after_physics(&A.sens, A.world, utime, A.period_us);
    double t2 = bus_wall_s();
    st->wait_s += t1 - t0;
    st->physics_s += t2 - t1;
    st->ticks++;
    st->sim_s = (double)(A.tick + 1) * A.scn.tick_ms * 1e-3;
    val_after_tick(&A.val, A.world, st->sim_s, A.scn.tick_ms * 1e-3, A.duty_l, A.duty_r);
    confirm_after_tick(&A.confirm, A.world);
    if ((A.tick + 1) % (1000 / A.scn.tick_ms) == 0) {
        tx_set_utime(A.tx, utime + A.period_us);
        publish_validator(utime + A.period_us);
    }
    int32_t tick = A.tick++;
    int8_t flags = A.cc->flags;
    if (flags & FTB_SIM_ACK_T_FLAG_FAILED) {
        st->result = "failed";
        snprintf(st->reason, sizeof st->reason, "the command center reported a failure at tick %d", (int)tick);
        A.exit_code = 1;
        return 1;
    }
    /* The command center's word ends a tasks run; the verdict checks it. */
    if ((flags & FTB_SIM_ACK_T_FLAG_DONE) && A.scn.world.goal == SCN_GOAL_TASKS) {
        snprintf(st->reason, sizeof st->reason, "all tasks done");
        return 1;
    }
    return 0;
}

int arena_finish(int interrupted, const char *summary, int quiet)
{
    run_stats_t *st = &A.st;
    int reached_duration = st->ticks >= A.max_ticks;
    int64_t end_utime = (int64_t)st->ticks * A.period_us;
    tx_set_utime(A.tx, end_utime);
    publish_validator(end_utime);
    if (interrupted) {
        st->result = "interrupted";
        snprintf(st->reason, sizeof st->reason, "interrupted");
        A.exit_code = 130;
    }
    st->wall_s = bus_wall_s() - A.wall0 - A.control.paused_s;   /* a pause is not run time */
    A.n_rx = 0;
    publish_tick(-1, end_utime, A.period_us, &st->hash);
    if (tx_lcm_of(A.tx))
        for (int i = 0; i < 2; i++)   /* the end, said again in case a packet is lost */
            publish_tick(-1, end_utime, A.period_us, NULL);
    if (!interrupted)
        judge(st, reached_duration);
    if (A.exit_code == 0 && strcmp(st->result, "ok"))
        A.exit_code = 1;
    if (summary)
        write_summary(summary, st);
    if (!quiet || A.exit_code)
        fprintf(stderr, "arena: %s: %s after %ld ticks (%.2f s simulated in %.2f s, %.0fx real time)\n",
                st->result, st->reason, st->ticks, st->sim_s, st->wall_s,
                st->wall_s > 0 ? st->sim_s / st->wall_s : 0);
    phys_destroy(A.world);
    A.world = NULL;
    return A.exit_code;
}
