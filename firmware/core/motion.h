/* motion: odometry-driven motion primitives for a differential-drive robot.
 *
 * Three primitives, one at a time, each reporting when it is done:
 *   straight  drive a signed distance [mm] (+ = forward) at a cruise speed,
 *   rotate    turn in place by a signed angle [rad] (+ = CCW),
 *   stop      hold still for a time [ms], done once also the wheels are still.
 * motion_step() turns the odometry (odom.h) into two wheel speed setpoints
 * [mm/s] for the wheel speed controllers (speedctl.h).
 *
 * Progress is measured from odometry relative to the primitive's start, from
 * the integer wheel tick totals (so an odom_set_pose() fix in between does
 * not disturb a primitive, and rotations use the unwrapped angle):
 *   distance d = (dL + dR) / 2,  angle a = (dR - dL) / wheel_base.
 * Speed profile (trapezoid, on the remaining distance rem; for a rotation on
 * the remaining wheel arc rem * wheel_base / 2):
 *   v = min(cruise, v_prev + accel * dt, sqrt(2 * accel * |rem|),
 *           kp_dist * |rem|)          trapezoid, P control near the end
 *   v = max(v, min_speed)             approach speed floor
 *   v = 0 while |rem| <= tolerance    (and back out if it overshoots)
 * Straights hold their heading: the wheel speed difference corrects the
 * odometric heading change since the start, and the lateral offset the
 * robot has drifted from its start line (integrated inside the primitive).
 * Rotations hold the axle centre in place the same way (common-mode P on d).
 * A primitive is done when |rem| is within tolerance and both measured wheel
 * speeds are at most settle_speed; after that it holds zero setpoints.
 * Choose min_speed * period well below 2 * tolerance, so the approach cannot
 * step over the tolerance band.
 *
 * State in the caller-allocated motion_t; motion_cfg_t is constant and must
 * outlive it. No heap, no I/O.
 */
#ifndef MOTION_H
#define MOTION_H

#include <stdint.h>
#include "odom.h"

/* motion_t.kind */
#define MOTION_IDLE     0
#define MOTION_STRAIGHT 1
#define MOTION_ROTATE   2
#define MOTION_STOP     3

typedef struct {
    float cruise_mm_s;           /* default cruise speed of straights [mm/s], > 0 */
    float rotate_mm_s;           /* default wheel rim speed of rotations [mm/s], > 0 */
    float max_speed_mm_s;        /* requested speeds are clamped to this [mm/s]; keep
                                    below the no-load speed so steering has headroom */
    float accel_mm_s2;           /* acceleration and braking limit [mm/s^2], > 0 */
    float min_speed_mm_s;        /* approach speed floor [mm/s], >= 0 */
    float kp_dist_1_s;           /* end-point P gain: v <= kp * |rem| [1/s]; also centres rotations, > 0 */
    float kp_heading_mm_s_rad;   /* straight: wheel speed difference per heading error
                                    [(mm/s)/rad], >= 0 */
    float kp_lateral_rad_mm;     /* straight: heading correction per lateral offset [rad/mm], >= 0 */
    float max_steer_mm_s;        /* limit of the steering / centring correction [mm/s], >= 0 */
    float tol_dist_mm;           /* straight done within this of the target [mm], > 0 */
    float tol_angle_rad;         /* rotate done within this of the target [rad], > 0 */
    float settle_speed_mm_s;     /* done only when both wheels are slower [mm/s], > 0 */
} motion_cfg_t;

typedef struct {
    const motion_cfg_t *cfg;     /* not owned; must outlive the motion_t */
    uint8_t kind;                /* MOTION_*; IDLE = nothing started */
    uint8_t done;                /* 1 once the primitive finished (then setpoints are 0) */
    float target;                /* STRAIGHT [mm], ROTATE [rad] */
    float speed_mm_s;            /* cruise (straight) or rim (rotate) speed [mm/s] */
    float v_prof_mm_s;           /* magnitude of the profile speed last step [mm/s] */
    float lateral_mm;            /* straight: offset left of the start line [mm] */
    float last_dist_mm;          /* straight: progress at the last step [mm] */
    int32_t start_left_ticks;    /* odom total_left_ticks at start [ticks] */
    int32_t start_right_ticks;   /* odom total_right_ticks at start [ticks] */
    uint32_t start_ms;           /* time at start [ms] */
    uint32_t last_ms;            /* time of the last step [ms] */
    uint32_t hold_ms;            /* STOP: time to hold [ms] */
} motion_t;

/* Check cfg and go idle. Returns ERR_OK or ERR_INVAL. */
int motion_init(motion_t *m, const motion_cfg_t *cfg);

/* Start a primitive from the odometry as it is now; speed_mm_s 0 = the cfg
 * default, otherwise clamped to max_speed_mm_s (sign ignored). Each
 * replaces any running primitive. Return ERR_OK or ERR_INVAL (speed < 0). */
int motion_start_straight(motion_t *m, const odom_t *o, float dist_mm,
                          float speed_mm_s, uint32_t now_ms);
int motion_start_rotate(motion_t *m, const odom_t *o, float angle_rad,
                        float speed_mm_s, uint32_t now_ms);
int motion_start_stop(motion_t *m, const odom_t *o, uint32_t hold_ms,
                      uint32_t now_ms);

/* One control step after odom_update(): writes the wheel speed setpoints
 * [mm/s] and returns 1 when the primitive is done (or idle), else 0. */
int motion_step(motion_t *m, const odom_t *o, uint32_t now_ms,
                float *v_left_mm_s, float *v_right_mm_s);

/* Progress since the primitive's start: distance [mm] and angle [rad]. */
float motion_progress_mm(const motion_t *m, const odom_t *o);
float motion_progress_rad(const motion_t *m, const odom_t *o);

#endif
