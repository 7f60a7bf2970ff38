/* main_esp8266: entry point of the ESP8266 firmware: the fixed robot
 * configuration and the shared control loop (firmware/shell) over
 * hal_esp8266.c.
 *
 * call_user_start() is where the ROM boot loader jumps once it has copied
 * the image's RAM segments (esp8266.ld); it runs on the ROM's stack. It
 * zeroes .bss (the ROM does not) and runs the loop, which never returns
 * on a healthy robot.
 */
#include <stdint.h>

#include "hal.h"
#include "robot.h"
#include "robot_loop.h"

/* The default robot (robot.h); a real robot needs its measured values. */
static const robot_cfg_t esp_robot_cfg = ROBOT_CFG_DEFAULTS;

static const robot_loop_cfg_t esp_loop_cfg = {
    .start_x_mm = 0.0f, .start_y_mm = 0.0f, .start_theta_rad = 0.0f,  /* the command
                                                      center sets the frame */
    .status_period_ms = 200,
    .radio_period_ms = 200,   /* state broadcast to the peers */
};

static robot_loop_t esp_loop;

extern char _bss_start[], _bss_end[];   /* esp8266.ld */

void call_user_start(void) __attribute__((section(".entry.text"), noreturn));

void call_user_start(void)
{
    for (char *p = _bss_start; p < _bss_end; p++)
        *p = 0;
    int rc = hal_init();
    if (rc == 0)
        rc = robot_loop_run(&esp_loop, &esp_robot_cfg, &esp_loop_cfg);
    hal_fault((int16_t)rc);
    for (;;)
        ;
}
