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
 *
 * Switching by the robots (A9, as the paper has it; cfg.decide = 1): the
 * command center only assigns the slots and the start formation (the
 * paper's upper computer, "once assigned it will never change"); the
 * switches are decided by the followers on their own estimates and the
 * road they know (cfg.wall[], "known to all robots"):
 *   -> COLUMN: a follower in the start formation finds itself within
 *      column_within_mm of a wall ("close to the narrow road");
 *   -> WEDGE: the follower in the column's last slot finds its y below
 *      wedge_below_y_mm ("the last one almost passes that road").
 * The robot whose condition fires takes the new formation (cfg.column or
 * cfg.wedge: the built-in shape at the scenario's spacings; its slot
 * unchanged) as decision seq + 1 and
 * informs the others at once on the radio (KIND_FORMATION: formation =
 * the shape, arg = the decision's number, peer_id = the robot that
 * decided). A follower that hears a newer decision takes it and relays it
 * once at once (peer_id kept), so one lost copy is repaired by the
 * others'; an older or equal one is ignored. Decisions and FORMATION_CMD
 * share one numbering, so the newest of either wins. With decide = 0 the
 * robots decide nothing (the command center's switches, our labelled
 * option) and take KIND_FORMATION only as news of a decision.
 */
#ifndef MODE_FORMATION_H
#define MODE_FORMATION_H

#include <stdint.h>

#include "coord.h"
#include "mode.h"

#define MODE_FORMATION_NONE     0   /* role: not in the last formation taken */
#define MODE_FORMATION_TARGET   1
#define MODE_FORMATION_FOLLOWER 2

/* The walls of the road the followers know (an AVR build may set fewer) */
#ifndef MODE_FORMATION_MAX_WALLS
#define MODE_FORMATION_MAX_WALLS 4
#endif

/* A wall: an axis-aligned rectangle [x0, x1] x [y0, y1], world [mm] */
typedef struct {
    int16_t x0_mm, x1_mm, y0_mm, y1_mm;
} mode_formation_wall_t;

/* A built-in shape switched to: its slots' offsets and nets (formation.h),
 * for the slots in use */
typedef struct {
    formation_offset_t offset[FORMATION_BUILTIN_SLOTS];
    uint8_t net[FORMATION_BUILTIN_SLOTS];
} mode_formation_slots_t;

typedef struct {
    coord_cfg_t laws;             /* the laws (coord.h); taken when a command comes */
    uint8_t decide;               /* 1: the followers decide the switches (above), 0: they do not */
    uint8_t shapes;               /* 1: column and wedge below are set (else a decision is neither made nor taken) */
    uint8_t start_kind;           /* the column switch fires only from this formation (FORMATION_*) */
    uint8_t n_walls;              /* wall[] in use, 0..MODE_FORMATION_MAX_WALLS */
    uint8_t wedge_switch;         /* 1: the column's last slot switches to wedge below wedge_below_y_mm */
    int16_t column_within_mm;     /* -> column within this of a wall [mm], 0: never */
    int16_t wedge_below_y_mm;     /* [mm, world] */
    mode_formation_slots_t column, wedge;   /* the shapes switched to (the host fills them by formation_make) */
    mode_formation_wall_t wall[MODE_FORMATION_MAX_WALLS];
} mode_formation_cfg_t;

/* paper 000's laws at their defaults (coord.h: T 1 s, v_max 125 mm/s, no
 * range sensor beyond 1 m) for the robot of robot_profile.h; no walls or
 * shapes known, so no switch is decided or taken. An image built for a
 * scenario's robot (make firmware PROFILE=, robot-profile --id) has the
 * configuration that scenario gives it instead (ROBOT_P_FORMATION_CFG:
 * its laws, walls and shapes) */
#ifdef ROBOT_P_FORMATION_CFG
#define MODE_formation_CFG_DEFAULTS ROBOT_P_FORMATION_CFG
#else
#define MODE_formation_CFG_DEFAULTS { COORD_CFG_DEFAULTS(ROBOT_P_WHEEL_BASE_MM, 125.0f, 1000, 1000.0f), 1, 0, FORMATION_LINE }
#endif

typedef struct {
    uint8_t ok;                  /* the configuration is valid: commands are taken */
    uint8_t role;                /* MODE_FORMATION_* of the last command taken */
    uint8_t target_id;           /* the target of that command, 1..NEIGH_ID_MAX */
    int16_t seq;                 /* seq of that command */
    int16_t e_mm;                /* last self-assessment e [mm] (broadcast), -1 = none */
    uint8_t rules;               /* COORD_RULE_* of the last step */
    uint8_t decided_by;          /* the robot that decided the formation in force; 0 = this robot itself, or the command center's command */
    uint8_t tell;                /* a decision to tell the others at this step's end (set by msg/step) */
    uint8_t telling;             /* ... this step's (radio, now 1) */
    coord_t coord;               /* A10's state; its shape and slot */
} mode_formation_t;

MODE_DECLARE(formation)

#endif
