/* bus_filter: every process wakes only for the channels it subscribed to.
 *
 * On a udpm bus every process receives every packet of the group: with a
 * process per robot each one woke for every other robot's ack and status,
 * N^2 wakeups a tick (docs/scale.md). bus_subscribe() is lcm_subscribe()
 * that also keeps a classic BPF socket filter on LCM's receive socket in
 * step with the process's subscriptions, so the kernel drops the rest of
 * the bus before it wakes anyone. lcm-logger and lcm-spy subscribe to
 * everything (they do not use this) and still see all of it.
 *
 * What the filter passes: every LCM short message ("LC02") whose channel
 * is one of the subscribed names or starts with a subscribed prefix
 * (a pattern "STATUS_R.*"), LCM's own "LCM_*" channels, and every packet
 * that is not a short message (fragments of big messages carry the channel
 * only in their first fragment: left to LCM, which drops what nobody
 * subscribed to). A pattern with any other regular-expression character
 * turns the filter off for that bus (everything passes, as without it).
 * With more than BUS_FILTER_MAX_EXACT names, those ending in digits are
 * folded into their prefixes ("TASK_R07" -> "TASK_R"), which keeps the
 * program short (the kernel runs it for every packet). FTB_BUS_FILTER=0 in the environment turns it off.
 *
 * Closed to other hosts: before the channels the program checks the
 * packet's IPv4 source address, and drops what does not come from this
 * host (127.0.0.0/8 or one of its interfaces' addresses, read when the
 * filter is first built) or from a peer listed in FTB_BUS_PEERS
 * ("10.231.1.2,..."). FTB_BUS_PEERS=any lets every source through: the
 * opt-in mode of a run over several hosts (tools/launch/run.py sets it for a bus
 * with ttl >= 1), where the signatures alone (bus_auth.h) keep strangers
 * out. The source check stays on with FTB_BUS_FILTER=0 and with a pattern
 * the channel part cannot compile.
 *
 * So every subscription of a process must go through bus_subscribe(): a
 * plain lcm_subscribe() beside it would have its channel dropped (it_scale
 * test_every_subscription_filtered checks the tree for one).
 *
 * The filter goes on LCM's receive socket, found in /proc/self/fd as the
 * UDP socket bound to a port with SO_REUSEADDR (LCM 1.3 does not give it
 * out; its send socket is not bound): one udpm lcm_t per process, as every
 * program here has. Other providers (memq, file) have no such socket and
 * just subscribe.
 */
#ifndef BUS_FILTER_H
#define BUS_FILTER_H

#include <lcm/lcm.h>

#define BUS_FILTER_MAX_PATTERNS 1024  /* distinct subscriptions remembered per process */
#define BUS_FILTER_MAX_EXACT    16    /* more exact names than this: folded into prefixes */

/* lcm_subscribe(lcm, channel, handler, user), then the socket filter
 * rebuilt from every channel subscribed this way so far. Every message is
 * first checked by bus_auth_accept() (bus_auth.h: signature, owner,
 * replay); the handler sees only those it takes, and only their payload
 * (the trailer cut off). Returns the subscription (NULL if lcm_subscribe
 * failed). */
lcm_subscription_t *bus_subscribe(lcm_t *lcm, const char *channel, lcm_msg_handler_t handler, void *user);

/* What bus_subscribe() drops (unsigned, bad signature, replayed, not the
 * owner) goes to hook(user, channel, reason, detail) when one is set (the
 * arena's tally for summary.json), else to bus_reject(). */
typedef void (*bus_drop_hook_t)(void *user, const char *channel, const char *reason, const char *detail);
void bus_set_drop_hook(bus_drop_hook_t hook, void *user);

/* 1 if the channel filter is on this process's bus socket now, else 0. */
int bus_filter_active(void);

/* 1 if the source check is on it (not FTB_BUS_PEERS=any), else 0. */
int bus_filter_sources(void);

#endif
