/* scenario_sensors: see scenario_sensors.h. */
#include "scenario_sections.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "scenario.h"
#include "tagmap.h"

static int load_grid(yc_t *L, const yaml_node_t *root, scenario_t *s)
{
    static const char *const keys[] = { "cols", "rows", "cell_mm", "origin_mm", NULL };
    scn_grid_t *g = &s->grid;
    yaml_node_t *n;
    double cols, rows;
    g->enabled = 0;
    if (yc_get_node(L, root, "", "grid", 0, YAML_MAPPING_NODE, &n))
        return -1;
    if (!n)
        return 0;
    if (yc_check_keys(L, n, "grid", keys) ||
        yc_get_int(L, n, "grid", "cols", 0, 7, 1, 64, &cols) ||
        yc_get_int(L, n, "grid", "rows", 0, 7, 1, 64, &rows) ||
        yc_get_num(L, n, "grid", "cell_mm", 0, 170, 50, 5000, &g->cell_mm))
        return -1;
    g->cols = (int)cols;
    g->rows = (int)rows;
    yaml_node_t *o = yc_map_get(L, n, "origin_mm");
    if (o) {
        if (o->type != YAML_SEQUENCE_NODE || o->data.sequence.items.top - o->data.sequence.items.start != 2)
            return yc_fail(L, o, "grid.origin_mm", "expected [x, y]");
        if (yc_parse_number(L, yaml_document_get_node(L->doc, o->data.sequence.items.start[0]),
                            "grid.origin_mm", -1e6, 1e6, &g->origin_x_mm) ||
            yc_parse_number(L, yaml_document_get_node(L->doc, o->data.sequence.items.start[1]),
                            "grid.origin_mm", -1e6, 1e6, &g->origin_y_mm))
            return -1;
    } else {
        g->origin_x_mm = s->x_min_mm;
        g->origin_y_mm = s->y_min_mm;
    }
    if (g->origin_x_mm < s->x_min_mm || g->origin_y_mm < s->y_min_mm ||
        g->origin_x_mm + g->cols * g->cell_mm > s->x_max_mm + 1e-6 ||
        g->origin_y_mm + g->rows * g->cell_mm > s->y_max_mm + 1e-6)
        return yc_fail(L, n, "grid", "%d x %d cells of %g mm from (%g, %g) do not fit inside the arena",
                       g->cols, g->rows, g->cell_mm, g->origin_x_mm, g->origin_y_mm);
    g->enabled = 1;
    return 0;
}

static int add_tag(yc_t *L, const yaml_node_t *at, const char *field, scenario_t *s, int id,
                   double x, double y)
{
    scn_rfid_t *r = &s->rfid;
    if (x < s->x_min_mm || x > s->x_max_mm || y < s->y_min_mm || y > s->y_max_mm)
        return yc_fail(L, at, field, "tag %d at (%g, %g) mm is outside the arena", id, x, y);
    for (int i = 0; i < r->n_tags; i++)
        if (r->tags[i].id == id)
            return yc_fail(L, at, field, "tag id %d is used twice", id);
    if (r->n_tags == TAGMAP_CAPACITY)
        return yc_fail(L, at, field, "more than %d tags: the firmware's tag map holds %d "
                       "(TAGMAP_CAPACITY in firmware/core/tagmap.h)", TAGMAP_CAPACITY, TAGMAP_CAPACITY);
    r->tags[r->n_tags++] = (scn_tag_t){ id, x, y };
    return 0;
}

