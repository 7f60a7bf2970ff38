/* scenario-check: validate a scenario file and print what the launcher needs.
 *
 *   scenario-check FILE          exit 0 and print "ok: FILE" if valid
 *   scenario-check --info FILE   also print name=, seed=, duration_s=, robots= lines
 *   scenario-check --json FILE   print the world as JSON instead (scenario_json.h)
 *   scenario-check --keys FILE   print every key the loader asked for or allowed while
 *                                reading FILE, with kind, limits and default (tab-separated)
 *
 * On an invalid file it prints "file:line: field: what is wrong" and exits 2.
 */
#include <math.h>
#include <stdio.h>
#include <string.h>

#include "scenario.h"
#include "scenario_json.h"

/* --keys: one line per key the loader asked about: path, key, kind,
 * required, lo, hi, default ("-" where none), tab-separated, in order. */
static void print_key(void *ctx, const yc_note_t *n)
{
    (void)ctx;
    printf("%s\t%s\t%s\t%d\t", n->path[0] ? n->path : "(top)", n->key, n->kind, n->required);
    if (n->has_limits)
        printf("%.17g\t%.17g\t", n->lo, n->hi);
    else
        printf("-\t-\t");
    if (n->has_default)
        printf("%.17g\n", n->def);
    else
        printf("-\n");
}

int main(int argc, char **argv)
{
    static scenario_t s;
    if (argc == 2 && (!strcmp(argv[1], "--help") || !strcmp(argv[1], "-h"))) {
        printf("usage: scenario-check [--info | --json | --keys] FILE\n"
               "Validate a scenario file as the launcher does before anything starts.\n"
               "  FILE          exit 0 and print \"ok: FILE\" if it is valid\n"
               "  --info FILE   print name=, seed=, duration_s=, tick_ms=, robots=, camera=, status_period_ms=,\n"
               "                radio_period_ms=, firmware= (id:target:board:modes of each AVR robot, modes\n"
               "                comma-separated), mqtt= (ids), grid=, formation= (ids), lf= (ids),\n"
               "                starts= lines\n"
               "  --json FILE   print the world as loaded (arena, grid, tags, robots, camera) as JSON\n"
               "  --keys FILE   print each key the loader asked for or allowed while reading FILE:\n"
               "                path, key, kind, required, lo, hi, default (tab-separated; '-': none)\n"
               "An invalid file prints \"file:line: field: what is wrong\" and exits 2.\n");
        return 0;
    }
    int info = argc == 3 && strcmp(argv[1], "--info") == 0;
    int json = argc == 3 && strcmp(argv[1], "--json") == 0;
    int keys = argc == 3 && strcmp(argv[1], "--keys") == 0;
    if (argc != 2 + info + json + keys || (!info && !json && !keys && argv[1][0] == '-')) {
        fprintf(stderr, "usage: scenario-check [--info | --json | --keys] FILE\n");
        return 2;
    }
    char err[512];
    if (scenario_load_noting(&s, argv[2 - !(info || json || keys)], err, sizeof err, keys ? print_key : NULL, NULL)) {
        fprintf(stderr, "%s\n", err);
        return 2;
    }
    if (json)
        return scenario_write_json(&s, stdout) ? 1 : 0;
    if (keys)
        return 0;
    if (!info) {
        printf("ok: %s\n", argv[1]);
        return 0;
    }
    printf("name=%s\nseed=%llu\nduration_s=%g\ntick_ms=%d\nrobots=", s.name,
           (unsigned long long)s.seed, s.duration_s, s.tick_ms);
    for (int i = 0; i < s.n_robots; i++)
        printf("%s%d", i ? " " : "", s.robots[i].id);
    printf("\ncamera=%d\nstatus_period_ms=%d\nradio_period_ms=%d\nfirmware=", s.camera.enabled, s.status_period_ms,
           s.radio.enabled ? (int)lround(s.radio.period_ms) : 0);
    for (int i = 0, first = 1; i < s.n_robots; i++)   /* id:target:board:modes of each AVR robot */
        if (s.robots[i].firmware[0]) {
            char modes[128];
            scenario_mode_names(s.robots[i].modes, modes, sizeof modes);
            printf("%s%d:%s:%s:%s", first ? "" : " ", s.robots[i].id, s.robots[i].firmware, s.robots[i].board, modes);
            first = 0;
        }
    printf("\nmqtt=");   /* the robots behind a relay and the broker (link: mqtt) */
    for (int i = 0, first = 1; i < s.n_robots; i++)
        if (s.robots[i].link == SCN_LINK_MQTT) {
            printf("%s%d", first ? "" : " ", s.robots[i].id);
            first = 0;
        }
    /* what an AVR image is built with (make GRID= START=, mk/avr.mk): the grid, each robot's start */
    printf("\ngrid=");
    if (s.grid.enabled)
        printf("%d %d %ld %ld %ld", s.grid.cols, s.grid.rows, lround(s.grid.cell_mm), lround(s.grid.origin_x_mm),
               lround(s.grid.origin_y_mm));
    printf("\nformation=");   /* its target and followers: they start on their known poses (paper 000) */
    if (s.formation.enabled) {
        printf("%d", s.formation.target_id);
        for (int i = 0; i < s.formation.n_followers; i++)
            printf(" %d", s.formation.follower_id[i]);
    }
    printf("\nlf=");   /* the leader_follower section's leader and followers: they start on their known poses */
    if (s.lf.enabled) {
        printf("%d", s.lf.leader_id);
        for (int i = 0; i < s.lf.n_followers; i++)
            printf(" %d", s.lf.followers[i].id);
    }
    printf("\nstarts=");
    for (int i = 0; i < s.n_robots; i++)   /* id:x_mm:y_mm:theta_mrad */
        printf("%s%d:%ld:%ld:%ld", i ? " " : "", s.robots[i].id, lround(s.robots[i].x_mm), lround(s.robots[i].y_mm),
               lround(s.robots[i].theta_rad * 1000.0));
    printf("\n");
    return 0;
}
