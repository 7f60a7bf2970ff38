/* scenario_camera: the optional `camera:` section of a scenario (overhead
 * camera emulator and marker tracker, paper 003). Absent: no camera. */
#ifndef SCENARIO_CAMERA_H
#define SCENARIO_CAMERA_H

#include "yamlcheck.h"

struct scenario;

typedef struct {
    int enabled;              /* 1 if the scenario has a camera section */
    double fps;               /* frame rate in simulated time [1/s] (default 30) */
} scn_camera_t;

/* Read root's `camera` mapping (if any) into s->camera; called by
 * scenario_load() after the robots are read. 0 or -1 with L->err set. */
int scenario_load_camera(yc_t *L, const yaml_node_t *root, struct scenario *s);

#endif
