/* avr-robot: one robot's real AVR image (robot.elf) under libsimavr, as a
 * lockstep participant of a simulated run (tools/launch/run.py starts it for a
 * scenario robot with `firmware: <chip>` or `board: <board>`).
 *
 * Per SIM_TICK k (tick T, the chip's clock F): the AVR runs exactly F x T
 * cycles, from k*T - LEAD to (k+1)*T - LEAD, so simulated AVR time is the
 * run's time and the run stays deterministic (no wall clock anywhere):
 *   - the arena's encoder counters of tick k become pin edges on the
 *     board's encoder interrupt pins (and the B channel's level before
 *     each edge on a quadrature board), spread over the first 80 % of the LEAD before the AVR's own
 *     timer tick at k*T reads them, as a wheel turning would have made them;
 *   - TASK_Rnn / POSE_FIX_Rnn / FORMATION_CMD sent before tick k and the radio deliveries of
 *     tick k become frames (avr_frame.h) on the AVR's UART RX at 38400 baud
 *     (the chip's byte time: avrsim_uart_byte_time repairs simavr 1.6's),
 *     one frame at a time, each completing at least a robot tick (and
 *     two bytes) after the one before, so the AVR's one held frame is
 *     taken before the next completes (a frame longer than a tick, such
 *     as a 40-byte radio message's 12 ms, follows the one before at once;
 *     serial-bridge keeps a tick of quiet after each on a cable); a
 *     peer's KIND_COMMAND addressed to another robot is not put on the
 *     UART: the robot's radio module drops it by its address, as an
 *     addressed radio (an XBee's or nRF24's unicast) does (ours: the 100
 *     commands a second of a centralized leader would otherwise take the
 *     38400-baud link's room from the states);
 *   - the frames the AVR's UART sends during the slice are published on
 *     STATUS_Rnn / RADIO_Rnn before the ack;
 *   - the ack carries the motor command the AVR holds at the end of the
 *     slice: the PWM timer's duty (OCRnx over ICRn + 1) signed by the
 *     board's direction pins (boards/<board>.h, checked against its chip
 *     by common/board.c; the addresses from simavr's model).
 * Pins are read from the registers (the PORT latch, OCR1x), not sampled as
 * waveforms.
 *
 * With --uart-pty FILE the UART is a cable instead: a pseudo-terminal whose
 * path goes to FILE, for build/bin/serial-bridge (tools/launch/run.py --avr-serial),
 * which then carries the frames between the UART and the bus; the frames
 * the bridge writes are taken at the start of each slice (paced as above),
 * the AVR's bytes go to the pty as it sends them. The bridge runs on the
 * wall clock, so such a run works like one on hardware but is not
 * reproducible tick for tick.
 *
 * With --motor-line FILE (beside --uart-pty) the motor driver's enable has
 * a second input, the relay's motor-enable line (firmware/relay/relay.h:
 * an ESP8266 GPIO wired to the L293D's enables beside the AVR's PWM): FILE
 * is made a FIFO, and the last byte written to it, '1' or '0', is the
 * line's level; at '0' (and from the start until the first '1') the ack's
 * duties are 0 whatever the AVR drives, as the cut enables would make
 * them (the wheels stop).
 *
 * Exit status: 0 the arena ended the run, 2 bad arguments or files, 3 lost
 * the arena or LCM, 10 the AVR crashed.
 */
#define _XOPEN_SOURCE 600   /* posix_openpt, ptsname */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <errno.h>
#include <fcntl.h>
#include <sys/stat.h>
#include <termios.h>
#include <unistd.h>

#include <avr_ioport.h>
#include <avr_uart.h>
#include <sim_avr.h>

#include "bus_auth.h"
#include "avr_frame.h"
#include "avrsim.h"
#include "board.h"
#include "bus.h"
#include "bus_filter.h"
#include "channel.h"
#include "cli.h"
#include "radio_channel.h"
#include "ftb_radio_msg_t.h"
#include "ftb_sim_ack_t.h"
#include "ftb_sim_tick_t.h"
#include "participant.h"
#include "radio_table.h"   /* hal_channel_t: the frame channel numbers */

