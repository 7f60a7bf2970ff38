/* formation: slot offsets, acquaintance nets and eq 9 (paper 000 A3).
 * See formation.h. The built-in shapes are computed rather than tabled: on
 * the AVR a const table lives in RAM. */
#include "formation.h"
#include "err.h"

#include <math.h>

#define SPACING_MAX_MM 8000.0f   /* 2 * 2 * 8000 < 32767: every offset fits int16_t */

/* nets of the built-in shapes, slot i's mask in byte i (see formation.h) */
#define NET_LINE    0x02010906UL   /* 4-2-3-5: 0:{1,2} 1:{0,3} 2:{0} 3:{1} */
#define NET_COLUMN  0x040A0502UL   /* 2-3-4-5: 0:{1} 1:{0,2} 2:{1,3} 3:{2} */
#define NET_WEDGE   0x02010906UL   /* 2-3, 2-4, 3-5: the line's graph */
#define NET_DIAMOND 0x070B0D0EUL   /* every pair */

int formation_make(formation_shape_t *out, uint8_t kind, const formation_cfg_t *cfg)
{
    uint32_t nets;
    float s = cfg->spacing_mm, sc = cfg->column_spacing_mm;
    uint8_t i;
    if (kind < FORMATION_LINE || kind > FORMATION_DIAMOND)
        return ERR_KIND;
    if (!(s >= 1.0f && s <= SPACING_MAX_MM && sc >= 1.0f && sc <= SPACING_MAX_MM))
        return ERR_INVAL;
    nets = kind == FORMATION_LINE ? NET_LINE : kind == FORMATION_COLUMN ? NET_COLUMN
         : kind == FORMATION_WEDGE ? NET_WEDGE : NET_DIAMOND;
    out->kind = kind;
    out->n_slots = FORMATION_BUILTIN_SLOTS;
    for (i = 0; i < FORMATION_MAX_SLOTS; i++) {
        float rank = (float)(i / 2u + 1u);          /* 1 for slots 0, 1; 2 for 2, 3 */
        float side = (i & 1u) ? 1.0f : -1.0f;       /* even slots right, odd left */
        float fwd = 0.0f, left = 0.0f;
        if (i >= FORMATION_BUILTIN_SLOTS) {
            out->offset[i].forward_mm = 0;
            out->offset[i].left_mm = 0;
            out->net[i] = 0;
            continue;
        }
        switch (kind) {
        case FORMATION_LINE:   left = side * rank * s; break;
        case FORMATION_COLUMN: fwd = -(float)(i + 1u) * sc; break;
        case FORMATION_WEDGE:  fwd = -rank * s; left = side * rank * s; break;
        default: /* DIAMOND: slots 0, 1 as the wedge; 2 at (-2s, 0), 3 at (-s, 0) */
            if (i < 2u) { fwd = -s; left = side * s; }
            else fwd = i == 2u ? -2.0f * s : -s;
            break;
        }
        out->offset[i].forward_mm = (int16_t)lroundf(fwd);
        out->offset[i].left_mm = (int16_t)lroundf(left);
        out->net[i] = (uint8_t)(nets >> (8u * i));
    }
    return ERR_OK;
}

int formation_make_custom(formation_shape_t *out, const formation_offset_t *offsets,
                          uint8_t n, const uint8_t *net)
{
    uint8_t i, j;
    if (n < 1u || n > FORMATION_MAX_SLOTS)
        return ERR_INVAL;
    if (net) {
        for (i = 0; i < n; i++) {
            if ((net[i] >> n) != 0u || (net[i] & (1u << i)))
                return ERR_INVAL;           /* names a slot beyond n, or itself */
            for (j = 0; j < n; j++)
                if (((net[i] >> j) & 1u) != ((net[j] >> i) & 1u))
                    return ERR_INVAL;       /* i hears j but j does not hear i */
        }
    }
    out->kind = FORMATION_CUSTOM;
    out->n_slots = n;
    for (i = 0; i < FORMATION_MAX_SLOTS; i++) {
        if (i < n) {
            out->offset[i] = offsets[i];
            out->net[i] = net ? net[i]
                : (uint8_t)(((i > 0u) ? (1u << (i - 1u)) : 0u) | ((i + 1u < n) ? (1u << (i + 1u)) : 0u));
        } else {
            out->offset[i].forward_mm = 0;
            out->offset[i].left_mm = 0;
            out->net[i] = 0;
        }
    }
    return ERR_OK;
}

int formation_desired(const formation_shape_t *s, uint8_t slot, float x_t_mm, float y_t_mm,
                      float theta_t_rad, float *x_d_mm, float *y_d_mm)
{
    return formation_desired_cs(s, slot, x_t_mm, y_t_mm, cosf(theta_t_rad), sinf(theta_t_rad), x_d_mm, y_d_mm);
}

int formation_desired_cs(const formation_shape_t *s, uint8_t slot, float x_t_mm, float y_t_mm, float cos_t,
                         float sin_t, float *x_d_mm, float *y_d_mm)
{
    float a, b;
    if (slot >= s->n_slots)
        return ERR_INVAL;
    a = (float)s->offset[slot].forward_mm;
    b = (float)s->offset[slot].left_mm;
    /* eq 9: d*cos(theta_T + beta) = a*cos(theta_T) - b*sin(theta_T), and likewise for y */
    *x_d_mm = x_t_mm + a * cos_t - b * sin_t;
    *y_d_mm = y_t_mm + a * sin_t + b * cos_t;
    return ERR_OK;
}

uint8_t formation_acquainted(const formation_shape_t *s, uint8_t i, uint8_t j)
{
    if (i >= s->n_slots || j >= s->n_slots)
        return 0;
    return (uint8_t)((s->net[i] >> j) & 1u);
}
