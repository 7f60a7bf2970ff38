/* bench-camera: accuracy and speed of the overhead camera tracker, against
 * ground truth, for our method and for our reconstruction of paper 003's.
 *
 *   build/bin/bench-camera [--frames N] [--seed S]      (make bench-camera)
 *
 * Scene: a 1.2 m x 1.2 m walled arena with the paper's 7 x 7 grid of 170 mm
 * cells, the default camera of scenario_camera.h (640 x 480, 1.6 m up,
 * k1 -0.03, k2 0.004, noise 2 gray levels, blur 0.6 px). Each frame puts 5
 * robots (markers triangle, pentagon, hexagon, triangle, pentagon) at random
 * non-overlapping poses anywhere in the arena, renders it with the emulator
 * (sim/camera/render.cpp) and runs three trackers on the same frame:
 *   ours, self-calibrated (the headline): intrinsics from chessboard images
 *          the emulator renders, the pose from the board on the floor at
 *          measured places, the marker height as measured (see
 *          self_calibrated_tracker()); rays cut with the marker plane,
 *          outline centroid, n-fold outline angle + dot;
 *   ours, oracle: the same tracker given the emulator's exact intrinsics
 *          and marker height and the exact image of the grid corners with
 *          0.2 px noise for solvePnP;
 *   paper 003's method, as we reconstruct it (the paper reports no
 *          accuracy): bounding-box centre, p_cell and the cell from the
 *          reference square, heading from the box centre toward the dot.
 * A detection is matched to the nearest true marker of the same shape.
 * Printed: position error rms and p95 [mm], heading error rms [deg], the
 * grid-cell hit rate over markers whose centre is more than 10 mm from a
 * cell border, the detection rate; then the detection time per frame for 5
 * and 50 markers (median and p95, on one core: the process pins itself to
 * CPU 0). Figures only; it asserts nothing.
 */
#define _GNU_SOURCE
#include <math.h>
#include <sched.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>

#include "render.h"
#include "selfcal.h"
#include "scenario.h"
#include "tracker.h"

#define MAX_BODIES 64
#define MAX_FOUND 128
#define MATCH_MM 60.0
#define BORDER_MM 10.0

static const char *const SCENARIO_YAML =
    "name: bench_camera\nseed: 1\nduration_s: 1\n"
    "arena: {x_mm: [0, 1200], y_mm: [0, 1200], walls: true}\n"
    "robots:\n  - id: 1\n    start: {x_mm: 300, y_mm: 300, theta_deg: 0}\n    tasks: []\n"
    "camera: {}\n";
static const char *scenario_yaml(void) { const char *e = getenv("BENCH_CAMERA_YAML"); return e ? e : SCENARIO_YAML; }

typedef struct {
    long n, hits, cell_n, cell_hits, with_heading, truths;
    double se_pos, se_head;
    double *pos_err;
} stats_t;

static double now_s(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return ts.tv_sec + ts.tv_nsec * 1e-9;
}

static int cmp_double(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return (x > y) - (x < y);
}

static double percentile(double *v, long n, double p)
{
    if (n == 0)
        return NAN;
    qsort(v, (size_t)n, sizeof *v, cmp_double);
    long i = (long)floor(p * (n - 1) + 0.5);
    return v[i];
}

static double wrap(double a)
{
    while (a > M_PI) a -= 2 * M_PI;
    while (a <= -M_PI) a += 2 * M_PI;
    return a;
}

static int shape_of_id(int id)
{
    return id == 1 ? TRK_TRIANGLE : id == 2 ? TRK_PENTAGON : id == 3 ? TRK_HEXAGON : TRK_NONE;
}

/* Random poses, markers anywhere in the arena; bodies (150 x 100 mm, the
 * chassis centre 37.5 mm behind the axle) do not overlap each other or the
 * reference square's cell, as in a real run. */
