/* robot: the whole robot logic behind one call, robot_step().
 *
 * Functional core, imperative shell: the port reads its HAL into a
 * robot_input_t, calls robot_step(), and writes robot_output_t to its HAL.
 * robot_step() never touches hardware, so a unit test is inputs and outputs.
 * All state lives in the caller-allocated robot_t; the configuration
 * (robot_cfg_t) is constant and may live in flash.
 *
 * Tasks (straight / rotate / stop / grid command) arrive numbered 0,1,2,...;
 * the robot accepts only task seq == next_task_seq (so lost or repeated
 * radio messages are harmless), queues up to ROBOT_TASK_QUEUE_LEN of them,
 * and runs them in order with the motion primitives of motion.h. A grid
 * command (paper 003) that would leave the grid is refused with ERR_RANGE.
 *
 * Each step (docs/algorithms.md A10, step 3): odometry; if the RFID reader read a
 * known tag, the position estimate is reset to it (A2: heading kept); the
 * coordination trigger (A6) reports "10 cm travelled" and "tag read" events
 * in robot_output_t.coord_events for the coordination layer above.
 */
#ifndef ROBOT_H
#define ROBOT_H

#include <stdint.h>
#include "behav.h"
#include "coord.h"
#include "grid.h"
#include "headfix.h"
#include "lf.h"
#include "lfdok.h"
#include "lfwedge.h"
#include "motion.h"
#include "neigh.h"
#include "odom.h"
#include "roles.h"
#include "robot002.h"
#include "robot_profile.h"
#include "speedctl.h"
#include "tagmap.h"
#include "trigger.h"

/* Queue of tasks not yet started. RAM cost: 8 bytes per entry. */
#define ROBOT_TASK_QUEUE_LEN 8

/* Task kinds: the values of task_t.KIND_* in lcmtypes/task_t.lcm (the one
 * place the firmware names them; host/ and common/ use the generated
 * FTB_TASK_T_KIND_*, the same numbers). */
#define ROBOT_TASK_STRAIGHT 1
#define ROBOT_TASK_ROTATE   2
#define ROBOT_TASK_STOP     3
#define ROBOT_TASK_GRID     4   /* arg: 'F', 'L', 'R' or 'S' (grid.h) */

typedef struct {
    int16_t seq;          /* task number, from 0 */
    int8_t  kind;         /* ROBOT_TASK_* */
    int32_t arg;          /* STRAIGHT [mm], ROTATE [mrad] (+ = CCW), STOP [ms], GRID letter */
    int16_t speed_mm_s;   /* cruise wheel speed [mm/s], 0 = cfg default */
} robot_task_t;

/* Range sensors a robot_input_t carries (robot_model.range_sensors; the
 * scenario allows 8). RAM: 2 B each in robot_t and in robot_input_t. The
 * AVR build, which has none, sets 1 (mk/avr.mk). */
#ifndef ROBOT_MAX_RANGES
#define ROBOT_MAX_RANGES 8
#endif
#define ROBOT_RANGE_NONE 0xffffu   /* no reading from this sensor [mm] */

/* Leader-follower mode (paper 001, docs/paper001_004.md): with no task to
 * run, a LEADER leads by its behaviours (SafeWander, AvoidObstacle: behav.h)
 * and a FOLLOWER keeps (ld_mm, phid_rad) to its leader with eq 3
 * (lf_track()) on the leader's KIND_STATE from the neighbour table and its
 * own odometry (or paper 004's l-psi, or l-l on two leaders, lfdok.h; l-l
 * falls back to l-psi on the first leader where it is singular); AvoidObstacle pre-empts it only within behav.guard_mm. The
 * command goes to the wheel speed controllers. A follower that has heard
 * nothing from its leader for stale_ms stands still. Compiled in when
 * ROBOT_LF is 1 (the host); the AVR build sets 0 (mk/avr.mk): the modules
 * do not fit the ATmega16A's budget beside the rest. */
#ifndef ROBOT_LF
#define ROBOT_LF 1
#endif
#define ROBOT_LF_OFF      0
#define ROBOT_LF_LEADER   1
#define ROBOT_LF_FOLLOWER 2
/* a follower's law: paper 001's eq 3 (lf_track), paper 004's l-psi or l-l (lfdok.h) */
#define ROBOT_LF_LAW_EQ3  0
#define ROBOT_LF_LAW_LPSI 1
#define ROBOT_LF_LAW_LL   2

