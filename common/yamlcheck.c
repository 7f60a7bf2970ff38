/* yamlcheck: strict reading of YAML documents with line-numbered errors.
 *
 * Built on libyaml's document API: every node keeps its start mark, so each
 * error names the line of the offending value (or of the mapping that lacks
 * a field) as "file:line: field: what is wrong". Each mapping is checked
 * against the list of keys it may hold before any value is read, so a
 * misspelt key is never silently ignored. Used by the scenario loader and
 * its sections (scenario*.c).
 */
#include "yamlcheck.h"

#include <errno.h>
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>



static void note(yc_t *L, const char *path, const char *key, const char *kind, int required,
                 int has_limits, double lo, double hi, int has_default, double def)
{
    if (!L->note)
        return;
    yc_note_t n = { path, key, kind, required, has_limits, has_default, lo, hi, def };
    L->note(L->note_ctx, &n);
}

static const char *node_type_name(yaml_node_type_t type)
{
    return type == YAML_SCALAR_NODE ? "scalar" : type == YAML_SEQUENCE_NODE ? "list" : "mapping";
}

int yc_fail(yc_t *L, const yaml_node_t *n, const char *field, const char *fmt, ...)
{
    char what[200];
    va_list ap;
    va_start(ap, fmt);
    vsnprintf(what, sizeof what, fmt, ap);
    va_end(ap);
    snprintf(L->err, (size_t)L->err_len, "%s:%lu: %s: %s", L->file,
             n ? (unsigned long)n->start_mark.line + 1 : 1UL, field, what);
    return -1;
}

const char *yc_node_kind(const yaml_node_t *n)
{
    switch (n->type) {
    case YAML_SCALAR_NODE: return "a scalar";
    case YAML_SEQUENCE_NODE: return "a list";
    case YAML_MAPPING_NODE: return "a mapping";
    default: return "nothing";
    }
}

void yc_join(char *out, const char *path, const char *key)
{
    if (path[0])
        snprintf(out, YC_PATH_LEN, "%s.%s", path, key);
    else
        snprintf(out, YC_PATH_LEN, "%s", key);
}

const char *yc_scalar(const yaml_node_t *n) { return (const char *)n->data.scalar.value; }

int yc_is_quoted(const yaml_node_t *n)
{
    return n->data.scalar.style == YAML_SINGLE_QUOTED_SCALAR_STYLE ||
           n->data.scalar.style == YAML_DOUBLE_QUOTED_SCALAR_STYLE;
}

/* Reject keys not in allowed[] (NULL-terminated) and repeated keys. */
int yc_check_keys(yc_t *L, const yaml_node_t *map, const char *path, const char *const allowed[])
{
    for (int i = 0; L->note && allowed[i]; i++)
        note(L, path, allowed[i], "key", 0, 0, 0, 0, 0, 0);
    for (yaml_node_pair_t *p = map->data.mapping.pairs.start; p < map->data.mapping.pairs.top; p++) {
        yaml_node_t *k = yaml_document_get_node(L->doc, p->key);
        char field[YC_PATH_LEN];
        if (k->type != YAML_SCALAR_NODE)
            return yc_fail(L, k, path[0] ? path : "(top)", "keys must be plain names, got %s", yc_node_kind(k));
        yc_join(field, path, yc_scalar(k));
        int known = 0;
        for (int i = 0; allowed[i]; i++)
            known |= strcmp(allowed[i], yc_scalar(k)) == 0;
        if (!known) {
            char list[300] = "";
            for (int i = 0; allowed[i]; i++) {
                strncat(list, i ? ", " : "", sizeof list - strlen(list) - 1);
                strncat(list, allowed[i], sizeof list - strlen(list) - 1);
            }
            return yc_fail(L, k, field, "unknown key (expected one of: %s)", list);
        }
        for (yaml_node_pair_t *q = map->data.mapping.pairs.start; q < p; q++) {
            yaml_node_t *k2 = yaml_document_get_node(L->doc, q->key);
            if (k2->type == YAML_SCALAR_NODE && strcmp(yc_scalar(k2), yc_scalar(k)) == 0)
                return yc_fail(L, k, field, "given twice (first on line %lu)",
                            (unsigned long)k2->start_mark.line + 1);
        }
    }
    return 0;
}

yaml_node_t *yc_map_get(yc_t *L, const yaml_node_t *map, const char *key)
{
    for (yaml_node_pair_t *p = map->data.mapping.pairs.start; p < map->data.mapping.pairs.top; p++) {
        yaml_node_t *k = yaml_document_get_node(L->doc, p->key);
        if (k->type == YAML_SCALAR_NODE && strcmp(yc_scalar(k), key) == 0)
            return yaml_document_get_node(L->doc, p->value);
    }
    return NULL;
}

/* Find key; *out = NULL if absent and optional. Checks the node type. */
static int get_node(yc_t *L, const yaml_node_t *map, const char *path, const char *key,
                    int required, yaml_node_type_t type, yaml_node_t **out)
{
    char field[YC_PATH_LEN];
    yc_join(field, path, key);
    *out = yc_map_get(L, map, key);
    if (!*out) {
        if (required)
            return yc_fail(L, map, field, "missing (required)");
        return 0;
    }
    if ((*out)->type != type) {
        const char *want = type == YAML_SCALAR_NODE ? "a scalar"
                         : type == YAML_SEQUENCE_NODE ? "a list" : "a mapping";
        return yc_fail(L, *out, field, "expected %s, got %s", want, yc_node_kind(*out));
    }
    return 0;
}

