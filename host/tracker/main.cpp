/* tracker: the marker tracker on a real camera, a video or image files,
 * publishing CAMERA_POSES like the emulated camera does (sim/camera).
 *
 *   tracker --scenario FILE [--lcm URL] [--points FILE] [--quiet]
 *           (--device N | --video FILE | IMAGE...)
 *
 * The scenario's camera section gives the frame size, the intrinsics
 * (focal_px, k1, k2, principal point at the image centre), the marker
 * planes, the grid and the reference square. The camera pose is the
 * section's nominal one unless --points FILE gives surveyed floor points,
 * one "x_mm y_mm u_px v_px" per line (4 or more), for solvePnP.
 * Frames: --device N and --video FILE through cv::VideoCapture (utime = the
 * wall clock for a device, the video's own position for a file); image
 * files in the order given (utime = index / fps). Every frame is converted
 * to gray. An unreadable file, a device that does not open, or a frame of
 * the wrong size stops the program with a message naming it (exit 2).
 * Exit status: 0 done, 2 bad input, 3 LCM error.
 */
#include <lcm/lcm.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <string>
#include <vector>

#include <opencv2/imgcodecs.hpp>
#include <opencv2/imgproc.hpp>
#include <opencv2/videoio.hpp>

extern "C" {   /* C headers without their own guards */
#include "bus_auth.h"
#include "bus.h"
#include "cli.h"
#include "lockstep.h"
#include "scenario.h"
}
#include "ftb_camera_poses_t.h"
#include "cam_model.h"
#include "tracker.h"

#define MAX_MARKERS 64

static int read_points(const char *path, std::vector<double> *world, std::vector<double> *image)
{
    FILE *f = fopen(path, "r");
    if (!f) {
        fprintf(stderr, "tracker: %s: cannot read calibration points\n", path);
        return -1;
    }
    char line[256];
    int lineno = 0;
    while (fgets(line, sizeof line, f)) {
        lineno++;
        double x, y, u, v;
        char *p = line + strspn(line, " \t");
        if (*p == '#' || *p == '\n' || *p == '\0')
            continue;
        if (sscanf(p, "%lf %lf %lf %lf", &x, &y, &u, &v) != 4) {
            fprintf(stderr, "tracker: %s:%d: expected 'x_mm y_mm u_px v_px'\n", path, lineno);
            fclose(f);
            return -1;
        }
        world->insert(world->end(), { x, y });
        image->insert(image->end(), { u, v });
    }
    fclose(f);
    return 0;
}

static int64_t wall_utime(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_REALTIME, &ts);
    return (int64_t)ts.tv_sec * 1000000 + ts.tv_nsec / 1000;
}

static const char USAGE[] =
    "usage: tracker --scenario FILE [--lcm URL] [--points FILE] [--quiet]\n"
    "               (--device N | --video FILE | IMAGE...)\n"
    "The marker tracker of paper 003 on a real camera, a video or image files, publishing\n"
    "CAMERA_POSES as the emulated camera does. Markers: robots 1-9 (triangle, pentagon,\n"
    "hexagon for 1-3; the same 1.35 times larger for 4-6, 1.8 times for 7-9); the square is\n"
    "the reference, the rectangle the object.\n"
    "  --scenario FILE   the camera: section gives frame size, intrinsics, marker planes, grid\n"
    "  --lcm URL         LCM provider URL (default: LCM_DEFAULT_URL, else udpm://239.255.76.67:7667?ttl=0)\n"
    "  --points FILE     surveyed floor points, one 'x_mm y_mm u_px v_px' a line (4 or more),\n"
    "                    for solvePnP; default: the scenario camera's nominal pose\n"
    "  --device N        frames from camera device N (cv::VideoCapture; utime = wall clock)\n"
    "  --video FILE      frames from a video file (utime = its own position)\n"
    "  IMAGE...          image files in order (utime = index / fps)\n"
    "  --quiet           no progress output\n"
    "Exit status: 0 done, 2 bad input, 3 LCM error.\n";

