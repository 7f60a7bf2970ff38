/* test_bus_auth: the trailer, the MAC against the Python side's, and the
 * receiver's checks (unsigned, bad signature, replay, owner). */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>
#include <cmocka.h>

#include "bus_auth.h"

static uint8_t key[BUS_AUTH_KEY_LEN];

static int sign(const char *channel, const char *sender, uint64_t seq, const char *payload, uint8_t *out)
{
    size_t n = strlen(payload);
    memcpy(out, payload, n);
    bus_auth_trailer(key, 42, channel, sender, seq, payload, n, out + n);
    return (int)(n + BUS_AUTH_TRAILER_LEN);
}

static void test_trailer_matches_python(void **state)
{
    (void)state;
    /* GIVEN key 00 01 .. 1f, run 42 (the value tools/launch/busauth.py gives for the same inputs:
     * busauth.trailer(bytes(range(32)), 42, 'SIM_TICK', 'ARENA', 7, b'hello')[-16:].hex()) */
    static const char want[] = "b44c28859c1fa7a08cc796f17bfa5892";
    uint8_t m[64];
    int n = sign("SIM_TICK", "ARENA", 7, "hello", m);
    char hex[33];
    for (int i = 0; i < 16; i++)
        snprintf(hex + 2 * i, 3, "%02x", m[n - 16 + i]);
    assert_int_equal(n, 5 + 40);
    assert_memory_equal(m + 5, "FTS1ARENA\0\0\0\0\0\0\0", 16);
    assert_string_equal(hex, want);
}

static void test_open(void **state)
{
    (void)state;
    uint8_t m[64];
    bus_auth_msg_t msg;
    int n = sign("STATUS_R01", "R01-R03", 9, "payload", m);
    /* a signed message opens: payload length, sender, seq */
    assert_int_equal(bus_auth_open(key, 42, "STATUS_R01", m, (size_t)n, &msg), BUS_AUTH_OK);
    assert_int_equal(msg.payload_len, 7);
    assert_string_equal(msg.sender, "R01-R03");
    assert_int_equal(msg.seq, 9);
    /* another channel, another run id, a changed byte: bad signature */
    assert_int_equal(bus_auth_open(key, 42, "STATUS_R02", m, (size_t)n, &msg), BUS_AUTH_BAD_MAC);
    assert_int_equal(bus_auth_open(key, 43, "STATUS_R01", m, (size_t)n, &msg), BUS_AUTH_BAD_MAC);
    m[2] ^= 1;
    assert_int_equal(bus_auth_open(key, 42, "STATUS_R01", m, (size_t)n, &msg), BUS_AUTH_BAD_MAC);
    m[2] ^= 1;
    m[n - 20] ^= 1;   /* the seq */
    assert_int_equal(bus_auth_open(key, 42, "STATUS_R01", m, (size_t)n, &msg), BUS_AUTH_BAD_MAC);
    m[n - 20] ^= 1;
    /* a truncated one, and one without the magic: unsigned */
    assert_int_equal(bus_auth_open(key, 42, "STATUS_R01", m, 39, &msg), BUS_AUTH_UNSIGNED);
    assert_int_equal(bus_auth_open(key, 42, "STATUS_R01", "plain LCM bytes, no trailer at all here!", 40, &msg),
                     BUS_AUTH_UNSIGNED);
}

static void test_accept(void **state)
{
    (void)state;
    uint8_t m[64];
    char why[160];
    bus_auth_msg_t msg;
    bus_auth_setup(key, 42, "CC", "R01-R02=1,2;R03=3");
    int n = sign("STATUS_R02", "R01-R02", 5, "status", m);
    assert_int_equal(bus_auth_accept("STATUS_R02", m, (size_t)n, 1, &msg, why, sizeof why), BUS_AUTH_OK);
    /* the same receive buffer for a second subscription: taken again */
    assert_int_equal(bus_auth_accept("STATUS_R02", m, (size_t)n, 1, &msg, why, sizeof why), BUS_AUTH_OK);
    /* the same bytes received again: a replay */
    assert_int_equal(bus_auth_accept("STATUS_R02", m, (size_t)n, 2, &msg, why, sizeof why), BUS_AUTH_REPLAYED);
    assert_string_equal(why, "seq 5 from R01-R02, last taken 5");
    /* robot 3's status from the process hosting 1 and 2: not the owner */
    n = sign("STATUS_R03", "R01-R02", 6, "status", m);
    assert_int_equal(bus_auth_accept("STATUS_R03", m, (size_t)n, 3, &msg, why, sizeof why), BUS_AUTH_NOT_OWNER);
    assert_string_equal(why, "from R01-R02, which does not own STATUS_R03");
    n = sign("STATUS_R03", "R03", 1, "status", m);
    assert_int_equal(bus_auth_accept("STATUS_R03", m, (size_t)n, 4, &msg, why, sizeof why), BUS_AUTH_OK);
    /* unsigned */
    assert_int_equal(bus_auth_accept("SIM_TICK", "tick", 4, 5, &msg, why, sizeof why), BUS_AUTH_UNSIGNED);
    /* no key: everything, as it is */
    bus_auth_setup(NULL, 42, "CC", NULL);
    assert_int_equal(bus_auth_accept("SIM_TICK", "tick", 4, 6, &msg, why, sizeof why), BUS_AUTH_OK);
    assert_int_equal(msg.payload_len, 4);
}

static void test_owners(void **state)
{
    (void)state;
    bus_auth_setup(key, 1, "X", NULL);   /* owners by name */
    assert_true(bus_auth_owner_ok("SIM_TICK", "ARENA"));
    assert_false(bus_auth_owner_ok("SIM_TICK", "CC"));
    assert_false(bus_auth_owner_ok("SIM_TICK", "CTL_VIEWER"));
    assert_true(bus_auth_owner_ok("SIM_CONTROL", "CTL_VIEWER"));
    assert_false(bus_auth_owner_ok("SIM_CONTROL", "R01"));
    assert_true(bus_auth_owner_ok("SIM_ACK_CC", "CC"));
    assert_false(bus_auth_owner_ok("SIM_ACK_CC", "R01-R03"));
    assert_true(bus_auth_owner_ok("SIM_ACK_R01-R03", "R01-R03"));
    assert_true(bus_auth_owner_ok("STATUS_R02", "R01-R03"));
    assert_false(bus_auth_owner_ok("STATUS_R04", "R01-R03"));
    assert_true(bus_auth_owner_ok("RADIO_R200", "R200"));
    assert_false(bus_auth_owner_ok("RADIO_R256", "R256"));
    assert_false(bus_auth_owner_ok("STATUS_RX", "RX"));
    assert_true(bus_auth_owner_ok("TASK_R01", "CC"));
    assert_false(bus_auth_owner_ok("TASK_R01", "CTL_VIEWER"));
    assert_true(bus_auth_owner_ok("FORMATION_CMD", "CTL_FCMD"));
    assert_false(bus_auth_owner_ok("TASK_REQUEST", "CC"));
    assert_true(bus_auth_owner_ok("CAMERA_POSES", "TRACKER"));
}

int main(void)
{
    for (int i = 0; i < BUS_AUTH_KEY_LEN; i++)
        key[i] = (uint8_t)i;
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_trailer_matches_python),
        cmocka_unit_test(test_open),
        cmocka_unit_test(test_accept),
        cmocka_unit_test(test_owners),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
