/* robot: the whole robot logic behind robot_step() (see robot.h): task
 * queue with in-order sequence numbers, odometry, motion primitives and two
 * wheel speed controllers. Pure function of its inputs and robot_t state. */
#include "robot.h"
#include "err.h"

#include <math.h>
#include <string.h>

/* Limits of a sane task argument (ERR_RANGE beyond). */
#define ROBOT_MAX_STRAIGHT_MM   100000L     /* 100 m */
#define ROBOT_MAX_ROTATE_MRAD   62832L      /* 10 turns */
#define ROBOT_MAX_STOP_MS       3600000L    /* 1 hour */
#define ROBOT_MAX_SPEED_MM_S    1000

/* ---- the mode of the robot's configuration (mode_table.h): a switch
 * over the image's modes; with one mode a direct call, with none nothing ---- */

static int robot_mode_init(robot_t *r, const robot_cfg_t *cfg, uint32_t now_ms)
{
    (void)r;
    (void)cfg;
    (void)now_ms;
    switch (MODE_TABLE_ID(cfg)) {
#define MODE_X_INIT(name, id) case id: return mode_##name##_init(&r->mode.name, cfg, now_ms);
    MODE_TABLE(MODE_X_INIT)
#undef MODE_X_INIT
    case MODE_ID_NONE:
        return ERR_OK;
    default:
        return ERR_INVAL;   /* a mode this image does not hold */
    }
}

int robot_mode_msg(robot_t *r, const mode_msg_t *m)
{
    (void)r;
    (void)m;
    switch (MODE_TABLE_ID(r->cfg)) {
#define MODE_X_MSG(name, id) case id: return mode_##name##_msg(&r->mode.name, r, m);
    MODE_TABLE(MODE_X_MSG)
#undef MODE_X_MSG
    default:
        return 1;
    }
}

/* One step of the mode: 1 with the wheel set points to drive them */
static uint8_t robot_mode_step(robot_t *r, const mode_step_t *in, float *vl_mm_s, float *vr_mm_s)
{
    (void)r;
    (void)in;
    (void)vl_mm_s;
    (void)vr_mm_s;
    switch (MODE_TABLE_ID(r->cfg)) {
#define MODE_X_STEP(name, id) case id: return mode_##name##_step(&r->mode.name, r, in, vl_mm_s, vr_mm_s);
    MODE_TABLE(MODE_X_STEP)
#undef MODE_X_STEP
    default:
        return 0;
    }
}

uint8_t robot_mode_radio(const robot_t *r, uint8_t now, mode_radio_t *b)
{
    (void)r;
    (void)now;
    (void)b;
    switch (MODE_TABLE_ID(r->cfg)) {
#define MODE_X_RADIO(name, id) case id: return mode_##name##_radio(&r->mode.name, r, now, b);
    MODE_TABLE(MODE_X_RADIO)
#undef MODE_X_RADIO
    default:
        return 0;
    }
}

int robot_init(robot_t *r, const robot_cfg_t *cfg, float x_mm, float y_mm,
               float theta_rad, uint16_t enc_left_ticks,
               uint16_t enc_right_ticks, uint32_t now_ms)
{
    if (!r || !cfg)
        return ERR_INVAL;
    /* queue empty, counters 0, idle (active_kind 0), last_error ERR_OK,
     * last output 0; the parts' own inits below set the rest */
    memset(r, 0, sizeof *r);
    r->cfg = cfg;
    if (odom_init(&r->odom, &cfg->odom, enc_left_ticks, enc_right_ticks, now_ms) != ERR_OK ||
        speedctl_init(&r->speed_left, &cfg->speed) != ERR_OK ||
        speedctl_init(&r->speed_right, &cfg->speed) != ERR_OK ||
        motion_init(&r->motion, &cfg->motion) != ERR_OK ||
        trigger_init(&r->trigger, &cfg->trigger) != ERR_OK ||
        headfix_init(&r->headfix, &cfg->headfix) != ERR_OK)
        return ERR_INVAL;
    odom_set_pose(&r->odom, x_mm, y_mm, theta_rad);
    neigh_init(&r->neigh);
    if (robot_mode_init(r, cfg, now_ms) != ERR_OK)
        return ERR_INVAL;
    memset(r->range_mm, 0xff, sizeof r->range_mm);    /* ROBOT_RANGE_NONE */
    r->has_grid = cfg->grid.cols > 0 &&
                  grid_pose_from_world(&cfg->grid, x_mm, y_mm, theta_rad, &r->grid_plan) == ERR_OK;
    r->grid_pose = r->grid_plan;
    return ERR_OK;
}

