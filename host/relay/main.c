/* relay: the host build of the ESP8266 relay (firmware/relay/relay.h), one
 * robot's UART to the run's MQTT broker and back, as the ESP8266 does it
 * for a Spark V: the relay core unchanged, its network HAL on libmosquitto,
 * its UART a serial device (the pty of build/bin/avr-robot --uart-pty, or a
 * USB-serial adapter on a real robot's UART), its motor-enable line the
 * FIFO of avr-robot --motor-line.
 *
 * It connects with the robot's own credentials (--cred FILE: the user name
 * on the first line, the password on the second; never on the command
 * line), subscribes to the robot's down topics, and reconnects every
 * 200 ms while the broker is away, saying on stderr (even with --quiet)
 * when it lost the broker and how long the gap was when it is back. QoS 0 both ways (docs/mqtt.md).
 *
 * Exit status: 0 on SIGINT / SIGTERM or when the UART hangs up, 2 bad
 * arguments, 3 the device, the FIFO or the broker refused (a refused login
 * is not retried).
 */
#include <errno.h>
#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

#include "channel.h"
#include "cli.h"
#include "mqtt_link.h"
#include "relay.h"
#include "serial_line.h"

static const char USAGE[] =
    "usage: relay --id N --device PATH --root ftb/<run> --cred FILE [--host H] [--port P]\n"
    "             [--motor-line FIFO] [--quiet]\n"
    "The ESP8266 relay's host build: robot N's UART (PATH, 38400 8N1 raw) <-> the MQTT broker.\n"
    "Up: its STATUS and broadcast frames on <root>/Rnn/status and /radio, a heartbeat on\n"
    "/heartbeat every 500 ms; down: <root>/Rnn/task, /pose_fix, /peers, /formation, one frame\n"
    "each, to the UART with 10 ms of quiet after each. 0.5 s without a message from the command\n"
    "side cuts the motor-enable line (the wheels stop within 1 s of the last one).\n"
    "  --id N          the robot (1..99)\n"
    "  --device PATH   its UART (a pty of avr-robot --uart-pty, /dev/ttyUSB0)\n"
    "  --root R        the run's topic root, ftb/<run id in hex>\n"
    MQTT_OPTS_USAGE
    "  --motor-line F  the motor-enable line (avr-robot --motor-line FIFO): '1' / '0' written\n"
    "  --quiet         no line per connection, no totals at the end\n"
    "Exit status: 0 on SIGINT/SIGTERM or a hang-up of the device, 2 bad arguments, 3 device,\n"
    "FIFO or broker refused the login.\n";

static struct {
    relay_t relay;
    relay_hal_t hal;
    mqtt_link_t link;
    int uart, line;
    double start_s;
    char name[16];
} H;

static volatile sig_atomic_t stop;
static void on_signal(int sig) { (void)sig; stop = 1; }

static uint32_t now_ms(void) { return (uint32_t)((mqtt_wall_s() - H.start_s) * 1000.0); }

/* ---- the network HAL and the UART ---- */
static int hal_publish(void *ctx, const char *topic, const uint8_t *data, uint16_t len)
{
    (void)ctx;
    return mqtt_link_publish(&H.link, topic, data, len);
}

static uint16_t hal_uart_write(void *ctx, const uint8_t *data, uint16_t len)
{
    (void)ctx;
    ssize_t w = write(H.uart, data, len);
    return w < 0 ? 0 : (uint16_t)w;
}

static void hal_motor_enable(void *ctx, uint8_t on)
{
    (void)ctx;
    if (H.line >= 0 && write(H.line, on ? "1" : "0", 1) != 1)
        fprintf(stderr, "%s: motor line: %s\n", H.name, strerror(errno));
    if (H.start_s > 0 && (on || H.relay.heard))   /* even with --quiet: the safety rule acted */
        fprintf(stderr, "%s: motor line %s at %.2f s%s\n", H.name, on ? "up" : "cut", mqtt_wall_s() - H.start_s,
                on ? "" : " (nothing from the command side for 0.5 s)");
}

