/* test_formation: CMocka unit tests of firmware/core/formation: the slot
 * offsets of line, column, wedge and diamond at paper 000's spacings
 * (s = 400 mm, s_c = 300 mm, docs/paper000.md A3), custom shapes and their
 * nets, and eq 9. The expected eq 9 positions were computed with a short
 * Python script in eq 9's own polar form, d = hypot(a, b),
 * beta = atan2(b, a), x_d = x_T + d*cos(theta_T + beta) (the module uses
 * the rotated offset instead, so this checks the equivalence too).
 */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <math.h>
#include <cmocka.h>

#include "assert_near.h"
#include "err.h"
#include "formation.h"

#define PI_F 3.14159265f

static const formation_cfg_t cfg000 = { FORMATION_DEFAULT_SPACING_MM,
                                        FORMATION_DEFAULT_COLUMN_SPACING_MM };

static void assert_offset(const formation_shape_t *s, uint8_t slot, int fwd_mm, int left_mm)
{
    assert_int_equal(s->offset[slot].forward_mm, fwd_mm);
    assert_int_equal(s->offset[slot].left_mm, left_mm);
}

static void test_builtin_offsets(void **state)
{
    formation_shape_t s;
    (void)state;
    /* GIVEN s = 400, s_c = 300 WHEN each built-in shape is made
     * THEN the offsets are the A3 table (slot i = robot i + 2) */
    assert_int_equal(formation_make(&s, FORMATION_LINE, &cfg000), ERR_OK);
    assert_int_equal(s.kind, FORMATION_LINE);
    assert_int_equal(s.n_slots, 4);
    assert_offset(&s, 0, 0, -400);
    assert_offset(&s, 1, 0, 400);
    assert_offset(&s, 2, 0, -800);
    assert_offset(&s, 3, 0, 800);
    assert_int_equal(formation_make(&s, FORMATION_COLUMN, &cfg000), ERR_OK);
    assert_offset(&s, 0, -300, 0);
    assert_offset(&s, 1, -600, 0);
    assert_offset(&s, 2, -900, 0);
    assert_offset(&s, 3, -1200, 0);
    assert_int_equal(formation_make(&s, FORMATION_WEDGE, &cfg000), ERR_OK);
    assert_offset(&s, 0, -400, -400);
    assert_offset(&s, 1, -400, 400);
    assert_offset(&s, 2, -800, -800);
    assert_offset(&s, 3, -800, 800);
    assert_int_equal(formation_make(&s, FORMATION_DIAMOND, &cfg000), ERR_OK);
    assert_offset(&s, 0, -400, -400);
    assert_offset(&s, 1, -400, 400);
    assert_offset(&s, 2, -800, 0);
    assert_offset(&s, 3, -400, 0);
    assert_int_equal(s.kind, FORMATION_DIAMOND);
}

