/* sim000: paper 000's laws in closed loop on simple unicycles (no arena):
 * a scenario with a formation section (scenarios/paper000_track.yaml is
 * S000-1) run with the firmware modules coord (A10) and trigger (A6) and,
 * inside them, formation, coordmove and avoid, and with the command
 * center's decisions of host/planner/formation_plan.c (A9). Labelled "kinematic"
 * wherever it is reported: it is not the arena.
 *
 * From the scenario: the robots and their starts, the target's task list
 * (its path, driven by a turn-then-straight controller on its own
 * estimate), axis-aligned boxes and walls, the tags and their read radius,
 * the disturbance, the radio (loss per link, period; delivered in the next
 * tick), the range sensors, the formation section, duration and seed.
 * Robots: wheels follow their set points with a 50 ms first-order lag,
 * limited to the no-load speed; encoders are exact, so a robot's estimate
 * is its truth minus the disturbance (each period an unseen push of U[0,
 * max_mm] in a random direction and U[-max_deg, max_deg]); a tag read (the
 * true axle centre entering the read radius of a tag) resets the estimate
 * to the tag (A2) and is a coordination event. Range rays see the
 * obstacles and the other robots, as discs of the scenario's footprint
 * radius (also used for contacts and separation). Every robot broadcasts
 * its estimate, formation, slot and last self-assessment each radio
 * period; the command center hears the followers' broadcasts through the
 * same lossy radio, and its commands reach every follower.
 *
 *   sim000 SCENARIO [--seed N] [--no-tags] [--no-assess] [--no-repulsion]
 *          [--predict] [--guard] [--headfix] [--duration S] [--csv FILE]
 *
 * --no-* are the ablations (override the scenario); --predict and --guard
 * switch on coord.h's extensions (ours); --headfix the heading correction
 * between tag fixes of headfix.h (ours), with the host robot's gains.
 * The CSV has a row per follower per tick: time, true pose, estimate, the
 * target's TRUE pose, the current formation and slot offset, and 1 at a
 * coordination event; tools/exp/exp_000.py computes the paper's metric from
 * it. Stdout: switch times, contacts and the minimum separation. Exit 0, or
 * 2 on bad arguments or a scenario sim000 cannot run.
 */
#include <math.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "coord.h"
#include "err.h"
#include "formation.h"
#include "formation_plan.h"
#include "headfix.h"
#include "rng.h"
#include "scenario.h"
#include "trigger.h"

#define MAX_BOTS 9            /* the target and up to 8 followers */
#define MAX_BOXES SCN_MAX_OBSTACLES
#define MAX_LEGS SCN_MAX_TASKS
#define WHEEL_LAG_S 0.05

typedef struct { double x0, y0, x1, y1; } box_t;

typedef struct {
    double x, y, th;            /* truth */
    double xh, yh, thh;         /* estimate */
    double vl, vr;              /* actual wheel speeds [mm/s] */
    int tag_inside;             /* tag index the reader is inside, -1 none */
    int slot;                   /* follower slot, -1 = the target */
    trigger_t trig;
    headfix_t headfix;
    coord_t coord;
    coord_peer_t peers[MAX_BOTS];   /* last heard, by robot index */
    int heard[MAX_BOTS];
    float e_last;               /* last self-assessment, -1 none */
    uint8_t events;             /* A6 events of the last tick, for the next control step */
    float tx, ty, tth, tv;      /* the target's last broadcast: estimate [mm, rad], speed [mm/s] */
} bot_t;

typedef struct {                /* one leg of the target: turn to heading, then straight */
    double heading_rad, length_mm, speed_mm_s;
} leg_t;

static scenario_t scn;          /* large: not on the stack */
static box_t boxes[MAX_BOXES];
static int n_boxes;
static leg_t legs[MAX_LEGS];
static int n_legs;
static double radius_mm;

static double box_dist(const box_t *b, double x, double y)
{
    double dx = x < b->x0 ? b->x0 - x : x > b->x1 ? x - b->x1 : 0;
    double dy = y < b->y0 ? b->y0 - y : y > b->y1 ? y - b->y1 : 0;
    return sqrt(dx * dx + dy * dy);
}

