/* serial-bridge: real robots on the bus. The AVR frame protocol
 * (proto/avr_frame.h) on a serial line or in UDP datagrams,
 * turned into the robots' LCM channels and back.
 *
 *   --device PATH --baud B --id N   one robot on a cable (a USB-serial
 *       adapter, a radio modem, or the pty of build/bin/avr-robot
 *       --uart-pty): its STATUS and state-broadcast frames are published on
 *       STATUS_Rnn / RADIO_Rnn; TASK_Rnn, POSE_FIX_Rnn, FORMATION_CMD and
 *       the other robots' RADIO_Rmm go down the line as frames.
 *   --udp PORT --robot ID=ADDR[:PORT] ...   robots on Wi-Fi (an ESP8266
 *       as the robot's modem, docs/hardware.md): each datagram is one
 *       frame, the same bytes as on a cable. The socket is bound to
 *       127.0.0.1 unless --bind names another address (the Wi-Fi one for
 *       real robots). A datagram is taken only for a robot given with
 *       --robot, and only from that robot's address (and port, if given):
 *       its statuses' robot_id (from_id of its broadcasts) must be that
 *       robot, so the first host to claim an id cannot take it over. It is
 *       sent its frames at the address it last spoke from.
 *
 * What the bridge publishes is signed for the robots behind it
 * (bus_auth.h): robot nn's STATUS_Rnn and RADIO_Rnn as Rnn.
 *
 * Pacing (both ways of the robot's UART): one frame at a time down to a
 * robot, and then one robot tick (10 ms) of quiet before the next, so the
 * firmware, which holds one received frame until its next tick, takes
 * each (hal_avr.c). Frames that find a robot's queue full are dropped and
 * counted; the command center resends what a status still asks for.
 * The bridge runs on the wall clock: it is the hardware side, not a
 * lockstep participant.
 *
 * Exit status: 0 on SIGINT / SIGTERM or when the device hangs up (the
 * other end of a pty closed, an adapter unplugged), 2 bad arguments, 3
 * device, socket or LCM error.
 */
#include <errno.h>
#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/socket.h>
#include <unistd.h>

#include <lcm/lcm.h>

#include "avr_frame.h"
#include "bus.h"
#include "bus_auth.h"
#include "bus_filter.h"
#include "channel.h"
#include "cli.h"
#include "radio_table.h"   /* hal_channel_t: the frame channel numbers */
#include "radio_channel.h"
#include "serial_line.h"

#define MAX_ID 255
#define QUEUE 16              /* frames waiting per robot */
#define QUIET_MS 10           /* after a frame: one robot tick */

static const char USAGE[] =
    "usage: serial-bridge (--device PATH --baud B --id N | --udp PORT [--bind ADDR] --robot ID=ADDR[:PORT]...)\n"
    "                     [--lcm URL] [--quiet]\n"
    "Real robots on the bus: the AVR frame protocol (avr_frame.h) on a serial line or in UDP\n"
    "datagrams <-> STATUS_Rnn, RADIO_Rnn (from the robot) and TASK_Rnn, POSE_FIX_Rnn, RADIO_Rmm\n"
    "(to it). One frame at a time to a robot, 10 ms of quiet after each.\n"
    "  --device PATH   serial device (/dev/ttyUSB0, a pty), 8N1 raw\n"
    "  --baud B        its speed: 9600, 19200, 38400 (the firmware's), 57600, 115200\n"
    "  --id N          the robot on that line (1..255)\n"
    "  --udp PORT      instead: listen for robots' datagrams on UDP PORT\n"
    "  --bind ADDR     the address to listen on (default 127.0.0.1: this host only)\n"
    "  --robot ID=ADDR[:PORT]  robot ID speaks from ADDR (and PORT): datagrams for it from\n"
    "                  anywhere else are refused; repeat for each robot (at least one)\n"
    "  --lcm URL       LCM provider URL (default: LCM_DEFAULT_URL, else LCM's default)\n"
    "  --quiet         no line per robot heard first, no totals at the end\n"
    "Exit status: 0 on SIGINT/SIGTERM or a hang-up of the device, 2 bad arguments, 3 device,\n"
    "socket or LCM error.\n";

