/* scenario_camera: the optional `camera:` section of a scenario (overhead
 * camera emulator and marker tracker, paper 003). Absent: no camera.
 *
 * The camera model is a pinhole with radial distortion (OpenCV's k1, k2)
 * whose optical centre sits height_mm above the floor at (x_mm, y_mm),
 * looking straight down when yaw, pitch and roll are 0; then image columns
 * run along world +x and image rows along world -y. Markers are flat
 * shapes at marker_height_mm (robots) above the floor, so their image is
 * really displaced by parallax. Every field is optional; the defaults are
 * the benchmark's "default noise and distortion". Angles are degrees in the
 * file and radians here.
 */
#ifndef SCENARIO_CAMERA_H
#define SCENARIO_CAMERA_H

#include "yamlcheck.h"

struct scenario;

/* Robot ids the camera's markers tell apart: three shapes in three sizes
 * (TRK_MAX_ROBOT_ID of host/tracker/tracker.h; cam_model.cpp checks they agree). */
#define SCN_CAMERA_MAX_ROBOT_ID 9
#define SCN_CAMERA_TAG_OBJECT 100   /* the object's AprilTag id (markers: apriltag) */

typedef struct {
    int enabled;              /* 1 if the scenario has a camera section */
    double fps;               /* frame rate in simulated time [1/s] (default 30) */
    int width_px, height_px;  /* resolution (640 x 480) */
    double x_mm, y_mm;        /* optical centre over the floor (arena centre) */
    double height_mm;         /* optical centre above the floor (1600) */
    double yaw_rad, pitch_rad, roll_rad;   /* tilt; 0 = straight down, columns along +x */
    double focal_px;          /* focal length [px]; 0 in the file or absent = fit the arena */
    double k1, k2;            /* radial distortion, OpenCV model (-0.03, 0.004) */
    double noise_sigma;       /* Gaussian pixel noise [gray levels] (2) */
    double blur_sigma_px;     /* optical blur, Gaussian [px] (0.6) */
    double exposure_gain;     /* brightness factor (1) */
    double latency_ms;        /* poses published this long after the frame (0) */
    double drop_probability;  /* a frame is lost (0) */
    int publish_image;        /* publish CAMERA_IMAGE as JPEG (false) */
    int master;               /* the command center takes the robots' positions from
                                 CAMERA_POSES and sends them fixes (paper 003's PC as
                                 master) (false: it ignores CAMERA_POSES) */
    int jpeg_quality;         /* 1..100 (70) */
    double marker_radius_mm;  /* robot markers: circumradius of the shape (40) */
    double marker_height_mm;  /* robot markers above the floor (chassis height + 2) */
    double dot_radius_mm;     /* heading dot radius (5.5) */
    double dot_offset_mm;     /* heading dot centre ahead of the marker centre (13) */
    double cell_mm;           /* grid cell side (the scenario's grid, else 170) */
    double grid_x0_mm, grid_y0_mm;   /* lower-left corner of cell (0, 0) */
    int grid_cols, grid_rows; /* cells (the scenario's grid, else what fits the arena) */
    int ref_col, ref_row;     /* cell of the reference square (0, 0) */
    double ref_side_mm;       /* its side (100), flat on the floor at the cell centre */
    int apriltag;             /* markers: apriltag: tag36h11 tags instead of the shapes (tag id =
                                 robot id; 0 the reference, SCN_CAMERA_TAG_OBJECT the object) */
    double tag_side_mm;       /* a robot's tag: side of its black square (90) */
    int oracle;               /* calibration: oracle: the tracker takes the renderer's own
                                 intrinsics and marker height, the pose from the exact image of
                                 the grid corners + 0.2 px (a comparison, not a result); the
                                 default, self: calibrated through images (sim/camera/selfcal.h) */
    int paper_method;         /* method: paper: paper 003's own tracking (bounding-box centre in
                                 pixels, p_cell and the cell from the reference square, heading
                                 from that centre toward the dot; TRK_METHOD_PAPER), no camera
                                 model; the default, calibrated: rays cut with the marker plane */
    int has_object;           /* the pushed object (paper 003), static in the frame */
    double object_x_mm, object_y_mm, object_theta_rad;   /* its centre and long axis */
    double object_length_mm, object_width_mm, object_height_mm;   /* box (300 x 140 x 60) */
    double object_marker_length_mm, object_marker_width_mm;       /* rectangle on top (120 x 70) */
} scn_camera_t;

#endif
