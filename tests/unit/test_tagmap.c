/* test_tagmap: CMocka unit tests of firmware/core/tagmap: the RFID tag map
 * (sorted insert, lookup hit and miss, id 0, duplicates, full map, the
 * TAGMAP_CAPACITY limit, int16 range, a constant table with and without an
 * entry reader) and A2 pose rectification (estimate reset to the tag
 * centre, heading kept, with and without the reader's offset ahead of the
 * axle). Needs only the core and cmocka.
 */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <math.h>
#include <cmocka.h>

#include "assert_near.h"

#include "tagmap.h"
#include "err.h"

#define PI_F 3.14159265f

/* a map of three tags added out of order: 30 (-100, 2000), 10 (170, 85), 20 (0, -5) */
static void three_tags(tagmap_t *m, tagmap_entry_t *storage, uint16_t capacity)
{
    assert_int_equal(tagmap_init(m, storage, capacity), ERR_OK);
    assert_int_equal(tagmap_add(m, 30, -100, 2000), ERR_OK);
    assert_int_equal(tagmap_add(m, 10, 170, 85), ERR_OK);
    assert_int_equal(tagmap_add(m, 20, 0, -5), ERR_OK);
}

static void test_init_rejects_bad_args(void **state)
{
    tagmap_t m;
    tagmap_entry_t s[TAGMAP_CAPACITY + 1];
    (void)state;
    /* GIVEN no storage, capacity 0, capacity TAGMAP_CAPACITY + 1
     * WHEN tagmap_init is called THEN each is ERR_INVAL; TAGMAP_CAPACITY is fine */
    assert_int_equal(tagmap_init(&m, NULL, 4), ERR_INVAL);
    assert_int_equal(tagmap_init(&m, s, 0), ERR_INVAL);
    assert_int_equal(tagmap_init(&m, s, TAGMAP_CAPACITY + 1), ERR_INVAL);
    assert_int_equal(tagmap_init(&m, s, TAGMAP_CAPACITY), ERR_OK);
    assert_int_equal(m.count, 0);
    assert_int_equal(m.capacity, TAGMAP_CAPACITY);
    assert_int_equal(TAGMAP_CAPACITY, 128);
}

static void test_find_hit_and_sorted(void **state)
{
    tagmap_t m;
    tagmap_entry_t s[4];
    int32_t x = 0, y = 0;
    (void)state;
    /* GIVEN tags 30, 10, 20 added in that order */
    three_tags(&m, s, 4);
    /* THEN the storage is sorted by id */
    assert_int_equal(m.count, 3);
    assert_int_equal(s[0].id, 10);
    assert_int_equal(s[1].id, 20);
    assert_int_equal(s[2].id, 30);
    /* WHEN each is looked up THEN it is found at its centre */
    assert_int_equal(tagmap_find(&m, 20, &x, &y), 1);
    assert_int_equal(x, 0);
    assert_int_equal(y, -5);
    assert_int_equal(tagmap_find(&m, 10, &x, &y), 1);
    assert_int_equal(x, 170);
    assert_int_equal(y, 85);
    assert_int_equal(tagmap_find(&m, 30, &x, &y), 1);
    assert_int_equal(x, -100);
    assert_int_equal(y, 2000);
}

static void test_find_miss(void **state)
{
    tagmap_t m;
    tagmap_entry_t s[4];
    int32_t x = 1234, y = 5678;
    (void)state;
    /* GIVEN tags 10, 20, 30
     * WHEN ids 5, 15, 25, 35, 65535 and 0 (no tag) are looked up
     * THEN each misses and the outputs are untouched */
    three_tags(&m, s, 4);
    assert_int_equal(tagmap_find(&m, 5, &x, &y), 0);
    assert_int_equal(tagmap_find(&m, 15, &x, &y), 0);
    assert_int_equal(tagmap_find(&m, 25, &x, &y), 0);
    assert_int_equal(tagmap_find(&m, 35, &x, &y), 0);
    assert_int_equal(tagmap_find(&m, 65535, &x, &y), 0);
    assert_int_equal(tagmap_find(&m, TAGMAP_NO_TAG, &x, &y), 0);
    assert_int_equal(x, 1234);
    assert_int_equal(y, 5678);
    /* AND an empty map misses everything */
    assert_int_equal(tagmap_init(&m, s, 4), ERR_OK);
    assert_int_equal(tagmap_find(&m, 10, &x, &y), 0);
}

