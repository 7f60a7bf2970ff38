/* selfcal: the overhead camera calibrated as a user calibrates a real one,
 * through the emulator's images and a user's measurements only (no part of
 * the renderer's model reaches the tracker but through images), with a
 * printed chessboard (CAM_SELFCAL_COLS x CAM_SELFCAL_ROWS inner corners,
 * CAM_SELFCAL_SQ_MM squares):
 *   - intrinsics (f, centre, k1, k2) from CAM_SELFCAL_VIEWS images of the
 *     board held at random heights (0-300 mm), tilts (up to 35 deg) and
 *     places (cv::calibrateCamera on the detected corners);
 *   - the camera pose from the board laid flat on the floor at 4 places
 *     whose corners the user measured with a tape: each placement really
 *     off by N(0, CAM_SELFCAL_PLACE_MM) in x and y (the tracker is told the
 *     nominal place), solvePnP on the detected corners of all 4;
 *   - the marker height as measured with a ruler: CAM_SELFCAL_MARKER_ERR_MM
 *     over the true one.
 * make bench-camera's headline tracker, and the camera process's unless the
 * scenario says camera.calibration: oracle (sim/camera/main.cpp).
 *
 * Also paper 003's own calibration, for its own method (cam_paper_tracker():
 * make bench-camera's third line, and the camera process's with
 * camera.method: paper). */
#ifndef SELFCAL_H
#define SELFCAL_H

#include "render.h"

#ifdef __cplusplus
extern "C" {
#endif

#define CAM_SELFCAL_COLS 9
#define CAM_SELFCAL_ROWS 6
#define CAM_SELFCAL_SQ_MM 50.0
#define CAM_SELFCAL_VIEWS 15
#define CAM_SELFCAL_PLACE_MM 1.0
#define CAM_SELFCAL_MARKER_ERR_MM 1.0

typedef struct {
    int views;               /* chessboard views found and used for the intrinsics */
    double rms_in_px;        /* their reprojection error */
    double worst_place_mm;   /* the worst placement error of the board on the floor */
    double rms_pose_px;      /* the pose's reprojection error */
    tracker_cfg_t got;       /* the calibrated configuration */
} cam_selfcal_t;

/* A tracker (TRK_METHOD_CALIBRATED) calibrated so, the board's views and
 * placements drawn from seed; *out says how it went. NULL with err. */
tracker_t *cam_self_calibrated_tracker(const scenario_t *s, cam_render_t *r, unsigned long seed, cam_selfcal_t *out,
                                       char *err, int err_len);

/* A tracker on paper 003's method (TRK_METHOD_PAPER: bounding-box centre in
 * pixels, heading from it toward the dot), calibrated as the paper does: in
 * one frame of the empty scene the reference square's bounding box gives
 * p_cell (pixels per cell) and the image point of its cell's centre
 * (tracker_calibrate_reference()); no camera model, no parallax correction.
 * NULL with err. */
tracker_t *cam_paper_tracker(const scenario_t *s, cam_render_t *r, char *err, int err_len);

#ifdef __cplusplus
}
#endif

#endif
