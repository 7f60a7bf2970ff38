/* render: overhead camera image synthesis (see render.h).
 *
 * How a frame is made, cheaply enough for 30 fps of simulated time at many
 * times real time:
 *   - at creation, the static scene (floor, grid lines, walls, reference
 *     square) is drawn once, 4x supersampled, into a sharp background and a
 *     blurred copy; exposure gain is applied to every colour;
 *   - per frame, each robot (and the object) is drawn into the sharp image
 *     in a small window around it, 4x supersampled (sub-pixel edges, so the
 *     tracker's sub-pixel centres are measured against a true edge), every
 *     3-D point projected through the full camera model (distortion
 *     included: polygon edges are cut into short pieces so straight edges
 *     bend as a real lens bends them);
 *   - only those windows are blurred (from the sharp image, into the
 *     blurred background copy), and Gaussian noise is added to the whole
 *     frame from a table of seeded samples at a random offset per frame
 *     (the table is two frames long, so the noise differs frame to frame;
 *     it is shifted, not redrawn: a cost/realism trade-off).
 * Gray levels: floor 70, grid lines 95, walls 105, robot bodies 40, markers
 * and the reference square 235, the heading dot 40, the object 100.
 */
#include "render.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include <algorithm>
#include <vector>

#include <opencv2/imgproc.hpp>

namespace {

const int kSuper = 4;                  /* supersampling factor */
const int kShift = 4;                  /* fillPoly fixed-point bits */
const double kSegmentMm = 6.0;         /* longest straight piece of a projected edge */
const double kWallMm = 20.0, kWallHeightMm = 100.0;   /* as the arena builds them */
const double kGridLineMm = 4.0;
enum { FLOOR = 70, GRID = 95, WALL = 105, BODY = 40, MARKER = 235, DOT = 40, OBJECT = 100 };

struct P3 {
    double x, y, z;
};

}  // namespace

struct cam_render {
    scenario_t scn;            /* copy: geometry and the camera section */
    const scn_camera_t *cam;
    double R[9], C[3];         /* world -> camera rotation, camera centre */
    double fx, fy, cx, cy;
    cv::Mat sharp_bg, blurred_bg, sharp, frame;
    std::vector<uint8_t> noise_up, noise_down;   /* max(n, 0), max(-n, 0) of the samples */
    cam_rng_t rng;
    int ksize;                 /* blur kernel size (odd), 0 = no blur */
};

extern "C" uint64_t cam_rng_next(cam_rng_t *r)
{
    uint64_t z = (r->s += 0x9E3779B97F4A7C15ULL);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
    return z ^ (z >> 31);
}

extern "C" double cam_rng_uniform(cam_rng_t *r) { return (cam_rng_next(r) >> 11) * 0x1.0p-53; }

static uint8_t gray(const cam_render_t *r, int level)
{
    return cv::saturate_cast<uint8_t>(level * r->cam->exposure_gain);
}

extern "C" int cam_render_project(const cam_render_t *r, double X, double Y, double Z, double *u,
                                  double *v)
{
    double d[3] = { X - r->C[0], Y - r->C[1], Z - r->C[2] };
    const double *R = r->R;
    double xc = R[0] * d[0] + R[1] * d[1] + R[2] * d[2];
    double yc = R[3] * d[0] + R[4] * d[1] + R[5] * d[2];
    double zc = R[6] * d[0] + R[7] * d[1] + R[8] * d[2];
    if (zc <= 1.0)
        return -1;
    double x = xc / zc, y = yc / zc, r2 = x * x + y * y;
    double radial = 1 + r2 * (r->cam->k1 + r2 * r->cam->k2);
    *u = r->fx * x * radial + r->cx;
    *v = r->fy * y * radial + r->cy;
    return 0;
}

/* Camera orientation: looking straight down, image columns along world +x
 * and rows along world -y; then yaw about the vertical, pitch about world
 * y and roll about world x. R maps world directions to camera axes. */
static void camera_rotation(const scn_camera_t *c, double R[9])
{
    cv::Matx33d down(1, 0, 0, 0, -1, 0, 0, 0, -1);   /* camera axes in world, as rows */
    double cy = cos(c->yaw_rad), sy = sin(c->yaw_rad), cp = cos(c->pitch_rad),
           sp = sin(c->pitch_rad), cr = cos(c->roll_rad), sr = sin(c->roll_rad);
    cv::Matx33d Rz(cy, -sy, 0, sy, cy, 0, 0, 0, 1), Ry(cp, 0, sp, 0, 1, 0, -sp, 0, cp),
        Rx(1, 0, 0, 0, cr, -sr, 0, sr, cr);
    cv::Matx33d cam_to_world = Rz * Ry * Rx * down.t();
    cv::Matx33d w2c = cam_to_world.t();
    for (int i = 0; i < 9; i++)
        R[i] = w2c.val[i];
}