static int random_poses(rng_t *rng, const scenario_t *s, cam_body_t *b, int n)
{
    const double margin = 45, spacing = 185, back = 37.5;
    const scn_camera_t *c = &s->camera;
    double rx = c->grid_x0_mm + (c->ref_col + 0.5) * c->cell_mm;
    double ry = c->grid_y0_mm + (c->ref_row + 0.5) * c->cell_mm;
    for (int i = 0, tries = 0; i < n; tries++) {
        if (tries > 10000)
            return -1;
        double x = s->x_min_mm + margin + rng_uniform(rng) * (s->x_max_mm - s->x_min_mm - 2 * margin);
        double y = s->y_min_mm + margin + rng_uniform(rng) * (s->y_max_mm - s->y_min_mm - 2 * margin);
        double th = (rng_uniform(rng) * 2 - 1) * M_PI;
        double bx = x - back * cos(th), by = y - back * sin(th);   /* chassis centre */
        int ok = fmax(fabs(bx - rx), fabs(by - ry)) > 0.5 * c->cell_mm + 0.5 * spacing;
        for (int k = 0; k < i; k++)
            ok &= hypot(b[k].x_mm - back * cos(b[k].theta_rad) - bx,
                        b[k].y_mm - back * sin(b[k].theta_rad) - by) > spacing;
        if (!ok)
            continue;
        b[i] = (cam_body_t){ .id = 1 + i % 3, .x_mm = x, .y_mm = y, .theta_rad = th };
        i++;
    }
    return 0;
}

static void score(const scn_camera_t *c, const cam_body_t *b, int nb, const tracker_marker_t *m,
                  int nm, stats_t *st)
{
    st->truths += nb;
    for (int i = 0; i < nb; i++) {
        int best = -1;
        double best_d = MATCH_MM;
        for (int k = 0; k < nm; k++) {
            double d = hypot(m[k].x_mm - b[i].x_mm, m[k].y_mm - b[i].y_mm);
            if (m[k].shape == shape_of_id(b[i].id) && d < best_d)
                best = k, best_d = d;
        }
        if (best < 0) {
            if (getenv("BENCH_CAMERA_VERBOSE"))
                fprintf(stderr, "missed %s at (%.1f, %.1f) %.1f deg\n",
                        tracker_shape_name(shape_of_id(b[i].id)), b[i].x_mm, b[i].y_mm,
                        b[i].theta_rad * 180 / M_PI);
            continue;
        }
        st->hits++;
        st->pos_err[st->n++] = best_d;
        st->se_pos += best_d * best_d;
        if (m[best].has_heading) {
            double e = wrap(m[best].theta_rad - b[i].theta_rad);
            st->se_head += e * e;
            st->with_heading++;
        }
        double fx = (b[i].x_mm - c->grid_x0_mm) / c->cell_mm, fy = (b[i].y_mm - c->grid_y0_mm) / c->cell_mm;
        double bx = fmin(fx - floor(fx), ceil(fx) - fx) * c->cell_mm;
        double by = fmin(fy - floor(fy), ceil(fy) - fy) * c->cell_mm;
        int inside = fx >= 0 && fx < c->grid_cols && fy >= 0 && fy < c->grid_rows;
        if (inside && bx > BORDER_MM && by > BORDER_MM) {
            st->cell_n++;
            st->cell_hits += m[best].col == (int)floor(fx) && m[best].row == (int)floor(fy);
        }
    }
}

static void print_stats(const char *name, stats_t *st)
{
    double rms = st->n ? sqrt(st->se_pos / st->n) : NAN;
    double head = st->with_heading ? sqrt(st->se_head / st->with_heading) * 180 / M_PI : NAN;
    printf("  %-22s position rms %6.2f mm (p95 %6.2f, max %6.2f)  heading rms %6.3f deg  "
           "cell hit %7.3f %% (%ld/%ld)  detected %6.2f %%\n",
           name, rms, percentile(st->pos_err, st->n, 0.95), percentile(st->pos_err, st->n, 1.0),
           head, st->cell_n ? 100.0 * st->cell_hits / st->cell_n : NAN, st->cell_hits, st->cell_n,
           st->truths ? 100.0 * st->hits / st->truths : NAN);
}

static tracker_t *make_tracker(const scenario_t *s, cam_render_t *r, int method)
{
    tracker_cfg_t cfg;
    char err[200];
    cam_tracker_cfg(s, method, &cfg);
    tracker_t *t = method == TRK_METHOD_PAPER ? cam_paper_tracker(s, r, err, sizeof err)
                                              : tracker_create(&cfg, err, sizeof err);
    if (!t) {
        fprintf(stderr, "bench-camera: %s\n", err);
        exit(1);
    }
    if (method == TRK_METHOD_CALIBRATED) {
        double w[2 * 128], im[2 * 128], rms;
        int n = cam_render_survey_points(r, w, im, 128);
        rng_t noise = { 12345 };
        for (int i = 0; i < 2 * n; i++) {   /* the points measured in the image: 0.2 px, as sim/camera does */
            double u1 = 1.0 - rng_uniform(&noise), u2 = rng_uniform(&noise);
            im[i] += 0.2 * sqrt(-2 * log(u1)) * cos(2 * M_PI * u2);
        }
        if (tracker_calibrate_points(t, w, im, n, &rms)) {
            fprintf(stderr, "bench-camera: %s\n", tracker_error(t));
            exit(1);
        }
    }
    return t;
}

