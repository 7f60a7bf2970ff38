/* test_neigh: CMocka unit tests of firmware/core/neigh: the neighbour table
 * (last message heard from each peer, its age), newer-only updates with
 * 16-bit sequence wrap, the oldest entry making room when full, bad ids
 * and kinds refused; the id index (NEIGH_INDEX) against a walk of the
 * entries for every id 1..255. Built as it is (libcore: NEIGH_MAX 64, the
 * index) and by test_neigh_walk.c (NEIGH_MAX 5, no index, neigh.c built in). */
#include <stdarg.h>
#include <stddef.h>
#include <stdint.h>
#include <setjmp.h>
#include <cmocka.h>

#include "err.h"
#include "neigh.h"

/* What neigh_get() must say, by a walk of e[0 .. count-1]: the index of id's entry or -1 */
static int walk(const neigh_t *n, uint8_t id)
{
    for (int i = 0; i < n->count; i++)
        if (n->e[i].msg.from_id == id)
            return i;
    return -1;
}

/* Every id 0..255: neigh_get() finds exactly the entries the walk finds, with their message;
 * returns how many ids were found */
static int check_all_ids(const neigh_t *n, uint32_t now_ms)
{
    int found = 0;
    for (int id = 0; id <= NEIGH_ID_MAX; id++) {
        neigh_msg_t got;
        uint32_t age_ms;
        int i = walk(n, (uint8_t)id);
        int rc = neigh_get(n, (uint8_t)id, now_ms, &got, &age_ms);
        if (i < 0) {
            assert_int_equal(rc, ERR_RANGE);
            continue;
        }
        assert_int_equal(rc, ERR_OK);
        assert_int_equal(got.from_id, id);
        assert_int_equal(got.x_mm, n->e[i].msg.x_mm);
        assert_int_equal(age_ms, now_ms - n->e[i].heard_ms);
        found++;
    }
    return found;
}

static neigh_msg_t msg(uint8_t from, int16_t seq, int16_t x_mm)
{
    neigh_msg_t m = { .from_id = from, .kind = NEIGH_KIND_STATE, .slot = -1, .seq = seq,
                      .x_mm = x_mm, .y_mm = 20, .theta_mrad = -1571 };
    return m;
}

static void test_update_and_get(void **state)
{
    neigh_t n;
    neigh_msg_t m = msg(7, 1, 300), got;
    uint32_t age_ms;
    (void)state;
    neigh_init(&n);
    /* GIVEN an empty table THEN nothing from 7 */
    assert_int_equal(neigh_get(&n, 7, 0, &got, &age_ms), ERR_RANGE);
    /* WHEN 7 is heard at 1000 ms THEN at 1250 ms it is there, 250 ms old */
    assert_int_equal(neigh_update(&n, &m, 1000), ERR_OK);
    assert_int_equal(neigh_get(&n, 7, 1250, &got, &age_ms), ERR_OK);
    assert_int_equal(age_ms, 250);
    assert_int_equal(got.x_mm, 300);
    assert_int_equal(got.theta_mrad, -1571);
    /* WHEN 7's seq 2 at 1300 ms THEN it replaces seq 1 (one entry, age 0) */
    m = msg(7, 2, 310);
    assert_int_equal(neigh_update(&n, &m, 1300), ERR_OK);
    assert_int_equal(neigh_get(&n, 7, 1300, &got, &age_ms), ERR_OK);
    assert_int_equal(got.x_mm, 310);
    assert_int_equal(age_ms, 0);
    assert_int_equal(n.count, 1);
}

static void test_repeat_and_older_ignored_with_wrap(void **state)
{
    neigh_t n;
    neigh_msg_t m, got;
    (void)state;
    neigh_init(&n);
    m = msg(3, 32767, 1);
    assert_int_equal(neigh_update(&n, &m, 0), ERR_OK);
    /* GIVEN seq 32767 stored WHEN 32767 again, or 32700 THEN ignored (1) */
    assert_int_equal(neigh_update(&n, &m, 10), 1);
    m = msg(3, 32700, 2);
    assert_int_equal(neigh_update(&n, &m, 20), 1);
    /* WHEN seq -32768 (the wrap: after 32767) THEN taken */
    m = msg(3, -32768, 3);
    assert_int_equal(neigh_update(&n, &m, 30), ERR_OK);
    assert_int_equal(neigh_get(&n, 3, 30, &got, NULL), ERR_OK);
    assert_int_equal(got.x_mm, 3);
}

static void test_full_table_drops_the_oldest(void **state)
{
    neigh_t n;
    neigh_msg_t m;
    uint32_t age_ms;
    (void)state;
    neigh_init(&n);
    /* GIVEN NEIGH_MAX peers heard at 100, 200, ... ms, the first (id 1)
     * heard again last of all, so id 2 is the one heard longest ago */
    for (uint8_t i = 1; i <= NEIGH_MAX; i++) {
        m = msg(i, 0, (int16_t)i);
        assert_int_equal(neigh_update(&n, &m, 100u * i), ERR_OK);
    }
    m = msg(1, 1, 1);
    assert_int_equal(neigh_update(&n, &m, 100u * NEIGH_MAX + 50u), ERR_OK);
    /* WHEN a new peer NEIGH_MAX + 1 arrives THEN it takes 2's entry; 1 and the others stay */
    m = msg(NEIGH_MAX + 1, 0, 50);
    assert_int_equal(neigh_update(&n, &m, 100u * NEIGH_MAX + 60u), ERR_OK);
    assert_int_equal(n.count, NEIGH_MAX);
    assert_int_equal(neigh_get(&n, 2, 0, NULL, NULL), ERR_RANGE);
    assert_int_equal(neigh_get(&n, NEIGH_MAX + 1, 100u * NEIGH_MAX + 60u, NULL, &age_ms), ERR_OK);
    assert_int_equal(age_ms, 0);
    assert_int_equal(neigh_get(&n, 1, 0, NULL, NULL), ERR_OK);
    assert_int_equal(neigh_get(&n, 3, 0, NULL, NULL), ERR_OK);
}