int yc_get_node(yc_t *L, const yaml_node_t *map, const char *path, const char *key,
                int required, yaml_node_type_t type, yaml_node_t **out)
{
    note(L, path, key, node_type_name(type), required, 0, 0, 0, 0, 0);
    return get_node(L, map, path, key, required, type, out);
}

int yc_parse_number(yc_t *L, const yaml_node_t *n, const char *field, double lo, double hi, double *out)
{
    if (n->type != YAML_SCALAR_NODE)
        return yc_fail(L, n, field, "expected a number, got %s", yc_node_kind(n));
    const char *s = yc_scalar(n);
    char *end = NULL;
    errno = 0;
    double v = strtod(s, &end);
    if (yc_is_quoted(n) || end == s || *end != '\0')
        return yc_fail(L, n, field, "expected a number, got '%s'", s);
    if (errno == ERANGE || !isfinite(v))
        return yc_fail(L, n, field, "'%s' is not a finite number", s);
    if (v < lo || v > hi)
        return yc_fail(L, n, field, "%g is out of range [%g, %g]", v, lo, hi);
    *out = v;
    return 0;
}

static int get_num(yc_t *L, const yaml_node_t *map, const char *path, const char *key,
                   int required, double def, double lo, double hi, double *out)
{
    yaml_node_t *n;
    char field[YC_PATH_LEN];
    yc_join(field, path, key);
    if (get_node(L, map, path, key, required, YAML_SCALAR_NODE, &n))
        return -1;
    if (!n) {
        *out = def;
        return 0;
    }
    return yc_parse_number(L, n, field, lo, hi, out);
}

int yc_get_num(yc_t *L, const yaml_node_t *map, const char *path, const char *key,
               int required, double def, double lo, double hi, double *out)
{
    note(L, path, key, "number", required, 1, lo, hi, !required, def);
    return get_num(L, map, path, key, required, def, lo, hi, out);
}

int yc_get_int(yc_t *L, const yaml_node_t *map, const char *path, const char *key,
                   int required, double def, double lo, double hi, double *out)
{
    note(L, path, key, "integer", required, 1, lo, hi, !required, def);
    if (get_num(L, map, path, key, required, def, lo, hi, out))
        return -1;
    if (*out != floor(*out)) {
        char field[YC_PATH_LEN];
        yc_join(field, path, key);
        return yc_fail(L, yc_map_get(L, map, key), field, "expected a whole number, got %g", *out);
    }
    return 0;
}

int yc_get_bool(yc_t *L, const yaml_node_t *map, const char *path, const char *key,
                    int def, int *out)
{
    yaml_node_t *n;
    char field[YC_PATH_LEN];
    yc_join(field, path, key);
    note(L, path, key, "bool", 0, 0, 0, 0, 1, def);
    if (get_node(L, map, path, key, 0, YAML_SCALAR_NODE, &n))
        return -1;
    if (!n) {
        *out = def;
        return 0;
    }
    const char *s = yc_scalar(n);
    if (!yc_is_quoted(n) && (!strcmp(s, "true") || !strcmp(s, "yes"))) *out = 1;
    else if (!yc_is_quoted(n) && (!strcmp(s, "false") || !strcmp(s, "no"))) *out = 0;
    else return yc_fail(L, n, field, "expected true or false, got '%s'", s);
    return 0;
}

/* A [min, max] pair of numbers. */
int yc_get_pair(yc_t *L, const yaml_node_t *map, const char *path, const char *key,
                int required, double lo, double hi, double out[2])
{
    yaml_node_t *n;
    char field[YC_PATH_LEN];
    yc_join(field, path, key);
    note(L, path, key, "pair", required, 1, lo, hi, 0, 0);
    if (get_node(L, map, path, key, required, YAML_SEQUENCE_NODE, &n))
        return -1;
    if (!n)
        return 0;
    int count = (int)(n->data.sequence.items.top - n->data.sequence.items.start);
    if (count != 2)
        return yc_fail(L, n, field, "expected [a, b], got %d values", count);
    for (int i = 0; i < 2; i++)
        if (yc_parse_number(L, yaml_document_get_node(L->doc, n->data.sequence.items.start[i]), field, lo, hi,
                            &out[i]))
            return -1;
    return 0;
}

int yc_get_range(yc_t *L, const yaml_node_t *map, const char *path, const char *key,
                 double min_span, double *lo, double *hi)
{
    yaml_node_t *n;
    char field[YC_PATH_LEN];
    yc_join(field, path, key);
    note(L, path, key, "range", 1, 1, -1e6, 1e6, 0, 0);
    if (get_node(L, map, path, key, 1, YAML_SEQUENCE_NODE, &n))
        return -1;
    int count = (int)(n->data.sequence.items.top - n->data.sequence.items.start);
    if (count != 2)
        return yc_fail(L, n, field, "expected [min, max], got %d values", count);
    yaml_node_t *a = yaml_document_get_node(L->doc, n->data.sequence.items.start[0]);
    yaml_node_t *b = yaml_document_get_node(L->doc, n->data.sequence.items.start[1]);
    if (yc_parse_number(L, a, field, -1e6, 1e6, lo) || yc_parse_number(L, b, field, -1e6, 1e6, hi))
        return -1;
    if (*hi - *lo < min_span)
        return yc_fail(L, n, field, "max must exceed min by at least %g", min_span);
    return 0;
}

