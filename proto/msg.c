/* msg: see msg.h. */
#include "msg.h"

#include <string.h>

#ifndef __AVR__
#define PROTO_RD(p) (*(p))
#else
#define PROTO_RD(p) pgm_read_byte(p)
#endif

#if PROTO_IN_PLACE
__attribute__((noinline))
int proto_finite(float f)
{
    union { float f; uint32_t u; } v;
    v.f = f;
    return (v.u & 0x7f800000UL) != 0x7f800000UL;
}

/* The AVR: the struct is the wire layout, so each field is reversed where
 * it is (one byte fields stay) */
void proto_reverse(uint8_t *p, const uint8_t *desc, uint8_t n)
{
    while (n-- > 0) {
        uint8_t b = PROTO_RD(desc);
        uint8_t size = (uint8_t)(1u << (b & 3u)), cnt = (uint8_t)((b >> 2) + 1u);
        desc++;
        while (cnt-- > 0) {
            uint8_t *lo = p, *hi = p + size - 1u;
            p += size;
            while (lo < hi) {
                uint8_t t = *lo;
                *lo++ = *hi;
                *hi-- = t;
            }
        }
    }
}
#else
/* One walk for both directions: each primitive is read whole, then
 * written byte-reversed, at C's alignment in the struct. On the hosts
 * (x86-64, AArch64) each size is one load, one byte swap and one store
 * (memcpy: any alignment on either side; the compilers make it one move): a
 * 50-robot run decodes 2450 peer broadcasts a tick (docs/scale.md). Elsewhere
 * (the ESP8266: a byte swap there is a libgcc call its images may not have)
 * the byte loop. */
#if defined(__x86_64__) || defined(__aarch64__)
__attribute__((always_inline)) static inline void proto_swap1(uint8_t *to, const uint8_t *from, uint8_t size)
{
    switch (size) {
    case 1:
        *to = *from;
        break;
    case 2: {
        uint16_t v;
        memcpy(&v, from, 2);
        v = __builtin_bswap16(v);
        memcpy(to, &v, 2);
        break;
    }
    case 4: {
        uint32_t v;
        memcpy(&v, from, 4);
        v = __builtin_bswap32(v);
        memcpy(to, &v, 4);
        break;
    }
    default: {   /* 8: a descriptor's sizes are 1, 2, 4, 8 (two bits) */
        uint64_t v;
        memcpy(&v, from, 8);
        v = __builtin_bswap64(v);
        memcpy(to, &v, 8);
        break;
    }
    }
}
#else
static inline void proto_swap1(uint8_t *to, const uint8_t *from, uint8_t size)
{
    uint8_t t[8], i;
    for (i = 0; i < size; i++)
        t[i] = from[i];
    for (i = 0; i < size; i++)
        to[i] = t[size - 1u - i];
}
#endif

static uint8_t *proto_swap(uint8_t *wire, uint8_t *mem, const uint8_t *desc, uint8_t n, uint8_t to_wire)
{
    unsigned off = 0;
    while (n-- > 0) {
        uint8_t b = PROTO_RD(desc);
        uint8_t size = (uint8_t)(1u << (b & 3u)), cnt = (uint8_t)((b >> 2) + 1u);
        uint8_t a = size < PROTO_MAX_ALIGN ? size : (uint8_t)PROTO_MAX_ALIGN;
        desc++;
        off = (off + a - 1u) & ~(unsigned)(a - 1u);
        if (to_wire)
            while (cnt-- > 0) {
                proto_swap1(wire, mem + off, size);
                wire += size;
                off += size;
            }
        else
            while (cnt-- > 0) {
                proto_swap1(mem + off, wire, size);
                wire += size;
                off += size;
            }
    }
    return wire;
}

void proto_unpack(void *dst, const uint8_t *src, const uint8_t *desc, uint8_t n, uint16_t bytes)
{
    (void)bytes;
    proto_swap((uint8_t *)(uintptr_t)src, dst, desc, n, 0);
}

uint8_t *proto_pack(uint8_t *dst, const void *src, const uint8_t *desc, uint8_t n, uint16_t bytes)
{
    (void)bytes;
    return proto_swap(dst, (uint8_t *)(uintptr_t)src, desc, n, 1);
}
#endif

__attribute__((noinline))   /* one copy (AVR flash) */
uint8_t *proto_put_be(uint8_t *p, uint32_t v, uint8_t n)
{
    while (n-- > 0)
        *p++ = (uint8_t)(v >> (8u * n));
    return p;
}

__attribute__((noinline))
uint32_t proto_get_be(const uint8_t *p, uint8_t n)
{
    uint32_t v = 0;
    while (n-- > 0)
        v = (v << 8) | *p++;
    return v;
}

int proto_hash_is(const uint8_t *p, uint32_t hi, uint32_t lo)
{
    return proto_get_be(p, 4) == hi && proto_get_be(p + 4, 4) == lo;
}

/* long multiplication by 1000, one byte of now_ms at a time from the least
 * significant; the carry stays below 2^18 */
uint8_t *proto_put_utime_ms(uint8_t *p, uint32_t now_ms)
{
    uint32_t carry = 0;
    uint8_t i = 8;
    while (i-- > 0) {
        carry += (uint16_t)((uint8_t)now_ms) * 1000UL;
        now_ms >>= 8;
        p[i] = (uint8_t)carry;
        carry >>= 8;
    }
    return p + 8;
}
