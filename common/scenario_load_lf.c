/* scenario_lf: the leader_follower section (see scenario_lf.h). */
#include "scenario_sections.h"

#include <math.h>
#include <stdio.h>
#include <string.h>

#include "scenario.h"

static int load_follower(yc_t *L, const yaml_node_t *n, const char *path, const scenario_t *s, scn_lf_t *lf,
                         scn_lf_follower_t *f, int wedge)
{
    static const char *const keys[] = { "id", "law", "l_mm", "phi_deg", "leader2", "l2_mm", NULL };
    static const char *const laws[] = { "eq3", "lpsi", "ll", NULL };
    double id, phi_deg = 0, leader2;
    yaml_node_t *law;
    if (!n || n->type != YAML_MAPPING_NODE)
        return yc_fail(L, n, path, "expected {id, l_mm, phi_deg}");
    if (yc_check_keys(L, n, path, keys) ||
        yc_get_int(L, n, path, "id", 1, 0, 1, SCN_MAX_ROBOT_ID, &id) ||
        yc_get_node(L, n, path, "law", 0, YAML_SCALAR_NODE, &law))
        return -1;
    f->law = SCN_LF_EQ3;
    if (law) {
        int k = 0;
        while (laws[k] && strcmp(yc_scalar(law), laws[k]) != 0)
            k++;
        if (!laws[k])
            return yc_fail(L, law, path, "law '%s' is not eq3, lpsi or ll", yc_scalar(law));
        f->law = (scn_lf_law_t)k;
    }
    int ll = f->law == SCN_LF_LL;
    if (wedge && (f->law != SCN_LF_LPSI || yc_map_get(L, n, "l_mm") || yc_map_get(L, n, "phi_deg")))
        return yc_fail(L, n, path, "in a wedge a follower keeps its slot by law lpsi: no other law, l_mm, phi_deg");
    if (yc_get_num(L, n, path, "l_mm", !wedge, 0, 100, 20000, &f->l_mm) ||
        yc_get_num(L, n, path, "phi_deg", !ll && !wedge, 0, 0, 360, &phi_deg) ||
        yc_get_int(L, n, path, "leader2", ll, 0, 1, SCN_MAX_ROBOT_ID, &leader2) ||
        yc_get_num(L, n, path, "l2_mm", ll, 0, 100, 20000, &f->l2_mm))
        return -1;
    if (!ll && (yc_map_get(L, n, "leader2") || yc_map_get(L, n, "l2_mm")))
        return yc_fail(L, yc_map_get(L, n, yc_map_get(L, n, "leader2") ? "leader2" : "l2_mm"), path,
                       "leader2 and l2_mm are for law ll only");
    if (ll && yc_map_get(L, n, "phi_deg"))
        return yc_fail(L, yc_map_get(L, n, "phi_deg"), path, "law ll keeps two distances: no phi_deg");
    f->id = (int)id;
    f->leader2_id = (int)leader2;
    if (ll && (scenario_robot_index(s, f->leader2_id) < 0 || f->leader2_id == f->id ||
               f->leader2_id == lf->leader_id))
        return yc_fail(L, yc_map_get(L, n, "leader2"), path,
                       "leader2 %d must be another robot of the scenario than the follower and the leader",
                       f->leader2_id);
    f->phi_rad = fmod(phi_deg, 360.0) * M_PI / 180.0;
    if (scenario_robot_index(s, f->id) < 0)
        return yc_fail(L, yc_map_get(L, n, "id"), path, "%d is not the id of a robot of the scenario", f->id);
    if (f->id == lf->leader_id)
        return yc_fail(L, yc_map_get(L, n, "id"), path, "robot %d is the leader", f->id);
    if (scenario_lf_follower(lf, f->id))
        return yc_fail(L, yc_map_get(L, n, "id"), path, "robot %d is listed twice", f->id);
    return 0;
}

