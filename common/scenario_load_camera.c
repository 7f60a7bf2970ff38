/* scenario_camera: the `camera:` section of a scenario (see scenario_camera.h).
 *
 * Every value is read with the strict yamlcheck.h getters, so a bad one is
 * reported as "file:line: camera.field: what is wrong". Defaults that depend
 * on the rest of the scenario (camera over the arena centre, a focal length
 * that fits the whole arena and its walls into the frame, the grid, the
 * marker height on top of the chassis) are worked out here, once, so the
 * emulator, the tracker and the checks all see the same camera.
 */
#include "scenario_sections.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "scenario.h"
#include "walls.h"

#define DEG (M_PI / 180.0)
#define FIT_MARGIN 1.04       /* auto focal length: 4 % around the walls */

static int load_object(yc_t *L, const yaml_node_t *cam, scn_camera_t *c)
{
    static const char *const keys[] = { "x_mm", "y_mm", "theta_deg", "length_mm", "width_mm",
                                        "height_mm", "marker_length_mm", "marker_width_mm", NULL };
    yaml_node_t *n;
    double th;
    c->has_object = 0;
    c->object_marker_length_mm = 120;   /* also the marker on the scenario's pushable objects */
    c->object_marker_width_mm = 70;
    if (yc_get_node(L, cam, "camera", "object", 0, YAML_MAPPING_NODE, &n))
        return -1;
    if (!n)
        return 0;
    const char *p = "camera.object";
    if (yc_check_keys(L, n, p, keys) ||
        yc_get_num(L, n, p, "x_mm", 1, 0, -1e5, 1e5, &c->object_x_mm) ||
        yc_get_num(L, n, p, "y_mm", 1, 0, -1e5, 1e5, &c->object_y_mm) ||
        yc_get_num(L, n, p, "theta_deg", 0, 0, -360, 360, &th) ||
        yc_get_num(L, n, p, "length_mm", 0, 300, 20, 5000, &c->object_length_mm) ||
        yc_get_num(L, n, p, "width_mm", 0, 140, 20, 5000, &c->object_width_mm) ||
        yc_get_num(L, n, p, "height_mm", 0, 60, 1, 1000, &c->object_height_mm) ||
        yc_get_num(L, n, p, "marker_length_mm", 0, 120, 10, 5000, &c->object_marker_length_mm) ||
        yc_get_num(L, n, p, "marker_width_mm", 0, 70, 10, 5000, &c->object_marker_width_mm))
        return -1;
    if (c->object_marker_length_mm > c->object_length_mm ||
        c->object_marker_width_mm > c->object_width_mm ||
        c->object_marker_length_mm < 1.3 * c->object_marker_width_mm)
        return yc_fail(L, n, p, "the marker (%g x %g mm) must fit on the object (%g x %g mm) "
                       "and be at least 1.3 times as long as wide (else it reads as a square)",
                       c->object_marker_length_mm, c->object_marker_width_mm,
                       c->object_length_mm, c->object_width_mm);
    c->object_theta_rad = th * DEG;
    c->has_object = 1;
    return 0;
}

/* The focal length that shows the arena and its walls with a small margin,
 * for a camera looking straight down (the tops of the walls are nearest). */
static double fit_focal_px(const scenario_t *s, const scn_camera_t *c)
{
    double dist_mm = c->height_mm - (s->walls ? WALLS_HEIGHT_MM : 0);
    double wall = s->walls ? WALLS_THICKNESS_MM : 0;
    double ex = fmax(c->x_mm - s->x_min_mm, s->x_max_mm - c->x_mm) + wall;
    double ey = fmax(c->y_mm - s->y_min_mm, s->y_max_mm - c->y_mm) + wall;
    double fx = 0.5 * c->width_px * dist_mm / (ex * FIT_MARGIN);
    double fy = 0.5 * c->height_px * dist_mm / (ey * FIT_MARGIN);
    return fmin(fx, fy);
}

