/* selfcal: see selfcal.h. */
#include "selfcal.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

/* R (row-major) = Rz(yaw) Ry(pitch) Rx(roll) */
static void rotation(double yaw, double pitch, double roll, double R[9])
{
    double cy = cos(yaw), sy = sin(yaw), cp = cos(pitch), sp = sin(pitch), cr = cos(roll), sr = sin(roll);
    double m[9] = { cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr,
                    sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr,
                    -sp, cp * sr, cp * cr };
    memcpy(R, m, sizeof m);
}

static tracker_t *failed(tracker_t *t, char *err, int err_len, const char *what)
{
    snprintf(err, (size_t)err_len, "self-calibration: %s: %s", what, tracker_error(t));
    tracker_destroy(t);
    return NULL;
}

tracker_t *cam_self_calibrated_tracker(const scenario_t *s, cam_render_t *r, unsigned long seed, cam_selfcal_t *out,
                                       char *err, int err_len)
{
    enum { COLS = CAM_SELFCAL_COLS, ROWS = CAM_SELFCAL_ROWS, N = COLS * ROWS };
    const scn_camera_t *c = &s->camera;
    const double sq = CAM_SELFCAL_SQ_MM, bw = (COLS - 1) * sq, bh = (ROWS - 1) * sq;
    tracker_cfg_t cfg;
    cam_tracker_cfg(s, TRK_METHOD_CALIBRATED, &cfg);
    /* forget the renderer's model: a placeholder until the calibration */
    cfg.fx_px = cfg.fy_px = 500;
    cfg.cx_px = 0.5 * c->width_px, cfg.cy_px = 0.5 * c->height_px;
    cfg.k1 = cfg.k2 = 0;
    tracker_t *t = tracker_create(&cfg, err, err_len);
    if (!t)
        return NULL;
    rng_t g = { seed * 104729 + 7 };
    static double views[CAM_SELFCAL_VIEWS * 2 * N];
    int nv = 0, tries = 0, stride;
    double R[9], p[3];
    memset(out, 0, sizeof *out);
    while (nv < CAM_SELFCAL_VIEWS && tries++ < 10 * CAM_SELFCAL_VIEWS) {
        double yaw = (rng_uniform(&g) * 2 - 1) * M_PI, tilt = 35 * M_PI / 180;
        rotation(yaw, (rng_uniform(&g) * 2 - 1) * tilt, (rng_uniform(&g) * 2 - 1) * tilt, R);
        double cx = s->x_min_mm + 350 + rng_uniform(&g) * (s->x_max_mm - s->x_min_mm - 700);
        double cy = s->y_min_mm + 300 + rng_uniform(&g) * (s->y_max_mm - s->y_min_mm - 600);
        double z = 300 * rng_uniform(&g);
        /* board centre at (cx, cy, z): corner (0, 0) half a board back */
        for (int k = 0; k < 3; k++)
            p[k] = (k == 0 ? cx : k == 1 ? cy : z) - 0.5 * (R[3 * k] * bw + R[3 * k + 1] * bh);
        const uint8_t *px = cam_render_chessboard(r, R, p, COLS, ROWS, sq, &stride);
        if (tracker_find_chessboard(t, px, c->width_px, c->height_px, stride, COLS, ROWS, &views[nv * 2 * N]) == N)
            nv++;   /* a view where the board is partly outside the frame is not found: another */
    }
    out->views = nv;
    if (tracker_calibrate_intrinsics(t, views, nv, COLS, ROWS, sq, &out->rms_in_px))
        return failed(t, err, err_len, "intrinsics");
    /* the pose: the board flat on the floor at 4 measured places */
    static double world[4 * 2 * N], image[4 * 2 * N];
    const double place[4][2] = { { s->x_min_mm + 100, s->y_min_mm + 100 }, { s->x_min_mm + 650, s->y_min_mm + 100 },
                                 { s->x_min_mm + 100, s->y_min_mm + 800 }, { s->x_min_mm + 650, s->y_min_mm + 800 } };
    rotation(0, 0, 0, R);
    for (int q = 0; q < 4; q++) {
        double ex = CAM_SELFCAL_PLACE_MM * rng_normal(&g), ey = CAM_SELFCAL_PLACE_MM * rng_normal(&g);
        out->worst_place_mm = fmax(out->worst_place_mm, hypot(ex, ey));
        p[0] = place[q][0] + ex, p[1] = place[q][1] + ey, p[2] = 0;
        const uint8_t *px = cam_render_chessboard(r, R, p, COLS, ROWS, sq, &stride);
        double *uv = &image[q * 2 * N];
        if (tracker_find_chessboard(t, px, c->width_px, c->height_px, stride, COLS, ROWS, uv) != N) {
            char what[96];
            snprintf(what, sizeof what, "the board on the floor at (%g, %g) mm", place[q][0], place[q][1]);
            return failed(t, err, err_len, what);
        }
        /* OpenCV gives the rows of corners from either end and either side:
         * put them in board order, board x along world +x (image +u) and
         * board y along world +y (image -v), as the user laid the board */
        int flip_i = uv[2] < uv[0], flip_j = uv[2 * COLS + 1] > uv[1];
        double found[2 * N];
        memcpy(found, uv, sizeof found);
        for (int j = 0; j < ROWS; j++)
            for (int i = 0; i < COLS; i++) {
                int from = (flip_i ? COLS - 1 - i : i) + (flip_j ? ROWS - 1 - j : j) * COLS;
                uv[2 * (j * COLS + i)] = found[2 * from];
                uv[2 * (j * COLS + i) + 1] = found[2 * from + 1];
            }
        for (int k = 0; k < N; k++) {
            world[q * 2 * N + 2 * k] = place[q][0] + (k % COLS) * sq;   /* the nominal place */
            world[q * 2 * N + 2 * k + 1] = place[q][1] + (k / COLS) * sq;
        }
    }
    if (tracker_calibrate_points(t, world, image, 4 * N, &out->rms_pose_px))
        return failed(t, err, err_len, "pose");
    for (int sh = TRK_TRIANGLE; sh < TRK_N_SHAPES; sh++)
        if (sh != TRK_SQUARE && sh != TRK_RECTANGLE)
            tracker_set_marker_height(t, sh, c->marker_height_mm + CAM_SELFCAL_MARKER_ERR_MM);
    tracker_get_cfg(t, &out->got);
    return t;
}

tracker_t *cam_paper_tracker(const scenario_t *s, cam_render_t *r, char *err, int err_len)
{
    tracker_cfg_t cfg;
    int stride;
    double rx, ry;
    cam_tracker_cfg(s, TRK_METHOD_PAPER, &cfg);
    tracker_t *t = tracker_create(&cfg, err, err_len);
    if (!t)
        return NULL;
    const uint8_t *px = cam_render_frame(r, NULL, 0, &stride);
    cam_render_reference(r, &rx, &ry);
    if (tracker_calibrate_reference(t, px, s->camera.width_px, s->camera.height_px, stride, rx, ry)) {
        snprintf(err, (size_t)err_len, "paper 003's calibration: %s", tracker_error(t));
        tracker_destroy(t);
        return NULL;
    }
    return t;
}
