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
 *   --help, -h        print the program's own usage to stdout and exit 0
 *
 * Each program passes its own usage text (what it does, the options it
 * takes, its exit codes); cli prints it for --help and names it on errors.
 *
 * From the environment (the launcher, tools/launch/run.py, sets them):
 *   FTB_RUN_ID        the run's identity, a signed 64-bit decimal; every
 *                     lockstep message carries it (sim_tick_t.run_id,
 *                     sim_ack_t.run_id) and a message of another run is
 *                     counted and ignored. Unset: 0 (a run started by hand).
 *   LCM_DEFAULT_URL   the bus, if --lcm is not given.
 *
 * cli_parse() also makes the process die with its parent (proc.h), so that
 * no process of a run outlives its launcher.
 */
#ifndef CLI_H
#define CLI_H

#include <stdint.h>

#include "cli_table.h"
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
    int64_t run_id;        /* FTB_RUN_ID, 0 if unset */
} cli_t;

/* Parse argv and the environment. --help or -h: print usage (the
 * program's own text, which starts "usage: prog ...") and the environment
 * variables to stdout and exit 0. A bad option or a bad FTB_RUN_ID: print
 * "prog: what is wrong", the usage's first line and a --help hint to
 * stderr and exit 2. */
void cli_parse(cli_t *c, int argc, char **argv, const char *prog, const char *usage);

/* Load c->scenario into s with the overrides applied; on error print
 * "prog: file:line: field: what" and exit 2. */
void cli_load_scenario(const cli_t *c, scenario_t *s, const char *prog);

#endif