static int load_grid_and_reference(yc_t *L, const yaml_node_t *n, scenario_t *s, scn_camera_t *c)
{
    double def_cell = s->grid.enabled ? s->grid.cell_mm : 170;
    double def_x0 = s->grid.enabled ? s->grid.origin_x_mm : s->x_min_mm;
    double def_y0 = s->grid.enabled ? s->grid.origin_y_mm : s->y_min_mm;
    double col, row;
    if (yc_get_num(L, n, "camera", "cell_mm", 0, def_cell, 20, 5000, &c->cell_mm) ||
        yc_get_num(L, n, "camera", "grid_x0_mm", 0, def_x0, -1e5, 1e5, &c->grid_x0_mm) ||
        yc_get_num(L, n, "camera", "grid_y0_mm", 0, def_y0, -1e5, 1e5, &c->grid_y0_mm))
        return -1;
    if (s->grid.enabled && c->cell_mm == s->grid.cell_mm) {
        c->grid_cols = s->grid.cols;
        c->grid_rows = s->grid.rows;
    } else {
        c->grid_cols = (int)floor((s->x_max_mm - c->grid_x0_mm) / c->cell_mm + 1e-9);
        c->grid_rows = (int)floor((s->y_max_mm - c->grid_y0_mm) / c->cell_mm + 1e-9);
    }
    if (c->grid_cols < 1 || c->grid_rows < 1)
        return yc_fail(L, n, "camera.cell_mm", "no whole cell of %g mm fits the arena from (%g, %g)",
                       c->cell_mm, c->grid_x0_mm, c->grid_y0_mm);
    if (yc_get_int(L, n, "camera", "ref_col", 0, 0, 0, c->grid_cols - 1, &col) ||
        yc_get_int(L, n, "camera", "ref_row", 0, 0, 0, c->grid_rows - 1, &row) ||
        yc_get_num(L, n, "camera", "ref_side_mm", 0, fmin(100, 0.8 * c->cell_mm), 20,
                   c->cell_mm, &c->ref_side_mm))
        return -1;
    c->ref_col = (int)col;
    c->ref_row = (int)row;
    return 0;
}

/* camera.<key>: one of two words (absent: the first); *second = 1 if it says the second. */
static int load_either(yc_t *L, const yaml_node_t *n, const char *key, const char *first, const char *second,
                       int *is_second)
{
    yaml_node_t *v;
    char field[YC_PATH_LEN];
    if (yc_get_node(L, n, "camera", key, 0, YAML_SCALAR_NODE, &v))
        return -1;
    yc_join(field, "camera", key);
    if (v && strcmp(yc_scalar(v), first) && strcmp(yc_scalar(v), second))
        return yc_fail(L, v, field, "'%s' must be %s or %s", yc_scalar(v), first, second);
    *is_second = v && !strcmp(yc_scalar(v), second);
    return 0;
}

