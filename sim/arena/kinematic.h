/* kinematic: the arena's second physics backend, ideal unicycles (issue 15).
 *
 * Selected by the scenario's `physics: {engine: kinematic, step_ms: ...}`
 * and reached only through physics.h (physics.c forwards to it), so
 * lockstep, firmware, sensors, faults, logs and plots are the same as with
 * ODE. A robot's wheels turn at exactly duty * no_load_speed (the DC motor's
 * steady state without load or inertia), so the robot follows the (v, w)
 * its firmware commands, v = (v_l + v_r) / 2, w = (v_r - v_l) / wheel_base,
 * integrated with the midpoint rule each step. Encoders count the wheels'
 * turning; the encoder faults of the scenario are applied on top
 * (sensors.c), as with ODE.
 *
 * Bodies are discs around the chassis centre (radius: the farthest corner of
 * the chassis and wheel footprint). After each step, overlapping discs are
 * pushed apart along their centre line (half each) and discs are kept inside
 * the walls and off the static obstacles (boxes and cylinders, pushed out
 * along the shortest way): no penetration, no bounce, no friction. The
 * range rays see the walls, the obstacles and the other discs. Overlaps are found with
 * a uniform hash grid of cell 2 * largest radius, so a step costs O(N).
 * Deterministic: fixed order, no random numbers.
 *
 * Units as physics.h: mm, rad, s in the names.
 */
#ifndef KINEMATIC_H
#define KINEMATIC_H

#include <stdint.h>

#include "physics.h"

typedef struct kin_world kin_world_t;

#define KIN_MAX_OBSTACLES 64

/* n robots at start, arena->substep_s is the integration step. Inputs are
 * checked by phys_create(). Returns NULL if out of memory. Free with
 * kin_destroy(). */
kin_world_t *kin_create(const phys_arena_cfg_t *arena, int n, const phys_robot_cfg_t cfg[],
                        const phys_pose_t start[]);
void kin_destroy(kin_world_t *k);

/* duties already clamped to [-1, 1] by phys_set_duty() */
void kin_set_duty(kin_world_t *k, int i, double duty_left, double duty_right);
void kin_advance(kin_world_t *k, double dt_s);
void kin_get_pose(const kin_world_t *k, int i, phys_pose_t *out);
/* accumulated wheel angles [rad], + = forward */
void kin_wheel_angles(const kin_world_t *k, int i, double *left_rad, double *right_rad);
uint16_t kin_ticks_per_rev(const kin_world_t *k, int i);
double kin_ray_mm(const kin_world_t *k, int i, double angle_rad, double max_mm);
void kin_displace(kin_world_t *k, int i, double dx_mm, double dy_mm, double dtheta_rad);

/* A static obstacle: a box of length x width around (x, y) turned by
 * theta, or (radius_mm > 0) a cylinder; is_wall: its contacts count as
 * wall contacts. Its index, or -1 when full. */
int kin_add_obstacle(kin_world_t *k, double x_mm, double y_mm, double theta_rad, double length_mm,
                     double width_mm, double radius_mm, int is_wall);
/* The obstacle robot i touched during the last kin_advance(), -1 none;
 * whether obstacle j counts as a wall. */
int kin_obstacle_touched(const kin_world_t *k, int i);
int kin_obstacle_is_wall(const kin_world_t *k, int j);

/* 1 if robots i and j (or robot i and a wall) touched during the last
 * kin_advance(), at any step (as phys_robots_touched / phys_get_touch). */
int kin_robots_touched(const kin_world_t *k, int i, int j);
int kin_wall_touched(const kin_world_t *k, int i);
/* Contacts begun so far: robot pairs that came to touch, and robot-wall
 * touches (each counted once per touching spell). */
long kin_robot_contacts(const kin_world_t *k);
long kin_wall_contacts(const kin_world_t *k);
/* Disc radius of robot i [mm]. */
double kin_radius_mm(const kin_world_t *k, int i);

#endif
