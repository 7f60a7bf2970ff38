/* neigh: see neigh.h. */
#include "neigh.h"
#include "err.h"

#include <string.h>

void neigh_init(neigh_t *n)
{
    memset(n, 0, sizeof *n);
}

/* index of id's entry, or n->count if none */
static uint8_t neigh_find(const neigh_t *n, uint8_t id)
{
#if NEIGH_INDEX
    return n->at[id] ? (uint8_t)(n->at[id] - 1u) : n->count;
#else
    uint8_t i;
    for (i = 0; i < n->count; i++)
        if (n->e[i].msg.from_id == id)
            break;
    return i;
#endif
}

int neigh_update(neigh_t *n, const neigh_msg_t *m, uint32_t now_ms)
{
    uint8_t i, oldest;
    if (m->from_id < 1 || m->kind < NEIGH_KIND_STATE ||   /* a uint8 id is at most NEIGH_ID_MAX */
        m->kind > NEIGH_KIND_LEAD_RELEASE)
        return ERR_INVAL;
    i = neigh_find(n, m->from_id);
    if (i < n->count) {
        /* newer only: seq after the stored one, mod 2^16 */
        if ((int16_t)(uint16_t)((uint16_t)m->seq - (uint16_t)n->e[i].msg.seq) <= 0)
            return 1;
    } else if (n->count < NEIGH_MAX) {
        i = n->count++;
    } else {
        /* full: the entry heard longest ago makes room */
        for (i = 0, oldest = 0; i < NEIGH_MAX; i++)
            if ((uint32_t)(now_ms - n->e[i].heard_ms) > (uint32_t)(now_ms - n->e[oldest].heard_ms))
                oldest = i;
        i = oldest;
#if NEIGH_INDEX
        n->at[n->e[i].msg.from_id] = 0;   /* the evicted peer is no longer found */
#endif
    }
#if NEIGH_INDEX
    n->at[m->from_id] = (uint8_t)(i + 1u);
#endif
    n->e[i].msg = *m;
    n->e[i].heard_ms = now_ms;
#if NEIGH_INDEX
    n->stored++;
#endif
    return ERR_OK;
}

int neigh_get(const neigh_t *n, uint8_t id, uint32_t now_ms, neigh_msg_t *m, uint32_t *age_ms)
{
    uint8_t i = neigh_find(n, id);
    if (i >= n->count)
        return ERR_RANGE;
    if (m)
        *m = n->e[i].msg;
    if (age_ms)
        *age_ms = now_ms - n->e[i].heard_ms;
    return ERR_OK;
}
