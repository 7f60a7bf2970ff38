/* odom: wheel-encoder odometry (see odom.h for the model, units and the
 * speed filter). Exact arc integration per update; 16-bit counter wrap is
 * handled by taking deltas as (int16_t)(uint16_t)(now - prev). */
#include "odom.h"
#include "angle.h"
#include "err.h"

#include <math.h>
#include <string.h>

/* 1000 ms/s * 65536: the Q16 reciprocal of the speed window time is
 * ODOM_MS_Q16 / win_dt_ms [1/s, Q16], an integer division (see
 * odom_update) instead of a float one, which the AVR image then does not
 * link (~250 B). Fits uint32. */
#define ODOM_MS_Q16 65536000UL

static void odom_reset_window(odom_t *o, uint16_t left_ticks,
                              uint16_t right_ticks, uint32_t now_ms)
{
    uint8_t i;
    for (i = 0; i < ODOM_SPEED_WINDOW_MAX; i++) {
        o->win[i].left_ticks = left_ticks;
        o->win[i].right_ticks = right_ticks;
        o->win[i].t_ms = (uint16_t)now_ms;
    }
    o->win_idx = 0;
}

int odom_init(odom_t *o, const odom_cfg_t *cfg, uint16_t left_ticks,
              uint16_t right_ticks, uint32_t now_ms)
{
    float mm_per_tick;

    if (!o || !cfg)
        return ERR_INVAL;
    if (!(cfg->wheel_radius_mm > 0.0f) || !(cfg->wheel_base_mm > 0.0f) ||
        cfg->ticks_per_rev == 0 ||
        (cfg->left_sign != 1 && cfg->left_sign != -1) ||
        (cfg->right_sign != 1 && cfg->right_sign != -1) ||
        cfg->speed_window < 1 || cfg->speed_window > ODOM_SPEED_WINDOW_MAX ||
        (cfg->diameter_ratio != 0.0f && !(cfg->diameter_ratio >= 0.5f && cfg->diameter_ratio <= 2.0f)))
        return ERR_INVAL;

    /* pose, totals and speeds 0 (0.0f is all-zero bits): one loop instead
     * of a store per byte */
    memset(o, 0, sizeof *o);
    o->cfg = cfg;
    mm_per_tick = ANGLE_2PI_F * cfg->wheel_radius_mm / (float)cfg->ticks_per_rev;
    /* stored halved: axle travel is (dL + dR) / 2 ticks, so one multiply
     * in odom_update() and odom_travel_mm() (~80 B less on the AVR) */
    o->half_mm_per_tick = 0.5f * mm_per_tick;
    o->rad_per_tick = mm_per_tick / cfg->wheel_base_mm;
    o->gain_left = cfg->diameter_ratio == 0.0f ? 1.0f : 2.0f / (cfg->diameter_ratio + 1.0f);
    o->gain_right = 2.0f - o->gain_left;     /* = 2 E_d / (E_d + 1) */
    o->last_left_ticks = left_ticks;
    o->last_right_ticks = right_ticks;
    o->last_ms = now_ms;
    odom_reset_window(o, left_ticks, right_ticks, now_ms);
    return ERR_OK;
}

void odom_set_pose(odom_t *o, float x_mm, float y_mm, float theta_rad)
{
    o->x_mm = x_mm;
    o->y_mm = y_mm;
#if ODOM_COMPENSATED
    o->x_err_mm = 0.0f;
    o->y_err_mm = 0.0f;
#endif
    o->theta_rad = angle_wrap_rad(theta_rad);
}

#if ODOM_COMPENSATED
/* *sum_mm += step_mm, the rounding error carried in *err_mm (the sum's
 * excess over the exact sum of the steps [mm]): each addition's own error,
 * (t - sum) - step, is exact (Fast2Sum, |sum| >= |step|) and added up; once
 * the carried error exceeds ODOM_ERR_FOLD_MM it is taken off the sum, and
 * what that subtraction's rounding leaves is carried on. Until then the sum
 * is the plain float32 sum bit for bit (so a run whose rounding never adds
 * up to ODOM_ERR_FOLD_MM behaves as before); it never strays further from
 * the exact sum than that. Needs IEEE rounding as written (no
 * -ffast-math, which would fold (t - sum) - step to 0). */
#define ODOM_ERR_FOLD_MM 0.05f
/* noinline: one copy for x and y (LTO would inline it twice on the AVR) */
__attribute__((noinline))
static void odom_add_mm(float *sum_mm, float *err_mm, float step_mm)
{
    float t_mm = *sum_mm + step_mm;
    *err_mm += (t_mm - *sum_mm) - step_mm;
    if (fabsf(*err_mm) > ODOM_ERR_FOLD_MM) {
        float f_mm = t_mm - *err_mm;
        *err_mm += f_mm - t_mm;
        t_mm = f_mm;
    }
    *sum_mm = t_mm;
}
#endif

