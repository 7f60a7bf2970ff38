/* test_robot_lf: the leader-follower mode of firmware/core/robot (paper
 * 001): a leader that wanders, a follower that keeps l^d and phi^d to it
 * from the leader's states handed in as radio receptions, closed loop
 * through robot_step() on two simulated robots (ideal wheels following the
 * duty with a 15 ms lag, 160 mm/s at full duty, 1440 ticks/rev: the
 * default robot), and the mode's refusals and fall-backs. Needs only the
 * core and cmocka. */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <math.h>
#include <string.h>
#include <cmocka.h>

#include "assert_near.h"

#include "err.h"
#include "robot.h"

#define PI_F 3.14159265f
#define DEG_F (PI_F / 180.0f)
#define H_MM 100.0f

/* The default robot in the leader-follower mode: SafeWander at 60 mm/s and
 * 4 deg/s (an 859 mm circle: the default robot's 140 mm/s top speed cannot
 * do paper 001's 160 mm/s with a follower outside it), eq 3 with paper
 * 001's k, h = 100 mm; no range sensors. */
static robot_cfg_t lf_cfg(uint8_t role, float ld_mm, float phid_rad)
{
    robot_cfg_t c = ROBOT_CFG_DEFAULTS;
    c.modes.id = MODE_ID_LF;
    c.modes.lf = (mode_lf_cfg_t){
        .role = role, .leader_id = 1, .predict = 1, .stale_ms = 1000, .ld_mm = ld_mm, .phid_rad = phid_rad,
        .law_cfg = { .h_mm = H_MM, .k1_per_s = 0.5515f, .k2_per_s = 0.5515f, .v_max_mm_s = 140.0f,
                 .w_max_rad_s = 5.0f },
        .behav = { .wander_v_mm_s = 60.0f, .wander_w_rad_s = 4.0f * DEG_F, .avoid_v_mm_s = 60.0f,
                   .avoid_w_rad_s = 30.0f * DEG_F, .d_obs_mm = 800.0f, .sector_rad = 45.0f * DEG_F,
                   .wander_time_ms = 5000, .guard_mm = 0.0f },
    };
    return c;
}

typedef struct {
    float v_left_mm_s, v_right_mm_s;  /* true rim speeds [mm/s] */
    float pos_left_mm, pos_right_mm;  /* true wheel travel [mm] */
    float x_mm, y_mm, theta_rad;      /* true pose */
} plant_t;

static uint16_t plant_ticks(float pos_mm)
{
    return (uint16_t)(int32_t)floorf(pos_mm / (2.0f * PI_F * 30.0f / 1440.0f));
}

static void plant_run_10ms(plant_t *p, const robot_output_t *out)
{
    for (int i = 0; i < 10; i++) {
        p->v_left_mm_s += ((float)out->duty_left_permille * 0.16f - p->v_left_mm_s) / 15.0f;
        p->v_right_mm_s += ((float)out->duty_right_permille * 0.16f - p->v_right_mm_s) / 15.0f;
        float ds_mm = 0.5f * (p->v_left_mm_s + p->v_right_mm_s) * 0.001f;
        float dth_rad = (p->v_right_mm_s - p->v_left_mm_s) / 120.0f * 0.001f;
        p->x_mm += ds_mm * cosf(p->theta_rad + 0.5f * dth_rad);
        p->y_mm += ds_mm * sinf(p->theta_rad + 0.5f * dth_rad);
        p->theta_rad += dth_rad;
        p->pos_left_mm += p->v_left_mm_s * 0.001f;
        p->pos_right_mm += p->v_right_mm_s * 0.001f;
    }
}

/* What robot id broadcasts (KIND_STATE, as the shell packs it): its
 * odometric pose and speeds, in the neighbour table's integer units. */
