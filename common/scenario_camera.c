/* scenario_camera: see scenario_camera.h. */
#include "scenario_camera.h"

#include "scenario.h"

int scenario_load_camera(yc_t *L, const yaml_node_t *root, struct scenario *s)
{
    static const char *const keys[] = { "fps", NULL };
    yaml_node_t *n;
    s->camera.enabled = 0;
    if (yc_get_node(L, root, "", "camera", 0, YAML_MAPPING_NODE, &n))
        return -1;
    if (!n)
        return 0;
    if (yc_check_keys(L, n, "camera", keys) ||
        yc_get_num(L, n, "camera", "fps", 0, 30, 0.1, 1000, &s->camera.fps))
        return -1;
    s->camera.enabled = 1;
    return 0;
}