#define LEAD_US 2000          /* the AVR's slice ends this long before the next tick */
#define RX_QUEUE_B 8192       /* UART bytes waiting to go to the AVR */
#define CC_QUEUE 64           /* messages from the command center not yet due */

static const char USAGE[] =
    "usage: avr-robot --scenario FILE --id N --elf ROBOT.ELF --board BOARD.H [--uart-pty FILE [--motor-line FIFO]]\n"
    "                 [--lcm URL] [--quiet]\n"
    "One robot's AVR image under simavr, in lockstep with the arena over LCM (started by\n"
    "tools/launch/run.py for a scenario robot with firmware: <chip> or board: <board>).\n"
    "  --scenario FILE   scenario of the run (YAML)\n"
    "  --id N            the robot this image is (its ROBOT_ID)\n"
    "  --elf FILE        the image, build/avr/<board>/r<nn>/robot.elf\n"
    "  --board FILE      its board file, boards/<board>.h (chip, clock, pins)\n"
    "  --uart-pty FILE   the UART on a pty (its path written to FILE) for serial-bridge,\n"
    "                    instead of the frames to and from the bus in this process\n"
    "  --motor-line FIFO the relay's motor-enable line: a FIFO made here; the last byte written,\n"
    "                    '1' or '0', enables or cuts the motor driver (cut until the first '1')\n"
    "  --lcm URL         LCM provider URL (default: LCM_DEFAULT_URL)\n"
    "  --quiet           accepted (the one summary line at the end goes to stderr anyway)\n"
    "Exit status: 0 the arena ended the run, 2 bad arguments or files, 3 lost the arena or LCM,\n"
    "10 the AVR crashed.\n";

/* ---- the process ---- */

typedef struct {
    uint8_t ch, len;
    int64_t utime;            /* the message's utime [us]: due at the first tick after it */
    uint8_t data[AVR_FRAME_MAX_PAYLOAD];
} cc_msg_t;

typedef struct {
    avr_cycle_count_t cycle;
    uint8_t pin;              /* PIN_* */
    uint8_t level;
} edge_t;
enum { PIN_A_LEFT, PIN_A_RIGHT, PIN_B_LEFT, PIN_B_RIGHT, PIN_COUNT };   /* the encoder inputs */

static struct {
    int id;
    char name[8];
    char ch[HAL_CH_COUNT][16];            /* TASK_Rnn, ... (radio_table.h) */
    avr_board_t board;
    int port_motor, ocr_left, ocr_right, icr;   /* data-space addresses (simavr's model) */
    avrsim_t sim;
    lcm_t *lcm;
    avr_irq_t *uart_in, *pin[PIN_COUNT];
    avr_frame_parser_t tx_parser;         /* the AVR's UART output */
    uint8_t rx[RX_QUEUE_B];               /* the AVR's UART input, bytes */
    uint8_t rx_end[RX_QUEUE_B];           /* 1: the last byte of a frame */
    int rx_head, rx_count;
    avr_cycle_count_t rx_next;            /* no byte before this cycle */
    avr_cycle_count_t rx_last_end;        /* the cycle the last frame's last byte was complete */
    int rx_mid;                           /* 1: a frame's bytes are being sent */
    long rx_others;                       /* peers' commands to other robots, not sent to the UART */
    cc_msg_t cc[CC_QUEUE];
    int n_cc;
    int have_enc;
    uint16_t enc_left, enc_right;         /* the arena's counters at the last tick */
    long statuses, broadcasts, bad_frames, rx_dropped;
    int pty;                              /* --uart-pty: the master side, else -1 */
    avr_frame_parser_t pty_parser;        /* the bridge's frames */
    int motor_line;                       /* --motor-line: the FIFO's read end, else -1 */
    int motor_on;                         /* its level */
    long motor_cuts;                      /* ticks the line held the wheels */
} R;

