/* cc: the command center ("upper computer" of paper 000), minimal form.
 *
 * Four jobs, one file each, over one state (cc_t):
 *   main.c        the process: the bus, and the wait for each tick
 *   cc_lockstep.c the lockstep participant (common/participant.h): at the
 *                 robots' status rate, works on and acks every tick that is
 *                 a multiple of status_period_ms on SIM_ACK_CC (the
 *                 process and the in-process batch runner, sim/batch, both
 *                 call cc_tick())
 *   cc_input.c    every message from the bus, checked field by field before
 *                 use (cc_on_status, cc_on_camera); a bad one is counted per
 *                 channel (bus.h) and ignored
 *   cc_tasks.c    feeding each robot its task list over TASK_Rnn and
 *                 watching its statuses (silence, refusals, done)
 *   cc_fix.c      camera master mode: POSE_FIX_Rnn from CAMERA_POSES
 *   cc_drill.c    paper 003's Drill: plans and sends every robot's F/L/R/S
 *   cc_display.c  the progress lines
 *   cc_formation.c paper 000's formation decisions (A9) on FORMATION_CMD
 *
 * Memory: cc_t is a plain value of about 1 MB with the scenario inside
 * (SCN_MAX_ROBOTS robots): allocate it statically.
 */
#ifndef CC_H
#define CC_H

#include <lcm/lcm.h>
#include <stdint.h>

#include "channel.h"
#include "formation_plan.h"
#include "griddrill.h"
#include "ftb_robot_status_t.h"
#include "participant.h"
#include "scenario.h"

#define CC_ROBOT_QUEUE_LEN 8   /* the firmware's ROBOT_TASK_QUEUE_LEN */
#define CC_RESEND_PERIODS  3   /* a task still asked for after this many status periods is sent again */
#define CC_SILENT_S        (SCN_SILENCE_LIMIT_MS * 1e-3) /* a robot silent this long [sim s] fails the run */
#define CC_PRINT_EVERY_S   5.0 /* progress period when stdout is not a terminal [sim s] */
#define CC_MIN_QUALITY     0.5 /* camera poses below this are not used */
#define CC_HIST_LEN        32  /* statuses kept per robot (3.2 s at 10 Hz) */
#define CC_CAM_LEN         16  /* camera poses kept per robot (0.5 s at 30 fps) */

typedef struct {
    int64_t utime;
    float x_mm, y_mm, theta_rad;
} cc_est_t;

typedef struct {
    int64_t utime, publish_utime;   /* frame time; time it was published [us] */
    float x_mm, y_mm, theta_rad;
    int8_t has_heading;
    int16_t col, row;
} cc_cam_t;

typedef struct {
    const scn_robot_t *r;
    char ch_task[CHANNEL_LEN];   /* TASK_Rnn */
    char ch_status[CHANNEL_LEN]; /* STATUS_Rnn */
    char ch_fix[CHANNEL_LEN];    /* POSE_FIX_Rnn */
    int have_status;
    ftb_robot_status_t st;       /* newest status from before the current tick */
    int have_pending;
    ftb_robot_status_t pending;  /* newest status received; may be from the current tick */
    double sent_at_s[SCN_MAX_TASKS];   /* < 0: never sent [sim s] */
    int16_t rejected_seen;
    double next_reject_report_s; /* rate limit of the refusal messages [sim s] */
    int silent;
    /* camera master mode */
    cc_est_t hist[CC_HIST_LEN];  /* statuses received, oldest first (ring) */
    int hist_head, hist_n;
    cc_cam_t cam[CC_CAM_LEN];    /* camera poses received, oldest first (ring) */
    int cam_head, cam_n;
    int have_cam;
    cc_cam_t cam_used;           /* newest settled camera pose (display) */
    int64_t last_fix_frame;      /* frame time of the last camera pose used [us] */
    int64_t last_fix_ref;        /* ref_utime of the last fix sent [us] */
    long fixes_sent;
} cc_robot_t;

/* The Drill (scenario drill:, paper 003; cc_drill.c): phases and state. */
enum { CC_DRILL_WAIT = 0, CC_DRILL_PLACE, CC_DRILL_ORIENT, CC_DRILL_PUSH_A, CC_DRILL_PUSH_B, CC_DRILL_DONE,
       CC_DRILL_FAILED };