static int load_rfid(yc_t *L, const yaml_node_t *root, scenario_t *s)
{
    static const char *const keys[] = { "radius_mm", "reader_offset_mm", "miss_probability",
                                        "false_read_probability", "pattern", "cell_centres",
                                        "tags", "heading_fix", "fix_at_entry", NULL };
    static const char *const pattern_keys[] = { "spacing_mm", "offset_mm", NULL };
    static const char *const tag_keys[] = { "id", "x_mm", "y_mm", NULL };
    scn_rfid_t *r = &s->rfid;
    yaml_node_t *n, *pattern, *tags;
    int cells;
    r->enabled = 0;
    r->n_tags = 0;
    if (yc_get_node(L, root, "", "rfid", 0, YAML_MAPPING_NODE, &n))
        return -1;
    if (!n)
        return 0;
    if (yc_check_keys(L, n, "rfid", keys) ||
        yc_get_num(L, n, "rfid", "radius_mm", 1, 0, 1, 500, &r->radius_mm) ||
        yc_get_num(L, n, "rfid", "reader_offset_mm", 0, 0, -1000, 1000, &r->reader_offset_mm) ||
        yc_get_num(L, n, "rfid", "miss_probability", 0, 0, 0, 1, &r->miss_probability) ||
        yc_get_num(L, n, "rfid", "false_read_probability", 0, 0, 0, 1, &r->false_read_probability) ||
        yc_get_bool(L, n, "rfid", "cell_centres", 0, &cells) ||
        yc_get_bool(L, n, "rfid", "heading_fix", 0, &r->heading_fix) ||
        yc_get_bool(L, n, "rfid", "fix_at_entry", 0, &r->fix_at_entry) ||
        yc_get_node(L, n, "rfid", "pattern", 0, YAML_MAPPING_NODE, &pattern) ||
        yc_get_node(L, n, "rfid", "tags", 0, YAML_SEQUENCE_NODE, &tags))
        return -1;
    int next_id = 1;
    if (cells) {   /* one tag per cell centre, ids row-major from 1 */
        if (!s->grid.enabled)
            return yc_fail(L, yc_map_get(L, n, "cell_centres"), "rfid.cell_centres",
                           "needs a grid section");
        for (int row = 0; row < s->grid.rows; row++)
            for (int col = 0; col < s->grid.cols; col++) {
                double x, y;
                scenario_cell_centre(&s->grid, col, row, &x, &y);
                if (add_tag(L, yc_map_get(L, n, "cell_centres"), "rfid.cell_centres", s, next_id++, x, y))
                    return -1;
            }
    }
    if (pattern) {   /* a square lattice over the whole arena */
        double spacing, ox = 0, oy = 0;
        if (yc_check_keys(L, pattern, "rfid.pattern", pattern_keys) ||
            yc_get_num(L, pattern, "rfid.pattern", "spacing_mm", 1, 0, 20, 1e5, &spacing))
            return -1;
        yaml_node_t *o = yc_map_get(L, pattern, "offset_mm");
        if (o && (o->type != YAML_SEQUENCE_NODE ||
                  o->data.sequence.items.top - o->data.sequence.items.start != 2 ||
                  yc_parse_number(L, yaml_document_get_node(L->doc, o->data.sequence.items.start[0]),
                                  "rfid.pattern.offset_mm", 0, 1e5, &ox) ||
                  yc_parse_number(L, yaml_document_get_node(L->doc, o->data.sequence.items.start[1]),
                                  "rfid.pattern.offset_mm", 0, 1e5, &oy)))
            return L->err[0] ? -1 : yc_fail(L, o, "rfid.pattern.offset_mm", "expected [x, y]");
        if (!o)
            ox = oy = spacing / 2;
        for (double y = s->y_min_mm + oy; y <= s->y_max_mm; y += spacing)
            for (double x = s->x_min_mm + ox; x <= s->x_max_mm; x += spacing)
                if (add_tag(L, pattern, "rfid.pattern", s, next_id++, x, y))
                    return -1;
    }
    if (tags) {
        int count = (int)(tags->data.sequence.items.top - tags->data.sequence.items.start);
        for (int i = 0; i < count; i++) {
            yaml_node_t *t = yaml_document_get_node(L->doc, tags->data.sequence.items.start[i]);
            char path[YC_PATH_LEN];
            double id, x, y;
            snprintf(path, sizeof path, "rfid.tags[%d]", i);
            if (t->type != YAML_MAPPING_NODE)
                return yc_fail(L, t, path, "expected {id, x_mm, y_mm}, got %s", yc_node_kind(t));
            if (yc_check_keys(L, t, path, tag_keys) ||
                yc_get_int(L, t, path, "id", 1, 0, 1, 65535, &id) ||
                yc_get_num(L, t, path, "x_mm", 1, 0, -1e6, 1e6, &x) ||
                yc_get_num(L, t, path, "y_mm", 1, 0, -1e6, 1e6, &y) ||
                add_tag(L, t, path, s, (int)id, x, y))
                return -1;
        }
    }
    r->enabled = 1;
    return 0;
}

static int load_faults(yc_t *L, const yaml_node_t *root, scenario_t *s)
{
    static const char *const keys[] = { "encoder_scale", "slip_std", "disturbance", "turn_error_std_deg",
                                        NULL };
    static const char *const dist_keys[] = { "period_s", "max_mm", "max_deg", NULL };
    scn_faults_t *f = &s->faults;
    yaml_node_t *n, *d;
    *f = (scn_faults_t){ .scale_left = 1, .scale_right = 1 };
    if (yc_get_node(L, root, "", "faults", 0, YAML_MAPPING_NODE, &n))
        return -1;
    if (!n)
        return 0;
    if (yc_check_keys(L, n, "faults", keys) ||
        yc_get_num(L, n, "faults", "slip_std", 0, 0, 0, 0.5, &f->slip_std) ||
        yc_get_num(L, n, "faults", "turn_error_std_deg", 0, 0, 0, 45, &f->turn_error_std_deg) ||
        yc_get_node(L, n, "faults", "disturbance", 0, YAML_MAPPING_NODE, &d))
        return -1;
    yaml_node_t *sc = yc_map_get(L, n, "encoder_scale");
    if (sc) {
        if (sc->type != YAML_SEQUENCE_NODE || sc->data.sequence.items.top - sc->data.sequence.items.start != 2)
            return yc_fail(L, sc, "faults.encoder_scale", "expected [left, right]");
        if (yc_parse_number(L, yaml_document_get_node(L->doc, sc->data.sequence.items.start[0]),
                            "faults.encoder_scale", 0.5, 1.5, &f->scale_left) ||
            yc_parse_number(L, yaml_document_get_node(L->doc, sc->data.sequence.items.start[1]),
                            "faults.encoder_scale", 0.5, 1.5, &f->scale_right))
            return -1;
    }
    if (d) {
        f->disturbance = 1;
        if (yc_check_keys(L, d, "faults.disturbance", dist_keys) ||
            yc_get_num(L, d, "faults.disturbance", "period_s", 0, 1.0, 0.01, 1000, &f->disturbance_period_s) ||
            yc_get_num(L, d, "faults.disturbance", "max_mm", 0, 5.0, 0, 1000, &f->disturbance_max_mm) ||
            yc_get_num(L, d, "faults.disturbance", "max_deg", 0, 0.5, 0, 90, &f->disturbance_max_deg))
            return -1;
    }
    return 0;
}

