/* mode_table: the controller modes an image holds, from the build's list
 * (docs/modes.md). The one place that names every mode.
 *
 * The list: make ROBOT_MODES=formation,lf (mk/avr.mk, mk/esp8266.mk) passes
 * -DROBOT_MODES_LISTED -DROBOT_MODE_formation=1 -DROBOT_MODE_lf=1; a mode
 * <name> is the file modes/mode_<name>.c (the build refuses a name without
 * one). Without a list (the host build) the image holds every mode.
 *
 * Adding a mode: its file modes/mode_<name>.{c,h} (mode.h's four entry
 * points, mode_<name>_cfg_t, mode_<name>_t), one entry below (an id, the
 * host's default switch and the block with its X line), and its
 * configuration where the robot is configured.
 *
 * From the entries this header makes:
 *   MODE_TABLE(X)       X(name, id) per mode of the image, in the order below
 *   MODE_TABLE_COUNT    how many
 *   mode_table_cfg_t    robot_cfg_t.modes: each mode's configuration, the
 *                       range sensors' directions the modes see, and (two
 *                       modes or more) id, the mode the robot runs
 *   mode_table_state_t  robot_t.mode: a union of the modes' states
 *   MODE_TABLE_ID(cfg)  the mode a robot of cfg runs (a constant with one)
 *   MODE_TABLE_CFG_DEFAULTS  the modes' defaults in ROBOT_CFG_DEFAULTS (the
 *                       first mode of the list runs)
 *   MODE_IF_<name>(...) its arguments if the image holds mode <name>, else
 *                       nothing (radio_table.h, in proto/ below the
 *                       firmware, reads the same build switches for its
 *                       FORMATION_CMD row: RADIO_IF_FORMATION of
 *                       proto/radio_build.h; robot_loop.c checks they agree)
 * An image without modes has none of this: its cfg and state are empty
 * (size 0) and the dispatch in robot.c compiles to nothing.
 */
#ifndef MODE_TABLE_H
#define MODE_TABLE_H

#include <stdint.h>

#include "mode.h"

/* robot.h includes this after its ROBOT_MAX_RANGES */

#ifndef ROBOT_MODES_LISTED   /* no list: every mode */
#define ROBOT_MODE_formation 1
#define ROBOT_MODE_lf 1
#define ROBOT_MODE_init002 1
#endif

/* ---- the table: one entry per mode; ids are fixed (a configuration names one) ---- */
#define MODE_ID_NONE      0

#define MODE_ID_FORMATION 1   /* paper 000's formation (mode_formation.h) */
#if defined(ROBOT_MODE_formation) && ROBOT_MODE_formation
#include "mode_formation.h"
#define MODE_TABLE_formation(X) X(formation, MODE_ID_FORMATION)
#define MODE_IF_formation(...) __VA_ARGS__
#else
#define MODE_TABLE_formation(X)
#define MODE_IF_formation(...)
#endif

#define MODE_ID_LF        2   /* papers 001/004's leader-follower (mode_lf.h) */
#if defined(ROBOT_MODE_lf) && ROBOT_MODE_lf
#include "mode_lf.h"
#define MODE_TABLE_lf(X) X(lf, MODE_ID_LF)
#define MODE_IF_lf(...) __VA_ARGS__
#else
#define MODE_TABLE_lf(X)
#define MODE_IF_lf(...)
#endif

#define MODE_ID_INIT002   3   /* paper 002's initialisation (mode_init002.h) */
#if defined(ROBOT_MODE_init002) && ROBOT_MODE_init002
#include "mode_init002.h"
#define MODE_TABLE_init002(X) X(init002, MODE_ID_INIT002)
#define MODE_IF_init002(...) __VA_ARGS__
#else
#define MODE_TABLE_init002(X)
#define MODE_IF_init002(...)
#endif

#define MODE_TABLE(X) MODE_TABLE_formation(X) MODE_TABLE_lf(X) MODE_TABLE_init002(X)

/* ---- made from the entries ---- */
#define MODE_X_ONE(name, id) +1
#define MODE_X_ID(name, id) +(id)
#define MODE_TABLE_COUNT (0 MODE_TABLE(MODE_X_ONE))

#if MODE_TABLE_COUNT > 1
#define MODE_TABLE_ID(cfg) ((cfg)->modes.id)
#define MODE_TABLE_CFG_ID(v) .id = (v),
#else
#define MODE_TABLE_ID(cfg) (0 MODE_TABLE(MODE_X_ID))   /* the one mode, or MODE_ID_NONE */
#define MODE_TABLE_CFG_ID(v)
#endif

typedef struct {
#if MODE_TABLE_COUNT > 1
    uint8_t id;              /* MODE_ID_* of the mode this robot runs, one of the image's */
#endif
#define MODE_X_CFG(name, id) mode_##name##_cfg_t name;
    MODE_TABLE(MODE_X_CFG)
#undef MODE_X_CFG
#if MODE_TABLE_COUNT > 0
    uint8_t n_ranges;        /* range sensors in range_angle_rad[] (robot_input_t order) */
    float range_angle_rad[ROBOT_MAX_RANGES];   /* sensor i's direction, CCW from the heading [rad] */
#endif
} mode_table_cfg_t;

typedef union {
#define MODE_X_STATE(name, id) mode_##name##_t name;
    MODE_TABLE(MODE_X_STATE)
#undef MODE_X_STATE
} mode_table_state_t;

/* each mode's defaults: MODE_<name>_CFG_DEFAULTS of its header */
#define MODE_X_DEFAULTS(name, id) .name = MODE_##name##_CFG_DEFAULTS,
#define MODE_X_FIRST(name, id) (id) ? (id) :
#define MODE_TABLE_FIRST (MODE_TABLE(MODE_X_FIRST) MODE_ID_NONE)   /* the table's first mode of the image */
#if MODE_TABLE_COUNT > 0
#define MODE_TABLE_CFG_DEFAULTS .modes = { MODE_TABLE_CFG_ID(MODE_TABLE_FIRST) MODE_TABLE(MODE_X_DEFAULTS) },
#else
#define MODE_TABLE_CFG_DEFAULTS
#endif

#endif
