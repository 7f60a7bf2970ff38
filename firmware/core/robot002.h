/* robot002: paper 002's collision-free initialisation as a robot mode
 * (docs/paper002.md): every robot runs the procedure's Steps 1-4 itself, on
 * what it hears on the radio (the neighbour table, neigh.h) and its own
 * odometry, and drives with the laws of init002.h. No ground truth.
 *
 * Every robot knows the formation (cfg: the ids, each robot's slot on the
 * group leader, the procedure's numbers) and says in its KIND_STATE
 * broadcast whether it moves and with which priority (robot002_radio):
 *   role  NEIGH_ROLE_LEADER (the group leader), NEIGH_ROLE_FOLLOWER (active),
 *         NEIGH_ROLE_NONE (parked)
 *   arg   priority (bits 0-6) | 3PLL point in use (bits 7-8: 0 A, 1 B, 2 C)
 *         | mode (bits 9-10: INIT002_*) | 3PLL phases started mod 16 (bits
 *         11-14): the peers need the first two fields, a log reader sees
 *         every reaction and switch in the rest.
 * The procedure, the same on every robot from the same broadcasts:
 *   * a step begins when the count of active followers heard changes;
 *   * a parked robot that has heard every robot of the formation (within
 *     stale_ms) decides at the first tick, and then whenever the step is
 *     over (after step_ms, or with step_ms 0 once every active follower's
 *     |e| <= settle_mm as heard and min_step_ms have passed), whether it is
 *     among the group_size parked robots nearest their slots
 *     (init002_order, on the poses as broadcast, its own rounded the same
 *     way); if so it activates with priority 2 + active followers + rank.
 * This agreement needs every robot to hear every broadcast (the radio's
 * range covering the arena, no loss); a robot that misses one decides on
 * what it has, it never waits. A peer not heard within stale_ms is left
 * out of the laws; a follower that has not heard the group leader stands
 * still.
 *
 * Units: mm, rad, ms (the laws' t in s from the mode's start). All state
 * in robot002_t; cfg constant.
 */
#ifndef ROBOT002_H
#define ROBOT002_H

#include <stdint.h>

#include "init002.h"
#include "neigh.h"

/* Robots in the formation, the group leader included. RAM: a slot (8 B) and
 * an id per robot in robot002_cfg_t, a peer (28 B) per robot in robot002_t. */
#ifndef ROBOT002_MAX
#define ROBOT002_MAX 64
#endif

typedef struct {
    uint8_t n;                       /* robots in the formation, 2..ROBOT002_MAX; 0 = mode off */
    uint8_t self_id;                 /* this robot's id */
    uint8_t leader_id;               /* group leader (priority 1); it runs its tasks, not this mode */
    uint8_t group_size;              /* robots activated per step, 1 or 2 */
    uint8_t id[ROBOT002_MAX];        /* every robot's id */
    vhrt_slot_t slot[ROBOT002_MAX];  /* its slot, a VR of the group leader (the leader's unused) */
    uint32_t step_ms;                /* a step's fixed duration [ms]; 0 = until settled */
    uint32_t min_step_ms;            /* step_ms 0: a step lasts at least this [ms] */
    float settle_mm;                 /* step_ms 0: settled when every active |e| <= this [mm] */
    uint16_t stale_ms;               /* a peer heard longer ago is unknown [ms] */
    init002_cfg_t law;               /* the laws (priorities of fixed leaders: 1 and 2) */
} robot002_cfg_t;

/* Keep the peers as heard from one step to the next while the table has not
 * changed (the table's count of stored messages: the host's big table,
 * NEIGH_INDEX); on the AVR and the ESP8266 (a table of 2-8, RAM counted in
 * bytes) they are made every step. The same results either way
 * (tests/unit/test_robot002.c). */
#ifndef ROBOT002_KEEP_PEERS
#define ROBOT002_KEEP_PEERS NEIGH_INDEX
#endif

typedef struct {
    uint16_t n;                      /* peers heard: peers[0 .. n-1] */
    uint8_t leader;                  /* 1 + the group leader's index in peers[], 0 = not heard */
    uint8_t heard_all, followers;    /* every robot heard; active followers among them */
} robot002_heard_t;

typedef struct {
    const robot002_cfg_t *cfg;       /* not owned; must outlive the robot */
    init002_robot_t ctl;             /* the laws' state; parked until activated */
    uint8_t n_active;                /* active followers heard (self included) */
    uint8_t decided;                 /* the first step has been decided */
    uint32_t t0_ms;                  /* robot clock at init: the laws' t = 0 */
    uint32_t step_start_ms;          /* when n_active last changed [ms] */
    init002_peer_t peers[ROBOT002_MAX]; /* the peers as heard (robot002_step) */
#if ROBOT002_KEEP_PEERS
    /* peers[] is made again from the neighbour table only when it may differ: the table
     * stored a message (neigh_t.stored), or a peer used became stale (fresh_ms after
     * made_ms); a 50-robot run steps every 1 ms and hears its 49 peers every 10 ms */
    uint8_t at[ROBOT002_MAX];        /* formation index of peers[i] */
    robot002_heard_t heard;          /* what else was made with them */
    const neigh_t *made_nb;          /* the table they were made from, 0 = none */
    uint32_t made_stored, made_ms, fresh_ms;
#endif
} robot002_t;

/* ERR_OK, or ERR_INVAL for a bad cfg (n, ids, group size, the laws) or a
 * self_id not in it. */
int robot002_init(robot002_t *r, const robot002_cfg_t *cfg, uint32_t now_ms);

/* 1 if this robot is a follower of the mode (drives with robot002_step). */
int robot002_is_follower(const robot002_cfg_t *cfg);

/* One step at now_ms: own pose (odometry), the neighbour table. The command
 * in *u; returns 1 to drive it, 0 to stand still (parked, or the group
 * leader unheard). nb: the same table at every step; a table initialised
 * again (neigh_init) needs robot002_init again (robot_init does both). */
int robot002_step(robot002_t *r, const neigh_t *nb, const vhrt_pose_t *self, uint32_t now_ms,
                  vhrt_twist_t *u);

/* role and arg of this robot's KIND_STATE (see above). */
void robot002_radio(const robot002_t *r, int8_t *role, int16_t *arg);

#endif