int scenario_load_lf(yc_t *L, const yaml_node_t *root, scenario_t *s)
{
    static const char *const keys[] = { "leader", "followers", "k_per_s", "h_mm", "wander_mm_s", "wander_deg_s",
                                        "avoid_mm", "avoid_deg_s", "predict", "stale_ms", "role_switching", "mode",
                                        "reply_timeout_ms", "retry_ms", "clear_ms", "wedge", "path", "path_mm_s",
                                        "lookahead_mm", "path_max_deg_s", "max_mm_s", "max_deg_s", "guard_mm", NULL };
    static const char *const wedge_keys[] = { "back_mm", "side_mm", "column_mm", "clear_ms", "obstacle_mm", NULL };
    scn_lf_t *lf = &s->lf;
    yaml_node_t *n, *followers;
    double leader, wander_deg_s, avoid_deg_s, stale, reply, retry, clear;
    memset(lf, 0, sizeof *lf);
    if (yc_get_node(L, root, "", "leader_follower", 0, YAML_MAPPING_NODE, &n))
        return -1;
    if (!n)
        return 0;
    if (yc_check_keys(L, n, "leader_follower", keys) ||
        yc_get_int(L, n, "leader_follower", "leader", 1, 0, 1, SCN_MAX_ROBOT_ID, &leader) ||
        yc_get_node(L, n, "leader_follower", "followers", 1, YAML_SEQUENCE_NODE, &followers) ||
        yc_get_num(L, n, "leader_follower", "k_per_s", 0, 0.5515, 0.01, 100, &lf->k_per_s) ||
        yc_get_num(L, n, "leader_follower", "h_mm", 0, 100, 1, 2000, &lf->h_mm) ||
        yc_get_num(L, n, "leader_follower", "wander_mm_s", 0, 160, 0, 5000, &lf->wander_mm_s) ||
        yc_get_num(L, n, "leader_follower", "wander_deg_s", 0, 4, -360, 360, &wander_deg_s) ||
        yc_get_num(L, n, "leader_follower", "avoid_mm", 0, 800, 1, 10000, &lf->avoid_mm) ||
        yc_get_num(L, n, "leader_follower", "avoid_deg_s", 0, 30, 1, 360, &avoid_deg_s) ||
        yc_get_bool(L, n, "leader_follower", "predict", 1, &lf->predict) ||
        yc_get_int(L, n, "leader_follower", "stale_ms", 0, 1000, 10, 60000, &stale) ||
        yc_get_bool(L, n, "leader_follower", "role_switching", 0, &lf->role_switching) ||
        yc_get_int(L, n, "leader_follower", "reply_timeout_ms", 0, 1000, 10, 60000, &reply) ||
        yc_get_int(L, n, "leader_follower", "retry_ms", 0, 1000, 10, 60000, &retry) ||
        yc_get_int(L, n, "leader_follower", "clear_ms", 0, 2000, 0, 60000, &clear))
        return -1;
    yaml_node_t *mode;
    if (yc_get_node(L, n, "leader_follower", "mode", 0, YAML_SCALAR_NODE, &mode))
        return -1;
    if (mode && strcmp(yc_scalar(mode), "distributed") != 0 && strcmp(yc_scalar(mode), "centralized") != 0)
        return yc_fail(L, mode, "leader_follower.mode", "mode '%s' is not distributed or centralized",
                       yc_scalar(mode));
    lf->centralized = mode && strcmp(yc_scalar(mode), "centralized") == 0;
    if (lf->centralized && lf->role_switching)
        return yc_fail(L, mode, "leader_follower.mode",
                       "centralized: the leader commands every follower; role switching is for the distributed mode");
    lf->reply_timeout_ms = (int)reply;
    lf->retry_ms = (int)retry;
    lf->clear_ms = (int)clear;
    yaml_node_t *wedge, *path;
    double wclear, max_deg_s, path_max_deg_s;
    if (yc_get_node(L, n, "leader_follower", "wedge", 0, YAML_MAPPING_NODE, &wedge) ||
        yc_get_node(L, n, "leader_follower", "path", 0, YAML_SEQUENCE_NODE, &path) ||
        yc_get_num(L, n, "leader_follower", "path_mm_s", 0, 300, 1, 5000, &lf->path_mm_s) ||
        yc_get_num(L, n, "leader_follower", "lookahead_mm", 0, 500, 10, 10000, &lf->lookahead_mm) ||
        yc_get_num(L, n, "leader_follower", "path_max_deg_s", 0, 0, 0, 3600, &path_max_deg_s) ||
        yc_get_num(L, n, "leader_follower", "max_mm_s", 0, 0, 0, 5000, &lf->max_mm_s) ||
        yc_get_num(L, n, "leader_follower", "max_deg_s", 0, 300, 1, 3600, &max_deg_s) ||
        yc_get_num(L, n, "leader_follower", "guard_mm", 0, 0, 0, 10000, &lf->guard_mm))
        return -1;
    lf->max_rad_s = max_deg_s * M_PI / 180.0;
    lf->path_max_rad_s = path_max_deg_s * M_PI / 180.0;
    lf->wedge = wedge != NULL;
    if (wedge && (yc_check_keys(L, wedge, "leader_follower.wedge", wedge_keys) ||
                  yc_get_num(L, wedge, "leader_follower.wedge", "back_mm", 0, 600, 1, 10000, &lf->back_mm) ||
                  yc_get_num(L, wedge, "leader_follower.wedge", "side_mm", 0, 600, 1, 10000, &lf->side_mm) ||
                  yc_get_num(L, wedge, "leader_follower.wedge", "column_mm", 0, 800, 1, 10000, &lf->column_mm) ||
                  yc_get_int(L, wedge, "leader_follower.wedge", "clear_ms", 0, 2000, 0, 60000, &wclear) ||
                  yc_get_num(L, wedge, "leader_follower.wedge", "obstacle_mm", 0, 1000, 1, 10000,
                             &lf->wedge_obstacle_mm)))
        return -1;
    lf->wedge_clear_ms = wedge ? (int)wclear : 0;
    if (path) {
        int np = (int)(path->data.sequence.items.top - path->data.sequence.items.start);
        if (np < 2 || np > 8)
            return yc_fail(L, path, "leader_follower.path", "%d waypoints given, need 2 to 8", np);
        for (int i = 0; i < np; i++) {
            char wp[YC_PATH_LEN];
            const yaml_node_t *w = yaml_document_get_node(L->doc, path->data.sequence.items.start[i]);
            static const char *const wp_keys[] = { "x_mm", "y_mm", NULL };
            snprintf(wp, sizeof wp, "leader_follower.path[%d]", i);
            if (!w || w->type != YAML_MAPPING_NODE)
                return yc_fail(L, w, wp, "expected {x_mm, y_mm}");
            if (yc_check_keys(L, w, wp, wp_keys) || yc_get_num(L, w, wp, "x_mm", 1, 0, -1e6, 1e6, &lf->path_mm[i][0]) ||
                yc_get_num(L, w, wp, "y_mm", 1, 0, -1e6, 1e6, &lf->path_mm[i][1]))
                return -1;
        }
        lf->n_path = np;
    }
    lf->leader_id = (int)leader;
    lf->wander_rad_s = wander_deg_s * M_PI / 180.0;
    lf->avoid_rad_s = avoid_deg_s * M_PI / 180.0;
    lf->stale_ms = (int)stale;
    if (scenario_robot_index(s, lf->leader_id) < 0)
        return yc_fail(L, yc_map_get(L, n, "leader"), "leader_follower.leader",
                       "%d is not the id of a robot of the scenario", lf->leader_id);
    int count = (int)(followers->data.sequence.items.top - followers->data.sequence.items.start);
    if (count < 1 || count > SCN_LF_MAX_FOLLOWERS)
        return yc_fail(L, followers, "leader_follower.followers", "%d followers given, need 1 to %d", count,
                       SCN_LF_MAX_FOLLOWERS);
    for (int i = 0; i < count; i++) {
        char path[YC_PATH_LEN];
        snprintf(path, sizeof path, "leader_follower.followers[%d]", i);
        if (load_follower(L, yaml_document_get_node(L->doc, followers->data.sequence.items.start[i]), path, s,
                          lf, &lf->followers[i], lf->wedge))
            return -1;
        lf->n_followers++;
    }
    if (lf->wander_mm_s > s->model.no_load_speed_mm_s)
        return yc_fail(L, yc_map_get(L, n, "wander_mm_s"), "leader_follower.wander_mm_s",
                       "%g mm/s exceeds the motors' no-load speed %g mm/s", lf->wander_mm_s,
                       s->model.no_load_speed_mm_s);
    for (int i = 0; lf->role_switching && i < lf->n_followers; i++)
        if (lf->followers[i].law != SCN_LF_EQ3)
            return yc_fail(L, yc_map_get(L, n, "role_switching"), "leader_follower.role_switching",
                           "role switching is paper 001's, for eq3 followers only (follower %d has another law)",
                           lf->followers[i].id);
    for (int i = 1; lf->role_switching && i < lf->n_followers; i++)
        if (lf->followers[i].l_mm != lf->followers[0].l_mm)
            return yc_fail(L, yc_map_get(L, n, "role_switching"), "leader_follower.role_switching",
                           "a lender follows the borrower at the followers' l_mm: follower %d has %g mm, "
                           "follower %d %g mm", lf->followers[0].id, lf->followers[0].l_mm, lf->followers[i].id,
                           lf->followers[i].l_mm);
    if (lf->role_switching && s->radio.latency_ms >= lf->reply_timeout_ms)
        return yc_fail(L, yc_map_get(L, n, "role_switching"), "leader_follower.role_switching",
                       "radio latency %d ms is not below reply_timeout_ms %d: a grant would always come too late",
                       (int)s->radio.latency_ms, lf->reply_timeout_ms);
    if (!s->radio.enabled)
        return yc_fail(L, n, "leader_follower", "needs a radio section: the followers hear the leader on the radio");
    if (s->formation.enabled)
        return yc_fail(L, n, "leader_follower", "not with a formation section: a robot runs one formation law");
    lf->enabled = 1;
    return 0;
}

