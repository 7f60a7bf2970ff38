/* avr_frame: framing of LCM messages on the robot's serial radio link.
 *
 * One frame on the wire (all bytes, no escaping):
 *   0xA5 | channel id (hal_channel_t: a row of radio_table.h) | length n |
 *   n payload bytes | c1 | c2
 * The payload is the LCM-encoded message (hash + fields), n <= 255.
 * c1, c2 are a Fletcher-style checksum over (channel, length, payload),
 * both sums mod 256 (not Fletcher-16's mod 255: no reduction step, so it
 * is a few instructions per byte on the AVR; it still catches every
 * single-byte error and most swaps and bursts):
 *   c1 = sum of bytes, c2 = sum of the running c1, sent c1 first.
 * A receiver hunts for 0xA5, so after a lost or bad byte it resynchronises
 * on the next sync byte; a wrong checksum or an over-long frame drops the
 * frame. Portable C (no registers), so host tests and fuzz targets can use
 * the parser: all its state is in the caller's avr_frame_parser_t.
 */
#ifndef AVR_FRAME_H
#define AVR_FRAME_H

#include <stdint.h>

#include "radio_table.h"

#define AVR_FRAME_SYNC 0xA5u
/* Largest payload the parser takes [bytes]: on the robot the longest
 * message it takes (radio_table.h; ftb_radio_msg_t, 48 B), its RAM cost; a
 * host that reads the robot's frames (tests/avr/avr_sim_check.c) sets 255. */
#ifndef AVR_FRAME_MAX_PAYLOAD
#define AVR_FRAME_MAX_PAYLOAD ((uint8_t)RADIO_RX_MAX_LEN)
#endif
/* Bytes a frame adds to its payload: sync, channel, length, 2 checksum. */
#define AVR_FRAME_OVERHEAD 5u

typedef struct {
    uint8_t state;                          /* parser state (internal) */
    uint8_t ch;                             /* channel of the frame being read / read */
    uint8_t len;                            /* its payload length [bytes] */
    uint8_t pos;                            /* payload bytes read so far [bytes] */
    uint8_t c1, c2;                         /* running checksum sums */
    uint8_t buf[AVR_FRAME_MAX_PAYLOAD];     /* payload of the frame */
} avr_frame_parser_t;

void avr_frame_parser_init(avr_frame_parser_t *p);

/* Feed one received byte. Returns 1 when a complete frame with a good
 * checksum has just ended (p->ch, p->len, p->buf hold it until the next
 * byte), 0 while more is needed, ERR_DECODE when a frame was dropped
 * (bad checksum or too long). */
int avr_frame_parse_byte(avr_frame_parser_t *p, uint8_t b);

/* Checksum step over one byte, sums mod 256. */
void avr_frame_sum(uint8_t *c1, uint8_t *c2, uint8_t b);

/* Write the whole frame of a payload (len bytes on channel ch) into out,
 * which holds len + AVR_FRAME_OVERHEAD bytes; returns the frame's length.
 * For senders that write a frame at once (ESP8266, the serial bridge). */
uint16_t avr_frame_encode(uint8_t ch, const uint8_t *payload, uint8_t len, uint8_t *out);

#endif
