/* camera: the overhead camera of paper 003, emulated, with its tracker, as
 * one lockstep participant named CAMERA (docs/architecture.md sections 3-4).
 *
 *   camera --scenario FILE [--lcm URL] [--quiet] [--save-frames DIR]
 *
 * It works on each SIM_TICK in which a new frame period (1000/fps ms) begins
 * (lockstep_takes_part(), the rule the arena applies too), pipelined so that
 * it is off the lockstep's critical path: on camera tick k it publishes the
 * poses that are due (see below), copies the tick's ground truth (truth[] =
 * the poses at the tick's utime), acks on SIM_ACK_CAMERA at once, and only
 * then renders frame k from that truth (sim/camera/render.cpp) and runs the
 * tracker library on it in this same process (host/tracker: one process
 * keeps the bus quiet, every process on the udpm group wakes for every
 * message), while the arena, robots and command center go on with ticks
 * k, k+1, ... (the launcher runs the camera on another CPU than theirs).
 * Frame k's CAMERA_POSES (and CAMERA_IMAGE, a JPEG under 60 KB, if the
 * scenario asks) is published at the next camera tick at the earliest,
 * before that tick's ack: which tick a pose message goes out in is fixed,
 * so every run is the same. It is stamped with frame k's utime;
 * publish_utime is the utime of the tick it is published in, and a reader
 * that must be deterministic takes it from tick publish_utime + 1 on (as
 * the command center does with statuses). Tick 0, the start barrier, is
 * only acked; a repeated tick gets the stored ack again; tick -1 ends the
 * process.
 *
 * Faults (scenario camera section): a dropped frame (drop_probability, from
 * the camera's own seeded generator) publishes nothing; with latency_ms the
 * poses of frame k are published at the first camera tick at or after
 * utime_k + latency (and after utime_k: latency 0 = the next camera tick),
 * still stamped with utime_k. The tracker is calibrated at start as a real
 * set-up is, through images only (selfcal.h: chessboard views, the board
 * laid on the floor at measured places, the marker height as measured);
 * with camera.calibration: oracle, for comparison, it takes the renderer's
 * own intrinsics and the pose from solvePnP on the grid's corner points as
 * seen in the image (surveyed points, 0.2 px measuring noise). With
 * camera.method: paper it tracks as paper 003 does (bounding-box centre,
 * p_cell from the reference square; make bench-camera's third line).
 *
 * --save-frames DIR writes every rendered frame as DIR/frame_NNNNNN.png
 * with the detections drawn (outline centre, heading, shape and cell).
 * Exit status: 0 end of run, 1 tracker failure, 2 bad arguments or
 * scenario, 3 LCM error.
 */
#include <lcm/lcm.h>
#include <math.h>
#include <cmath>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>


#include <algorithm>
#include <deque>
#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>

extern "C" {   /* C headers without their own guards */
#include "bus_auth.h"
#include "bus.h"
#include "bus_filter.h"
#include "cli.h"
#include "participant.h"
#include "lockstep.h"
#include "scenario.h"
}
#include "ftb_camera_image_t.h"
#include "ftb_camera_poses_t.h"
#include "ftb_sim_ack_t.h"
#include "ftb_sim_tick_t.h"
#include "render.h"
#include "selfcal.h"
#include "tracker.h"

#define MAX_MARKERS 64
#define IMAGE_MAX_BYTES 60000
#define SURVEY_NOISE_PX 0.2

