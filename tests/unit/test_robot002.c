/* test_robot002: CMocka unit tests of firmware/core/robot002: paper 002's
 * procedure as each robot runs it on its neighbour table: parked until it
 * has heard everyone, the robot nearest its slot activated first with
 * priority 2, the next one after a fixed step with priority 3, a robot that
 * has not heard the group leader standing still, and what it broadcasts
 * (role, and priority | point | mode | phases in arg); the peers made again
 * from the table only when it changed or a peer went stale, with the same
 * results as made every step. */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <cmocka.h>
#include <string.h>

#include "err.h"
#include "robot002.h"

/* Leader 1 at the origin heading +x; followers 2 and 3, slots 400 mm behind
 * it, 300 mm to either side. Robot 2 starts 100 mm from its slot's VR, robot
 * 3 1000 mm from its. One per step, 30 s steps; S002-1's laws. */
static robot002_cfg_t cfg_for(uint8_t self_id)
{
    robot002_cfg_t c;
    memset(&c, 0, sizeof c);
    c.n = 3;
    c.self_id = self_id;
    c.leader_id = 1;
    c.group_size = 1;
    c.id[0] = 1;
    c.id[1] = 2;
    c.id[2] = 3;
    c.slot[1] = (vhrt_slot_t){ 300.0f, 400.0f };
    c.slot[2] = (vhrt_slot_t){ -300.0f, 400.0f };
    c.step_ms = 30000;
    c.settle_mm = 10.0f;
    c.stale_ms = 100;
    c.law.vhrt = (vhrt_cfg_t){ 10.0f, 1.0f, 2.0f };
    c.law.pll3 = (pll3_cfg_t){ { { 0.0f, 120.0f }, { 0.0f, 60.0f }, { 60.0f, 90.0f } }, 3.0f, 0.2f, 0.1f, 0.0f };
    c.law.radius_mm = 130.0f;
    c.law.delta1_mm = c.law.delta2_mm = 60.0f;
    return c;
}

static const vhrt_pose_t START[4] = { { 0, 0, 0 }, { 0, 0, 0 }, { -400.0f, -400.0f, 0 }, { -400.0f, 1300.0f, 0 } };

/* Peer id's broadcast heard at now_ms: pose START[id], role and arg. */
static void hear(neigh_t *nb, uint8_t id, int8_t role, int16_t arg, uint32_t now_ms)
{
    static int16_t seq;   /* test only */
    neigh_msg_t m = { .from_id = id, .kind = NEIGH_KIND_STATE, .slot = -1, .role = role, .arg = arg,
                      .seq = ++seq, .x_mm = (int16_t)START[id].x_mm, .y_mm = (int16_t)START[id].y_mm };
    assert_int_equal(neigh_update(nb, &m, now_ms), ERR_OK);
}

static void test_init_checks(void **state)
{
    robot002_t r;
    robot002_cfg_t c = cfg_for(2);
    (void)state;
    assert_int_equal(robot002_init(&r, &c, 0), ERR_OK);
    c.self_id = 9;                               /* not in the formation */
    assert_int_equal(robot002_init(&r, &c, 0), ERR_INVAL);
    c = cfg_for(2);
    c.group_size = 3;
    assert_int_equal(robot002_init(&r, &c, 0), ERR_INVAL);
    c = cfg_for(2);
    c.n = 1;
    assert_int_equal(robot002_init(&r, &c, 0), ERR_INVAL);
    c = cfg_for(2);
    c.law.radius_mm = 0.0f;                      /* the laws' own check */
    assert_int_equal(robot002_init(&r, &c, 0), ERR_INVAL);
}

