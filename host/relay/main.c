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
#include <termios.h>
#include <time.h>
#include <unistd.h>

#include <mosquitto.h>

#include "relay.h"

static const char USAGE[] =
    "usage: relay --id N --device PATH --root ftb/<run> --cred FILE [--host H] [--port P]\n"
    "             [--motor-line FIFO] [--quiet]\n"
    "The ESP8266 relay's host build: robot N's UART (PATH, 38400 8N1 raw) <-> the MQTT broker.\n"
    "Up: its STATUS and broadcast frames on <root>/Rnn/status and /radio, a heartbeat on\n"
    "/heartbeat every 500 ms; down: <root>/Rnn/task, /pose_fix, /peers, /formation, one frame\n"
    "each, to the UART with 10 ms of quiet after each. 0.5 s without a message from the command\n"
    "side cuts the motor-enable line (the wheels stop within 1 s of the last one).\n"
    "  --id N            the robot (1..99)\n"
    "  --device PATH     its UART (a pty of avr-robot --uart-pty, /dev/ttyUSB0)\n"
    "  --root R          the run's topic root, ftb/<run id in hex>\n"
    "  --cred FILE       user name (line 1) and password (line 2) for the broker\n"
    "  --host H          the broker (default 127.0.0.1)\n"
    "  --port P          its port (default 1883)\n"
    "  --motor-line FIFO the motor-enable line (avr-robot --motor-line): '1' / '0' written\n"
    "  --quiet           no line per connection, no totals at the end\n"
    "Exit status: 0 on SIGINT/SIGTERM or a hang-up of the device, 2 bad arguments, 3 device,\n"
    "FIFO or broker refused the login.\n";

static struct {
    relay_t relay;
    relay_hal_t hal;
    struct mosquitto *m;
    int uart, line, quiet, refused;
    double lost_s;          /* wall time the broker was lost, 0 while connected */
    double start_s;
    char name[8];
} H;

static volatile sig_atomic_t stop;
static void on_signal(int sig) { (void)sig; stop = 1; }

static double wall_s(void)
{
    struct timespec t;
    clock_gettime(CLOCK_MONOTONIC, &t);
    return t.tv_sec + t.tv_nsec * 1e-9;
}
static uint32_t now_ms(void) { return (uint32_t)((wall_s() - H.start_s) * 1000.0); }

/* ---- the network HAL and the UART ---- */
static int hal_publish(void *ctx, const char *topic, const uint8_t *data, uint16_t len)
{
    (void)ctx;
    return mosquitto_publish(H.m, NULL, topic, len, data, 0, false) == MOSQ_ERR_SUCCESS ? 0 : -1;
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
    if (H.line >= 0 && write(H.line, on ? "1" : "0", 1) != 1 && !H.quiet)
        fprintf(stderr, "relay %s: motor line: %s\n", H.name, strerror(errno));
    if (H.start_s > 0 && (on || H.relay.heard))   /* even with --quiet: the safety rule acted */
        fprintf(stderr, "relay %s: motor line %s at %.2f s%s\n", H.name, on ? "up" : "cut", wall_s() - H.start_s,
                on ? "" : " (nothing from the command side for 0.5 s)");
}

/* ---- libmosquitto's callbacks ---- */
static void on_connect(struct mosquitto *m, void *u, int rc)
{
    (void)u;
    if (rc != 0) {
        fprintf(stderr, "relay %s: the broker refused the login: %s\n", H.name, mosquitto_connack_string(rc));
        H.refused = 1;
        return;
    }
    char topic[RELAY_TOPIC_LEN];
    for (uint8_t i = 0; relay_sub_topic(&H.relay, i, topic); i++)
        mosquitto_subscribe(m, NULL, topic, 0);
    if (H.lost_s > 0)   /* the gap is said even with --quiet: the run's record shows it */
        fprintf(stderr, "relay %s: reconnected to the broker after a gap of %.2f s\n", H.name, wall_s() - H.lost_s);
    else if (!H.quiet)
        fprintf(stderr, "relay %s: connected to the broker\n", H.name);
    H.lost_s = 0;
    relay_connected(&H.relay, 1, now_ms());
}