static void test_builtin_nets(void **state)
{
    formation_shape_t s;
    (void)state;
    /* line 4-2-3-5 = slots 2-0-1-3 */
    assert_int_equal(formation_make(&s, FORMATION_LINE, &cfg000), ERR_OK);
    assert_int_equal(s.net[0], 0x06);
    assert_int_equal(s.net[1], 0x09);
    assert_int_equal(s.net[2], 0x01);
    assert_int_equal(s.net[3], 0x02);
    assert_int_equal(formation_acquainted(&s, 0, 2), 1);   /* robots 2 and 4 */
    assert_int_equal(formation_acquainted(&s, 2, 1), 0);   /* robots 4 and 3 */
    /* column 2-3-4-5 */
    assert_int_equal(formation_make(&s, FORMATION_COLUMN, &cfg000), ERR_OK);
    assert_int_equal(s.net[0], 0x02);
    assert_int_equal(s.net[1], 0x05);
    assert_int_equal(s.net[2], 0x0A);
    assert_int_equal(s.net[3], 0x04);
    /* wedge 2-3, 2-4, 3-5 */
    assert_int_equal(formation_make(&s, FORMATION_WEDGE, &cfg000), ERR_OK);
    assert_int_equal(formation_acquainted(&s, 0, 1), 1);
    assert_int_equal(formation_acquainted(&s, 0, 2), 1);
    assert_int_equal(formation_acquainted(&s, 1, 3), 1);
    assert_int_equal(formation_acquainted(&s, 2, 3), 0);
    assert_int_equal(formation_acquainted(&s, 0, 3), 0);
    /* diamond: every pair, nobody itself */
    assert_int_equal(formation_make(&s, FORMATION_DIAMOND, &cfg000), ERR_OK);
    assert_int_equal(s.net[0], 0x0E);
    assert_int_equal(s.net[1], 0x0D);
    assert_int_equal(s.net[2], 0x0B);
    assert_int_equal(s.net[3], 0x07);
    assert_int_equal(formation_acquainted(&s, 3, 3), 0);
    /* out of range slots are never acquainted */
    assert_int_equal(formation_acquainted(&s, 0, 4), 0);
}

static void test_bad_make(void **state)
{
    formation_shape_t s;
    formation_cfg_t bad = cfg000;
    (void)state;
    /* GIVEN kind NONE, CUSTOM or 9 THEN ERR_KIND */
    assert_int_equal(formation_make(&s, FORMATION_NONE, &cfg000), ERR_KIND);
    assert_int_equal(formation_make(&s, FORMATION_CUSTOM, &cfg000), ERR_KIND);
    assert_int_equal(formation_make(&s, 9, &cfg000), ERR_KIND);
    /* GIVEN a spacing of 0, NaN or 9 m THEN ERR_INVAL */
    bad.spacing_mm = 0.0f;
    assert_int_equal(formation_make(&s, FORMATION_LINE, &bad), ERR_INVAL);
    bad.spacing_mm = NAN;
    assert_int_equal(formation_make(&s, FORMATION_LINE, &bad), ERR_INVAL);
    bad = cfg000;
    bad.column_spacing_mm = 9000.0f;
    assert_int_equal(formation_make(&s, FORMATION_COLUMN, &bad), ERR_INVAL);
}

static void test_eq9_start_of_paper000(void **state)
{
    formation_shape_t s;
    float xd, yd;
    (void)state;
    /* GIVEN the target at its start (1200, 2880) mm heading -pi/2 (toward -y)
     * AND the line formation
     * THEN robot 2 (slot 0, d = 400, beta = -pi/2) is at (800, 2880):
     *      x = 1200 + 400*cos(-pi) = 800, y = 2880 + 400*sin(-pi) = 2880
     * AND robot 3 (slot 1, beta = +pi/2) at (1600, 2880): the even slots on
     *     the target's right (west when it heads south), as A3 says */
    assert_int_equal(formation_make(&s, FORMATION_LINE, &cfg000), ERR_OK);
    assert_int_equal(formation_desired(&s, 0, 1200.0f, 2880.0f, -PI_F / 2.0f, &xd, &yd), ERR_OK);
    assert_near(xd, 800.0f, 0.01f);
    assert_near(yd, 2880.0f, 0.01f);
    assert_int_equal(formation_desired(&s, 1, 1200.0f, 2880.0f, -PI_F / 2.0f, &xd, &yd), ERR_OK);
    assert_near(xd, 1600.0f, 0.01f);
    assert_near(yd, 2880.0f, 0.01f);
    /* AND robot 5 (slot 3, (0, +800)) at (2000, 2880) */
    assert_int_equal(formation_desired(&s, 3, 1200.0f, 2880.0f, -PI_F / 2.0f, &xd, &yd), ERR_OK);
    assert_near(xd, 2000.0f, 0.01f);
    assert_near(yd, 2880.0f, 0.01f);
}

