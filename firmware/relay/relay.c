/* relay: see relay.h. */
#include "relay.h"

#include "err.h"
#include "frame_check.h"
#include "radio_table.h"   /* hal_channel_t: the frame channel numbers */

static const char *const DOWN[RELAY_DOWN_COUNT] = { "task", "pose_fix", "peers", "formation" };
#if RADIO_FORMATION   /* the table has the row (was ROBOT_COORD, which no build defines since the modes) */
#define FORMATION_CH HAL_CH_FORMATION
#else
#define FORMATION_CH HAL_CH_COUNT   /* no such row: refused by frame_check */
#endif
static const uint8_t DOWN_CH[RELAY_DOWN_COUNT] = { HAL_CH_TASK, HAL_CH_POSE_FIX, HAL_CH_PEER, FORMATION_CH };

static uint8_t put(char *out, uint8_t at, const char *s)
{
    while (*s && at < RELAY_TOPIC_LEN - 1)
        out[at++] = *s++;
    out[at] = 0;
    return at;
}

int relay_init(relay_t *r, const relay_hal_t *hal, uint8_t id, const char *root)
{
    uint8_t n = 0;
    uint16_t i;
    char num[5] = { '/', 'R', 0, 0, 0 };
    while (root[n] && n <= 48)
        n++;
    if (id < 1 || id > 99 || n == 0 || n > 48)
        return ERR_RANGE;
    for (i = 0; i < sizeof *r; i++)
        ((uint8_t *)r)[i] = 0;
    r->hal = hal;
    r->id = id;
    r->root_len = put(r->root, 0, root);
    num[2] = (char)('0' + id / 10);
    num[3] = (char)('0' + id % 10);
    r->robot_len = put(r->robot, put(r->robot, put(r->robot, 0, root), num), "/");
    avr_frame_parser_init(&r->uart);
    hal->motor_enable(hal->ctx, 0);
    return ERR_OK;
}

uint8_t relay_sub_topic(const relay_t *r, uint8_t i, char *out)
{
    if (i < RELAY_DOWN_COUNT)
        return put(out, put(out, 0, r->robot), DOWN[i]);
    if (i == RELAY_DOWN_COUNT)
        return put(out, put(out, 0, r->root), "/cc/heartbeat");
    return 0;
}

void relay_up_topic(const relay_t *r, const char *suffix, char *out)
{
    put(out, put(out, 0, r->robot), suffix);
}

static void publish(relay_t *r, const char *suffix, const uint8_t *data, uint16_t len)
{
    char topic[RELAY_TOPIC_LEN];
    relay_up_topic(r, suffix, topic);
    if (r->hal->publish(r->hal->ctx, topic, data, len) != 0)
        r->n.publish_failed++;
}

static void put32(uint8_t *p, uint32_t v)
{
    p[0] = (uint8_t)(v >> 24);
    p[1] = (uint8_t)(v >> 16);
    p[2] = (uint8_t)(v >> 8);
    p[3] = (uint8_t)v;
}

void relay_connected(relay_t *r, uint8_t up, uint32_t now_ms)
{
    r->connected = up;
    (void)now_ms;
}

void relay_uart_rx(relay_t *r, const uint8_t *data, uint16_t len, uint32_t now_ms)
{
    uint16_t i;
    (void)now_ms;
    for (i = 0; i < len; i++) {
        int got = avr_frame_parse_byte(&r->uart, data[i]);
        if (got < 0) {
            r->n.bad_up++;
        } else if (got == 1) {
            const avr_frame_parser_t *p = &r->uart;
            uint8_t frame[RELAY_FRAME_MAX];
            if (p->len > RELAY_FRAME_MAX - AVR_FRAME_OVERHEAD ||
                frame_check(p->ch, p->buf, p->len, r->id, FRAME_UP) != 0) {
                r->n.bad_up++;
                continue;
            }
            /* the same bytes as on the UART: the frame is carried, not re-encoded */
            uint16_t n = avr_frame_encode(p->ch, p->buf, p->len, frame);
            if (r->connected) {
                publish(r, p->ch == HAL_CH_STATUS ? "status" : "radio", frame, n);
                r->n.up++;
            }
        }
    }
}