static void test_ids_up_to_255_taken(void **state)
{
    neigh_t n;
    neigh_msg_t m;
    (void)state;
    neigh_init(&n);
    /* GIVEN robots 100 and 255 (ids go to NEIGH_ID_MAX) THEN both are stored and found */
    m = msg(100, 0, 0);
    assert_int_equal(neigh_update(&n, &m, 0), ERR_OK);
    m = msg(NEIGH_ID_MAX, 0, 0);
    assert_int_equal(neigh_update(&n, &m, 0), ERR_OK);
    assert_int_equal(n.count, 2);
    assert_int_equal(neigh_get(&n, 255, 0, NULL, NULL), ERR_OK);
}

static void test_bad_ids_and_kinds_refused(void **state)
{
    neigh_t n;
    neigh_msg_t m;
    (void)state;
    neigh_init(&n);
    /* GIVEN id 0, kinds 0 and 5 THEN ERR_INVAL, nothing stored */
    m = msg(0, 0, 0);
    assert_int_equal(neigh_update(&n, &m, 0), ERR_INVAL);
    m = msg(9, 0, 0);
    m.kind = 0;
    assert_int_equal(neigh_update(&n, &m, 0), ERR_INVAL);
    m.kind = 5;
    assert_int_equal(neigh_update(&n, &m, 0), ERR_INVAL);
    assert_int_equal(n.count, 0);
    /* AND ids 1 and 99, the last kind, are taken */
    m = msg(1, 0, 0);
    assert_int_equal(neigh_update(&n, &m, 0), ERR_OK);
    m = msg(99, 0, 0);
    m.kind = NEIGH_KIND_LEAD_RELEASE;
    assert_int_equal(neigh_update(&n, &m, 0), ERR_OK);
    assert_int_equal(n.count, 2);
}

static void test_every_id_inserted_evicted_and_found(void **state)
{
    neigh_t n;
    neigh_msg_t m;
    (void)state;
    neigh_init(&n);
    /* GIVEN an empty table THEN no id 0..255 is found */
    assert_int_equal(check_all_ids(&n, 0), 0);
    /* WHEN ids 1..255 are heard in turn, id i at 10 i ms THEN after each the table holds
     * min(i, NEIGH_MAX) entries, found by id exactly as by a walk, and the last min(i, NEIGH_MAX) ids
     * heard are the ones held (the oldest makes room) */
    for (int id = 1; id <= NEIGH_ID_MAX; id++) {
        m = msg((uint8_t)id, 0, (int16_t)(3 * id));
        assert_int_equal(neigh_update(&n, &m, 10u * (uint32_t)id), ERR_OK);
        int held = id < NEIGH_MAX ? id : NEIGH_MAX;
        assert_int_equal(n.count, held);
        assert_int_equal(check_all_ids(&n, 10u * (uint32_t)id), held);
        assert_int_equal(neigh_get(&n, (uint8_t)(id - held + 1), 0, NULL, NULL), ERR_OK);
        if (id > held)
            assert_int_equal(neigh_get(&n, (uint8_t)(id - held), 0, NULL, NULL), ERR_RANGE);
    }
    /* AND a repeat of a held id changes nothing, an evicted one heard again comes back */
    m = msg(NEIGH_ID_MAX, 0, 1);
    assert_int_equal(neigh_update(&n, &m, 5000), 1);
    m = msg(1, 7, 11);
    assert_int_equal(neigh_update(&n, &m, 5000), ERR_OK);
    assert_int_equal(n.count, NEIGH_MAX);
    assert_int_equal(check_all_ids(&n, 5000), NEIGH_MAX);
    assert_int_equal(neigh_get(&n, 1, 5000, &m, NULL), ERR_OK);
    assert_int_equal(m.x_mm, 11);
}

static void test_entries_keep_their_order(void **state)
{
    neigh_t n;
    neigh_msg_t m;
    (void)state;
    neigh_init(&n);
    /* GIVEN ids 200, 3, 77 heard in that order and 3 again THEN e[] is 200, 3, 77 (taken order) */
    const uint8_t ids[3] = { 200, 3, 77 };
    for (int k = 0; k < 3; k++) {
        m = msg(ids[k], 0, (int16_t)k);
        assert_int_equal(neigh_update(&n, &m, (uint32_t)k), ERR_OK);
    }
    m = msg(3, 1, 9);
    assert_int_equal(neigh_update(&n, &m, 10), ERR_OK);
    for (int k = 0; k < 3 && k < NEIGH_MAX; k++)
        assert_int_equal(n.e[k].msg.from_id, ids[k]);
    assert_int_equal(check_all_ids(&n, 10), 3 < NEIGH_MAX ? 3 : NEIGH_MAX);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(test_update_and_get),
        cmocka_unit_test(test_repeat_and_older_ignored_with_wrap),
        cmocka_unit_test(test_full_table_drops_the_oldest),
        cmocka_unit_test(test_bad_ids_and_kinds_refused),
        cmocka_unit_test(test_ids_up_to_255_taken),
        cmocka_unit_test(test_every_id_inserted_evicted_and_found),
        cmocka_unit_test(test_entries_keep_their_order),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
