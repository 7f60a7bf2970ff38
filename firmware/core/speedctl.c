/* speedctl: feed-forward + PI wheel-speed controller with output saturation
 * and conditional-integration anti-windup (see speedctl.h). */
#include "speedctl.h"
#include "err.h"

int speedctl_init(speedctl_t *c, const speedctl_cfg_t *cfg)
{
    if (!c || !cfg)
        return ERR_INVAL;
    if (!(cfg->kp_permille_per_mm_s >= 0.0f) || !(cfg->ki_permille_per_mm >= 0.0f) ||
        !(cfg->ff >= 0.0f) || !(cfg->no_load_speed_mm_s > 0.0f) ||
        cfg->duty_max_permille < 1 || cfg->duty_max_permille > 1000)
        return ERR_INVAL;
    c->cfg = cfg;
    /* feed-forward per mm/s of setpoint: ff * 1000 / no_load [permille/(mm/s)] */
    c->ff_permille_per_mm_s = cfg->ff * 1000.0f / cfg->no_load_speed_mm_s;
    speedctl_reset(c);
    return ERR_OK;
}

/* noinline: robot.c resets both controllers in two places (~50 B less on
 * the AVR than a copy in each) */
__attribute__((noinline))
void speedctl_reset(speedctl_t *c)
{
    c->integ_permille = 0.0f;
    c->ref_mm_s = 0.0f;
    c->duty_permille = 0;
}

/* noinline: one copy for both clamps (~120 B less on the AVR) */
__attribute__((noinline))
static float speedctl_clampf(float v, float lim)
{
    if (v > lim)
        return lim;
    if (v < -lim)
        return -lim;
    return v;
}

int16_t speedctl_step(speedctl_t *c, float setpoint_mm_s, float measured_mm_s,
                      uint16_t dt_ms)
{
    const speedctl_cfg_t *cfg = c->cfg;
    const float max_permille = (float)cfg->duty_max_permille;
    const float dt_f_ms = (float)dt_ms;
    float e_mm_s, base_permille, di_permille, u_permille;

    /* reference model: first-order lag, backward Euler (stable for any dt) */
    if (cfg->ref_lag_ms == 0)
        c->ref_mm_s = setpoint_mm_s;
    else {
        /* gain dt / (lag + dt) as Q16 by integer division, < 1 since
         * lag >= 1: no float division, which the AVR image then does not
         * link (~250 B); error < 2^-16 */
        uint16_t k_q16 = (uint16_t)(((uint32_t)dt_ms << 16) /
                                    ((uint32_t)cfg->ref_lag_ms + dt_ms));
        c->ref_mm_s += (setpoint_mm_s - c->ref_mm_s) * (float)k_q16 * (1.0f / 65536.0f);
    }
    e_mm_s = c->ref_mm_s - measured_mm_s;
    base_permille = c->ff_permille_per_mm_s * setpoint_mm_s +
                    cfg->kp_permille_per_mm_s * e_mm_s;
    di_permille = cfg->ki_permille_per_mm * e_mm_s * dt_f_ms * 0.001f;
    u_permille = base_permille + c->integ_permille + di_permille;

    /* conditional integration: take the increment unless it pushes an
     * already saturated output further into saturation, i.e. a positive
     * one only while u <= max, a negative one only while u >= -max (an
     * increment of 0 changes nothing either way): one sign test and one
     * limit test */
    if (di_permille > 0.0f ? u_permille <= max_permille : u_permille >= -max_permille)
        c->integ_permille = speedctl_clampf(c->integ_permille + di_permille, max_permille);
    u_permille = speedctl_clampf(base_permille + c->integ_permille, max_permille);
    /* round to nearest, halves up: u + 0.5 floored, the floor as a
     * conversion (which truncates towards 0) of a value made positive by
     * the offset 1000 >= duty_max; one conversion, no sign test */
    c->duty_permille = (int16_t)((int16_t)(u_permille + 1000.5f) - 1000);
    return c->duty_permille;
}