static neigh_msg_t state_of(const robot_t *r, uint8_t id, int16_t seq)
{
    const odom_t *o = &r->odom;
    neigh_msg_t m = { .from_id = id, .kind = NEIGH_KIND_STATE, .slot = -1, .role = NEIGH_ROLE_NONE, .seq = seq };
    m.x_mm = (int16_t)lroundf(o->x_mm);
    m.y_mm = (int16_t)lroundf(o->y_mm);
    m.theta_mrad = (int16_t)lroundf(1000.0f * atan2f(sinf(o->theta_rad), cosf(o->theta_rad)));
    m.v_mm_s = (int16_t)lroundf(0.5f * (o->v_left_mm_s + o->v_right_mm_s));
    m.w_mrad_s = (int16_t)lroundf(1000.0f * (o->v_right_mm_s - o->v_left_mm_s) / 120.0f);
    return m;
}

/* One 10 ms step of robot r on plant p at now_ms, with one radio reception
 * if msg is not NULL. */
static void step(robot_t *r, plant_t *p, uint32_t now_ms, const neigh_msg_t *msg, robot_output_t *out)
{
    static robot_input_t in;   /* ~1.5 KB of receptions: not on the stack */
    memset(&in, 0, sizeof in);
    in.now_ms = now_ms;
    in.enc_left_ticks = plant_ticks(p->pos_left_mm);
    in.enc_right_ticks = plant_ticks(p->pos_right_mm);
    if (msg) {
        in.n_radio = 1;
        in.radio[0] = *msg;
    }
    robot_step(r, &in, out);
    plant_run_10ms(p, out);
}

static void test_bad_lf_cfg_refused(void **state)
{
    (void)state;
    robot_t r;
    /* GIVEN an unknown role, a zero front point, a zero wander time is fine
     * but a zero avoidance distance is not THEN robot_init refuses */
    robot_cfg_t c = lf_cfg(3, 300.0f, 1.5f * PI_F);
    assert_int_equal(robot_init(&r, &c, 0, 0, 0, 0, 0, 0), ERR_INVAL);
    c = lf_cfg(ROBOT_LF_FOLLOWER, 300.0f, 1.5f * PI_F);
    c.modes.lf.law_cfg.h_mm = 0.0f;
    assert_int_equal(robot_init(&r, &c, 0, 0, 0, 0, 0, 0), ERR_INVAL);
    c = lf_cfg(ROBOT_LF_LEADER, 0, 0);
    c.modes.lf.behav.d_obs_mm = 0.0f;
    assert_int_equal(robot_init(&r, &c, 0, 0, 0, 0, 0, 0), ERR_INVAL);
    c = lf_cfg(ROBOT_LF_LEADER, 0, 0);
    assert_int_equal(robot_init(&r, &c, 0, 0, 0, 0, 0, 0), ERR_OK);
}

static void test_leader_wanders(void **state)
{
    (void)state;
    robot_t r;
    plant_t p = {0};
    robot_output_t out;
    robot_cfg_t c = lf_cfg(ROBOT_LF_LEADER, 0, 0);
    /* GIVEN a leader with no task WHEN it runs 30 s THEN SafeWander: it
     * turned 4 deg/s (120 deg, +-2) at 60 mm/s, on an 859 mm circle about
     * (0, 859): within 10 mm of it */
    assert_int_equal(robot_init(&r, &c, 0, 0, 0, 0, 0, 0), ERR_OK);
    for (uint32_t t = 10; t <= 30000; t += 10)
        step(&r, &p, t, NULL, &out);
    assert_int_equal(r.mode.lf.behaviour, BEHAV_WANDER);
    assert_near(p.theta_rad / DEG_F, 120.0f, 2.0f);
    assert_near(0.5f * (p.v_left_mm_s + p.v_right_mm_s), 60.0f, 1.0f);
    assert_near(hypotf(p.x_mm, p.y_mm - 859.4f), 859.4f, 10.0f);
}