static void on_uart_out(struct avr_irq_t *irq, uint32_t value, void *param)
{
    (void)irq; (void)param;
    if (R.pty >= 0) {   /* the cable: each byte as it leaves the UART */
        uint8_t b = (uint8_t)value;
        if (write(R.pty, &b, 1) != 1)
            R.rx_dropped++;
    }
    int rc = avr_frame_parse_byte(&R.tx_parser, (uint8_t)value);
    if (rc < 0)
        R.bad_frames++;
    if (rc != 1)
        return;
    /* the frames of the rows the robot sends (radio_table.h): published as
     * is (or by the bridge, on the cable) */
    if (R.tx_parser.ch == HAL_CH_STATUS) {
        if (R.pty < 0)
            bus_auth_publish(R.lcm, R.ch[HAL_CH_STATUS], R.tx_parser.buf, R.tx_parser.len);
        R.statuses++;
    } else if (R.tx_parser.ch == HAL_CH_PEER) {
        if (R.pty < 0)
            bus_auth_publish(R.lcm, R.ch[HAL_CH_PEER], R.tx_parser.buf, R.tx_parser.len);
        R.broadcasts++;
    } else {
        R.bad_frames++;
    }
}

/* Queue one payload as a frame for the AVR's UART; dropped whole if full. */
static void rx_frame(uint8_t ch, const uint8_t *payload, int len)
{
    uint8_t f[AVR_FRAME_MAX_PAYLOAD + AVR_FRAME_OVERHEAD];
    if (len < 0 || len > AVR_FRAME_MAX_PAYLOAD || R.rx_count + len + (int)AVR_FRAME_OVERHEAD > RX_QUEUE_B) {
        R.rx_dropped++;
        return;
    }
    int n = avr_frame_encode(ch, payload, (uint8_t)len, f);
    for (int i = 0; i < n; i++) {
        int at = (R.rx_head + R.rx_count) % RX_QUEUE_B;
        R.rx[at] = f[i];
        R.rx_end[at] = i == n - 1;
        R.rx_count++;
    }
}

/* TASK_Rnn, POSE_FIX_Rnn, FORMATION_CMD: kept until the tick after their utime */
static void on_cc_message(const lcm_recv_buf_t *rb, const char *channel, void *user)
{
    int ch = (int)(intptr_t)user;
    const uint8_t *d = rb->data;
    if (rb->data_size < 16 || rb->data_size > AVR_FRAME_MAX_PAYLOAD || R.n_cc == CC_QUEUE) {
        bus_reject(R.name, channel, "too short, too long for a frame, or the queue is full");
        return;
    }
    cc_msg_t *m = &R.cc[R.n_cc++];
    m->ch = (uint8_t)ch;
    m->len = (uint8_t)rb->data_size;
    memcpy(m->data, d, rb->data_size);
    m->utime = proto_get_utime(d);   /* every radio type: the fingerprint, then int64 utime */
}

/* Messages due at a tick of utime now (sent before it) go to the UART in
 * the order they came; the rest wait. */
static void take_cc(int64_t now_us)
{
    int kept = 0;
    for (int i = 0; i < R.n_cc; i++) {
        if (R.cc[i].utime < now_us)
            rx_frame(R.cc[i].ch, R.cc[i].data, R.cc[i].len);
        else
            R.cc[kept++] = R.cc[i];
    }
    R.n_cc = kept;
}

/* The deliveries whose receiver mask has our bit (our entry in robots[]),
 * to the UART as the radio module would hand them. */
static void take_radio(const ftb_sim_tick_t *t)
{
    int me = -1;
    for (int i = 0; i < t->n_robots && me < 0; i++)
        if (t->robots[i].robot_id == R.id)
            me = i;
    for (int j = 0; j < t->n_radio && me >= 0; j++) {
        const ftb_sim_radio_rx_t *rx = &t->radio[j];
        if (rx->n_mask == 0)
            continue;
        if (!participant_mask_fits(rx, t->n_robots)) {
            bus_reject(R.name, "SIM_TICK", "a radio delivery's receiver mask does not fit the tick's robots");
            continue;
        }
        if (rx->msg.kind == FTB_RADIO_MSG_T_KIND_COMMAND && rx->msg.peer_id != R.id) {
            R.rx_others++;   /* the radio module's address filter: a command for another robot */
            continue;
        }
        if (participant_mask_has(rx, me)) {
            uint8_t buf[AVR_FRAME_MAX_PAYLOAD];
            int len = ftb_radio_msg_t_encode(buf, 0, sizeof buf, &rx->msg);
            if (len > 0)
                rx_frame(HAL_CH_PEER, buf, len);
        }
    }
}

