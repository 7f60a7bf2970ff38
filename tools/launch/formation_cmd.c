/* formation-cmd: switch a running formation by hand (paper 000's A9 from a
 * user): publish one FORMATION_CMD (lcmtypes/formation_cmd_t.lcm) with a
 * built-in shape, the scenario's slots and spacings, on a run's bus.
 *
 *   formation-cmd --scenario FILE --shape line|column|wedge|diamond
 *                 [--run DIR | --lcm URL] [--seq N] [--listen S]
 *
 * --run DIR: the run folder gives the bus (bus.url), the run id (run.id)
 * and the key (run.key) it signs the command with, as the controller
 * CTL_FCMD (common/bus_auth.h); without its key the robots and the command
 * center drop an unsigned command.
 *
 * It listens up to --listen seconds of wall time (default 2) for the run's
 * SIM_TICK and FORMATION_CMD: the command is stamped with the newest tick's
 * time (so the robots take it at the next tick, the lockstep rule) and
 * numbered one after the newest seq heard (--seq N: that number instead),
 * so the followers and the command center take it as the newest decision.
 * Heard nothing: stamped 0, seq 1 unless given. Prints what it sent.
 * --print: no bus; print the command's slots (one JSON line: formation,
 * robot_id, forward_mm, left_mm, net) and exit (how a tool reads a shape's
 * offsets from their one definition, formation_make()).
 * Exit 0 sent, 2 bad arguments or scenario, 3 LCM error.
 */
#include <lcm/lcm.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "bus_auth.h"
#include "bus.h"
#include "bus_filter.h"
#include "cli_table.h"
#include "formation.h"
#include "formation_plan.h"
#include "ftb_formation_cmd_t.h"
#include "ftb_sim_tick_t.h"

static const char USAGE[] =
    "usage: formation-cmd --scenario FILE --shape line|column|wedge|diamond [--run DIR | --lcm URL] [--seq N]\n"
    "                     [--listen S] [--print]\n"
    "Publish one FORMATION_CMD on a run's bus: the shape with the scenario's followers and spacings,\n"
    "stamped with the newest SIM_TICK heard and numbered after the newest FORMATION_CMD heard in\n"
    "--listen seconds (default 2; --seq N: that number). --run runs/<run>: that run's bus, id and key\n"
    "(bus.url, run.id, run.key: the command is signed with it; a run takes no unsigned command).\n"
    "--print: no bus; print the command's slots as one JSON line (formation, robot_id, forward_mm,\n"
    "left_mm, net) and exit.\n"
    "Exit 0 sent, 2 bad arguments or scenario, 3 LCM error.\n";

static struct {
    int64_t utime;       /* newest SIM_TICK time heard [us], -1 none */
    int have_seq;
    int16_t seq;         /* newest FORMATION_CMD seq heard */
} heard = { -1, 0, 0 };

static void on_tick(const lcm_recv_buf_t *rb, const char *ch, void *u)
{
    (void)ch; (void)u;
    ftb_sim_tick_t t;
    if (ftb_sim_tick_t_decode(rb->data, 0, (int)rb->data_size, &t) < 0)
        return;
    if (t.tick > 0 && t.utime > heard.utime)
        heard.utime = t.utime;
    ftb_sim_tick_t_decode_cleanup(&t);
}

static void on_cmd(const lcm_recv_buf_t *rb, const char *ch, void *u)
{
    (void)ch; (void)u;
    ftb_formation_cmd_t m;
    if (ftb_formation_cmd_t_decode(rb->data, 0, (int)rb->data_size, &m) < 0)
        return;
    if (!heard.have_seq || (int16_t)(m.seq - heard.seq) > 0)
        heard.seq = m.seq;
    heard.have_seq = 1;
}

/* A line of dir/name into out; 0, or -1. */
static int read_line(const char *dir, const char *name, char *out, size_t len)
{
    char path[1024];
    snprintf(path, sizeof path, "%s/%s", dir, name);
    FILE *f = fopen(path, "r");
    int ok = f && fgets(out, (int)len, f) != NULL;
    if (f)
        fclose(f);
    out[ok ? strcspn(out, "\r\n") : 0] = '\0';
    return ok && out[0] ? 0 : -1;
}

/* --run DIR: its bus into url, its run id and key into the environment bus_auth reads */
static int run_folder(const char *dir, char *url, size_t len)
{
    char id[32], key[1024];
    if (read_line(dir, "bus.url", url, len) || read_line(dir, "run.id", id, sizeof id)) {
        fprintf(stderr, "formation-cmd: --run %s: no bus.url or run.id there (a run folder of tools/launch/run.py?)\n", dir);
        return -1;
    }
    snprintf(key, sizeof key, "%s/run.key", dir);
    setenv("FTB_RUN_ID", id, 1);
    if (access(key, F_OK) == 0)
        setenv("FTB_RUN_KEY", key, 1);
    return 0;
}

