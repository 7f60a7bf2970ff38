/* bus: see bus.h. The counters are per process (host side only). */
#include "bus.h"

#include <stdio.h>
#include <time.h>

static long bad_total;

long bus_bad_message(const char *who, const char *channel, int len)
{
    bad_total++;
    if (bad_total <= 5 || bad_total % 1000 == 0)
        fprintf(stderr, "%s: %s: ignored a message of %d bytes that is not the expected type "
                        "or is truncated (%ld so far)\n", who, channel, len, bad_total);
    return bad_total;
}

long bus_bad_total(void) { return bad_total; }

double bus_wall_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + 1e-9 * (double)ts.tv_nsec;
}

void bus_sleep_s(double s)
{
    if (s <= 0)
        return;
    struct timespec ts = { (time_t)s, (long)((s - (double)(time_t)s) * 1e9) };
    nanosleep(&ts, NULL);
}
