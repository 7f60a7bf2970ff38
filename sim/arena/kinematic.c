/* kinematic: see kinematic.h. Host code (sim/): heap and libm allowed. */
#include "kinematic.h"

#include <math.h>
#include <stdlib.h>
#include <string.h>

typedef struct {
    double x_mm, y_mm, theta_rad;  /* axle centre, world frame */
    double v_mm_s, w_rad_s;        /* during the last step */
    double duty[2];                /* 0 = left, 1 = right, [-1, 1] */
    double angle_rad[2];           /* accumulated wheel angles */
    double rim_speed_mm_s;         /* wheel rim speed at duty 1 */
    double wheel_radius_mm, wheel_base_mm;
    uint16_t ticks_per_rev;
    double centre_back_mm;         /* chassis centre behind the axle [mm] */
    double radius_mm;              /* disc radius around the chassis centre */
    int32_t cell_x, cell_y;        /* hash grid cell of the disc centre */
    uint8_t wall_touch;            /* touching a wall after the last step */
    uint8_t wall_touched;          /* touched a wall during the last kin_advance() */
    int16_t obst_touch;            /* obstacle touching after the last step, -1 none */
    int16_t obst_touched;          /* obstacle touched during the last kin_advance(), -1 none */
} kin_robot_t;

typedef struct {                   /* a static obstacle: a box (hx, hy > 0) or a disc (rad > 0) */
    double x_mm, y_mm, c, s;       /* centre; cos, sin of its heading */
    double hx_mm, hy_mm, rad_mm;
    int is_wall;
} kin_obst_t;

struct kin_world {
    int n;
    kin_robot_t *r;
    double step_s;
    double x_min_mm, x_max_mm, y_min_mm, y_max_mm;
    int walls;
    double cell_mm;                /* hash grid cell: 2 * largest radius */
    uint32_t buckets;              /* power of two >= 2n */
    uint32_t *bucket_start;        /* [buckets + 1]: prefix sums (counting sort) */
    int *bucket_item;              /* [n]: robot indices, grouped by bucket */
    uint64_t *pairs, *pairs_prev;  /* sorted keys of touching pairs, this and the last step */
    int n_pairs, n_pairs_prev, cap_pairs;
    uint64_t *touched;             /* sorted, unique: pairs touching during the last kin_advance() */
    int n_touched, cap_touched;
    long robot_contacts, wall_contacts, obstacle_contacts;
    kin_obst_t obst[KIN_MAX_OBSTACLES];
    int n_obst;
};

static double centre_x(const kin_robot_t *r) { return r->x_mm - r->centre_back_mm * cos(r->theta_rad); }
static double centre_y(const kin_robot_t *r) { return r->y_mm - r->centre_back_mm * sin(r->theta_rad); }

static uint32_t bucket_of(const kin_world_t *k, int32_t cx, int32_t cy)
{
    uint32_t h = (uint32_t)cx * 73856093u ^ (uint32_t)cy * 19349663u;
    return h & (k->buckets - 1);
}

