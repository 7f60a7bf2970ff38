/* bench-kinematic: wall time per robot-tick of the two physics backends.
 *
 * For N robots on a lattice (400 mm apart, in walls sized to N), each
 * driving a slow mix of straight runs and turns (so some touch), it times
 * 10 ms control ticks of phys_advance() with ODE (dWorldStep, 2 ms
 * substeps: the arena's default) and with the kinematic backend (1 ms
 * steps: the paper-002 step), and prints microseconds per robot-tick, best
 * of 5 chunks, and the ratio. ODE is run up to 30 robots (its collision
 * space is O(N^2)); the kinematic backend up to 1000, to show it stays O(N).
 *
 *   bench-kinematic [sim_seconds per case, default 5]
 */
#include "physics.h"
#include "walls.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + ts.tv_nsec * 1e-9;
}

/* us of wall time per robot-tick, best of 5 chunks */
static double bench(int n, int kinematic, double sim_s)
{
    int side = (int)ceil(sqrt((double)n));
    double span = 400.0 * side + 400.0;
    phys_arena_cfg_t arena = { 0, span, 0, span, 1, WALLS_HEIGHT_MM, WALLS_THICKNESS_MM, kinematic ? 0.001 : 0.002, kinematic, PHYS_SPACE_AUTO };
    phys_robot_cfg_t *cfg = calloc((size_t)n, sizeof *cfg);
    phys_pose_t *start = calloc((size_t)n, sizeof *start);
    if (!cfg || !start) {
        fprintf(stderr, "bench-kinematic: out of memory\n");
        exit(1);
    }
    for (int i = 0; i < n; i++) {
        cfg[i] = (phys_robot_cfg_t){ 30, 120, 10, 150, 100, 40, 0.5, 160, 25, 1.0, 1440 };
        start[i] = (phys_pose_t){ 400.0 + 400.0 * (i % side), 400.0 + 400.0 * (i / side), 0.3 * i, 0, 0 };
    }
    char err[200];
    phys_world_t *w = phys_create(&arena, n, cfg, start, err, sizeof err);
    if (!w) {
        fprintf(stderr, "bench-kinematic: phys_create: %s\n", err);
        exit(1);
    }
    int ticks = (int)(sim_s / 0.01 + 0.5), chunk = ticks / 5 > 0 ? ticks / 5 : 1;
    double best = 1e30, t0 = now_s();
    for (int t = 0; t < ticks; t++) {
        for (int i = 0; i < n; i++) {
            int phase = (t / 150 + i) % 3;
            phys_set_duty(w, i, phase == 0 ? 1.0 : phase == 1 ? 0.4 : -0.6, phase == 2 ? 0.6 : 1.0);
        }
        phys_advance(w, 0.01);
        if ((t + 1) % chunk == 0) {
            double t1 = now_s(), us = (t1 - t0) / chunk * 1e6 / n;
            if (us < best)
                best = us;
            t0 = t1;
        }
    }
    phys_destroy(w);
    free(cfg);
    free(start);
    return best;
}

int main(int argc, char **argv)
{
    if (argc > 1 && (!strcmp(argv[1], "--help") || !strcmp(argv[1], "-h"))) {
        printf("usage: bench-kinematic [sim_seconds per case, default 5]\n"
               "us of wall time per robot-tick (10 ms) of phys_advance: ODE (dWorldStep, 2 ms substeps)\n"
               "against the kinematic backend (1 ms steps), best of 5 chunks, and the ratio.\n");
        return 0;
    }
    double sim_s = argc > 1 ? atof(argv[1]) : 5.0;
    if (!(sim_s > 0) || sim_s > 3600) {
        fprintf(stderr, "bench-kinematic: sim_seconds %s must be in (0, 3600]\n", argv[1]);
        return 2;
    }
    static const int ns[] = { 3, 10, 30, 100, 300, 1000 };
    printf("physics per robot-tick (10 ms of simulated time), us of wall time, best of 5 chunks of %.0f s\n", sim_s);
    printf("  robots   ODE (2 ms dWorldStep)   kinematic (1 ms)   ODE / kinematic\n");
    for (size_t k = 0; k < sizeof ns / sizeof ns[0]; k++) {
        int n = ns[k];
        double kin = bench(n, 1, sim_s);
        if (n <= 30) {
            double ode = bench(n, 0, sim_s);
            printf("  %6d   %21.2f   %16.3f   %14.0fx\n", n, ode, kin, ode / kin);
        } else {
            printf("  %6d   %21s   %16.3f   %15s\n", n, "-", kin, "-");
        }
        fflush(stdout);
    }
    return 0;
}