typedef struct {
    int phase;                   /* CC_DRILL_* */
    griddrill_t d;               /* goal, roles, role cells */
    gridplan_multi_t plan;       /* the timed plan to the role cells (path[i][t], robot index i) */
    int at[GRIDDRILL_ROBOTS];    /* plan step each robot has arrived at (its last F done) */
    int moving_to[GRIDDRILL_ROBOTS];   /* plan step of the F sent last */
    int waiting[GRIDDRILL_ROBOTS];     /* plan step it was last told to wait for (messages) */
    double wait_since_s[GRIDDRILL_ROBOTS];   /* since when it waits for that step [sim s] */
    int64_t idle_since[GRIDDRILL_ROBOTS];   /* status time it was first seen idle; 0 = busy [us] */
    int pushes;                  /* F commands of the current push phase */
    cc_cam_t obj_new, obj_old;   /* the object's two newest camera poses (rectangle marker) */
    int have_obj_new, have_obj_old;
    long commands;               /* F/L/R/S commands sent, all robots */
    long trims;                  /* heading trims (L R pairs), all robots */
    int trims_now[GRIDDRILL_ROBOTS];   /* trims before the robot's next F */
    long fix_mark[GRIDDRILL_ROBOTS];   /* fixes_sent the robot's pose_fixes must reach before it moves again */
    double t_start_s;            /* planned at [sim s] */
    /* cells a busy robot holds beyond its camera cell and back: the cell of
     * its F, the cells its turn sweeps (griddrill_turn_sweep()) */
    gridplan_cell_t claim[GRIDDRILL_ROBOTS][GRIDDRILL_SWEEP_MAX];
    int n_claim[GRIDDRILL_ROBOTS];
    double back_reach_mm, front_reach_mm;   /* the footprint from the axle (scenario_turn_reach()) */
} cc_drill_t;

typedef struct {
    scenario_t scn;
    tx_t *tx;                    /* the bus or one process (transport.h) */
    participant_t part;          /* the lockstep (SIM_TICK in, SIM_ACK_CC out) */
    int64_t utime;               /* the current tick's time [us] */
    cc_robot_t robots[SCN_MAX_ROBOTS];
    int failed;                  /* a robot fell silent: the run fails */
    int drawn;                   /* the progress lines are on the terminal (redraw in place) */
    int has_plan;                /* the scenario has a formation section */
    formation_plan_t plan;       /* its decisions (cc_formation.c) */
    double formation_next_s;     /* when the command in force is sent again [sim s] */
    int formation_quiet;         /* a command from the bus is in force: no repeats */
    int quiet;                   /* --quiet: no progress output */
    cc_drill_t drill;            /* the Drill, if the scenario has one */
    int wall_clock;              /* --wall-clock: real robots, no arena (cc_wall.c) */
    int tty;                     /* stdout is a terminal: progress redrawn in place */
    double print_every_s, next_print_s;   /* progress period and next line [sim s] */
    int done_reported;           /* the all-done line is out */
    int64_t printed_utime;       /* the sim time of the last progress block printed (-1: none) */
} cc_t;

/* Set up c->robots for c->scn (loaded by the caller); no bus. */
void cc_init(cc_t *c);

/* Subscribe the bus handlers (statuses; camera poses in master mode), with
 * queues deep enough for every robot's status of a status period. */
int cc_subscribe(cc_t *c);

/* One checked message from the bus (the subscriptions call these; the fuzz
 * target too). */
void cc_on_status(cc_t *c, const char *channel, const void *data, int len);
void cc_on_camera(cc_t *c, const char *channel, const void *data, int len);
/* TASK_REQUEST (task_request_t): append a checked task to a robot's list. */
void cc_on_task_request(cc_t *c, const char *channel, const void *data, int len);

/* cc_step.c: the work of one tick at c->utime, now_s = c->utime in s:
 * settle statuses, watch, feed tasks, send fixes, then the formation's and
 * the Drill's step. Returns 1 if every robot is done. It sits above the
 * parts below (tasks, fixes, formation, Drill); none of them calls it. */
int cc_step(cc_t *c, double now_s);

/* cc_lockstep.c: the work of the tick participant_tick() holds, and its
 * ack: tick 0 (the start barrier) acks only; later ticks run cc_step(), print
 * the progress and ack with FLAG_FAILED / FLAG_DONE. cc_progress_init()
 * first (stdout a terminal or not); cc_progress_end() at the end. */
void cc_progress_init(cc_t *c);
void cc_tick(cc_t *c);
void cc_progress_end(cc_t *c);

/* cc_tasks.c */
void cc_settle_status(const cc_t *c, cc_robot_t *r);
void cc_watch(cc_t *c, cc_robot_t *r, double now_s);
void cc_feed(cc_t *c, cc_robot_t *r, double now_s);
int cc_robot_done(const cc_robot_t *r);

/* cc_fix.c */
void cc_fix_history_add(cc_robot_t *r, const ftb_robot_status_t *m);
void cc_fix_camera_add(cc_robot_t *r, const cc_cam_t *p);
void cc_send_fix(cc_t *c, cc_robot_t *r);

/* cc_formation.c */
void cc_formation_init(cc_t *c);
void cc_on_formation(cc_t *c, const char *channel, const void *data, int len);
void cc_formation_step(cc_t *c, double now_s);
/* cc_drill.c: the Drill; returns 1 once it is over (done or failed) */
int cc_drill_step(cc_t *c, double now_s);
void cc_drill_object_seen(cc_t *c, const cc_cam_t *p);

/* cc_display.c */
void cc_print_progress(cc_t *c, int tty, double now_s);

/* The command center on the wall clock (cc_wall.c): 0 every robot done, 1 a
 * robot fell silent, 3 LCM failed, 4 stopped by a signal or the scenario's
 * duration_s before that. */
int cc_run_wall(cc_t *c);

#endif
