/* tagmap: the RFID floor-tag map (sorted by id, binary search) and A2 pose
 * rectification. See tagmap.h. */
#include "tagmap.h"
#include "err.h"

#include <math.h>
#include <stddef.h>

/* Entry i of the map, through the flash reader if there is one. */
static void get_entry(const tagmap_t *map, uint8_t i, tagmap_entry_t *e)
{
    if (map->read)
        map->read(&map->entries[i], e);
    else
        *e = map->entries[i];
}

/* Binary search: the index of id if present (*found = 1), else the index
 * where it would be inserted (*found = 0). */
static uint8_t search(const tagmap_t *map, uint16_t id, uint8_t *found)
{
    uint8_t lo = 0, hi = map->count;   /* the answer is in [lo, hi] */
    tagmap_entry_t e;
    while (lo < hi) {
        uint8_t mid = (uint8_t)(lo + (uint8_t)((hi - lo) >> 1));
        get_entry(map, mid, &e);
        if (e.id == id) {
            *found = 1;
            return mid;
        }
        if (e.id < id)
            lo = (uint8_t)(mid + 1u);
        else
            hi = mid;
    }
    *found = 0;
    return lo;
}

int tagmap_init(tagmap_t *map, tagmap_entry_t *storage, uint16_t capacity)
{
    if (!storage || capacity == 0 || capacity > TAGMAP_CAPACITY)
        return ERR_INVAL;
    map->entries = storage;
    map->storage = storage;
    map->read = NULL;
    map->count = 0;
    map->capacity = (uint8_t)capacity;
    return ERR_OK;
}

int tagmap_init_table(tagmap_t *map, const tagmap_entry_t *table, uint16_t count,
                      tagmap_read_fn read)
{
    uint16_t prev = TAGMAP_NO_TAG;
    uint8_t i;
    if ((!table && count > 0) || count > TAGMAP_CAPACITY)
        return ERR_INVAL;
    map->entries = table;
    map->storage = NULL;
    map->read = read;
    map->count = (uint8_t)count;
    map->capacity = (uint8_t)count;
    for (i = 0; i < map->count; i++) {
        tagmap_entry_t e;
        get_entry(map, i, &e);
        if (e.id <= prev) {   /* also refuses id 0 first */
            map->count = 0;
            return ERR_INVAL;
        }
        prev = e.id;
    }
    return ERR_OK;
}

int tagmap_add(tagmap_t *map, uint16_t id, int32_t x_mm, int32_t y_mm)
{
    uint8_t found, at, i;
    if (id == TAGMAP_NO_TAG)
        return ERR_INVAL;
    at = search(map, id, &found);
    if (found)
        return ERR_INVAL;
    if (x_mm < INT16_MIN || x_mm > INT16_MAX || y_mm < INT16_MIN || y_mm > INT16_MAX)
        return ERR_RANGE;
    if (map->count >= map->capacity || !map->storage)
        return ERR_FULL;
    for (i = map->count; i > at; i--)
        map->storage[i] = map->storage[i - 1u];
    map->storage[at].id = id;
    map->storage[at].x_mm = (int16_t)x_mm;
    map->storage[at].y_mm = (int16_t)y_mm;
    map->count++;
    return ERR_OK;
}

int tagmap_find(const tagmap_t *map, uint16_t id, int32_t *x_mm, int32_t *y_mm)
{
    uint8_t found, at;
    tagmap_entry_t e;
    if (id == TAGMAP_NO_TAG)
        return 0;
    at = search(map, id, &found);
    if (!found)
        return 0;
    get_entry(map, at, &e);
    *x_mm = e.x_mm;
    *y_mm = e.y_mm;
    return 1;
}

int tagmap_rectify(const tagmap_t *map, uint16_t tag_id, float reader_offset_mm,
                   float theta_rad, float *x_mm, float *y_mm)
{
    int32_t tx_mm, ty_mm;
    if (!tagmap_find(map, tag_id, &tx_mm, &ty_mm))
        return 0;
    *x_mm = (float)tx_mm - reader_offset_mm * cosf(theta_rad);
    *y_mm = (float)ty_mm - reader_offset_mm * sinf(theta_rad);
    return 1;
}