/* the frames the bridge wrote since the last tick, into the UART queue */
static void take_pty(void)
{
    uint8_t buf[1024];
    ssize_t n;
    while ((n = read(R.pty, buf, sizeof buf)) > 0)
        for (ssize_t i = 0; i < n; i++)
            if (avr_frame_parse_byte(&R.pty_parser, buf[i]) == 1)
                rx_frame(R.pty_parser.ch, R.pty_parser.buf, R.pty_parser.len);
}

/* the relay's motor-enable line: the last level written to the FIFO */
static void take_motor_line(void)
{
    char buf[64];
    ssize_t n;
    while ((n = read(R.motor_line, buf, sizeof buf)) > 0)
        for (ssize_t i = 0; i < n; i++)
            if (buf[i] == '0' || buf[i] == '1')
                R.motor_on = buf[i] == '1';
}

static int open_motor_line(const char *path)
{
    unlink(path);
    int fd = -1;
    if (mkfifo(path, 0600) != 0 || (fd = open(path, O_RDWR | O_NONBLOCK)) < 0)
        fprintf(stderr, "%s: --motor-line %s: %s\n", R.name, path, strerror(errno));
    return fd;   /* O_RDWR: no end-of-file while no relay has it open */
}

/* a pty for the UART; its path written to path_file (atomically) */
static int open_pty(const char *path_file)
{
    int fd = posix_openpt(O_RDWR | O_NOCTTY);
    char tmp[512];
    FILE *f;
    if (fd < 0 || grantpt(fd) || unlockpt(fd) || fcntl(fd, F_SETFL, O_NONBLOCK) ||
        snprintf(tmp, sizeof tmp, "%s.tmp", path_file) >= (int)sizeof tmp || !(f = fopen(tmp, "w"))) {
        fprintf(stderr, "%s: --uart-pty %s: %s\n", R.name, path_file, strerror(errno));
        return -1;
    }
    /* raw (no echo, no line discipline) from the start, before the bridge
     * opens it; the runner keeps this end open so the master never sees a
     * hang-up while the bridge (re)opens the line */
    struct termios tio;
    int slave = open(ptsname(fd), O_RDWR | O_NOCTTY);
    if (slave < 0 || tcgetattr(slave, &tio) != 0) {
        fprintf(stderr, "%s: --uart-pty: %s: %s\n", R.name, ptsname(fd), strerror(errno));
        return -1;
    }
    cfmakeraw(&tio);
    tcsetattr(slave, TCSANOW, &tio);
    fprintf(f, "%s\n", ptsname(fd));
    if (fclose(f) || rename(tmp, path_file)) {
        fprintf(stderr, "%s: --uart-pty %s: %s\n", R.name, path_file, strerror(errno));
        return -1;
    }
    avr_frame_parser_init(&R.pty_parser);
    return fd;
}

static int cmp_edge(const void *a, const void *b)
{
    const edge_t *x = a, *y = b;
    return x->cycle < y->cycle ? -1 : x->cycle > y->cycle ? 1 : (int)x->pin - (int)y->pin;
}

/* The pulses of one wheel: n counts (sign = direction) as pulses evenly
 * over window cycles from start; B set before each A edge (quadrature). */
