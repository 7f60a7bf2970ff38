/* driver: runs a libFuzzer-style target (LLVMFuzzerTestOneInput) without
 * libFuzzer, which needs clang (this project builds with gcc). It feeds the
 * seed inputs given on the command line, then N mutations of them (bit
 * flips, byte changes, cuts, duplications, random bytes) from a fixed seed,
 * so a run is reproducible. Built with -fsanitize=address,undefined: any
 * memory error or undefined behaviour aborts with a report, exit != 0.
 *
 *   fuzz_<target> N SEED_FILE...     (N mutations; prints a one-line summary)
 * With a clang toolchain the same targets build with -fsanitize=fuzzer.
 */
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size);

#define MAX_INPUT 4096

static uint64_t rng_state = 0x243f6a8885a308d3ULL;
static uint64_t rnd(void)
{
    rng_state ^= rng_state << 13;
    rng_state ^= rng_state >> 7;
    rng_state ^= rng_state << 17;
    return rng_state;
}

static size_t mutate(uint8_t *buf, size_t n)
{
    int edits = 1 + (int)(rnd() % 4);
    for (int e = 0; e < edits; e++) {
        size_t at = n ? rnd() % n : 0;
        switch (rnd() % 6) {
        case 0: if (n) buf[at] ^= (uint8_t)(1u << (rnd() % 8)); break;          /* flip a bit */
        case 1: if (n) buf[at] = (uint8_t)rnd(); break;                           /* change a byte */
        case 2: n = at; break;                                                     /* cut the tail */
        case 3: if (n && n < MAX_INPUT) { memmove(buf + at + 1, buf + at, n - at); n++; } break; /* dup */
        case 4: if (n) { memmove(buf + at, buf + at + 1, n - at - 1); n--; } break;                /* drop */
        default: {                                                                 /* insert digits/punct */
            static const char pick[] = "0123456789-.:[]{},\n \"'#e";
            if (n < MAX_INPUT) { memmove(buf + at + 1, buf + at, n - at); buf[at] = (uint8_t)pick[rnd() % (sizeof pick - 1)]; n++; }
        }
        }
    }
    return n;
}

int main(int argc, char **argv)
{
    static uint8_t seeds[64][MAX_INPUT];
    static size_t seed_len[64];
    int n_seeds = 0;
    if (argc < 3) {
        fprintf(stderr, "usage: %s N SEED_FILE...\n", argv[0]);
        return 2;
    }
    long iterations = atol(argv[1]);
    for (int i = 2; i < argc && n_seeds < 64; i++) {
        FILE *f = fopen(argv[i], "rb");
        if (!f) {
            fprintf(stderr, "%s: cannot read %s\n", argv[0], argv[i]);
            return 2;
        }
        seed_len[n_seeds] = fread(seeds[n_seeds], 1, MAX_INPUT, f);
        fclose(f);
        LLVMFuzzerTestOneInput(seeds[n_seeds], seed_len[n_seeds]);
        n_seeds++;
    }
    static uint8_t buf[MAX_INPUT + 8];
    for (long k = 0; k < iterations; k++) {
        int s = (int)(rnd() % (uint64_t)n_seeds);
        memcpy(buf, seeds[s], seed_len[s]);
        size_t n = mutate(buf, seed_len[s]);
        LLVMFuzzerTestOneInput(buf, n);
    }
    printf("%s: %d seeds, %ld mutated inputs, no crash\n", argv[0], n_seeds, iterations);
    return 0;
}
