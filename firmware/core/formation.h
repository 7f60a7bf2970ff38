/* formation: formation shapes as slot offsets, the acquaintance net of each
 * slot, and the desired position of a slot (paper 000, A3, eq 9).
 *
 * A shape is a list of slot offsets (forward_mm, left_mm) in the target's
 * body frame (forward = along the target's heading, left = 90 deg CCW of
 * it). Paper 000's eq 9 writes a slot as distance and bearing (d, beta):
 *     x_d = x_T + d*cos(theta_T + beta),  y_d = y_T + d*sin(theta_T + beta)
 * with d = hypot(forward, left), beta = atan2(left, forward); that is the
 * offset rotated by theta_T, which is how formation_desired() computes it
 * (no atan2 on the robot).
 *
 * Built-in shapes (docs/paper000.md, A3; paper 000's Fig. 4 is lost):
 * four slots, index i = paper robot number - 2 (robots 2..5 follow
 * target robot 1), spacing s and column spacing s_c:
 *     slot  LINE      COLUMN      WEDGE       DIAMOND
 *     0     (0,-s)    (-s_c,0)    (-s,-s)     (-s,-s)
 *     1     (0,+s)    (-2s_c,0)   (-s,+s)     (-s,+s)
 *     2     (0,-2s)   (-3s_c,0)   (-2s,-2s)   (-2s,0)
 *     3     (0,+2s)   (-4s_c,0)   (-2s,+2s)   (-s,0)
 * Slots 0 and 1 are nearer the target than 2 and 3 in every shape.
 *
 * The acquaintance net (A5) of each slot is a bit mask over the slots:
 * bit j of net[i] set = slot i hears slot j's self-assessment. Built-in
 * nets (paper robot numbers): line 4-2-3-5; column 2-3-4-5; wedge 2-3, 2-4,
 * 3-5; diamond 2-3, 2-4, 3-4, 5-2, 5-3, 5-4. A custom shape gives its own
 * net, or gets the chain of its list order (slot i with i-1 and i+1).
 * Nets are symmetric: formation_make_custom() refuses one that is not.
 *
 * formation_shape_t is plain data (RAM: 4 B per slot + 2 B); no pointers,
 * so a shape can be copied, sent or kept in flash. No heap, no I/O.
 */
#ifndef FORMATION_H
#define FORMATION_H

#include <stdint.h>

/* Shape kinds; the values of radio_msg_t.formation (0 = none). */
#define FORMATION_NONE    0
#define FORMATION_LINE    1
#define FORMATION_COLUMN  2
#define FORMATION_WEDGE   3
#define FORMATION_DIAMOND 4
#define FORMATION_CUSTOM  5

#define FORMATION_MAX_SLOTS   8   /* nets are uint8_t masks */
#define FORMATION_BUILTIN_SLOTS 4 /* robots 2..5 of paper 000 */

/* paper 000 defaults (docs/paper000.md): s = 40 cm, s_c = 30 cm */
#define FORMATION_DEFAULT_SPACING_MM        400.0f
#define FORMATION_DEFAULT_COLUMN_SPACING_MM 300.0f

typedef struct {
    int16_t forward_mm;   /* along the target's heading [mm] */
    int16_t left_mm;      /* to the target's left (CCW) [mm] */
} formation_offset_t;

typedef struct {
    float spacing_mm;          /* s: line, wedge, diamond [mm], 1..8000 */
    float column_spacing_mm;   /* s_c: column [mm], 1..8000 */
} formation_cfg_t;

typedef struct {
    uint8_t kind;                                   /* FORMATION_* */
    uint8_t n_slots;                                /* 1..FORMATION_MAX_SLOTS */
    formation_offset_t offset[FORMATION_MAX_SLOTS]; /* target body frame [mm] */
    uint8_t net[FORMATION_MAX_SLOTS];               /* acquaintance net, bit j = slot j */
} formation_shape_t;

/* Fill *out with built-in shape kind (LINE..DIAMOND) at cfg's spacings.
 * ERR_OK; ERR_KIND for another kind; ERR_INVAL for a spacing out of range
 * (an offset must fit int16_t mm). */
int formation_make(formation_shape_t *out, uint8_t kind, const formation_cfg_t *cfg);

/* Fill *out with n offsets (copied) and a net: net == NULL gives the chain
 * of list order, else net[i] for each slot (copied). ERR_OK, or ERR_INVAL
 * for n outside 1..FORMATION_MAX_SLOTS, a net naming a slot >= n or slot i
 * itself, or an asymmetric net. */
int formation_make_custom(formation_shape_t *out, const formation_offset_t *offsets,
                          uint8_t n, const uint8_t *net);

/* Eq 9: the world position (*x_d_mm, *y_d_mm) of slot given the target's
 * pose (x_t_mm, y_t_mm, theta_t_rad) [mm, rad, world frame]. ERR_OK, or
 * ERR_INVAL for slot >= n_slots (outputs untouched). */
int formation_desired(const formation_shape_t *s, uint8_t slot, float x_t_mm, float y_t_mm,
                      float theta_t_rad, float *x_d_mm, float *y_d_mm);
/* The same with cos_t = cos(theta_T), sin_t = sin(theta_T) given: a caller
 * that has them (coord_step) spares the two calls; the same results bit for
 * bit. */
int formation_desired_cs(const formation_shape_t *s, uint8_t slot, float x_t_mm, float y_t_mm, float cos_t,
                         float sin_t, float *x_d_mm, float *y_d_mm);

/* 1 if slot i's net holds slot j (i, j < n_slots), else 0. */
uint8_t formation_acquainted(const formation_shape_t *s, uint8_t i, uint8_t j);

#endif
