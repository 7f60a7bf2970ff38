/* motion: straight / rotate / stop primitives on odometry, with a
 * trapezoidal speed profile, end-point P control, heading and lateral hold
 * (see motion.h for the control laws and units). */
#include "motion.h"
#include "err.h"

#include <math.h>

/* Longest step used for the acceleration ramp [ms]; a late step must not
 * let the profile jump. */
#define MOTION_MAX_DT_MS 100u
/* Limit of the heading the lateral correction may ask for [rad]. */
#define MOTION_MAX_LATERAL_HEADING_RAD 0.1f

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
    if (!(cfg->cruise_mm_s > 0.0f) || !(cfg->rotate_mm_s > 0.0f) ||
        !(cfg->max_speed_mm_s > 0.0f) || !(cfg->accel_mm_s2 > 0.0f) ||
        !(cfg->min_speed_mm_s >= 0.0f) || !(cfg->kp_dist_1_s > 0.0f) ||
        !(cfg->kp_heading_mm_s_rad >= 0.0f) || !(cfg->kp_lateral_rad_mm >= 0.0f) ||
        !(cfg->max_steer_mm_s >= 0.0f) || !(cfg->tol_dist_mm > 0.0f) ||
        !(cfg->tol_angle_rad > 0.0f) || !(cfg->settle_speed_mm_s > 0.0f))
        return ERR_INVAL;
    m->cfg = cfg;
    m->kind = MOTION_IDLE;
    m->done = 1;
    m->target = 0.0f;
    m->speed_mm_s = 0.0f;
    m->v_prof_mm_s = 0.0f;
    m->lateral_mm = 0.0f;
    m->last_dist_mm = 0.0f;
    m->start_left_ticks = 0;
    m->start_right_ticks = 0;
    m->start_ms = 0;
    m->last_ms = 0;
    m->hold_ms = 0;
    return ERR_OK;
}

static int motion_begin(motion_t *m, const odom_t *o, uint8_t kind,
                        float speed_mm_s, float dflt_mm_s, uint32_t now_ms)
{
    if (speed_mm_s < 0.0f)
        return ERR_INVAL;
    if (speed_mm_s == 0.0f)
        speed_mm_s = dflt_mm_s;
    if (speed_mm_s > m->cfg->max_speed_mm_s)
        speed_mm_s = m->cfg->max_speed_mm_s;
    m->kind = kind;
    m->done = 0;
    m->speed_mm_s = speed_mm_s;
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
    int rc = motion_begin(m, o, MOTION_STRAIGHT, speed_mm_s, m->cfg->cruise_mm_s, now_ms);
    m->target = dist_mm;
    return rc;
}

int motion_start_rotate(motion_t *m, const odom_t *o, float angle_rad,
                        float speed_mm_s, uint32_t now_ms)
{
    int rc = motion_begin(m, o, MOTION_ROTATE, speed_mm_s, m->cfg->rotate_mm_s, now_ms);
    m->target = angle_rad;
    return rc;
}

int motion_start_stop(motion_t *m, const odom_t *o, uint32_t hold_ms,
                      uint32_t now_ms)
{
    int rc = motion_begin(m, o, MOTION_STOP, 0.0f, 0.0f, now_ms);
    m->target = 0.0f;
    m->hold_ms = hold_ms;
    return rc;
}

float motion_progress_mm(const motion_t *m, const odom_t *o)
{
    int32_t dl_ticks = o->total_left_ticks - m->start_left_ticks;
    int32_t dr_ticks = o->total_right_ticks - m->start_right_ticks;
    return 0.5f * o->mm_per_tick * ((float)dl_ticks + (float)dr_ticks);
}

float motion_progress_rad(const motion_t *m, const odom_t *o)
{
    int32_t dl_ticks = o->total_left_ticks - m->start_left_ticks;
    int32_t dr_ticks = o->total_right_ticks - m->start_right_ticks;
    return o->mm_per_tick * ((float)dr_ticks - (float)dl_ticks) / o->cfg->wheel_base_mm;
}

/* Signed profile speed [mm/s] for a remaining distance rem_mm (0 inside
 * the tolerance tol_mm), advancing the ramp state. */
static float motion_profile(motion_t *m, float rem_mm, float tol_mm, float dt_s)
{
    const motion_cfg_t *cfg = m->cfg;
    float mag_mm = fabsf(rem_mm);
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
    if (mag_mm <= tol_mm)
        v = 0.0f;
    m->v_prof_mm_s = v;
    return rem_mm < 0.0f ? -v : v;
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
    float dt_s, d_mm, a_rad, rem, v, steer;

    *v_left_mm_s = 0.0f;
    *v_right_mm_s = 0.0f;
    if (m->kind == MOTION_IDLE || m->done)
        return 1;
    if (dt_ms > MOTION_MAX_DT_MS)
        dt_ms = MOTION_MAX_DT_MS;
    dt_s = (float)dt_ms * 0.001f;
    m->last_ms = now_ms;
    d_mm = motion_progress_mm(m, o);
    a_rad = motion_progress_rad(m, o);

    switch (m->kind) {
    case MOTION_STRAIGHT:
        /* lateral drift from the start line, integrated on the way */
        m->lateral_mm += (d_mm - m->last_dist_mm) * sinf(a_rad);
        m->last_dist_mm = d_mm;
        rem = m->target - d_mm;
        if (fabsf(rem) <= cfg->tol_dist_mm && motion_slow(cfg, o)) {
            m->done = 1;
            return 1;
        }
        v = motion_profile(m, rem, cfg->tol_dist_mm, dt_s);
        {
            /* heading the robot should have: back towards the start line,
             * in the direction of travel */
            float want_rad = motion_clampf(cfg->kp_lateral_rad_mm * m->lateral_mm,
                                           MOTION_MAX_LATERAL_HEADING_RAD);
            if (v < 0.0f)
                want_rad = -want_rad;
            else if (v == 0.0f)
                want_rad = 0.0f;
            steer = motion_clampf(cfg->kp_heading_mm_s_rad * (a_rad + want_rad),
                                  cfg->max_steer_mm_s);
        }
        /* steer > 0: turned CCW too far, so the left wheel goes faster */
        *v_left_mm_s = v + steer;
        *v_right_mm_s = v - steer;
        return 0;

    case MOTION_ROTATE: {
        float half_base_mm = 0.5f * o->cfg->wheel_base_mm;
        rem = m->target - a_rad;
        if (fabsf(rem) <= cfg->tol_angle_rad && motion_slow(cfg, o)) {
            m->done = 1;
            return 1;
        }
        /* profile on the remaining wheel arc */
        v = motion_profile(m, rem * half_base_mm, cfg->tol_angle_rad * half_base_mm, dt_s);
        steer = motion_clampf(-cfg->kp_dist_1_s * d_mm, cfg->max_steer_mm_s);
        *v_left_mm_s = steer - v;
        *v_right_mm_s = steer + v;
        return 0;
    }

    case MOTION_STOP:
    default:
        if (now_ms - m->start_ms >= m->hold_ms && motion_slow(cfg, o)) {
            m->done = 1;
            return 1;
        }
        return 0;
    }
}