/* Paper 002's initialisation mode (robot002.h, docs/paper002.md): with no
 * task to run, a follower of cfg->i002 runs the procedure and the laws on
 * the radio; its broadcast says its role and priority. Compiled in when
 * ROBOT_I002 is 1 (the host); the AVR build sets 0 (mk/avr.mk). */
#ifndef ROBOT_I002
#define ROBOT_I002 1
#endif

/* One follower's law: what it keeps to whom. */
typedef struct {
    uint8_t id;                /* the follower, 1..NEIGH_ID_MAX */
    uint8_t law;               /* ROBOT_LF_LAW_* */
    uint8_t leader_id;         /* the robot followed */
    uint8_t leader2_id;        /* LAW_LL: the second leader */
    float ld_mm, phid_rad;     /* l^d [mm], phi^d [rad] CCW from the leader's heading */
    float ld2_mm;              /* LAW_LL: l^d to leader2_id [mm] */
} robot_lf_law_t;

/* Followers whose commands a leader computes in the centralized mode, and
 * of a wedge; waypoints of a leader's path (an AVR build sets fewer). */
#ifndef ROBOT_LF_CENTRAL_MAX
#define ROBOT_LF_CENTRAL_MAX 8
#endif
#ifndef ROBOT_LF_PATH_MAX
#define ROBOT_LF_PATH_MAX 8
#endif
/* A wedge follower's record of its leader's way: points ROBOT_LF_TRAIL_MM
 * apart (64 x 60 mm: 3.8 m, four column places of 800 mm and more). */
#ifndef ROBOT_LF_TRAIL
#define ROBOT_LF_TRAIL 64
#endif
#define ROBOT_LF_TRAIL_MM 60.0f

typedef struct {
    uint8_t role;              /* ROBOT_LF_* */
    uint8_t self_id;           /* this robot's id, 1..NEIGH_ID_MAX */
    uint8_t leader_id;         /* FOLLOWER: the robot followed, 1..NEIGH_ID_MAX */
    uint8_t predict;           /* 1: the heard state brought up to now by its age (lf_predict, ours) */
    uint8_t law;               /* FOLLOWER: ROBOT_LF_LAW_* */
    uint8_t leader2_id;        /* LAW_LL: the second leader, 1..NEIGH_ID_MAX */
    float ld2_mm;              /* LAW_LL: l^d to it [mm] (ld_mm: to leader_id) */
    uint16_t stale_ms;         /* FOLLOWER: leader state older than this: stand still [ms] */
    float ld_mm, phid_rad;     /* FOLLOWER: l^d [mm], phi^d [rad] CCW from the leader's heading;
                                  LEADER with switching: l^d it keeps to a borrower */
    lf_cfg_t law_cfg;          /* the law's h (paper 004's d), gains, limits */
    behav_cfg_t behav;         /* the behaviours and their numbers */
    /* paper 001's role switching (roles.h) over the radio, eq3 followers
     * only: a follower with an obstacle ahead borrows the leadership of
     * leader_id and hands it back once nothing is within behav.d_obs_mm on
     * any sensor for roles.clear_ms; the lender follows it meanwhile at
     * ld_mm with phi^d remapped by eq 4. switching 0 = off; roles.id =
     * this robot's id */
    uint8_t switching;
    roles_cfg_t roles;
    /* the centralized mode (paper 004's ROS set-up, paper 003's PC master):
     * the leader computes every follower's command (central[], from the
     * states it hears and its own) and sends one KIND_COMMAND a step, to
     * each follower in turn; a follower drives the last command its leader
     * sent it (stale after stale_ms: it stands still). 0 = distributed:
     * each follower computes its own */
    uint8_t centralized;
    uint8_t n_central;                          /* LEADER, centralized: entries of central[] */
    robot_lf_law_t central[ROBOT_LF_CENTRAL_MAX];
    /* paper 004's wedge that collapses to a column (lfwedge.h): the leader
     * keeps the mode (an obstacle within wedge_obstacle_mm of itself, of a
     * slot, or reported by a follower: COLUMN; clear for clear_ms: WEDGE)
     * and broadcasts it in its state's arg; follower number k takes its
     * slot in that mode by l-psi (and reports its own obstacles in arg) */
    uint8_t wedge;                              /* 1: on */
    uint8_t wedge_k;                            /* FOLLOWER: its number k, 1.. */
    uint8_t n_wedge;                            /* followers numbered */
    uint8_t wedge_ids[ROBOT_LF_CENTRAL_MAX + 1];   /* robot id of number k (0: the leader) */
    lfwedge_cfg_t wedge_cfg;
    float wedge_obstacle_mm;                    /* [mm] */
    /* LEADER: a path to pursue (lf_pursuit) instead of SafeWander; n_path 0 = none */
    uint8_t n_path;
    float path_mm[ROBOT_LF_PATH_MAX][2];        /* waypoints, world [mm] */
    float path_mm_s, lookahead_mm;              /* speed [mm/s], lookahead [mm] */
    float path_max_rad_s;                       /* its turn rate limit [rad/s], 0 = none (ours: so
                                                   the outer slots stay within the followers' speed) */
    float peer_mask_mm;        /* range returns this close to a peer's heard place are the peer,
                                  not an obstacle: ignored [mm]; 0 = off (ours) */
} robot_lf_cfg_t;

