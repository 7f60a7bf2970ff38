/* mode: the one interface of the robot's controller modes (docs/modes.md).
 *
 * A controller mode drives the robot when no task runs: paper 000's
 * formation (mode_formation.c), papers 001/004's leader-follower
 * (mode_lf.c), paper 002's initialisation (mode_init002.c). Each is one
 * file with its own configuration (mode_<name>_cfg_t, in
 * robot_cfg_t.modes.<name>) and its own state (mode_<name>_t, in
 * robot_t.mode.<name>: a union, one mode runs at a time), behind the same
 * four entry points:
 *
 *   int mode_<name>_init(mode_<name>_t *s, const struct robot_cfg_s *cfg, uint32_t now_ms)
 *       from its configuration (cfg->modes.<name>; cfg is robot.h's
 *       robot_cfg_t); ERR_OK or ERR_INVAL.
 *   int mode_<name>_msg(mode_<name>_t *s, const struct robot_s *r, const mode_msg_t *m)
 *       take a radio message (mode_msg_t below): ERR_OK taken (a peer's
 *       message then does not go into the neighbour table), 1 not taken,
 *       or the refusal's ERR_*.
 *   uint8_t mode_<name>_step(mode_<name>_t *s, const struct robot_s *r, const mode_step_t *in,
 *                            float *vl_mm_s, float *vr_mm_s)
 *       one control step: 1 with the wheel speed set points [mm/s] to
 *       drive them, 0 to stand still. Called every step; while a task
 *       runs (in->task != MODE_TASK_NONE) it must return 0 (the task
 *       drives or holds the robot: the arbiter, robot.c).
 *   uint8_t mode_<name>_radio(const mode_<name>_t *s, const struct robot_s *r, uint8_t now,
 *                             mode_radio_t *b)
 *       fill its broadcast: now 0, the fields of the next state broadcast
 *       (b comes with MODE_RADIO_NONE's; returns 0); now 1, a message to
 *       send at once (returns 1 if there is one).
 *
 * r (robot.h's robot_t) is the robot as this step has it (read only): its estimate (r->odom),
 * the peers as heard (r->neigh), its last range readings (r->range_mm) and
 * its configuration (r->cfg). An image's modes are the build's list
 * (ROBOT_MODES=..., mode_table.h); the robot runs the one its
 * configuration names (robot_cfg_t.modes.id when the image has more than
 * one).
 */
#ifndef MODE_H
#define MODE_H

#include <math.h>
#include <stdint.h>

#include "formation.h"
#include "neigh.h"

struct robot_s;       /* robot.h's robot_t, which holds the modes' states */
struct robot_cfg_s;   /* robot.h's robot_cfg_t, which holds their configurations */

/* What runs a task this step (the arbiter's precedence, robot.c) */
#define MODE_TASK_NONE   0   /* no task: the mode may drive */
#define MODE_TASK_DRIVES 1   /* a task drives the robot */
#define MODE_TASK_HOLDS  2   /* a task holds it still (STOP): duty 0 */

typedef struct {
    uint32_t now_ms;     /* robot clock [ms] */
    uint16_t dt_ms;      /* since the last step [ms], at most 1000 */
    uint8_t events;      /* TRIGGER_TRAVEL | TRIGGER_TAG of this step (A6) */
    uint8_t task;        /* MODE_TASK_* */
} mode_step_t;

/* FORMATION_CMD as it concerns this robot (decoded by the shell) */
typedef struct {
    int16_t seq;                  /* the decision's number (16-bit wrap) */
    uint8_t target_id;            /* the target, 1..NEIGH_ID_MAX (0: bad) */
    int8_t slot;                  /* this robot's slot, -1: none */
    uint8_t self_is_target;       /* this robot is the target */
    formation_shape_t shape;      /* the shape, kind as the command says */
} mode_formation_msg_t;

/* A radio message for the mode */
#define MODE_MSG_PEER      1   /* a peer's radio_msg_t, before the neighbour table takes it */
#define MODE_MSG_FORMATION 2   /* a FORMATION_CMD */
typedef struct {
    uint8_t type;                           /* MODE_MSG_* */
    uint32_t now_ms;                        /* robot clock when it is taken [ms] */
    const neigh_msg_t *peer;                /* MODE_MSG_PEER */
    const mode_formation_msg_t *formation;  /* MODE_MSG_FORMATION */
} mode_msg_t;

/* The mode's fields of a radio_msg_t the robot sends (the pose is the
 * shell's) */
typedef struct {
    int8_t kind;         /* NEIGH_KIND_* */
    int8_t formation;    /* the formation kept, 0 = none */
    int8_t slot;         /* -1 = none */
    int8_t role;         /* NEIGH_ROLE_* */
    int16_t peer_id;     /* the robot addressed, 0 = none */
    int16_t arg;
    uint8_t has_twist;   /* 1: v, w below are the message's (a KIND_COMMAND), else the robot's own */
    float v_mm_s, w_rad_s;
} mode_radio_t;

#define MODE_RADIO_NONE { NEIGH_KIND_STATE, 0, -1, NEIGH_ROLE_NONE, 0, 0, 0, 0.0f, 0.0f }

/* The four entry points of mode <name> (above), declared in its header
 * after mode_<name>_t */
#define MODE_DECLARE(name)                                                                                   \
    int mode_##name##_init(mode_##name##_t *s, const struct robot_cfg_s *cfg, uint32_t now_ms);            \
    int mode_##name##_msg(mode_##name##_t *s, const struct robot_s *r, const mode_msg_t *m);               \
    uint8_t mode_##name##_step(mode_##name##_t *s, const struct robot_s *r, const mode_step_t *in,          \
                               float *vl_mm_s, float *vr_mm_s);                                            \
    uint8_t mode_##name##_radio(const mode_##name##_t *s, const struct robot_s *r, uint8_t now, mode_radio_t *b);

/* A unicycle (v_mm_s [mm/s], w_rad_s [rad/s]) as wheel set points [mm/s]
 * on wheels wheel_base_mm apart, both scaled down together beyond
 * max_mm_s (the path's curvature kept). */
static inline void mode_wheels(float wheel_base_mm, float max_mm_s, float v_mm_s, float w_rad_s, float *vl_mm_s,
                               float *vr_mm_s)
{
    float half_mm_s = 0.5f * wheel_base_mm * w_rad_s;
    float vl = v_mm_s - half_mm_s, vr = v_mm_s + half_mm_s;
    float top = fmaxf(fabsf(vl), fabsf(vr));
    float scale = top > max_mm_s ? max_mm_s / top : 1.0f;
    *vl_mm_s = vl * scale;
    *vr_mm_s = vr * scale;
}

#endif
