/* msg: the run-time of the generated message code (build/proto/msg_<type>.h,
 * from the .lcm files of lcmtypes/ by proto/msggen.py). Shared by every side: the
 * firmware (AVR, ESP8266, the host robot), the arena, the command center,
 * the bridge and avrsim. No heap, no stdio; portable C99.
 *
 * Wire format: LCM's. The 8-byte type fingerprint, then each field of the
 * .lcm in order, big-endian, floats as their IEEE 754 bits, arrays element
 * by element, nested types without their fingerprint. A generated type has
 * a descriptor, one byte per run of equal-sized primitives in wire order
 * (bits 0-1: log2 of the size, bits 2-7: count - 1); proto_unpack() and
 * proto_pack() walk it, so each type costs a few bytes of flash, not a call
 * per field. The C struct msg_<type>_t has the fields in the same order
 * with C's alignment, which proto_unpack() follows: at most PROTO_MAX_ALIGN
 * (1 on the AVR, so there the struct is the wire layout without its hash
 * and a message is decoded in place: PROTO_IN_PLACE). The generated header
 * asserts the layout at compile time.
 */
#ifndef PROTO_MSG_H
#define PROTO_MSG_H

#include <stddef.h>
#include <stdint.h>

#if !defined(__BYTE_ORDER__) || __BYTE_ORDER__ != __ORDER_LITTLE_ENDIAN__
#error "proto/msg.c converts between the big-endian wire and little-endian memory"
#endif

#ifdef __AVR__
#include <avr/pgmspace.h>
#define PROTO_ROM PROGMEM            /* descriptors stay in flash */
#define PROTO_MAX_ALIGN 1u
#define PROTO_IN_PLACE 1
#else
#define PROTO_ROM
/* the largest alignment C gives a field (int64_t's) */
#define PROTO_MAX_ALIGN ((unsigned)offsetof(struct { char c; int64_t v; }, v))
#define PROTO_IN_PLACE 0
#endif

/* what msg_<type>_decode() returns besides 0 and a check code */
#define PROTO_BAD_LENGTH (-1)        /* shorter than the type's encoded length */
#define PROTO_BAD_HASH   (-2)        /* another type's fingerprint */

/* Fields from the wire at src (bytes long) into the struct at dst, by the
 * descriptor desc[0..n-1] (in flash on the AVR); where the struct is the
 * wire layout (PROTO_IN_PLACE) dst may be src, which the generated code
 * does: the fields are then byte-reversed where they are. */
/* The struct at src onto the wire at dst (bytes long); returns dst's end. */
#if PROTO_IN_PLACE
#include <string.h>
void proto_reverse(uint8_t *p, const uint8_t *desc, uint8_t n);
__attribute__((always_inline))   /* so that dst == src is known and no copy is made */
static inline void proto_unpack(void *dst, const uint8_t *src, const uint8_t *desc, uint8_t n, uint16_t bytes)
{
    if (dst != (const void *)src)
        memcpy(dst, src, bytes);
    proto_reverse((uint8_t *)dst, desc, n);
}
__attribute__((always_inline))
static inline uint8_t *proto_pack(uint8_t *dst, const void *src, const uint8_t *desc, uint8_t n, uint16_t bytes)
{
    if ((const void *)dst != src)
        memcpy(dst, src, bytes);
    proto_reverse(dst, desc, n);
    return dst + bytes;
}
#else
void proto_unpack(void *dst, const uint8_t *src, const uint8_t *desc, uint8_t n, uint16_t bytes);
uint8_t *proto_pack(uint8_t *dst, const void *src, const uint8_t *desc, uint8_t n, uint16_t bytes);
#endif

/* The low n bytes of v at p, most significant first; returns p + n. */
uint8_t *proto_put_be(uint8_t *p, uint32_t v, uint8_t n);
/* n (<= 4) bytes at p, most significant first. */
uint32_t proto_get_be(const uint8_t *p, uint8_t n);
/* 1 if the 8 bytes at p are the fingerprint hi:lo. */
int proto_hash_is(const uint8_t *p, uint32_t hi, uint32_t lo);
/* now_ms * 1000 as LCM's 8-byte big-endian int64 (a utime [us]) at p,
 * without 64-bit arithmetic (the AVR has none in hardware); p + 8. */
uint8_t *proto_put_utime_ms(uint8_t *p, uint32_t now_ms);

/* 1 if f is neither NaN nor infinite (its exponent bits not all set):
 * integer operations only; one copy on the AVR. */
#if PROTO_IN_PLACE
int proto_finite(float f);
#else
static inline int proto_finite(float f)
{
    union { float f; uint32_t u; } v;
    v.f = f;
    return (v.u & 0x7f800000UL) != 0x7f800000UL;
}
#endif
static inline int proto_finite_d(double f) { return f == f && f - f == 0.0; }

/* The utime [us] of an encoded radio message: every radio table type has
 * int64_t utime as its first field, right after the fingerprint
 * (proto/msggen.py refuses a row whose type does not). Host side. */
static inline int64_t proto_get_utime(const uint8_t *msg)
{
    return (int64_t)((uint64_t)proto_get_be(msg + 8, 4) << 32 | proto_get_be(msg + 12, 4));
}

/* n (1, 2 or 4) bytes at p as a signed big-endian integer (host walks). */
static inline long proto_get_be_signed(const uint8_t *p, uint8_t n)
{
    uint32_t v = proto_get_be(p, n);
    return n == 1 ? (long)(int8_t)v : n == 2 ? (long)(int16_t)v : (long)(int32_t)v;
}

#endif
