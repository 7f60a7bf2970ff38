/* err_codes: the error codes (Zephyr style: 0 = fine, negative = one of
 * these), one list for the firmware (firmware/core/err.h includes it), the
 * protocol code below it (avr_frame.c) and the hosts. A robot reports them
 * in robot_status_t.last_error, so they are part of what goes on the wire.
 */
#ifndef ERR_CODES_H
#define ERR_CODES_H

#define ERR_OK          0
#define ERR_INVAL      -1   /* an argument or configuration value is out of range */
#define ERR_FULL       -2   /* a fixed-capacity queue or table is full */
#define ERR_SEQ        -3   /* a task arrived out of order (not the expected seq) */
#define ERR_KIND       -4   /* unknown task kind */
#define ERR_RANGE      -5   /* a task argument is outside what the robot can do */
#define ERR_DECODE     -6   /* a radio message could not be decoded */
#define ERR_NOPATH    -10   /* a planner found no way (host/planner) */

#endif