static int wheel_edges(edge_t *e, int n, int a_pin, int b_pin, avr_cycle_count_t start,
                       avr_cycle_count_t window)
{
    int k = 0, count = abs(n);
    for (int i = 0; i < count; i++) {
        avr_cycle_count_t at = start + window * (avr_cycle_count_t)(2 * i + 1) / (avr_cycle_count_t)(2 * count);
        avr_cycle_count_t half = window / (avr_cycle_count_t)(4 * count);
        if (b_pin >= 0)   /* B low at the counting edge = forward */
            e[k++] = (edge_t){ at - half, (uint8_t)b_pin, (uint8_t)(n < 0) };
        /* a pulse: the counting edge at `at` (rising, or falling after a high) */
        e[k++] = (edge_t){ R.board.rising ? at : at - half, (uint8_t)a_pin, 1 };
        e[k++] = (edge_t){ R.board.rising ? at + half : at, (uint8_t)a_pin, 0 };
    }
    return k;
}

static int16_t wheel_duty(uint16_t ocr_addr, int fwd_bit, int rev_bit)
{
    const uint8_t *d = R.sim.avr->data;
    uint8_t port = d[R.port_motor];
    unsigned ocr = d[ocr_addr] | (unsigned)d[ocr_addr + 1] << 8;
    unsigned top = (d[R.icr] | (unsigned)d[R.icr + 1] << 8) + 1u;
    long mag = lround(1000.0 * (ocr > top ? top : ocr) / top);
    int fwd = (port >> fwd_bit) & 1;
    if (R.board.two_in) {   /* L293D: one input high = that way; both low = stop */
        int rev = (port >> rev_bit) & 1;
        return (int16_t)(fwd && !rev ? mag : rev && !fwd ? -mag : 0);
    }
    return (int16_t)(fwd ? mag : -mag);   /* PWM + DIR: 1 = forward */
}

/* Run the AVR to cycle end: the edges at their cycles, UART bytes when due. */
static int run_slice(avr_cycle_count_t end, const edge_t *e, int n_e)
{
    avr_t *avr = R.sim.avr;
    avr_cycle_count_t byte_cycles = R.board.f_hz / 3840u;   /* 38400 baud, 10 bits */
    avr_cycle_count_t tick_cycles = (avr_cycle_count_t)R.board.f_hz / 100u;
    int i = 0;
    while (avr->cycle < end) {
        avr_cycle_count_t next = end;
        if (i < n_e && e[i].cycle < next)
            next = e[i].cycle;
        if (R.rx_count && R.rx_next < next)
            next = R.rx_next > avr->cycle ? R.rx_next : avr->cycle;
        int st = avrsim_run_until(&R.sim, next);
        if (st)
            return st;
        for (; i < n_e && e[i].cycle <= avr->cycle; i++)
            avr_raise_irq(R.pin[e[i].pin], e[i].level);
        if (R.rx_count && avr->cycle >= R.rx_next && !R.rx_mid) {
            /* a frame's first byte: it completes a tick and two bytes after the last one at the earliest */
            int n = 1;
            while (n < R.rx_count && !R.rx_end[(R.rx_head + n - 1) % RX_QUEUE_B])
                n++;
            avr_cycle_count_t done = avr->cycle + (avr_cycle_count_t)n * byte_cycles;
            avr_cycle_count_t due = R.rx_last_end + tick_cycles + 2u * byte_cycles;
            if (R.rx_last_end && done < due) {
                R.rx_next = avr->cycle + (due - done);
                continue;
            }
        }
        if (R.rx_count && avr->cycle >= R.rx_next && avrsim_uart_rx_full(&R.sim)) {
            R.rx_next = avr->cycle + byte_cycles;   /* simavr's FIFO is full: the byte would be lost */
        } else if (R.rx_count && avr->cycle >= R.rx_next) {
            int last = R.rx_end[R.rx_head];
            avr_raise_irq(R.uart_in, R.rx[R.rx_head]);
            R.rx_head = (R.rx_head + 1) % RX_QUEUE_B;
            R.rx_count--;
            R.rx_next = avr->cycle + byte_cycles;
            R.rx_mid = !last;
            if (last)
                R.rx_last_end = R.rx_next;
        }
    }
    for (; i < n_e; i++)
        avr_raise_irq(R.pin[e[i].pin], e[i].level);
    return 0;
}