namespace {

struct Frame {                  /* poses waiting for their publish time */
    int64_t utime, due_utime;
    int32_t seq;
    float detect_ms;
    std::vector<ftb_camera_pose_t> poses;
    std::vector<uint8_t> jpeg;  /* CAMERA_IMAGE, if the scenario asks for it */
};

struct Camera {
    scenario_t scn;
    lcm_t *lcm = nullptr;
    cam_render_t *render = nullptr;
    tracker_t *tracker = nullptr;
    rng_t faults;           /* drops and survey noise: the camera's own stream */
    const char *save_dir = nullptr;
    participant_t part;     /* the lockstep: SIM_TICK in, SIM_ACK_CAMERA out (common/participant.h) */
    int quiet = 0, failed = 0;
    int32_t tick = -1, seq = 0;
    int64_t utime = 0;
    std::vector<cam_body_t> truth;
    std::vector<cam_body_t> objects;   /* the pushable objects' true poses */
    std::deque<Frame> pending;
    long rendered = 0, dropped = 0, published = 0, markers = 0;
    double detect_ms_sum = 0, render_ms_sum = 0;
    /* steady state: CPU from the first ack of tick 0 (start-up done) to tick -1 */
    int steady = 0;                  /* the window is open */
    double steady_wall0 = 0, steady_cpu0 = 0;
    double cpu_render_s = 0, cpu_detect_s = 0, cpu_output_s = 0;   /* this thread's, in the window */
};

double cpu_s(clockid_t clock)
{
    struct timespec ts;
    clock_gettime(clock, &ts);
    return ts.tv_sec + ts.tv_nsec * 1e-9;
}
double thread_cpu_s() { return cpu_s(CLOCK_THREAD_CPUTIME_ID); }

/* The truth of the tick to render, skipping poses that are not finite. */
void take_truth(Camera *c, const ftb_sim_tick_t *t)
{
    c->tick = t->tick;
    c->utime = t->utime;
    c->truth.clear();
    for (int i = 0; i < t->n_robots; i++) {
        const ftb_truth_pose_t *p = &t->truth[i];
        if (std::isfinite(p->x_mm) && std::isfinite(p->y_mm) && std::isfinite(p->theta_rad))
            c->truth.push_back(cam_body_t{ p->robot_id, p->x_mm, p->y_mm, p->theta_rad });
        else
            bus_reject("camera", "SIM_TICK", "a truth pose is NaN or infinite: not drawn");
    }
    c->objects.clear();   /* the pushable objects, in the scenario's order (object_id = index + 1) */
    for (int i = 0; i < t->n_objects && i < c->scn.world.n_objects; i++) {
        const ftb_object_pose_t *o = &t->objects[i];
        if (o->object_id != i + 1 || !std::isfinite(o->x_mm) || !std::isfinite(o->y_mm) ||
            !std::isfinite(o->theta_rad)) {
            bus_reject("camera", "SIM_TICK", "an object pose is out of order, NaN or infinite: objects not drawn");
            c->objects.clear();
            break;
        }
        c->objects.push_back(cam_body_t{ o->object_id, o->x_mm, o->y_mm, o->theta_rad });
    }
}

void save_frame(Camera *c, const uint8_t *px, int stride, const tracker_marker_t *m, int n)
{
    const scn_camera_t *k = &c->scn.camera;
    cv::Mat gray(k->height_px, k->width_px, CV_8UC1, (void *)px, (size_t)stride), bgr;
    cv::cvtColor(gray, bgr, cv::COLOR_GRAY2BGR);
    for (int i = 0; i < n; i++) {
        cv::Point2d p(m[i].u_px, m[i].v_px);
        cv::Scalar col = m[i].robot_id ? cv::Scalar(0, 200, 0) : cv::Scalar(0, 160, 255);
        cv::circle(bgr, p, 3, col, 1, cv::LINE_AA);
        if (m[i].has_heading)   /* image rows run along world -y */
            cv::line(bgr, p, p + 25.0 * cv::Point2d(cos(m[i].theta_rad), -sin(m[i].theta_rad)),
                     cv::Scalar(0, 0, 255), 1, cv::LINE_AA);
        char label[64];
        snprintf(label, sizeof label, "%s (%d,%d)", tracker_shape_name(m[i].shape), m[i].col, m[i].row);
        cv::putText(bgr, label, p + cv::Point2d(8, -8), cv::FONT_HERSHEY_SIMPLEX, 0.35, col, 1,
                    cv::LINE_AA);
    }
    char path[512];
    snprintf(path, sizeof path, "%s/frame_%06d.png", c->save_dir, (int)c->seq);
    bool ok = false;
    try {
        ok = cv::imwrite(path, bgr);
    } catch (const cv::Exception &) {
        ok = false;
    }
    if (!ok) {
        fprintf(stderr, "camera: cannot write %s: frames are no longer saved\n", path);
        c->save_dir = nullptr;
    }
}

/* The frame as a JPEG under IMAGE_MAX_BYTES into *buf (left empty if none fits). */
void encode_image(Camera *c, const uint8_t *px, int stride, std::vector<uint8_t> *buf)
{
    const scn_camera_t *k = &c->scn.camera;
    cv::Mat gray(k->height_px, k->width_px, CV_8UC1, (void *)px, (size_t)stride);
    for (int q = k->jpeg_quality; q >= 5; q -= 10) {   /* the bus carries < 64 KB a message */
        cv::imencode(".jpg", gray, *buf, { cv::IMWRITE_JPEG_QUALITY, q });
        if (buf->size() <= IMAGE_MAX_BYTES)
            break;
    }
    if (buf->size() > IMAGE_MAX_BYTES)
        buf->clear();
}

/* Render, track and queue the frame of the current tick. 0, or -1 on a
 * tracker failure (named on stderr). */
int take_frame(Camera *c)
{
    const scn_camera_t *k = &c->scn.camera;
    int32_t seq = c->seq;
    if (k->drop_probability > 0 && rng_uniform(&c->faults) < k->drop_probability) {
        c->dropped++;
        c->seq++;
        return 0;
    }
    int stride, n = 0;
    double tr = bus_wall_s(), cr = thread_cpu_s();
    cam_render_set_objects(c->render, c->objects.data(), (int)c->objects.size());
    const uint8_t *px = cam_render_frame(c->render, c->truth.data(), (int)c->truth.size(), &stride);
    tracker_marker_t m[MAX_MARKERS];
    double t0 = bus_wall_s(), c0 = thread_cpu_s();
    c->render_ms_sum += (t0 - tr) * 1e3;
    c->cpu_render_s += c0 - cr;
    if (tracker_detect(c->tracker, px, k->width_px, k->height_px, stride, m, MAX_MARKERS, &n)) {
        fprintf(stderr, "camera: frame %d: %s\n", (int)seq, tracker_error(c->tracker));
        return -1;
    }
    double c1 = thread_cpu_s();
    c->cpu_detect_s += c1 - c0;
    /* pipelined: rendered after the ack, so due at the next camera tick at the earliest */
    int64_t latency_us = std::max<int64_t>(1, llround(k->latency_ms * 1000.0));
    Frame f{ c->utime, c->utime + latency_us, seq,
             (float)((bus_wall_s() - t0) * 1e3), {}, {} };
    for (int i = 0; i < n; i++)
        f.poses.push_back(ftb_camera_pose_t{
            c->utime, (int8_t)m[i].shape, (int16_t)m[i].robot_id, (float)m[i].x_mm,
            (float)m[i].y_mm, (int8_t)m[i].has_heading, (float)m[i].theta_rad, (int16_t)m[i].col,
            (int16_t)m[i].row, (float)m[i].u_px, (float)m[i].v_px, (float)m[i].quality });
    c->rendered++;
    c->markers += n;
    c->detect_ms_sum += f.detect_ms;
    if (c->save_dir)
        save_frame(c, px, stride, m, n);
    if (k->publish_image)
        encode_image(c, px, stride, &f.jpeg);
    c->pending.push_back(f);
    c->seq++;
    c->cpu_output_s += thread_cpu_s() - c1;
    return 0;
}

/* Publish, oldest first, every queued frame whose time has come. */
void publish_due(Camera *c)
{
    const scn_camera_t *k = &c->scn.camera;
    while (!c->pending.empty() && c->pending.front().due_utime <= c->utime) {
        Frame &f = c->pending.front();
        ftb_camera_poses_t m = { f.utime, c->utime, f.seq, (int16_t)k->width_px,
                                 (int16_t)k->height_px, f.detect_ms, (int16_t)f.poses.size(),
                                 f.poses.data() };
        ftb_camera_poses_t_publish(c->lcm, "CAMERA_POSES", &m);
        if (!f.jpeg.empty()) {
            ftb_camera_image_t im = { f.utime, f.seq, (int16_t)k->width_px, (int16_t)k->height_px,
                                      FTB_CAMERA_IMAGE_T_FORMAT_JPEG, (int32_t)f.jpeg.size(),
                                      f.jpeg.data() };
            ftb_camera_image_t_publish(c->lcm, "CAMERA_IMAGE", &im);
        }
        c->published++;
        c->pending.pop_front();
    }
}

/* The CPU the whole process used per tick from the first ack of tick 0 to
 * the end (tick -1): start-up (OpenCV, noise table, background,
 * calibration) left out; split into rendering, detection, output (pose
 * messages, JPEG, saved frames) and the rest (waking for and reading every
 * message on the bus, acks). On stderr unless --quiet; as JSON into the
 * file $FTB_CAMERA_STATS if set (tools/bench/bench.py --camera), with the
 * window's CLOCK_MONOTONIC ends so other processes can be measured over
 * the same window. */
void report_steady(Camera *c, double wall1, double cpu1)
{
    int ticks = std::max(1, (int)(c->part.latest_utime / (c->scn.tick_ms * 1000LL)));
    double total = cpu1 - c->steady_cpu0;
    double rest = total - c->cpu_render_s - c->cpu_detect_s - c->cpu_output_s;
    double us = 1e6 / ticks;
    if (!c->quiet)
        fprintf(stderr, "camera: steady state (%d ticks after tick 0, %ld frames): %.1f us of CPU "
                        "per tick = rendering %.1f + detection %.1f + output %.1f + bus and "
                        "acks %.1f\n",
                ticks, c->rendered, total * us, c->cpu_render_s * us, c->cpu_detect_s * us,
                c->cpu_output_s * us, rest * us);
    const char *path = getenv("FTB_CAMERA_STATS");
    if (!path || !*path)
        return;
    FILE *f = fopen(path, "w");
    if (!f) {
        fprintf(stderr, "camera: cannot write %s\n", path);
        return;
    }
    fprintf(f, "{\"ticks\": %d, \"frames\": %ld, \"wall0_s\": %.6f, \"wall1_s\": %.6f, "
               "\"cpu_s\": %.6f, \"cpu_us_per_tick\": %.2f, \"render_us_per_tick\": %.2f, "
               "\"detect_us_per_tick\": %.2f, \"output_us_per_tick\": %.2f, "
               "\"bus_us_per_tick\": %.2f, \"render_us_per_frame\": %.2f, "
               "\"detect_us_per_frame\": %.2f}\n",
            ticks, c->rendered, c->steady_wall0, wall1, total, total * us, c->cpu_render_s * us,
            c->cpu_detect_s * us, c->cpu_output_s * us, rest * us,
            c->rendered ? 1e6 * c->cpu_render_s / c->rendered : 0.0,
            c->rendered ? 1e6 * c->cpu_detect_s / c->rendered : 0.0);
    fclose(f);
}

/* The tracker. calibration: self (the default): calibrated through the
 * emulator's images and a user's measurements (selfcal.h, make
 * bench-camera's headline). calibration: oracle, for comparison only: the
 * renderer's own intrinsics and marker height, the pose by solvePnP on the
 * surveyed grid corners as seen in the image (their exact image + 0.2 px).
 * method: paper: paper 003's own method and calibration (selfcal.h,
 * cam_paper_tracker(): the reference square in one frame). */
int calibrate(Camera *c)
{
    tracker_cfg_t cfg;
    char err[320];
    if (c->scn.camera.paper_method) {   /* its line even with --quiet: the run's record says which */
        c->tracker = cam_paper_tracker(&c->scn, c->render, err, sizeof err);
        if (!c->tracker) {
            fprintf(stderr, "camera: %s: %s\n", c->scn.file, err);
            return -1;
        }
        fprintf(stderr, "camera: method paper (paper 003's: bounding-box centre in pixels, p_cell and the cell "
                        "from the reference square in cell (%d, %d), heading toward the dot; no camera model)\n",
                c->scn.camera.ref_col, c->scn.camera.ref_row);
        return 0;
    }
    if (!c->scn.camera.oracle) {
        cam_selfcal_t k;
        c->tracker = cam_self_calibrated_tracker(&c->scn, c->render, (unsigned long)c->scn.seed, &k, err, sizeof err);
        if (!c->tracker) {
            fprintf(stderr, "camera: %s: %s\n", c->scn.file, err);
            return -1;
        }
        fprintf(stderr, "camera: calibration self: %d chessboard views, reprojection %.2f px, f %.1f px "
                    "(emulator %.1f); pose from the board on the floor at 4 places, %.2f px\n", k.views, k.rms_in_px,
                    k.got.fx_px, c->scn.camera.focal_px, k.rms_pose_px);
        return 0;
    }
    cam_tracker_cfg(&c->scn, TRK_METHOD_CALIBRATED, &cfg);
    c->tracker = tracker_create(&cfg, err, sizeof err);
    if (!c->tracker) {
        fprintf(stderr, "camera: %s: %s\n", c->scn.file, err);
        return -1;
    }
    std::vector<double> world(2 * 4096), image(2 * 4096);
    int n = cam_render_survey_points(c->render, world.data(), image.data(), 4096);
    for (int i = 0; i < 2 * n; i++) {   /* measuring the points in the image: 0.2 px (1 sigma) */
        double u1 = 1.0 - rng_uniform(&c->faults), u2 = rng_uniform(&c->faults);
        image[i] += SURVEY_NOISE_PX * sqrt(-2 * log(u1)) * cos(2 * M_PI * u2);
    }
    double rms;   /* its line even with --quiet, as the self-calibration's: the run's record says which */
    if (tracker_calibrate_points(c->tracker, world.data(), image.data(), n, &rms)) {
        fprintf(stderr, "camera: %s: calibration from %d grid corners in view: %s\n",
                c->scn.file, n, tracker_error(c->tracker));
        return -1;
    }
    fprintf(stderr, "camera: calibration oracle (the renderer's own intrinsics, for comparison): "
                "pose on %d grid corners, reprojection %.2f px rms\n", n, rms);
    return 0;
}

}  // namespace

