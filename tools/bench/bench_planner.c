/* bench-planner: paper 003's path tracing (D1) against the optimal planner
 * on random grids, and the multi-robot planner on random teams.
 *
 * Usage: bench-planner [--grids N] [--seed S] [--density P] [--robots K]
 *
 * Each grid is paper 003's 7 x 7 with every cell restricted with
 * probability P (default 0.2) and a random free source and destination.
 * For every grid where BFS finds a path, D1 is run too; D1's path is
 * checked (4-connected, restricted cells avoided, src to dst), and its
 * length is compared with the shortest. Then N random teams of K robots
 * (default 3, paper 003's team) with random free starts and goals are
 * planned together; every plan is checked for one robot per cell at every
 * step, and its makespan compared with the longest single-robot shortest
 * path (a lower bound). Exit status 1 if any path or plan breaks a rule.
 * All figures are ours: paper 003 reports no planner numbers.
 */
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "err.h"
#include "gridplan.h"
#include "rng.h"

static int usage(FILE *f, int code)
{
    fprintf(f, "usage: bench-planner [--grids N] [--seed S] [--density P] [--robots K]\n"
               "  paper 003's D1 path tracing against BFS on N random 7x7 grids (default 1000)\n"
               "  with cells restricted with probability P (default 0.2), then N teams of K\n"
               "  robots (default 3) through the multi-robot planner; seed S (default 1)\n");
    return code;
}

static gridplan_cell_t random_free(rng_t *r, const gridplan_map_t *m)
{
    for (;;) {
        gridplan_cell_t c = { (int8_t)(rng_u64(r) % m->cols), (int8_t)(rng_u64(r) % m->rows) };
        if (gridplan_free(m, c.col, c.row))
            return c;
    }
}

/* 1 if path[0..n-1] goes from src to dst in 4-connected steps over free cells. */
static int path_ok(const gridplan_map_t *m, const gridplan_cell_t *p, int n, gridplan_cell_t src,
                   gridplan_cell_t dst)
{
    if (n < 1 || p[0].col != src.col || p[0].row != src.row || p[n - 1].col != dst.col ||
        p[n - 1].row != dst.row)
        return 0;
    for (int i = 0; i < n; i++) {
        if (!gridplan_free(m, p[i].col, p[i].row))
            return 0;
        if (i && abs(p[i].col - p[i - 1].col) + abs(p[i].row - p[i - 1].row) != 1)
            return 0;
    }
    return 1;
}

static gridplan_multi_t plan;