/* which down topic (index) topic is; RELAY_DOWN_COUNT for the bridge's
 * heartbeat; -1 for none of ours */
static int down_index(const relay_t *r, const char *topic)
{
    uint8_t i, k;
    for (i = 0; i < r->robot_len; i++)
        if (topic[i] != r->robot[i])
            break;
    if (i == r->robot_len) {
        for (k = 0; k < RELAY_DOWN_COUNT; k++) {
            const char *a = topic + i, *b = DOWN[k];
            while (*a && *a == *b)
                a++, b++;
            if (!*a && !*b)
                return k;
        }
        return -1;
    }
    for (i = 0; i < r->root_len; i++)
        if (topic[i] != r->root[i])
            return -1;
    {
        const char *a = topic + i, *b = "/cc/heartbeat";
        while (*a && *a == *b)
            a++, b++;
        return !*a && !*b ? RELAY_DOWN_COUNT : -1;
    }
}

void relay_message(relay_t *r, const char *topic, const uint8_t *data, uint32_t len, uint32_t now_ms)
{
    int k = down_index(r, topic);
    if (k < 0) {
        r->n.bad_down++;
        return;
    }
    if (k == RELAY_DOWN_COUNT) {   /* the bridge is alive: any payload */
        r->heard_ms = now_ms;
        r->heard = 1;
        return;
    }
    /* exactly one whole frame, on the topic's channel, that checks */
    avr_frame_parser_t p;
    uint32_t i;
    int got = 0;
    if (len < AVR_FRAME_OVERHEAD || len > RELAY_FRAME_MAX) {
        r->n.bad_down++;
        return;
    }
    avr_frame_parser_init(&p);
    for (i = 0; i < len && got == 0; i++)
        got = avr_frame_parse_byte(&p, data[i]);
    if (got != 1 || i != len || data[0] != AVR_FRAME_SYNC || p.ch != DOWN_CH[k] ||
        frame_check(p.ch, p.buf, p.len, r->id, FRAME_DOWN) != 0) {
        r->n.bad_down++;
        return;
    }
    r->heard_ms = now_ms;
    r->heard = 1;
    if (r->count == RELAY_QUEUE) {
        r->n.full++;
        return;
    }
    {
        uint8_t slot = (uint8_t)((r->head + r->count++) % RELAY_QUEUE);
        for (i = 0; i < len; i++)
            r->q[slot][i] = data[i];
        r->qlen[slot] = (uint8_t)len;
    }
}

void relay_poll(relay_t *r, uint32_t now_ms)
{
    uint8_t live = r->heard && (uint32_t)(now_ms - r->heard_ms) < RELAY_SILENCE_MS;
    if (live != r->enabled) {
        r->enabled = live;
        r->hal->motor_enable(r->hal->ctx, live);
        if (!live) {
            r->n.silences++;
            r->n.stale += r->count;   /* commands from before the silence: stale */
            r->count = 0;
        }
    }
    if (r->count && (int32_t)(now_ms - r->next_tx_ms) >= 0) {
        const uint8_t *f = r->q[r->head];
        uint8_t n = r->qlen[r->head];
        if (r->hal->uart_write(r->hal->ctx, f, n) == n)
            r->n.down++;
        else
            r->n.bad_down++;   /* a short write: the robot resyncs on the next sync byte */
        r->head = (uint8_t)((r->head + 1u) % RELAY_QUEUE);
        r->count--;
        /* the bytes' time on the wire (10 bits each), then a robot tick of quiet */
        r->next_tx_ms = now_ms + (uint32_t)n * 10000u / RELAY_UART_BAUD + 1u + RELAY_QUIET_MS;
    }
    if (r->connected && (uint32_t)(now_ms - r->beat_ms) >= RELAY_HEARTBEAT_MS) {
        uint8_t hb[RELAY_HEARTBEAT_LEN];
        r->beat_ms = now_ms;
        put32(hb, now_ms);
        put32(hb + 4, r->n.up);
        put32(hb + 8, r->n.down);
        put32(hb + 12, r->n.bad_up + r->n.bad_down);
        put32(hb + 16, r->n.silences);
        publish(r, "heartbeat", hb, sizeof hb);
        r->n.heartbeats++;
    }
}
