/* test_cli_table: CMocka unit tests of common/cli_table, the one table-driven
 * option parser (the bridges, the relay, robot-profile, board-check): a
 * string, a bounded number, a flag, a repeated option, the one positional
 * argument, and every refusal's exit status (2) and --help's (0). */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <string.h>
#include <cmocka.h>

#include "cli_table.h"

static const char USAGE[] = "usage: prog FILE [--out F] [--id N] [--quiet] [--robot V]...\n";

static int n_robots;
static int take_robot(const char *v)
{
    if (strcmp(v, "bad") == 0)
        return -1;
    n_robots++;
    return 0;
}

typedef struct {
    const char *out, *file;
    int id, quiet;
} parsed_t;

static int parse(parsed_t *p, int argc, char **argv)
{
    memset(p, 0, sizeof *p);
    n_robots = 0;
    const cli_opt_t opts[] = {
        {.name = "--out", .str = &p->out},
        {.name = "--id", .num = &p->id, .lo = 1, .hi = 255},
        {.name = "--quiet", .flag = &p->quiet},
        {.name = "--robot", .each = take_robot, .why = "not a robot"},
        {.name = "FILE", .str = &p->file},
        {0},
    };
    return cli_options(argc, argv, "prog", USAGE, opts);
}

static void test_every_kind(void **state)
{
    (void)state;
    parsed_t p;
    char *argv[] = {"prog", "--id", "42", "a.yaml", "--quiet", "--out", "o.h", "--robot", "1", "--robot", "2"};
    /* GIVEN every kind of row THEN each value lands in its field, -1 = all taken */
    assert_int_equal(parse(&p, 11, argv), -1);
    assert_int_equal(p.id, 42);
    assert_int_equal(p.quiet, 1);
    assert_string_equal(p.out, "o.h");
    assert_string_equal(p.file, "a.yaml");
    assert_int_equal(n_robots, 2);
}

static void test_refusals(void **state)
{
    (void)state;
    parsed_t p;
    char *range[] = {"prog", "--id", "256"};
    char *junk[] = {"prog", "--id", "4x"};
    char *missing[] = {"prog", "--out"};
    char *unknown[] = {"prog", "--bogus"};
    char *second[] = {"prog", "a.yaml", "b.yaml"};
    char *each[] = {"prog", "--robot", "bad"};
    char *help[] = {"prog", "a.yaml", "-h"};
    assert_int_equal(parse(&p, 3, range), 2);     /* 1..255 */
    assert_int_equal(parse(&p, 3, junk), 2);      /* not a whole number */
    assert_int_equal(parse(&p, 2, missing), 2);   /* its value is missing */
    assert_int_equal(parse(&p, 2, unknown), 2);
    assert_int_equal(parse(&p, 3, second), 2);    /* one positional argument */
    assert_string_equal(p.file, "a.yaml");
    assert_int_equal(parse(&p, 3, each), 2);
    assert_int_equal(parse(&p, 3, help), 0);
}

static void test_no_positional_row(void **state)
{
    (void)state;
    int flag = 0;
    const cli_opt_t opts[] = {{.name = "--quiet", .flag = &flag}, {0}};
    char *argv[] = {"prog", "--quiet", "stray"};
    /* GIVEN a table without a positional row THEN a bare argument is refused */
    assert_int_equal(cli_options(3, argv, "prog", USAGE, opts), 2);
    assert_int_equal(flag, 1);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_every_kind),
        cmocka_unit_test(test_refusals),
        cmocka_unit_test(test_no_positional_row),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
