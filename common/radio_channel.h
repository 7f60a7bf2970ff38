/* radio_channel: the LCM channel of a radio_table.h row for robot nn, and
 * back, for every side that carries a robot's messages to and from the bus
 * (the host HAL, avrsim, the serial bridge, the MQTT bridge). The spelling is common/channel.h's:
 * <prefix>Rnn (TASK_R07), or the prefix alone for a row of every robot
 * (RADIO_FROM_CC_ALL: FORMATION_CMD).
 */
#ifndef RADIO_CHANNEL_H
#define RADIO_CHANNEL_H

#include <stddef.h>

#include "radio_table.h"   /* hal_channel_t: its rows */

/* The robot id (1..999) of a channel "<prefix>Rnn" of a row, 0 for the
 * channel of a row of every robot; -1 for any other channel. *ch: the row. */
int radio_channel_parse(const char *channel, hal_channel_t *ch);

/* Row ch's channel for robot id (STATUS_R07; FORMATION_CMD). Returns buf. */
char *radio_channel_name(char *buf, size_t len, hal_channel_t ch, int id);

#endif
