/* scenario_world: what the arena holds besides the robots, and what a run
 * must achieve. Optional scenario sections:
 *
 *   obstacles: static shapes robots stop against and range rays see
 *     - {box: {x_mm, y_mm, size_mm: [w, h], theta_deg, height_mm}}   w along
 *                                                           the box's own x, h along y
 *     - {cylinder: {x_mm, y_mm, radius_mm, height_mm}}
 *       height_mm: how high it stands (default SCN_OBSTACLE_HEIGHT_MM); a
 *       range ray, cast at the chassis centre's height, passes over a
 *       lower one
 *     - {wall: {from_mm: [x, y], to_mm: [x, y], thickness_mm}}   a segment
 *   objects: pushable bodies with floor friction (paper 003's Drill)
 *     - {name, box: {size_mm: [w, h], height_mm}, x_mm, y_mm, theta_deg,
 *        mass_kg, floor_mu}
 *   goal: tasks | duration        (default tasks)
 *   limits: {robot_robot_contacts, robot_wall_contacts,
 *            robot_obstacle_contacts, out_of_arena, min_separation_mm,
 *            end_error_mm, end_error_deg, saturation_s}
 *
 * goal tasks: a run is ok when every robot reports all its tasks done and
 * the truth confirms it (true end pose within end_error_mm / end_error_deg
 * of the commanded end) and no limit is broken. goal duration: reaching
 * duration_s is ok if no limit is broken (tasks are not judged).
 * Default limits: 0 contacts of every kind, never out of the arena,
 * end error 20 mm and 2 deg, no separation or saturation limit.
 *
 * Robot footprint (start checks, separation): the circle around the
 * bounding rectangle of chassis and wheel boxes (scenario_footprint()).
 */
#ifndef SCENARIO_WORLD_H
#define SCENARIO_WORLD_H

#include "yamlcheck.h"

#define SCN_MAX_OBSTACLES 64
#define SCN_MAX_OBJECTS   8
#define SCN_OBJECT_NAME_LEN 32
#define SCN_NO_LIMIT (-1L)      /* a count limit that is not set */
#define SCN_OBSTACLE_HEIGHT_MM 100   /* obstacles stand this high unless height_mm says; wall segments always (as the arena walls) */

typedef enum { SCN_OBST_BOX = 1, SCN_OBST_CYLINDER = 2, SCN_OBST_WALL = 3 } scn_obstacle_kind_t;

typedef struct {
    scn_obstacle_kind_t kind;
    double x_mm, y_mm;            /* centre, world frame */
    double length_mm, width_mm;   /* box: along its own x and y; wall: segment length, thickness */
    double theta_rad;             /* box or wall direction, CCW from +x */
    double radius_mm;             /* cylinder */
    double height_mm;             /* how high it stands [mm] */
} scn_obstacle_t;

typedef struct {
    char name[SCN_OBJECT_NAME_LEN];
    double length_mm, width_mm, height_mm;   /* box: along its own x, y; height */
    double x_mm, y_mm, theta_rad;            /* start pose of its centre */
    double mass_kg;
    double floor_mu;                         /* Coulomb friction against the floor */
} scn_object_t;

typedef enum { SCN_GOAL_TASKS = 0, SCN_GOAL_DURATION = 1 } scn_goal_t;

typedef struct {
    long robot_robot_contacts;     /* touching episodes allowed; SCN_NO_LIMIT = any */
    long robot_wall_contacts;      /* arena walls and wall segments */
    long robot_obstacle_contacts;  /* boxes and cylinders */
    long out_of_arena;             /* episodes of a robot's axle centre outside the arena */
    double min_separation_mm;      /* footprint separation of every pair; < -1e8 = none */
    double end_error_mm, end_error_deg;   /* goal tasks: true end vs commanded end */
    double saturation_s;           /* per robot, time at a duty limit; < 0 = none */
} scn_limits_t;

typedef struct {
    int n_obstacles;
    scn_obstacle_t obstacles[SCN_MAX_OBSTACLES];
    int n_objects;
    scn_object_t objects[SCN_MAX_OBJECTS];
    scn_goal_t goal;
    scn_limits_t limits;
} scn_world_t;

struct scenario;

/* The robot's footprint: the circle around the bounding rectangle of its
 * chassis and wheel boxes; its centre lies centre_back_mm behind the axle
 * centre along the heading. */
void scenario_footprint(const struct scenario *s, double *centre_back_mm, double *radius_mm);

/* The footprint seen from the axle centre, for a turn in place (the same
 * chassis and wheel boxes): back_reach_mm, the farthest point behind the
 * axle (the chassis' back corners), front_reach_mm, the farthest ahead of
 * it and beside it (front corners, wheel boxes). */
void scenario_turn_reach(const struct scenario *s, double *back_reach_mm, double *front_reach_mm);

/* Obstacle o's half extents along x and y [mm] (a cylinder: its radius). */
void scenario_obstacle_extent(const scn_obstacle_t *o, double *hx_mm, double *hy_mm);

/* Distance [mm] from point (px, py) to obstacle o's shape (0 inside). */
double scenario_obstacle_distance_mm(const scn_obstacle_t *o, double px, double py);

#endif