/* Supersampled drawing into a window of an image. */
struct Canvas {
    const cam_render_t *r;
    cv::Rect win;              /* window in frame pixels */
    int scale;                 /* supersampling factor */
    cv::Mat sub;               /* scale x the window */

    cv::Point to_sub(double u, double v) const
    {
        double su = ((u - win.x) + 0.5) * scale - 0.5, sv = ((v - win.y) + 0.5) * scale - 0.5;
        return cv::Point((int)lround(su * (1 << kShift)), (int)lround(sv * (1 << kShift)));
    }
    /* A planar polygon in 3-D, edges cut into short pieces, filled. */
    void polygon(const std::vector<P3> &pts, uint8_t level) const
    {
        std::vector<cv::Point> px;
        for (size_t i = 0; i < pts.size(); i++) {
            const P3 &a = pts[i], &b = pts[(i + 1) % pts.size()];
            double len = sqrt(pow(b.x - a.x, 2) + pow(b.y - a.y, 2) + pow(b.z - a.z, 2));
            int n = std::max(1, (int)ceil(len / kSegmentMm));
            for (int k = 0; k < n; k++) {
                double f = (double)k / n, u, v;
                if (cam_render_project(r, a.x + f * (b.x - a.x), a.y + f * (b.y - a.y),
                                       a.z + f * (b.z - a.z), &u, &v) == 0)
                    px.push_back(to_sub(u, v));
            }
        }
        if (px.size() >= 3)
            cv::fillPoly(sub, std::vector<std::vector<cv::Point>>{ px }, cv::Scalar(level),
                         cv::LINE_8, kShift);
    }
    /* A box's silhouette: the convex hull of its 8 projected corners. */
    void box(const std::vector<P3> &bottom, double height_mm, uint8_t level) const
    {
        std::vector<cv::Point> px, hull;
        for (const P3 &p : bottom)
            for (double z : { p.z, p.z + height_mm }) {
                double u, v;
                if (cam_render_project(r, p.x, p.y, z, &u, &v) == 0)
                    px.push_back(to_sub(u, v));
            }
        if (px.size() < 3)
            return;
        cv::convexHull(px, hull);
        cv::fillConvexPoly(sub, hull, cv::Scalar(level), cv::LINE_8, kShift);
    }
};

/* Corners of a w x l rectangle centred at (x, y), long axis at th, at z. */
static std::vector<P3> rect(double x, double y, double th, double l, double w, double z)
{
    double c = cos(th), s = sin(th);
    std::vector<P3> out;
    for (int k = 0; k < 4; k++) {
        double a = (k == 0 || k == 3) ? l / 2 : -l / 2, b = (k < 2) ? w / 2 : -w / 2;
        out.push_back(P3{ x + a * c - b * s, y + a * s + b * c, z });
    }
    return out;
}

static std::vector<P3> regular(double x, double y, double th, double radius, int n, double z)
{
    std::vector<P3> out;
    for (int k = 0; k < n; k++) {
        double a = th + 2 * M_PI * k / n;
        out.push_back(P3{ x + radius * cos(a), y + radius * sin(a), z });
    }
    return out;
}

static int sides_of_robot(int id) { return id == 1 ? 3 : id == 2 ? 5 : id == 3 ? 6 : 0; }

/* The window (frame pixels) a set of 3-D boxes covers, grown by margin. */
static cv::Rect window_of(const cam_render_t *r, const std::vector<P3> &bottom, double h,
                          int margin)
{
    double u0 = 1e9, v0 = 1e9, u1 = -1e9, v1 = -1e9;
    for (const P3 &p : bottom)
        for (double z : { p.z, p.z + h }) {
            double u, v;
            if (cam_render_project(r, p.x, p.y, z, &u, &v))
                continue;
            u0 = std::min(u0, u), v0 = std::min(v0, v), u1 = std::max(u1, u), v1 = std::max(v1, v);
        }
    cv::Rect w((int)floor(u0) - margin, (int)floor(v0) - margin, 0, 0);
    w.width = (int)ceil(u1) + margin - w.x + 1;
    w.height = (int)ceil(v1) + margin - w.y + 1;
    return w & cv::Rect(0, 0, r->scn.camera.width_px, r->scn.camera.height_px);
}