kin_world_t *kin_create(const phys_arena_cfg_t *arena, int n, const phys_robot_cfg_t cfg[],
                        const phys_pose_t start[])
{
    kin_world_t *k = calloc(1, sizeof *k);
    if (!k)
        return NULL;
    k->n = n;
    k->step_s = arena->substep_s;
    k->x_min_mm = arena->x_min_mm;
    k->x_max_mm = arena->x_max_mm;
    k->y_min_mm = arena->y_min_mm;
    k->y_max_mm = arena->y_max_mm;
    k->walls = arena->walls;
    for (k->buckets = 1; k->buckets < 2u * (uint32_t)(n > 0 ? n : 1); k->buckets <<= 1)
        ;
    k->r = calloc((size_t)(n > 0 ? n : 1), sizeof *k->r);
    k->bucket_start = calloc(k->buckets + 1, sizeof *k->bucket_start);
    k->bucket_item = calloc((size_t)(n > 0 ? n : 1), sizeof *k->bucket_item);
    k->cap_pairs = 4 * (n > 0 ? n : 1);   /* discs: at most 6 touching neighbours each, 3n pairs */
    k->pairs = calloc((size_t)k->cap_pairs, sizeof *k->pairs);
    k->pairs_prev = calloc((size_t)k->cap_pairs, sizeof *k->pairs_prev);
    k->cap_touched = 2 * k->cap_pairs;
    k->touched = calloc((size_t)k->cap_touched, sizeof *k->touched);
    if (!k->r || !k->bucket_start || !k->bucket_item || !k->pairs || !k->pairs_prev || !k->touched) {
        kin_destroy(k);
        return NULL;
    }
    double largest = 1.0;
    for (int i = 0; i < n; i++) {
        kin_robot_t *r = &k->r[i];
        const phys_robot_cfg_t *c = &cfg[i];
        r->x_mm = start[i].x_mm;
        r->y_mm = start[i].y_mm;
        r->theta_rad = start[i].theta_rad;
        r->rim_speed_mm_s = c->no_load_speed_mm_s;
        r->wheel_radius_mm = c->wheel_radius_mm;
        r->wheel_base_mm = c->wheel_base_mm;
        r->ticks_per_rev = c->ticks_per_rev;
        /* the ODE robot's axle is a quarter chassis length ahead of its centre */
        r->centre_back_mm = 0.25 * c->chassis_length_mm;
        double chassis = hypot(0.5 * c->chassis_length_mm, 0.5 * c->chassis_width_mm);
        double wheel = hypot(r->centre_back_mm + c->wheel_radius_mm, 0.5 * (c->wheel_base_mm + c->wheel_width_mm));
        r->radius_mm = fmax(chassis, wheel);
        r->obst_touch = r->obst_touched = -1;
        largest = fmax(largest, r->radius_mm);
    }
    k->cell_mm = 2.0 * largest;
    return k;
}

void kin_destroy(kin_world_t *k)
{
    if (!k)
        return;
    free(k->r);
    free(k->bucket_start);
    free(k->bucket_item);
    free(k->pairs);
    free(k->pairs_prev);
    free(k->touched);
    free(k);
}

void kin_set_duty(kin_world_t *k, int i, double duty_left, double duty_right)
{
    k->r[i].duty[0] = duty_left;
    k->r[i].duty[1] = duty_right;
}

/* Rebuild the hash grid (counting sort of the robots by bucket). */
static void index_build(kin_world_t *k)
{
    memset(k->bucket_start, 0, (k->buckets + 1) * sizeof *k->bucket_start);
    for (int i = 0; i < k->n; i++) {
        kin_robot_t *r = &k->r[i];
        r->cell_x = (int32_t)floor(centre_x(r) / k->cell_mm);
        r->cell_y = (int32_t)floor(centre_y(r) / k->cell_mm);
        k->bucket_start[bucket_of(k, r->cell_x, r->cell_y) + 1]++;
    }
    for (uint32_t b = 0; b < k->buckets; b++)
        k->bucket_start[b + 1] += k->bucket_start[b];
    /* place in index order, so each bucket lists its robots in ascending order */
    uint32_t *fill = k->bucket_start;   /* reuse: shift back after */
    for (int i = 0; i < k->n; i++) {
        uint32_t b = bucket_of(k, k->r[i].cell_x, k->r[i].cell_y);
        k->bucket_item[fill[b]++] = i;
    }
    for (uint32_t b = k->buckets; b > 0; b--)
        k->bucket_start[b] = k->bucket_start[b - 1];
    k->bucket_start[0] = 0;
}

static int cmp_u64(const void *a, const void *b)
{
    uint64_t x = *(const uint64_t *)a, y = *(const uint64_t *)b;
    return x < y ? -1 : x > y;
}

static void note_pair(kin_world_t *k, int i, int j)
{
    if (k->n_pairs < k->cap_pairs)
        k->pairs[k->n_pairs++] = (uint64_t)i << 32 | (uint32_t)j;
}