static void test_procedure(void **state)
{
    robot002_cfg_t c2 = cfg_for(2), c3 = cfg_for(3);
    robot002_t r2, r3;
    neigh_t n2, n3;
    vhrt_twist_t u;
    int8_t role;
    int16_t arg;
    (void)state;
    neigh_init(&n2);
    neigh_init(&n3);
    assert_int_equal(robot002_init(&r2, &c2, 0), ERR_OK);
    assert_int_equal(robot002_init(&r3, &c3, 0), ERR_OK);
    /* GIVEN robot 2 has heard nobody THEN it stands still, parked */
    assert_int_equal(robot002_step(&r2, &n2, &START[2], 1, &u), 0);
    assert_true(u.v_mm_s == 0.0f && u.w_rad_s == 0.0f);
    /* GIVEN only the leader heard THEN still parked (robot 3 unknown) */
    hear(&n2, 1, NEIGH_ROLE_LEADER, 1, 1);
    assert_int_equal(robot002_step(&r2, &n2, &START[2], 2, &u), 0);
    /* WHEN both heard (3 parked: priority 64 + index 2) THEN robot 2, 100 mm from its
     * slot against robot 3's 1000 mm, activates with priority 2 and drives */
    hear(&n2, 3, NEIGH_ROLE_NONE, 66, 2);
    hear(&n3, 1, NEIGH_ROLE_LEADER, 1, 2);
    hear(&n3, 2, NEIGH_ROLE_NONE, 65, 2);
    assert_int_equal(robot002_step(&r2, &n2, &START[2], 3, &u), 1);
    assert_true(u.v_mm_s != 0.0f);
    assert_int_equal(robot002_step(&r3, &n3, &START[3], 3, &u), 0);
    robot002_radio(&r2, &role, &arg);
    assert_int_equal(role, NEIGH_ROLE_FOLLOWER);
    assert_int_equal(arg & 127, 2);
    assert_int_equal(arg >> 9 & 3, INIT002_VHRT);
    robot002_radio(&r3, &role, &arg);
    assert_int_equal(role, NEIGH_ROLE_NONE);
    assert_int_equal(arg & 127, 66);
    /* WHEN robot 3 hears robot 2 active at 4 ms THEN the 30 s step starts: parked at
     * 30.003 s, active with priority 3 at 30.004 s */
    hear(&n3, 2, NEIGH_ROLE_FOLLOWER, 2 | INIT002_VHRT << 9, 4);
    hear(&n3, 1, NEIGH_ROLE_LEADER, 1, 4);
    assert_int_equal(robot002_step(&r3, &n3, &START[3], 4, &u), 0);
    hear(&n3, 2, NEIGH_ROLE_FOLLOWER, 2 | INIT002_VHRT << 9, 30003);
    hear(&n3, 1, NEIGH_ROLE_LEADER, 1, 30003);
    assert_int_equal(robot002_step(&r3, &n3, &START[3], 30003, &u), 0);
    assert_int_equal(robot002_step(&r3, &n3, &START[3], 30004, &u), 1);
    robot002_radio(&r3, &role, &arg);
    assert_int_equal(role, NEIGH_ROLE_FOLLOWER);
    assert_int_equal(arg & 127, 3);
    /* WHEN the leader is no longer heard (older than stale_ms) THEN robot 3 stands still */
    assert_int_equal(robot002_step(&r3, &n3, &START[3], 30200, &u), 0);
    assert_true(u.v_mm_s == 0.0f && u.w_rad_s == 0.0f);
}

static void test_leader_broadcast(void **state)
{
    robot002_cfg_t c = cfg_for(1);
    robot002_t r;
    int8_t role;
    int16_t arg;
    (void)state;
    assert_int_equal(robot002_init(&r, &c, 0), ERR_OK);
    assert_int_equal(robot002_is_follower(&c), 0);
    robot002_radio(&r, &role, &arg);
    assert_int_equal(role, NEIGH_ROLE_LEADER);
    assert_int_equal(arg, 1);
}

#if ROBOT002_KEEP_PEERS
/* One step of a (peers kept between steps) and b (made again every step: made_nb cleared)
 * on the same table: the same command, return, peers and state; 1 if a made its peers again */
