/* bench_physics: wall time per 10 ms control tick of the arena physics.
 *
 * For each substep (1 ms, 2 ms), solver (dWorldStep, dWorldQuickStep with
 * 10, 20 and 50 iterations) and robot count (1, 3, 10), prints microseconds of
 * wall time per 10 ms of simulated time, with every robot driving (a slow
 * mix of straight runs and turns, so there are also some robot-robot and
 * robot-wall contacts).  Then, per substep and solver, the accuracy of one
 * robot: heading drift and lateral drift over a ~1.1 m straight at duty 1,
 * and how far it creeps standing 10 s at duty 0.
 *
 * Build and run:
 *   gcc -std=c99 -Wall -Wextra -Werror -O2 -D_DEFAULT_SOURCE -Isim/arena -Icommon \
 *       tools/bench/bench_physics.c sim/arena/physics.c -lode -lm -o /tmp/bench_physics
 *   /tmp/bench_physics [sim_seconds, default 20]
 */
#include "physics.h"
#include "walls.h"

#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

/* physics.c's bench-only solver knob (not part of physics.h) */
void phys_tune(phys_world_t *w, int use_dworldstep, int qs_iterations);

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + ts.tv_nsec * 1e-9;
}

#define MAX_N 200

static double bench(int n, double substep, int use_step, int iters, int space, double sim_s, double *best)
{
    static phys_robot_cfg_t cfg[MAX_N];
    static phys_pose_t start[MAX_N];
    /* up to 10 robots two rows in a 3 m arena; more on a 600 mm grid (make bench-scale's) */
    int cols = n <= 10 ? 5 : (int)ceil(sqrt(n)), rows = (n + cols - 1) / cols;
    double side_x = n <= 10 ? 3000 : 600.0 * cols, side_y = n <= 10 ? 3000 : 600.0 * rows;
    phys_arena_cfg_t arena = { 0, side_x, 0, side_y, 1, WALLS_HEIGHT_MM, WALLS_THICKNESS_MM, substep, 0, space };
    for (int i = 0; i < n; i++) {
        cfg[i] = (phys_robot_cfg_t){ 30, 120, 10, 150, 100, 40, 0.5, 160, 25, 1.0, 1440 };
        start[i] = n <= 10 ? (phys_pose_t){ 400 + 550 * (i % 5), 700 + 1600 * (i / 5), 0.3 * i, 0, 0 }
                           : (phys_pose_t){ 300 + 600 * (i % cols), 300 + 600 * (i / cols), 0.3 * i, 0, 0 };
    }
    char err[200];
    phys_world_t *w = phys_create(&arena, n, cfg, start, err, sizeof err);
    if (!w) {
        fprintf(stderr, "phys_create: %s\n", err);
        exit(1);
    }
    phys_tune(w, use_step, iters);
    /* time in 10 chunks; this machine is a VM with noisy neighbours, so
     * report the mean and the best chunk */
    int ticks = (int)(sim_s / 0.01 + 0.5), chunk = ticks / 10 > 0 ? ticks / 10 : 1;
    double total = 0, t_chunk = now_s();
    *best = 1e30;
    for (int t = 0; t < ticks; t++) {
        for (int i = 0; i < n; i++) {
            /* alternate straight runs and turns */
            int phase = (t / 150 + i) % 3;
            double l = phase == 0 ? 1.0 : phase == 1 ? 0.4 : -0.6;
            double r = phase == 0 ? 1.0 : phase == 1 ? 1.0 : 0.6;
            phys_set_duty(w, i, l, r);
        }
        phys_advance(w, 0.01);
        if ((t + 1) % chunk == 0) {
            double t1 = now_s(), us = (t1 - t_chunk) / chunk * 1e6;
            if (us < *best) *best = us;
            total += t1 - t_chunk;
            t_chunk = t1;
        }
    }
    phys_destroy(w);
    return total / (ticks / chunk * chunk) * 1e6;
}

static void accuracy(double substep, int use_step, int iters)
{
    phys_robot_cfg_t cfg = { 30, 120, 10, 150, 100, 40, 0.5, 160, 25, 1.0, 1440 };
    phys_arena_cfg_t arena = { 0, 3000, 0, 3000, 1, WALLS_HEIGHT_MM, WALLS_THICKNESS_MM, substep, 0, PHYS_SPACE_AUTO };
    phys_pose_t start = { 500, 1500, 0, 0, 0 }, p0, p;
    phys_world_t *w = phys_create(&arena, 1, &cfg, &start, NULL, 0);
    phys_tune(w, use_step, iters);
    phys_advance(w, 0.5);
    phys_get_pose(w, 0, &p0);
    phys_advance(w, 10.0);
    phys_get_pose(w, 0, &p);
    double creep = hypot(p.x_mm - p0.x_mm, p.y_mm - p0.y_mm);
    p0 = p;
    phys_set_duty(w, 0, 1, 1);
    phys_advance(w, 7.0);
    phys_get_pose(w, 0, &p);
    printf("   heading drift %8.2e deg, lateral %8.2e mm over %.0f mm; standing creep %8.2e mm / 10 s\n",
           fabs(p.theta_rad - p0.theta_rad) * 180 / M_PI, fabs(p.y_mm - p0.y_mm), p.x_mm - p0.x_mm, creep);
    phys_destroy(w);
}