/* ---- the broker ---- */
static void on_up(void *u)
{
    char topic[RELAY_TOPIC_LEN];
    (void)u;
    for (uint8_t i = 0; relay_sub_topic(&H.relay, i, topic); i++)
        mosquitto_subscribe(H.link.m, NULL, topic, 0);
    relay_connected(&H.relay, 1, now_ms());
}

static void on_down(void *u)
{
    (void)u;
    relay_connected(&H.relay, 0, now_ms());
}

static void on_message(struct mosquitto *m, void *u, const struct mosquitto_message *msg)
{
    (void)m; (void)u;
    relay_message(&H.relay, msg->topic, msg->payload, msg->payloadlen < 0 ? 0 : (uint32_t)msg->payloadlen,
                  now_ms());
}

static int bad_usage(const char *what)
{
    return cli_refuse("relay", USAGE, what);
}

int main(int argc, char **argv)
{
    const char *device = NULL, *root = NULL, *line = NULL;
    mqtt_opts_t mo = MQTT_OPTS_DEFAULT;
    int id = 0, quiet = 0;
    const cli_opt_t opts[] = {
        { .name = "--quiet", .flag = &quiet }, MQTT_OPT_ROWS(&mo), { .name = "--id", .num = &id, .lo = 1, .hi = 99 },
        { .name = "--device", .str = &device }, { .name = "--root", .str = &root },
        { .name = "--motor-line", .str = &line }, { .name = NULL } };
    int parsed = cli_options(argc, argv, "relay", USAGE, opts);
    if (parsed >= 0)
        return parsed;
    if (!id || !device || !root || !mo.cred)
        return bad_usage("--id, --device, --root and --cred are required");
    snprintf(H.name, sizeof H.name, "relay ");
    channel_robot(H.name + 6, sizeof H.name - 6, "", id);   /* its login: Rnn */
    H.line = -1;
    if (line && (H.line = open(line, O_WRONLY | O_NONBLOCK)) < 0) {
        fprintf(stderr, "%s: --motor-line %s: %s\n", H.name, line, strerror(errno));
        return 3;
    }
    if ((H.uart = serial_line_open(H.name, device, RELAY_UART_BAUD)) < 0)
        return 3;
    H.hal = (relay_hal_t){ hal_publish, hal_uart_write, hal_motor_enable, NULL };
    if (relay_init(&H.relay, &H.hal, (uint8_t)id, root) != 0)
        return bad_usage("--root: ftb/<run>, 1..48 characters");
    H.start_s = mqtt_wall_s();
    signal(SIGINT, on_signal);
    signal(SIGTERM, on_signal);
    signal(SIGPIPE, SIG_IGN);
    int rc = mqtt_link_open(&H.link, H.name, H.name + 6, &mo, quiet, on_message, on_up, on_down, NULL);
    if (rc)
        return rc;
    while (!stop && !H.link.refused) {
        struct pollfd p = { H.uart, POLLIN, 0 };
        if (poll(&p, 1, 2) < 0 && errno != EINTR)
            break;
        if (p.revents & (POLLIN | POLLHUP)) {
            uint8_t buf[512];
            ssize_t n = read(H.uart, buf, sizeof buf);
            if (n > 0) {
                relay_uart_rx(&H.relay, buf, (uint16_t)n, now_ms());
            } else if (n == 0 || (n < 0 && errno == EIO)) {
                if (!quiet)
                    fprintf(stderr, "%s: %s hung up\n", H.name, device);
                break;
            }
        }
        mqtt_link_step(&H.link);
        relay_poll(&H.relay, now_ms());
    }
    rc = H.link.refused ? 3 : 0;
    const relay_counts_t *c = &H.relay.n;
    if (!quiet)
        fprintf(stderr, "%s: %lu frames up, %lu down, %lu bad from the UART, %lu bad from the broker, "
                "%lu dropped on a full queue, %lu stale, %lu heartbeats, motor line cut %lu times\n", H.name,
                (unsigned long)c->up, (unsigned long)c->down, (unsigned long)c->bad_up, (unsigned long)c->bad_down,
                (unsigned long)c->full, (unsigned long)c->stale, (unsigned long)c->heartbeats,
                (unsigned long)c->silences);
    mqtt_link_close(&H.link);
    return rc;
}
