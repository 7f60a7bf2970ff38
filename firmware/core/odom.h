/* odom: wheel-encoder odometry for a differential-drive robot.
 *
 * Integrates the two wheel encoder counters into a pose (x_mm, y_mm,
 * theta_rad) of the axle centre in the world frame (x east, y north, theta
 * CCW from +x, wrapped to (-pi, pi]). Each update integrates the exact arc
 * driven in the period (constant wheel speeds over the period), so straight
 * lines, arcs and spins in place are all exact up to encoder quantisation.
 *
 * Besides the pose it keeps, for the motion primitives, the total signed
 * ticks of each wheel since init as int32 (odom_distance_mm(),
 * odom_heading_acc_rad() derive from them), so the progress of a primitive
 * is an integer difference and never suffers float drift over long runs.
 *
 * The position is a float32 summed with its rounding error carried
 * (x_err_mm / y_err_mm) and taken back once it exceeds 0.05 mm, so a long
 * run of small steps far from the origin does not drift: 540 000 steps of
 * 0.05 mm from x = 300 mm end at 27300 mm within 0.05 mm; plain float32
 * adds gave 27424.5 mm (at 27 m one float32 step is 0.002 mm, and each
 * 0.05 mm add rounded). Until the carried error reaches 0.05 mm the
 * position is the plain float32 sum bit for bit. See ODOM_COMPENSATED below.
 *
 * Wheel speed: the single-period estimate at 10 ms and ~0.13 mm/tick is
 * quantised to ~13 mm/s, useless for a speed loop. odom measures each
 * wheel's speed over a moving window of the last cfg->speed_window updates
 * (ticks over elapsed time across the window): an FIR box filter whose
 * resolution is mm_per_tick / window_time (3.3 mm/s for 4 x 10 ms) and whose
 * delay is half the window (speed_window * period / 2, e.g. 20 ms for
 * 4 x 10 ms). Until the window has filled it spans the time since init.
 *
 * Counters are 16-bit and wrap: deltas are (int16_t)(uint16_t)(now - prev),
 * valid while a wheel moves fewer than 32768 ticks between two updates
 * (22 wheel turns; 4 km/h is ~60 ticks per 10 ms here).
 *
 * All state is in the caller-allocated odom_t; odom_cfg_t is constant and
 * must outlive the odom_t. No heap, no I/O.
 */
#ifndef ODOM_H
#define ODOM_H

#include <stdint.h>

#include "angle.h"   /* angle_wrap_rad(): the headings here are wrapped with it */

/* ODOM_COMPENSATED 1 (default): the position is summed with compensation
 * (above), 8 B of RAM and ~420 B of AVR code more. The images of chips
 * with 32 KB of flash or less set 0 (mk/avr.mk: their budgets have
 * neither; the uno formation image is 31034 B with it against its 30720):
 * on an arena of at most 4 m a float32 add errs by at most 2.4e-4 mm, so a
 * plain sum of n updates is off by at most n * 2.4e-4 mm (3.6 mm after
 * 150 s of 10 ms updates, the rounding usually cancelling far below that). */
#ifndef ODOM_COMPENSATED
#define ODOM_COMPENSATED 1
#endif

/* Largest speed window [updates]. RAM cost: 6 bytes per entry. */
#define ODOM_SPEED_WINDOW_MAX 4

typedef struct {
    float wheel_radius_mm;      /* wheel radius [mm], > 0 */
    float wheel_base_mm;        /* distance between the wheel contact points [mm], > 0 */
    uint16_t ticks_per_rev;     /* encoder ticks per wheel revolution [ticks], > 0 */
    int8_t left_sign;           /* +1, or -1 if the left counter counts down going forward */
    int8_t right_sign;          /* +1, or -1 if the right counter counts down going forward */
    uint8_t speed_window;       /* speed window [updates], 1..ODOM_SPEED_WINDOW_MAX */
    float diameter_ratio;       /* E_d = right / left wheel diameter (UMBmark, Borenstein &
                                   Feng 1996), 1 (or 0: not set) = equal, 0.5..2; wheel_radius_mm
                                   is the mean:
                                   the left wheel travels 2 / (E_d + 1) of it per tick, the
                                   right 2 E_d / (E_d + 1) */
} odom_cfg_t;

typedef struct {
    uint16_t left_ticks;        /* raw left counter at that update [ticks] */
    uint16_t right_ticks;       /* raw right counter [ticks] */
    uint16_t t_ms;              /* low 16 bits of the update time [ms] */
} odom_sample_t;

typedef struct {
    const odom_cfg_t *cfg;      /* not owned; must outlive the odom_t */
    float half_mm_per_tick;     /* axle centre travel per tick of the wheel tick sum
                                   [mm/tick] = wheel travel per tick / 2, from cfg */
    float rad_per_tick;         /* heading change per tick of wheel difference
                                   [rad/tick] = wheel travel per tick / wheel_base_mm, from cfg */
    float gain_left, gain_right;/* per-wheel travel factors from cfg->diameter_ratio [1] */
    float x_mm;                 /* axle centre, world frame [mm] */
    float y_mm;                 /* [mm] */
    float theta_rad;            /* heading, CCW from +x [rad], (-pi, pi] */
#if ODOM_COMPENSATED
    float x_err_mm, y_err_mm;   /* excess of x_mm, y_mm over the exact sum of the
                                   steps, not yet taken back [mm] (odom.c) */
#endif
    int32_t total_left_ticks;   /* signed left wheel travel since init [ticks], + = forward */
    int32_t total_right_ticks;  /* signed right wheel travel since init [ticks] */
    uint16_t last_left_ticks;   /* raw left counter at the last update [ticks] */
    uint16_t last_right_ticks;  /* raw right counter at the last update [ticks] */
    uint32_t last_ms;           /* time of the last update [ms] */
    float v_left_mm_s;          /* measured left wheel speed, window filtered [mm/s] */
    float v_right_mm_s;         /* measured right wheel speed [mm/s] */
    odom_sample_t win[ODOM_SPEED_WINDOW_MAX]; /* ring of the last speed_window samples */
    uint8_t win_idx;            /* ring slot holding the oldest sample */
} odom_t;

/* Check cfg and start at pose (0, 0, 0) with the counters as read now.
 * Returns ERR_OK, or ERR_INVAL for a bad cfg (o is then unusable). */
int odom_init(odom_t *o, const odom_cfg_t *cfg, uint16_t left_ticks,
              uint16_t right_ticks, uint32_t now_ms);

/* Set the pose estimate (e.g. start pose, or a fix from an RFID tag);
 * theta is wrapped to (-pi, pi] (angle_wrap_rad() of angle.h). Totals and speeds
 * are not touched. */
void odom_set_pose(odom_t *o, float x_mm, float y_mm, float theta_rad);

/* Integrate the counters read at now_ms. Call once per control period. */
void odom_update(odom_t *o, uint16_t left_ticks, uint16_t right_ticks,
                 uint32_t now_ms);

/* Signed distance of the axle centre since init [mm] (+ = forward). */
float odom_distance_mm(const odom_t *o);

/* Unwrapped heading change since init [rad] (+ = CCW). */
float odom_heading_acc_rad(const odom_t *o);

/* Distance [mm] and heading change [rad] since the totals were
 * (from_left_ticks, from_right_ticks), e.g. at the start of a motion
 * primitive; from the integer tick differences, so no float drift. */
float odom_travel_mm(const odom_t *o, int32_t from_left_ticks, int32_t from_right_ticks);
float odom_turn_rad(const odom_t *o, int32_t from_left_ticks, int32_t from_right_ticks);

#endif