typedef struct {
    uint8_t frame[QUEUE][AVR_FRAME_MAX_PAYLOAD + AVR_FRAME_OVERHEAD];
    uint16_t len[QUEUE];
    int head, count;
    double next_s;                 /* no frame before this wall time */
    int known;                     /* UDP: we heard it (addr is valid) */
    struct sockaddr_in addr;
    int allowed;                   /* UDP: given with --robot */
    struct in_addr allow_addr;     /* its address */
    uint16_t allow_port;           /* and port (network order), 0: any */
    avr_frame_parser_t parser;     /* its bytes (serial: the line) */
    long up, down, dropped;        /* frames to the bus, to the robot, lost on a full queue */
} link_t;

static struct {
    lcm_t *lcm;
    int fd;                        /* the device or the UDP socket */
    int udp, id, baud, quiet;
    link_t r[MAX_ID + 1];
    long bad;                      /* frames with a bad checksum, unknown channel or robot */
    long refused;                  /* datagrams for a robot from an address not its own */
} B;

static volatile sig_atomic_t stop;
static void on_signal(int sig) { (void)sig; stop = 1; }

static void enqueue(int id, hal_channel_t ch, const uint8_t *data, int len)
{
    link_t *r = &B.r[id];
    if (len > AVR_FRAME_MAX_PAYLOAD || r->count == QUEUE) {
        r->dropped++;
        return;
    }
    int slot = (r->head + r->count++) % QUEUE;
    r->len[slot] = avr_frame_encode((uint8_t)ch, data, (uint8_t)len, r->frame[slot]);
}

/* from the bus: TASK_Rnn, POSE_FIX_Rnn for robot nn; RADIO_Rmm for every
 * other robot; FORMATION_CMD for every robot */
static void on_lcm(const lcm_recv_buf_t *rb, const char *channel, void *user)
{
    (void)user;
    hal_channel_t ch;
    int id = radio_channel_parse(channel, &ch);   /* <prefix>Rnn of a row, 0: FORMATION_CMD */
    if (id < 0 || id > MAX_ID || ch == HAL_CH_STATUS)
        return;
    if (id > 0 && ch != HAL_CH_PEER) {
        if (B.udp || id == B.id)
            enqueue(id, ch, rb->data, (int)rb->data_size);
        return;
    }
    for (int k = 1; k <= MAX_ID; k++)   /* to the robots we serve (but a broadcast's sender) */
        if (k != id && (B.udp ? B.r[k].known : k == B.id))
            enqueue(k, ch, rb->data, (int)rb->data_size);
}

/* a whole frame from robot id (serial) or from an address (UDP: id < 0) */
static void on_frame(int id, const avr_frame_parser_t *p, const struct sockaddr_in *from)
{
    if (p->ch == HAL_CH_STATUS || p->ch == HAL_CH_PEER) {
        int said = -1;
        /* the generated decoders (proto/msggen.py): >= 0 when it is the
         * type (a field check may fail: the bus's readers check it) */
        if (p->ch == HAL_CH_STATUS) {
            msg_robot_status_t s;
            if (msg_robot_status_decode(&s, p->buf, p->len) >= 0)
                said = s.robot_id;
        } else {
            msg_radio_msg_t m;
            if (msg_radio_msg_decode(&m, p->buf, p->len) >= 0)
                said = m.from_id;
        }
        if (id < 0)
            id = said;
        if (from && id >= 1 && id <= MAX_ID &&
            (!B.r[id].allowed || from->sin_addr.s_addr != B.r[id].allow_addr.s_addr ||
             (B.r[id].allow_port && from->sin_port != B.r[id].allow_port))) {
            if (B.refused++ == 0) {   /* the first; the rest are counted (the account at the end) */
                char a[INET_ADDRSTRLEN];
                inet_ntop(AF_INET, &from->sin_addr, a, sizeof a);
                fprintf(stderr, "serial-bridge: a frame for R%02d from %s:%d refused: %s\n", id, a,
                        ntohs(from->sin_port), B.r[id].allowed ? "not the address --robot gives it"
                                                              : "no --robot gives that robot");
            }
            return;
        }
        if (id >= 1 && id <= MAX_ID && said == id) {
            link_t *r = &B.r[id];
            if (from) {
                if (!r->known && !B.quiet)
                    fprintf(stderr, "serial-bridge: R%02d heard at UDP port %d\n", id, ntohs(from->sin_port));
                r->addr = *from;
                r->known = 1;
            }
            char name[24];
            radio_channel_name(name, sizeof name, p->ch, id);
            char robot[8];
            channel_robot(robot, sizeof robot, "", id);
            bus_auth_publish_as(B.lcm, name, p->buf, p->len, robot);   /* signed as the robot it carries */
            r->up++;
            return;
        }
    }
    B.bad++;   /* not the robot's channels, does not decode, or another robot's id */
}