/* Push overlapping discs apart (half each, along the centre line). */
static void separate(kin_world_t *k)
{
    index_build(k);
    k->n_pairs = 0;
    for (int i = 0; i < k->n; i++) {
        kin_robot_t *a = &k->r[i];
        for (int dy = -1; dy <= 1; dy++)
            for (int dx = -1; dx <= 1; dx++) {
                int32_t cx = a->cell_x + dx, cy = a->cell_y + dy;
                uint32_t b = bucket_of(k, cx, cy);
                for (uint32_t e = k->bucket_start[b]; e < k->bucket_start[b + 1]; e++) {
                    int j = k->bucket_item[e];
                    kin_robot_t *o = &k->r[j];
                    if (j <= i || o->cell_x != cx || o->cell_y != cy)
                        continue;   /* each pair once; skip other cells sharing the bucket */
                    double ex = centre_x(o) - centre_x(a), ey = centre_y(o) - centre_y(a);
                    double d = hypot(ex, ey), need = a->radius_mm + o->radius_mm;
                    if (d >= need)
                        continue;
                    if (d < 1e-9) {   /* coincident: separate along +x, lower index to -x */
                        ex = 1.0;
                        ey = 0.0;
                        d = 1.0;
                        need += 1.0;
                    }
                    double push = 0.5 * (need - d) / d;
                    a->x_mm -= push * ex;
                    a->y_mm -= push * ey;
                    o->x_mm += push * ex;
                    o->y_mm += push * ey;
                    note_pair(k, i, j);
                }
            }
    }
    /* contacts that begin now: pairs touching now that did not touch last step */
    qsort(k->pairs, (size_t)k->n_pairs, sizeof *k->pairs, cmp_u64);
    for (int p = 0, q = 0; p < k->n_pairs; p++) {
        while (q < k->n_pairs_prev && k->pairs_prev[q] < k->pairs[p])
            q++;
        if (q >= k->n_pairs_prev || k->pairs_prev[q] != k->pairs[p])
            k->robot_contacts++;
    }
    /* this step's pairs join those of the advance so far (both sorted) */
    for (int p = 0; p < k->n_pairs; p++) {
        if (k->n_touched == k->cap_touched)
            break;   /* more pairs than discs can have neighbours: drop, never overflow */
        k->touched[k->n_touched++] = k->pairs[p];
    }
    qsort(k->touched, (size_t)k->n_touched, sizeof *k->touched, cmp_u64);
    int u = 0;
    for (int p = 0; p < k->n_touched; p++)
        if (u == 0 || k->touched[u - 1] != k->touched[p])
            k->touched[u++] = k->touched[p];
    k->n_touched = u;
    uint64_t *t = k->pairs_prev;
    k->pairs_prev = k->pairs;
    k->pairs = t;
    k->n_pairs_prev = k->n_pairs;
}

static void keep_inside(kin_world_t *k)
{
    for (int i = 0; i < k->n; i++) {
        kin_robot_t *r = &k->r[i];
        double cx = centre_x(r), cy = centre_y(r), rad = r->radius_mm, sx = 0, sy = 0;
        if (cx - rad < k->x_min_mm) sx = k->x_min_mm - (cx - rad);
        if (cx + rad > k->x_max_mm) sx = k->x_max_mm - (cx + rad);
        if (cy - rad < k->y_min_mm) sy = k->y_min_mm - (cy - rad);
        if (cy + rad > k->y_max_mm) sy = k->y_max_mm - (cy + rad);
        int touch = sx != 0 || sy != 0;
        r->x_mm += sx;
        r->y_mm += sy;
        if (touch && !r->wall_touch)
            k->wall_contacts++;
        if (touch)
            r->wall_touched = 1;
        r->wall_touch = (uint8_t)touch;
    }
}

int kin_add_obstacle(kin_world_t *k, double x_mm, double y_mm, double theta_rad, double length_mm,
                     double width_mm, double radius_mm, int is_wall)
{
    if (k->n_obst == KIN_MAX_OBSTACLES)
        return -1;
    kin_obst_t *o = &k->obst[k->n_obst];
    *o = (kin_obst_t){ x_mm, y_mm, cos(theta_rad), sin(theta_rad), 0.5 * length_mm, 0.5 * width_mm, radius_mm,
                       is_wall != 0 };
    return k->n_obst++;
}

/* The push (*px, *py) that takes a disc at (cx, cy) of radius rad out of
 * obstacle o; 0 if they do not overlap. A centre inside a box leaves by
 * its nearest face. */
