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
#include "grid.h"
#include "headfix.h"
#include "motion.h"
#include "neigh.h"
#include "odom.h"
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

/* The controller modes (modes/mode.h, docs/modes.md): with no task to
 * run, the mode the configuration names drives (paper 000's formation,
 * papers 001/004's leader-follower, paper 002's initialisation); the image
 * holds the modes of the build's list (mode_table.h). */
#include "modes/mode_table.h"

typedef struct robot_cfg_s {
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
    mode_table_cfg_t modes;  /* the modes' configurations and the one that runs (mode_table.h) */
} robot_cfg_t;

/* The robot of robot_profile.h (by default the default scenario's: wheel
 * radius 30 mm, wheel base 120 mm, 1440 ticks/rev, no-load speed 160 mm/s,
 * 10 ms tick, with the gains tuned for it), paper 003's 7 x 7 grid of 170 mm cells from (0, 0), no tags, the
 * headfix extension off, position fixes taken, and the image's modes at
 * their defaults (MODE_<name>_CFG_DEFAULTS; the table's first one runs).
 * Every port and test starts from it: robot_cfg_t c = ROBOT_CFG_DEFAULTS;
 * then sets what differs. */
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
    MODE_TABLE_CFG_DEFAULTS                                                           \
}

/* Radio receptions one step takes (ROBOT_RADIO_RX_MAX); more wait in the
 * HAL for the next step. The radio table's per step of its PEER row, so its
 * default is proto's (radio_build.h: 64, every peer's broadcast of one tick
 * in the largest scenario); the AVR build sets 1 (mk/avr.mk). Stack: 22 B
 * each (robot_input_t). */
#include "radio_build.h"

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
typedef struct robot_s {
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
    mode_table_state_t mode;             /* the state of the mode that runs (a union) */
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

/* Offer a radio message to the robot's mode (mode.h's mode_msg_t;
 * robot_step() offers it the peers' messages, the shell a FORMATION_CMD):
 * ERR_OK taken, 1 not taken (ignored), or the mode's refusal. */
int robot_mode_msg(robot_t *r, const mode_msg_t *m);

/* The mode's fields of a radio_msg_t (b comes with MODE_RADIO_NONE's):
 * now 0, of the next state broadcast (returns 0); now 1, of a message to
 * send at once (returns 1 if there is one). */
uint8_t robot_mode_radio(const robot_t *r, uint8_t now, mode_radio_t *b);

#endif