/* Draw through a supersampled canvas over win of img, then back. */
template <class F>
static void draw_window(const cam_render_t *r, cv::Mat &img, cv::Rect win, int scale, F f)
{
    if (win.width <= 0 || win.height <= 0)
        return;
    Canvas cv_{ r, win, scale, cv::Mat() };
    cv::resize(img(win), cv_.sub, cv::Size(), scale, scale, cv::INTER_NEAREST);
    f(cv_);
    cv::resize(cv_.sub, img(win), win.size(), 0, 0, cv::INTER_AREA);
}

/* The heading dot on a marker whose front is at th. */
static void draw_dot(const cam_render_t *r, const Canvas &c, double x, double y, double th, double z)
{
    const scn_camera_t *k = r->cam;
    c.polygon(regular(x + k->dot_offset_mm * cos(th), y + k->dot_offset_mm * sin(th), 0,
                      k->dot_radius_mm, 24, z),
              gray(r, DOT));
}

/* Robots are drawn in two passes, bodies first (2x supersampled: a dark box
 * on a dark floor), then markers (4x: their edges are what is measured), so
 * a marker is never covered by a neighbour's body whatever the order. */
static cv::Rect draw_body(const cam_render_t *r, cv::Mat &img, const cam_body_t *b)
{
    const scn_robot_model_t *m = &r->scn.model;
    /* the axle centre is a quarter chassis length ahead of the chassis centre */
    double c = cos(b->theta_rad), s = sin(b->theta_rad), back = m->chassis_length_mm / 4;
    std::vector<P3> body = rect(b->x_mm - back * c, b->y_mm - back * s, b->theta_rad,
                                m->chassis_length_mm, m->chassis_width_mm, 0);
    double body_h = std::min(m->chassis_height_mm, r->cam->marker_height_mm);
    cv::Rect win = window_of(r, body, body_h, 2);
    draw_window(r, img, win, 2, [&](const Canvas &cv_) { cv_.box(body, body_h, gray(r, BODY)); });
    return win;
}

static cv::Rect draw_marker(const cam_render_t *r, cv::Mat &img, const cam_body_t *b)
{
    const scn_camera_t *k = r->cam;
    int n = sides_of_robot(b->id);
    if (!n)
        return cv::Rect();
    std::vector<P3> marker = regular(b->x_mm, b->y_mm, b->theta_rad, k->marker_radius_mm, n,
                                     k->marker_height_mm);
    cv::Rect win = window_of(r, marker, 0, 2);
    draw_window(r, img, win, kSuper, [&](const Canvas &cv_) {
        cv_.polygon(marker, gray(r, MARKER));
        draw_dot(r, cv_, b->x_mm, b->y_mm, b->theta_rad, k->marker_height_mm);
    });
    return win;
}

static cv::Rect draw_object(const cam_render_t *r, cv::Mat &img)
{
    const scn_camera_t *k = r->cam;
    double x = k->object_x_mm, y = k->object_y_mm, th = k->object_theta_rad;
    std::vector<P3> body = rect(x, y, th, k->object_length_mm, k->object_width_mm, 0);
    std::vector<P3> marker = rect(x, y, th, k->object_marker_length_mm, k->object_marker_width_mm,
                                  k->object_height_mm);
    cv::Rect win = window_of(r, body, k->object_height_mm, 2);
    draw_window(r, img, win, kSuper, [&](const Canvas &cv_) {
        cv_.box(body, k->object_height_mm, gray(r, OBJECT));
        cv_.polygon(marker, gray(r, MARKER));
        draw_dot(r, cv_, x, y, th, k->object_height_mm);
    });
    return win;
}

