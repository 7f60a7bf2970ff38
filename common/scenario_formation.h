/* scenario_formation: the optional `formation:` section (paper 000, issue
 * 10): followers keep slots around a target robot, from what they hear on
 * the radio; the command center assigns the slots and switches formations.
 *
 *   formation:
 *     target: 1                  # robot whose radio pose is the reference
 *     followers: [2, 3, 4, 5]    # followers[i] keeps slot i (1..8 robots)
 *     start: line                # line | column | wedge | diamond | custom
 *     offsets_mm: [[f, l], ...]  # custom only: one [forward, left] per follower
 *     spacing_mm: 400            # s of line, wedge, diamond (default 400)
 *     column_spacing_mm: 300     # s_c of the column (default 300)
 *     switch:                    # A9 (optional)
 *       by: robots               # robots (the paper: the follower whose condition fires decides and
 *                                # tells the others on the radio) | command_center (ours: decided
 *                                # centrally on the reported estimates, sent on FORMATION_CMD)
 *       column_within_mm: 300    # -> column once a follower is this close to a wall (0..30000)
 *       wedge_below_y_mm: 1750   # -> wedge once the last slot's robot is below this y (+-30000)
 *     cycle_ms: 1000             # T of eq 10 (default 1000)
 *     v_max_mm_s: 125            # wheel speed limit of eq 10 (default 125)
 *     self_assessment: true      # A5, eq 11 (false: ablation, k_c = 0)
 *     repulsion: true            # A7, eqs 12-13 (false: ablation)
 *     predict: false             # ours: carry the target pose forward (coord.h)
 *     guard: false               # ours: replan when a robot comes inside d_safe (coord.h)
 *     track: false               # ours: the tracking law every tick (coord.h), d_safe from the footprint
 *     trail: false               # ours, with track: slots behind the target on its path (coord.h)
 *     footprint_d_safe: false    # ours: the safe distances from the footprint (as track has them) with the
 *                                # paper's laws too: between robots 2 r + 60 mm, to obstacles r + 70 mm
 *
 * The section needs a radio section (the followers hear the target and
 * each other on it). The walls of the column switch are the obstacles of
 * kind wall (scenario_world.h); switched by the robots, at most
 * SCN_SWITCH_MAX_WALLS of them (the firmware's MODE_FORMATION_MAX_WALLS).
 */
#ifndef SCENARIO_FORMATION_H
#define SCENARIO_FORMATION_H

#include "yamlcheck.h"

#define SCN_MAX_SLOTS 8    /* = FORMATION_MAX_SLOTS (firmware/core/formation.h) */
#define SCN_SWITCH_MAX_WALLS 4   /* = MODE_FORMATION_MAX_WALLS (firmware/core/modes/mode_formation.h) */

typedef struct {
    int enabled;
    int target_id;                    /* robot nn */
    int n_followers;
    int follower_id[SCN_MAX_SLOTS];   /* slot i's robot */
    int start;                        /* FORMATION_* (formation.h) */
    double offset_mm[SCN_MAX_SLOTS][2];   /* custom: [forward, left] per slot */
    double spacing_mm, column_spacing_mm;
    double column_within_mm;          /* 0 = no switch to column */
    int wedge_switch;                 /* 1: switch to wedge below wedge_below_y_mm */
    int switch_by_cc;                 /* 1: the command center decides the switches, 0: the robots */
    double wedge_below_y_mm;
    int cycle_ms;
    double v_max_mm_s;
    int self_assessment, repulsion, predict, guard, track, trail, footprint_d_safe;
} scn_formation_t;

struct scenario;

/* The index of robot id among the followers (its slot), or -1. */
int scenario_formation_slot(const scn_formation_t *f, int id);

#endif
