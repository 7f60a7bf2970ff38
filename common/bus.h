/* bus: small helpers every host process shares for its LCM traffic.
 *
 * Messages are received with raw lcm_subscribe() handlers and decoded here,
 * so a packet of the wrong type or a truncated one on our channels is
 * counted and reported (rate-limited), never a crash.
 */
#ifndef BUS_H
#define BUS_H

#include <stdint.h>

/* Count an undecodable message on channel; print the first few and then
 * every 1000th to stderr as "who: channel: ... (n so far)". Returns n. */
long bus_bad_message(const char *who, const char *channel, int len);

/* Total bad messages seen by this process. */
long bus_bad_total(void);

/* Wall clock [s], monotonic: pacing and stall detection only, never logic. */
double bus_wall_s(void);

/* Sleep for s seconds of wall time (pacing at SPEED=<factor>). */
void bus_sleep_s(double s);

#endif
