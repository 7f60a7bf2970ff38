/* fuzz_relay: the ESP8266 relay's frame handling (firmware/relay/relay.c)
 * on arbitrary bytes, through a recording HAL. The input is cut into
 * chunks: a selector byte picks where the chunk goes (bits 0-2: the
 * robot's UART, or a broker message on one of the relay's topics or a
 * foreign one) and the time step (bits 4-7, x 50 ms), a length byte, then
 * that many bytes. Invariants: every write to the UART is exactly one whole
 * frame that checks as a down frame for the robot (proto/frame_check.h),
 * every publish on status / radio is one whole up frame of the robot's
 * own, a heartbeat is RELAY_HEARTBEAT_LEN bytes, and nothing reads or
 * writes out of bounds (ASan, UBSan). */
#include <stdint.h>
#include <stdlib.h>
#include <string.h>

#include "frame_check.h"
#include "relay.h"

static int check_frame(const uint8_t *d, uint16_t len, int up)
{
    avr_frame_parser_t p;
    int got = 0;
    uint16_t i;
    avr_frame_parser_init(&p);
    for (i = 0; i < len && got == 0; i++)
        got = avr_frame_parse_byte(&p, d[i]);
    return got == 1 && i == len && d[0] == AVR_FRAME_SYNC &&
           frame_check(p.ch, p.buf, p.len, 1, (uint8_t)up) == 0;
}

static int pub(void *ctx, const char *topic, const uint8_t *data, uint16_t len)
{
    (void)ctx;
    const char *kind = strrchr(topic, '/');
    if (!kind || strncmp(topic, "ftb/00000000000000ab/R01/", 25) != 0)
        abort();
    if (strcmp(kind, "/heartbeat") == 0) {
        if (len != RELAY_HEARTBEAT_LEN)
            abort();
    } else if (strcmp(kind, "/status") == 0 || strcmp(kind, "/radio") == 0) {
        if (!check_frame(data, len, FRAME_UP))
            abort();
    } else {
        abort();
    }
    return 0;
}

static uint16_t uart(void *ctx, const uint8_t *data, uint16_t len)
{
    (void)ctx;
    if (!check_frame(data, len, FRAME_DOWN))
        abort();
    return len;
}

static void line(void *ctx, uint8_t on) { (void)ctx; (void)on; }

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    static const char *const topics[] = { "ftb/00000000000000ab/R01/task", "ftb/00000000000000ab/R01/pose_fix",
                                          "ftb/00000000000000ab/R01/peers", "ftb/00000000000000ab/R01/formation",
                                          "ftb/00000000000000ab/cc/heartbeat", "ftb/00000000000000ab/R02/task",
                                          "ftb/00000000000000ab/R01/task/x" };
    static const relay_hal_t hal = { pub, uart, line, 0 };
    static relay_t r;
    uint32_t now = 0;
    size_t at = 0;
    if (relay_init(&r, &hal, 1, "ftb/00000000000000ab") != 0)
        abort();
    relay_connected(&r, 1, 0);
    while (at + 2 <= size) {
        uint8_t sel = data[at++];
        size_t n = data[at++];
        if (n > size - at)
            n = size - at;
        now += (uint32_t)(sel >> 4) * 50u;
        if ((sel & 7) == 7)
            relay_uart_rx(&r, data + at, (uint16_t)n, now);
        else
            relay_message(&r, topics[sel & 7], data + at, (uint32_t)n, now);
        relay_poll(&r, now);
        at += n;
    }
    for (int k = 0; k < 20; k++)
        relay_poll(&r, now += 20);
    return 0;
}
