/* scenario_json: a loaded scenario's world as JSON, for tools that draw it
 * (the browser viewer) without a second YAML reader: the C loader stays
 * the one definition of what a scenario means (tag patterns expanded,
 * defaults applied, degrees turned into radians).
 *
 * Written: name, tick_ms, arena bounds and walls, the robot model's
 * footprint, each robot's id and start pose, the grid, every RFID tag, the
 * obstacles (kind box | cylinder | wall: centre, direction, length and
 * width or radius) and the pushable objects (start pose and size), the
 * formation (target, followers, the command of each shape), the limits of
 * a task asked for during a run, the camera's presence. Units in the key names (mm, rad). */
#ifndef SCENARIO_JSON_H
#define SCENARIO_JSON_H

#include <stdio.h>

struct scenario;

/* Write s as one JSON object to f; 0, or -1 on a write error. */
int scenario_write_json(const struct scenario *s, FILE *f);

#endif