/* noinline: one copy for the four refusals (~20 B less on the AVR) */
__attribute__((noinline))
static int robot_refuse(robot_t *r, int err)
{
    r->last_error = (int16_t)err;
    r->rejected++;
    return err;
}

int robot_task_check(const robot_task_t *t)
{
    int32_t max_arg;
    /* allowed arg range per kind: STRAIGHT / ROTATE +-max, STOP 0..max,
     * GRID a letter (which letters: grid_apply()) */
    if (t->kind == ROBOT_TASK_STRAIGHT)
        max_arg = ROBOT_MAX_STRAIGHT_MM;
    else if (t->kind == ROBOT_TASK_ROTATE)
        max_arg = ROBOT_MAX_ROTATE_MRAD;
    else if (t->kind == ROBOT_TASK_STOP)
        max_arg = ROBOT_MAX_STOP_MS;
    else if (t->kind == ROBOT_TASK_GRID)
        max_arg = 127;
    else
        return ERR_KIND;
    if (t->seq < 0 || t->arg > max_arg ||
        t->arg < (t->kind == ROBOT_TASK_STOP || t->kind == ROBOT_TASK_GRID ? 0 : -max_arg) ||
        t->speed_mm_s < 0 || t->speed_mm_s > ROBOT_MAX_SPEED_MM_S)
        return ERR_RANGE;
    return ERR_OK;
}

int robot_offer_task(robot_t *r, const robot_task_t *t)
{
    uint8_t tail;
    int rc = robot_task_check(t);
    grid_pose_t next = r->grid_plan;           /* where the grid tasks end if t is taken */

    if (rc != ERR_OK)
        return robot_refuse(r, rc);
    if (t->seq < r->next_task_seq)
        return 1;                              /* repeat: already taken */
    if (t->seq > r->next_task_seq)
        return robot_refuse(r, ERR_SEQ);
    /* a grid task is refused if there is no grid, the letter is unknown, or
     * an F would leave the grid from where the queued grid tasks end */
    if (t->kind == ROBOT_TASK_GRID &&
        (!r->has_grid || grid_apply(&r->cfg->grid, &next, (uint8_t)t->arg) != ERR_OK))
        return robot_refuse(r, ERR_RANGE);
    if (r->queue_count >= ROBOT_TASK_QUEUE_LEN)
        return robot_refuse(r, ERR_FULL);

    r->grid_plan = next;                       /* unchanged unless t is a grid task */
    tail = (uint8_t)((r->queue_head + r->queue_count) % ROBOT_TASK_QUEUE_LEN);
    r->queue[tail] = *t;
    r->queue_count++;
    r->next_task_seq++;
    return ERR_OK;
}

/* Pop the next queued task and start its primitive. */
static void robot_start_next(robot_t *r, uint32_t now_ms)
{
    const robot_task_t *t = &r->queue[r->queue_head];
    float speed_mm_s = (float)t->speed_mm_s;

    r->queue_head = (uint8_t)((r->queue_head + 1u) % ROBOT_TASK_QUEUE_LEN);
    r->queue_count--;
    speedctl_reset(&r->speed_left);
    speedctl_reset(&r->speed_right);
    if (t->kind == ROBOT_TASK_GRID) {
        /* re-centred on the grid from the estimate as it is now (grid_step);
         * cannot fail: robot_offer_task() checked the command */
        grid_prim_t prim;
        (void)grid_step(&r->cfg->grid, &r->grid_pose, (uint8_t)t->arg, r->odom.x_mm, r->odom.y_mm,
                        r->odom.theta_rad, &prim);
        if (prim.kind == GRID_PRIM_STRAIGHT)
            (void)motion_start_straight(&r->motion, &r->odom, prim.arg, speed_mm_s, now_ms);
        else if (prim.kind == GRID_PRIM_ROTATE)
            (void)motion_start_rotate(&r->motion, &r->odom, prim.arg, speed_mm_s, now_ms);
        else
            (void)motion_start_stop(&r->motion, &r->odom, 0, now_ms);
    } else if (t->kind == ROBOT_TASK_STOP) {
        (void)motion_start_stop(&r->motion, &r->odom, (uint32_t)t->arg, now_ms);
    } else {
        /* one int -> float conversion for both kinds */
        float arg = (float)t->arg;                  /* STRAIGHT [mm], ROTATE [mrad] */
        if (t->kind == ROBOT_TASK_ROTATE)
            (void)motion_start_rotate(&r->motion, &r->odom, arg * 0.001f, speed_mm_s, now_ms);
        else
            (void)motion_start_straight(&r->motion, &r->odom, arg, speed_mm_s, now_ms);
    }
    r->active_kind = t->kind;
}