/* Formation mode (paper 000, docs/paper000.md): with no task to run, a
 * robot that a formation command (robot_set_formation(), FORMATION_CMD)
 * names as a follower keeps its slot around the target with coord_step()
 * (A10) on its own estimate, the A6 events of the step, the target's and
 * the peers' broadcasts from the neighbour table and its range readings;
 * one the command names as the target only marks its broadcast
 * (ROLE_TARGET) and runs its tasks. Compiled in when ROBOT_COORD is 1 (the
 * host; mk/avr.mk: the ATmega328P build, not the ATmega16A's, whose flash
 * it does not fit beside the rest, docs/paper000.md "Memory"). */
#ifndef ROBOT_COORD
#define ROBOT_COORD 1
#endif
#define ROBOT_COORD_NONE     0
#define ROBOT_COORD_TARGET   1
#define ROBOT_COORD_FOLLOWER 2

typedef struct {
    odom_cfg_t odom;
    speedctl_cfg_t speed;    /* same gains for both wheels */
    motion_cfg_t motion;
    trigger_cfg_t trigger;   /* A6 coordination events */
    grid_cfg_t grid;         /* cols == 0: no grid (grid tasks refused) */
    uint8_t pose_fix_enabled;/* 1: position fixes (POSE_FIX_Rnn) are taken (camera master
                                mode, paper 003's PC as master); 0: refused and counted */
    const tagmap_t *tags;    /* RFID tag map; NULL: no reader. Not owned, must outlive */
    headfix_cfg_t headfix;   /* heading from the way between fixes (our extension); gain 0 = off */
    float reader_offset_mm;  /* RFID reader ahead of the axle centre [mm] */
    float tag_entry_mm;      /* where a read puts the reader: this far before the tag centre
                                along the way it travels (behind it driving forward, ahead
                                of it driving backward) [mm]. 0 = on the centre (A2); the
                                read radius r = a crossing through the centre (our
                                extension: a read fires on entering the radius, so the
                                reader is then r from the centre, mostly before it) */
#if ROBOT_LF
    robot_lf_cfg_t lf;       /* leader-follower mode; role 0 = off */
#endif
#if ROBOT_COORD
    coord_cfg_t coord;       /* formation mode's laws (coord.h); taken when a command comes */
#endif
#if ROBOT_LF || ROBOT_COORD
    uint8_t n_ranges;        /* range sensors in range_angle_rad[] (robot_input_t order) */
    float range_angle_rad[ROBOT_MAX_RANGES];   /* sensor i's direction, CCW from the heading [rad] */
#endif
#if ROBOT_I002
    robot002_cfg_t i002;     /* paper 002's initialisation; n 0 = off */
#endif
} robot_cfg_t;

/* The robot of robot_profile.h (by default the default scenario's: wheel
 * radius 30 mm, wheel base 120 mm, 1440 ticks/rev, no-load speed 160 mm/s,
 * 10 ms tick, with the gains tuned for it), paper 003's 7 x 7 grid of 170 mm cells from (0, 0), no tags, the
 * headfix extension off, position fixes taken, and (ROBOT_COORD) paper 000's
 * laws at their defaults (coord.h: T 1 s, v_max 125 mm/s, no range sensor
 * beyond 1 m). Every port and test starts from it: robot_cfg_t c =
 * ROBOT_CFG_DEFAULTS; then sets what differs. */
