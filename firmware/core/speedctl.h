/* speedctl: wheel-speed controller, measured speed [mm/s] -> PWM duty [permille].
 *
 * duty = ff_term + kp * e + I,   e = ref - measured  [mm/s]
 *   ff_term = ff * setpoint / no_load_speed * 1000   (a voltage-driven DC
 *             motor with back-EMF turns at duty * no_load_speed when unloaded,
 *             so the feed-forward alone gets close and the PI only trims)
 *   I      += ki * e * dt                             [permille]
 *   ref     = setpoint through a first-order lag of ref_lag_ms: what the
 *             wheel can be expected to measure given the motor's time
 *             constant and the speed filter's delay. Without it the PI sees
 *             that lag as error on every ramp and overshoots (~10 % after a
 *             400 mm/s^2 ramp); 0 = no lag (ref = setpoint).
 * The output is clamped to [-duty_max, +duty_max]. Anti-windup by
 * conditional integration: while the output is saturated, the integrator
 * does not move in the direction of the saturation (it may still unwind),
 * and it is itself clamped to +-duty_max. So after a setpoint beyond reach
 * drops back, the output leaves saturation at once.
 *
 * One speedctl_t per wheel, all state in it; speedctl_cfg_t is constant
 * (both wheels may share one) and must outlive the speedctl_t.
 */
#ifndef SPEEDCTL_H
#define SPEEDCTL_H

#include <stdint.h>

typedef struct {
    float kp_permille_per_mm_s;      /* proportional gain [permille per mm/s], >= 0 */
    float ki_permille_per_mm;        /* integral gain [permille per (mm/s * s)] = [permille/mm], >= 0 */
    float ff;                        /* feed-forward gain [1], 1 = nominal motor, >= 0 */
    float no_load_speed_mm_s;        /* wheel rim speed at full duty, no load [mm/s], > 0 */
    int16_t duty_max_permille;       /* output limit [permille], 1..1000 */
    uint16_t ref_lag_ms;             /* reference model time constant [ms]: motor time
                                        constant + speed filter delay; 0 = none */
} speedctl_cfg_t;

typedef struct {
    const speedctl_cfg_t *cfg;       /* not owned; must outlive the controller */
    float ff_permille_per_mm_s;      /* ff * 1000 / no_load_speed, from cfg [permille/(mm/s)] */
    float integ_permille;            /* integrator state [permille] */
    float ref_mm_s;                  /* lagged setpoint the PI compares with [mm/s] */
    int16_t duty_permille;           /* last output [permille] */
} speedctl_t;

/* Check cfg and reset. Returns ERR_OK or ERR_INVAL. */
int speedctl_init(speedctl_t *c, const speedctl_cfg_t *cfg);

/* Clear the integrator, reference and last output (e.g. while the motor
 * brakes, i.e. the wheel is taken to be at rest). */
void speedctl_reset(speedctl_t *c);

/* One step: returns the duty [permille] in [-duty_max, duty_max]. dt_ms is
 * the time since the previous step [ms] (0 = no integration this step). */
int16_t speedctl_step(speedctl_t *c, float setpoint_mm_s, float measured_mm_s,
                      uint16_t dt_ms);

#endif