/* noinline: its one caller would inline it; apart, the AVR image is 60 B
 * smaller (atmega16) and the measurement finds it by its symbol (sim/avrsim) */
__attribute__((noinline)) void robot_step(robot_t *r, const robot_input_t *in, robot_output_t *out)
{
    uint32_t dt32_ms = in->now_ms - r->odom.last_ms;
    uint16_t dt_ms = (uint16_t)(dt32_ms > 1000u ? 1000u : dt32_ms);
    float vl_mm_s = 0.0f, vr_mm_s = 0.0f;
    uint8_t i;

    float x_mm = r->odom.x_mm, y_mm = r->odom.y_mm;
    uint32_t prev_ms = r->odom.last_ms;
    int32_t prev_left_ticks = r->odom.total_left_ticks, prev_right_ticks = r->odom.total_right_ticks;
    odom_update(&r->odom, in->enc_left_ticks, in->enc_right_ticks, in->now_ms);
    float dx_mm = r->odom.x_mm - x_mm, dy_mm = r->odom.y_mm - y_mm;
    headfix_travel(&r->headfix, dx_mm, dy_mm);
    /* A2: a known tag resets the position estimate to it, heading kept
     * (unless the headfix extension is on: see headfix.h). The entry
     * correction assumes the reader came straight at the tag, so it puts
     * the reader before the tag along the way travelled (behind it forward,
     * ahead of it backward); a read while turning in place is taken at the
     * tag centre (A2). */
    float entry_mm = 0.0f;
    if (r->motion.kind == MOTION_STRAIGHT)
        entry_mm = odom_travel_mm(&r->odom, prev_left_ticks, prev_right_ticks) < 0.0f ?
                   -r->cfg->tag_entry_mm : r->cfg->tag_entry_mm;
    uint8_t tag_fix = in->rfid_tag_id != TAGMAP_NO_TAG && r->cfg->tags &&
                      tagmap_rectify(r->cfg->tags, in->rfid_tag_id,
                                     r->cfg->reader_offset_mm + entry_mm,
                                     r->odom.theta_rad, &x_mm, &y_mm);
    if (tag_fix && dt32_ms > 0u) {
        /* the fix holds at the read time: carry it forward by this step's
         * travel after the read (speed taken constant within the step) */
        uint32_t since_ms = in->rfid_read_ms - prev_ms;
        float after = since_ms <= dt32_ms ? (float)(dt32_ms - since_ms) / (float)dt32_ms : 0.0f;
        x_mm += after * dx_mm;
        y_mm += after * dy_mm;
    }
    if (tag_fix) {
        odom_set_pose(&r->odom, x_mm, y_mm, r->odom.theta_rad + headfix_at_fix(&r->headfix, x_mm, y_mm));
        r->tags_read++;
    }
    /* A6: coordinate every 10 cm travelled and on every tag read */
    out->coord_events = trigger_update(&r->trigger, odom_travel_mm(&r->odom, r->trig_left_ticks,
                                                                     r->trig_right_ticks), tag_fix);
    r->trig_left_ticks = r->odom.total_left_ticks;
    r->trig_right_ticks = r->odom.total_right_ticks;
    if (in->has_task)
        (void)robot_offer_task(r, &in->task);
    for (i = 0; i < in->n_radio && i < ROBOT_RADIO_RX_MAX; i++) {
        /* the mode's first (a leader's command to a follower is not a state) */
        mode_msg_t m = { MODE_MSG_PEER, in->now_ms, &in->radio[i], 0 };
        if (robot_mode_msg(r, &m) != ERR_OK)
            (void)neigh_update(&r->neigh, &in->radio[i], in->now_ms);   /* bad ids: ignored */
    }
    for (i = 0; i < ROBOT_MAX_RANGES; i++)
        r->range_mm[i] = i < in->n_ranges ? in->range_mm[i] : ROBOT_RANGE_NONE;

    if (r->active_kind == 0 && r->queue_count > 0)
        robot_start_next(r, in->now_ms);
    if (r->active_kind != 0 &&
        motion_step(&r->motion, &r->odom, in->now_ms, &vl_mm_s, &vr_mm_s)) {
        r->tasks_done++;
        r->active_kind = 0;
        /* start the next task in the same step: no idle period between */
        if (r->queue_count > 0) {
            robot_start_next(r, in->now_ms);
            (void)motion_step(&r->motion, &r->odom, in->now_ms, &vl_mm_s, &vr_mm_s);
        }
    }

    /* The arbiter: a task that runs drives the robot (or holds it, STOP);
     * with none, the mode; with neither it brakes. */
    mode_step_t ms = { in->now_ms, dt_ms, out->coord_events,
                       r->active_kind == 0 ? MODE_TASK_NONE :
                       r->motion.kind != MOTION_STOP ? MODE_TASK_DRIVES : MODE_TASK_HOLDS };
    uint8_t mode_drives = robot_mode_step(r, &ms, &vl_mm_s, &vr_mm_s);
    uint8_t drive = ms.task == MODE_TASK_NONE ? mode_drives : ms.task == MODE_TASK_DRIVES;
    if (drive) {
        out->duty_left_permille = speedctl_step(&r->speed_left, vl_mm_s,
                                                r->odom.v_left_mm_s, dt_ms);
        out->duty_right_permille = speedctl_step(&r->speed_right, vr_mm_s,
                                                 r->odom.v_right_mm_s, dt_ms);
    } else {
        /* idle or STOP: duty 0 brakes the motors (short circuit) */
        speedctl_reset(&r->speed_left);
        speedctl_reset(&r->speed_right);
        out->duty_left_permille = 0;
        out->duty_right_permille = 0;
    }
    r->last_out = *out;
}