static int obst_push(const kin_obst_t *o, double cx, double cy, double rad, double *px, double *py)
{
    double dx = cx - o->x_mm, dy = cy - o->y_mm;
    if (o->rad_mm > 0) {
        double d = hypot(dx, dy), need = o->rad_mm + rad;
        if (d >= need)
            return 0;
        if (d < 1e-9) {
            dx = 1.0;
            dy = 0.0;
            d = 1.0;
        }
        *px = dx / d * (need - d);
        *py = dy / d * (need - d);
        return 1;
    }
    double u = dx * o->c + dy * o->s, v = -dx * o->s + dy * o->c;   /* box frame */
    double qu = fmax(-o->hx_mm, fmin(o->hx_mm, u)), qv = fmax(-o->hy_mm, fmin(o->hy_mm, v));
    double eu = u - qu, ev = v - qv, d = hypot(eu, ev), pu, pv;
    if (d >= rad)
        return 0;
    if (d > 1e-9) {
        pu = eu / d * (rad - d);
        pv = ev / d * (rad - d);
    } else {   /* the centre is inside: out by the nearest face */
        double fu = o->hx_mm - fabs(u), fv = o->hy_mm - fabs(v);
        pu = fu <= fv ? (u >= 0 ? 1 : -1) * (fu + rad) : 0;
        pv = fu <= fv ? 0 : (v >= 0 ? 1 : -1) * (fv + rad);
    }
    *px = pu * o->c - pv * o->s;
    *py = pu * o->s + pv * o->c;
    return 1;
}

/* Discs out of the obstacles (in the obstacles' order); contacts counted
 * once per touching spell, wall obstacles as walls. */
static void keep_off_obstacles(kin_world_t *k)
{
    for (int i = 0; i < k->n; i++) {
        kin_robot_t *r = &k->r[i];
        int touching = -1;
        for (int j = 0; j < k->n_obst; j++) {
            double px, py;
            if (!obst_push(&k->obst[j], centre_x(r), centre_y(r), r->radius_mm, &px, &py))
                continue;
            r->x_mm += px;
            r->y_mm += py;
            if (touching < 0)
                touching = j;
        }
        if (touching >= 0 && touching != r->obst_touch) {
            if (k->obst[touching].is_wall)
                k->wall_contacts++;
            else
                k->obstacle_contacts++;
        }
        if (touching >= 0)
            r->obst_touched = (int16_t)touching;
        r->obst_touch = (int16_t)touching;
    }
}

void kin_advance(kin_world_t *k, double dt_s)
{
    if (!(dt_s > 0))
        return;
    long steps = lround(dt_s / k->step_s);
    k->n_touched = 0;
    for (int i = 0; i < k->n; i++) {
        k->r[i].wall_touched = 0;
        k->r[i].obst_touched = -1;
    }
    for (long s = 0; s < steps; s++) {
        for (int i = 0; i < k->n; i++) {
            kin_robot_t *r = &k->r[i];
            double vl = r->duty[0] * r->rim_speed_mm_s, vr = r->duty[1] * r->rim_speed_mm_s;
            double h = k->step_s;
            r->v_mm_s = 0.5 * (vl + vr);
            r->w_rad_s = (vr - vl) / r->wheel_base_mm;
            double mid = r->theta_rad + 0.5 * h * r->w_rad_s;   /* midpoint rule */
            r->x_mm += h * r->v_mm_s * cos(mid);
            r->y_mm += h * r->v_mm_s * sin(mid);
            r->theta_rad = remainder(r->theta_rad + h * r->w_rad_s, 2 * M_PI);
            r->angle_rad[0] += h * vl / r->wheel_radius_mm;
            r->angle_rad[1] += h * vr / r->wheel_radius_mm;
        }
        separate(k);
        if (k->walls)
            keep_inside(k);
        if (k->n_obst)
            keep_off_obstacles(k);
    }
}

void kin_get_pose(const kin_world_t *k, int i, phys_pose_t *out)
{
    const kin_robot_t *r = &k->r[i];
    out->x_mm = r->x_mm;
    out->y_mm = r->y_mm;
    out->theta_rad = r->theta_rad;
    out->v_mm_s = r->v_mm_s;
    out->w_rad_s = r->w_rad_s;
}

void kin_wheel_angles(const kin_world_t *k, int i, double *left_rad, double *right_rad)
{
    *left_rad = k->r[i].angle_rad[0];
    *right_rad = k->r[i].angle_rad[1];
}

