/* channel: the one spelling of per-robot names and LCM channels.
 *
 * Robot nn (1..255) is "Rnn" (R07, R123); its channels are <PREFIX>Rnn: STATUS_R07,
 * TASK_R07, POSE_FIX_R07, SIM_ACK_R07, RADIO_R07.
 */
#ifndef CHANNEL_H
#define CHANNEL_H

#include <stddef.h>
#include <stdio.h>
#include <string.h>

#define CHANNEL_LEN 24   /* room for any of our channel names */

/* prefix "STATUS_" and id 7 -> "STATUS_R07"; prefix "" -> "R07". Returns buf. */
static inline char *channel_robot(char *buf, size_t len, const char *prefix, int id)
{
    snprintf(buf, len, "%sR%02d", prefix, id);
    return buf;
}

/* The name of a process hosting robots ids[0..n-1] (ascending): "R03", or
 * "R01-R05" for several (its ack channel is SIM_ACK_<name>). Returns buf. */
static inline char *channel_process(char *buf, size_t len, const int *ids, int n)
{
    char last[CHANNEL_LEN];
    channel_robot(buf, len, "", ids[0]);
    if (n > 1)
        snprintf(buf + strlen(buf), len - strlen(buf), "-%s", channel_robot(last, sizeof last, "", ids[n - 1]));
    return buf;
}

/* The robot id of channel "<prefix>Rnn" spelled as channel_robot() spells
 * it (1..999: R07, R123; not R7 or R007), or -1. */
static inline int channel_robot_id(const char *channel, const char *prefix)
{
    size_t n = strlen(prefix);
    int id = 0, digits = 0;
    char want[CHANNEL_LEN + 8];
    if (strncmp(channel, prefix, n) != 0 || channel[n] != 'R')
        return -1;
    for (const char *c = channel + n + 1; *c; c++, digits++) {
        if (*c < '0' || *c > '9' || digits == 3)
            return -1;
        id = id * 10 + (*c - '0');
    }
    if (digits < 2 || id < 1 || strcmp(channel_robot(want, sizeof want, prefix, id), channel) != 0)
        return -1;
    return id;
}

#endif
