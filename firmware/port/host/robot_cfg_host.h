/* robot_cfg_host: build the firmware configuration of a simulated robot
 * from the scenario's robot_model (a real robot has it as a const in flash). */
#ifndef ROBOT_CFG_HOST_H
#define ROBOT_CFG_HOST_H

#include "robot.h"
#include "scenario.h"

void robot_cfg_from_model(robot_cfg_t *cfg, const scn_robot_model_t *m, int tick_ms);

#endif
