/* neigh: what a robot last heard from each peer over the robot-to-robot
 * radio (radio_msg_t, channel RADIO_Rnn), in a small fixed table: the input
 * of the formation laws.
 *
 * The shell (robot_loop) decodes each reception into a neigh_msg_t (integers
 * with units in their names: 1 mm and 1 mrad are finer than any estimate a
 * peer sends, and half the RAM of floats on the AVR) and robot_step() hands
 * it to neigh_update(). A peer's newer message replaces its entry; a repeat
 * or an older one (seq not after the stored one, 16-bit wrap) is ignored.
 * A new peer takes a free entry or, when the table is full, the entry heard
 * longest ago. neigh_get() gives the entry and its age. World frame.
 *
 * Entries stay in the order they were taken (e[0 .. count-1]; an evicted
 * entry's place goes to the newcomer): the modes that walk the table see the
 * same order with or without the index below.
 */
#ifndef NEIGH_H
#define NEIGH_H

#include <stdint.h>

#include "msg_radio_msg.h"

/* Peers remembered. RAM: sizeof(neigh_entry_t) each, 28 B on the host, 25
 * on the AVR. 64: every peer of paper 002's runs (up to 64 robots,
 * robot002.h, all heard by all). The AVR build sets 2 (mk/avr.mk) to fit
 * the ATmega16's 1 KB. */
#ifndef NEIGH_MAX
#define NEIGH_MAX 64
#endif

/* radio_msg_t.KIND_* and ROLE_*: their one definition is
 * lcmtypes/radio_msg_t.lcm (generated into msg_radio_msg.h, proto/msggen.py) */
#define NEIGH_KIND_STATE        MSG_RADIO_MSG_KIND_STATE
#define NEIGH_KIND_LEAD_REQUEST MSG_RADIO_MSG_KIND_LEAD_REQUEST
#define NEIGH_KIND_LEAD_GRANT   MSG_RADIO_MSG_KIND_LEAD_GRANT
#define NEIGH_KIND_LEAD_RELEASE MSG_RADIO_MSG_KIND_LEAD_RELEASE
#define NEIGH_KIND_COMMAND      MSG_RADIO_MSG_KIND_COMMAND   /* a leader's command to peer_id (v, w); not stored here */
#define NEIGH_KIND_FORMATION    MSG_RADIO_MSG_KIND_FORMATION /* paper 000: a robot's formation decision (mode_formation.h); not stored here */
#define NEIGH_ROLE_NONE     MSG_RADIO_MSG_ROLE_NONE
#define NEIGH_ROLE_LEADER   MSG_RADIO_MSG_ROLE_LEADER
#define NEIGH_ROLE_FOLLOWER MSG_RADIO_MSG_ROLE_FOLLOWER
#define NEIGH_ROLE_TARGET   MSG_RADIO_MSG_ROLE_TARGET

#define NEIGH_ID_MAX 255    /* robot ids are 1..255 (SCN_MAX_ROBOT_ID): every uint8 but 0 */

/* An id -> entry index (NEIGH_ID_MAX + 1 bytes): neigh_get() and
 * neigh_update() find a peer in one read instead of a walk of the table.
 * Paper 002's 50-robot runs take 2450 deliveries and 2450 look-ups a tick
 * (docs/scale.md). Worth its 256 B of RAM only for a large table: on by
 * default above 8 entries (the host's 64), off on the AVR (2, 5) and the
 * ESP8266 (8), where the walk is as short as the index is dear. Either way
 * the same answers (tests/unit/test_neigh.c runs both). */
#ifndef NEIGH_INDEX
#define NEIGH_INDEX (NEIGH_MAX > 8)
#endif
typedef char neigh_max_fits_the_index[NEIGH_MAX >= 1 && NEIGH_MAX <= 254 ? 1 : -1];

typedef struct {
    uint8_t from_id;       /* sender robot nn, 1..NEIGH_ID_MAX */
    int8_t  kind;          /* NEIGH_KIND_* */
    int8_t  formation;     /* formation the sender keeps, 0 = none */
    int8_t  slot;          /* sender's slot, -1 = none */
    int8_t  role;          /* NEIGH_ROLE_* */
    int16_t seq;           /* sender's transmission counter, wraps */
    int16_t peer_id;       /* LEAD_*: the robot addressed, 0 = none */
    int16_t arg;           /* kind-specific argument */
    int16_t x_mm, y_mm;    /* sender's pose estimate [mm] */
    int16_t theta_mrad;    /* [mrad], wrapped */
    int16_t v_mm_s;        /* forward speed [mm/s] */
    int16_t w_mrad_s;      /* yaw rate [mrad/s] */
} neigh_msg_t;

typedef struct {
    neigh_msg_t msg;       /* the last message heard from this peer */
    uint32_t heard_ms;     /* robot clock when it was heard [ms] */
} neigh_entry_t;

typedef struct {
#if NEIGH_INDEX
    uint32_t stored;                /* messages stored so far (wraps): a reader that kept the count
                                       knows the table is unchanged while it is the same (robot002) */
#endif
    uint8_t count;                  /* entries in use: e[0 .. count-1] */
    neigh_entry_t e[NEIGH_MAX];
#if NEIGH_INDEX
    uint8_t at[NEIGH_ID_MAX + 1];   /* id -> 1 + its index in e[], 0 = none; only neigh.c writes it */
#endif
} neigh_t;

void neigh_init(neigh_t *n);

/* Take message m, heard at now_ms. ERR_OK if stored, 1 if ignored (a repeat
 * or older than what is stored), ERR_INVAL if from_id is 0 or kind
 * is not a NEIGH_KIND_*. */
int neigh_update(neigh_t *n, const neigh_msg_t *m, uint32_t now_ms);

/* The last message from peer id in *m (may be NULL) and how long ago it
 * was heard [ms] in *age_ms (may be NULL): ERR_OK, or ERR_RANGE if the
 * table holds nothing from id. */
int neigh_get(const neigh_t *n, uint8_t id, uint32_t now_ms, neigh_msg_t *m, uint32_t *age_ms);

#endif
