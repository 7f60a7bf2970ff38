/* trigger: the coordination events of paper 000 A6 (every 10 cm travelled,
 * or on a tag read). See trigger.h. */
#include "trigger.h"
#include "err.h"

#include <math.h>

int trigger_init(trigger_t *t, const trigger_cfg_t *cfg)
{
    /* written so that NaN fails; 1e6 mm = 1 km also catches +inf */
    if (!(cfg->period_mm > 0.0f && cfg->period_mm < 1.0e6f))
        return ERR_INVAL;
    t->cfg = cfg;
    t->travel_mm = 0.0f;
    t->travel_events = 0;
    t->tag_events = 0;
    return ERR_OK;
}

uint8_t trigger_update(trigger_t *t, float travelled_mm, uint8_t tag_read)
{
    uint8_t ev = 0;
    float d_mm = fabsf(travelled_mm);
    if (d_mm < 1.0e6f)          /* false for NaN and inf */
        t->travel_mm += d_mm;
    if (t->travel_mm >= t->cfg->period_mm - TRIGGER_EPS_MM) {
        ev |= TRIGGER_TRAVEL;
        t->travel_events++;
    }
    if (tag_read) {
        ev |= TRIGGER_TAG;
        t->tag_events++;
    }
    if (ev)
        t->travel_mm = 0.0f;
    return ev;
}