int main(int argc, char **argv)
{
    long grids = 1000, seed = 1, robots = 3;
    double density = 0.2;
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i], *v = i + 1 < argc ? argv[i + 1] : NULL;
        char *end = NULL;
        if (!strcmp(a, "--help") || !strcmp(a, "-h"))
            return usage(stdout, 0);
        if (!v)
            return usage(stderr, 2);
        if (!strcmp(a, "--grids"))
            grids = strtol(v, &end, 10);
        else if (!strcmp(a, "--seed"))
            seed = strtol(v, &end, 10);
        else if (!strcmp(a, "--robots"))
            robots = strtol(v, &end, 10);
        else if (!strcmp(a, "--density"))
            density = strtod(v, &end);
        else
            return usage(stderr, 2);
        if (!end || *end || grids < 1 || robots < 1 || robots > GRIDPLAN_MAX_ROBOTS ||
            density < 0 || density > 0.6) {
            fprintf(stderr, "bench-planner: %s %s: out of range\n", a, v);
            return 2;
        }
        i++;
    }
    rng_t r;
    rng_init(&r, (uint64_t)seed, 3003);
    gridplan_map_t m;
    static gridplan_cell_t p[1024], q[1024];
    long reachable = 0, d1_fail = 0, d1_equal = 0, broken = 0, d1_extra_total = 0, d1_extra_max = 0;
    long d1_cells = 0, bfs_cells = 0;
    for (long g = 0; g < grids; g++) {
        gridplan_map_init(&m, 7, 7);
        for (int row = 0; row < 7; row++)
            for (int col = 0; col < 7; col++)
                m.blocked[row][col] = rng_uniform(&r) < density;
        m.blocked[0][0] = 0;   /* at least one free cell */
        gridplan_cell_t src = random_free(&r, &m), dst = random_free(&r, &m);
        int nb = gridplan_bfs(&m, src, dst, q, 1024);
        int nd = gridplan_trace(&m, src, dst, p, 1024);
        if (nb < 0) {
            if (nd >= 0)   /* D1 found a way BFS says does not exist */
                broken++;
            continue;
        }
        reachable++;
        if (nd < 0) {
            d1_fail++;
            continue;
        }
        if (!path_ok(&m, p, nd, src, dst) || nd < nb) {
            broken++;
            continue;
        }
        d1_cells += nd;
        bfs_cells += nb;
        d1_equal += nd == nb;
        d1_extra_total += nd - nb;
        if (nd - nb > d1_extra_max)
            d1_extra_max = nd - nb;
    }
    long solved = reachable - d1_fail;
    printf("D1 vs BFS on %ld random 7x7 grids (density %.2f, seed %ld; figures ours):\n", grids, density,
           seed);
    printf("  a path exists: %ld   D1 fails on %ld of them (%.1f %%)\n", reachable, d1_fail,
           reachable ? 100.0 * d1_fail / reachable : 0.0);
    printf("  where D1 succeeds: shortest in %.1f %%, mean %.2f extra moves, worst +%ld; "
           "total %ld cells vs %ld (+%.1f %%)\n",
           solved ? 100.0 * d1_equal / solved : 0.0, solved ? (double)d1_extra_total / solved : 0.0,
           d1_extra_max, d1_cells, bfs_cells, bfs_cells ? 100.0 * (d1_cells - bfs_cells) / bfs_cells : 0.0);

    long teams = 0, planned = 0, invalid = 0, makespan = 0, bound = 0;
    for (long g = 0; g < grids; g++) {
        gridplan_map_init(&m, 7, 7);
        for (int row = 0; row < 7; row++)
            for (int col = 0; col < 7; col++)
                m.blocked[row][col] = rng_uniform(&r) < density / 2;
        gridplan_cell_t s[GRIDPLAN_MAX_ROBOTS], t[GRIDPLAN_MAX_ROBOTS];
        int n = (int)robots, ok = 1, lb = 0;
        gridplan_map_t taken = m;   /* distinct starts, distinct goals */
        for (int i = 0; i < n; i++) {
            s[i] = random_free(&r, &taken);
            taken.blocked[s[i].row][s[i].col] = 1;
        }
        taken = m;
        for (int i = 0; i < n; i++) {
            t[i] = random_free(&r, &taken);
            taken.blocked[t[i].row][t[i].col] = 1;
        }
        for (int i = 0; i < n && ok; i++) {
            int len = gridplan_bfs(&m, s[i], t[i], q, 1024);
            ok = len > 0;
            if (len > lb)
                lb = len;
        }
        if (!ok)
            continue;   /* some robot cannot reach its goal even alone */
        teams++;
        if (gridplan_multi(&m, n, s, t, &plan))
            continue;
        planned++;
        if (!gridplan_multi_valid(&plan))
            invalid++;
        makespan += plan.len - 1;
        bound += lb - 1;
    }
    printf("multi-robot planner, %ld teams of %ld where each robot alone can reach its goal:\n",
           teams, robots);
    printf("  planned %ld (%.1f %%), cell conflicts in plans: %ld, makespan %.2f steps vs lower "
           "bound %.2f\n", planned, teams ? 100.0 * planned / teams : 0.0, invalid,
           planned ? (double)makespan / planned : 0.0, planned ? (double)bound / planned : 0.0);
    if (broken || invalid) {
        fprintf(stderr, "bench-planner: %ld D1 paths and %ld plans break the rules\n", broken, invalid);
        return 1;
    }
    return 0;
}
