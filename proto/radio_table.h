/* radio_table: every message a robot sends or takes over its radio, once.
 *
 * One row per message kind:
 *   X(NAME, "CHANNEL_PREFIX", lcm type, direction, encoded length [bytes],
 *     taken per step, handler)
 * The channel is the prefix and the robot id, channel_robot() of
 * common/channel.h (TASK_R03). The encoded length is the generated
 * MSG_<TYPE>_SIZE (proto/msggen.py reads these rows and lcmtypes/: 8-byte
 * fingerprint, then the fields, fixed size); test_msg holds it to lcm-gen's.
 * Per step: at most this many are taken in one control step; the rest wait
 * in the HAL for the next. The handler (robot_loop.c) acts on an incoming
 * kind, decoded by the generated msg_<type>_unpack(); 0 for a kind the
 * robot only sends.
 *
 * What reads the table: proto/msggen.py (msg_radio.h: RADIO_LEN_<NAME>,
 * RADIO_HASH_HI/LO_<NAME>; docs/channels.md), hal_channel_t below (the
 * HAL's channels, hal.h, and the channel byte of an AVR serial frame),
 * robot_loop.c (receive loop), hal_host.c (subscriptions, publishing,
 * checks), avr_frame.h (largest frame taken), frame_check.c, the bridges
 * and avrsim (channels), the fuzz target fuzz_radio.c (one channel per row).
 * Adding a message: its lcmtypes/<type>.lcm (with its field checks as
 * annotations), a row here, its handler in robot_loop.c (docs/channels.md,
 * "Adding a radio message").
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
 * mode: FORMATION (paper 000's formation decisions) with the formation mode
 * (RADIO_IF_FORMATION of radio_build.h, from the build's mode list). The
 * per-step counts the build chooses come from radio_build.h too: proto/ is
 * below the firmware and includes nothing of it.
 */
#ifndef RADIO_TABLE_H
#define RADIO_TABLE_H

#include "msg_radio.h"   /* generated from this table and lcmtypes/: MSG_<TYPE>_SIZE, fingerprints, codecs */
#include "radio_build.h" /* ROBOT_RADIO_RX_MAX, RADIO_IF_FORMATION: the build's */

enum { RADIO_FROM_CC = 0, RADIO_TO_CC = 1, RADIO_PEER = 2, RADIO_FROM_CC_ALL = 3 };

#define RADIO_TABLE(X)                                                                \
    X(TASK,     "TASK_",     task_t,         RADIO_FROM_CC, MSG_TASK_SIZE,         255, rx_task)     \
    X(STATUS,   "STATUS_",   robot_status_t, RADIO_TO_CC,   MSG_ROBOT_STATUS_SIZE, 0,   0)           \
    X(POSE_FIX, "POSE_FIX_", pose_fix_t,     RADIO_FROM_CC, MSG_POSE_FIX_SIZE,     255, rx_pose_fix) \
    X(PEER,     "RADIO_",    radio_msg_t,    RADIO_PEER,    MSG_RADIO_MSG_SIZE,    ROBOT_RADIO_RX_MAX, rx_peer) \
    RADIO_IF_FORMATION(X(FORMATION, "FORMATION_CMD", formation_cmd_t, RADIO_FROM_CC_ALL, MSG_FORMATION_CMD_SIZE, 4, rx_formation))

/* Radio channels a robot uses, one per row in its order (HAL_CH_TASK,
 * HAL_CH_STATUS, HAL_CH_POSE_FIX, HAL_CH_PEER, HAL_CH_FORMATION): the HAL
 * (hal.h) maps them to LCM channel names (TASK_Rnn, ...) or, on a serial
 * radio, uses the value as the frame's channel byte. */
typedef enum {
#define HAL_X_CHANNEL(name, prefix, type, dir, len, per_step, handler) HAL_CH_##name,
    RADIO_TABLE(HAL_X_CHANNEL)
#undef HAL_X_CHANNEL
    HAL_CH_COUNT
} hal_channel_t;

/* Encoded length of the longest kind a robot takes [bytes] */
typedef union {
#define RADIO_X_RX_LEN(name, prefix, type, dir, len, per_step, handler) \
    unsigned char name[(dir) == RADIO_TO_CC ? 1 : (len)];
    RADIO_TABLE(RADIO_X_RX_LEN)
#undef RADIO_X_RX_LEN
} radio_rx_len_t;
#define RADIO_RX_MAX_LEN (sizeof(radio_rx_len_t))

#endif