static int step_both(robot002_t *a, robot002_t *b, const neigh_t *nb, uint32_t now_ms)
{
    vhrt_twist_t ua, ub;
    uint32_t made_before = a->made_ms;
    const neigh_t *nb_before = a->made_nb;
    b->made_nb = 0;
    int ra = robot002_step(a, nb, &START[3], now_ms, &ua), rb = robot002_step(b, nb, &START[3], now_ms, &ub);
    assert_int_equal(ra, rb);
    assert_memory_equal(&ua, &ub, sizeof ua);
    assert_memory_equal(&a->heard, &b->heard, sizeof a->heard);
    assert_memory_equal(a->at, b->at, a->heard.n);
    assert_memory_equal(a->peers, b->peers, a->heard.n * sizeof a->peers[0]);
    assert_int_equal(a->n_active, b->n_active);
    assert_int_equal(a->step_start_ms, b->step_start_ms);
    assert_memory_equal(&a->ctl, &b->ctl, sizeof a->ctl);
    return a->made_ms != made_before || a->made_nb != nb_before;
}

static void test_peers_made_again_only_when_needed(void **state)
{
    robot002_cfg_t c = cfg_for(3);
    robot002_t a, b;
    neigh_t nb;
    uint32_t lcg = 12345u, t, made = 0, kept = 0;
    (void)state;
    c.step_ms = 700;                              /* several steps within the run */
    neigh_init(&nb);
    assert_int_equal(robot002_init(&a, &c, 0), ERR_OK);
    assert_int_equal(robot002_init(&b, &c, 0), ERR_OK);
    /* GIVEN the leader and robot 2 heard at 0 ms (stale_ms 100) WHEN stepped at 1..100 ms
     * THEN the peers are made once (at 1 ms) and kept; at 101 ms both are stale: made again, none heard */
    hear(&nb, 1, NEIGH_ROLE_LEADER, 1, 0);
    hear(&nb, 2, NEIGH_ROLE_NONE, 65, 0);
    assert_int_equal(step_both(&a, &b, &nb, 1), 1);
    assert_int_equal(a.heard.n, 2);
    for (t = 2; t <= 100; t++)
        assert_int_equal(step_both(&a, &b, &nb, t), 0);
    assert_int_equal(step_both(&a, &b, &nb, 101), 1);
    assert_int_equal(a.heard.n, 0);
    assert_int_equal(a.heard.leader, 0);
    /* AND a message stored makes them again at the next step */
    hear(&nb, 1, NEIGH_ROLE_LEADER, 1, 102);
    assert_int_equal(step_both(&a, &b, &nb, 102), 1);
    assert_int_equal(a.heard.n, 1);
    assert_int_equal(a.heard.leader, 1);
    /* WHEN 5000 ms of broadcasts heard at random (each peer on a tick with probability 1/8, now and then
     * silent for up to 200 ms, moving or not) THEN every step agrees with b, and most steps keep */
    for (t = 103; t < 5103; t++) {
        lcg = lcg * 1664525u + 1013904223u;
        if ((lcg >> 8) % 1000 < 30)
            t += (lcg >> 12) % 200;               /* no step, no broadcast for a while */
        if ((lcg >> 16) % 8 == 0)
            hear(&nb, 1, NEIGH_ROLE_LEADER, 1, t);
        if ((lcg >> 20) % 8 == 0)
            hear(&nb, 2, (lcg >> 24) % 2 ? NEIGH_ROLE_FOLLOWER : NEIGH_ROLE_NONE,
                 (int16_t)(2 | INIT002_VHRT << 9), t);
        if (step_both(&a, &b, &nb, t))
            made++;
        else
            kept++;
    }
    assert_true(made > 100);
    assert_true(kept > 2 * made);
}
#else
static void test_peers_made_again_only_when_needed(void **state)
{
    (void)state;
    skip();   /* a build that makes them every step (ROBOT002_KEEP_PEERS 0) */
}
#endif

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_init_checks),
        cmocka_unit_test(test_procedure),
        cmocka_unit_test(test_leader_broadcast),
        cmocka_unit_test(test_peers_made_again_only_when_needed),
    };
    return cmocka_run_group_tests(tests, 0, 0);
}