/* --elf, --board, --uart-pty, --motor-line here, the common options (cli.h) from the rest */
static void parse_args(cli_t *cli, int argc, char **argv, const char **elf, const char **board,
                       const char **pty, const char **line)
{
    static char *rest[64];
    int n = 0;
    for (int i = 0; i < argc && n < 63; i++) {
        if ((strcmp(argv[i], "--elf") == 0 || strcmp(argv[i], "--board") == 0 ||
             strcmp(argv[i], "--uart-pty") == 0 || strcmp(argv[i], "--motor-line") == 0) && i + 1 < argc) {
            *(argv[i][2] == 'e' ? elf : argv[i][2] == 'b' ? board : argv[i][2] == 'u' ? pty : line) = argv[i + 1];
            i++;
        } else {
            rest[n++] = argv[i];
        }
    }
    rest[n] = NULL;
    cli_parse(cli, n, rest, "avr-robot", USAGE);
    if (*line && !*pty) {
        fprintf(stderr, "avr-robot: --motor-line needs --uart-pty (the relay is on the cable)\n%s", USAGE);
        exit(2);
    }
    if (!*elf || !*board || cli->n_ids != 1) {
        fprintf(stderr, "avr-robot: --elf, --board and one --id are required\n%s", USAGE);
        exit(2);
    }
}

