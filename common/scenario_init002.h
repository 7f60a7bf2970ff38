/* scenario_init002: the optional `init002:` section of a scenario, paper
 * 002's collision-free initialisation (firmware/core/init002.h): the group
 * leader, every other robot's slot, and the laws' parameters. Absent: none.
 *
 *   init002:
 *     leader: 1                      # group leader id (priority 1); its tasks drive it
 *     head_mm: 10                    # d, HR margin
 *     lambda_per_s: [1, 2]           # VHRT gains
 *     radius_mm: 130                 # r; d_safe = 2r
 *     points_mm: [[0, 120], [0, 60], [60, 90]]   # A, B, C: [right_mm, ahead_mm]
 *     ramp_s: 3                      # T_r
 *     s_min: 0.2                     # switch points below this |sin(gamma_2K - gamma_1K)|
 *     s_hysteresis: 0.1
 *     k_l_per_s: 0                   # ramp feedback (0 = the paper)
 *     deltas_mm: [60, 60]            # Schemes 1 and 2
 *     fixed_leaders: [1, 2]          # optional (paper 5.1): 3PLL always on these ids ...
 *     fixed_l_des_mm: [1000, 500]    #   ... with these l^d
 *     step_s: 30                     # fixed step; 0 = until settle_mm (at least min_step_s)
 *     settle_mm: 10
 *     min_step_s: 5
 *     group_size: 2                  # robots activated per step
 *     guard: false                   # ours: never drive the centre toward a robot within d_safe
 *     slots:                         # one per robot but the leader: its VR on the leader
 *       - {id: 2, right_mm: 400, back_mm: 300}
 *
 * Defaults are paper 002's 5.1 values (docs/paper002.md). Lengths in mm.
 */
#ifndef SCENARIO_INIT002_H
#define SCENARIO_INIT002_H

#include "init002.h"
#include "yamlcheck.h"

struct scenario;

#define SCN_INIT002_POINTS 3
#define SCN_INIT002_FIRMWARE_MAX 64 /* robots in an init002 run: ROBOT002_MAX (robot_cfg_host.c checks) */
#define SCN_INIT002_MAX_ROBOTS 200  /* >= SCN_MAX_ROBOTS (checked in scenario_init002.c) */

typedef struct {
    int enabled;              /* 1 if the scenario has an init002 section */
    int leader_id;            /* group leader's robot id */
    double head_mm;           /* d */
    double lambda_per_s[2];   /* VHRT gains (x, y) */
    double radius_mm;         /* r */
    double points_mm[SCN_INIT002_POINTS][2];   /* A, B, C: right_mm, ahead_mm (ahead 0: unused) */
    double ramp_s;            /* T_r */
    double s_min, s_hysteresis;
    double k_l_per_s;
    double deltas_mm[2];      /* delta_1, delta_2 */
    int fixed_leaders;        /* 1: fixed_ids and fixed_l_des_mm are set */
    int fixed_ids[2];
    double fixed_l_des_mm[2];
    double step_s;            /* 0 = until settled */
    double settle_mm, min_step_s;
    int group_size;           /* 1 or 2 */
    int guard;                /* ours (init002_cfg_t.guard) */
    double slot_right_mm[SCN_INIT002_MAX_ROBOTS]; /* per scenario robot index (the leader's unused) */
    double slot_back_mm[SCN_INIT002_MAX_ROBOTS];
} scn_init002_t;

/* The laws' configuration (firmware/core/init002.h) from the section c.
 * Fixed leaders get priority 1 (the group leader) or 2 (the follower
 * activated first: paper 5.1 names those two; the loader refuses others,
 * naming init002.fixed_leaders). */
void scenario_init002_law(const scn_init002_t *c, init002_cfg_t *g);

#endif