#if ROBOT_COORD
#define ROBOT_CFG_COORD_DEFAULTS .coord = COORD_CFG_DEFAULTS(120.0f, 125.0f, 1000, 1000.0f),
#else
#define ROBOT_CFG_COORD_DEFAULTS
#endif
/* A port may define its own grid before it expands ROBOT_CFG_DEFAULTS
 * (main_avr.c: a scenario's, make GRID=). */
#ifndef ROBOT_CFG_GRID
#define ROBOT_CFG_GRID { .cols = 7, .rows = 7, .cell_mm = 170, .origin_x_mm = 0, .origin_y_mm = 0 }
#endif
#define ROBOT_CFG_DEFAULTS {                                                          \
    .odom = { .wheel_radius_mm = ROBOT_P_WHEEL_RADIUS_MM, .wheel_base_mm = ROBOT_P_ODOM_WHEEL_BASE_MM, \
              .ticks_per_rev = ROBOT_P_TICKS_PER_REV, .diameter_ratio = ROBOT_P_DIAMETER_RATIO, \
              .left_sign = 1, .right_sign = 1, .speed_window = 4 },                   \
    .speed = { .kp_permille_per_mm_s = ROBOT_P_SPEED_KP, .ki_permille_per_mm = ROBOT_P_SPEED_KI, \
               .ff = ROBOT_P_SPEED_FF, .no_load_speed_mm_s = ROBOT_P_NO_LOAD_SPEED_MM_S,  \
               .duty_max_permille = ROBOT_P_DUTY_MAX, .ref_lag_ms = ROBOT_P_REF_LAG_MS }, \
    .motion = { .cruise_mm_s = ROBOT_P_CRUISE_MM_S, .rotate_mm_s = ROBOT_P_ROTATE_MM_S, \
                .max_speed_mm_s = ROBOT_P_MAX_SPEED_MM_S(ROBOT_P_NO_LOAD_SPEED_MM_S),  \
                .accel_mm_s2 = ROBOT_P_ACCEL_MM_S2, .min_speed_mm_s = ROBOT_P_MIN_SPEED_MM_S, \
                .kp_dist_1_s = ROBOT_P_KP_DIST_1_S, .kp_heading_mm_s_rad = ROBOT_P_KP_HEADING_MM_S_RAD, \
                .kp_lateral_rad_mm = ROBOT_P_KP_LATERAL_RAD_MM, .max_steer_mm_s = ROBOT_P_MAX_STEER_MM_S, \
                .tol_dist_mm = ROBOT_P_TOL_DIST_MM(ROBOT_P_MM_PER_TICK(ROBOT_P_WHEEL_RADIUS_MM, \
                                                                       ROBOT_P_TICKS_PER_REV)), \
                .tol_angle_rad = ROBOT_P_TOL_ANGLE_RAD(ROBOT_P_MM_PER_TICK(ROBOT_P_WHEEL_RADIUS_MM, \
                                                                           ROBOT_P_TICKS_PER_REV), \
                                                       ROBOT_P_WHEEL_BASE_MM),        \
                .settle_speed_mm_s = ROBOT_P_SETTLE_SPEED_MM_S },                     \
    .trigger = { .period_mm = TRIGGER_DEFAULT_PERIOD_MM },                            \
    .grid = ROBOT_CFG_GRID,                                                           \
    .pose_fix_enabled = 1,                                                            \
    .tags = 0,                                                                        \
    .headfix = { .gain = 0.0f, .min_chord_mm = 250.0f, .max_rad = 0.26f },             \
    .reader_offset_mm = 0.0f,                                                         \
    .tag_entry_mm = 0.0f,                                                             \
    ROBOT_CFG_COORD_DEFAULTS                                                          \
}

/* Radio receptions one step takes; more wait in the HAL for the next step.
 * 64: every peer's broadcast of one tick in the largest scenario. Stack:
 * 22 B each (robot_input_t). The AVR build sets 1 (mk/avr.mk). */
#ifndef ROBOT_RADIO_RX_MAX
#define ROBOT_RADIO_RX_MAX 64
#endif

