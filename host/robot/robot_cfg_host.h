/* robot_cfg_host: build the firmware configuration of a simulated robot
 * from the scenario: robot_model, grid, RFID tags and reader (a real robot
 * has it as a const in flash). */
#ifndef ROBOT_CFG_HOST_H
#define ROBOT_CFG_HOST_H

#include "robot.h"
#include "scenario.h"

/* Fill cfg; the tag map (if the scenario has tags) is built in *tags over
 * storage (TAGMAP_CAPACITY entries), both owned by the caller and used by
 * cfg for as long as it lives. The robot runs the formation mode (it takes
 * FORMATION_CMD) unless the two below give it another. 0, or -1 with a
 * message on stderr. */
int robot_cfg_from_scenario(robot_cfg_t *cfg, tagmap_t *tags, tagmap_entry_t *storage,
                            const scenario_t *s);

/* Robot id's part of the scenario's leader_follower section in
 * cfg->modes.lf (mode_lf.h): leader, follower with its l^d and phi^d (the
 * robot then runs this mode), or off. */
void robot_cfg_lf_from_scenario(robot_cfg_t *cfg, const scenario_t *s, int id);

/* The formation mode's configuration (mode_formation.h) from the
 * scenario's formation section: the laws (coord.h: T, v_max, the
 * ablations and our extensions; paper 000's defaults for the rest) and
 * the switching by the robots (switch.by robots: the walls of the road,
 * the thresholds, the spacings; command_center: the robots decide
 * nothing). */
void robot_cfg_formation_from_scenario(mode_formation_cfg_t *c, const scenario_t *s);

/* Robot id's part of the scenario's init002 section in cfg->modes.init002
 * (paper 002, mode_init002.h; every robot of the section then runs this
 * mode, which takes precedence over leader-follower: call it last), or off. With kinematic physics the wheel speed
 * controllers are feed-forward only (the wheels turn at exactly duty *
 * no_load_speed there). */
void robot_cfg_i002_from_scenario(robot_cfg_t *cfg, const scenario_t *s, int id);

#endif
