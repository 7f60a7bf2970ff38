/* Error codes shared by every firmware module (Zephyr style: 0 = fine,
 * negative = one of these). Also reported in robot_status_t.last_error.
 * Their list is proto/err_codes.h, below the firmware, which the protocol
 * code (proto/avr_frame.c) reports too. */
#ifndef ERR_H
#define ERR_H

#include "err_codes.h"

#endif
