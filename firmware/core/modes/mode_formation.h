/* mode_formation: paper 000's formation mode (docs/paper000.md) behind the
 * mode interface (mode.h).
 *
 * With no task to run, a robot that a formation command (FORMATION_CMD,
 * MODE_MSG_FORMATION) names as a follower keeps its slot around the target
 * with coord_step() (A10) on its own estimate, the A6 events of the step,
 * the target's and the peers' broadcasts from the neighbour table and its
 * range readings; one the command names as the target only marks its
 * broadcast (ROLE_TARGET) and runs its tasks. Its broadcast carries the
 * formation, slot, role and, as arg, the last self-assessment e [mm] (-1
 * none; A5).
 *
 * A command is taken only if its seq is newer than the last one taken
 * (16-bit wrap): ERR_OK, 1 if it is not newer (ignored), ERR_INVAL if the
 * shape or slot is bad or the configuration's laws are not valid (nothing
 * changed).
 */
#ifndef MODE_FORMATION_H
#define MODE_FORMATION_H

#include <stdint.h>

#include "coord.h"
#include "mode.h"

#define MODE_FORMATION_NONE     0   /* role: not in the last formation taken */
#define MODE_FORMATION_TARGET   1
#define MODE_FORMATION_FOLLOWER 2

typedef coord_cfg_t mode_formation_cfg_t;   /* the laws (coord.h); taken when a command comes */

/* paper 000's laws at their defaults (coord.h: T 1 s, v_max 125 mm/s, no
 * range sensor beyond 1 m) for the default robot (wheel base 120 mm) */
#define MODE_formation_CFG_DEFAULTS COORD_CFG_DEFAULTS(120.0f, 125.0f, 1000, 1000.0f)

typedef struct {
    uint8_t ok;                  /* the configuration is valid: commands are taken */
    uint8_t role;                /* MODE_FORMATION_* of the last command taken */
    uint8_t target_id;           /* the target of that command, 1..NEIGH_ID_MAX */
    int16_t seq;                 /* seq of that command */
    int16_t e_mm;                /* last self-assessment e [mm] (broadcast), -1 = none */
    uint8_t rules;               /* COORD_RULE_* of the last step */
    coord_t coord;               /* A10's state; its shape and slot */
} mode_formation_t;

MODE_DECLARE(formation)

#endif
