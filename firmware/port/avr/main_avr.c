/* main_avr: entry point of the ATmega firmware: the fixed configuration of
 * this robot and the shared control loop (firmware/shell/robot_loop.c) over
 * hal_avr.c. The one object built per robot (build/avr/<board>/r<nn>/):
 * make ROBOT_ID=nn STATUS_MS= RADIO_MS= [GRID= START=] set AVR_ROBOT_ID,
 * AVR_STATUS_MS, AVR_RADIO_MS [AVR_GRID, AVR_START], so a new robot
 * recompiles only this file and relinks.
 *
 * The configuration is const, so its initial image is in flash; avr-gcc
 * still copies const data to RAM at start-up (.data), because the core reads
 * it through ordinary pointers (robot_cfg_t is 92 bytes of that RAM).
 * Values: ROBOT_CFG_DEFAULTS, the simulated robot of the default scenario;
 * a real robot needs its own measured values here.
 */
#define AVR_APPLY(f, ...) f(__VA_ARGS__)   /* f applied to a make variable's list */
#ifdef AVR_GRID   /* make GRID="cols rows cell_mm origin_x_mm origin_y_mm": the scenario's grid */
#define AVR_GRID_INIT(c, r, cell, ox, oy) { .cols = c, .rows = r, .cell_mm = cell, .origin_x_mm = ox, .origin_y_mm = oy }
#define ROBOT_CFG_GRID AVR_APPLY(AVR_GRID_INIT, AVR_GRID)
#endif

#include "hal.h"
#include "robot.h"
#include "robot_loop.h"

#if !defined(AVR_ROBOT_ID) || !defined(AVR_STATUS_MS) || !defined(AVR_RADIO_MS)
#error "AVR_ROBOT_ID, AVR_STATUS_MS and AVR_RADIO_MS (make ROBOT_ID= STATUS_MS= RADIO_MS=) must be set by the build"
#endif

uint8_t hal_robot_id(void)
{
    return AVR_ROBOT_ID;
}

/* The default robot (robot.h); tags: none until the HAL has an RFID reader
 * behind it. Position fixes taken: on a real robot the PC is the master
 * (paper 003). */
static const robot_cfg_t avr_robot_cfg = ROBOT_CFG_DEFAULTS;
/* make START="x_mm y_mm theta_mrad": the start pose on a known cell; else
 * (0, 0, 0) and the command center sets the frame with a fix */
#ifndef AVR_START
#define AVR_START 0, 0, 0
#endif
#define AVR_START_X(x, y, t) ((float)(x))
#define AVR_START_Y(x, y, t) ((float)(y))
#define AVR_START_THETA(x, y, t) ((float)(t) * 0.001f)

static const robot_loop_cfg_t avr_loop_cfg = {
    .start_x_mm = AVR_APPLY(AVR_START_X, AVR_START), .start_y_mm = AVR_APPLY(AVR_START_Y, AVR_START),
    .start_theta_rad = AVR_APPLY(AVR_START_THETA, AVR_START),
    .status_period_ms = AVR_STATUS_MS,
    .radio_period_ms = AVR_RADIO_MS,   /* state broadcast to the peers, 0 = none */
};

static robot_loop_t avr_loop;

int main(void)
{
    robot_loop_t *lp = &avr_loop;
    int rc = hal_init();
    /* Hide the address of avr_loop from the optimiser: otherwise link-time
     * constant propagation turns every robot_t field access into a 4-byte
     * absolute lds/sts instead of a 2-byte ldd/std through a pointer. */
    __asm__("" : "+r"(lp));
    if (rc == 0)
        rc = robot_loop_run(lp, &avr_robot_cfg, &avr_loop_cfg);
    hal_fault((int16_t)rc);
    for (;;)
        ;
}
