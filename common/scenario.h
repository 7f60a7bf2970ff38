/* scenario: load and validate a scenario file (YAML) for every host process.
 *
 * One loader serves the arena, the command center, the robot processes and
 * the launcher's check (`scenario-check`), so a file is judged the same way
 * everywhere. Validation is strict: a missing field, a wrong type, an
 * unknown key or a number out of range is an error reported as
 *     file:line: field: what is wrong
 * (line 1-based, field as a path such as robots[2].start.x_mm).
 *
 * Units: mm, mm/s, degrees in the file where the name says _deg, converted
 * to radians here; everything in scenario_t carries its unit in its name.
 * Memory: scenario_t is a plain value (fixed arrays, no pointers); the caller
 * allocates it (it is about 450 KB: allocate it statically or on the heap).
 */
#ifndef SCENARIO_H
#define SCENARIO_H

#include <stddef.h>
#include <stdint.h>

#include "grid.h"
#include "yamlcheck.h"

#include "scenario_camera.h"
#include "scenario_drill.h"
#include "scenario_formation.h"
#include "scenario_init002.h"
#include "scenario_lf.h"
#include "scenario_sensors.h"
#include "scenario_world.h"

#define SCN_MAX_ROBOTS 200
/* Robot ids are 1..SCN_MAX_ROBOT_ID (hal_robot_id() is a uint8_t); the
 * channel suffix is R%02d: R07, R123. */
#define SCN_MAX_ROBOT_ID 255
#define SCN_MAX_TASKS  256   /* per robot, after expanding tasks_repeat */
#define SCN_NAME_LEN   64
/* The command center calls a robot silent after SCN_SILENCE_LIMIT_MS without
 * a status (CC_SILENT_S in host/cc/cc.h); a status period must let at least
 * four statuses fall in that time. */
#define SCN_SILENCE_LIMIT_MS     1000
#define SCN_STATUS_PERIOD_MAX_MS 250
/* Longest control tick the firmware's speed control holds without a limit
 * cycle at the end of a straight. Measured (1 m straight, 90 deg turn,
 * 300 mm straight, default model): 10-40 ms finish in 14.2-14.8 s within
 * 0.8 mm / 0.21 deg; 45 ms never finishes the turn; 50 ms settles only
 * after 4 s of oscillation (18.7 s, 1.2 deg); 60, 80, 100 ms never finish. */
#define SCN_TICK_MS_STABLE_MAX   40

/* A task's limits: the loader's, and the command center's for a task asked
 * for during a run (TASK_REQUEST). */
#define SCN_STRAIGHT_MAX_MM 100000
#define SCN_ROTATE_MAX_DEG  3600
#define SCN_STOP_MAX_MS     600000
#define SCN_SPEED_MAX_MM_S  1000

/* The values of task_t.KIND_* (lcmtypes/task_t.lcm). */
typedef enum { SCN_TASK_STRAIGHT = 1, SCN_TASK_ROTATE = 2, SCN_TASK_STOP = 3, SCN_TASK_GRID = 4 } scn_task_kind_t;

typedef struct {
    scn_task_kind_t kind;
    double value;          /* STRAIGHT [mm], ROTATE [rad] (+ = CCW), STOP [ms], GRID 'F' 'L' 'R' 'S' */
    double speed_mm_s;     /* 0 = robot default */
} scn_task_t;

#define SCN_FIRMWARE_LEN 16
enum { SCN_LINK_DIRECT = 0, SCN_LINK_MQTT = 1 };
typedef struct {
    int id;                /* 1..SCN_MAX_ROBOT_ID: channel suffix Rnn */
    double x_mm, y_mm, theta_rad;        /* start pose, axle centre, world frame */
    /* firmware: "" = the host build (build/bin/robot); a chip of
     * boards/chips.h ("atmega16", ...) = its AVR image under simavr
     * (build/bin/avr-robot), on board (boards/<board>.h): either key names
     * the other (a chip's default board, a board's chip) */
    char firmware[SCN_FIRMWARE_LEN], board[SCN_FIRMWARE_LEN];
    /* link: how its UART reaches the bus; SCN_LINK_MQTT = through an
     * ESP8266 relay (build/bin/relay) and the run's Mosquitto broker to
     * build/bin/mqtt-bridge (docs/mqtt.md); an AVR robot only */
    int link;
    /* modes: the controller modes its image is built with (an AVR robot
     * only; make firmware ROBOT_MODES=, docs/modes.md), bit (1 << MODE_ID_*)
     * of firmware/core/modes/mode_table.h; absent: the chip's default list
     * (mk/avr.mk: formation beyond 16 KB of flash, none on a 16 KB chip) */
    unsigned modes;
    int n_tasks;
    scn_task_t tasks[SCN_MAX_TASKS];
} scn_robot_t;