static void test_follower_stands_still_without_its_leader(void **state)
{
    (void)state;
    robot_t r;
    plant_t p = {0};
    robot_output_t out;
    robot_cfg_t c = lf_cfg(ROBOT_LF_FOLLOWER, 300.0f, 1.5f * PI_F);
    neigh_msg_t m = { .from_id = 1, .kind = NEIGH_KIND_STATE, .x_mm = 0, .y_mm = 300, .theta_mrad = 0,
                      .v_mm_s = 60, .w_mrad_s = 70, .slot = -1 };
    assert_int_equal(robot_init(&r, &c, 0, 0, 0, 0, 0, 0), ERR_OK);
    /* GIVEN nothing heard THEN duty 0 */
    for (uint32_t t = 10; t <= 500; t += 10) {
        step(&r, &p, t, NULL, &out);
        assert_int_equal(out.duty_left_permille, 0);
        assert_int_equal(out.duty_right_permille, 0);
    }
    /* WHEN another robot (id 3) is heard THEN still 0 */
    m.from_id = 3;
    step(&r, &p, 510, &m, &out);
    assert_int_equal(out.duty_left_permille + out.duty_right_permille, 0);
    /* WHEN the leader is heard (its reference point for the follower is
     * where the follower's axle is, moving at 60 mm/s) THEN it drives forward */
    m.from_id = 1;
    step(&r, &p, 520, &m, &out);
    assert_true(out.duty_left_permille > 0 && out.duty_right_permille > 0);
    assert_int_equal(r.mode.lf.behaviour, BEHAV_FORMATION);
    /* WHEN nothing more is heard THEN it drives until 1000 ms after 520 and
     * brakes from then on */
    for (uint32_t t = 530; t <= 1520; t += 10) {
        step(&r, &p, t, NULL, &out);
        assert_true(out.duty_left_permille != 0);
    }
    step(&r, &p, 1530, NULL, &out);
    assert_int_equal(out.duty_left_permille, 0);
    assert_int_equal(out.duty_right_permille, 0);
    assert_int_equal(r.mode.lf.behaviour, BEHAV_NONE);
}

/* Leader and follower in closed loop for 60 s, the leader's state heard
 * every 200 ms (every 5th lost if lossy); the follower starts 200 mm back
 * and 150 mm left of its reference, heading 0.2 rad off. Mean |l - l^d|
 * [mm] and |phi - phi^d| [deg] of the true front point over 30-60 s. */
static void run_pair(float ld_mm, float phid_rad, uint8_t predict, int lossy, float *dl_mm, float *dphi_deg)
{
    robot_t lead, fol;
    plant_t pl = {0}, pf = {0};
    robot_output_t out;
    robot_cfg_t cl = lf_cfg(ROBOT_LF_LEADER, 0, 0), cf = lf_cfg(ROBOT_LF_FOLLOWER, ld_mm, phid_rad);
    cf.modes.lf.predict = predict;
    float fx = ld_mm * cosf(phid_rad) - 200.0f, fy = ld_mm * sinf(phid_rad) + 150.0f;
    pf.theta_rad = 0.2f;
    pf.x_mm = fx - H_MM * cosf(pf.theta_rad);
    pf.y_mm = fy - H_MM * sinf(pf.theta_rad);
    assert_int_equal(robot_init(&lead, &cl, 0, 0, 0, 0, 0, 0), ERR_OK);
    assert_int_equal(robot_init(&fol, &cf, pf.x_mm, pf.y_mm, pf.theta_rad, 0, 0, 0), ERR_OK);
    double sum_l = 0, sum_phi = 0;
    int n = 0;
    int16_t seq = 0;
    for (uint32_t t = 10; t <= 60000; t += 10) {
        step(&lead, &pl, t, NULL, &out);
        neigh_msg_t m = state_of(&lead, 1, seq);
        int send = t % 200 == 0 && !(lossy && seq % 5 == 4);
        if (t % 200 == 0)
            seq++;
        step(&fol, &pf, t, send ? &m : NULL, &out);
        if (t >= 30000) {
            float x = pf.x_mm + H_MM * cosf(pf.theta_rad) - pl.x_mm, y = pf.y_mm + H_MM * sinf(pf.theta_rad) - pl.y_mm;
            float phi = atan2f(y, x) - pl.theta_rad - phid_rad;
            sum_l += fabsf(hypotf(x, y) - ld_mm);
            sum_phi += fabsf(atan2f(sinf(phi), cosf(phi))) / DEG_F;
            n++;
        }
    }
    *dl_mm = (float)(sum_l / n);
    *dphi_deg = (float)(sum_phi / n);
}