int main(int argc, char **argv)
{
    static scenario_t scn;
    static const char *const shapes[] = { "line", "column", "wedge", "diamond", NULL };
    const char *path = NULL, *shape = NULL, *url = getenv("LCM_DEFAULT_URL");
    const char *run_dir = NULL, *listen = NULL;
    static char run_url[512];
    int seq = -1, print_only = 0;
    double listen_s = 2.0;
    const cli_opt_t opts[] = {
        {.name = "--scenario", .str = &path},
        {.name = "--shape", .str = &shape},
        {.name = "--lcm", .str = &url},
        {.name = "--run", .str = &run_dir},
        {.name = "--seq", .num = &seq, .lo = 0, .hi = 32767},
        {.name = "--listen", .str = &listen},
        {.name = "--print", .flag = &print_only},
        {0},
    };
    int rc = cli_options(argc, argv, "formation-cmd", USAGE, opts);
    if (rc >= 0)
        return rc;
    int kind = 0;
    for (int k = 0; shape && shapes[k]; k++)
        if (!strcmp(shape, shapes[k]))
            kind = FORMATION_LINE + k;
    char *end = NULL;
    if (listen)
        listen_s = strtod(listen, &end);
    if (!path)
        return cli_refuse("formation-cmd", USAGE, "--scenario FILE is missing");
    if (!kind)
        return cli_refuse("formation-cmd", USAGE, "--shape: line, column, wedge or diamond");
    if (listen && (end == listen || *end || !(listen_s >= 0 && listen_s <= 60)))
        return cli_refuse("formation-cmd", USAGE, "--listen: seconds in 0..60");
    char err[512];
    formation_plan_t plan;
    if (scenario_load(&scn, path, err, sizeof err) != 0) {
        fprintf(stderr, "%s\n", err);
        return 2;
    }
    if (formation_plan_init(&plan, &scn) != 0) {
        fprintf(stderr, "formation-cmd: %s has no formation section\n", path);
        return 2;
    }
    if (print_only) {
        ftb_formation_cmd_t m;
        plan.formation = kind;
        if (formation_plan_command(&plan, 0, &m) != 0)
            return 2;
        int cols[4][SCN_MAX_SLOTS];
        static const char *const names[4] = { "robot_id", "forward_mm", "left_mm", "net" };
        for (int i = 0; i < m.n_slots; i++) {
            cols[0][i] = m.robot_id[i];
            cols[1][i] = m.forward_mm[i];
            cols[2][i] = m.left_mm[i];
            cols[3][i] = m.net[i];
        }
        printf("{\"formation\": %d", (int)m.formation);
        for (int k = 0; k < 4; k++) {
            printf(", \"%s\": [", names[k]);
            for (int i = 0; i < m.n_slots; i++)
                printf("%s%d", i ? ", " : "", cols[k][i]);
            printf("]");
        }
        printf("}\n");
        return 0;
    }
    if (run_dir && run_folder(run_dir, run_url, sizeof run_url))
        return 2;
    if (run_dir)
        url = run_url;
    if (bus_auth_start("CTL_FCMD", "formation-cmd"))
        return 2;
    lcm_t *lcm = lcm_create(url ? url : "udpm://239.255.76.67:7667?ttl=0");
    if (!lcm) {
        fprintf(stderr, "formation-cmd: cannot open LCM at %s\n", url ? url : "(default)");
        return 3;
    }
    bus_subscribe(lcm, "SIM_TICK", on_tick, NULL);
    bus_subscribe(lcm, "FORMATION_CMD", on_cmd, NULL);
    for (double t0 = bus_wall_s(); bus_wall_s() - t0 < listen_s && !(heard.have_seq && heard.utime >= 0);)
        lcm_handle_timeout(lcm, 50);
    plan.formation = kind;
    plan.seq = (int16_t)(seq >= 0 ? seq : heard.have_seq ? heard.seq + 1 : 1);
    ftb_formation_cmd_t m;
    if (formation_plan_command(&plan, heard.utime > 0 ? heard.utime : 0, &m) != 0 ||
        ftb_formation_cmd_t_publish(lcm, "FORMATION_CMD", &m) != 0) {
        fprintf(stderr, "formation-cmd: could not publish on %s\n", url ? url : "(default)");
        lcm_destroy(lcm);
        return 3;
    }
    printf("formation-cmd: sent %s, seq %d, utime %lld us\n", shape, (int)m.seq, (long long)m.utime);
    lcm_destroy(lcm);
    return 0;
}