int main(int argc, char **argv)
{
    static scenario_t scn;
    static cli_t cli;
    const char *elf = NULL, *board_path = NULL, *pty_file = NULL, *line_file = NULL;
    parse_args(&cli, argc, argv, &elf, &board_path, &pty_file, &line_file);
    R.id = cli.ids[0];
    channel_robot(R.name, sizeof R.name, "", R.id);
    cli_load_scenario(&cli, &scn, R.name);
    if (scenario_robot_index(&scn, R.id) < 0) {
        fprintf(stderr, "%s: --id %d is not a robot of %s\n", R.name, R.id, scn.file);
        return 2;
    }
    if (scn.tick_ms != 10) {
        fprintf(stderr, "%s: %s: tick_ms %d: the AVR image ticks every 10 ms\n", R.name, scn.file, scn.tick_ms);
        return 2;
    }
    char err[640];
    if (avr_board_load(&R.board, board_path, err, sizeof err)) {
        fprintf(stderr, "avr-robot: --board %s\n", err);
        return 2;
    }
    fflush(stdout);   /* simavr's ELF loader says "Loaded ..." on stdout: not ours to pass on */
    if (!freopen("/dev/null", "w", stdout))
        return 3;
    if (avrsim_open(&R.sim, elf, R.board.chip->name, R.board.f_hz, err, sizeof err)) {
        fprintf(stderr, "%s: %s\n", R.name, err);
        return 2;
    }
    avr_t *avr = R.sim.avr;
    /* the board's registers and pins in simavr's model of its chip */
    const avr_board_t *B = &R.board;
    R.port_motor = avrsim_port_addr(&R.sim, B->motor_port);
    if (R.port_motor < 0 || avrsim_timer_addrs(&R.sim, B->pwm_timer, B->pwm_left, B->pwm_right, &R.ocr_left,
                                               &R.ocr_right, &R.icr)) {
        fprintf(stderr, "%s: simavr's %s has no port %c or no Timer%d with OC%d%c / OC%d%c (%s)\n", R.name,
                B->chip->simavr, B->motor_port, B->pwm_timer, B->pwm_timer, B->pwm_left, B->pwm_timer,
                B->pwm_right, board_path);
        return 2;
    }
    char uart = (char)('0' + B->uart);
    avr_irq_register_notify(avr_io_getirq(avr, AVR_IOCTL_UART_GETIRQ(uart), UART_IRQ_OUTPUT), on_uart_out, NULL);
    R.uart_in = avr_io_getirq(avr, AVR_IOCTL_UART_GETIRQ(uart), UART_IRQ_INPUT);
    R.pin[PIN_A_LEFT] = avr_io_getirq(avr, AVR_IOCTL_IOPORT_GETIRQ(B->enc_left_port), B->enc_left_bit);
    R.pin[PIN_A_RIGHT] = avr_io_getirq(avr, AVR_IOCTL_IOPORT_GETIRQ(B->enc_right_port), B->enc_right_bit);
    if (B->quadrature) {
        R.pin[PIN_B_LEFT] = avr_io_getirq(avr, AVR_IOCTL_IOPORT_GETIRQ(B->b_port), B->b_left);
        R.pin[PIN_B_RIGHT] = avr_io_getirq(avr, AVR_IOCTL_IOPORT_GETIRQ(B->b_port), B->b_right);
    }
    for (int k = 0; k < PIN_COUNT; k++)
        if (!R.pin[k] && (k < PIN_B_LEFT || B->quadrature)) {
            fprintf(stderr, "%s: simavr's %s has no pin for encoder input %d (%s)\n", R.name, B->chip->simavr,
                    k, board_path);
            return 2;
        }
    /* the encoder lines idle high (the pull-ups), so a falling edge is a pulse too */
    avr_raise_irq(R.pin[PIN_A_LEFT], R.board.rising ? 0 : 1);
    avr_raise_irq(R.pin[PIN_A_RIGHT], R.board.rising ? 0 : 1);
    avr_frame_parser_init(&R.tx_parser);

    R.pty = -1;
    if (pty_file && (R.pty = open_pty(pty_file)) < 0)
        return 3;
    R.motor_line = -1;
    R.motor_on = 1;
    if (line_file) {
        if ((R.motor_line = open_motor_line(line_file)) < 0)
            return 3;
        R.motor_on = 0;
    }
    if (bus_auth_start(R.name, R.name))
        return 2;
    R.lcm = lcm_create(cli.lcm_url);
    if (!R.lcm) {
        fprintf(stderr, "%s: cannot open LCM at %s\n", R.name, cli.lcm_url);
        return 3;
    }
    /* the channels of radio_table.h (the host's, a superset: FORMATION_CMD,
     * one channel for all robots, is frame channel HAL_CH_FORMATION; an
     * image without formation mode drops those frames) */
#define X_CH(name, prefix, type, dir, len, per_step, handler)                                           \
    radio_channel_name(R.ch[HAL_CH_##name], sizeof R.ch[0], HAL_CH_##name, R.id);                        \
    if (((dir) == RADIO_FROM_CC || (dir) == RADIO_FROM_CC_ALL) && R.pty < 0)                             \
        lcm_subscription_set_queue_capacity(                                                             \
            bus_subscribe(R.lcm, R.ch[HAL_CH_##name], on_cc_message, (void *)(intptr_t)HAL_CH_##name),   \
            CC_QUEUE);
    RADIO_TABLE(X_CH)
#undef X_CH
    participant_t part;
    participant_cfg_t pcfg = { R.name, cli.run_id, scn.tick_ms, scn.tick_ms };
    if (participant_init(&part, tx_lcm(R.lcm), R.name, &pcfg)) {
        fprintf(stderr, "%s: cannot subscribe to SIM_TICK\n", R.name);
        return 3;
    }
    const avr_cycle_count_t tick_cyc = (avr_cycle_count_t)R.board.f_hz * (avr_cycle_count_t)scn.tick_ms / 1000u;
    const avr_cycle_count_t lead_cyc = (avr_cycle_count_t)R.board.f_hz / 1000000u * LEAD_US;
    static int16_t ack_ids[1];
    static ftb_motor_cmd_t ack_motor[1];
    ack_ids[0] = (int16_t)R.id;
    int rc, exit_status = 0;
    while ((rc = participant_wait(&part, 10.0 + scn.ack_timeout_s)) == 1) {
        const ftb_sim_tick_t *t = participant_tick(&part);
        edge_t e[4 * 256];
        int n_e = 0;
        for (int i = 0; i < t->n_robots; i++) {
            const ftb_sim_robot_sensors_t *s = &t->robots[i];
            if (s->robot_id != R.id)
                continue;
            uint16_t l = (uint16_t)s->encoder.left_ticks, r = (uint16_t)s->encoder.right_ticks;
            if (R.have_enc) {
                int dl = (int16_t)(uint16_t)(l - R.enc_left), dr = (int16_t)(uint16_t)(r - R.enc_right);
                if (abs(dl) + abs(dr) > 2 * 128) {
                    fprintf(stderr, "%s: tick %d: %d + %d encoder counts in one tick: more than the pins carry\n",
                            R.name, (int)t->tick, dl, dr);
                    dl = dl > 128 ? 128 : dl < -128 ? -128 : dl;
                    dr = dr > 128 ? 128 : dr < -128 ? -128 : dr;
                }
                avr_cycle_count_t start = avr->cycle, window = lead_cyc * 8u / 10u;
                n_e += wheel_edges(e + n_e, dl, PIN_A_LEFT, R.board.quadrature ? PIN_B_LEFT : -1, start, window);
                n_e += wheel_edges(e + n_e, dr, PIN_A_RIGHT, R.board.quadrature ? PIN_B_RIGHT : -1, start, window);
                qsort(e, (size_t)n_e, sizeof e[0], cmp_edge);
            }
            R.enc_left = l;
            R.enc_right = r;
            R.have_enc = 1;
        }
        if (R.pty >= 0) {
            take_pty();       /* the bridge carries the bus's frames, peers' broadcasts too */
        } else {
            take_cc(t->utime);
            take_radio(t);
        }
        avrsim_uart_byte_time(&R.sim, 38400u);   /* the chip's byte time, not simavr 1.6's (avrsim.h) */
        int st = run_slice((avr_cycle_count_t)(t->tick + 1) * tick_cyc - lead_cyc, e, n_e);
        if (st) {
            fprintf(stderr, "%s: the AVR %s at tick %d (cycle %llu)\n", R.name,
                    st == cpu_Crashed ? "crashed" : "stopped", (int)t->tick, (unsigned long long)avr->cycle);
            exit_status = 10;
            break;
        }
        ack_motor[0].utime = t->utime;
        ack_motor[0].duty_left_permille = wheel_duty((uint16_t)R.ocr_left, R.board.lf, R.board.lr);
        ack_motor[0].duty_right_permille = wheel_duty((uint16_t)R.ocr_right, R.board.rf, R.board.rr);
        if (R.motor_line >= 0) {
            take_motor_line();
            if (!R.motor_on) {   /* the driver's enables cut: no drive, whatever the PWM */
                R.motor_cuts += ack_motor[0].duty_left_permille || ack_motor[0].duty_right_permille;
                ack_motor[0].duty_left_permille = ack_motor[0].duty_right_permille = 0;
            }
        }
        ftb_sim_ack_t ack = { .n_robots = 1, .robot_ids = ack_ids, .motors = ack_motor };
        participant_ack(&part, &ack);
    }
    if (rc == -1 || rc == -2) {
        fprintf(stderr, "%s: %s\n", R.name, rc == -1 ? "LCM receive failed" : "no SIM_TICK: is the arena running?");
        exit_status = 3;
    }
    /* the runner's account, one line on stderr even with --quiet (stderr.txt) */
    char cycles[320];
    avrsim_cycles_text(&R.sim, cycles, sizeof cycles);
    if (R.motor_line >= 0)
        fprintf(stderr, "%s: the relay's motor line held the wheels in %ld ticks the AVR drove them\n", R.name,
                R.motor_cuts);
    fprintf(stderr, "%s: AVR %s (%s) %.2f s simulated: %ld statuses, %ld broadcasts, %ld bad frames, "
                "%ld frames not queued, %ld commands to other robots dropped by address; stack %d of %d B; %s\n",
                R.name, R.board.chip->name, board_path, (double)avr->cycle / R.board.f_hz, R.statuses, R.broadcasts,
                R.bad_frames, R.rx_dropped, R.rx_others, avrsim_stack_used(&R.sim), avrsim_stack_room(&R.sim), cycles);
    participant_done(&part);
    lcm_destroy(R.lcm);
    bus_bad_print_totals(R.name, stderr);
    return exit_status;
}
