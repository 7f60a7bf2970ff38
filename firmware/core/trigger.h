/* trigger: when a robot coordinates with its neighbours (paper 000, A6).
 *
 * Purpose. Paper 000 does not coordinate every control cycle (too frequent
 * for the radio); a robot coordinates (A5) on one of two events:
 *   TRAVEL  its odometric translation since the last event reached
 *           cfg->period_mm (10 cm in the paper, TRIGGER_DEFAULT_PERIOD_MM),
 *   TAG     it read an RFID tag (after rectifying its pose, A2).
 * Either event resets the travel accumulator to 0 (the paper's "reset";
 * the overshoot of the last update is dropped, < one control step of
 * travel). Both bits may be set by one update.
 *
 * trigger_update() is a pure function of its inputs and the accumulator:
 * the caller passes the odometric travel since its previous call (the
 * magnitude counts, so backing up also counts; a spin in place adds 0) and
 * whether a tag was read in this step. A sum within TRIGGER_EPS_MM of the
 * period counts as reaching it, so that e.g. 1000 steps of 0.1 mm (not
 * exact in float) still trigger at 100 mm.
 *
 * State in the caller-allocated trigger_t; trigger_cfg_t is constant and
 * must outlive it. No heap, no I/O, no statics.
 */
#ifndef TRIGGER_H
#define TRIGGER_H

#include <stdint.h>

#define TRIGGER_DEFAULT_PERIOD_MM 100.0f  /* paper 000: every 10 cm */
#define TRIGGER_EPS_MM            0.01f   /* tolerance of "reached" [mm], << a 0.13 mm tick */

/* event bits returned by trigger_update() */
#define TRIGGER_TRAVEL 0x01u
#define TRIGGER_TAG    0x02u

typedef struct {
    float period_mm;            /* travel between two TRAVEL events [mm], > 0 */
} trigger_cfg_t;

typedef struct {
    const trigger_cfg_t *cfg;   /* not owned; must outlive the trigger_t */
    float travel_mm;            /* travel since the last event [mm], >= 0 */
    uint16_t travel_events;     /* TRAVEL events so far [events], wraps */
    uint16_t tag_events;        /* TAG events so far [events], wraps */
} trigger_t;

/* Check cfg, zero the accumulator and the counts. ERR_OK, or ERR_INVAL if
 * period_mm is not > 0 (or not finite). */
int trigger_init(trigger_t *t, const trigger_cfg_t *cfg);

/* Add |travelled_mm| [mm] (the travel since the previous call; non-finite
 * values are ignored) and report the events of this step: a mask of
 * TRIGGER_TRAVEL and TRIGGER_TAG (tag_read != 0), 0 if none. */
uint8_t trigger_update(trigger_t *t, float travelled_mm, uint8_t tag_read);

#endif
