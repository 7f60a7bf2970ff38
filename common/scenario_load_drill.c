/* scenario_drill: see scenario_drill.h. */
#include "scenario_sections.h"

#include <string.h>

#include "scenario.h"

int scenario_load_drill(yc_t *L, const yaml_node_t *root, scenario_t *s)
{
    static const char *const keys[] = { "object", "planner", "goal_cell", "tolerance_mm", NULL };
    scn_drill_t *d = &s->drill;
    yaml_node_t *n, *obj, *pl;
    memset(d, 0, sizeof *d);
    if (yc_get_node(L, root, "", "drill", 0, YAML_MAPPING_NODE, &n))
        return -1;
    if (!n)
        return 0;
    double cell[2] = { -1, -1 };
    if (yc_check_keys(L, n, "drill", keys) || yc_get_node(L, n, "drill", "object", 1, YAML_SCALAR_NODE, &obj) ||
        yc_get_node(L, n, "drill", "planner", 0, YAML_SCALAR_NODE, &pl) ||
        yc_get_pair(L, n, "drill", "goal_cell", 1, 0, 63, cell) ||
        yc_get_num(L, n, "drill", "tolerance_mm", 0, 85, 1, 1000, &d->tolerance_mm))
        return -1;
    d->object = -1;
    for (int i = 0; i < s->world.n_objects; i++)
        if (strcmp(s->world.objects[i].name, yc_scalar(obj)) == 0)
            d->object = i;
    if (d->object < 0)
        return yc_fail(L, obj, "drill.object", "'%s' is not an object of the scenario (objects:)", yc_scalar(obj));
    if (pl && strcmp(yc_scalar(pl), "d1") && strcmp(yc_scalar(pl), "multi"))
        return yc_fail(L, pl, "drill.planner", "'%s' must be d1 or multi", yc_scalar(pl));
    d->planner = pl && !strcmp(yc_scalar(pl), "multi") ? SCN_DRILL_MULTI : SCN_DRILL_D1;
    d->goal_col = (int)cell[0];
    d->goal_row = (int)cell[1];
    if (cell[0] != d->goal_col || cell[1] != d->goal_row)
        return yc_fail(L, yc_map_get(L, n, "goal_cell"), "drill.goal_cell", "expected whole cell numbers [col, row]");
    if (!s->grid.enabled)
        return yc_fail(L, n, "drill", "the Drill needs a grid: section");
    if (d->goal_col + 1 >= s->grid.cols || d->goal_row >= s->grid.rows)
        return yc_fail(L, yc_map_get(L, n, "goal_cell"), "drill.goal_cell",
                       "[%d, %d] and the cell after it must be on the %d x %d grid", d->goal_col, d->goal_row,
                       s->grid.cols, s->grid.rows);
    if (s->n_robots != 3)
        return yc_fail(L, n, "drill", "the Drill is for 3 robots (two teams of 2 and 1), the scenario has %d",
                       s->n_robots);
    if (!s->camera.enabled || !s->camera.master)
        return yc_fail(L, n, "drill", "the Drill needs the camera in master mode (camera: {master: true}): "
                       "it is the command center's only position source");
    for (int i = 0; i < s->n_robots; i++)
        if (s->robots[i].n_tasks)
            return yc_fail(L, n, "drill", "robot %d has tasks: in the Drill the command center plans them all",
                           s->robots[i].id);
    d->enabled = 1;
    return 0;
}