/* Sign-corrected 16-bit difference a - b [ticks] (counter wrap: see odom.h). */
static int16_t odom_delta(uint16_t a, uint16_t b, int8_t sign)
{
    int16_t d = (int16_t)(uint16_t)(a - b);
    return sign < 0 ? (int16_t)-d : d;
}

void odom_update(odom_t *o, uint16_t left_ticks, uint16_t right_ticks,
                 uint32_t now_ms)
{
    const odom_cfg_t *cfg = o->cfg;
    int16_t dl_ticks = odom_delta(left_ticks, o->last_left_ticks, cfg->left_sign);
    int16_t dr_ticks = odom_delta(right_ticks, o->last_right_ticks, cfg->right_sign);
    float ds_mm, half_dth_rad, h2, mid_rad;
    odom_sample_t *old;
    uint16_t win_dt_ms;

    o->last_left_ticks = left_ticks;
    o->last_right_ticks = right_ticks;
    o->total_left_ticks += dl_ticks;
    o->total_right_ticks += dr_ticks;

    /* pose: exact arc with constant wheel speeds over the period. The arc of
     * length ds turning by dth = 2h moves the axle centre along the chord,
     * of length ds * sin(h) / h, in the mean direction theta + h (the same
     * as R * (sin(th + dth) - sin(th)), ... with R = ds / dth, but one
     * sin/cos pair and no cancellation when dth is small). */
    float wl_ticks = o->gain_left * (float)dl_ticks, wr_ticks = o->gain_right * (float)dr_ticks;
    ds_mm = o->half_mm_per_tick * (wl_ticks + wr_ticks);
    half_dth_rad = 0.5f * o->rad_per_tick * (wr_ticks - wl_ticks);
    /* chord factor sin(h) / h by its Taylor series 1 - h^2/6 + h^4/120: no
     * division, no small-h special case; relative error < h^6 / 5040, i.e.
     * < 3e-6 for |h| <= 0.5 rad (a wheel difference of 60 mm in one update
     * here; a 10 ms update at full speed turns by less than 0.03 rad) */
    h2 = half_dth_rad * half_dth_rad;
    ds_mm *= 1.0f + h2 * (h2 * (1.0f / 120.0f) - (1.0f / 6.0f));
    mid_rad = o->theta_rad + half_dth_rad;
#if ODOM_COMPENSATED
    odom_add_mm(&o->x_mm, &o->x_err_mm, ds_mm * cosf(mid_rad));
    odom_add_mm(&o->y_mm, &o->y_err_mm, ds_mm * sinf(mid_rad));
#else
    o->x_mm += ds_mm * cosf(mid_rad);
    o->y_mm += ds_mm * sinf(mid_rad);
#endif
    o->theta_rad = angle_wrap_rad(mid_rad + half_dth_rad);

    /* speed: ticks over time across the last speed_window updates */
    old = &o->win[o->win_idx];
    win_dt_ms = (uint16_t)((uint16_t)now_ms - old->t_ms);
    if (win_dt_ms > 0) {
        /* mm_per_tick * 1000 / win_dt_ms [mm/s per tick], the division in
         * integers: Q16 reciprocal, exact when win_dt_ms divides 65536000
         * (e.g. 10, 20, 40, 50 ms), else within 1.6e-5 relative; as
         * half_mm_per_tick * 2^-15 (the same bits: scaling by powers of 2
         * is exact) */
        float k_mm_s = o->half_mm_per_tick * (float)(ODOM_MS_Q16 / win_dt_ms) *
                       (1.0f / 32768.0f);
        o->v_left_mm_s = (float)odom_delta(left_ticks, old->left_ticks, cfg->left_sign) * k_mm_s *
                         o->gain_left;
        o->v_right_mm_s = (float)odom_delta(right_ticks, old->right_ticks, cfg->right_sign) * k_mm_s *
                          o->gain_right;
    }
    old->left_ticks = left_ticks;
    old->right_ticks = right_ticks;
    old->t_ms = (uint16_t)now_ms;
    o->win_idx = (uint8_t)(o->win_idx + 1u);
    if (o->win_idx >= cfg->speed_window)
        o->win_idx = 0;
    o->last_ms = now_ms;
}

float odom_distance_mm(const odom_t *o)
{
    return odom_travel_mm(o, 0, 0);
}

float odom_heading_acc_rad(const odom_t *o)
{
    return odom_turn_rad(o, 0, 0);
}

float odom_travel_mm(const odom_t *o, int32_t from_left_ticks, int32_t from_right_ticks)
{
    /* integer differences first: exact, no float drift over long runs */
    return o->half_mm_per_tick *
           (o->gain_left * (float)(o->total_left_ticks - from_left_ticks) +
            o->gain_right * (float)(o->total_right_ticks - from_right_ticks));
}

float odom_turn_rad(const odom_t *o, int32_t from_left_ticks, int32_t from_right_ticks)
{
    return o->rad_per_tick *
           (o->gain_right * (float)(o->total_right_ticks - from_right_ticks) -
            o->gain_left * (float)(o->total_left_ticks - from_left_ticks));
}
