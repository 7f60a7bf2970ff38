/* rng: deterministic random streams for the simulator's faults and noise.
 *
 * One master seed (the scenario's) gives every random source its own
 * stream: rng_init(&r, seed, stream) mixes the two with splitmix64, so
 * adding a source never shifts the numbers another source draws, and the
 * same seed gives the same run. splitmix64 (Steele, Lea & Flood 2014) passes
 * BigCrush and is plenty for noise; the state is one uint64 per stream.
 */
#ifndef RNG_H
#define RNG_H

#include <math.h>
#include <stdint.h>

typedef struct {
    uint64_t state;
} rng_t;

static inline uint64_t rng_u64(rng_t *r)
{
    uint64_t z = (r->state += 0x9e3779b97f4a7c15ULL);
    z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
    z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
    return z ^ (z >> 31);
}

/* Stream `stream` of master seed `seed`. */
static inline void rng_init(rng_t *r, uint64_t seed, uint64_t stream)
{
    r->state = seed;
    r->state = rng_u64(r) ^ (stream * 0xd1b54a32d192ed03ULL);
    (void)rng_u64(r);
}

/* Uniform in [0, 1). */
static inline double rng_uniform(rng_t *r) { return (double)(rng_u64(r) >> 11) * 0x1.0p-53; }

/* Standard normal (Box-Muller; two uniforms per draw, no cached state). */
static inline double rng_normal(rng_t *r)
{
    double u1 = 1.0 - rng_uniform(r), u2 = rng_uniform(r);
    return sqrt(-2.0 * log(u1)) * cos(2.0 * M_PI * u2);
}

#endif