static const char USAGE[] =
    "usage: camera --scenario FILE [--lcm URL] [--quiet] [--save-frames DIR]\n"
    "The overhead camera of paper 003, emulated (OpenCV), with its marker tracker: a lockstep\n"
    "participant (SIM_ACK_CAMERA) at the scenario's frame rate, publishing CAMERA_POSES and,\n"
    "if the scenario asks, CAMERA_IMAGE. Started by tools/launch/run.py when the scenario has a camera.\n"
    "  --scenario FILE   scenario to run (YAML, with a camera: section)\n"
    "  --lcm URL         LCM provider URL (default: LCM_DEFAULT_URL, else udpm://239.255.76.67:7667?ttl=0)\n"
    "  --quiet           no progress output\n"
    "  --save-frames DIR write every frame as DIR/frame_NNNNNN.png with the detections drawn\n"
    "Exit status: 0 end of run, 1 tracker failure, 2 bad arguments or scenario, 3 LCM error.\n";

int main(int argc, char **argv)
{
    static Camera cam;
    Camera *c = &cam;
    std::vector<char *> args;   /* --save-frames is ours; the rest is cli.h's */
    for (int i = 0; i < argc; i++) {
        if (!strcmp(argv[i], "--save-frames")) {
            if (i + 1 >= argc) {
                fprintf(stderr, "camera: --save-frames needs a directory\n");
                return 2;
            }
            c->save_dir = argv[++i];
        } else {
            args.push_back(argv[i]);
        }
    }
    cli_t cli;
    cli_parse(&cli, (int)args.size(), args.data(), "camera", USAGE);
    cli_load_scenario(&cli, &c->scn, "camera");
    c->quiet = cli.quiet;
    if (!c->scn.camera.enabled) {
        fprintf(stderr, "camera: %s: the scenario has no camera section\n", c->scn.file);
        return 2;
    }
    char err[512];
    c->render = cam_render_create(&c->scn, c->scn.seed, err, sizeof err);
    if (!c->render) {
        fprintf(stderr, "camera: %s\n", err);
        return 2;
    }
    c->faults.state = c->scn.seed * 0x2545F4914F6CDD1DULL + 0x64726f70ULL;   /* "drop" */
    if (calibrate(c))
        return 2;
    if (bus_auth_start("CAMERA", "camera"))
        return 2;
    c->lcm = lcm_create(cli.lcm_url);
    if (!c->lcm) {
        fprintf(stderr, "camera: cannot open LCM at %s\n", cli.lcm_url);
        return 3;
    }
    participant_cfg_t pcfg = { "camera", cli.run_id, c->scn.tick_ms, 1000.0 / c->scn.camera.fps };
    if (participant_init(&c->part, tx_lcm(c->lcm), "CAMERA", &pcfg)) {
        fprintf(stderr, "camera: cannot subscribe on %s\n", cli.lcm_url);
        return 3;
    }
    /* participant_init() subscribed with bus_subscribe(): the kernel passes
     * us SIM_TICK only, not the robots' acks and statuses (bus_filter.h) */
    if (!c->quiet)
        fprintf(stderr, "camera: %s\n", bus_filter_active() ? "the kernel passes us SIM_TICK only"
                                                            : "reading every message of the bus");
    int rc;
    while (!c->failed && (rc = participant_wait(&c->part, 10.0 + c->scn.ack_timeout_s)) == 1) {
        take_truth(c, participant_tick(&c->part));
        /* frames rendered after earlier acks that are due now go out before this ack */
        if (c->tick > 0) {
            double p0 = thread_cpu_s();
            publish_due(c);
            c->cpu_output_s += thread_cpu_s() - p0;
        }
        ftb_sim_ack_t ack = ftb_sim_ack_t{ 0, 0, 0, 0, 0, nullptr, nullptr };
        participant_ack(&c->part, &ack);
        if (c->tick == 0 && !c->steady) {   /* start-up is over: open the window */
            c->steady = 1;
            c->steady_wall0 = bus_wall_s();
            c->steady_cpu0 = cpu_s(CLOCK_PROCESS_CPUTIME_ID);
            c->cpu_render_s = c->cpu_detect_s = c->cpu_output_s = 0;
        }
        /* then this tick's frame, from the truth copied in take_truth(), while the
         * others go on (tick 0 is the start barrier: ack only) */
        if (c->tick > 0 && take_frame(c)) {
            c->failed = 1;
            break;
        }
    }
    if (!c->failed && rc == -1) {
        fprintf(stderr, "camera: LCM receive failed\n");
        return 3;
    }
    if (!c->failed && rc == -2) {
        fprintf(stderr, "camera: no SIM_TICK of this run for %.0f s: is the arena running?\n",
                10.0 + c->scn.ack_timeout_s);
        return 3;
    }
    if (c->steady)
        report_steady(c, bus_wall_s(), cpu_s(CLOCK_PROCESS_CPUTIME_ID));
    if (!c->quiet)
        fprintf(stderr, "camera: %ld frames rendered, %ld dropped, %ld published (%ld still "
                        "delayed at the end), %.1f markers a frame, rendering %.3f ms and "
                        "detection %.3f ms mean\n",
                c->rendered, c->dropped, c->published, (long)c->pending.size(),
                c->rendered ? (double)c->markers / c->rendered : 0.0,
                c->rendered ? c->render_ms_sum / c->rendered : 0.0,
                c->rendered ? c->detect_ms_sum / c->rendered : 0.0);
    cam_render_destroy(c->render);
    tracker_destroy(c->tracker);
    lcm_destroy(c->lcm);
    return c->failed ? 1 : 0;
}
