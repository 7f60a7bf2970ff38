/* mqtt-bridge: the command center's side of paper 003's Wi-Fi chain. The
 * robots' LCM channels <-> the run's MQTT broker (Mosquitto), where each
 * robot's ESP8266 relay (firmware/relay/relay.h, host build build/bin/relay)
 * carries them to and from its AVR's UART. Topic layout and QoS:
 * docs/mqtt.md.
 *
 * Down (LCM -> MQTT), for each robot N of --ids, one whole AVR frame
 * (avr_frame.h) per message:
 *   TASK_Rnn -> <root>/Rnn/task, POSE_FIX_Rnn -> <root>/Rnn/pose_fix,
 *   FORMATION_CMD -> <root>/Rnn/formation, and every other robot's
 *   RADIO_Rmm -> <root>/Rnn/peers (the radio between the robots);
 *   <root>/cc/heartbeat every 200 ms (8 bytes: the bridge's clock [ms]).
 * Up (MQTT -> LCM): <root>/Rnn/status -> STATUS_Rnn, <root>/Rnn/radio ->
 * RADIO_Rnn; <root>/Rnn/heartbeat is the relay's own (counted, and a relay
 * silent for 1.5 s is reported).
 * Every payload, both ways, is checked as the robot's frames are
 * everywhere (proto/frame_check.h): one whole frame, the topic's channel,
 * the message's length, fingerprint and field checks, and the robot's own
 * id in a status or a broadcast. A bad one is counted per topic and
 * dropped; nothing reaches LCM as robot N but robot N's own frames on
 * robot N's topics (and the broker lets only robot N's login publish
 * there: the ACL).
 *
 * Broker lost: it reconnects every 200 ms and says on stderr when it lost
 * the broker and how long the gap was. At exit (SIGINT / SIGTERM) it writes
 * the per-topic counts as JSON to --counts FILE (the launcher puts them in
 * summary.json, "mqtt").
 *
 * Exit status: 0 on SIGINT / SIGTERM, 2 bad arguments, 3 LCM error or the
 * broker refused the login.
 */
#include <errno.h>
#include <poll.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>

#include <lcm/lcm.h>

#include "bus_auth.h"
#include "avr_frame.h"
#include "bus.h"
#include "bus_filter.h"
#include "channel.h"
#include "cli.h"
#include "frame_check.h"
#include "radio_table.h"   /* hal_channel_t: the frame channel numbers */
#include "mqtt_link.h"
#include "radio_channel.h"

#define MAX_ID 99
#define BEAT_MS 200
#define RELAY_LOST_S 1.5

static const char USAGE[] =
    "usage: mqtt-bridge --ids N[,N...] --root ftb/<run> --cred FILE [--host H] [--port P]\n"
    "                   [--counts FILE] [--lcm URL] [--quiet]\n"
    "The robots' LCM channels <-> the MQTT broker, for the robots behind ESP8266 relays:\n"
    "TASK_Rnn, POSE_FIX_Rnn, FORMATION_CMD and the other robots' RADIO_Rmm down as frames on\n"
    "<root>/Rnn/task, /pose_fix, /formation, /peers; <root>/Rnn/status and /radio up to\n"
    "STATUS_Rnn and RADIO_Rnn. Every payload checked (proto/frame_check.h); docs/mqtt.md.\n"
    "  --ids LIST      the robots behind relays (1..99, comma-separated)\n"
    "  --root R        the run's topic root, ftb/<run id in hex>\n"
    MQTT_OPTS_USAGE
    "  --counts FILE   at exit, the per-topic counts as JSON\n"
    "  --lcm URL       LCM provider URL (default: LCM_DEFAULT_URL)\n"
    "  --quiet         no line per connection\n"
    "Exit status: 0 on SIGINT/SIGTERM, 2 bad arguments, 3 LCM error or a refused login.\n";

/* the per-topic kinds of one robot */
enum { T_TASK, T_POSE_FIX, T_FORMATION, T_PEERS, T_STATUS, T_RADIO, T_HEARTBEAT, T_COUNT };
static const char *const KIND[T_COUNT] = { "task", "pose_fix", "formation", "peers", "status", "radio", "heartbeat" };

