/* fuzz_bus_auth: the receiver's check of the signature trailer
 * (common/bus_auth.c) on arbitrary bytes, with this run's key:
 *   - the bytes as received on a channel: never a crash or a read out of
 *     bounds; taken only if the MAC is right (a forgery of 16 random bytes
 *     does not pass), and then the payload is the bytes before the trailer;
 *   - the bytes signed as a payload: taken; with any one byte changed,
 *     refused (bad signature or unsigned), never taken. */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "bus_auth.h"

static const char *const CHANNELS[] = { "SIM_TICK", "STATUS_R01", "SIM_ACK_CC", "SIM_CONTROL", "TASK_REQUEST",
                                        "RADIO_R255", "X" };

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static uint8_t key[BUS_AUTH_KEY_LEN] = { 7 };
    static uint8_t buf[4096 + BUS_AUTH_TRAILER_LEN];
    static uint64_t rx = 1;
    char why[160];
    bus_auth_msg_t m;
    if (size == 0 || size > 4096)
        return 0;
    const char *ch = CHANNELS[data[0] % (sizeof CHANNELS / sizeof CHANNELS[0])];
    bus_auth_setup(key, 42, "CC", "R01=1");
    bus_auth_status_t st = bus_auth_accept(ch, data, size, rx++, &m, why, sizeof why);
    if (st == BUS_AUTH_OK && (m.payload_len != (int)size - BUS_AUTH_TRAILER_LEN || m.sender[BUS_AUTH_SENDER_LEN]))
        abort();
    /* signed by the owner of ch, as the channel's real sender would */
    const char *sender = !strcmp(ch, "STATUS_R01") ? "R01" : !strcmp(ch, "SIM_ACK_CC") ? "CC"
                       : !strcmp(ch, "SIM_CONTROL") || !strcmp(ch, "TASK_REQUEST") ? "CTL_X"
                       : !strcmp(ch, "RADIO_R255") ? "R255" : "ARENA";
    if (!strcmp(ch, "RADIO_R255"))
        bus_auth_setup(key, 42, "CC", NULL);   /* owners by name */
    memcpy(buf, data, size);
    bus_auth_trailer(key, 42, ch, sender, rx, data, size, buf + size);
    size_t n = size + BUS_AUTH_TRAILER_LEN, at = (size_t)data[size / 2] * 131u % n;
    if (bus_auth_accept(ch, buf, n, rx++, &m, why, sizeof why) != BUS_AUTH_OK || m.payload_len != (int)size)
        abort();
    buf[at] ^= (uint8_t)(1u << (data[size - 1] % 8));
    rx++;
    st = bus_auth_accept(ch, buf, n, rx++, &m, why, sizeof why);
    if (st == BUS_AUTH_OK)
        abort();
    return 0;
}