typedef struct {
    double wheel_radius_mm, wheel_base_mm, wheel_width_mm;
    double chassis_length_mm, chassis_width_mm, chassis_height_mm;
    double mass_kg, no_load_speed_mm_s, stall_torque_mNm, wheel_mu;
    int ticks_per_rev;
    double cruise_speed_mm_s;   /* firmware default cruise wheel speed */
    int n_ranges;               /* range sensors (IR or sonar rays) */
    scn_range_t ranges[SCN_MAX_RANGES];
} scn_robot_model_t;

typedef struct scenario {
    char file[256];        /* path it was loaded from */
    char name[SCN_NAME_LEN];
    uint64_t seed;         /* master seed */
    double duration_s;     /* simulated time limit */
    int tick_ms;           /* control / lockstep tick */
    int status_period_ms;  /* how often robots report */
    double ack_timeout_s;  /* wall time the arena waits for an ack before naming the stalled participant */
    double pause_max_s;    /* wall time a SIM_CONTROL pause may last at most (sim/arena/control.h) */
    double x_min_mm, x_max_mm, y_min_mm, y_max_mm;
    int walls;
    double substep_ms;     /* physics substep (ODE) */
    int physics_kinematic; /* physics: {engine: kinematic}: ideal unicycles (sim/arena/kinematic.h) */
    double physics_step_ms;/* the kinematic engine's own step (physics.step_ms) */
    scn_robot_model_t model;
    int n_robots;
    scn_robot_t robots[SCN_MAX_ROBOTS];
    scn_grid_t grid;       /* cell grid, if any (scenario_sensors.h) */
    scn_rfid_t rfid;       /* floor tags and readers, if any */
    scn_faults_t faults;   /* encoder faults and disturbances */
    scn_calibration_t calibration;   /* the firmware's calibrated geometry, if any */
    scn_radio_t radio;     /* robot-to-robot radio, if any */
    scn_camera_t camera;   /* overhead camera, if any (scenario_camera.h) */
    scn_formation_t formation;   /* followers around a target, if any (scenario_formation.h) */
    scn_lf_t lf;           /* leader and followers of paper 001, if any (scenario_lf.h) */
    scn_world_t world;     /* obstacles, objects, goal and limits (scenario_world.h) */
    scn_init002_t init002; /* paper 002's initialisation, if any (scenario_init002.h) */
    scn_drill_t drill;     /* paper 003's Drill, if any (scenario_drill.h) */
} scenario_t;

/* Load and validate path into s. Returns 0, or -1 with the message
 * "file:line: field: what is wrong" in err (err_len bytes). */
int scenario_load(scenario_t *s, const char *path, char *err, int err_len);

/* The same, telling note() of every key the loader asks for or allows, with
 * its kind, limits and default (yamlcheck.h: yc_note_t): the loader's own
 * table of keys, for scenario-check --keys and docs/scenario_keys.md. */
int scenario_load_noting(scenario_t *s, const char *path, char *err, int err_len,
                         void (*note)(void *ctx, const yc_note_t *n), void *note_ctx);

/* Load a robot model file (one mapping of robot_model fields, e.g.
 * scenarios/models/p3dx.yaml: a robot profile) into m, over the default
 * robot. 0, or -1 with "file:line: field: what is wrong" in err. */
int scenario_load_model(scn_robot_model_t *m, const char *path, char *err, int err_len);

/* The names of the modes in modes (bit 1 << MODE_ID_*, scn_robot_t.modes),
 * comma-separated in mode_table.h's order ("formation,lf"; "" for none). */
void scenario_mode_names(unsigned modes, char *out, size_t len);

/* Index of robot id in s->robots, or -1. */
int scenario_robot_index(const scenario_t *s, int id);

/* The pose a robot should end at if it ran its task list exactly (for grid
 * tasks: the centre of the last cell, facing the last grid direction). */
void scenario_commanded_end(const struct scenario *s, const scn_robot_t *r, double *x_mm, double *y_mm,
                            double *theta_rad);
/* The same after its first n_tasks tasks (the verdict confirms each, sim/arena/confirm.h). */
void scenario_commanded_after(const struct scenario *s, const scn_robot_t *r, int n_tasks, double *x_mm,
                              double *y_mm, double *theta_rad);

/* The firmware's grid configuration of s's grid section; 0 if it has none. */
int scenario_grid_cfg(const struct scenario *s, grid_cfg_t *g);

double scenario_wrap_rad(double a);   /* into (-pi, pi] */

#endif
