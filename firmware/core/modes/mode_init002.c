/* mode_init002: see mode_init002.h. */
#include "mode_init002.h"

#include "err.h"
#include "robot.h"

int mode_init002_init(mode_init002_t *s, const robot_cfg_t *cfg, uint32_t now_ms)
{
    const robot002_cfg_t *c = &cfg->modes.init002;
    return c->n && robot002_init(s, c, now_ms) != ERR_OK ? ERR_INVAL : ERR_OK;
}

int mode_init002_msg(mode_init002_t *s, const robot_t *r, const mode_msg_t *m)
{
    (void)s;
    (void)r;
    (void)m;
    return 1;   /* it reads the peers from the neighbour table */
}

uint8_t mode_init002_step(mode_init002_t *s, const robot_t *r, const mode_step_t *in, float *vl_mm_s,
                          float *vr_mm_s)
{
    vhrt_pose_t self = { r->odom.x_mm, r->odom.y_mm, r->odom.theta_rad };
    vhrt_twist_t u;
    if (in->task != MODE_TASK_NONE || !robot002_is_follower(&r->cfg->modes.init002) ||
        !robot002_step(s, &r->neigh, &self, in->now_ms, &u))
        return 0;
    mode_wheels(r->cfg->odom.wheel_base_mm, r->cfg->motion.max_speed_mm_s, u.v_mm_s, u.w_rad_s, vl_mm_s, vr_mm_s);
    return 1;
}

uint8_t mode_init002_radio(const mode_init002_t *s, const robot_t *r, uint8_t now, mode_radio_t *b)
{
    int8_t role;
    int16_t arg;
    if (now || !r->cfg->modes.init002.n)
        return 0;
    robot002_radio(s, &role, &arg);   /* its role, priority | point | mode | phases */
    b->role = role;
    b->arg = arg;
    return 0;
}