/* Self-calibration, as a user would do it with a printed chessboard
 * (sim/camera/selfcal.h: the camera process's own). */
static tracker_t *self_calibrated_tracker(const scenario_t *s, cam_render_t *r, unsigned long seed)
{
    const scn_camera_t *c = &s->camera;
    cam_selfcal_t k;
    char err[300];
    tracker_t *t = cam_self_calibrated_tracker(s, r, seed, &k, err, sizeof err);
    if (!t) {
        fprintf(stderr, "bench-camera: %s\n", err);
        exit(1);
    }
    printf("self-calibration: %d chessboard views (%d x %d inner corners, %.0f mm), reprojection %.3f px: "
           "f %.2f / %.2f px (emulator %.2f), centre (%.2f, %.2f) (%.2f, %.2f), k1 %.4f (%g), k2 %.4f (%g);\n"
           "  pose from the board on the floor at 4 places measured to %.1f mm (worst placement off %.2f mm), "
           "reprojection %.3f px; marker height taken as measured %.1f mm high\n",
           k.views, CAM_SELFCAL_COLS, CAM_SELFCAL_ROWS, CAM_SELFCAL_SQ_MM, k.rms_in_px, k.got.fx_px, k.got.fy_px,
           c->focal_px, k.got.cx_px, k.got.cy_px, 0.5 * (c->width_px - 1), 0.5 * (c->height_px - 1), k.got.k1, c->k1,
           k.got.k2, c->k2, CAM_SELFCAL_PLACE_MM, k.worst_place_mm, k.rms_pose_px, CAM_SELFCAL_MARKER_ERR_MM);
    return t;
}

/* Detection time per frame for n markers on a 150 mm lattice (median, p95). */
static void time_detection(const scenario_t *s, cam_render_t *r, tracker_t *t, rng_t *rng, int n,
                           int frames)
{
    cam_body_t b[MAX_BODIES];
    tracker_marker_t m[MAX_FOUND];
    double *ms = malloc(sizeof(double) * (size_t)frames);
    double render_s = 0, found = 0;
    for (int f = 0; f < frames; f++) {
        if (n <= 5)
            random_poses(rng, s, b, n);
        else
            for (int i = 0; i < n; i++) {   /* 8 x 7 lattice but its corner on the reference, jittered */
                int j = i + 1;
                b[i] = (cam_body_t){ .id = 1 + i % 3,
                                     .x_mm = 75 + 150 * (j % 8) + (rng_uniform(rng) - 0.5) * 20,
                                     .y_mm = 85 + 150 * (j / 8) + (rng_uniform(rng) - 0.5) * 20,
                                     .theta_rad = (rng_uniform(rng) * 2 - 1) * M_PI };
            }
        int stride, nm;
        double t0 = now_s();
        const uint8_t *px = cam_render_frame(r, b, n, &stride);
        double t1 = now_s();
        tracker_detect(t, px, s->camera.width_px, s->camera.height_px, stride, m, MAX_FOUND, &nm);
        ms[f] = (now_s() - t1) * 1e3;
        render_s += t1 - t0;
        found += nm - 1;   /* the reference square is always there */
    }
    double avg_found = found / frames;
    double med = percentile(ms, frames, 0.5), p95 = percentile(ms, frames, 0.95);
    printf("  %2d markers: detection %.3f ms median, %.3f ms p95 per frame (%.1f of %d found on "
           "average); rendering %.3f ms mean\n",
           n, med, p95, avg_found, n, render_s / frames * 1e3);
    free(ms);
}

