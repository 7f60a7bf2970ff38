/* Unit tests for common/bus_filter.c (CMocka), on real sockets: the filter
 * bus_subscribe() attaches goes on every UDP socket of the process bound
 * with SO_REUSEADDR, so a socket of the test's own, bound on loopback,
 * gets it too; hand-made LCM packets sent to it show what the kernel
 * passes and what it drops. */
#include <arpa/inet.h>
#include <netinet/in.h>
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <stdio.h>
#include <string.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cmocka.h>

#include "bus_filter.h"
#include "channel.h"

static void ignore(const lcm_recv_buf_t *rb, const char *channel, void *user)
{
    (void)rb, (void)channel, (void)user;
}

/* An LCM short message: magic, sequence number, channel, NUL, payload. */
static int packet(uint8_t *buf, const char *magic, const char *channel, int payload)
{
    int n = 0;
    memcpy(buf, magic, 4);
    memset(buf + 4, 0, 4);
    n = 8;
    size_t len = strlen(channel) + 1;
    memcpy(buf + n, channel, len);
    n += (int)len;
    memset(buf + n, 0xab, (size_t)payload);
    return n + payload;
}

/* Send one packet per channel to port on loopback; return a bit per
 * channel that came through (the filter passed it). */
static unsigned through(int rx, int port, const char *magic, const char *const *channels, int n, int payload)
{
    int tx = socket(AF_INET, SOCK_DGRAM, 0);
    struct sockaddr_in to = { .sin_family = AF_INET, .sin_port = htons((uint16_t)port) };
    to.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    uint8_t buf[256];
    for (int k = 0; k < n; k++) {
        int len = packet(buf, magic, channels[k], payload);
        assert_int_equal(sendto(tx, buf, (size_t)len, 0, (struct sockaddr *)&to, sizeof to), len);
    }
    close(tx);
    usleep(20000);
    unsigned got = 0;
    for (;;) {
        char in[256];
        ssize_t r = recv(rx, in, sizeof in, MSG_DONTWAIT);
        if (r <= 0)
            break;
        for (int k = 0; k < n; k++)
            if (r > 9 && !strcmp(in + 8, channels[k]))
                got |= 1u << k;
    }
    return got;
}

static void test_filter_follows_subscriptions(void **state)
{
    (void)state;
    /* GIVEN an LCM bus and a loopback socket of ours bound with SO_REUSEADDR */
    lcm_t *lcm = lcm_create("udpm://239.255.77.13:27613?ttl=0");
    assert_non_null(lcm);
    int rx = socket(AF_INET, SOCK_DGRAM, 0), one = 1;
    setsockopt(rx, SOL_SOCKET, SO_REUSEADDR, &one, sizeof one);
    struct sockaddr_in me = { .sin_family = AF_INET, .sin_port = 0 };
    me.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    assert_int_equal(bind(rx, (struct sockaddr *)&me, sizeof me), 0);
    socklen_t ml = sizeof me;
    getsockname(rx, (struct sockaddr *)&me, &ml);
    int port = ntohs(me.sin_port);
    static const char *const ch[] = { "SIM_TICK", "SIM_TICKS", "STATUS_R12", "SIM_ACK_R01", "TASK_R07",
                                      "TASK_R08", "LCM_SELF_TEST", "STATUS_", "SIM_TIC" };
    const int n = 9;

    /* WHEN a process subscribes to SIM_TICK, STATUS_R.* and TASK_R07 */
    assert_non_null(bus_subscribe(lcm, "SIM_TICK", ignore, NULL));
    assert_non_null(bus_subscribe(lcm, "STATUS_R.*", ignore, NULL));
    assert_non_null(bus_subscribe(lcm, "TASK_R07", ignore, NULL));
    assert_true(bus_filter_active());

    /* THEN exactly those channels (and LCM's own) come through */
    unsigned got = through(rx, port, "LC02", ch, n, 40);
    print_message("      passed 0x%03x (want 0x%03x)\n", got, 0x1u | 0x4u | 0x10u | 0x40u);
    assert_int_equal(got, 0x1u | 0x4u | 0x10u | 0x40u);
    /* AND a short message too short to hold a pattern is dropped, not passed */
    assert_int_equal(through(rx, port, "LC02", ch, n, 0) & ~(0x1u | 0x4u | 0x10u | 0x40u), 0);
    /* AND every packet that is not a short message (a fragment) passes */
    assert_int_equal(through(rx, port, "LC03", ch, n, 40), (1u << n) - 1);

    /* WHEN it subscribes to more than BUS_FILTER_MAX_EXACT single names */
    char name[16];
    for (int id = 10; id < 10 + BUS_FILTER_MAX_EXACT; id++) {
        channel_robot(name, sizeof name, "TASK_", id);
        assert_non_null(bus_subscribe(lcm, name, ignore, NULL));
    }
    /* THEN they are folded into TASK_R*: TASK_R08 passes too */
    got = through(rx, port, "LC02", ch, n, 40);
    assert_int_equal(got, 0x1u | 0x4u | 0x10u | 0x20u | 0x40u);

    /* WHEN a pattern is a regular expression it cannot compile
     * THEN the filter is off: everything passes */
    assert_non_null(bus_subscribe(lcm, "SIM_(ACK|X).*", ignore, NULL));
    assert_false(bus_filter_active());
    assert_int_equal(through(rx, port, "LC02", ch, n, 40), (1u << n) - 1);
    close(rx);
    lcm_destroy(lcm);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_filter_follows_subscriptions),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
