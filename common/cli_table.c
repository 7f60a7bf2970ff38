/* cli_table: see cli_table.h. */
#include "cli_table.h"

#include <errno.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

int cli_refuse(const char *prog, const char *usage_text, const char *why)
{
    int first_line = (int)strcspn(usage_text, "\n");
    fprintf(stderr, "%s: %s\n%.*s\n(%s --help for more)\n", prog, why, first_line, usage_text, prog);
    return 2;
}

/* A whole number in [lo, hi], or -1 with *ok = 0. */
static int whole(const char *s, int lo, int hi, int *ok)
{
    char *end;
    errno = 0;
    long v = strtol(s, &end, 10);
    *ok = end != s && !*end && errno != ERANGE && v >= lo && v <= hi;
    return *ok ? (int)v : -1;
}

int cli_options(int argc, char **argv, const char *prog, const char *usage_text, const cli_opt_t *opts)
{
    char why[200];
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i], *v = i + 1 < argc ? argv[i + 1] : NULL;
        if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0) {
            fputs(usage_text, stdout);
            return 0;
        }
        const cli_opt_t *o = opts;
        if (a[0] != '-') {   /* the positional argument, if the table has one */
            while (o->name && o->name[0] == '-')
                o++;
            if (!o->name || !o->str || *o->str) {
                snprintf(why, sizeof why, "unexpected argument '%.60s'", a);
                return cli_refuse(prog, usage_text, why);
            }
            *o->str = a;
            continue;
        }
        while (o->name && strcmp(o->name, a) != 0)
            o++;
        if (!o->name) {
            snprintf(why, sizeof why, "unknown option '%.60s'", a);
            return cli_refuse(prog, usage_text, why);
        }
        if (o->flag) {
            *o->flag = 1;
            continue;
        }
        if (!v) {
            snprintf(why, sizeof why, "%s: its value is missing", a);
            return cli_refuse(prog, usage_text, why);
        }
        i++;
        int ok = 1;
        if (o->str)
            *o->str = v;
        else if (o->num)
            *o->num = whole(v, o->lo, o->hi, &ok);
        else if (o->each)
            ok = o->each(v) == 0;
        if (!ok) {
            if (o->num)
                snprintf(why, sizeof why, "%s %d..%d: got '%.40s'", a, o->lo, o->hi, v);
            else
                snprintf(why, sizeof why, "%s: %s", a, o->why ? o->why : "a bad value");
            return cli_refuse(prog, usage_text, why);
        }
    }
    return -1;
}