/* first hit of the ray from (x, y) along angle a with the boxes and the
 * other robots' discs, or max_mm */
static double ray_cast(const bot_t *bots, int n, int self, double x, double y, double a, double max_mm)
{
    double c = cos(a), s = sin(a), best = max_mm;
    for (int i = 0; i < n_boxes; i++) {
        const box_t *b = &boxes[i];
        double t0 = 0, t1 = best;
        double lo[2] = { b->x0, b->y0 }, hi[2] = { b->x1, b->y1 }, o[2] = { x, y }, d[2] = { c, s };
        int hit = 1;
        for (int k = 0; k < 2 && hit; k++) {
            if (fabs(d[k]) < 1e-12) {
                if (o[k] < lo[k] || o[k] > hi[k])
                    hit = 0;
            } else {
                double ta = (lo[k] - o[k]) / d[k], tb = (hi[k] - o[k]) / d[k];
                if (ta > tb) { double t = ta; ta = tb; tb = t; }
                if (ta > t0) t0 = ta;
                if (tb < t1) t1 = tb;
                if (t0 > t1) hit = 0;
            }
        }
        if (hit && t0 < best)
            best = t0;
    }
    for (int j = 0; j < n; j++) {
        double px = bots[j].x - x, py = bots[j].y - y, along = px * c + py * s;
        double perp2 = px * px + py * py - along * along;
        if (j == self || along <= 0 || perp2 > radius_mm * radius_mm)
            continue;
        double t = along - sqrt(radius_mm * radius_mm - perp2);
        if (t > 0 && t < best)
            best = t;
    }
    return best;
}

/* wheels: first-order lag toward the set points, then exact unicycle
 * integration of truth and estimate over dt */
static void drive(bot_t *b, double vl_set, double vr_set, double dt)
{
    double vmax = scn.model.no_load_speed_mm_s, wb = scn.model.wheel_base_mm;
    vl_set = fmax(-vmax, fmin(vmax, vl_set));
    vr_set = fmax(-vmax, fmin(vmax, vr_set));
    b->vl += (vl_set - b->vl) * dt / WHEEL_LAG_S;
    b->vr += (vr_set - b->vr) * dt / WHEEL_LAG_S;
    double v = 0.5 * (b->vl + b->vr), w = (b->vr - b->vl) / wb;
    double mid = b->th + 0.5 * w * dt, midh = b->thh + 0.5 * w * dt;
    b->x += v * dt * cos(mid);
    b->y += v * dt * sin(mid);
    b->th = scenario_wrap_rad(b->th + w * dt);
    b->xh += v * dt * cos(midh);
    b->yh += v * dt * sin(midh);
    b->thh = scenario_wrap_rad(b->thh + w * dt);
}

/* the world as sim000 models it: axis-aligned boxes and walls, the target's legs */
static int load_world(const char *path, int target)
{
    for (int i = 0; i < scn.world.n_obstacles; i++) {
        const scn_obstacle_t *o = &scn.world.obstacles[i];
        double c = fabs(cos(o->theta_rad)), s = fabs(sin(o->theta_rad));
        if (o->kind == SCN_OBST_CYLINDER || (c > 1e-9 && s > 1e-9)) {
            fprintf(stderr, "sim000: %s: obstacles[%d]: only axis-aligned boxes and walls are modelled\n", path, i);
            return -1;
        }
        double hx = 0.5 * (c * o->length_mm + s * o->width_mm), hy = 0.5 * (s * o->length_mm + c * o->width_mm);
        boxes[n_boxes++] = (box_t){ o->x_mm - hx, o->y_mm - hy, o->x_mm + hx, o->y_mm + hy };
    }
    const scn_robot_t *r = &scn.robots[target];
    double h = r->theta_rad;
    for (int i = 0; i < r->n_tasks; i++) {
        const scn_task_t *t = &r->tasks[i];
        if (t->kind == SCN_TASK_ROTATE)
            h = scenario_wrap_rad(h + t->value);
        else if (t->kind == SCN_TASK_STRAIGHT && t->value > 0)
            legs[n_legs++] = (leg_t){ h, t->value, t->speed_mm_s > 0 ? t->speed_mm_s : scn.model.cruise_speed_mm_s };
        else if (t->kind != SCN_TASK_STOP) {
            fprintf(stderr, "sim000: %s: the target's task %d: only rotations, forward straights and stops\n",
                    path, i + 1);
            return -1;
        }
    }
    return 0;
}