typedef struct {
    int on;                          /* behind a relay */
    long msgs[T_COUNT], bad[T_COUNT];
    double beat_s;                   /* its relay's last heartbeat (wall) */
    int beat_lost;
} link_t;

static struct {
    lcm_t *lcm;
    mqtt_link_t link;
    char root[64];
    int root_len, quiet;
    link_t r[MAX_ID + 1];
    long beats, bad_topic, publish_failed;
} B;

static volatile sig_atomic_t stop;
static void on_signal(int sig) { (void)sig; stop = 1; }

static void mqtt_send(int id, int kind, uint8_t ch, const uint8_t *data, int len)
{
    link_t *r = &B.r[id];
    uint8_t frame[AVR_FRAME_MAX_PAYLOAD + AVR_FRAME_OVERHEAD];
    if (len > AVR_FRAME_MAX_PAYLOAD || frame_check(ch, data, (uint8_t)len, (uint8_t)id, FRAME_DOWN) != 0) {
        r->bad[kind]++;   /* the bus said something no robot takes: not sent */
        return;
    }
    if (B.link.up != 1)
        return;           /* nothing queued across a gap: the command center resends what a status asks */
    char topic[96], robot[CHANNEL_LEN];
    snprintf(topic, sizeof topic, "%s/%s/%s", B.root, channel_robot(robot, sizeof robot, "", id), KIND[kind]);
    uint16_t n = avr_frame_encode(ch, data, (uint8_t)len, frame);
    if (mqtt_link_publish(&B.link, topic, frame, n) == 0)
        r->msgs[kind]++;
    else
        B.publish_failed++;
}

/* from the bus: TASK_Rnn / POSE_FIX_Rnn for robot nn, FORMATION_CMD for all,
 * RADIO_Rmm for every robot behind a relay but mm */
static void on_lcm(const lcm_recv_buf_t *rb, const char *channel, void *user)
{
    (void)user;
    int len = (int)rb->data_size, kind = -1;
    hal_channel_t ch;
    int n = radio_channel_parse(channel, &ch);   /* <prefix>Rnn of a row, 0: FORMATION_CMD */
    if (n < 0 || n > MAX_ID)
        return;
    if (ch == HAL_CH_TASK)
        kind = T_TASK;
    else if (ch == HAL_CH_POSE_FIX)
        kind = T_POSE_FIX;
    else if (ch == HAL_CH_PEER)
        kind = T_PEERS;
    else if (ch == HAL_CH_FORMATION)
        kind = T_FORMATION;
    else
        return;   /* a status: up only */
    if (kind == T_TASK || kind == T_POSE_FIX) {
        if (B.r[n].on)
            mqtt_send(n, kind, ch, rb->data, len);
        return;
    }
    for (int k = 1; k <= MAX_ID; k++)
        if (B.r[k].on && k != n)
            mqtt_send(k, kind, ch, rb->data, len);
}

