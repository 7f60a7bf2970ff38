/* yamlcheck: strict reading of YAML documents with line-numbered errors
 * (see yamlcheck.c). Every getter returns 0, or -1 with the message
 * "file:line: field: what is wrong" written into L->err. Fields are named by
 * path: "robots[2].start" + key "x_mm" -> "robots[2].start.x_mm". */
#ifndef YAMLCHECK_H
#define YAMLCHECK_H

#include <yaml.h>

#define YC_PATH_LEN 96

/* What a getter was asked for: the loader's own table of keys, read as it
 * reads a file (scenario-check --keys; docs/scenario_keys.md is made from
 * it). kind: "number", "integer", "bool", "pair", "range", "mapping",
 * "list", "scalar", or "key" (allowed by yc_check_keys(), type not asked);
 * lo/hi/def are meaningful where has_limits / has_default. */
typedef struct {
    const char *path, *key, *kind;
    int required, has_limits, has_default;
    double lo, hi, def;
} yc_note_t;

typedef struct {
    const char *file;           /* for messages */
    yaml_document_t *doc;
    char *err;                  /* message out */
    int err_len;
    void (*note)(void *ctx, const yc_note_t *n);   /* NULL: nothing noted */
    void *note_ctx;
} yc_t;

int yc_fail(yc_t *L, const yaml_node_t *n, const char *field, const char *fmt, ...)
    __attribute__((format(printf, 4, 5)));
const char *yc_node_kind(const yaml_node_t *n);          /* "a scalar", "a list", ... */
void yc_join(char *out, const char *path, const char *key);   /* out: YC_PATH_LEN bytes */
const char *yc_scalar(const yaml_node_t *n);
int yc_is_quoted(const yaml_node_t *n);
/* Reject keys not in allowed[] (NULL-terminated) and repeated keys. */
int yc_check_keys(yc_t *L, const yaml_node_t *map, const char *path, const char *const allowed[]);
yaml_node_t *yc_map_get(yc_t *L, const yaml_node_t *map, const char *key);   /* NULL if absent */
/* Find key and check its node type; *out = NULL if absent and optional. */
int yc_get_node(yc_t *L, const yaml_node_t *map, const char *path, const char *key,
                int required, yaml_node_type_t type, yaml_node_t **out);
int yc_parse_number(yc_t *L, const yaml_node_t *n, const char *field, double lo, double hi,
                    double *out);
/* A number in [lo, hi]; def if absent and not required. */
int yc_get_num(yc_t *L, const yaml_node_t *map, const char *path, const char *key,
               int required, double def, double lo, double hi, double *out);
int yc_get_int(yc_t *L, const yaml_node_t *map, const char *path, const char *key,
               int required, double def, double lo, double hi, double *out);
int yc_get_bool(yc_t *L, const yaml_node_t *map, const char *path, const char *key,
                int def, int *out);
/* A pair [a, b] of numbers each in [lo, hi]; out untouched if absent and
 * not required. */
int yc_get_pair(yc_t *L, const yaml_node_t *map, const char *path, const char *key,
                int required, double lo, double hi, double out[2]);
/* A required [min, max] pair with max - min >= min_span. */
int yc_get_range(yc_t *L, const yaml_node_t *map, const char *path, const char *key,
                 double min_span, double *lo, double *hi);

#endif
