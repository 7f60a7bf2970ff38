/* logger_unbounded: LD_PRELOAD shim for lcm-logger (LCM 1.3.1) that lifts
 * the 30-message limit of its subscription queue.
 *
 * LCM's udpm provider queues at most 30 received-but-unhandled messages per
 * subscription and silently drops the newest beyond that. lcm-logger 1.3.1
 * keeps that default, so whenever its main thread is not scheduled for a
 * few milliseconds while a lockstep run goes at SPEED=max (20,000 messages
 * a second and more) it loses a burst of messages: measured 25-900 of 4300
 * ticks per run. This shim wraps lcm_subscribe() and sets the queue
 * capacity of each subscription to 0, which LCM defines as unlimited; the
 * logger's own writer queue (lcm-logger -m, 100 MB) then bounds the memory.
 * Nothing else of lcm-logger changes. tools/launch/run.py preloads it.
 */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <lcm/lcm.h>
#include <stddef.h>

lcm_subscription_t *lcm_subscribe(lcm_t *lcm, const char *channel, lcm_msg_handler_t handler,
                                  void *userdata)
{
    typedef lcm_subscription_t *(*subscribe_fn)(lcm_t *, const char *, lcm_msg_handler_t, void *);
    subscribe_fn real = (subscribe_fn)dlsym(RTLD_NEXT, "lcm_subscribe");
    if (!real)
        return NULL;
    lcm_subscription_t *sub = real(lcm, channel, handler, userdata);
    if (sub)
        lcm_subscription_set_queue_capacity(sub, 0);
    return sub;
}