int scenario_load_camera(yc_t *L, const yaml_node_t *root, struct scenario *s)
{
    static const char *const keys[] = {
        "fps", "width_px", "height_px", "x_mm", "y_mm", "height_mm", "yaw_deg", "pitch_deg",
        "roll_deg", "focal_px", "k1", "k2", "noise_sigma", "blur_sigma_px", "exposure_gain",
        "latency_ms", "drop_probability", "publish_image", "jpeg_quality", "marker_radius_mm",
        "marker_height_mm", "dot_radius_mm", "dot_offset_mm", "cell_mm", "grid_x0_mm",
        "grid_y0_mm", "ref_col", "ref_row", "ref_side_mm", "object", "master", "markers", "tag_side_mm", "calibration", "method", NULL };
    scn_camera_t *c = &s->camera;
    yaml_node_t *n;
    double w, h, yaw, pitch, roll, q;
    memset(c, 0, sizeof *c);
    if (yc_get_node(L, root, "", "camera", 0, YAML_MAPPING_NODE, &n))
        return -1;
    if (!n)
        return 0;
    const char *p = "camera";
    double chassis = s->model.chassis_height_mm;
    if (yc_check_keys(L, n, p, keys) ||
        yc_get_num(L, n, p, "fps", 0, 30, 0.1, 1000, &c->fps) ||
        yc_get_int(L, n, p, "width_px", 0, 640, 32, 4096, &w) ||
        yc_get_int(L, n, p, "height_px", 0, 480, 32, 4096, &h) ||
        yc_get_num(L, n, p, "x_mm", 0, 0.5 * (s->x_min_mm + s->x_max_mm), -1e5, 1e5, &c->x_mm) ||
        yc_get_num(L, n, p, "y_mm", 0, 0.5 * (s->y_min_mm + s->y_max_mm), -1e5, 1e5, &c->y_mm) ||
        yc_get_num(L, n, p, "height_mm", 0, 1600, chassis + 200, 1e5, &c->height_mm) ||
        yc_get_num(L, n, p, "yaw_deg", 0, 0, -180, 180, &yaw) ||
        yc_get_num(L, n, p, "pitch_deg", 0, 0, -30, 30, &pitch) ||
        yc_get_num(L, n, p, "roll_deg", 0, 0, -30, 30, &roll) ||
        yc_get_num(L, n, p, "focal_px", 0, 0, 0, 1e5, &c->focal_px) ||
        yc_get_num(L, n, p, "k1", 0, -0.03, -0.5, 0.5, &c->k1) ||
        yc_get_num(L, n, p, "k2", 0, 0.004, -0.5, 0.5, &c->k2) ||
        yc_get_num(L, n, p, "noise_sigma", 0, 2, 0, 50, &c->noise_sigma) ||
        yc_get_num(L, n, p, "blur_sigma_px", 0, 0.6, 0, 5, &c->blur_sigma_px) ||
        yc_get_num(L, n, p, "exposure_gain", 0, 1, 0.1, 10, &c->exposure_gain) ||
        yc_get_num(L, n, p, "latency_ms", 0, 0, 0, 10000, &c->latency_ms) ||
        yc_get_num(L, n, p, "drop_probability", 0, 0, 0, 1, &c->drop_probability) ||
        yc_get_bool(L, n, p, "publish_image", 0, &c->publish_image) ||
        yc_get_bool(L, n, p, "master", 0, &c->master) ||
        yc_get_int(L, n, p, "jpeg_quality", 0, 70, 1, 100, &q) ||
        yc_get_num(L, n, p, "marker_radius_mm", 0, 40, 10, 1000, &c->marker_radius_mm) ||
        yc_get_num(L, n, p, "marker_height_mm", 0, chassis + 2, 0, 5000, &c->marker_height_mm) ||
        yc_get_num(L, n, p, "dot_radius_mm", 0, 5.5, 1, 500, &c->dot_radius_mm) ||
        yc_get_num(L, n, p, "dot_offset_mm", 0, 13, 0, 1000, &c->dot_offset_mm) ||
        yc_get_num(L, n, p, "tag_side_mm", 0, 90, 20, 1000, &c->tag_side_mm) ||
        load_grid_and_reference(L, n, s, c) || load_object(L, n, c))
        return -1;
    if (load_either(L, n, "markers", "shapes", "apriltag", &c->apriltag) ||
        load_either(L, n, "calibration", "self", "oracle", &c->oracle) ||
        load_either(L, n, "method", "calibrated", "paper", &c->paper_method))
        return -1;
    /* paper 003's method has no camera model to calibrate and knows only the shapes */
    if (c->paper_method && yc_map_get(L, n, "calibration"))
        return yc_fail(L, yc_map_get(L, n, "calibration"), "camera.calibration",
                       "'%s' with method: paper: that method calibrates from the reference square only "
                       "(calibration applies to method: calibrated)", yc_scalar(yc_map_get(L, n, "calibration")));
    if (c->paper_method && c->apriltag)
        return yc_fail(L, yc_map_get(L, n, "method"), "camera.method",
                       "'paper' with markers: apriltag: paper 003's method tracks its shape markers only");
    c->width_px = (int)w;
    c->height_px = (int)h;
    c->yaw_rad = yaw * DEG;
    c->pitch_rad = pitch * DEG;
    c->roll_rad = roll * DEG;
    c->jpeg_quality = (int)q;
    if (c->marker_height_mm > c->height_mm - 100)
        return yc_fail(L, yc_map_get(L, n, "marker_height_mm"), "camera.marker_height_mm",
                       "%g mm is not at least 100 mm below the camera (height_mm %g)",
                       c->marker_height_mm, c->height_mm);
    /* the dot must sit inside a triangle (inradius R/2) with a rim around it */
    if (c->dot_offset_mm + c->dot_radius_mm > 0.8 * c->marker_radius_mm ||
        (c->marker_radius_mm - c->dot_offset_mm) * 0.5 < c->dot_radius_mm * 1.5)
        return yc_fail(L, yc_map_get(L, n, "dot_offset_mm") ? yc_map_get(L, n, "dot_offset_mm") : n,
                       "camera.dot_offset_mm", "a dot of %g mm at %g mm does not fit inside a "
                       "triangle of radius %g mm with a rim (need offset + radius <= 0.8 R and "
                       "(R - offset) / 2 >= 1.5 radius)",
                       c->dot_radius_mm, c->dot_offset_mm, c->marker_radius_mm);
    /* The markers tell robots 1-9 apart (tracker_robot_marker() in host/tracker). */
    const yaml_node_t *robots = yc_map_get(L, root, "robots");
    for (int i = 0; i < s->n_robots && !c->apriltag; i++)   /* AprilTags: the tag id is the robot id */
        if (s->robots[i].id > SCN_CAMERA_MAX_ROBOT_ID) {
            char field[YC_PATH_LEN];
            snprintf(field, sizeof field, "robots[%d].id", i);
            const yaml_node_t *rn = yaml_document_get_node(L->doc, robots->data.sequence.items.start[i]);
            return yc_fail(L, yc_map_get(L, rn, "id"), field,
                           "robot %d in a scenario with a camera: the camera's markers tell only "
                           "robots 1 to %d apart (triangle, pentagon, hexagon in three sizes)",
                           s->robots[i].id, SCN_CAMERA_MAX_ROBOT_ID);
        }
    if (c->focal_px == 0)
        c->focal_px = fit_focal_px(s, c);
    c->enabled = 1;
    return 0;
}