/* Distance along (ux, uy) from (px, py) to a disc, or INFINITY. */
static double ray_disc(double px, double py, double ux, double uy, double cx, double cy, double rad)
{
    double fx = px - cx, fy = py - cy;
    double b = fx * ux + fy * uy, c = fx * fx + fy * fy - rad * rad;
    double disc = b * b - c;
    if (disc < 0)
        return INFINITY;
    double t = -b - sqrt(disc);
    return t >= 0 ? t : INFINITY;
}

/* Distance along (ux, uy) from (px, py) to obstacle o, or INFINITY
 * (a box: the slabs of its two axes in its own frame). */
static double ray_obst(double px, double py, double ux, double uy, const kin_obst_t *o)
{
    if (o->rad_mm > 0)
        return ray_disc(px, py, ux, uy, o->x_mm, o->y_mm, o->rad_mm);
    double dx = px - o->x_mm, dy = py - o->y_mm;
    double p[2] = { dx * o->c + dy * o->s, -dx * o->s + dy * o->c };
    double u[2] = { ux * o->c + uy * o->s, -ux * o->s + uy * o->c };
    double h[2] = { o->hx_mm, o->hy_mm }, t0 = 0, t1 = INFINITY;
    for (int a = 0; a < 2; a++) {
        if (fabs(u[a]) < 1e-12) {
            if (fabs(p[a]) > h[a])
                return INFINITY;
            continue;
        }
        double ta = (-h[a] - p[a]) / u[a], tb = (h[a] - p[a]) / u[a];
        t0 = fmax(t0, fmin(ta, tb));
        t1 = fmin(t1, fmax(ta, tb));
    }
    return t0 <= t1 ? t0 : INFINITY;
}

double kin_ray_mm(const kin_world_t *k, int i, double angle_rad, double max_mm)
{
    const kin_robot_t *r = &k->r[i];
    double px = centre_x(r), py = centre_y(r), th = r->theta_rad + angle_rad;
    double ux = cos(th), uy = sin(th), best = max_mm;
    if (k->walls) {
        if (ux > 0) best = fmin(best, (k->x_max_mm - px) / ux);
        if (ux < 0) best = fmin(best, (k->x_min_mm - px) / ux);
        if (uy > 0) best = fmin(best, (k->y_max_mm - py) / uy);
        if (uy < 0) best = fmin(best, (k->y_min_mm - py) / uy);
    }
    for (int j = 0; j < k->n; j++)
        if (j != i)
            best = fmin(best, ray_disc(px, py, ux, uy, centre_x(&k->r[j]), centre_y(&k->r[j]), k->r[j].radius_mm));
    for (int j = 0; j < k->n_obst; j++)
        best = fmin(best, ray_obst(px, py, ux, uy, &k->obst[j]));
    return best;
}

void kin_displace(kin_world_t *k, int i, double dx_mm, double dy_mm, double dtheta_rad)
{
    kin_robot_t *r = &k->r[i];
    r->theta_rad = remainder(r->theta_rad + dtheta_rad, 2 * M_PI);
    r->x_mm += dx_mm;
    r->y_mm += dy_mm;
}

uint16_t kin_ticks_per_rev(const kin_world_t *k, int i) { return k->r[i].ticks_per_rev; }
int kin_robots_touched(const kin_world_t *k, int i, int j)
{
    if (k->n_touched == 0)
        return 0;   /* most ticks: no pair touches (the validator asks for every pair) */
    uint64_t key = i < j ? (uint64_t)i << 32 | (uint32_t)j : (uint64_t)j << 32 | (uint32_t)i;
    return bsearch(&key, k->touched, (size_t)k->n_touched, sizeof key, cmp_u64) != NULL;
}

int kin_wall_touched(const kin_world_t *k, int i) { return k->r[i].wall_touched; }
int kin_obstacle_touched(const kin_world_t *k, int i) { return k->r[i].obst_touched; }
int kin_obstacle_is_wall(const kin_world_t *k, int j) { return k->obst[j].is_wall; }
long kin_robot_contacts(const kin_world_t *k) { return k->robot_contacts; }
long kin_wall_contacts(const kin_world_t *k) { return k->wall_contacts; }
double kin_radius_mm(const kin_world_t *k, int i) { return k->r[i].radius_mm; }
