/* cli: the command-line options shared by the host processes
 * (arena, robot, command center), parsed one way for all of them.
 *
 *   --scenario FILE   scenario to load (required)
 *   --lcm URL         LCM provider URL (default: LCM_DEFAULT_URL or udpm ttl=0)
 *   --id N[,N...]     robot id(s) this process hosts (robot processes)
 *   --speed S         "max" or a factor of real time (arena)
 *   --duration S      override duration_s (arena)
 *   --seed N          override seed (arena)
 *   --summary FILE    where to write summary.json (arena)
 *   --quiet           no progress output
 */
#ifndef CLI_H
#define CLI_H

#include "scenario.h"

typedef struct {
    const char *scenario;
    const char *lcm_url;
    int ids[SCN_MAX_ROBOTS];   /* --id list */
    int n_ids;
    double speed;          /* 0 = max */
    double duration_s;     /* < 0: scenario's */
    long long seed;        /* < 0: scenario's */
    const char *summary;
    int quiet;
} cli_t;

/* Parse argv; on a bad option print usage naming prog and exit 2. */
void cli_parse(cli_t *c, int argc, char **argv, const char *prog);

/* Load c->scenario into s with the overrides applied; on error print
 * "prog: file:line: field: what" and exit 2. */
void cli_load_scenario(const cli_t *c, scenario_t *s, const char *prog);

#endif
