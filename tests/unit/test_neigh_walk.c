/* test_neigh_walk: test_neigh.c's tests on the small table the AVR and the
 * ESP8266 build (NEIGH_MAX 5, no id index: neigh_find() walks the entries),
 * neigh.c compiled into this test with those settings. */
#define NEIGH_MAX 5
#define NEIGH_INDEX 0
#include "neigh.c"
#include "test_neigh.c"
