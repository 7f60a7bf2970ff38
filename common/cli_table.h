/* cli_table: a program's command-line options as a table, parsed one way
 * for every program (the bridges, the relay, robot-profile, board-check;
 * cli.h's cli_parse() takes the host processes' shared set). It needs only
 * the C library, so board-check, which make firmware builds without the
 * host's libraries, uses it too. */
#ifndef CLI_TABLE_H
#define CLI_TABLE_H

/* The options of a program outside cli_parse()'s set (the bridges, the
 * relay), as a table: one row an option, ended by a row whose name is NULL.
 * A row fills exactly one of:
 *   str   the value as given (--device PATH);
 *   num   a whole number in [lo, hi] ("--id 1..99: got '120'" otherwise);
 *   flag  set to 1, the option takes no value (--quiet);
 *   each  called with every value of an option that may repeat (--robot
 *         ID=ADDR), 0 if it takes it; a refusal prints "name: why".
 * A row whose name does not start with '-' (e.g. "FILE") is the one
 * positional argument: an argument that is no option fills its str; a
 * second one is refused ("unexpected argument").
 * Later checks of the values together go through cli_refuse(). */
typedef struct {
    const char *name;
    const char **str;
    int *num;
    int lo, hi;
    int *flag;
    int (*each)(const char *value);
    const char *why;
} cli_opt_t;

/* Parse argv[1..] against the table. Returns -1 when every argument was
 * taken; 0 after printing usage to stdout for --help or -h (exit 0); 2 after
 * printing to stderr "prog: what is wrong", the usage's first line and a
 * --help hint (exit 2). */
int cli_options(int argc, char **argv, const char *prog, const char *usage, const cli_opt_t *opts);

/* Print "prog: why", the usage's first line and a --help hint to stderr;
 * returns 2 (the exit status of a refused command line). */
int cli_refuse(const char *prog, const char *usage, const char *why);

#endif
