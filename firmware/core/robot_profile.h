/* robot_profile: the robot, described once. Its geometry, encoders and
 * motor limits, and the gains of its wheel-speed controller (speedctl.h)
 * and motion layer (motion.h), as one macro each: ROBOT_CFG_DEFAULTS
 * (robot.h) is made of them, the host robot process starts from
 * ROBOT_CFG_DEFAULTS and takes the scenario's robot_model at run time
 * (host/robot/robot_cfg_host.c), the scenario loader's robot_model
 * defaults are these, and an AVR or ESP8266 image built for a scenario
 * gets them from the header robot-profile (tools/launch/robot_profile_main.c)
 * writes from that scenario's robot_model and calibration (make firmware
 * PROFILE=<scenario or model file>: robot_profile.h in the image's folder,
 * included before this file), so the image and the simulated robot are the same robot.
 *
 * The values below are the default scenario's robot (wheel radius 30 mm,
 * wheel base 120 mm, 1440 ticks per revolution, 160 mm/s no-load speed at
 * a 10 ms tick) with the gains tuned for it. A real robot: measure the
 * geometry and the encoders, write them into a model file (robot_model
 * fields, e.g. scenarios/models/<robot>.yaml; docs/porting.md) and build
 * with PROFILE= that file. */
#ifndef ROBOT_PROFILE_H
#define ROBOT_PROFILE_H

/* geometry and encoders */
#ifndef ROBOT_P_WHEEL_RADIUS_MM
#define ROBOT_P_WHEEL_RADIUS_MM 30.0f       /* [mm] */
#endif
#ifndef ROBOT_P_WHEEL_BASE_MM
#define ROBOT_P_WHEEL_BASE_MM 120.0f        /* between the wheels' contact points [mm] */
#endif
#ifndef ROBOT_P_ODOM_WHEEL_BASE_MM
#define ROBOT_P_ODOM_WHEEL_BASE_MM ROBOT_P_WHEEL_BASE_MM   /* the odometry's (a calibration's) [mm] */
#endif
#ifndef ROBOT_P_TICKS_PER_REV
#define ROBOT_P_TICKS_PER_REV 1440          /* encoder counts per wheel revolution */
#endif
#ifndef ROBOT_P_DIAMETER_RATIO
#define ROBOT_P_DIAMETER_RATIO 0.0f         /* E_d = right / left wheel diameter (UMBmark); 0 = 1 */
#endif
/* motor limits */
#ifndef ROBOT_P_NO_LOAD_SPEED_MM_S
#define ROBOT_P_NO_LOAD_SPEED_MM_S 160.0f   /* wheel rim speed at full duty, no load [mm/s] */
#endif
#ifndef ROBOT_P_CRUISE_MM_S
#define ROBOT_P_CRUISE_MM_S 120.0f          /* default cruise wheel speed [mm/s] */
#endif
/* the motion layer's top wheel speed: 7/8 of the no-load speed, the
 * headroom the speed controller needs to hold it under load */
#define ROBOT_P_MAX_SPEED_MM_S(no_load_mm_s) (0.875f * (no_load_mm_s))

/* wheel-speed controller (speedctl.h) */
#define ROBOT_P_SPEED_KP 2.0f               /* [permille per mm/s] */
#define ROBOT_P_SPEED_KI 50.0f              /* [permille per mm] */
#define ROBOT_P_SPEED_FF 1.0f               /* feed-forward [1] */
#define ROBOT_P_DUTY_MAX 1000               /* [permille] */
#define ROBOT_P_REF_LAG_MS 30               /* reference model time constant [ms] */
/* motion layer (motion.h) */
#define ROBOT_P_ROTATE_MM_S 80.0f           /* wheel speed of a turn in place [mm/s] */
#define ROBOT_P_ACCEL_MM_S2 400.0f
#define ROBOT_P_MIN_SPEED_MM_S 10.0f
#define ROBOT_P_KP_DIST_1_S 6.0f
#define ROBOT_P_KP_HEADING_MM_S_RAD 600.0f
#define ROBOT_P_KP_LATERAL_RAD_MM 0.01f
#define ROBOT_P_MAX_STEER_MM_S 30.0f
#define ROBOT_P_SETTLE_SPEED_MM_S 5.0f
/* End tolerances, no finer than one encoder tick can resolve (or a coarse
 * encoder would hunt for ever around the target): 0.5 mm and 0.0015 rad,
 * or 0.75 tick of travel and one tick's turn, whichever is larger. */
#define ROBOT_P_MM_PER_TICK(radius_mm, ticks) (6.2831853f * (radius_mm) / (float)(ticks))
#define ROBOT_P_TOL_DIST_MM(mm_per_tick) (0.75f * (mm_per_tick) > 0.5f ? 0.75f * (mm_per_tick) : 0.5f)
#define ROBOT_P_TOL_ANGLE_RAD(mm_per_tick, base_mm) \
    ((mm_per_tick) / (base_mm) > 0.0015f ? (mm_per_tick) / (base_mm) : 0.0015f)

#endif
