/* motion: straight / rotate / stop primitives on odometry, with a
 * trapezoidal speed profile, end-point P control, heading and lateral hold
 * (see motion.h for the control laws and units). */
#include "motion.h"
#include "err.h"

#include <math.h>
#include <string.h>

/* Longest step used for the acceleration ramp [ms]; a late step must not
 * let the profile jump. */
#define MOTION_MAX_DT_MS 100u
/* Limit of the heading the lateral correction may ask for [rad]. */
#define MOTION_MAX_LATERAL_HEADING_RAD 0.1f

/* noinline here and on the other small helpers of the core: -Os with LTO
 * otherwise copies them into each caller, which costs flash on the AVR
 * (each was measured; the AVR budget is in mk/avr.mk). One copy for the
 * three callers here (~50 B); LTO also merges it with speedctl_clampf. */
__attribute__((noinline))
static float motion_clampf(float v, float lim)
{
    if (v > lim)
        return lim;
    if (v < -lim)
        return -lim;
    return v;
}

int motion_init(motion_t *m, const motion_cfg_t *cfg)
{
    if (!m || !cfg)
        return ERR_INVAL;
    /* "!(x > 0)" rather than "x <= 0" also refuses NaN. On the AVR the
     * cfg is a constant that link-time optimisation sees, so these checks
     * fold away there. */
    if (!(cfg->cruise_mm_s > 0.0f) || !(cfg->rotate_mm_s > 0.0f) ||
        !(cfg->max_speed_mm_s > 0.0f) || !(cfg->accel_mm_s2 > 0.0f) ||
        !(cfg->min_speed_mm_s >= 0.0f) || !(cfg->kp_dist_1_s > 0.0f) ||
        !(cfg->kp_heading_mm_s_rad >= 0.0f) || !(cfg->kp_lateral_rad_mm >= 0.0f) ||
        !(cfg->max_steer_mm_s >= 0.0f) || !(cfg->tol_dist_mm > 0.0f) ||
        !(cfg->tol_angle_rad > 0.0f) || !(cfg->settle_speed_mm_s > 0.0f))
        return ERR_INVAL;
    memset(m, 0, sizeof *m);    /* all fields 0 (0.0f is all-zero bits) */
    m->cfg = cfg;
    m->kind = MOTION_IDLE;
    m->done = 1;
    return ERR_OK;
}

/* Start a primitive: the one body behind the three motion_start_*().
 * Kept to six arguments, which avr-gcc passes all in registers. */
/* noinline: LTO otherwise copies it into robot_start_next() per task kind
 * (~100 B more on the AVR). */
__attribute__((noinline))
static int motion_begin(motion_t *m, const odom_t *o, uint8_t kind, float target,
                        float speed_mm_s, uint32_t now_ms)
{
    const motion_cfg_t *cfg = m->cfg;
    if (speed_mm_s < 0.0f)
        return ERR_INVAL;
    if (speed_mm_s == 0.0f)
        speed_mm_s = kind == MOTION_ROTATE ? cfg->rotate_mm_s : cfg->cruise_mm_s;
    if (speed_mm_s > cfg->max_speed_mm_s)
        speed_mm_s = cfg->max_speed_mm_s;
    m->kind = kind;
    m->done = 0;
    m->target = target;
    m->speed_mm_s = speed_mm_s;      /* STOP: not used */
    m->v_prof_mm_s = 0.0f;
    m->lateral_mm = 0.0f;
    m->last_dist_mm = 0.0f;
    m->start_left_ticks = o->total_left_ticks;
    m->start_right_ticks = o->total_right_ticks;
    m->start_ms = now_ms;
    m->last_ms = now_ms;
    m->hold_ms = 0;
    return ERR_OK;
}

int motion_start_straight(motion_t *m, const odom_t *o, float dist_mm,
                          float speed_mm_s, uint32_t now_ms)
{
    return motion_begin(m, o, MOTION_STRAIGHT, dist_mm, speed_mm_s, now_ms);
}

int motion_start_rotate(motion_t *m, const odom_t *o, float angle_rad,
                        float speed_mm_s, uint32_t now_ms)
{
    return motion_begin(m, o, MOTION_ROTATE, angle_rad, speed_mm_s, now_ms);
}

int motion_start_stop(motion_t *m, const odom_t *o, uint32_t hold_ms,
                      uint32_t now_ms)
{
    int rc = motion_begin(m, o, MOTION_STOP, 0.0f, 0.0f, now_ms);
    m->hold_ms = hold_ms;
    return rc;
}

float motion_progress_mm(const motion_t *m, const odom_t *o)
{
    return odom_travel_mm(o, m->start_left_ticks, m->start_right_ticks);
}