/* from the broker: <root>/Rnn/<kind> */
static void on_message(struct mosquitto *m, void *u, const struct mosquitto_message *msg)
{
    (void)m; (void)u;
    const char *t = msg->topic;
    int id = -1, kind = -1;
    if (strncmp(t, B.root, (size_t)B.root_len) == 0 && strcmp(t + B.root_len, "/cc/heartbeat") == 0)
        return;   /* our own (root/+/heartbeat matches it) */
    const char *seg, *end;
    if (strncmp(t, B.root, (size_t)B.root_len) == 0 && t[B.root_len] == '/' &&
        (end = strchr(seg = t + B.root_len + 1, '/')) && end - seg < CHANNEL_LEN) {
        char robot[CHANNEL_LEN];
        memcpy(robot, seg, (size_t)(end - seg));
        robot[end - seg] = 0;
        id = channel_robot_id(robot, "");   /* Rnn as channel_robot() spells it */
        if (id > MAX_ID)
            id = -1;
        for (int k = T_STATUS; k < T_COUNT && id > 0; k++)
            if (strcmp(end + 1, KIND[k]) == 0)
                kind = k;
    }
    if (id < 1 || kind < 0 || !B.r[id].on) {
        B.bad_topic++;
        return;
    }
    link_t *r = &B.r[id];
    if (kind == T_HEARTBEAT) {
        r->msgs[kind]++;
        if (r->beat_lost && !B.quiet)
            fprintf(stderr, "mqtt-bridge: R%02d's relay heard again after %.2f s\n", id, mqtt_wall_s() - r->beat_s);
        r->beat_s = mqtt_wall_s();
        r->beat_lost = 0;
        return;
    }
    /* exactly one whole frame, on the topic's channel, that checks as robot id's */
    const uint8_t *d = msg->payload;
    int len = msg->payloadlen, got = 0, i;
    avr_frame_parser_t p;
    if (len < (int)AVR_FRAME_OVERHEAD || len > AVR_FRAME_MAX_PAYLOAD + (int)AVR_FRAME_OVERHEAD || d[0] != AVR_FRAME_SYNC) {
        r->bad[kind]++;
        return;
    }
    avr_frame_parser_init(&p);
    for (i = 0; i < len && got == 0; i++)
        got = avr_frame_parse_byte(&p, d[i]);
    if (got != 1 || i != len || p.ch != (kind == T_STATUS ? HAL_CH_STATUS : HAL_CH_PEER) ||
        frame_check(p.ch, p.buf, p.len, (uint8_t)id, FRAME_UP) != 0) {
        r->bad[kind]++;
        return;
    }
    char name[CHANNEL_LEN], robot[CHANNEL_LEN];
    radio_channel_name(name, sizeof name, p.ch, id);
    channel_robot(robot, sizeof robot, "", id);
    bus_auth_publish_as(B.lcm, name, p.buf, p.len, robot);   /* signed as the robot it carries */
    r->msgs[kind]++;
}

static void on_up(void *u)
{
    char topic[96];
    (void)u;
    for (int k = T_STATUS; k < T_COUNT; k++) {
        snprintf(topic, sizeof topic, "%s/+/%s", B.root, KIND[k]);
        mosquitto_subscribe(B.link.m, NULL, topic, 0);
    }
}

static void write_counts(const char *path)
{
    FILE *f = fopen(path, "w");
    if (!f) {
        fprintf(stderr, "mqtt-bridge: --counts %s: %s\n", path, strerror(errno));
        return;
    }
    fprintf(f, "{\"root\": \"%s\", \"qos\": 0, \"bridge_heartbeats\": %ld, \"bad_topic\": %ld, "
               "\"publish_failed\": %ld, \"broker_gaps\": %ld, \"broker_gap_total_s\": %.3f, "
               "\"broker_gap_worst_s\": %.3f, \"topics\": {", B.root, B.beats, B.bad_topic, B.publish_failed,
            B.link.gaps, B.link.gap_total_s, B.link.gap_worst_s);
    int first = 1;
    for (int id = 1; id <= MAX_ID; id++)
        for (int k = 0; B.r[id].on && k < T_COUNT; k++) {
            fprintf(f, "%s\n  \"R%02d/%s\": {\"messages\": %ld, \"bad\": %ld}", first ? "" : ",", id, KIND[k],
                    B.r[id].msgs[k], B.r[id].bad[k]);
            first = 0;
        }
    fprintf(f, "}}\n");
    fclose(f);
}

static int bad_usage(const char *what)
{
    return cli_refuse("mqtt-bridge", USAGE, what);
}