static void draw_background(cam_render_t *r)
{
    const scenario_t *s = &r->scn;
    const scn_camera_t *k = r->cam;
    r->sharp_bg.create(k->height_px, k->width_px, CV_8UC1);
    r->sharp_bg.setTo(gray(r, FLOOR));
    draw_window(r, r->sharp_bg, cv::Rect(0, 0, k->width_px, k->height_px), kSuper, [&](const Canvas &c) {
        double x1 = k->grid_x0_mm + k->grid_cols * k->cell_mm;
        double y1 = k->grid_y0_mm + k->grid_rows * k->cell_mm;
        for (int i = 0; i <= k->grid_cols; i++) {
            double x = k->grid_x0_mm + i * k->cell_mm;
            c.polygon(rect(x, 0.5 * (k->grid_y0_mm + y1), M_PI / 2, y1 - k->grid_y0_mm + kGridLineMm,
                           kGridLineMm, 0), gray(r, GRID));
        }
        for (int j = 0; j <= k->grid_rows; j++) {
            double y = k->grid_y0_mm + j * k->cell_mm;
            c.polygon(rect(0.5 * (k->grid_x0_mm + x1), y, 0, x1 - k->grid_x0_mm + kGridLineMm,
                           kGridLineMm, 0), gray(r, GRID));
        }
        double rx, ry;
        cam_render_reference(r, &rx, &ry);
        c.polygon(rect(rx, ry, 0, k->ref_side_mm, k->ref_side_mm, 0), gray(r, MARKER));
        if (s->walls) {
            double w = kWallMm, xa = s->x_min_mm, xb = s->x_max_mm, ya = s->y_min_mm, yb = s->y_max_mm;
            double mx = 0.5 * (xa + xb), my = 0.5 * (ya + yb);
            c.box(rect(mx, ya - w / 2, 0, xb - xa + 2 * w, w, 0), kWallHeightMm, gray(r, WALL));
            c.box(rect(mx, yb + w / 2, 0, xb - xa + 2 * w, w, 0), kWallHeightMm, gray(r, WALL));
            c.box(rect(xa - w / 2, my, M_PI / 2, yb - ya + 2 * w, w, 0), kWallHeightMm, gray(r, WALL));
            c.box(rect(xb + w / 2, my, M_PI / 2, yb - ya + 2 * w, w, 0), kWallHeightMm, gray(r, WALL));
        }
    });
    if (r->ksize)
        cv::GaussianBlur(r->sharp_bg, r->blurred_bg, cv::Size(r->ksize, r->ksize),
                         k->blur_sigma_px);
    else
        r->blurred_bg = r->sharp_bg.clone();
}

extern "C" cam_render_t *cam_render_create(const scenario_t *s, uint64_t seed, char *err,
                                           int err_len)
{
    if (!s->camera.enabled) {
        snprintf(err, (size_t)err_len, "%s: the scenario has no camera section", s->file);
        return NULL;
    }
    cam_render_t *r = new cam_render();
    r->scn = *s;
    r->cam = &r->scn.camera;
    const scn_camera_t *k = r->cam;
    camera_rotation(k, r->R);
    r->C[0] = k->x_mm, r->C[1] = k->y_mm, r->C[2] = k->height_mm;
    r->fx = r->fy = k->focal_px;
    r->cx = 0.5 * (k->width_px - 1);
    r->cy = 0.5 * (k->height_px - 1);
    r->ksize = k->blur_sigma_px > 0.05 ? 2 * (int)ceil(3 * k->blur_sigma_px) + 1 : 0;
    r->rng.s = seed ^ 0x63616d657261ULL;   /* "camera" */
    draw_background(r);
    size_t n = (size_t)k->width_px * k->height_px * 2;
    r->noise_up.resize(n);
    r->noise_down.resize(n);
    for (size_t i = 0; i < n; i++) {   /* Box-Muller */
        double u1 = 1.0 - cam_rng_uniform(&r->rng), u2 = cam_rng_uniform(&r->rng);
        double z = k->noise_sigma * sqrt(-2 * log(u1)) * cos(2 * M_PI * u2);
        z = std::max(-255.0, std::min(255.0, round(z)));
        r->noise_up[i] = (uint8_t)std::max(z, 0.0);
        r->noise_down[i] = (uint8_t)std::max(-z, 0.0);
    }
    r->frame.create(k->height_px, k->width_px, CV_8UC1);
    return r;
}

extern "C" void cam_render_destroy(cam_render_t *r) { delete r; }

/* Saturating add of the samples at a random offset: two SIMD passes. */
static void add_noise(cam_render_t *r)
{
    if (r->cam->noise_sigma <= 0)
        return;
    size_t n = r->frame.total();
    size_t off = cam_rng_next(&r->rng) % (r->noise_up.size() - n + 1);
    cv::Mat up(r->frame.rows, r->frame.cols, CV_8UC1, r->noise_up.data() + off);
    cv::Mat down(r->frame.rows, r->frame.cols, CV_8UC1, r->noise_down.data() + off);
    cv::add(r->frame, up, r->frame);
    cv::subtract(r->frame, down, r->frame);
}