static void send_due(double t)
{
    for (int id = 1; id <= MAX_ID; id++) {
        link_t *r = &B.r[id];
        if (!r->count || t < r->next_s || (B.udp && !r->known))
            continue;
        const uint8_t *f = r->frame[r->head];
        int n = r->len[r->head];
        ssize_t w = B.udp ? sendto(B.fd, f, (size_t)n, 0, (const struct sockaddr *)&r->addr, sizeof r->addr)
                          : write(B.fd, f, (size_t)n);
        if (w != n && !(w < 0 && (errno == EAGAIN || errno == EINTR)))
            r->dropped++;   /* a short write: the robot resyncs on the next frame */
        if (w < 0 && (errno == EAGAIN || errno == EINTR))
            continue;       /* the line is busy: this frame again later */
        r->head = (r->head + 1) % QUEUE;
        r->count--;
        r->down++;
        /* its bytes on the robot's UART (10 bits each), then a tick of quiet */
        r->next_s = t + n * 10.0 / (B.udp ? 38400 : B.baud) + QUIET_MS * 1e-3;
    }
}

static int open_udp(int port, const char *bind_addr)
{
    struct sockaddr_in a = { .sin_family = AF_INET, .sin_port = htons((uint16_t)port) };
    if (inet_pton(AF_INET, bind_addr, &a.sin_addr) != 1) {
        fprintf(stderr, "serial-bridge: --bind %s: not an IPv4 address\n", bind_addr);
        return -1;
    }
    int fd = socket(AF_INET, SOCK_DGRAM | SOCK_NONBLOCK, 0);
    if (fd < 0 || bind(fd, (struct sockaddr *)&a, sizeof a) != 0) {
        fprintf(stderr, "serial-bridge: --udp %d --bind %s: %s\n", port, bind_addr, strerror(errno));
        return -1;
    }
    return fd;
}

static int bad_usage(const char *what)
{
    return cli_refuse("serial-bridge", USAGE, what);
}

/* "ID=ADDR[:PORT]" into B.r[ID]; 0, or -1 */
static int allow_robot(const char *v)
{
    char addr[64];
    int id = 0, used = 0, p = 0;
    if (sscanf(v, "%d=%63[0-9.]%n", &id, addr, &used) != 2 || id < 1 || id > MAX_ID)
        return -1;
    if (v[used] == ':' && (sscanf(v + used + 1, "%d", &p) != 1 || p < 1 || p > 65535))
        return -1;
    if ((v[used] && v[used] != ':') || inet_pton(AF_INET, addr, &B.r[id].allow_addr) != 1)
        return -1;
    B.r[id].allowed = 1;
    B.r[id].allow_port = htons((uint16_t)p);
    return 0;
}

static int n_allowed;

static int allow_one(const char *v)
{
    return allow_robot(v) ? -1 : (n_allowed++, 0);
}