static void test_follower_keeps_its_place(void **state)
{
    (void)state;
    float dl, dphi;
    /* GIVEN (300 mm, 270 deg), the leader on its circle, 5 Hz states with
     * prediction THEN after 30 s within 3 mm and 0.6 deg on average */
    run_pair(300.0f, 1.5f * PI_F, 1, 0, &dl, &dphi);
    print_message("270 deg, predict: |dl| %.2f mm |dphi| %.3f deg\n", (double)dl, (double)dphi);
    assert_true(dl < 3.0f);
    assert_true(dphi < 0.6f);
    /* GIVEN (400 mm, 90 deg) with every 5th state lost THEN the same */
    run_pair(400.0f, 0.5f * PI_F, 1, 1, &dl, &dphi);
    print_message("90 deg, predict, 20 %% lost: |dl| %.2f mm |dphi| %.3f deg\n", (double)dl, (double)dphi);
    assert_true(dl < 3.0f);
    assert_true(dphi < 0.6f);
}

static void test_prediction_beats_the_state_as_heard(void **state)
{
    (void)state;
    float dl_p, dphi_p, dl_h, dphi_h;
    /* GIVEN the same run with and without bringing the heard state up to
     * now THEN the bearing error without is larger (the leader moves up to
     * 200 ms x 60 mm/s = 12 mm between states: ~1 deg at 300 mm) */
    run_pair(300.0f, 1.5f * PI_F, 1, 0, &dl_p, &dphi_p);
    run_pair(300.0f, 1.5f * PI_F, 0, 0, &dl_h, &dphi_h);
    print_message("as heard: |dl| %.2f mm |dphi| %.3f deg\n", (double)dl_h, (double)dphi_h);
    assert_true(dphi_h > dphi_p + 0.2f);
}

static void test_task_runs_before_the_mode(void **state)
{
    (void)state;
    robot_t r;
    plant_t p = {0};
    robot_output_t out;
    robot_cfg_t c = lf_cfg(ROBOT_LF_LEADER, 0, 0);
    robot_task_t t = { .seq = 0, .kind = ROBOT_TASK_STRAIGHT, .arg = 200, .speed_mm_s = 0 };
    static robot_input_t in;
    /* GIVEN a leader with a 200 mm straight THEN it drives it straight
     * (no wander turn: heading within 0.5 deg) and wanders after */
    assert_int_equal(robot_init(&r, &c, 0, 0, 0, 0, 0, 0), ERR_OK);
    assert_int_equal(robot_offer_task(&r, &t), ERR_OK);
    uint32_t now = 10;
    for (; now <= 20000 && r.tasks_done == 0; now += 10) {
        memset(&in, 0, sizeof in);
        in.now_ms = now;
        in.enc_left_ticks = plant_ticks(p.pos_left_mm);
        in.enc_right_ticks = plant_ticks(p.pos_right_mm);
        robot_step(&r, &in, &out);
        plant_run_10ms(&p, &out);
    }
    assert_int_equal(r.tasks_done, 1);
    assert_near(p.x_mm, 200.0f, 2.0f);
    assert_near(p.theta_rad / DEG_F, 0.0f, 0.5f);
    for (uint32_t end = now + 5000; now <= end; now += 10)
        step(&r, &p, now, NULL, &out);
    assert_int_equal(r.mode.lf.behaviour, BEHAV_WANDER);
    assert_near(p.theta_rad / DEG_F, 20.0f, 2.0f);
}