static void on_disconnect(struct mosquitto *m, void *u, int rc)
{
    (void)m; (void)u;
    relay_connected(&H.relay, 0, now_ms());
    if (!stop && H.lost_s == 0) {
        H.lost_s = wall_s();
        fprintf(stderr, "relay %s: lost the broker at %.2f s (%s)\n", H.name, H.lost_s - H.start_s,
                mosquitto_strerror(rc));
    }
}

static void on_message(struct mosquitto *m, void *u, const struct mosquitto_message *msg)
{
    (void)m; (void)u;
    relay_message(&H.relay, msg->topic, msg->payload, msg->payloadlen < 0 ? 0 : (uint32_t)msg->payloadlen,
                  now_ms());
}

static int open_device(const char *path)
{
    struct termios tio;
    int fd = open(path, O_RDWR | O_NOCTTY | O_NONBLOCK);
    if (fd < 0 || tcgetattr(fd, &tio) != 0) {
        fprintf(stderr, "relay %s: --device %s: %s\n", H.name, path, strerror(errno));
        return -1;
    }
    cfmakeraw(&tio);
    tio.c_cflag |= CLOCAL | CREAD;
    cfsetispeed(&tio, B38400);
    cfsetospeed(&tio, B38400);
    if (tcsetattr(fd, TCSANOW, &tio) != 0) {
        fprintf(stderr, "relay %s: --device %s: cannot set 38400 8N1 raw: %s\n", H.name, path, strerror(errno));
        return -1;
    }
    return fd;
}

static int read_cred(const char *path, char *user, char *pass, size_t cap)
{
    FILE *f = fopen(path, "r");
    int ok = f && fgets(user, (int)cap, f) && fgets(pass, (int)cap, f);
    if (f)
        fclose(f);
    if (!ok)
        return -1;
    user[strcspn(user, "\r\n")] = 0;
    pass[strcspn(pass, "\r\n")] = 0;
    return user[0] ? 0 : -1;
}

static int bad_usage(const char *what)
{
    fprintf(stderr, "relay: %s\n%.*s(relay --help for more)\n", what, (int)(strchr(USAGE, '\n') - USAGE + 1), USAGE);
    return 2;
}