typedef struct {
    uint32_t now_ms;             /* robot clock [ms]; wraps after 49 days */
    uint16_t enc_left_ticks;     /* free-running counter [ticks], wraps */
    uint16_t enc_right_ticks;
    uint16_t rfid_tag_id;        /* tag the reader read since the last step, 0 = none */
    uint32_t rfid_read_ms;       /* robot clock when it read it [ms], with rfid_tag_id; the
                                    fix is made there and carried to now_ms by the odometry
                                    of the rest of the step. Outside [last step, now_ms]:
                                    taken as now_ms */
    uint8_t  n_ranges;           /* range readings in range_mm[] */
    uint16_t range_mm[ROBOT_MAX_RANGES];   /* in robot_model order [mm], ROBOT_RANGE_NONE */
    uint8_t  has_task;           /* 1 if a task message arrived since the last step */
    robot_task_t task;           /* valid when has_task */
    uint8_t  n_radio;            /* radio receptions in radio[] */
    neigh_msg_t radio[ROBOT_RADIO_RX_MAX];   /* decoded by the shell, for neigh_update() */
} robot_input_t;

typedef struct {
    int16_t duty_left_permille;  /* -1000..1000 */
    int16_t duty_right_permille;
    uint8_t coord_events;        /* TRIGGER_TRAVEL | TRIGGER_TAG of this step (A6) */
#if ROBOT_LF
    int8_t lf_role;              /* NEIGH_ROLE_* the state broadcasts carry (LEADER / FOLLOWER in
                                    the leader-follower mode, else NONE) */
    roles_msg_t lf_msg;          /* a LEAD_REQUEST / GRANT / RELEASE to send now (the shell sends
                                    it with the state fields), or a KIND_COMMAND to peer_id whose
                                    v, w are lf_msg_cmd; kind ROLES_KIND_NONE = none */
    lf_cmd_t lf_msg_cmd;
    int16_t lf_arg;              /* the state broadcasts' arg: a wedge leader's mode (LFWEDGE_*), a
                                    wedge follower's obstacle report (1), else 0 */
#endif
} robot_output_t;

typedef struct {
    float x_mm, y_mm, theta_rad;         /* odometric estimate, world frame */
    float v_left_mm_s, v_right_mm_s;     /* measured wheel speeds */
    int16_t duty_left_permille, duty_right_permille;
    int16_t next_task_seq;
    int16_t tasks_done;
    int8_t  active_kind;                 /* ROBOT_TASK_*, 0 = idle */
    int8_t  queued;
    int16_t last_error;                  /* ERR_*, 0 = none */
    int16_t rejected;                    /* task messages refused so far */
    uint16_t tags_read;                  /* known tags read (each rectified the estimate) */
    uint16_t coord_events;               /* A6 events so far (travel + tag) */
    int8_t  grid_col, grid_row;          /* cell of the last grid command started, -1 = no grid */
    int8_t  grid_heading;                /* GRID_N/E/S/W, -1 = no grid */
    uint16_t pose_fixes;                 /* position fixes applied (robot_pose_fix()) */
} robot_status_t;   /* field order = lcmtypes/robot_status_t.lcm (robot_loop.c packs it) */

/* The small fields first: on the AVR a field within 63 bytes of the
 * struct's start is one 2-byte instruction away from the pointer. */
