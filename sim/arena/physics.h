/* physics: the ODE world of the arena: floor, walls, differential-drive robots.
 *
 * Units: SI inside (m, kg, s, rad); the API uses the names' units.
 * World frame: x east, y north, z up; theta CCW from +x; robot pose is the
 * axle centre. Deterministic: same inputs, same outputs, bit for bit
 * (single-threaded ODE, no random numbers here).
 *
 * Each robot: a box chassis, two wheels on hinge joints driven by a DC motor
 * model, a frictionless caster ball at the back. Motor model (per wheel):
 *   torque = stall_torque * (duty - omega / no_load_omega), duty in [-1, 1]
 * i.e. a voltage-driven DC motor with back-EMF; duty 0 brakes (short circuit).
 * Encoders count from the accumulated (unwrapped) wheel joint angle.
 *
 * With arena->kinematic set, the same calls run the kinematic backend
 * instead (sim/arena/kinematic.h: wheels at exactly duty * no-load speed,
 * disc bodies, O(N) contacts).
 */
#ifndef PHYSICS_H
#define PHYSICS_H

#include <stdint.h>

typedef struct {
    double wheel_radius_mm;       /* e.g. 30 */
    double wheel_base_mm;         /* distance between wheel contact points, e.g. 120 */
    double wheel_width_mm;        /* e.g. 10 */
    double chassis_length_mm;     /* e.g. 150 (x, body frame) */
    double chassis_width_mm;      /* e.g. 100 (y) */
    double chassis_height_mm;     /* e.g. 40 */
    double mass_kg;               /* whole robot, e.g. 0.5 */
    double no_load_speed_mm_s;    /* wheel rim speed at duty 1 with no load, e.g. 160 */
    double stall_torque_mNm;      /* motor torque at the wheel at stall, duty 1, e.g. 100 */
    double wheel_mu;              /* wheel-floor Coulomb friction, e.g. 1.0 */
    uint16_t ticks_per_rev;       /* encoder ticks per wheel revolution, e.g. 1440 */
} phys_robot_cfg_t;

typedef struct {
    double x_min_mm, x_max_mm, y_min_mm, y_max_mm;  /* floor extent; walls stand on its border */
    int walls;                    /* 1 = four walls around the floor */
    double wall_height_mm;        /* e.g. 100 */
    double wall_thickness_mm;     /* e.g. 20 */
    double substep_s;             /* integration step, e.g. 0.001 */
    int kinematic;                /* 1 = ideal unicycles (kinematic.h) instead of ODE */
    int space;                    /* collision space: PHYS_SPACE_AUTO (0, by robot count), _SIMPLE, _SAP */
} phys_arena_cfg_t;

/* ODE collision spaces. SIMPLE tests every pair of geoms (O(n^2), the
 * fastest for a few robots); SAP (sweep and prune) tests only geoms whose
 * boxes overlap on the axes, so robots that cannot touch are never tested.
 * AUTO: SIMPLE up to PHYS_SIMPLE_SPACE_MAX robots, SAP above
 * (tools/bench/bench_physics.c --spaces measures where). */
enum { PHYS_SPACE_AUTO = 0, PHYS_SPACE_SIMPLE = 1, PHYS_SPACE_SAP = 2 };
#define PHYS_SIMPLE_SPACE_MAX 8

typedef struct {
    double x_mm, y_mm, theta_rad; /* axle centre, world frame */
    double v_mm_s;                /* forward speed of the axle centre */
    double w_rad_s;               /* yaw rate */
} phys_pose_t;

typedef struct phys_world phys_world_t;

/* Create the world with n robots at the given initial poses. Returns NULL on
 * a bad configuration (and writes why into err, err_len bytes).
 * Free with phys_destroy(). */
phys_world_t *phys_create(const phys_arena_cfg_t *arena, int n,
                          const phys_robot_cfg_t cfg[], const phys_pose_t start[],
                          char *err, int err_len);
void phys_destroy(phys_world_t *w);

/* Hold robot i's duties (each clamped to [-1, 1]) for the next phys_advance(). */
void phys_set_duty(phys_world_t *w, int i, double duty_left, double duty_right);

/* Let ODE step the world's islands (each robot with what touches it) on n
 * threads, n - 1 of them its own pool, inside each dWorldStep. The islands
 * are independent, so the result is the same as on one thread. The pool's
 * threads may run on any CPU; the caller keeps its affinity. 0, or -1 (n < 2
 * or > PHYS_MAX_THREADS, the kinematic backend, already set, or ODE
 * refused). */
#define PHYS_MAX_THREADS 16
int phys_set_threads(phys_world_t *w, int n);

/* Integrate dt_s of simulated time in fixed substeps (dt_s is a multiple of
 * arena->substep_s). */
void phys_advance(phys_world_t *w, double dt_s);

void phys_get_pose(const phys_world_t *w, int i, phys_pose_t *out);
/* Encoder counters, 16-bit, wrapping, + = forward wheel rotation. */
void phys_get_encoders(const phys_world_t *w, int i, uint16_t *left, uint16_t *right);

/* Distance [mm] from robot i's chassis centre, at chassis mid height, along
 * the body-frame direction angle_rad (CCW from forward), to the first wall,
 * obstacle, object or other robot; max_mm if nothing is nearer (an IR /
 * sonar ray). */
double phys_ray_mm(const phys_world_t *w, int i, double angle_rad, double max_mm);

/* Move robot i rigidly: rotate it by dtheta_rad about its axle centre, then
 * shift it by (dx_mm, dy_mm) in the world frame (an external disturbance;
 * encoders do not see it). */
void phys_displace(phys_world_t *w, int i, double dx_mm, double dy_mm, double dtheta_rad);

/* ---- obstacles, objects and contacts (the kinematic backend has the
 * static obstacles, as discs kept out of them, but no pushable objects) ---- */
#define PHYS_MAX_OBSTACLES 64
#define PHYS_MAX_OBJECTS   8

typedef enum { PHYS_SHAPE_BOX = 1, PHYS_SHAPE_CYLINDER = 2 } phys_shape_t;

typedef struct {
    phys_shape_t shape;
    double x_mm, y_mm, theta_rad;   /* centre on the floor, world frame */
    double length_mm, width_mm;     /* box: along its own x and y */
    double radius_mm;               /* cylinder */
    double height_mm;
    int is_wall;                    /* contacts with it count as wall contacts */
} phys_obstacle_cfg_t;

typedef struct {
    double length_mm, width_mm, height_mm;   /* box: along its own x and y */
    double x_mm, y_mm, theta_rad;            /* start pose of its centre */
    double mass_kg;
    double floor_mu;                         /* Coulomb friction against the floor */
} phys_object_cfg_t;

/* A static obstacle robots and objects stop against. Returns its index, or
 * -1 when full or the shape is bad. */
int phys_add_obstacle(phys_world_t *w, const phys_obstacle_cfg_t *o);
/* A pushable box with floor friction. Returns its index, or -1. */
int phys_add_object(phys_world_t *w, const phys_object_cfg_t *o);
void phys_get_object_pose(const phys_world_t *w, int k, double *x_mm, double *y_mm, double *theta_rad);

/* What robot i touched during the last phys_advance() (any substep). */
typedef struct {
    int wall;        /* -1 none, -2 an arena wall, else the index of the wall obstacle */
    int obstacle;    /* -1 none, else the index of a (non-wall) obstacle */
} phys_touch_t;
void phys_get_touch(const phys_world_t *w, int i, phys_touch_t *out);
/* 1 if robots i and j touched during the last phys_advance(). */
int phys_robots_touched(const phys_world_t *w, int i, int j);

#endif