static void test_eq9_oblique_heading(void **state)
{
    formation_shape_t s;
    float xd, yd;
    const float th = -1.2924967f;   /* atan2(-1050, 300): the last leg (150,110) -> (180,5) cm */
    (void)state;
    /* GIVEN the target at (1500, 1100) mm on that heading
     * WHEN wedge slot 2 (robot 4, a = b = -800: d = 1131.371, beta = -3pi/4)
     * THEN x_d = 1500 + 1131.371*cos(th - 3pi/4) = 511.004,
     *      y_d = 1100 + 1131.371*sin(th - 3pi/4) = 1649.442 (Python, polar form) */
    assert_int_equal(formation_make(&s, FORMATION_WEDGE, &cfg000), ERR_OK);
    assert_int_equal(formation_desired(&s, 2, 1500.0f, 1100.0f, th, &xd, &yd), ERR_OK);
    assert_near(xd, 511.004f, 0.05f);
    assert_near(yd, 1649.442f, 0.05f);
    /* AND wedge slot 1 (robot 3, (-400, +400), beta = 3pi/4): (1774.721, 1594.498) */
    assert_int_equal(formation_desired(&s, 1, 1500.0f, 1100.0f, th, &xd, &yd), ERR_OK);
    assert_near(xd, 1774.721f, 0.05f);
    assert_near(yd, 1594.498f, 0.05f);
    /* AND column slot 3 (robot 5, (-1200, 0), beta = pi): (1170.335, 2253.829) */
    assert_int_equal(formation_make(&s, FORMATION_COLUMN, &cfg000), ERR_OK);
    assert_int_equal(formation_desired(&s, 3, 1500.0f, 1100.0f, th, &xd, &yd), ERR_OK);
    assert_near(xd, 1170.335f, 0.05f);
    assert_near(yd, 2253.829f, 0.05f);
    /* GIVEN slot 4 of a 4-slot shape THEN ERR_INVAL and the outputs untouched */
    xd = yd = -1.0f;
    assert_int_equal(formation_desired(&s, 4, 1500.0f, 1100.0f, th, &xd, &yd), ERR_INVAL);
    assert_near(xd, -1.0f, 0.0f);
    assert_near(yd, -1.0f, 0.0f);
}

static void test_eq9_with_cos_sin_given(void **state)
{
    formation_shape_t s;
    float xd, yd, xc, yc;
    const float th = -1.2924967f;
    uint8_t k;
    (void)state;
    /* GIVEN the oblique case above (wedge slot 2 at (511.004, 1649.442))
     * WHEN eq 9 is given cos(th) = 0.2747211, sin(th) = -0.9615239 instead of th
     * THEN the same slot, and for every slot of every shape the same floats as
     * formation_desired() bit for bit (coord_step computes them once a step) */
    assert_int_equal(formation_make(&s, FORMATION_WEDGE, &cfg000), ERR_OK);
    assert_near(cosf(th), 0.2747211f, 1e-6f);
    assert_near(sinf(th), -0.9615239f, 1e-6f);
    assert_int_equal(formation_desired_cs(&s, 2, 1500.0f, 1100.0f, cosf(th), sinf(th), &xc, &yc), ERR_OK);
    assert_near(xc, 511.004f, 0.05f);
    assert_near(yc, 1649.442f, 0.05f);
    for (k = FORMATION_LINE; k <= FORMATION_DIAMOND; k++) {
        uint8_t i;
        assert_int_equal(formation_make(&s, k, &cfg000), ERR_OK);
        for (i = 0; i < s.n_slots; i++) {
            float a = -3.0f + 0.7f * (float)(i + 4u * k);
            assert_int_equal(formation_desired(&s, i, 1234.5f, -987.25f, a, &xd, &yd), ERR_OK);
            assert_int_equal(formation_desired_cs(&s, i, 1234.5f, -987.25f, cosf(a), sinf(a), &xc, &yc), ERR_OK);
            assert_true(xd == xc && yd == yc);
        }
    }
    /* GIVEN slot 4 of a 4-slot shape THEN ERR_INVAL, the outputs untouched */
    xc = -1.0f;
    assert_int_equal(formation_desired_cs(&s, 4, 0.0f, 0.0f, 1.0f, 0.0f, &xc, &yc), ERR_INVAL);
    assert_true(xc == -1.0f);
}