void robot_get_status(const robot_t *r, robot_status_t *s)
{
    s->x_mm = r->odom.x_mm;
    s->y_mm = r->odom.y_mm;
    s->theta_rad = r->odom.theta_rad;
    s->v_left_mm_s = r->odom.v_left_mm_s;
    s->v_right_mm_s = r->odom.v_right_mm_s;
    s->duty_left_permille = r->last_out.duty_left_permille;
    s->duty_right_permille = r->last_out.duty_right_permille;
    s->next_task_seq = r->next_task_seq;
    s->tasks_done = r->tasks_done;
    s->active_kind = r->active_kind;
    s->queued = (int8_t)r->queue_count;
    s->last_error = r->last_error;
    s->rejected = r->rejected;
    s->grid_col = r->has_grid ? (int8_t)r->grid_pose.col : -1;
    s->grid_row = r->has_grid ? (int8_t)r->grid_pose.row : -1;
    s->grid_heading = r->has_grid ? (int8_t)r->grid_pose.heading : -1;
    s->tags_read = r->tags_read;
    s->coord_events = (uint16_t)(r->trigger.travel_events + r->trigger.tag_events);
    s->pose_fixes = r->pose_fixes;
}

int robot_pose_fix(robot_t *r, float dx_mm, float dy_mm, float dtheta_rad, uint8_t has_heading)
{
    /* x_mm, y_mm, theta_rad follow each other in odom_t: one loop, one
     * float call (AVR flash) */
    float p[3], d[3];
    uint8_t i, n = has_heading ? 3u : 2u;
    if (!r->cfg->pose_fix_enabled)
        return ERR_INVAL;
    d[0] = dx_mm;
    d[1] = dy_mm;
    d[2] = dtheta_rad;
    memcpy(p, &r->odom.x_mm, sizeof p);
    for (i = 0; i < n; i++) {
        p[i] += d[i];
        if (!isfinite(p[i]))
            return ERR_INVAL;
    }
    odom_set_pose(&r->odom, p[0], p[1], p[2]);
    r->pose_fixes++;
    return ERR_OK;
}