extern "C" const uint8_t *cam_render_frame(cam_render_t *r, const cam_body_t *robots, int n,
                                           int *stride)
{
    r->sharp_bg.copyTo(r->sharp);
    r->blurred_bg.copyTo(r->frame);
    std::vector<cv::Rect> wins;
    if (r->cam->has_object)   /* the object first: robots may stand in front of it */
        wins.push_back(draw_object(r, r->sharp));
    for (int i = 0; i < n; i++)
        wins.push_back(draw_body(r, r->sharp, &robots[i]));
    for (int i = 0; i < n; i++) {
        cv::Rect m = draw_marker(r, r->sharp, &robots[i]);
        if (m.width > 0)
            wins.push_back(m);
    }
    cv::Rect all(0, 0, r->frame.cols, r->frame.rows);
    int k = r->ksize / 2;
    for (const cv::Rect &w : wins) {
        if (w.width <= 0 || w.height <= 0)
            continue;
        if (!r->ksize) {
            r->sharp(w).copyTo(r->frame(w));
            continue;
        }
        /* blur a window k wider than the one written, so its edge is exact */
        cv::Rect out = (w + cv::Point(-k, -k) + cv::Size(2 * k, 2 * k)) & all;
        cv::Rect src = (out + cv::Point(-k, -k) + cv::Size(2 * k, 2 * k)) & all;
        cv::Mat tmp;
        cv::GaussianBlur(r->sharp(src), tmp, cv::Size(r->ksize, r->ksize), r->cam->blur_sigma_px);
        tmp(out - src.tl()).copyTo(r->frame(out));
    }
    add_noise(r);
    *stride = (int)r->frame.step;
    return r->frame.ptr<uint8_t>();
}

extern "C" void cam_render_reference(const cam_render_t *r, double *x_mm, double *y_mm)
{
    const scn_camera_t *k = r->cam;
    *x_mm = k->grid_x0_mm + (k->ref_col + 0.5) * k->cell_mm;
    *y_mm = k->grid_y0_mm + (k->ref_row + 0.5) * k->cell_mm;
}

extern "C" int cam_render_survey_points(const cam_render_t *r, double *world, double *image,
                                        int max)
{
    const scn_camera_t *k = r->cam;
    int n = 0;
    for (int i = 0; i <= k->grid_cols; i++)
        for (int j = 0; j <= k->grid_rows && n < max; j++) {
            double x = k->grid_x0_mm + i * k->cell_mm, y = k->grid_y0_mm + j * k->cell_mm, u, v;
            if (cam_render_project(r, x, y, 0, &u, &v) || u < 0 || v < 0 || u > k->width_px - 1 ||
                v > k->height_px - 1)
                continue;
            world[2 * n] = x, world[2 * n + 1] = y;
            image[2 * n] = u, image[2 * n + 1] = v;
            n++;
        }
    return n;
}

extern "C" void cam_tracker_cfg(const scenario_t *s, int method, tracker_cfg_t *c)
{
    const scn_camera_t *k = &s->camera;
    tracker_cfg_defaults(c);
    c->width_px = k->width_px;
    c->height_px = k->height_px;
    c->channels = 1;
    c->method = method;
    c->fx_px = c->fy_px = k->focal_px;
    c->cx_px = 0.5 * (k->width_px - 1);
    c->cy_px = 0.5 * (k->height_px - 1);
    c->k1 = k->k1;
    c->k2 = k->k2;
    for (int sh : { TRK_TRIANGLE, TRK_PENTAGON, TRK_HEXAGON }) {
        int n = sh == TRK_TRIANGLE ? 3 : sh == TRK_PENTAGON ? 5 : 6;
        c->marker_height_mm[sh] = k->marker_height_mm;
        c->marker_area_mm2[sh] = 0.5 * n * pow(k->marker_radius_mm, 2) * sin(2 * M_PI / n);
    }
    c->marker_height_mm[TRK_RECTANGLE] = k->has_object ? k->object_height_mm : k->marker_height_mm;
    c->marker_area_mm2[TRK_RECTANGLE] =
        k->has_object ? k->object_marker_length_mm * k->object_marker_width_mm : 0;
    c->marker_height_mm[TRK_SQUARE] = 0;
    c->marker_area_mm2[TRK_SQUARE] = k->ref_side_mm * k->ref_side_mm;
    c->cell_mm = k->cell_mm;
    c->grid_x0_mm = k->grid_x0_mm;
    c->grid_y0_mm = k->grid_y0_mm;
    c->grid_cols = k->grid_cols;
    c->grid_rows = k->grid_rows;
    c->ref_side_mm = k->ref_side_mm;
    c->ref_col = k->ref_col;
    c->ref_row = k->ref_row;
}