static void test_custom_shape(void **state)
{
    static const formation_offset_t tri[3] = { { -300, -300 }, { -300, 300 }, { -600, 0 } };
    static const uint8_t tri_net[3] = { 0x06, 0x05, 0x03 };   /* every pair */
    static const uint8_t asym[3] = { 0x02, 0x00, 0x00 };      /* 0 hears 1, 1 not 0 */
    static const uint8_t self[3] = { 0x01, 0x00, 0x00 };      /* 0 hears itself */
    static const uint8_t beyond[3] = { 0x08, 0x00, 0x00 };    /* slot 3 of 3 */
    formation_shape_t s;
    float xd, yd;
    (void)state;
    /* GIVEN three offsets and no net THEN the chain 0-1-2 */
    assert_int_equal(formation_make_custom(&s, tri, 3, NULL), ERR_OK);
    assert_int_equal(s.kind, FORMATION_CUSTOM);
    assert_int_equal(s.n_slots, 3);
    assert_int_equal(s.net[0], 0x02);
    assert_int_equal(s.net[1], 0x05);
    assert_int_equal(s.net[2], 0x02);
    assert_int_equal(s.net[3], 0x00);
    /* WHEN the target is at (1000, 1000) heading +pi/4 and slot 2 is (-600, 0)
     * THEN x_d = 1000 - 600*cos(pi/4) = 575.736, y_d likewise */
    assert_int_equal(formation_desired(&s, 2, 1000.0f, 1000.0f, PI_F / 4.0f, &xd, &yd), ERR_OK);
    assert_near(xd, 575.736f, 0.02f);
    assert_near(yd, 575.736f, 0.02f);
    /* AND slot 0 (-300, -300): d = 424.264 behind-right, beta = -3pi/4:
     * theta + beta = -pi/2 -> (1000, 575.736) */
    assert_int_equal(formation_desired(&s, 0, 1000.0f, 1000.0f, PI_F / 4.0f, &xd, &yd), ERR_OK);
    assert_near(xd, 1000.0f, 0.02f);
    assert_near(yd, 575.736f, 0.02f);
    /* GIVEN a full net THEN it is kept */
    assert_int_equal(formation_make_custom(&s, tri, 3, tri_net), ERR_OK);
    assert_int_equal(formation_acquainted(&s, 2, 0), 1);
    /* GIVEN an asymmetric net, a self loop, a slot beyond n, 0 or 9 slots THEN ERR_INVAL */
    assert_int_equal(formation_make_custom(&s, tri, 3, asym), ERR_INVAL);
    assert_int_equal(formation_make_custom(&s, tri, 3, self), ERR_INVAL);
    assert_int_equal(formation_make_custom(&s, tri, 3, beyond), ERR_INVAL);
    assert_int_equal(formation_make_custom(&s, tri, 0, NULL), ERR_INVAL);
    assert_int_equal(formation_make_custom(&s, tri, 9, NULL), ERR_INVAL);
    /* GIVEN one slot THEN it has an empty net */
    assert_int_equal(formation_make_custom(&s, tri, 1, NULL), ERR_OK);
    assert_int_equal(s.net[0], 0x00);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_builtin_offsets),
        cmocka_unit_test(test_builtin_nets),
        cmocka_unit_test(test_bad_make),
        cmocka_unit_test(test_eq9_start_of_paper000),
        cmocka_unit_test(test_eq9_oblique_heading),
        cmocka_unit_test(test_eq9_with_cos_sin_given),
        cmocka_unit_test(test_custom_shape),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