static void test_add_refuses_zero_duplicate_range(void **state)
{
    tagmap_t m;
    tagmap_entry_t s[8];
    int32_t x = 0, y = 0;
    (void)state;
    /* GIVEN tags 10, 20, 30 */
    three_tags(&m, s, 8);
    /* WHEN id 0 or the existing id 20 is added THEN ERR_INVAL, map unchanged */
    assert_int_equal(tagmap_add(&m, 0, 1, 1), ERR_INVAL);
    assert_int_equal(tagmap_add(&m, 20, 999, 999), ERR_INVAL);
    assert_int_equal(m.count, 3);
    assert_int_equal(tagmap_find(&m, 20, &x, &y), 1);
    assert_int_equal(x, 0);
    assert_int_equal(y, -5);
    /* WHEN a centre is outside int16 mm THEN ERR_RANGE; the limits themselves fit */
    assert_int_equal(tagmap_add(&m, 40, 32768, 0), ERR_RANGE);
    assert_int_equal(tagmap_add(&m, 40, 0, -32769), ERR_RANGE);
    assert_int_equal(m.count, 3);
    assert_int_equal(tagmap_add(&m, 40, 32767, -32768), ERR_OK);
    assert_int_equal(tagmap_find(&m, 40, &x, &y), 1);
    assert_int_equal(x, 32767);
    assert_int_equal(y, -32768);
}

static void test_full_map(void **state)
{
    tagmap_t m;
    tagmap_entry_t s[3];
    int32_t x = 0, y = 0;
    (void)state;
    /* GIVEN a map of capacity 3 holding tags 10, 20, 30 */
    three_tags(&m, s, 3);
    /* WHEN a fourth tag is added THEN ERR_FULL and the map is unchanged */
    assert_int_equal(tagmap_add(&m, 15, 1, 2), ERR_FULL);
    assert_int_equal(m.count, 3);
    assert_int_equal(tagmap_find(&m, 15, &x, &y), 0);
    assert_int_equal(tagmap_find(&m, 30, &x, &y), 1);
    /* AND a duplicate is still reported as a duplicate, not as full */
    assert_int_equal(tagmap_add(&m, 10, 1, 2), ERR_INVAL);
}

static void test_capacity_128(void **state)
{
    tagmap_t m;
    tagmap_entry_t s[TAGMAP_CAPACITY];
    int32_t x = 0, y = 0;
    uint16_t id;
    (void)state;
    /* GIVEN a map of TAGMAP_CAPACITY = 128 entries
     * WHEN ids 128..1 are added in descending order (the worst case for the
     * sorted insert), tag i at (10 i, -i) mm */
    assert_int_equal(tagmap_init(&m, s, TAGMAP_CAPACITY), ERR_OK);
    for (id = TAGMAP_CAPACITY; id >= 1; id--)
        assert_int_equal(tagmap_add(&m, id, 10 * (int32_t)id, -(int32_t)id), ERR_OK);
    /* THEN all 128 are found at their centres, and a 129th is ERR_FULL */
    for (id = 1; id <= TAGMAP_CAPACITY; id++) {
        assert_int_equal(tagmap_find(&m, id, &x, &y), 1);
        assert_int_equal(x, 10 * (int32_t)id);
        assert_int_equal(y, -(int32_t)id);
    }
    assert_int_equal(tagmap_find(&m, TAGMAP_CAPACITY + 1, &x, &y), 0);
    assert_int_equal(tagmap_add(&m, 500, 0, 0), ERR_FULL);
}

static int reads;   /* entry reader calls (test-only state) */
static void counting_reader(const tagmap_entry_t *src, tagmap_entry_t *dst)
{
    reads++;
    *dst = *src;
}

static void test_const_table(void **state)
{
    static const tagmap_entry_t table[] = { {3, 85, 85}, {7, 255, 85}, {9, 425, 255} };
    static const tagmap_entry_t unsorted[] = { {3, 0, 0}, {2, 0, 0} };
    static const tagmap_entry_t dup[] = { {3, 0, 0}, {3, 0, 0} };
    static const tagmap_entry_t zero[] = { {0, 0, 0}, {3, 0, 0} };
    tagmap_t m;
    int32_t x = 0, y = 0;
    (void)state;
    /* GIVEN a sorted constant table of tags 3, 7, 9 */
    assert_int_equal(tagmap_init_table(&m, table, 3, NULL), ERR_OK);
    /* WHEN tag 7 and tag 8 are looked up THEN 7 hits at (255, 85), 8 misses */
    assert_int_equal(tagmap_find(&m, 7, &x, &y), 1);
    assert_int_equal(x, 255);
    assert_int_equal(y, 85);
    assert_int_equal(tagmap_find(&m, 8, &x, &y), 0);
    /* AND the table is read-only: a new tag is ERR_FULL, an existing one ERR_INVAL */
    assert_int_equal(tagmap_add(&m, 8, 0, 0), ERR_FULL);
    assert_int_equal(tagmap_add(&m, 9, 0, 0), ERR_INVAL);
    /* GIVEN the same table through an entry reader (as PROGMEM on the AVR)
     * WHEN tag 9 is looked up THEN it hits, read through the reader only */
    reads = 0;
    assert_int_equal(tagmap_init_table(&m, table, 3, counting_reader), ERR_OK);
    assert_int_equal(reads, 3);              /* the validation pass */
    reads = 0;
    assert_int_equal(tagmap_find(&m, 9, &x, &y), 1);
    assert_int_equal(x, 425);
    assert_int_equal(y, 255);
    assert_true(reads >= 1 && reads <= 3);   /* binary search + the copy-out */
    /* WHEN tables are unsorted, duplicated, hold id 0, too long or NULL
     * THEN ERR_INVAL; an empty table is fine */
    assert_int_equal(tagmap_init_table(&m, unsorted, 2, NULL), ERR_INVAL);
    assert_int_equal(tagmap_init_table(&m, dup, 2, NULL), ERR_INVAL);
    assert_int_equal(tagmap_init_table(&m, zero, 2, NULL), ERR_INVAL);
    assert_int_equal(tagmap_init_table(&m, table, TAGMAP_CAPACITY + 1, NULL), ERR_INVAL);
    assert_int_equal(tagmap_init_table(&m, NULL, 1, NULL), ERR_INVAL);
    assert_int_equal(tagmap_init_table(&m, NULL, 0, NULL), ERR_OK);
    assert_int_equal(tagmap_find(&m, 3, &x, &y), 0);
}

