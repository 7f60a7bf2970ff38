/* transport: where the processes' messages go, over LCM or in one process.
 *
 * The arena, the command center and the host robots publish and subscribe
 * through a tx_t, never through lcm_t directly, so one code path serves two
 * layouts:
 *   tx_lcm(lcm)    the bus: tx_subscribe() is bus_subscribe() (with its
 *                  socket filter and a queue of the given depth), and
 *                  tx_publish() is bus_auth_publish() (lcm_publish() with the
 *                  run's signature, bus_auth.h); each process then waits in
 *                  lcm_handle_timeout() as before.
 *   tx_inproc()    one process (sim/batch): tx_publish() calls every handler
 *                  whose pattern matches the channel at once, in the order
 *                  they subscribed, with the very bytes the bus would carry
 *                  (the handlers decode and check them as they do off the
 *                  bus). A publisher that also subscribes to its channel
 *                  hears itself, as on udpm. With a log (tx_log_open()),
 *                  every message is also written to an LCM event log
 *                  (lcm_eventlog: what lcm-logger writes), stamped with the
 *                  simulated time tx_set_utime() gave.
 * Patterns are an exact channel name or a prefix followed by ".*" (what
 * bus_filter.h takes); anything else is refused (-1).
 */
#ifndef TRANSPORT_H
#define TRANSPORT_H

#include <lcm/lcm.h>
#include <stdint.h>
#include <stdlib.h>

typedef void (*tx_handler_t)(void *user, const char *channel, const void *data, int len);
typedef struct tx tx_t;

/* A transport over the LCM instance lcm (owned by the caller). NULL: no memory. */
tx_t *tx_lcm(lcm_t *lcm);
/* A transport inside this process. */
tx_t *tx_inproc(void);
void tx_destroy(tx_t *t);

/* The LCM instance under t, NULL in one process. */
lcm_t *tx_lcm_of(const tx_t *t);

/* Call handler(user, channel, data, len) for each message on a channel
 * matching pattern. queue: LCM's queue depth for it (0: LCM's default;
 * unused in one process). 0, or -1 (bad pattern, no memory, LCM refused). */
int tx_subscribe(tx_t *t, const char *pattern, tx_handler_t handler, void *user, int queue);

/* Send len bytes on channel. 0, or -1. */
int tx_publish(tx_t *t, const char *channel, const void *data, int len);

/* One process only: write every message published from now on to the LCM
 * event log at path, stamped with tx_set_utime()'s time. 0, or -1. */
int tx_log_open(tx_t *t, const char *path);
void tx_set_utime(tx_t *t, int64_t utime);
long tx_log_events(const tx_t *t);   /* messages written to the log */

/* Encode an lcm-gen message of type T (ftb_task_t ...) and publish it:
 * what T_publish() does, through t. 0, or -1. */
#define TX_PUBLISH(t, T, channel, msg)                                                  \
    __extension__({                                                                     \
        int n_ = T##_encoded_size(msg), rc_ = -1;                                       \
        void *b_ = tx_buffer((t), n_);                                                  \
        if (b_ && T##_encode(b_, 0, n_, msg) == n_)                                     \
            rc_ = tx_publish((t), (channel), b_, n_);                                   \
        rc_;                                                                            \
    })

/* A buffer of at least n bytes owned by t, valid until the next call
 * (TX_PUBLISH's; a handler must not publish the buffer it was given). */
void *tx_buffer(tx_t *t, int n);

#endif
