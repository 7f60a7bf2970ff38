/* radio_build: what the radio table (radio_table.h) takes from the build:
 * the build's defines (mk/avr.mk, mk/esp8266.mk), or these defaults (the
 * host build). Below the firmware: robot.h reads ROBOT_RADIO_RX_MAX here.
 *
 *   ROBOT_RADIO_RX_MAX      peer broadcasts one control step takes (the
 *                           PEER row's per step; robot.h's robot_input_t
 *                           holds that many). 64: every peer's broadcast of
 *                           one tick in the largest scenario; the AVR build
 *                           sets 1, the ESP8266 build 4.
 *   RADIO_FORMATION         1 where the image holds the formation mode: the
 *                           build's mode list (-DROBOT_MODES_LISTED
 *                           -DROBOT_MODE_formation=1, docs/modes.md), every
 *                           mode without a list, as mode_table.h reads it
 *                           (robot_loop.c checks that the two agree)
 *   RADIO_IF_FORMATION(...) its arguments where RADIO_FORMATION, else nothing
 */
#ifndef RADIO_BUILD_H
#define RADIO_BUILD_H

#ifndef ROBOT_RADIO_RX_MAX
#define ROBOT_RADIO_RX_MAX 64
#endif

#if !defined(ROBOT_MODES_LISTED) || (defined(ROBOT_MODE_formation) && ROBOT_MODE_formation)
#define RADIO_FORMATION 1
#define RADIO_IF_FORMATION(...) __VA_ARGS__
#else
#define RADIO_FORMATION 0
#define RADIO_IF_FORMATION(...)
#endif

#endif
