/* lockstep: which ticks a slow participant takes part in.
 *
 * Robots take part in every tick. A participant with a longer period (the
 * command center at the status rate, the camera at its frame rate) works on
 * and acks only the first tick of each of its periods, and the arena waits
 * for it on those ticks only; tick 0 (the start barrier) includes everyone.
 * Both sides call this one function so they always agree.
 */
#ifndef LOCKSTEP_H
#define LOCKSTEP_H

#include <math.h>
#include <stdint.h>

/* 1 if a participant with period period_ms works in tick `tick` of tick_ms:
 * tick 0, and every tick in which a new period begins. */
static inline int lockstep_takes_part(int32_t tick, int tick_ms, double period_ms)
{
    if (tick <= 0 || period_ms <= tick_ms)
        return 1;
    return floor(tick * (double)tick_ms / period_ms + 1e-9) !=
           floor((tick - 1) * (double)tick_ms / period_ms + 1e-9);
}

#endif