static void test_centralized_leader_commands_its_follower(void **state)
{
    (void)state;
    robot_t lead, fol;
    plant_t pl = {0}, pf = {0};
    robot_output_t ol, of;
    robot_cfg_t cl = lf_cfg(ROBOT_LF_LEADER, 0, 0), cf = lf_cfg(ROBOT_LF_FOLLOWER, 300.0f, 1.5f * PI_F);
    /* GIVEN the centralized mode: robot 1 keeps robot 2's law (eq 3, 300 mm, 270 deg), robot 2 drives
     * the commands it is sent; robot 2 starts 100 mm behind its slot; robot 1 hears robot 2's state
     * every 100 ms, and each of robot 1's KIND_COMMANDs reaches robot 2 in the next step */
    cl.modes.lf.self_id = 1;
    cl.modes.lf.centralized = 1;
    cl.modes.lf.n_central = 1;
    cl.modes.lf.central[0] = (robot_lf_law_t){ 2, ROBOT_LF_LAW_EQ3, 1, 0, 300.0f, 1.5f * PI_F, 0.0f };
    cf.modes.lf.self_id = 2;
    cf.modes.lf.centralized = 1;
    pf.x_mm = -100.0f - H_MM;
    pf.y_mm = -300.0f;
    assert_int_equal(robot_init(&lead, &cl, 0, 0, 0, 0, 0, 0), ERR_OK);
    assert_int_equal(robot_init(&fol, &cf, pf.x_mm, pf.y_mm, 0, 0, 0, 0), ERR_OK);
    neigh_msg_t cmd = { 0 };
    int has_cmd = 0, commands = 0;
    double sum_l = 0;
    int n = 0;
    for (uint32_t t = 10; t <= 40000; t += 10) {
        neigh_msg_t heard = state_of(&fol, 2, (int16_t)(t / 100));
        step(&lead, &pl, t, t % 100 == 0 ? &heard : NULL, &ol);
        step(&fol, &pf, t, has_cmd ? &cmd : NULL, &of);
        mode_radio_t sent = MODE_RADIO_NONE;
        has_cmd = robot_mode_radio(&lead, 1, &sent) && sent.kind == NEIGH_KIND_COMMAND;
        if (has_cmd) {
            /* as robot_loop packs it: the leader's pose, the command in v, w */
            assert_int_equal(sent.peer_id, 2);
            assert_int_equal(sent.has_twist, 1);
            cmd = state_of(&lead, 1, (int16_t)t);
            cmd.kind = NEIGH_KIND_COMMAND;
            cmd.peer_id = 2;
            cmd.v_mm_s = (int16_t)lroundf(sent.v_mm_s);
            cmd.w_mrad_s = (int16_t)lroundf(1000.0f * sent.w_rad_s);
            commands++;
        }
        if (t >= 20000) {
            float x = pf.x_mm + H_MM * cosf(pf.theta_rad) - pl.x_mm, y = pf.y_mm + H_MM * sinf(pf.theta_rad) - pl.y_mm;
            sum_l += fabsf(hypotf(x, y) - 300.0f);
            n++;
        }
    }
    /* THEN a command every step once robot 2 was heard, and after 20 s robot 2 keeps 300 mm within
     * 5 mm on average (the truth) */
    print_message("centralized: %d commands, |dl| %.2f mm\n", commands, sum_l / n);
    assert_true(commands > 3980);
    assert_true(sum_l / n < 5.0);
    assert_int_equal(fol.mode.lf.behaviour, BEHAV_FORMATION);
    /* WHEN the commands stop THEN it stands still after stale_ms (1 s) */
    for (uint32_t t = 40010; t <= 41100; t += 10)
        step(&fol, &pf, t, NULL, &of);
    assert_int_equal(of.duty_left_permille, 0);
    assert_int_equal(of.duty_right_permille, 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_bad_lf_cfg_refused),
        cmocka_unit_test(test_leader_wanders),
        cmocka_unit_test(test_follower_stands_still_without_its_leader),
        cmocka_unit_test(test_follower_keeps_its_place),
        cmocka_unit_test(test_prediction_beats_the_state_as_heard),
        cmocka_unit_test(test_task_runs_before_the_mode),
        cmocka_unit_test(test_centralized_leader_commands_its_follower),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