typedef struct {
    const robot_cfg_t *cfg;              /* not owned; must outlive the robot */
    uint8_t queue_head, queue_count;
    int8_t active_kind;
    int16_t next_task_seq, tasks_done, last_error, rejected;
    uint8_t has_grid;                    /* cfg has a grid and the start is on it */
    grid_pose_t grid_plan;               /* pose after every grid task taken so far */
    grid_pose_t grid_pose;               /* target of the grid task started last */
    uint16_t tags_read;
    robot_output_t last_out;
    int32_t trig_left_ticks, trig_right_ticks;   /* wheel totals at the last trigger update */
    trigger_t trigger;
    headfix_t headfix;
    speedctl_t speed_left, speed_right;
    motion_t motion;
    odom_t odom;
    robot_task_t queue[ROBOT_TASK_QUEUE_LEN];
    uint16_t pose_fixes;                 /* position fixes applied so far */
    neigh_t neigh;                       /* what the peers said last (robot_step) */
    uint16_t range_mm[ROBOT_MAX_RANGES]; /* the last range readings [mm], ROBOT_RANGE_NONE */
#if ROBOT_LF
    behav_t behav;                       /* leader-follower mode: the arbiter's state */
    uint8_t lf_behaviour;                /* BEHAV_* that drove the last step, BEHAV_NONE = none */
    roles_t roles;                       /* role switching (cfg->lf.switching) */
    float lf_vl_mm_s, lf_vr_mm_s;        /* the mode's last wheel set points [mm/s] (slew limit) */
    lf_cmd_t lf_central;                 /* centralized follower: the leader's last command */
    uint32_t lf_central_ms;              /* when it was heard [ms] */
    uint8_t lf_has_central;              /* 1 once one was heard */
    uint8_t lf_next_central;             /* centralized leader: central[] entry to command next */
    lf_cmd_t lf_sent[ROBOT_LF_CENTRAL_MAX];   /* centralized leader: the command last sent to each */
    lfwedge_t wedge;                     /* wedge leader: the mode */
    float trail_mm[ROBOT_LF_TRAIL][2];   /* wedge follower: the leader's way as heard, a ring [mm] */
    uint8_t trail_head, trail_n;         /* newest entry, entries in use */
    uint8_t path_segment;                /* path leader: the segment pursued */
#endif
#if ROBOT_COORD
    uint8_t coord_ok;                    /* cfg->coord is valid: commands are taken */
    uint8_t coord_role;                  /* ROBOT_COORD_* of the last command taken */
    uint8_t coord_target_id;             /* the target of that command, 1..NEIGH_ID_MAX */
    int16_t coord_seq;                   /* seq of that command */
    int16_t coord_e_mm;                  /* last self-assessment e [mm] (broadcast), -1 = none */
    uint8_t coord_rules;                 /* COORD_RULE_* of the last step */
    coord_t coord;                       /* A10's state; its shape and slot */
#endif
#if ROBOT_I002
    robot002_t i002;                     /* paper 002's initialisation mode */
#endif
} robot_t;

/* Initialise at pose (x_mm, y_mm, theta_rad) with encoder counters as read
 * now. Returns ERR_OK or ERR_INVAL for a bad configuration. */
int robot_init(robot_t *r, const robot_cfg_t *cfg, float x_mm, float y_mm,
               float theta_rad, uint16_t enc_left_ticks,
               uint16_t enc_right_ticks, uint32_t now_ms);

/* One control step. Call at a steady period (10 ms typical). */
void robot_step(robot_t *r, const robot_input_t *in, robot_output_t *out);

/* Whether a task is well formed, whatever the robot's state: ERR_OK, or
 * ERR_KIND (unknown kind) or ERR_RANGE (seq < 0, or arg or speed beyond
 * what any robot does). The host HAL checks bus input with it. */
int robot_task_check(const robot_task_t *t);

/* Offer a task. ERR_OK if queued, 1 if it is a repeat of a task already
 * taken (ignored), ERR_SEQ / ERR_FULL / ERR_KIND / ERR_RANGE if refused.
 * robot_step() calls this for in->task; exposed for tests. */
int robot_offer_task(robot_t *r, const robot_task_t *t);

void robot_get_status(const robot_t *r, robot_status_t *s);


/* A position fix from outside (the overhead camera via the command center,
 * paper 003): add the correction (dx_mm, dy_mm) [mm] and, if has_heading,
 * dtheta_rad [rad] to the current estimate, and count it. The caller works
 * the correction out as (fixed pose - estimate) at one past time; adding it
 * now keeps the odometry travelled since. ERR_OK; ERR_INVAL (nothing
 * changed) when cfg->pose_fix_enabled is 0 or a used value is not finite. */
int robot_pose_fix(robot_t *r, float dx_mm, float dy_mm, float dtheta_rad, uint8_t has_heading);

#if ROBOT_COORD
/* A formation command (FORMATION_CMD, decoded by the shell): number seq,
 * target target_id, the shape, and this robot's slot in it (-1: the robot
 * keeps no slot; it is the target if self_is_target). Taken only if seq is
 * newer than the last command taken (16-bit wrap): ERR_OK, 1 if it is not
 * newer (ignored), ERR_INVAL if the shape or slot is bad (nothing
 * changed, or the robot's cfg->coord is not valid). A follower then
 * keeps that slot (coord_set_formation()). */
int robot_set_formation(robot_t *r, int16_t seq, uint8_t target_id, const formation_shape_t *shape,
                        int8_t slot, uint8_t self_is_target);
#endif

#endif
