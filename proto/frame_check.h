/* frame_check: one check of an AVR frame's payload (avr_frame.h), for every
 * side that carries frames between a robot and the bus: the ESP8266 relay
 * (firmware/relay), the MQTT bridge and the serial bridge (host/bridge).
 *
 * A frame on channel ch (hal_channel_t: a row of radio_table.h) must hold
 * exactly that row's message, whole (its encoded length, no trailing
 * bytes), with its LCM fingerprint, passing the field checks generated
 * from the .lcm annotations (build/proto/msg_<type>.h), and:
 *   - a STATUS frame says robot_id == robot;
 *   - a PEER frame from the robot (up) says from_id == robot; one to the
 *     robot (down: a peer's broadcast) says from_id != robot.
 * No heap, no stdio: it runs on the ESP8266 too.
 */
#ifndef FRAME_CHECK_H
#define FRAME_CHECK_H

#include <stdint.h>

/* codes besides the generated check codes (msg_<type>_why()) and
 * PROTO_BAD_LENGTH / PROTO_BAD_HASH (msg.h) */
#define FRAME_BAD_CHANNEL (-3)   /* not a channel this direction carries */
#define FRAME_BAD_ROBOT   (-4)   /* another robot's status or broadcast */

enum { FRAME_UP = 1, FRAME_DOWN = 0 };

/* 0 if the payload is good for channel ch between robot and the bus in
 * direction up (FRAME_UP: from the robot) or down; else a code. */
int frame_check(uint8_t ch, const uint8_t *payload, uint8_t len, uint8_t robot, uint8_t up);

/* What code c means (a short English phrase). */
const char *frame_check_why(int c);

#endif