int main(int argc, char **argv)
{
    const char *root = NULL, *ids = NULL, *counts = NULL;
    const char *url = getenv("LCM_DEFAULT_URL");
    mqtt_opts_t mo = MQTT_OPTS_DEFAULT;
    const cli_opt_t opts[] = {
        { .name = "--quiet", .flag = &B.quiet }, MQTT_OPT_ROWS(&mo), { .name = "--ids", .str = &ids },
        { .name = "--root", .str = &root }, { .name = "--counts", .str = &counts }, { .name = "--lcm", .str = &url },
        { .name = NULL } };
    int parsed = cli_options(argc, argv, "mqtt-bridge", USAGE, opts);
    if (parsed >= 0)
        return parsed;
    if (!ids || !root || !mo.cred)
        return bad_usage("--ids, --root and --cred are required");
    if (strlen(root) == 0 || strlen(root) > 48 || strpbrk(root, "+#"))
        return bad_usage("--root: 1..48 characters, no MQTT wildcards");
    for (const char *p = ids; *p;) {
        char *end;
        long n = strtol(p, &end, 10);
        if (end == p || n < 1 || n > MAX_ID || (*end && *end != ','))
            return bad_usage("--ids: robot numbers 1..99, comma-separated");
        B.r[n].on = 1;
        p = *end ? end + 1 : end;
    }
    snprintf(B.root, sizeof B.root, "%s", root);
    B.root_len = (int)strlen(B.root);
    if (bus_auth_start("MQTT_BRIDGE", "mqtt-bridge"))
        return 2;
    B.lcm = lcm_create(url);
    if (!B.lcm) {
        fprintf(stderr, "mqtt-bridge: cannot open LCM at %s\n", url ? url : "(default)");
        return 3;
    }
    bus_subscribe(B.lcm, "TASK_R.*", on_lcm, NULL);
    bus_subscribe(B.lcm, "POSE_FIX_R.*", on_lcm, NULL);
    bus_subscribe(B.lcm, "RADIO_R.*", on_lcm, NULL);
    bus_subscribe(B.lcm, "FORMATION_CMD", on_lcm, NULL);
    signal(SIGINT, on_signal);
    signal(SIGTERM, on_signal);
    signal(SIGPIPE, SIG_IGN);
    int rc = mqtt_link_open(&B.link, "mqtt-bridge", "cc-bridge", &mo, B.quiet, on_message, on_up, NULL, NULL);
    if (rc)
        return rc;
    double beat_s = 0;
    const double start_s = B.link.start_s;
    for (int id = 1; id <= MAX_ID; id++)
        B.r[id].beat_s = start_s;
    while (!stop && !B.link.refused) {
        struct pollfd p = { lcm_get_fileno(B.lcm), POLLIN, 0 };
        if (poll(&p, 1, 2) < 0 && errno != EINTR)
            break;
        if ((p.revents & POLLIN) && lcm_handle(B.lcm) != 0) {
            fprintf(stderr, "mqtt-bridge: LCM receive failed\n");
            break;
        }
        double now = mqtt_wall_s();
        mqtt_link_step(&B.link);
        if (B.link.up == 1 && now >= beat_s) {
            uint8_t beat[8];
            uint64_t ms = (uint64_t)((now - start_s) * 1000.0);
            for (int i = 0; i < 8; i++)
                beat[i] = (uint8_t)(ms >> (56 - 8 * i));
            char topic[96];
            snprintf(topic, sizeof topic, "%s/cc/heartbeat", B.root);
            if (mqtt_link_publish(&B.link, topic, beat, sizeof beat) == 0)
                B.beats++;
            beat_s = now + BEAT_MS * 1e-3;
        }
        for (int id = 1; id <= MAX_ID; id++)
            if (B.r[id].on && !B.r[id].beat_lost && now - B.r[id].beat_s > RELAY_LOST_S) {
                B.r[id].beat_lost = 1;
                if (!B.quiet)
                    fprintf(stderr, "mqtt-bridge: R%02d's relay silent for %.1f s (no heartbeat)\n", id,
                            now - B.r[id].beat_s);
            }
    }
    rc = B.link.refused ? 3 : 0;
    if (counts)
        write_counts(counts);
    if (!B.quiet)
        for (int id = 1; id <= MAX_ID; id++)
            if (B.r[id].on)
                fprintf(stderr, "mqtt-bridge: R%02d: %ld statuses and %ld broadcasts up (%ld + %ld bad), %ld tasks, "
                        "%ld pose fixes, %ld peers' broadcasts down; %ld relay heartbeats\n", id,
                        B.r[id].msgs[T_STATUS], B.r[id].msgs[T_RADIO], B.r[id].bad[T_STATUS], B.r[id].bad[T_RADIO],
                        B.r[id].msgs[T_TASK], B.r[id].msgs[T_POSE_FIX], B.r[id].msgs[T_PEERS],
                        B.r[id].msgs[T_HEARTBEAT]);
    mqtt_link_close(&B.link);
    lcm_destroy(B.lcm);
    return rc;
}