int main(int argc, char **argv)
{
    const char *device = NULL, *root = NULL, *cred = NULL, *host = "127.0.0.1", *line = NULL;
    int id = 0, port = 1883;
    for (int i = 1; i < argc; i++) {
        const char *a = argv[i], *v = i + 1 < argc ? argv[i + 1] : NULL;
        if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0) {
            fputs(USAGE, stdout);
            return 0;
        } else if (strcmp(a, "--quiet") == 0) {
            H.quiet = 1;
        } else if (!v) {
            return bad_usage("an option without its value, or an unknown option");
        } else if (strcmp(a, "--id") == 0) {
            id = atoi(v), i++;
        } else if (strcmp(a, "--device") == 0) {
            device = v, i++;
        } else if (strcmp(a, "--root") == 0) {
            root = v, i++;
        } else if (strcmp(a, "--cred") == 0) {
            cred = v, i++;
        } else if (strcmp(a, "--host") == 0) {
            host = v, i++;
        } else if (strcmp(a, "--port") == 0) {
            port = atoi(v), i++;
        } else if (strcmp(a, "--motor-line") == 0) {
            line = v, i++;
        } else {
            return bad_usage("unknown option");
        }
    }
    if (!device || !root || !cred)
        return bad_usage("--id, --device, --root and --cred are required");
    if (id < 1 || id > 99 || port < 1 || port > 65535)
        return bad_usage("--id 1..99, --port 1..65535");
    snprintf(H.name, sizeof H.name, "R%02d", id);
    char user[128], pass[128];
    if (read_cred(cred, user, pass, sizeof user)) {
        fprintf(stderr, "relay %s: --cred %s: cannot read a user name and a password\n", H.name, cred);
        return 2;
    }
    H.line = -1;
    if (line && (H.line = open(line, O_WRONLY | O_NONBLOCK)) < 0) {
        fprintf(stderr, "relay %s: --motor-line %s: %s\n", H.name, line, strerror(errno));
        return 3;
    }
    if ((H.uart = open_device(device)) < 0)
        return 3;
    H.hal = (relay_hal_t){ hal_publish, hal_uart_write, hal_motor_enable, NULL };
    if (relay_init(&H.relay, &H.hal, (uint8_t)id, root) != 0)
        return bad_usage("--root: ftb/<run>, 1..48 characters");
    H.start_s = wall_s();
    mosquitto_lib_init();
    H.m = mosquitto_new(H.name, true, NULL);
    if (!H.m) {
        fprintf(stderr, "relay %s: mosquitto_new: %s\n", H.name, strerror(errno));
        return 3;
    }
    mosquitto_username_pw_set(H.m, user, pass);
    mosquitto_connect_callback_set(H.m, on_connect);
    mosquitto_disconnect_callback_set(H.m, on_disconnect);
    mosquitto_message_callback_set(H.m, on_message);
    signal(SIGINT, on_signal);
    signal(SIGTERM, on_signal);
    signal(SIGPIPE, SIG_IGN);
    int connected = mosquitto_connect(H.m, host, port, 5) == MOSQ_ERR_SUCCESS, rc = 0;
    if (!connected) {
        H.lost_s = wall_s();
        if (!H.quiet)
            fprintf(stderr, "relay %s: no broker at %s:%d yet; retrying every 200 ms\n", H.name, host, port);
    }
    double retry_s = 0;
    while (!stop && !H.refused) {
        struct pollfd p = { H.uart, POLLIN, 0 };
        if (poll(&p, 1, 2) < 0 && errno != EINTR)
            break;
        if (p.revents & (POLLIN | POLLHUP)) {
            uint8_t buf[512];
            ssize_t n = read(H.uart, buf, sizeof buf);
            if (n > 0)
                relay_uart_rx(&H.relay, buf, (uint16_t)n, now_ms());
            else if (n == 0 || (n < 0 && errno == EIO)) {
                if (!H.quiet)
                    fprintf(stderr, "relay %s: %s hung up\n", H.name, device);
                break;
            }
        }
        if (connected) {
            int lr = mosquitto_loop(H.m, 0, 1);
            if (lr != MOSQ_ERR_SUCCESS) {
                connected = 0;
                if (H.lost_s == 0)
                    on_disconnect(H.m, NULL, lr);
            }
        } else if (wall_s() >= retry_s) {
            retry_s = wall_s() + 0.2;
            connected = mosquitto_reconnect(H.m) == MOSQ_ERR_SUCCESS;
        }
        relay_poll(&H.relay, now_ms());
    }
    stop = 1;   /* our own disconnect below is no loss of the broker */
    if (H.refused)
        rc = 3;
    const relay_counts_t *c = &H.relay.n;
    if (!H.quiet)
        fprintf(stderr, "relay %s: %lu frames up, %lu down, %lu bad from the UART, %lu bad from the broker, "
                "%lu dropped on a full queue, %lu stale, %lu heartbeats, motor line cut %lu times\n", H.name,
                (unsigned long)c->up, (unsigned long)c->down, (unsigned long)c->bad_up, (unsigned long)c->bad_down,
                (unsigned long)c->full, (unsigned long)c->stale, (unsigned long)c->heartbeats,
                (unsigned long)c->silences);
    mosquitto_disconnect(H.m);
    mosquitto_destroy(H.m);
    mosquitto_lib_cleanup();
    return rc;
}