int main(int argc, char **argv)
{
    const char *device = NULL, *url = getenv("LCM_DEFAULT_URL"), *bind_addr = "127.0.0.1";
    int port = 0;
    const cli_opt_t opts[] = {
        { .name = "--quiet", .flag = &B.quiet }, { .name = "--device", .str = &device },
        { .name = "--baud", .num = &B.baud, .lo = 1, .hi = 4000000 }, { .name = "--id", .num = &B.id, .lo = 1, .hi = MAX_ID },
        { .name = "--udp", .num = &port, .lo = 1, .hi = 65535 }, { .name = "--lcm", .str = &url },
        { .name = "--bind", .str = &bind_addr },
        { .name = "--robot", .each = allow_one, .why = "ID=ADDR or ID=ADDR:PORT, ID 1..255, ADDR an IPv4 address" },
        { .name = NULL } };
    int parsed = cli_options(argc, argv, "serial-bridge", USAGE, opts);
    if (parsed >= 0)
        return parsed;
    B.udp = port != 0;
    if (B.udp == (device != NULL))
        return bad_usage("give --device PATH --baud B --id N, or --udp PORT");
    if (!B.udp && (!serial_line_baud_ok(B.baud) || B.id < 1 || B.id > MAX_ID))
        return bad_usage("--baud one of 9600 19200 38400 57600 115200, --id 1..255");
    if (B.udp && n_allowed == 0)
        return bad_usage("--udp: give each robot's address with --robot ID=ADDR[:PORT]");
    if (bus_auth_start("BRIDGE", "serial-bridge"))
        return 2;
    B.fd = B.udp ? open_udp(port, bind_addr) : serial_line_open("serial-bridge", device, B.baud);
    if (B.fd < 0)
        return 3;
    B.lcm = lcm_create(url);
    if (!B.lcm) {
        fprintf(stderr, "serial-bridge: cannot open LCM at %s\n", url ? url : "(default)");
        return 3;
    }
    for (int id = 0; id <= MAX_ID; id++)
        avr_frame_parser_init(&B.r[id].parser);
    bus_subscribe(B.lcm, "TASK_R.*", on_lcm, NULL);
    bus_subscribe(B.lcm, "POSE_FIX_R.*", on_lcm, NULL);
    bus_subscribe(B.lcm, "RADIO_R.*", on_lcm, NULL);
#define X_ALL(name, prefix, type, dir, len, per_step, handler) \
    if ((dir) == RADIO_FROM_CC_ALL)                            \
        bus_subscribe(B.lcm, prefix, on_lcm, NULL);
    RADIO_TABLE(X_ALL)
#undef X_ALL
    signal(SIGINT, on_signal);
    signal(SIGTERM, on_signal);
    int rc = 0;
    while (!stop) {
        struct pollfd p[2] = { { lcm_get_fileno(B.lcm), POLLIN, 0 }, { B.fd, POLLIN, 0 } };
        if (poll(p, 2, 2) < 0 && errno != EINTR) {
            rc = 3;
            break;
        }
        if (p[0].revents & POLLIN)
            lcm_handle(B.lcm);
        if (p[1].revents & POLLIN) {
            uint8_t buf[2048];
            struct sockaddr_in from;
            socklen_t fl = sizeof from;
            ssize_t n = B.udp ? recvfrom(B.fd, buf, sizeof buf, 0, (struct sockaddr *)&from, &fl)
                              : read(B.fd, buf, sizeof buf);
            avr_frame_parser_t dgram;       /* UDP: each datagram parsed alone */
            avr_frame_parser_t *ps = B.udp ? &dgram : &B.r[B.id].parser;
            if (B.udp)
                avr_frame_parser_init(&dgram);
            for (ssize_t i = 0; i < n; i++) {
                int got = avr_frame_parse_byte(ps, buf[i]);
                if (got < 0)
                    B.bad++;
                else if (got == 1)
                    on_frame(B.udp ? -1 : B.id, ps, B.udp ? &from : NULL);
            }
            if (!B.udp && (n == 0 || (n < 0 && errno == EIO))) {
                if (!B.quiet)
                    fprintf(stderr, "serial-bridge: %s hung up\n", device);
                break;      /* the other end closed: the line is gone, not an error of ours */
            }
            if (n < 0 && errno != EAGAIN && errno != EINTR) {
                fprintf(stderr, "serial-bridge: reading %s: %s\n", B.udp ? "the socket" : device, strerror(errno));
                rc = 3;
                break;
            }
        }
        send_due(bus_wall_s());
    }
    if (!B.quiet)
        for (int id = 1; id <= MAX_ID; id++)
            if (B.r[id].up || B.r[id].down || B.r[id].dropped)
                fprintf(stderr, "serial-bridge: R%02d: %ld frames to the bus, %ld to the robot, %ld dropped; "
                        "%ld bad frames in all, %ld refused\n", id, B.r[id].up, B.r[id].down, B.r[id].dropped,
                        B.bad, B.refused);
    lcm_destroy(B.lcm);
    return rc;
}
