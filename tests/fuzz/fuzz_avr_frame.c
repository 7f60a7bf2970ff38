/* fuzz_avr_frame: the AVR radio's frame parser (proto/avr_frame.c,
 * plain C) on arbitrary bytes: every frame it accepts has a length within
 * AVR_FRAME_MAX_PAYLOAD, and it never reads or writes out of bounds. */
#include <stdint.h>
#include <stdlib.h>

#include "avr_frame.h"

int LLVMFuzzerTestOneInput(const uint8_t *data, size_t size)
{
    avr_frame_parser_t p;
    avr_frame_parser_init(&p);
    for (size_t i = 0; i < size; i++)
        if (avr_frame_parse_byte(&p, data[i]) == 1 && p.len > AVR_FRAME_MAX_PAYLOAD)
            abort();
    return 0;
}
