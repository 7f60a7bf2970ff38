/* radio_channel: see radio_channel.h. */
#include "radio_channel.h"

#include <stdio.h>
#include <string.h>

#include "channel.h"
#include "radio_table.h"

static const struct {
    const char *prefix;
    int dir;
} ROWS[HAL_CH_COUNT] = {
#define X_ROW(name, prefix, type, dir, len, per_step, handler) [HAL_CH_##name] = { prefix, dir },
    RADIO_TABLE(X_ROW)
#undef X_ROW
};

int radio_channel_parse(const char *channel, hal_channel_t *ch)
{
    for (int k = 0; k < HAL_CH_COUNT; k++) {
        int id = ROWS[k].dir == RADIO_FROM_CC_ALL ? (strcmp(channel, ROWS[k].prefix) == 0 ? 0 : -1)
                                                  : channel_robot_id(channel, ROWS[k].prefix);
        if (id >= 0) {
            *ch = (hal_channel_t)k;
            return id;
        }
    }
    return -1;
}

char *radio_channel_name(char *buf, size_t len, hal_channel_t ch, int id)
{
    if (ROWS[ch].dir == RADIO_FROM_CC_ALL) {
        snprintf(buf, len, "%s", ROWS[ch].prefix);
        return buf;
    }
    return channel_robot(buf, len, ROWS[ch].prefix, id);
}