float motion_progress_rad(const motion_t *m, const odom_t *o)
{
    return odom_turn_rad(o, m->start_left_ticks, m->start_right_ticks);
}

/* Profile speed magnitude [mm/s] for a remaining distance of magnitude
 * mag_mm (0 if in_tol: within the tolerance), advancing the ramp state. */
static float motion_profile(motion_t *m, float mag_mm, int in_tol, float dt_s)
{
    const motion_cfg_t *cfg = m->cfg;
    float v = m->speed_mm_s;
    float v_ramp = m->v_prof_mm_s + cfg->accel_mm_s2 * dt_s;
    float v_brake = sqrtf(2.0f * cfg->accel_mm_s2 * mag_mm);
    float v_p = cfg->kp_dist_1_s * mag_mm;

    if (v_ramp < v)
        v = v_ramp;
    if (v_brake < v)
        v = v_brake;
    if (v_p < v)
        v = v_p;
    if (v < cfg->min_speed_mm_s)
        v = cfg->min_speed_mm_s;
    if (in_tol)
        v = 0.0f;
    m->v_prof_mm_s = v;
    return v;
}

static int motion_slow(const motion_cfg_t *cfg, const odom_t *o)
{
    return fabsf(o->v_left_mm_s) <= cfg->settle_speed_mm_s &&
           fabsf(o->v_right_mm_s) <= cfg->settle_speed_mm_s;
}

int motion_step(motion_t *m, const odom_t *o, uint32_t now_ms,
                float *v_left_mm_s, float *v_right_mm_s)
{
    const motion_cfg_t *cfg = m->cfg;
    uint32_t dt_ms = now_ms - m->last_ms;
    float d_mm, a_rad, rem_mm, tol_mm, mag_mm, v, fwd_mm_s, turn_mm_s;
    int in_tol, done;

    *v_left_mm_s = 0.0f;
    *v_right_mm_s = 0.0f;
    if (m->kind == MOTION_IDLE || m->done)
        return 1;
    if (dt_ms > MOTION_MAX_DT_MS)
        dt_ms = MOTION_MAX_DT_MS;
    m->last_ms = now_ms;
    d_mm = motion_progress_mm(m, o);
    a_rad = motion_progress_rad(m, o);

    /* remaining distance and tolerance [mm]: along the path for a straight,
     * on the wheel arc (angle * wheel_base / 2) for a rotation */
    if (m->kind == MOTION_STRAIGHT) {
        /* lateral drift from the start line, integrated on the way */
        m->lateral_mm += (d_mm - m->last_dist_mm) * sinf(a_rad);
        m->last_dist_mm = d_mm;
        rem_mm = m->target - d_mm;
        tol_mm = cfg->tol_dist_mm;
    } else if (m->kind == MOTION_ROTATE) {
        float half_base_mm = 0.5f * o->cfg->wheel_base_mm;
        rem_mm = (m->target - a_rad) * half_base_mm;
        tol_mm = cfg->tol_angle_rad * half_base_mm;
    } else {
        /* MOTION_STOP: hold zero setpoints */
        rem_mm = 0.0f;
        tol_mm = 0.0f;
    }

    mag_mm = fabsf(rem_mm);
    in_tol = mag_mm <= tol_mm;
    done = motion_slow(cfg, o) &&
           (m->kind == MOTION_STOP ? now_ms - m->start_ms >= m->hold_ms : in_tol);
    if (done || m->kind == MOTION_STOP) {
        m->done = (uint8_t)done;
        return done;
    }

    v = motion_profile(m, mag_mm, in_tol, (float)dt_ms * 0.001f);
    if (rem_mm < 0.0f)
        v = -v;
    if (m->kind == MOTION_STRAIGHT) {
        /* heading the robot should have: back towards the start line, in the
         * direction of travel; a steer > 0 (turned CCW too far) makes the
         * left wheel faster */
        float want_rad = motion_clampf(cfg->kp_lateral_rad_mm * m->lateral_mm,
                                       MOTION_MAX_LATERAL_HEADING_RAD);
        if (v < 0.0f)
            want_rad = -want_rad;
        else if (v == 0.0f)
            want_rad = 0.0f;
        fwd_mm_s = v;
        turn_mm_s = -motion_clampf(cfg->kp_heading_mm_s_rad * (a_rad + want_rad),
                                   cfg->max_steer_mm_s);
    } else {
        /* rotate: the profile turns, a P term on d holds the axle centre */
        fwd_mm_s = motion_clampf(-cfg->kp_dist_1_s * d_mm, cfg->max_steer_mm_s);
        turn_mm_s = v;
    }
    *v_left_mm_s = fwd_mm_s - turn_mm_s;
    *v_right_mm_s = fwd_mm_s + turn_mm_s;
    return 0;
}