static void test_rectify_no_offset(void **state)
{
    tagmap_t m;
    tagmap_entry_t s[4];
    float x = 1012.3f, y = 488.0f, theta = 0.7f;
    (void)state;
    /* GIVEN tag 7 at (1000, 500) mm and an estimate (1012.3, 488.0, 0.7 rad)
     * WHEN tag 7 is read with the reader on the axle (offset 0)
     * THEN the estimate is the tag centre and the heading is kept */
    assert_int_equal(tagmap_init(&m, s, 4), ERR_OK);
    assert_int_equal(tagmap_add(&m, 7, 1000, 500), ERR_OK);
    assert_int_equal(tagmap_rectify(&m, 7, 0.0f, theta, &x, &y), 1);
    assert_near(x, 1000.0f, 1e-4f);
    assert_near(y, 500.0f, 1e-4f);
    assert_near(theta, 0.7f, 0.0f);
}

static void test_rectify_reader_offset(void **state)
{
    tagmap_t m;
    tagmap_entry_t s[4];
    float x, y;
    (void)state;
    assert_int_equal(tagmap_init(&m, s, 4), ERR_OK);
    assert_int_equal(tagmap_add(&m, 7, 1000, 500), ERR_OK);
    /* GIVEN tag 7 at (1000, 500) and a reader 80 mm ahead of the axle
     * WHEN it is read heading E (0) THEN the axle is 80 mm west: (920, 500) */
    x = 0.0f; y = 0.0f;
    assert_int_equal(tagmap_rectify(&m, 7, 80.0f, 0.0f, &x, &y), 1);
    assert_near(x, 920.0f, 1e-3f);
    assert_near(y, 500.0f, 1e-3f);
    /* WHEN read heading N (pi/2) THEN the axle is 80 mm south: (1000, 420) */
    assert_int_equal(tagmap_rectify(&m, 7, 80.0f, PI_F / 2.0f, &x, &y), 1);
    assert_near(x, 1000.0f, 1e-3f);
    assert_near(y, 420.0f, 1e-3f);
    /* WHEN read heading 30 deg THEN (1000 - 80 cos 30, 500 - 80 sin 30) = (930.718, 460) */
    assert_int_equal(tagmap_rectify(&m, 7, 80.0f, PI_F / 6.0f, &x, &y), 1);
    assert_near(x, 930.718f, 1e-3f);
    assert_near(y, 460.0f, 1e-3f);
    /* GIVEN a reader 50 mm behind the axle (offset -50), heading W (pi)
     * THEN the axle is 50 mm west of the tag: (950, 500) */
    assert_int_equal(tagmap_rectify(&m, 7, -50.0f, PI_F, &x, &y), 1);
    assert_near(x, 950.0f, 1e-3f);
    assert_near(y, 500.0f, 1e-3f);
}

static void test_rectify_unknown_tag(void **state)
{
    tagmap_t m;
    tagmap_entry_t s[4];
    float x = 12.5f, y = -7.25f;
    (void)state;
    /* GIVEN tag 7 only
     * WHEN tag 8, or "no tag" (0), is read
     * THEN 0 is returned and the estimate is untouched */
    assert_int_equal(tagmap_init(&m, s, 4), ERR_OK);
    assert_int_equal(tagmap_add(&m, 7, 1000, 500), ERR_OK);
    assert_int_equal(tagmap_rectify(&m, 8, 80.0f, 0.0f, &x, &y), 0);
    assert_int_equal(tagmap_rectify(&m, TAGMAP_NO_TAG, 80.0f, 0.0f, &x, &y), 0);
    assert_near(x, 12.5f, 0.0f);
    assert_near(y, -7.25f, 0.0f);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_init_rejects_bad_args),
        cmocka_unit_test(test_find_hit_and_sorted),
        cmocka_unit_test(test_find_miss),
        cmocka_unit_test(test_add_refuses_zero_duplicate_range),
        cmocka_unit_test(test_full_map),
        cmocka_unit_test(test_capacity_128),
        cmocka_unit_test(test_const_table),
        cmocka_unit_test(test_rectify_no_offset),
        cmocka_unit_test(test_rectify_reader_offset),
        cmocka_unit_test(test_rectify_unknown_tag),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