int main(int argc, char **argv)
{
    const char *path = NULL, *csv_path = NULL;
    long seed = -1;
    int no_tags = 0, no_assess = 0, no_repulsion = 0, predict = 0, guard = 0, heading_fix = 0;
    double duration_s = -1;
    for (int i = 1; i < argc; i++) {
        if (!strcmp(argv[i], "--help")) {
            printf("usage: sim000 SCENARIO [--seed N] [--no-tags] [--no-assess] [--no-repulsion] [--predict]\n"
                   "              [--guard] [--headfix] [--duration S] [--csv FILE]\n"
                   "paper 000's formation loop on simple unicycles (see tools/sim000.c)\n");
            return 0;
        } else if (!strcmp(argv[i], "--seed") && i + 1 < argc) seed = atol(argv[++i]);
        else if (!strcmp(argv[i], "--duration") && i + 1 < argc) duration_s = atof(argv[++i]);
        else if (!strcmp(argv[i], "--csv") && i + 1 < argc) csv_path = argv[++i];
        else if (!strcmp(argv[i], "--no-tags")) no_tags = 1;
        else if (!strcmp(argv[i], "--no-assess")) no_assess = 1;
        else if (!strcmp(argv[i], "--no-repulsion")) no_repulsion = 1;
        else if (!strcmp(argv[i], "--predict")) predict = 1;
        else if (!strcmp(argv[i], "--guard")) guard = 1;
        else if (!strcmp(argv[i], "--headfix")) heading_fix = 1;
        else if (argv[i][0] != '-' && !path) path = argv[i];
        else {
            fprintf(stderr, "sim000: unknown or incomplete argument '%s' (try --help)\n", argv[i]);
            return 2;
        }
    }
    char err[512];
    if (!path) {
        fprintf(stderr, "sim000: no scenario given (try --help)\n");
        return 2;
    }
    if (scenario_load(&scn, path, err, sizeof err) != 0) {
        fprintf(stderr, "%s\n", err);
        return 2;
    }
    const scn_formation_t *fs = &scn.formation;
    formation_plan_t plan;
    if (formation_plan_init(&plan, &scn) != 0 || scn.n_robots > MAX_BOTS || fs->start == FORMATION_CUSTOM) {
        fprintf(stderr, "sim000: %s: needs a formation section with a built-in start shape and at most %d robots\n",
                path, MAX_BOTS);
        return 2;
    }
    const int n = scn.n_robots, target = scenario_robot_index(&scn, fs->target_id);
    if (load_world(path, target))
        return 2;
    if (seed >= 0)
        scn.seed = (uint64_t)seed;
    if (duration_s > 0)
        scn.duration_s = duration_s;
    if (!(scn.duration_s > 0 && scn.duration_s < 3600)) {
        fprintf(stderr, "sim000: --duration must be in (0, 3600) s\n");
        return 2;
    }
    FILE *csv = NULL;
    if (csv_path && !(csv = fopen(csv_path, "w"))) {
        fprintf(stderr, "sim000: cannot write %s\n", csv_path);
        return 2;
    }
    double back_mm;
    scenario_footprint(&scn, &back_mm, &radius_mm);

    const int dt_ms = scn.tick_ms;
    const int radio_ticks = (int)lround(scn.radio.period_ms / dt_ms);
    const int disturb_ticks = scn.faults.disturbance ? (int)lround(scn.faults.disturbance_period_s * 1000 / dt_ms) : 0;
    const double loss = scn.radio.loss_probability;
    const int n_rays = scn.model.n_ranges;
    const float ray_max = n_rays ? (float)scn.model.ranges[0].max_range_mm : 1.0f;
    const trigger_cfg_t tcfg = { TRIGGER_DEFAULT_PERIOD_MM };
    const headfix_cfg_t hcfg = { heading_fix ? 0.5f : 0.0f, 250.0f, 0.26f };   /* as the host robot */
    coord_cfg_t ccfg;
    coord_default_cfg(&ccfg, (float)scn.model.wheel_base_mm, (float)fs->v_max_mm_s, (uint16_t)fs->cycle_ms, ray_max);
    if (no_assess || !fs->self_assessment)
        ccfg.k_c_1_s = 0.0f;
    if (no_repulsion || !fs->repulsion)
        ccfg.avoid.k_eps = 1e-6f;   /* ~0 push; the field still counts as active for "faster" */
    ccfg.predict = (uint8_t)(predict || fs->predict);
    ccfg.guard = (uint8_t)guard;

    rng_t rng_dist, rng_ray, rng_loss;
    rng_init(&rng_dist, scn.seed, 1);
    rng_init(&rng_ray, scn.seed, 2);
    rng_init(&rng_loss, scn.seed, 3);
    const int n_tags = (no_tags || !scn.rfid.enabled) ? 0 : scn.rfid.n_tags;

    static bot_t bots[MAX_BOTS];
    for (int i = 0; i < n; i++) {
        bot_t *b = &bots[i];
        b->x = b->xh = scn.robots[i].x_mm;
        b->y = b->yh = scn.robots[i].y_mm;
        b->th = b->thh = scn.robots[i].theta_rad;
        b->tag_inside = -1;
        b->slot = scenario_formation_slot(fs, scn.robots[i].id);
        b->e_last = -1.0f;
        (void)trigger_init(&b->trig, &tcfg);
        (void)headfix_init(&b->headfix, &hcfg);
        if (coord_init(&b->coord, &ccfg) != ERR_OK) {
            fprintf(stderr, "sim000: bad coord configuration\n");
            return 2;
        }
    }
    int leg = 0, leg_phase = 0;       /* the target: leg, 0 turning, 1 straight */
    double leg_x = bots[target].xh, leg_y = bots[target].yh;
    double heard_x[FORMATION_MAX_SLOTS], heard_y[FORMATION_MAX_SLOTS];
    int heard_ok[FORMATION_MAX_SLOTS] = { 0 };
    int formation = 0;
    formation_shape_t shape;
    const formation_cfg_t fcfg = { (float)fs->spacing_mm, (float)fs->column_spacing_mm };
    long contacts_rr = 0, contacts_obst = 0;
    static int touching[MAX_BOTS][MAX_BOTS + MAX_BOXES];
    double min_sep = 1e9;
    const long n_ticks = lround(scn.duration_s * 1000 / dt_ms);
    if (csv)
        fprintf(csv, "t_ms,id,x,y,th,xh,yh,tx,ty,tth,formation,fwd,left,event\n");

    for (long k = 0; k <= n_ticks; k++) {
        uint32_t now = (uint32_t)(k * dt_ms);
        /* command center (A9) on what it heard */
        if (formation_plan_update(&plan, heard_x, heard_y, heard_ok) || !formation) {
            formation = plan.formation;
            (void)formation_make(&shape, (uint8_t)formation, &fcfg);
            for (int i = 0; i < n; i++)
                if (bots[i].slot >= 0)
                    (void)coord_set_formation(&bots[i].coord, &shape, (uint8_t)bots[i].slot);
            printf("t = %5.1f s: %s\n", now / 1000.0,
                   formation == FORMATION_LINE ? "line" : formation == FORMATION_COLUMN ? "column"
                   : formation == FORMATION_WEDGE ? "wedge" : "diamond");
        }
        /* radio: the broadcasts of the previous tick arrive now, each link losing its share */
        if (k % radio_ticks == 1 % radio_ticks) {
            for (int s = 0; s < n; s++) {
                for (int r = 0; r < n; r++) {
                    if (r == s || bots[r].slot < 0 || rng_uniform(&rng_loss) < loss)
                        continue;
                    coord_peer_t *p = &bots[r].peers[s];
                    p->id = (int16_t)scn.robots[s].id;
                    p->formation = (uint8_t)(s == target ? 0 : formation);
                    p->slot = (int8_t)bots[s].slot;
                    p->x_mm = (float)bots[s].xh;
                    p->y_mm = (float)bots[s].yh;
                    p->e_mm = bots[s].e_last;
                    p->heard_ms = now;
                    bots[r].heard[s] = 1;
                    if (s == target) {
                        bots[r].tx = (float)bots[s].xh;
                        bots[r].ty = (float)bots[s].yh;
                        bots[r].tth = (float)bots[s].thh;
                        bots[r].tv = (float)(0.5 * (bots[s].vl + bots[s].vr));
                    }
                }
                if (bots[s].slot >= 0 && rng_uniform(&rng_loss) >= loss) {   /* the command center */
                    heard_x[bots[s].slot] = bots[s].xh;
                    heard_y[bots[s].slot] = bots[s].yh;
                    heard_ok[bots[s].slot] = 1;
                }
            }
        }
        /* each robot's control step, all from the state at the start of the tick */
        double set[MAX_BOTS][2];
        for (int i = 0; i < n; i++) {
            bot_t *b = &bots[i];
            set[i][0] = set[i][1] = 0;
            if (i == target) {   /* turn then straight per leg, on its own estimate */
                if (leg < n_legs) {
                    const leg_t *L = &legs[leg];
                    double e = scenario_wrap_rad(L->heading_rad - b->thh), wb = scn.model.wheel_base_mm;
                    if (leg_phase == 0) {
                        if (fabs(e) > 0.005) {
                            double r = fmin(L->speed_mm_s, fmax(5.0, 20.0 * fabs(e) * wb / 2));
                            set[i][0] = e > 0 ? -r : r;
                            set[i][1] = -set[i][0];
                        } else {
                            leg_phase = 1;
                            leg_x = b->xh;
                            leg_y = b->yh;
                        }
                    }
                    if (leg_phase == 1) {
                        double done = (b->xh - leg_x) * cos(L->heading_rad) + (b->yh - leg_y) * sin(L->heading_rad);
                        if (done >= L->length_mm - 0.5) {
                            leg++;
                            leg_phase = 0;
                        } else {
                            double v = fmin(L->speed_mm_s, fmax(5.0, 20.0 * (L->length_mm - done)));
                            set[i][0] = v - 200.0 * e;
                            set[i][1] = v + 200.0 * e;
                        }
                    }
                }
                continue;
            }
            if (b->slot < 0)
                continue;        /* a robot outside the formation stands */
            coord_input_t in;
            coord_output_t out;
            avoid_range_t rays[SCN_MAX_RANGES];
            coord_peer_t peers[MAX_BOTS];
            uint8_t np = 0;
            memset(&in, 0, sizeof in);
            for (int r = 0; r < n_rays; r++) {
                const scn_range_t *rs = &scn.model.ranges[r];
                double ang = rs->angle_deg * M_PI / 180;
                double d = ray_cast(bots, n, i, b->x, b->y, b->th + ang, rs->max_range_mm);
                if (d < rs->max_range_mm)
                    d = fmin(rs->max_range_mm, fmax(0.0, d + rs->noise_std_mm * rng_normal(&rng_ray)));
                rays[r].angle_rad = (float)ang;
                rays[r].dist_mm = (float)d;
            }
            for (int s = 0; s < n; s++)
                if (s != i && s != target && b->heard[s])
                    peers[np++] = b->peers[s];
            in.now_ms = now;
            in.x_mm = (float)b->xh;
            in.y_mm = (float)b->yh;
            in.theta_rad = (float)b->thh;
            in.events = b->events;    /* A6 of the last tick (after its tag fix, A2) */
            in.has_target = (uint8_t)b->heard[target];
            in.target_x_mm = b->tx;
            in.target_y_mm = b->ty;
            in.target_theta_rad = b->tth;
            in.target_v_mm_s = b->tv;
            in.target_heard_ms = b->peers[target].heard_ms;
            in.peers = peers;
            in.n_peers = np;
            in.ranges = rays;
            in.n_ranges = (uint8_t)n_rays;
            coord_step(&b->coord, &in, &out);
            set[i][0] = out.v_left_mm_s;
            set[i][1] = out.v_right_mm_s;
            if (out.assessed)
                b->e_last = out.e_mm;
            if (csv) {
                const formation_offset_t *o = &shape.offset[b->slot];
                fprintf(csv, "%u,%d,%.2f,%.2f,%.4f,%.2f,%.2f,%.2f,%.2f,%.4f,%d,%d,%d,%d\n", now, scn.robots[i].id,
                        b->x, b->y, b->th, b->xh, b->yh, bots[target].x, bots[target].y, bots[target].th, formation,
                        o->forward_mm, o->left_mm, out.assessed);
            }
        }
        /* physics and sensing of the tick */
        for (int i = 0; i < n; i++) {
            bot_t *b = &bots[i];
            double x0 = b->xh, y0 = b->yh;
            drive(b, set[i][0], set[i][1], dt_ms / 1000.0);
            if (disturb_ticks && k > 0 && k % disturb_ticks == 0) {   /* the unseen push of each period */
                double m = scn.faults.disturbance_max_mm * rng_uniform(&rng_dist);
                double a = 2 * M_PI * rng_uniform(&rng_dist);
                b->x += m * cos(a);
                b->y += m * sin(a);
                b->th = scenario_wrap_rad(b->th + (2 * rng_uniform(&rng_dist) - 1) *
                                                      scn.faults.disturbance_max_deg * M_PI / 180);
            }
            uint8_t tag_read = 0;
            int inside = -1;
            for (int t = 0; t < n_tags; t++)
                if (hypot(b->x - scn.rfid.tags[t].x_mm, b->y - scn.rfid.tags[t].y_mm) < scn.rfid.radius_mm)
                    inside = t;
            headfix_travel(&b->headfix, (float)(b->xh - x0), (float)(b->yh - y0));
            if (inside >= 0 && inside != b->tag_inside) {
                b->xh = scn.rfid.tags[inside].x_mm;
                b->yh = scn.rfid.tags[inside].y_mm;
                b->thh = scenario_wrap_rad(b->thh + headfix_at_fix(&b->headfix, (float)b->xh, (float)b->yh));
                tag_read = 1;
            }
            b->tag_inside = inside;
            /* odometric travel of the tick; a fix is not travel */
            b->events = trigger_update(&b->trig, tag_read ? 0.0f : (float)hypot(b->xh - x0, b->yh - y0), tag_read);
        }
        /* contacts and separation, from the truth */
        for (int i = 0; i < n; i++) {
            for (int j = i + 1; j < n; j++) {
                double sep = hypot(bots[i].x - bots[j].x, bots[i].y - bots[j].y) - 2 * radius_mm;
                if (sep < min_sep)
                    min_sep = sep;
                int now_touch = sep < 0;
                if (now_touch && !touching[i][j])
                    contacts_rr++;
                touching[i][j] = now_touch;
            }
            for (int o = 0; o < n_boxes; o++) {
                int now_touch = box_dist(&boxes[o], bots[i].x, bots[i].y) < radius_mm;
                if (now_touch && !touching[i][MAX_BOTS + o])
                    contacts_obst++;
                touching[i][MAX_BOTS + o] = now_touch;
            }
        }
    }
    printf("contacts: robot-robot %ld, robot-obstacle %ld\n", contacts_rr, contacts_obst);
    printf("min separation: %.1f mm (footprint discs of %.0f mm)\n", min_sep, radius_mm);
    if (csv)
        fclose(csv);
    return 0;
}
