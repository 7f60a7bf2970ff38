/* bench-auth: what a message signature costs (common/bus_auth.h): the
 * sender's trailer (bus_auth_trailer) and the receiver's whole check
 * (bus_auth_accept: MAC, owner, replay) per message, for the sizes of the
 * default run's messages: a 3-robot SIM_TICK, a status, an ack. Prints one
 * line per size: ns per sign, ns per check. (make bench runs it beside
 * the signed and unsigned runs; tools/bench/bench.py.)
 *
 *   bench-auth [N]      N messages per size (default 200000)
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include "bus_auth.h"

static double now_s(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return (double)t.tv_sec + 1e-9 * (double)t.tv_nsec;
}

int main(int argc, char **argv)
{
    if (argc > 1 && (!strcmp(argv[1], "--help") || !strcmp(argv[1], "-h"))) {
        puts("usage: bench-auth [N]\nWhat a message signature costs: ns per sign and per check (MAC, owner,\n"
             "replay) for the sizes of a 3-robot SIM_TICK, a STATUS and a SIM_ACK; N messages each\n"
             "(default 200000).");
        return 0;
    }
    long n = argc > 1 ? atol(argv[1]) : 200000;
    if (n < 1) {
        fprintf(stderr, "bench-auth: N must be a positive number of messages\n");
        return 2;
    }
    static const struct { const char *channel, *sender; int len; } kinds[] = {
        { "SIM_TICK", "ARENA", 340 }, { "STATUS_R01", "R01-R03", 61 }, { "SIM_ACK_R01-R03", "R01-R03", 62 } };
    uint8_t key[BUS_AUTH_KEY_LEN] = { 1, 2, 3 };
    static uint8_t msg[4096];
    char why[160];
    bus_auth_msg_t m;
    for (size_t k = 0; k < sizeof kinds / sizeof kinds[0]; k++) {
        int len = kinds[k].len;
        for (int i = 0; i < len; i++)
            msg[i] = (uint8_t)(i * 7);
        bus_auth_setup(key, 42, "BENCH", NULL);
        double t0 = now_s();
        for (long i = 0; i < n; i++)
            bus_auth_trailer(key, 42, kinds[k].channel, kinds[k].sender, (uint64_t)i + 1, msg, (size_t)len, msg + len);
        double t1 = now_s();
        long bad = 0;
        for (long i = 0; i < n; i++) {
            /* the last message signed, again and again: the first is taken, the rest are replays,
             * refused after the same MAC, owner and replay-table work */
            bad += bus_auth_accept(kinds[k].channel, msg, (size_t)len + BUS_AUTH_TRAILER_LEN, (uint64_t)i + 1, &m, why,
                                   sizeof why) != BUS_AUTH_OK;
        }
        double t2 = now_s();
        printf("bench-auth: %-16s %4d B: sign %6.0f ns, check %6.0f ns per message (%ld of %ld checks "
               "refused as replays: the same message)\n", kinds[k].channel, len, 1e9 * (t1 - t0) / (double)n,
               1e9 * (t2 - t1) / (double)n, bad, n);
    }
    return 0;
}
