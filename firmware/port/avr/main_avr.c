/* main_avr: entry point of the ATmega firmware: the fixed configuration of
 * this robot and the shared control loop (firmware/port/robot_loop.c) over
 * hal_avr.c.
 *
 * The configuration is const, so its initial image is in flash; avr-gcc
 * still copies const data to RAM at start-up (.data), because the core reads
 * it through ordinary pointers (robot_cfg_t is 92 bytes of that RAM).
 * Values: the simulated robot of the default scenario (wheel radius 30 mm,
 * wheel base 120 mm, 1440 ticks/rev, no-load speed 160 mm/s, 10 ms tick);
 * a real robot needs its own measured values here.
 */
#include "hal.h"
#include "robot.h"
#include "robot_loop.h"

static const robot_cfg_t avr_robot_cfg = {
    /* odom: radius [mm], base [mm], ticks/rev, left/right sign, speed window [updates] */
    { 30.0f, 120.0f, 1440, 1, 1, 4 },
    /* speedctl: kp [permille/(mm/s)], ki [permille/mm], ff, no-load [mm/s],
     * duty max [permille], reference lag [ms] */
    { 2.0f, 50.0f, 1.0f, 160.0f, 1000, 30 },
    /* motion: cruise, rotate, max [mm/s], accel [mm/s^2], min speed [mm/s],
     * kp_dist [1/s], kp_heading [(mm/s)/rad], kp_lateral [rad/mm], max steer [mm/s],
     * tol [mm], tol [rad], settle [mm/s] */
    { 120.0f, 80.0f, 140.0f, 400.0f, 10.0f, 6.0f, 600.0f, 0.01f, 30.0f, 0.5f, 0.0015f, 5.0f },
    /* trigger: coordination every 100 mm travelled (A6) */
    { 100.0f },
    /* grid: paper 003's 7 x 7 cells of 170 mm, cell (0, 0) from (0, 0) */
    { 7, 7, 170, 0, 0 },
    /* tags: none until hal_rfid_read() has a reader behind it */
    0,
    /* headfix: off (gain 0); chord >= 250 mm, <= 15 deg a fix */
    { 0.0f, 250.0f, 0.26f },
    /* reader offset ahead of the axle [mm]; tag entry correction [mm] (0: A2) */
    0.0f,
    0.0f
};

static const robot_loop_cfg_t avr_loop_cfg = {
    0.0f, 0.0f, 0.0f,   /* start pose [mm, mm, rad]: the command center sets the frame */
    200                 /* status period [ms] */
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
