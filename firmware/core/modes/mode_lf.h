/* mode_lf: papers 001/004's leader-follower mode behind the mode interface
 * (mode.h).
 *
 * Leader-follower mode (paper 001, docs/paper001_004.md): with no task to
 * run, a LEADER leads by its behaviours (SafeWander, AvoidObstacle: behav.h)
 * and a FOLLOWER keeps (ld_mm, phid_rad) to its leader with eq 3
 * (lf_track()) on the leader's KIND_STATE from the neighbour table and its
 * own odometry (or paper 004's l-psi, or l-l on two leaders, lfdok.h; l-l
 * falls back to l-psi on the first leader where it is singular); AvoidObstacle pre-empts it only within behav.guard_mm. The
 * command goes to the wheel speed controllers. A follower that has heard
 * nothing from its leader for stale_ms stands still. Its broadcasts carry
 * its role (NEIGH_ROLE_LEADER / FOLLOWER; NONE while a task runs) and as
 * arg a wedge leader's mode (LFWEDGE_*) or a wedge follower's obstacle
 * report (1); it sends at once the role switching's LEAD_REQUEST / GRANT /
 * RELEASE and, a centralized leader, one KIND_COMMAND a step. A peer's
 * KIND_COMMAND is never a state for the neighbour table. In the image when
 * the build's list has lf (mode_table.h); not on the ATmega16A, whose
 * budget it does not fit beside the rest. */
#ifndef MODE_LF_H
#define MODE_LF_H

#include <stdint.h>

#include "behav.h"
#include "lf.h"
#include "lfdok.h"
#include "lfwedge.h"
#include "mode.h"
#include "roles.h"

#define ROBOT_LF_OFF      0
#define ROBOT_LF_LEADER   1
#define ROBOT_LF_FOLLOWER 2
/* a follower's law: paper 001's eq 3 (lf_track), paper 004's l-psi or l-l (lfdok.h) */
#define ROBOT_LF_LAW_EQ3  0
#define ROBOT_LF_LAW_LPSI 1
#define ROBOT_LF_LAW_LL   2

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
} mode_lf_cfg_t;

/* off (the robot runs its tasks only); an image built for a scenario's
 * leader or follower (make firmware PROFILE=, robot-profile --id) has the
 * configuration that scenario gives it instead (ROBOT_P_LF_CFG: its role,
 * law, wedge, centralized followers, path and behaviours, as the host
 * robot takes them: host/robot/robot_cfg_host.c) */
#ifdef ROBOT_P_LF_CFG
#define MODE_lf_CFG_DEFAULTS ROBOT_P_LF_CFG
#else
#define MODE_lf_CFG_DEFAULTS { .role = ROBOT_LF_OFF }
#endif

typedef struct {
    behav_t behav;                       /* the arbiter of the behaviours */
    uint8_t behaviour;                   /* BEHAV_* that drove the last step, BEHAV_NONE = none */
    roles_t roles;                       /* role switching (cfg switching) */
    float vl_mm_s, vr_mm_s;              /* the mode's last wheel set points [mm/s] (slew limit) */
    lf_cmd_t central;                    /* centralized follower: the leader's last command */
    uint32_t central_ms;                 /* when it was heard [ms] */
    uint8_t has_central;                 /* 1 once one was heard */
    uint8_t next_central;                /* centralized leader: central[] entry to command next */
    lf_cmd_t sent[ROBOT_LF_CENTRAL_MAX]; /* centralized leader: the command last sent to each */
    lfwedge_t wedge;                     /* wedge leader: the mode */
    float trail_mm[ROBOT_LF_TRAIL][2];   /* wedge follower: the leader's way as heard, a ring [mm] */
    uint8_t trail_head, trail_n;         /* newest entry, entries in use */
    uint8_t path_segment;                /* path leader: the segment pursued */
    int8_t role;                         /* NEIGH_ROLE_* of this step's broadcasts */
    int16_t arg;                         /* their arg (above) */
    roles_msg_t msg;                     /* a message to send now (kind ROLES_KIND_NONE: none): a
                                            LEAD_*, or a KIND_COMMAND to peer_id of msg_cmd's v, w */
    lf_cmd_t msg_cmd;
} mode_lf_t;

MODE_DECLARE(lf)

#endif
