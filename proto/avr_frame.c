/* avr_frame: serial radio framing, parser side (see avr_frame.h). */
#include "avr_frame.h"
#include "err_codes.h"

/* parser states in frame order: the summed bytes (channel, length,
 * payload) are the states after ST_SYNC and before ST_C1 */
enum { ST_SYNC = 0, ST_CH, ST_LEN, ST_PAYLOAD, ST_C1, ST_C2 };

void avr_frame_parser_init(avr_frame_parser_t *p)
{
    p->state = ST_SYNC;
    p->ch = 0;
    p->len = 0;
    p->pos = 0;
    p->c1 = 0;
    p->c2 = 0;
}

void avr_frame_sum(uint8_t *c1, uint8_t *c2, uint8_t b)
{
    /* uint8_t arithmetic wraps: the sums are mod 256 by construction */
    *c1 = (uint8_t)(*c1 + b);
    *c2 = (uint8_t)(*c2 + *c1);
}

int avr_frame_parse_byte(avr_frame_parser_t *p, uint8_t b)
{
    /* the checksum covers channel, length and payload: summed here once
     * for those three states (a too-long length resets the frame, and the
     * sync byte clears the sums, so summing it too is harmless) */
    if (p->state != ST_SYNC && p->state < ST_C1)
        avr_frame_sum(&p->c1, &p->c2, b);
    switch (p->state) {
    case ST_SYNC:
        if (b == AVR_FRAME_SYNC) {
            p->c1 = 0;
            p->c2 = 0;
            p->state = ST_CH;
        }
        return 0;
    case ST_CH:
        p->ch = b;
        p->state = ST_LEN;
        return 0;
    case ST_LEN:
        if (b > AVR_FRAME_MAX_PAYLOAD) {
            p->state = ST_SYNC;
            return ERR_DECODE;
        }
        p->len = b;
        p->pos = 0;
        p->state = b ? ST_PAYLOAD : ST_C1;
        return 0;
    case ST_PAYLOAD:
        p->buf[p->pos++] = b;
        if (p->pos >= p->len)
            p->state = ST_C1;
        return 0;
    case ST_C1:
        if (b != p->c1) {
            p->state = ST_SYNC;
            return ERR_DECODE;
        }
        p->state = ST_C2;
        return 0;
    default:   /* ST_C2 */
        p->state = ST_SYNC;
        return b == p->c2 ? 1 : ERR_DECODE;
    }
}

uint16_t avr_frame_encode(uint8_t ch, const uint8_t *payload, uint8_t len, uint8_t *out)
{
    uint8_t c1 = 0, c2 = 0;
    uint16_t n = 0;
    out[n++] = AVR_FRAME_SYNC;
    out[n++] = ch;
    avr_frame_sum(&c1, &c2, ch);
    out[n++] = len;
    avr_frame_sum(&c1, &c2, len);
    for (uint8_t i = 0; i < len; i++) {
        out[n++] = payload[i];
        avr_frame_sum(&c1, &c2, payload[i]);
    }
    out[n++] = c1;
    out[n++] = c2;
    return n;
}
