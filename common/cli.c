/* cli: see cli.h. */
#include "cli.h"
#include "proc.h"

#include <errno.h>
#include <getopt.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

typedef struct {
    const char *prog;
    const char *text;   /* the program's usage, first line "usage: ..." */
} usage_t;

static void usage(const usage_t *u, const char *why)
{
    exit(cli_refuse(u->prog, u->text, why));
}

/* Printed after every program's own text on --help. */
#define ENVIRONMENT "environment: FTB_RUN_ID (the run's 64-bit identity; tools/launch/run.py sets it), " \
                    "LCM_DEFAULT_URL (the bus if --lcm is not given)\n"

/* FTB_RUN_ID: a signed 64-bit decimal; unset or empty is 0. */
static int64_t run_id_from_env(const usage_t *u)
{
    const char *s = getenv("FTB_RUN_ID");
    if (!s || !*s)
        return 0;
    char *end;
    errno = 0;
    long long v = strtoll(s, &end, 10);
    if (end == s || *end || errno == ERANGE) {
        char why[160];
        snprintf(why, sizeof why, "FTB_RUN_ID: '%.40s' is not a signed 64-bit decimal", s);
        usage(u, why);
    }
    return (int64_t)v;
}

static double number(const usage_t *u, const char *opt, const char *s, double lo, double hi)
{
    char *end;
    double v = strtod(s, &end);
    if (end == s || *end || v < lo || v > hi) {
        char why[160];
        snprintf(why, sizeof why, "%s: '%s' is not a number in [%g, %g]", opt, s, lo, hi);
        usage(u, why);
    }
    return v;
}

void cli_parse(cli_t *c, int argc, char **argv, const char *prog_name, const char *usage_text)
{
    const usage_t u = { prog_name, usage_text };
    static const struct option opts[] = {
        { "scenario", required_argument, 0, 's' }, { "lcm", required_argument, 0, 'l' },
        { "id", required_argument, 0, 'i' },       { "speed", required_argument, 0, 'v' },
        { "duration", required_argument, 0, 'd' }, { "seed", required_argument, 0, 'e' },
        { "summary", required_argument, 0, 'o' },  { "quiet", no_argument, 0, 'q' },
        { "help", no_argument, 0, 'h' },           { 0, 0, 0, 0 } };
    memset(c, 0, sizeof *c);
    c->duration_s = -1;
    c->seed = -1;
    c->lcm_url = getenv("LCM_DEFAULT_URL");
    int ch;
    opterr = 0;
    optind = 1;
    while ((ch = getopt_long(argc, argv, "h", opts, NULL)) != -1) {
        switch (ch) {
        case 'h':
            fputs(usage_text, stdout);
            fputs(ENVIRONMENT, stdout);
            exit(0);
        case 's': c->scenario = optarg; break;
        case 'l': c->lcm_url = optarg; break;
        case 'i':
            for (char *tok = strtok(optarg, ","); tok; tok = strtok(NULL, ",")) {
                if (c->n_ids == SCN_MAX_ROBOTS)
                    usage(&u, "--id: too many robots");
                c->ids[c->n_ids++] = (int)number(&u, "--id", tok, 1, SCN_MAX_ROBOT_ID);
            }
            break;
        case 'v': c->speed = strcmp(optarg, "max") ? number(&u, "--speed", optarg, 0.01, 1000) : 0; break;
        case 'd': c->duration_s = number(&u, "--duration", optarg, 0.01, 86400); break;
        case 'e': c->seed = (long long)number(&u, "--seed", optarg, 0, 4294967295.0); break;
        case 'o': c->summary = optarg; break;
        case 'q': c->quiet = 1; break;
        default: {
            char why[120];
            snprintf(why, sizeof why, "unknown or incomplete option '%s'", argv[optind - 1]);
            usage(&u, why);
        }
        }
    }
    if (optind < argc) {
        char why[160];
        snprintf(why, sizeof why, "unexpected argument '%s'", argv[optind]);
        usage(&u, why);
    }
    if (!c->scenario)
        usage(&u, "--scenario is required");
    if (!c->lcm_url)
        c->lcm_url = "udpm://239.255.76.67:7667?ttl=0";
    c->run_id = run_id_from_env(&u);
    proc_die_with_parent(prog_name);
}

void cli_load_scenario(const cli_t *c, scenario_t *s, const char *prog)
{
    char err[512];
    if (scenario_load(s, c->scenario, err, sizeof err)) {
        fprintf(stderr, "%s: %s\n", prog, err);
        exit(2);
    }
    if (c->duration_s >= 0)
        s->duration_s = c->duration_s;
    if (c->seed >= 0)
        s->seed = (uint64_t)c->seed;
}