int main(int argc, char **argv)
{
    static scenario_t scn;
    const char *points = nullptr, *video = nullptr;
    int device = -1;
    std::vector<std::string> images;
    std::vector<char *> args;   /* what cli.h does not know is ours */
    for (int i = 0; i < argc; i++) {
        int more = i + 1 < argc;
        if (!strcmp(argv[i], "--points") && more)
            points = argv[++i];
        else if (!strcmp(argv[i], "--video") && more)
            video = argv[++i];
        else if (!strcmp(argv[i], "--device") && more)
            device = atoi(argv[++i]);
        else if (i > 0 && argv[i][0] != '-' && strcmp(argv[i - 1], "--scenario") &&
                 strcmp(argv[i - 1], "--lcm"))
            images.push_back(argv[i]);
        else
            args.push_back(argv[i]);
    }
    cli_t cli;
    cli_parse(&cli, (int)args.size(), args.data(), "tracker", USAGE);
    cli_load_scenario(&cli, &scn, "tracker");
    if (!scn.camera.enabled) {
        fprintf(stderr, "tracker: %s: the scenario has no camera section\n", scn.file);
        return 2;
    }
    if ((device >= 0) + (video != nullptr) + !images.empty() != 1) {
        fprintf(stderr, "tracker: give one source: --device N, --video FILE or image files\n");
        return 2;
    }
    tracker_cfg_t cfg;
    char err[512];
    cam_tracker_cfg(&scn, TRK_METHOD_CALIBRATED, &cfg);
    tracker_t *t = tracker_create(&cfg, err, sizeof err);
    if (!t) {
        fprintf(stderr, "tracker: %s: %s\n", scn.file, err);
        return 2;
    }
    std::vector<double> world, image;
    if (points) {
        if (read_points(points, &world, &image))
            return 2;
    } else {   /* the nominal pose of the scenario's camera: its model's own view of the grid */
        if (!scn.camera.enabled) {
            fprintf(stderr, "tracker: %s: the scenario has no camera section\n", scn.file);
            return 2;
        }
        cam_model_t model;
        cam_model_init(&model, &scn.camera);
        world.resize(2 * 4096);
        image.resize(2 * 4096);
        int n = cam_model_survey_points(&model, &scn.camera, world.data(), image.data(), 4096);
        world.resize(2 * n);
        image.resize(2 * n);
    }
    if (tracker_calibrate_points(t, world.data(), image.data(), (int)world.size() / 2, nullptr)) {
        fprintf(stderr, "tracker: %s: %s\n", points ? points : scn.file, tracker_error(t));
        return 2;
    }
    if (bus_auth_start("TRACKER", "tracker"))
        return 2;
    lcm_t *lcm = lcm_create(cli.lcm_url);
    if (!lcm) {
        fprintf(stderr, "tracker: cannot open LCM at %s\n", cli.lcm_url);
        return 3;
    }
    cv::VideoCapture cap;
    std::string source = video ? video : device >= 0 ? "device " + std::to_string(device) : "";
    if (video || device >= 0) {
        bool ok = video ? cap.open(video) : cap.open(device);
        if (!ok) {
            fprintf(stderr, "tracker: %s: cannot open\n", source.c_str());
            return 2;
        }
    }
    cv::Mat frame, gray;
    for (int32_t seq = 0;; seq++) {
        int64_t utime;
        if (!images.empty()) {
            if (seq >= (int32_t)images.size())
                break;
            source = images[(size_t)seq];
            frame = cv::imread(source, cv::IMREAD_GRAYSCALE);
            if (frame.empty()) {
                fprintf(stderr, "tracker: %s: cannot read image (missing or not an image)\n",
                        source.c_str());
                return 2;
            }
            utime = (int64_t)llround(seq * 1e6 / scn.camera.fps);
        } else {
            if (!cap.read(frame) || frame.empty())
                break;
            utime = video ? (int64_t)llround(cap.get(cv::CAP_PROP_POS_MSEC) * 1000) : wall_utime();
        }
        if (frame.channels() == 3)
            cv::cvtColor(frame, gray, cv::COLOR_BGR2GRAY);
        else
            gray = frame;
        tracker_marker_t m[MAX_MARKERS];
        int n;
        if (tracker_detect(t, gray.ptr<uint8_t>(), gray.cols, gray.rows, (int)gray.step, m,
                           MAX_MARKERS, &n)) {
            fprintf(stderr, "tracker: %s: frame %d: %s\n", source.c_str(), (int)seq, tracker_error(t));
            return 2;
        }
        std::vector<ftb_camera_pose_t> poses;
        for (int i = 0; i < n; i++)
            poses.push_back(ftb_camera_pose_t{
                utime, (int8_t)m[i].shape, (int16_t)m[i].robot_id, (float)m[i].x_mm,
                (float)m[i].y_mm, (int8_t)m[i].has_heading, (float)m[i].theta_rad,
                (int16_t)m[i].col, (int16_t)m[i].row, (float)m[i].u_px, (float)m[i].v_px,
                (float)m[i].quality });
        ftb_camera_poses_t msg = { utime, utime, seq, (int16_t)gray.cols, (int16_t)gray.rows, 0,
                                   (int16_t)n, poses.data() };
        ftb_camera_poses_t_publish(lcm, "CAMERA_POSES", &msg);
        if (!cli.quiet)
            for (int i = 0; i < n; i++)
                printf("%s frame %d: %s x %.1f y %.1f mm%s%.1f deg cell (%d, %d) q %.2f\n",
                       source.c_str(), (int)seq, tracker_shape_name(m[i].shape), m[i].x_mm,
                       m[i].y_mm, m[i].has_heading ? " heading " : " no heading ",
                       m[i].theta_rad * 180 / M_PI, m[i].col, m[i].row, m[i].quality);
    }
    tracker_destroy(t);
    lcm_destroy(lcm);
    return 0;
}