int main(int argc, char **argv)
{
    static const char usage[] = "usage: bench-physics [--spaces] [SIM_SECONDS]\n";
    double sim_s = 20.0;
    if (argc > 1 && (!strcmp(argv[1], "--help") || !strcmp(argv[1], "-h"))) {
        printf("%sWall time per 10 ms tick of the arena physics for 1, 3 and 10 robots, per substep\n"
               "and ODE solver, over SIM_SECONDS of simulated time (default 20); then the heading\n"
               "and lateral drift of one robot per solver (make bench uses it).\n"
               "--spaces: the simple space against sweep and prune, 1 to 200 robots (2 ms, dWorldStep).\n",
               usage);
        return 0;
    }
    if (argc > 1 && !strcmp(argv[1], "--spaces")) {
        if (argc > 2)
            sim_s = strtod(argv[2], NULL);
        if (!(sim_s > 0 && sim_s <= 3600)) {
            fprintf(stderr, "bench-physics: --spaces: expected a duration in (0, 3600] s\n%s", usage);
            return 2;
        }
        static const int sn[] = { 1, 3, 5, 8, 10, 20, 50, 100, 200 };
        printf("us of wall time per 10 ms tick, mean / best of 10 chunks (%.0f s simulated each), 2 ms dWorldStep\n"
               "robots   simple space    sweep and prune   (physics.c picks simple up to %d robots)\n",
               sim_s, PHYS_SIMPLE_SPACE_MAX);
        for (size_t j = 0; j < sizeof sn / sizeof sn[0]; j++) {
            double b1, b2, m1 = bench(sn[j], 0.002, 1, 0, PHYS_SPACE_SIMPLE, sim_s, &b1);
            double m2 = bench(sn[j], 0.002, 1, 0, PHYS_SPACE_SAP, sim_s, &b2);
            printf("%5d  %7.0f /%7.0f  %7.0f /%7.0f\n", sn[j], m1, b1, m2, b2);
            fflush(stdout);
        }
        return 0;
    }
    if (argc > 1) {
        char *end;
        sim_s = strtod(argv[1], &end);
        if (argc > 2 || end == argv[1] || *end || !(sim_s > 0 && sim_s <= 3600)) {
            fprintf(stderr, "bench-physics: '%s': expected a duration in (0, 3600] s\n%s", argv[argc > 2 ? 2 : 1], usage);
            return 2;
        }
    }
    static const int ns[3] = { 1, 3, 10 };
    static const double subs[2] = { 0.001, 0.002 };
    static const struct { const char *name; int step, iters; } solvers[] = {
        { "dWorldStep      ", 1, 0 },
        { "QuickStep 10 it ", 0, 10 },
        { "QuickStep 20 it ", 0, 20 },
        { "QuickStep 50 it ", 0, 50 },
    };
    printf("us of wall time per 10 ms tick, mean / best of 10 chunks (%.0f s simulated each)\n", sim_s);
    printf("default in physics.c: dWorldStep, substep as configured (2 ms recommended)\n");
    printf("substep  solver              1 robot       3 robots      10 robots\n");
    for (int s = 0; s < 2; s++)
        for (size_t k = 0; k < sizeof solvers / sizeof solvers[0]; k++) {
            printf("%4.0f ms  %s", subs[s] * 1e3, solvers[k].name);
            for (int j = 0; j < 3; j++) {
                double best, mean = bench(ns[j], subs[s], solvers[k].step, solvers[k].iters, 0, sim_s, &best);
                printf("  %5.1f /%5.1f", mean, best);
            }
            printf("\n");
            fflush(stdout);
        }
    printf("\naccuracy, 1 robot\n");
    for (int s = 0; s < 2; s++)
        for (size_t k = 0; k < sizeof solvers / sizeof solvers[0]; k++) {
            printf("%4.0f ms  %s", subs[s] * 1e3, solvers[k].name);
            accuracy(subs[s], solvers[k].step, solvers[k].iters);
        }
    return 0;
}
