/* odom: wheel-encoder odometry (see odom.h for the model, units and the
 * speed filter). Exact arc integration per update; 16-bit counter wrap is
 * handled by taking deltas as (int16_t)(uint16_t)(now - prev). */
#include "odom.h"
#include "err.h"

#include <math.h>

#define ODOM_PI_F     3.14159265f
#define ODOM_2PI_F    6.28318531f
/* Below this |dtheta| per update [rad] the arc is integrated with the
 * midpoint form (the exact form divides ds by dtheta). */
#define ODOM_DTH_SMALL_RAD 1.0e-4f

float odom_wrap_rad(float a_rad)
{
    if (a_rad > ODOM_PI_F || a_rad <= -ODOM_PI_F) {
        a_rad = fmodf(a_rad, ODOM_2PI_F);        /* (-2pi, 2pi) */
        if (a_rad > ODOM_PI_F)
            a_rad -= ODOM_2PI_F;
        else if (a_rad <= -ODOM_PI_F)
            a_rad += ODOM_2PI_F;
    }
    return a_rad;
}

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
    if (!o || !cfg)
        return ERR_INVAL;
    if (!(cfg->wheel_radius_mm > 0.0f) || !(cfg->wheel_base_mm > 0.0f) ||
        cfg->ticks_per_rev == 0 ||
        (cfg->left_sign != 1 && cfg->left_sign != -1) ||
        (cfg->right_sign != 1 && cfg->right_sign != -1) ||
        cfg->speed_window < 1 || cfg->speed_window > ODOM_SPEED_WINDOW_MAX)
        return ERR_INVAL;

    o->cfg = cfg;
    o->mm_per_tick = ODOM_2PI_F * cfg->wheel_radius_mm / (float)cfg->ticks_per_rev;
    o->x_mm = 0.0f;
    o->y_mm = 0.0f;
    o->theta_rad = 0.0f;
    o->total_left_ticks = 0;
    o->total_right_ticks = 0;
    o->last_left_ticks = left_ticks;
    o->last_right_ticks = right_ticks;
    o->last_ms = now_ms;
    o->v_left_mm_s = 0.0f;
    o->v_right_mm_s = 0.0f;
    odom_reset_window(o, left_ticks, right_ticks, now_ms);
    return ERR_OK;
}

void odom_set_pose(odom_t *o, float x_mm, float y_mm, float theta_rad)
{
    o->x_mm = x_mm;
    o->y_mm = y_mm;
    o->theta_rad = odom_wrap_rad(theta_rad);
}

void odom_update(odom_t *o, uint16_t left_ticks, uint16_t right_ticks,
                 uint32_t now_ms)
{
    const odom_cfg_t *cfg = o->cfg;
    int16_t dl_ticks = (int16_t)(uint16_t)(left_ticks - o->last_left_ticks);
    int16_t dr_ticks = (int16_t)(uint16_t)(right_ticks - o->last_right_ticks);
    float dl_mm, dr_mm, ds_mm, dth_rad, th_rad;
    odom_sample_t *old;
    uint16_t win_dt_ms;

    if (cfg->left_sign < 0)
        dl_ticks = (int16_t)-dl_ticks;
    if (cfg->right_sign < 0)
        dr_ticks = (int16_t)-dr_ticks;
    o->last_left_ticks = left_ticks;
    o->last_right_ticks = right_ticks;
    o->total_left_ticks += dl_ticks;
    o->total_right_ticks += dr_ticks;

    /* pose: exact arc with constant wheel speeds over the period */
    dl_mm = (float)dl_ticks * o->mm_per_tick;
    dr_mm = (float)dr_ticks * o->mm_per_tick;
    ds_mm = 0.5f * (dl_mm + dr_mm);
    dth_rad = (dr_mm - dl_mm) / cfg->wheel_base_mm;
    th_rad = o->theta_rad;
    if (fabsf(dth_rad) < ODOM_DTH_SMALL_RAD) {
        float mid_rad = th_rad + 0.5f * dth_rad;
        o->x_mm += ds_mm * cosf(mid_rad);
        o->y_mm += ds_mm * sinf(mid_rad);
    } else {
        float r_mm = ds_mm / dth_rad;   /* signed radius of the arc */
        o->x_mm += r_mm * (sinf(th_rad + dth_rad) - sinf(th_rad));
        o->y_mm -= r_mm * (cosf(th_rad + dth_rad) - cosf(th_rad));
    }
    o->theta_rad = odom_wrap_rad(th_rad + dth_rad);

    /* speed: ticks over time across the last speed_window updates */
    old = &o->win[o->win_idx];
    win_dt_ms = (uint16_t)((uint16_t)now_ms - old->t_ms);
    if (win_dt_ms > 0) {
        int16_t wl_ticks = (int16_t)(uint16_t)(left_ticks - old->left_ticks);
        int16_t wr_ticks = (int16_t)(uint16_t)(right_ticks - old->right_ticks);
        float k_mm_s = o->mm_per_tick * 1000.0f / (float)win_dt_ms;
        if (cfg->left_sign < 0)
            wl_ticks = (int16_t)-wl_ticks;
        if (cfg->right_sign < 0)
            wr_ticks = (int16_t)-wr_ticks;
        o->v_left_mm_s = (float)wl_ticks * k_mm_s;
        o->v_right_mm_s = (float)wr_ticks * k_mm_s;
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
    return 0.5f * o->mm_per_tick *
           ((float)o->total_left_ticks + (float)o->total_right_ticks);
}

float odom_heading_acc_rad(const odom_t *o)
{
    return o->mm_per_tick *
           ((float)o->total_right_ticks - (float)o->total_left_ticks) /
           o->cfg->wheel_base_mm;
}
