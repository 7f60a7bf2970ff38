/* tagmap: the RFID floor-tag map, and pose rectification on a tag read.
 *
 * Purpose. Paper 000 (docs/algorithms.md A2) lays RFID tags on the floor at
 * known centres. The robot keeps their ids and centres in a tagmap_t; when
 * its reader reports a tag id, tagmap_rectify() looks the tag up and resets
 * the odometric position estimate to the tag centre, corrected for the
 * reader's offset ahead of the axle; the heading estimate is kept.
 *
 * Storage. The map does not own its entries: either
 *   - tagmap_init(): the caller gives RAM storage for up to `capacity`
 *     entries and fills it with tagmap_add(), or
 *   - tagmap_init_table(): the caller gives a constant table (sorted by id,
 *     strictly increasing, no id 0) and its count, e.g. generated from the
 *     scenario; the map is then read-only (tagmap_add() answers ERR_FULL).
 *     On the AVR a plain `const` table is still copied to RAM by the C
 *     start-up code; to keep it in flash declare it PROGMEM and pass a
 *     `read` function that copies one entry out of flash (memcpy_P), see
 *     tagmap_read_fn. NULL = ordinary memory.
 * Cost per entry: 6 bytes (uint16 id + two int16 mm), RAM or flash; the
 * map header itself is 8 bytes on the AVR (12-24 on a host).
 *
 * Order: entries are kept sorted by id and found by binary search. A lookup
 * is at most 8 probes for 128 tags, a fixed and small worst case inside a
 * 10 ms control step, and the duplicate check of tagmap_add() falls out of
 * the same search. Insertion shifts the larger entries up one slot (O(n),
 * 128 * 6 bytes at worst), which happens only while the map is loaded, not
 * in the control loop. A linear map would save ~40 bytes of code but cost
 * up to 128 compares per read and a full scan per add for the duplicate
 * check.
 *
 * Coordinates are int16 millimetres (+-32.767 m, finer than any reader's
 * induction radius); tagmap_add() refuses centres outside that with
 * ERR_RANGE. Tag id 0 is reserved for "no tag read".
 *
 * No heap, no I/O, no statics; all state in the caller's tagmap_t.
 */
#ifndef TAGMAP_H
#define TAGMAP_H

#include <stdint.h>

/* Most tags one map may hold (the scenario loader, common/scenario_sensors.c,
 * refuses scenarios with more). A map's storage may be smaller. */
#define TAGMAP_CAPACITY 128
#if TAGMAP_CAPACITY > 255
#error "TAGMAP_CAPACITY must fit the uint8_t count of tagmap_t"
#endif

/* The reserved id of "no tag". */
#define TAGMAP_NO_TAG 0u

typedef struct {
    uint16_t id;        /* tag id, 1..65535 */
    int16_t x_mm;       /* tag centre, world frame [mm] */
    int16_t y_mm;       /* [mm] */
} tagmap_entry_t;       /* 6 bytes */

/* Copies entry *src (which may be in flash, e.g. PROGMEM on the AVR) to the
 * RAM entry *dst. */
typedef void (*tagmap_read_fn)(const tagmap_entry_t *src, tagmap_entry_t *dst);

typedef struct {
    const tagmap_entry_t *entries; /* sorted by id; not owned, must outlive the map */
    tagmap_entry_t *storage;       /* == entries for a RAM map, NULL for a const table */
    tagmap_read_fn read;           /* entry reader for a flash table, NULL = plain memory */
    uint8_t count;                 /* entries in use [entries] */
    uint8_t capacity;              /* entries the storage holds [entries], <= TAGMAP_CAPACITY */
} tagmap_t;

/* An empty RAM map over storage[0..capacity-1].
 * ERR_OK, or ERR_INVAL if storage is NULL or capacity is 0 or more than
 * TAGMAP_CAPACITY. */
int tagmap_init(tagmap_t *map, tagmap_entry_t *storage, uint16_t capacity);

/* A read-only map over a constant table of count entries, read through
 * `read` (NULL = plain memory). ERR_OK, or ERR_INVAL if table is NULL with
 * count > 0, count > TAGMAP_CAPACITY, or the ids are not strictly
 * increasing from 1 (i.e. unsorted, duplicated or 0). */
int tagmap_init_table(tagmap_t *map, const tagmap_entry_t *table, uint16_t count,
                      tagmap_read_fn read);

/* Add tag id at (x_mm, y_mm) [mm]. ERR_OK; ERR_INVAL for id 0 or an id
 * already in the map; ERR_RANGE if a coordinate is outside int16; ERR_FULL
 * if the map is full (always, for a const table). The map is unchanged on
 * any error. */
int tagmap_add(tagmap_t *map, uint16_t id, int32_t x_mm, int32_t y_mm);

/* Look up tag id: 1 and its centre [mm] in *x_mm, *y_mm if known, else 0
 * and the outputs untouched (id 0 is never known). */
int tagmap_find(const tagmap_t *map, uint16_t id, int32_t *x_mm, int32_t *y_mm);

/* A2 rectification. The reader sits reader_offset_mm ahead of the axle
 * centre along the heading (negative = behind). If tag_id is known, set
 *   *x_mm = x_tag - reader_offset_mm * cos(theta_rad)
 *   *y_mm = y_tag - reader_offset_mm * sin(theta_rad)
 * (the axle position that puts the reader on the tag centre, with the
 * current heading estimate theta_rad, which is kept) and return 1;
 * otherwise return 0 and leave *x_mm, *y_mm untouched. */
int tagmap_rectify(const tagmap_t *map, uint16_t tag_id, float reader_offset_mm,
                   float theta_rad, float *x_mm, float *y_mm);

#endif