static int load_calibration(yc_t *L, const yaml_node_t *root, scenario_t *s)
{
    static const char *const keys[] = { "wheel_base_mm", "wheel_diameter_ratio", NULL };
    scn_calibration_t *c = &s->calibration;
    yaml_node_t *n;
    *c = (scn_calibration_t){ 0 };
    if (yc_get_node(L, root, "", "calibration", 0, YAML_MAPPING_NODE, &n))
        return -1;
    if (!n)
        return 0;
    if (yc_check_keys(L, n, "calibration", keys) ||
        yc_get_num(L, n, "calibration", "wheel_base_mm", 1, 0, 10, 2000, &c->wheel_base_mm) ||
        yc_get_num(L, n, "calibration", "wheel_diameter_ratio", 1, 0, 0.5, 2, &c->wheel_diameter_ratio))
        return -1;
    c->enabled = 1;
    return 0;
}

static int load_radio(yc_t *L, const yaml_node_t *root, scenario_t *s)
{
    static const char *const keys[] = { "range_mm", "loss_probability", "latency_ms", "period_ms", NULL };
    scn_radio_t *r = &s->radio;
    yaml_node_t *n;
    r->enabled = 0;
    if (yc_get_node(L, root, "", "radio", 0, YAML_MAPPING_NODE, &n))
        return -1;
    if (!n)
        return 0;
    if (yc_check_keys(L, n, "radio", keys) ||
        yc_get_num(L, n, "radio", "range_mm", 1, 0, 1, 1e6, &r->range_mm) ||
        yc_get_num(L, n, "radio", "loss_probability", 0, 0, 0, 1, &r->loss_probability) ||
        yc_get_num(L, n, "radio", "latency_ms", 0, 0, 0, 10000, &r->latency_ms) ||
        yc_get_num(L, n, "radio", "period_ms", 0, 200, s->tick_ms, 60000, &r->period_ms))
        return -1;
    r->enabled = 1;
    return 0;
}

int scenario_load_sensors(yc_t *L, const yaml_node_t *root, scenario_t *s)
{
    return load_grid(L, root, s) || load_rfid(L, root, s) || load_faults(L, root, s) ||
           load_calibration(L, root, s) || load_radio(L, root, s) ? -1 : 0;
}

int scenario_load_ranges(yc_t *L, const yaml_node_t *model, const char *path, scn_range_t out[], int *n)
{
    static const char *const keys[] = { "angle_deg", "max_range_mm", "noise_std_mm", NULL };
    yaml_node_t *list;
    char field[YC_PATH_LEN];
    *n = 0;
    yc_join(field, path, "range_sensors");
    if (yc_get_node(L, model, path, "range_sensors", 0, YAML_SEQUENCE_NODE, &list))
        return -1;
    if (!list)
        return 0;
    int count = (int)(list->data.sequence.items.top - list->data.sequence.items.start);
    if (count > SCN_MAX_RANGES)
        return yc_fail(L, list, field, "%d sensors, at most %d", count, SCN_MAX_RANGES);
    for (int i = 0; i < count; i++) {
        yaml_node_t *r = yaml_document_get_node(L->doc, list->data.sequence.items.start[i]);
        char p[YC_PATH_LEN];
        snprintf(p, sizeof p, "%s[%d]", field, i);
        if (r->type != YAML_MAPPING_NODE)
            return yc_fail(L, r, p, "expected {angle_deg, max_range_mm, noise_std_mm}, got %s",
                           yc_node_kind(r));
        if (yc_check_keys(L, r, p, keys) ||
            yc_get_num(L, r, p, "angle_deg", 1, 0, -180, 180, &out[i].angle_deg) ||
            yc_get_num(L, r, p, "max_range_mm", 1, 0, 10, 1e5, &out[i].max_range_mm) ||
            yc_get_num(L, r, p, "noise_std_mm", 0, 0, 0, 1e4, &out[i].noise_std_mm))
            return -1;
    }
    *n = count;
    return 0;
}
