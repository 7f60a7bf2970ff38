/* scenario_sections: the loaders of a scenario file's sections, each in its
 * own scenario_load_<section>.c, called by scenario_load() (scenario_load.c)
 * in the order their comments give. The types they fill are in scenario.h
 * and the section headers it includes; nothing below this layer calls up
 * into a loader. */
#ifndef SCENARIO_SECTIONS_H
#define SCENARIO_SECTIONS_H

#include "scenario.h"
#include "yamlcheck.h"

/* world (scenario_load_world.c) */
/* Read obstacles, objects, goal and limits of root into s->world (after the
 * arena and the robot model, before the robots). 0 or -1 with L->err set. */
int scenario_load_world(yc_t *L, const yaml_node_t *root, struct scenario *s);

/* Refuse a robot start pose (x, y, theta) that overlaps an obstacle, a wall
 * segment or an object: yc_fail() on node `at`, field `path`. */
int scenario_check_start(yc_t *L, const struct scenario *s, double x_mm, double y_mm, double theta_rad,
                         const yaml_node_t *at, const char *path);

/* sensors (scenario_load_sensors.c) */
/* Read the rfid, faults, calibration, grid and radio sections of root into s (called by
 * scenario_load() after the arena is read). 0 or -1 with L->err set. */
int scenario_load_sensors(yc_t *L, const yaml_node_t *root, struct scenario *s);

/* Read robot_model.range_sensors (a list) into out; 0 or -1. */
int scenario_load_ranges(yc_t *L, const yaml_node_t *model, const char *path,
                         scn_range_t out[], int *n);

/* camera (scenario_load_camera.c) */
/* Read root's `camera` mapping (if any) into s->camera; called by
 * scenario_load() after the robots are read. 0 or -1 with L->err set. */
int scenario_load_camera(yc_t *L, const yaml_node_t *root, struct scenario *s);

/* formation (scenario_load_formation.c) */
/* Read the formation section of root into s->formation (after the robots
 * and the radio). 0 or -1 with L->err set. */
int scenario_load_formation(yc_t *L, const yaml_node_t *root, struct scenario *s);

/* lf (scenario_load_lf.c) */
/* Read the leader_follower section of root into s->lf (after the robots
 * and the radio). 0 or -1 with L->err set. */
int scenario_load_lf(yc_t *L, const yaml_node_t *root, struct scenario *s);

/* init002 (scenario_load_init002.c) */
/* Read root's `init002` mapping (if any) into s->init002; called by
 * scenario_load() after the robots are read. 0 or -1 with L->err set. */
int scenario_load_init002(yc_t *L, const yaml_node_t *root, struct scenario *s);

/* drill (scenario_load_drill.c) */
/* Read root's `drill` mapping (after robots, grid, objects and camera). 0 or -1 with L->err set. */
int scenario_load_drill(yc_t *L, const yaml_node_t *root, struct scenario *s);

#endif
