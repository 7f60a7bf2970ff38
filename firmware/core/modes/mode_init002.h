/* mode_init002: paper 002's initialisation (robot002.h, docs/paper002.md)
 * behind the mode interface (mode.h).
 *
 * With no task to run, a follower of the configuration runs the procedure
 * and the laws on the radio (robot002_step) and drives their unicycle
 * command; the group leader runs its tasks. Every robot of the formation,
 * the group leader too, says in its state broadcasts its role and
 * priority | point | mode | phases (robot002_radio). n 0: the mode is off.
 */
#ifndef MODE_INIT002_H
#define MODE_INIT002_H

#include <stdint.h>

#include "mode.h"
#include "robot002.h"

typedef robot002_cfg_t mode_init002_cfg_t;
typedef robot002_t mode_init002_t;

#define MODE_init002_CFG_DEFAULTS { .n = 0 }

MODE_DECLARE(init002)

#endif
