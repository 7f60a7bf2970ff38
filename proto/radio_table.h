/* radio_table: every message a robot sends or takes over its radio, once.
 *
 * One row per message kind:
 *   X(NAME, "CHANNEL_PREFIX", lcm type, direction, encoded length [bytes],
 *     taken per step, handler)
 * The channel is the prefix and the robot id, "%s%02d" (TASK_R03). The
 * encoded length is LCM's (8-byte type hash, then the fields, fixed size);
 * test_robot_loop checks it against lcm-gen's _encoded_size(). Per step:
 * at most this many are taken in one control step; the rest wait in the
 * HAL for the next. The handler (robot_loop.c) unpacks an incoming kind
 * from its LCM bytes; 0 for a kind the robot only sends.
 *
 * What reads the table: hal.h (hal_channel_t: HAL_CH_<NAME>, also the
 * channel byte of an AVR serial frame), robot_loop.c (receive loop, type
 * hashes), hal_host.c (subscriptions, publishing, checks), avr_frame.h
 * (largest frame taken), hashgen_host.c (the AVR's type hash constants,
 * RADIO_HASH_<NAME>), the fuzz target fuzz_radio.c (one channel per row).
 * Adding a message: its lcmtypes/<type>.lcm, a row here, its handler in
 * robot_loop.c (README "Adding a radio message").
 *
 * Directions:
 *   RADIO_FROM_CC  the command center sends it to one robot (host: the HAL
 *                  subscribes the robot's channel; taken only if sent before
 *                  the current tick: docs/architecture.md, lockstep)
 *   RADIO_TO_CC    the robot sends it (host: published on its channel)
 *   RADIO_PEER     robot to robot: the robot broadcasts on its own channel
 *                  and hears its peers' (host: the arena is the medium and
 *                  delivers them inside SIM_TICK)
 *   RADIO_FROM_CC_ALL  as RADIO_FROM_CC, but one channel for every robot:
 *                  the prefix alone (FORMATION_CMD)
 *
 * A controller mode's own message is a row only where the image holds the
 * mode (mode_table.h's MODE_IF_<name>): FORMATION (paper 000's formation
 * decisions) with the formation mode.
 */
#ifndef RADIO_TABLE_H
#define RADIO_TABLE_H

#include "robot.h"

enum { RADIO_FROM_CC = 0, RADIO_TO_CC = 1, RADIO_PEER = 2, RADIO_FROM_CC_ALL = 3 };

#define RADIO_TABLE(X)                                                                \
    X(TASK,     "TASK_R",     task_t,         RADIO_FROM_CC, 25, 255, rx_task)         \
    X(STATUS,   "STATUS_R",   robot_status_t, RADIO_TO_CC,   61, 0,   0)               \
    X(POSE_FIX, "POSE_FIX_R", pose_fix_t,     RADIO_FROM_CC, 37, 255, rx_pose_fix)     \
    X(PEER,     "RADIO_R",    radio_msg_t,    RADIO_PEER,    48, ROBOT_RADIO_RX_MAX, rx_peer)      \
    MODE_IF_formation(X(FORMATION, "FORMATION_CMD", formation_cmd_t, RADIO_FROM_CC_ALL, 78, 4, rx_formation))

/* Encoded length of the longest kind a robot takes [bytes] */
typedef union {
#define RADIO_X_RX_LEN(name, prefix, type, dir, len, per_step, handler) \
    unsigned char name[(dir) == RADIO_TO_CC ? 1 : (len)];
    RADIO_TABLE(RADIO_X_RX_LEN)
#undef RADIO_X_RX_LEN
} radio_rx_len_t;
#define RADIO_RX_MAX_LEN (sizeof(radio_rx_len_t))

#endif
