/* scenario_lf: the optional `leader_follower:` section (papers 001 and
 * 004): a leader that leads by its behaviours and followers that each keep
 * a separation and bearing to it (paper 001's eq 3, or paper 004's l-psi),
 * or two separations to two leaders (paper 004's l-l), computed in their
 * own firmware from the leaders' states heard on the radio.
 *
 *   leader_follower:
 *     leader: 1                  # robot followed; it runs SafeWander /
 *                                # AvoidObstacle once its tasks are done
 *     followers:                 # 1..8 robots, each following the leader
 *       - {id: 2, l_mm: 900, phi_deg: 270}   # l^d, phi^d (CCW from the
 *                                # leader's heading; 270 = on its right)
 *       - {id: 3, law: lpsi, l_mm: 1000, phi_deg: 135}   # paper 004's l-psi
 *       - {id: 4, law: ll, l_mm: 1000, leader2: 3, l2_mm: 1200}
 *                                # paper 004's l-l: l_mm to the leader,
 *                                # l2_mm to leader2 (any other robot)
 *                                # law: eq3 (default) | lpsi | ll
 *     k_per_s: 0.5515            # eq 3's gain, k1 = k2 (paper 001 Table 1)
 *     h_mm: 100                  # front point ahead of the axle (ours: the
 *                                # paper gives none)
 *     wander_mm_s: 160           # SafeWander speed (paper 001: 160)
 *     wander_deg_s: 4            # SafeWander yaw rate (paper 001: 4)
 *     avoid_mm: 800              # AvoidObstacle distance (paper 001: 800)
 *     avoid_deg_s: 30            # AvoidObstacle turn rate (ours)
 *     predict: true              # ours: bring the heard state up to now
 *                                # by its age (lf_predict); default true
 *     stale_ms: 1000             # a follower stops when it has heard
 *                                # nothing from its leader this long
 *     mode: distributed          # or centralized: the leader computes every
 *                                # follower's command from the states it
 *                                # hears and sends it (KIND_COMMAND)
 *     wedge: {back_mm: 600, side_mm: 600, column_mm: 800, clear_ms: 2000,
 *             obstacle_mm: 1000}  # paper 004's wedge: follower k (its place
 *                                # in followers, from 1) takes its wedge slot
 *                                # (odd left, even right), or in a column
 *                                # column_mm behind k - 1 while an obstacle
 *                                # is within obstacle_mm (lfwedge.h); l-psi,
 *                                # no l_mm / phi_deg
 *     path: [{x_mm: 0, y_mm: 0}, ...]   # the leader pursues these 2..8
 *                                # waypoints instead of SafeWander
 *     path_mm_s: 300             # its speed on the path
 *     lookahead_mm: 500          # pure pursuit's lookahead
 *     path_max_deg_s: 0          # the leader's turn rate limit on the path
 *                                # (0: none)
 *     max_mm_s: 0                # the laws' |v| limit (0: the motion layer's
 *                                # top speed)
 *     max_deg_s: 300             # the laws' |w| limit
 *     guard_mm: 0                # AvoidObstacle pre-empts a follower's law
 *                                # within this (default 0; avoid_mm with
 *                                # role switching)
 *     role_switching: false      # paper 001's leadership request / grant
 *                                # / release on the radio (roles.h); eq3
 *                                # followers only, all at one l_mm (the
 *                                # lender keeps it to the borrower)
 *     reply_timeout_ms: 1000     # a request unanswered this long is given
 *                                # up (ours); above the radio latency
 *     retry_ms: 1000             # back-off before asking again (ours)
 *     clear_ms: 2000             # a borrower hands the lead back after
 *                                # this long with nothing within avoid_mm
 *                                # on any sensor (ours)
 *
 * The section needs a radio section (the followers hear the leader's
 * KIND_STATE broadcasts on it, every radio.period_ms). Speeds are held
 * within the model's no-load speed.
 */
#ifndef SCENARIO_LF_H
#define SCENARIO_LF_H

#include "yamlcheck.h"

#define SCN_LF_MAX_FOLLOWERS 8

/* follower laws (= ROBOT_LF_LAW_*, firmware/core/robot.h) */
typedef enum { SCN_LF_EQ3 = 0, SCN_LF_LPSI = 1, SCN_LF_LL = 2 } scn_lf_law_t;

typedef struct {
    int id;                  /* robot nn */
    scn_lf_law_t law;
    double l_mm, phi_rad;    /* l^d [mm], phi^d [rad] in [0, 2 pi) (not for ll) */
    int leader2_id;          /* ll: the second leader */
    double l2_mm;            /* ll: l^d to it [mm] */
} scn_lf_follower_t;

typedef struct {
    int enabled;
    int leader_id;
    int n_followers;
    scn_lf_follower_t followers[SCN_LF_MAX_FOLLOWERS];
    double k_per_s, h_mm;
    double wander_mm_s, wander_rad_s, avoid_mm, avoid_rad_s;
    int predict;
    int stale_ms;
    int wedge;                /* the wedge section is given */
    double back_mm, side_mm, column_mm, wedge_obstacle_mm;
    int wedge_clear_ms;
    int n_path;
    double path_mm[8][2];
    double path_mm_s, lookahead_mm, path_max_rad_s, max_mm_s, max_rad_s, guard_mm;
    int role_switching;
    int centralized;          /* mode: centralized */
    int reply_timeout_ms, retry_ms, clear_ms;
} scn_lf_t;

struct scenario;

/* Robot id's entry among the followers, or NULL. */
const scn_lf_follower_t *scenario_lf_follower(const scn_lf_t *lf, int id);

#endif
