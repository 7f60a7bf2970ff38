/* scenario_json: see scenario_json.h. */
#include "scenario_json.h"

#include "formation.h"
#include "formation_plan.h"
#include "scenario.h"

/* JSON string body of a name (scenario names are checked to be printable
 * by the loader; quotes and backslashes are escaped here anyway). */
static void put_string(FILE *f, const char *s)
{
    fputc('"', f);
    for (; *s; s++) {
        if (*s == '"' || *s == '\\')
            fputc('\\', f);
        if ((unsigned char)*s >= 0x20)
            fputc(*s, f);
    }
    fputc('"', f);
}

/* The formation section: target, followers, the start shape and, for every
 * shape a user may switch to, the FORMATION_CMD the command center would send
 * (formation_plan.c: the one place shapes become commands), seq left out. */
static void put_formation(FILE *f, const scenario_t *s)
{
    static const char *const NAMES[] = { "", "line", "column", "wedge", "diamond", "custom" };
    formation_plan_t p;
    if (formation_plan_init(&p, s)) {
        fputs(" \"formation\": null,\n", f);
        return;
    }
    fprintf(f, " \"formation\": {\"target\": %d, \"start\": \"%s\", \"followers\": [", s->formation.target_id,
            NAMES[s->formation.start]);
    for (int i = 0; i < s->formation.n_followers; i++)
        fprintf(f, "%s%d", i ? ", " : "", s->formation.follower_id[i]);
    fputs("], \"shapes\": {", f);
    int first = 1;
    for (int shape = FORMATION_LINE; shape <= FORMATION_CUSTOM; shape++) {
        ftb_formation_cmd_t m;
        p.formation = shape;
        if ((shape == FORMATION_CUSTOM && s->formation.start != FORMATION_CUSTOM) ||
            formation_plan_command(&p, 0, &m))
            continue;
        fprintf(f, "%s\"%s\": {\"formation\": %d, \"slots\": [", first ? "" : ", ", NAMES[shape], shape);
        for (int i = 0; i < m.n_slots; i++)
            fprintf(f, "%s{\"robot_id\": %d, \"forward_mm\": %d, \"left_mm\": %d, \"net\": %d}", i ? ", " : "",
                    m.robot_id[i], m.forward_mm[i], m.left_mm[i], m.net[i]);
        fputs("]}", f);
        first = 0;
    }
    fputs("}},\n", f);
}

int scenario_write_json(const scenario_t *s, FILE *f)
{
    fputs("{\"name\": ", f);
    put_string(f, s->name);
    fprintf(f, ", \"tick_ms\": %d, \"duration_s\": %.17g,\n", s->tick_ms, s->duration_s);
    fprintf(f, " \"arena\": {\"x_min_mm\": %.17g, \"x_max_mm\": %.17g, \"y_min_mm\": %.17g, "
               "\"y_max_mm\": %.17g, \"walls\": %s},\n",
            s->x_min_mm, s->x_max_mm, s->y_min_mm, s->y_max_mm, s->walls ? "true" : "false");
    fprintf(f, " \"robot_model\": {\"chassis_length_mm\": %.17g, \"chassis_width_mm\": %.17g, "
               "\"wheel_base_mm\": %.17g},\n",
            s->model.chassis_length_mm, s->model.chassis_width_mm, s->model.wheel_base_mm);
    fputs(" \"robots\": [", f);
    for (int i = 0; i < s->n_robots; i++)
        fprintf(f, "%s{\"id\": %d, \"x_mm\": %.17g, \"y_mm\": %.17g, \"theta_rad\": %.17g, \"tasks\": %d}",
                i ? ", " : "", s->robots[i].id, s->robots[i].x_mm, s->robots[i].y_mm,
                s->robots[i].theta_rad, s->robots[i].n_tasks);
    fputs("],\n", f);
    if (s->grid.enabled)
        fprintf(f, " \"grid\": {\"cols\": %d, \"rows\": %d, \"cell_mm\": %.17g, \"origin_x_mm\": %.17g, "
                   "\"origin_y_mm\": %.17g},\n",
                s->grid.cols, s->grid.rows, s->grid.cell_mm, s->grid.origin_x_mm, s->grid.origin_y_mm);
    else
        fputs(" \"grid\": null,\n", f);
    fprintf(f, " \"rfid\": {\"radius_mm\": %.17g, \"tags\": [", s->rfid.enabled ? s->rfid.radius_mm : 0.0);
    for (int i = 0; s->rfid.enabled && i < s->rfid.n_tags; i++)
        fprintf(f, "%s{\"id\": %d, \"x_mm\": %.17g, \"y_mm\": %.17g}", i ? ", " : "", s->rfid.tags[i].id,
                s->rfid.tags[i].x_mm, s->rfid.tags[i].y_mm);
    fputs("]},\n \"obstacles\": [", f);
    for (int i = 0; i < s->world.n_obstacles; i++) {
        const scn_obstacle_t *o = &s->world.obstacles[i];
        fprintf(f, "%s{\"kind\": \"%s\", \"x_mm\": %.17g, \"y_mm\": %.17g, \"theta_rad\": %.17g, "
                   "\"length_mm\": %.17g, \"width_mm\": %.17g, \"radius_mm\": %.17g}", i ? ", " : "",
                o->kind == SCN_OBST_BOX ? "box" : o->kind == SCN_OBST_CYLINDER ? "cylinder" : "wall",
                o->x_mm, o->y_mm, o->theta_rad, o->length_mm, o->width_mm, o->radius_mm);
    }
    fputs("],\n \"objects\": [", f);
    for (int i = 0; i < s->world.n_objects; i++) {
        const scn_object_t *o = &s->world.objects[i];
        fprintf(f, "%s{\"name\": ", i ? ", " : "");
        put_string(f, o->name);
        fprintf(f, ", \"x_mm\": %.17g, \"y_mm\": %.17g, \"theta_rad\": %.17g, \"length_mm\": %.17g, "
                   "\"width_mm\": %.17g}", o->x_mm, o->y_mm, o->theta_rad, o->length_mm, o->width_mm);
    }
    fputs("],\n", f);
    put_formation(f, s);
    fprintf(f, " \"task_limits\": {\"straight_mm\": %d, \"rotate_deg\": %d, \"stop_ms\": %d, \"speed_mm_s\": %d},\n",
            SCN_STRAIGHT_MAX_MM, SCN_ROTATE_MAX_DEG, SCN_STOP_MAX_MS, SCN_SPEED_MAX_MM_S);
    fprintf(f, " \"radio\": %s, \"camera\": %s", s->radio.enabled ? "true" : "false",
            s->camera.enabled ? "true" : "false");
    if (s->init002.enabled) {          /* paper 002: what a reader of the run needs (tools/log/log002.py) */
        const scn_init002_t *c = &s->init002;
        fprintf(f, ",\n \"init002\": {\"leader\": %d, \"head_mm\": %.17g, \"radius_mm\": %.17g, "
                   "\"settle_mm\": %.17g, \"step_s\": %.17g, \"guard\": %s, \"slots\": [",
                c->leader_id, c->head_mm, c->radius_mm, c->settle_mm, c->step_s, c->guard ? "true" : "false");
        for (int i = 0; i < s->n_robots; i++)
            fprintf(f, "%s{\"id\": %d, \"right_mm\": %.17g, \"back_mm\": %.17g}", i ? ", " : "",
                    s->robots[i].id, c->slot_right_mm[i], c->slot_back_mm[i]);
        fputs("]}", f);
    }
    fputs("}\n", f);
    return ferror(f) ? -1 : 0;
}