int main(int argc, char **argv)
{
    int frames = 1000;
    unsigned long seed = 1;
    for (int i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--frames") && i + 1 < argc)
            frames = atoi(argv[++i]);
        else if (!strcmp(argv[i], "--seed") && i + 1 < argc)
            seed = strtoul(argv[++i], NULL, 10);
        else if (!strcmp(argv[i], "--help") || !strcmp(argv[i], "-h")) {
            printf("usage: bench-camera [--frames N] [--seed S]\n"
                   "Accuracy (against ground truth) and speed of the overhead camera tracker on\n"
                   "emulated frames (make bench-camera). --frames N frames (default 1000, at least 10),\n"
                   "--seed S for the random scenes (default 1). Prints figures; exit 0.\n");
            return 0;
        } else {
            fprintf(stderr, "bench-camera: unknown option '%s'\nusage: bench-camera [--frames N] [--seed S]\n",
                    argv[i]);
            return 2;
        }
    }
    if (frames < 10)
        frames = 10;
    cpu_set_t one;
    CPU_ZERO(&one);
    CPU_SET(0, &one);
    int pinned = sched_setaffinity(0, sizeof one, &one) == 0;

    static scenario_t s;
    char path[64], err[512];
    snprintf(path, sizeof path, "/tmp/bench_camera_%d.yaml", (int)getpid());
    FILE *f = fopen(path, "w");
    if (!f || fputs(scenario_yaml(), f) < 0 || fclose(f)) {
        fprintf(stderr, "bench-camera: cannot write %s\n", path);
        return 1;
    }
    int rc = scenario_load(&s, path, err, sizeof err);
    unlink(path);
    if (rc) {
        fprintf(stderr, "bench-camera: %s\n", err);
        return 1;
    }
    cam_render_t *r = cam_render_create(&s, seed, err, sizeof err);
    if (!r) {
        fprintf(stderr, "bench-camera: %s\n", err);
        return 1;
    }
    const scn_camera_t *c = &s.camera;
    tracker_t *ours = self_calibrated_tracker(&s, r, seed);
    tracker_t *oracle = make_tracker(&s, r, TRK_METHOD_CALIBRATED);
    tracker_t *paper = make_tracker(&s, r, TRK_METHOD_PAPER);
    printf("bench-camera: %d frames x 5 markers, %dx%d, camera %.0f mm up, f %.1f px, k1 %g k2 %g, "
           "noise %g, blur %g px, marker %.0f mm up, %s\n",
           frames, c->width_px, c->height_px, c->height_mm, c->focal_px, c->k1, c->k2,
           c->noise_sigma, c->blur_sigma_px, c->marker_height_mm, pinned ? "on CPU 0" : "not pinned");

    rng_t rng = { seed * 7919 + 1 };
    stats_t st_ours = { 0 }, st_oracle = { 0 }, st_paper = { 0 };
    st_ours.pos_err = malloc(sizeof(double) * (size_t)frames * 5);
    st_oracle.pos_err = malloc(sizeof(double) * (size_t)frames * 5);
    st_paper.pos_err = malloc(sizeof(double) * (size_t)frames * 5);
    for (int k = 0; k < frames; k++) {
        cam_body_t b[5];
        tracker_marker_t m[MAX_FOUND];
        int stride, nm;
        if (random_poses(&rng, &s, b, 5)) {
            fprintf(stderr, "bench-camera: cannot place 5 robots\n");
            return 1;
        }
        const uint8_t *px = cam_render_frame(r, b, 5, &stride);
        tracker_detect(ours, px, c->width_px, c->height_px, stride, m, MAX_FOUND, &nm);
        score(c, b, 5, m, nm, &st_ours);
        tracker_detect(oracle, px, c->width_px, c->height_px, stride, m, MAX_FOUND, &nm);
        score(c, b, 5, m, nm, &st_oracle);
        tracker_detect(paper, px, c->width_px, c->height_px, stride, m, MAX_FOUND, &nm);
        score(c, b, 5, m, nm, &st_paper);
    }
    printf("accuracy (limits: position <= 3 mm rms, heading <= 1 deg rms, cell 100 %%):\n");
    print_stats("ours, self-calibrated", &st_ours);
    print_stats("ours, oracle", &st_oracle);
    print_stats("paper 003's method", &st_paper);
    printf("  ours, self-calibrated: intrinsics, pose and marker height from images and measurements as above\n"
           "  ours, oracle: the emulator's exact intrinsics and marker height, pose from the exact image of\n"
           "    the grid corners + 0.2 px noise (an upper bound, not a result)\n"
           "  paper 003's method: our reconstruction of it (bounding box, p_cell) on our emulator; the paper\n"
           "    reports no accuracy figure\n");
    printf("speed (limits: 1 ms for 5 markers, 3 ms for 50), our method:\n");
    time_detection(&s, r, ours, &rng, 5, frames);
    time_detection(&s, r, ours, &rng, 50, frames);
    tracker_destroy(ours);
    tracker_destroy(oracle);
    tracker_destroy(paper);
    cam_render_destroy(r);
    free(st_ours.pos_err);
    free(st_oracle.pos_err);
    free(st_paper.pos_err);
    return 0;
}
