/* physics: the ODE world of the arena (see physics.h for the contract).
 *
 * Model choices (all lengths SI inside):
 *
 *  - Chassis: one box body (mass_kg minus the wheels), its centre at axle
 *    height (raised if the box would touch the floor).  The axle sits a
 *    quarter chassis length ahead of the chassis centre, the caster at the
 *    back, so the centre of mass lies between axle and caster (about a third
 *    of the weight on the caster): the robot cannot tip forward under full
 *    motor braking or reversing (needs > 10 m/s^2, the motors give < 7).
 *  - Caster: a sphere geom fixed in the chassis body (no body, no joint),
 *    mu = 0 against the floor, i.e. an ideal ball caster.
 *  - Wheels: SPHERE geoms on their own bodies, hinged to the chassis about
 *    body +y.  A sphere touching a plane always gives exactly one contact
 *    straight below its centre, at centre - r * normal (ODE's sphere-plane
 *    collider), so the rolling radius is exactly wheel_radius whatever the
 *    (tiny) contact sink or any camber/roll, and the contact points sit
 *    exactly at +-wheel_base/2 (this is what makes the encoder odometry
 *    match truth).  A cylinder lying on a plane gives two
 *    rim contacts wheel_width apart that scrub when turning and chatter
 *    between 1 and 2 contacts; not worth it.  Because a sphere of radius r
 *    is much wider than the real wheel, the wheel spheres collide with the
 *    floor ONLY; the real wheel volume (a 2r x width x 2r box fixed in the
 *    chassis body, "bumper") collides with walls and other robots.  Wheel
 *    mass/inertia is that of a solid disc (dMassSetCylinderTotal), 5 % of
 *    mass_kg each.
 *  - Contacts: wheel-floor mu = wheel_mu (friction pyramid, dContactApprox1,
 *    i.e. friction bound = mu * normal force, first friction direction
 *    along the robot heading so the pyramid does not depend on yaw);
 *    caster/chassis-floor mu 0; robot-robot and robot-wall mu 0.3.
 *    Softness from a spring-damper: kp = 1e6 N/m, kd = 1e3 N s/m, i.e.
 *    erp = h kp / (h kp + kd), cfm = 1 / (h kp + kd): a wheel loaded with
 *    ~2 N sinks ~2 um, 0.007 % of a 30 mm radius.
 *  - Motor: torque = stall * (duty - omega / omega0) on the hinge (wheel
 *    relative to chassis), omega0 = no_load_speed / radius.  The drive part
 *    stall * duty is applied with dJointAddHingeTorque every substep; the
 *    back-EMF part -stall * omega / omega0 is an implicit damper (the hinge
 *    motor row, see build_robot()), because applied explicitly it blows up
 *    at 100 mNm with a 2 ms substep.
 *  - Encoders: the hinge angle (wheel relative to chassis, wraps at +-pi)
 *    is unwrapped every substep into a double; ticks = floor(angle / 2pi *
 *    ticks_per_rev + 1/2), reported modulo 2^16.
 *  - Solver: dWorldStep (exact LCP; each robot is its own small island).
 *    tools/bench/bench_physics.c measured it against dWorldQuickStep: at 2 ms it
 *    is as fast as QuickStep with 10 iterations, and QuickStep (10..50
 *    iterations) creeps 0.2..5 mm per 10 s standing still and drifts in
 *    heading (its randomised, unconverged SOR is not left/right symmetric),
 *    while dWorldStep gives ~1e-9 mm and ~1e-14 deg.  QuickStep still uses
 *    ODE's global dRand() to shuffle constraints; each world keeps its own
 *    seed and swaps it in around its steps, so worlds stay deterministic
 *    and independent of each other if a bench selects QuickStep.
 *    Not thread safe: one thread drives ODE (phys_set_threads() lets ODE
 *    step independent islands on threads of its own inside dWorldStep).
 *  - Collision: one space, category bits keep the pairs to those above:
 *    a dSimpleSpace (all pairs) up to PHYS_SIMPLE_SPACE_MAX robots, a
 *    sweep-and-prune space above (only overlapping boxes are tested; at
 *    200 robots the simple space took 69 % of the arena's time, perf).
 */
#define _GNU_SOURCE   /* sched_setaffinity, CPU_SET: phys_set_threads() */
#include "physics.h"

#include <math.h>
#include <sched.h>
#include <unistd.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <ode/ode.h>

#include "kinematic.h"

#define QS_ITERATIONS 10         /* only if phys_tune() selects QuickStep */
#define GRAVITY       9.81
#define CONTACT_KP    1.0e6     /* N/m   */
#define CONTACT_KD    1.0e3     /* N s/m */
#define BUMP_MU       0.3       /* robot-robot, robot-wall */
#define WHEEL_MASS_FRACTION 0.05
#define MAX_CONTACTS  8

/* geom categories */
enum {
    CAT_FLOOR   = 1u << 0,
    CAT_WALL    = 1u << 1,
    CAT_WHEEL   = 1u << 2,
    CAT_CASTER  = 1u << 3,
    CAT_CHASSIS = 1u << 4,
    CAT_BUMPER  = 1u << 5,
    CAT_OBJECT  = 1u << 6        /* pushable objects */
};

typedef struct {
    dBodyID chassis;
    dBodyID wheel[2];            /* 0 = left (+y), 1 = right (-y) */
    dJointID hinge[2];
    dGeomID g_chassis, g_caster, g_wheel[2], g_bumper[2];
    double duty[2];
    double angle[2];             /* accumulated wheel angle, rad */
    double last_hinge[2];        /* last dJointGetHingeAngle, rad */
    double axle_dx, axle_dz;     /* axle centre in the chassis body frame, m */
    double stall_nm, omega0;     /* motor */
    double mu;
    uint16_t ticks_per_rev;
    phys_touch_t touch;          /* during the current / last phys_advance() */
} robot_t;

typedef struct {
    dBodyID body;
    dGeomID geom;
    double mu;                   /* against the floor */
} object_t;

struct phys_world {
    dWorldID world;
    dSpaceID space;
    dJointGroupID contacts;
    dGeomID floor;
    dGeomID walls[4];
    int nwalls;
    dGeomID obst[PHYS_MAX_OBSTACLES];
    int obst_index[PHYS_MAX_OBSTACLES];   /* geom data of obst[k]: k */
    int obst_is_wall[PHYS_MAX_OBSTACLES];
    int nobst;
    object_t objects[PHYS_MAX_OBJECTS];
    int nobjects;
    int n;
    robot_t *robots;
    unsigned char *touched;      /* n x n: robots i, j touched in the last advance */
    double substep;
    double soft_erp, soft_cfm;
    unsigned long seed;          /* this world's dRand() state */
    int use_step;                /* 1: dWorldStep (bench only), 0: QuickStep */
    kin_world_t *kin;            /* the kinematic backend instead of ODE, or NULL */
    dThreadingImplementationID threading;   /* phys_set_threads(): ODE's island threads, or NULL */
    dThreadingThreadPoolID pool;
};

static int ode_ready;            /* dInitODE2 done (ODE's own global state) */

static int fail(char *err, int err_len, const char *fmt, ...)
{
    if (err && err_len > 0) {
        va_list ap;
        va_start(ap, fmt);
        vsnprintf(err, (size_t)err_len, fmt, ap);
        va_end(ap);
    }
    return 0;
}

/* !(x > 0) also rejects NaN */
static int positive(double x) { return x > 0 && isfinite(x); }

/* Axle position relative to the chassis centre (body frame, m). */
static double axle_dx_of(const phys_robot_cfg_t *c) { return 0.25 * c->chassis_length_mm * 1e-3; }

static int check_robot(const phys_arena_cfg_t *a, const phys_robot_cfg_t *c,
                       const phys_pose_t *p, int i, char *err, int err_len)
{
    if (!positive(c->wheel_radius_mm)) return fail(err, err_len, "robot %d: wheel_radius_mm must be > 0", i);
    if (!positive(c->wheel_base_mm)) return fail(err, err_len, "robot %d: wheel_base_mm must be > 0", i);
    if (!positive(c->wheel_width_mm)) return fail(err, err_len, "robot %d: wheel_width_mm must be > 0", i);
    if (!positive(c->chassis_length_mm) || !positive(c->chassis_width_mm) || !positive(c->chassis_height_mm))
        return fail(err, err_len, "robot %d: chassis dimensions must be > 0", i);
    if (!positive(c->mass_kg)) return fail(err, err_len, "robot %d: mass_kg must be > 0", i);
    if (!positive(c->no_load_speed_mm_s)) return fail(err, err_len, "robot %d: no_load_speed_mm_s must be > 0", i);
    if (!positive(c->stall_torque_mNm)) return fail(err, err_len, "robot %d: stall_torque_mNm must be > 0", i);
    if (!(c->wheel_mu >= 0) || !isfinite(c->wheel_mu)) return fail(err, err_len, "robot %d: wheel_mu must be >= 0", i);
    if (c->ticks_per_rev == 0) return fail(err, err_len, "robot %d: ticks_per_rev must be > 0", i);
    if (c->wheel_base_mm <= c->wheel_width_mm)
        return fail(err, err_len, "robot %d: wheel_base_mm must exceed wheel_width_mm", i);
    if (!isfinite(p->x_mm) || !isfinite(p->y_mm) || !isfinite(p->theta_rad))
        return fail(err, err_len, "robot %d: start pose not finite", i);

    /* footprint corners (chassis box and wheel boxes, relative to the axle,
     * mm) must lie on the floor */
    double r = c->wheel_radius_mm, ax = axle_dx_of(c) * 1e3;
    double wy = 0.5 * (c->wheel_base_mm + c->wheel_width_mm);
    double xs[4] = { -ax - 0.5 * c->chassis_length_mm, -ax + 0.5 * c->chassis_length_mm, -r, r };
    double ys[4] = { 0.5 * c->chassis_width_mm, 0.5 * c->chassis_width_mm, wy, wy };
    double cs = cos(p->theta_rad), sn = sin(p->theta_rad);
    for (int k = 0; k < 4; k++) {
        for (int sy = -1; sy <= 1; sy += 2) {
            double bx = xs[k], by = sy * ys[k];
            double x = p->x_mm + cs * bx - sn * by, y = p->y_mm + sn * bx + cs * by;
            if (x < a->x_min_mm || x > a->x_max_mm || y < a->y_min_mm || y > a->y_max_mm)
                return fail(err, err_len,
                            "robot %d: starts (partly) outside the arena (corner at %.1f, %.1f mm)", i, x, y);
        }
    }
    return 1;
}

static int check_arena(const phys_arena_cfg_t *a, char *err, int err_len)
{
    if (!isfinite(a->x_min_mm) || !isfinite(a->x_max_mm) || !isfinite(a->y_min_mm) || !isfinite(a->y_max_mm) ||
        !(a->x_max_mm > a->x_min_mm) || !(a->y_max_mm > a->y_min_mm))
        return fail(err, err_len, "arena: need x_min < x_max and y_min < y_max");
    if (!positive(a->substep_s) || a->substep_s > 0.02)
        return fail(err, err_len, "arena: substep_s must be in (0, 0.02]");
    if (a->space < PHYS_SPACE_AUTO || a->space > PHYS_SPACE_SAP)
        return fail(err, err_len, "arena: space %d is not a PHYS_SPACE_*", a->space);
    if (a->walls && (!positive(a->wall_height_mm) || !positive(a->wall_thickness_mm)))
        return fail(err, err_len, "arena: wall_height_mm and wall_thickness_mm must be > 0");
    return 1;
}

static void add_wall(phys_world_t *w, double cx, double cy, double lx, double ly, double h)
{
    dGeomID g = dCreateBox(w->space, lx, ly, h);
    dGeomSetPosition(g, cx, cy, 0.5 * h);
    dGeomSetCategoryBits(g, CAT_WALL);
    dGeomSetCollideBits(g, CAT_CHASSIS | CAT_BUMPER | CAT_OBJECT);
    dGeomSetData(g, NULL);
    w->walls[w->nwalls++] = g;
}

static void build_robot(phys_world_t *w, robot_t *rb, const phys_robot_cfg_t *c, const phys_pose_t *p)
{
    const double r = c->wheel_radius_mm * 1e-3;
    const double half_base = 0.5 * c->wheel_base_mm * 1e-3;
    const double ww = c->wheel_width_mm * 1e-3;
    const double L = c->chassis_length_mm * 1e-3, W = c->chassis_width_mm * 1e-3, H = c->chassis_height_mm * 1e-3;
    const double mw = WHEEL_MASS_FRACTION * c->mass_kg;
    const double mc = c->mass_kg - 2 * mw;
    const double ax = axle_dx_of(c);
    /* chassis centre at axle height, raised if its bottom would be < 5 mm */
    const double zc = fmax(r, 0.5 * H + 0.005);
    const double cr = 0.5 * r;                  /* caster radius */
    const double th = p->theta_rad, cs = cos(th), sn = sin(th);
    const double x0 = p->x_mm * 1e-3, y0 = p->y_mm * 1e-3;
    dMatrix3 R;
    dMass m;

    memset(rb, 0, sizeof *rb);
    rb->axle_dx = ax;
    rb->axle_dz = r - zc;
    rb->stall_nm = c->stall_torque_mNm * 1e-3;
    rb->omega0 = c->no_load_speed_mm_s / c->wheel_radius_mm;
    rb->mu = c->wheel_mu;
    rb->ticks_per_rev = c->ticks_per_rev;

    dRFromAxisAndAngle(R, 0, 0, 1, th);

    /* chassis: body origin = chassis box centre */
    rb->chassis = dBodyCreate(w->world);
    dBodySetPosition(rb->chassis, x0 - cs * ax, y0 - sn * ax, zc);
    dBodySetRotation(rb->chassis, R);
    dMassSetBoxTotal(&m, mc, L, W, H);
    dBodySetMass(rb->chassis, &m);

    rb->g_chassis = dCreateBox(w->space, L, W, H);
    dGeomSetBody(rb->g_chassis, rb->chassis);
    dGeomSetCategoryBits(rb->g_chassis, CAT_CHASSIS);
    dGeomSetCollideBits(rb->g_chassis, CAT_FLOOR | CAT_WALL | CAT_CHASSIS | CAT_BUMPER | CAT_OBJECT);
    dGeomSetData(rb->g_chassis, rb);

    rb->g_caster = dCreateSphere(w->space, cr);
    dGeomSetBody(rb->g_caster, rb->chassis);
    dGeomSetOffsetPosition(rb->g_caster, -0.5 * L + cr, 0, cr - zc);
    dGeomSetCategoryBits(rb->g_caster, CAT_CASTER);
    dGeomSetCollideBits(rb->g_caster, CAT_FLOOR);
    dGeomSetData(rb->g_caster, rb);

    for (int k = 0; k < 2; k++) {
        const double sy = k == 0 ? 1.0 : -1.0;  /* left wheel on +y */
        const double bx = ax, by = sy * half_base;
        const double wx = x0 + cs * (bx - ax) - sn * by, wy = y0 + sn * (bx - ax) + cs * by;

        rb->g_bumper[k] = dCreateBox(w->space, 2 * r, ww, 2 * r);
        dGeomSetBody(rb->g_bumper[k], rb->chassis);
        dGeomSetOffsetPosition(rb->g_bumper[k], bx, by, r - zc);
        dGeomSetCategoryBits(rb->g_bumper[k], CAT_BUMPER);
        dGeomSetCollideBits(rb->g_bumper[k], CAT_WALL | CAT_CHASSIS | CAT_BUMPER | CAT_OBJECT);
        dGeomSetData(rb->g_bumper[k], rb);

        rb->wheel[k] = dBodyCreate(w->world);
        dBodySetPosition(rb->wheel[k], wx, wy, r);
        dBodySetRotation(rb->wheel[k], R);
        dMassSetCylinderTotal(&m, mw, 2 /* axis along body y */, r, ww);
        dBodySetMass(rb->wheel[k], &m);

        rb->g_wheel[k] = dCreateSphere(w->space, r);
        dGeomSetBody(rb->g_wheel[k], rb->wheel[k]);
        dGeomSetCategoryBits(rb->g_wheel[k], CAT_WHEEL);
        dGeomSetCollideBits(rb->g_wheel[k], CAT_FLOOR);
        dGeomSetData(rb->g_wheel[k], rb);

        /* body1 = wheel, body2 = chassis: angle/rate = wheel relative to
         * chassis about +y; rolling forward (+x) is + rotation about +y. */
        rb->hinge[k] = dJointCreateHinge(w->world, 0);
        dJointAttach(rb->hinge[k], rb->wheel[k], rb->chassis);
        dJointSetHingeAnchor(rb->hinge[k], wx, wy, r);
        dJointSetHingeAxis(rb->hinge[k], -sn, cs, 0);
        /* Back-EMF: a velocity-proportional torque -c * omega with
         * c = stall / omega0.  Applied explicitly it is unstable once
         * h * c / I_wheel > 2 (e.g. 100 mNm, 2 ms: 3.3 -> blows up), so it is
         * an implicit damper instead: the hinge's motor row with target
         * velocity 0, no force limit and CFM = 1 / c (ODE: J v = c - cfm
         * lambda, i.e. lambda = -omega_new / cfm = -c * omega_new). */
        dJointSetHingeParam(rb->hinge[k], dParamVel, 0.0);
        dJointSetHingeParam(rb->hinge[k], dParamFMax, dInfinity);
        dJointSetHingeParam(rb->hinge[k], dParamCFM, rb->omega0 / rb->stall_nm);
        rb->last_hinge[k] = dJointGetHingeAngle(rb->hinge[k]);
    }
}

phys_world_t *phys_create(const phys_arena_cfg_t *arena, int n,
                          const phys_robot_cfg_t cfg[], const phys_pose_t start[],
                          char *err, int err_len)
{
    if (err && err_len > 0) err[0] = '\0';
    if (!arena) { fail(err, err_len, "arena config is NULL"); return NULL; }
    if (n < 0) { fail(err, err_len, "n must be >= 0 (got %d)", n); return NULL; }
    if (n > 0 && (!cfg || !start)) { fail(err, err_len, "cfg and start must not be NULL when n > 0"); return NULL; }
    if (!check_arena(arena, err, err_len)) return NULL;
    for (int i = 0; i < n; i++)
        if (!check_robot(arena, &cfg[i], &start[i], i, err, err_len)) return NULL;

    if (arena->kinematic) {
        phys_world_t *kw = calloc(1, sizeof *kw);
        if (kw) kw->kin = kin_create(arena, n, cfg, start);
        if (!kw || !kw->kin) { free(kw); fail(err, err_len, "out of memory"); return NULL; }
        kw->n = n;
        return kw;
    }

    if (!ode_ready) {
        dInitODE2(0);
        ode_ready = 1;
    }

    phys_world_t *w = calloc(1, sizeof *w);
    if (!w) { fail(err, err_len, "out of memory"); return NULL; }
    w->robots = n > 0 ? calloc((size_t)n, sizeof *w->robots) : NULL;
    w->touched = n > 0 ? calloc((size_t)n * (size_t)n, 1) : NULL;
    if (n > 0 && (!w->robots || !w->touched)) {
        free(w->robots);
        free(w->touched);
        free(w);
        fail(err, err_len, "out of memory");
        return NULL;
    }
    w->n = n;
    w->substep = arena->substep_s;
    {
        const double h = w->substep;
        w->soft_erp = h * CONTACT_KP / (h * CONTACT_KP + CONTACT_KD);
        w->soft_cfm = 1.0 / (h * CONTACT_KP + CONTACT_KD);
    }
    w->seed = 0;
    w->use_step = 1;

    w->world = dWorldCreate();
    dWorldSetGravity(w->world, 0, 0, -GRAVITY);
    dWorldSetQuickStepNumIterations(w->world, QS_ITERATIONS);
    dWorldSetAutoDisableFlag(w->world, 0);
    dWorldSetContactSurfaceLayer(w->world, 0.0);
    int space = arena->space ? arena->space : n > PHYS_SIMPLE_SPACE_MAX ? PHYS_SPACE_SAP : PHYS_SPACE_SIMPLE;
    w->space = space == PHYS_SPACE_SAP ? dSweepAndPruneSpaceCreate(0, dSAP_AXES_XYZ) : dSimpleSpaceCreate(0);
    w->contacts = dJointGroupCreate(0);

    w->floor = dCreatePlane(w->space, 0, 0, 1, 0);
    dGeomSetCategoryBits(w->floor, CAT_FLOOR);
    dGeomSetCollideBits(w->floor, CAT_WHEEL | CAT_CASTER | CAT_CHASSIS | CAT_OBJECT);
    dGeomSetData(w->floor, NULL);

    if (arena->walls) {
        const double x0 = arena->x_min_mm * 1e-3, x1 = arena->x_max_mm * 1e-3;
        const double y0 = arena->y_min_mm * 1e-3, y1 = arena->y_max_mm * 1e-3;
        const double t = arena->wall_thickness_mm * 1e-3, h = arena->wall_height_mm * 1e-3;
        const double lx = x1 - x0 + 2 * t, ly = y1 - y0 + 2 * t;
        add_wall(w, x0 - 0.5 * t, 0.5 * (y0 + y1), t, ly, h);
        add_wall(w, x1 + 0.5 * t, 0.5 * (y0 + y1), t, ly, h);
        add_wall(w, 0.5 * (x0 + x1), y0 - 0.5 * t, lx, t, h);
        add_wall(w, 0.5 * (x0 + x1), y1 + 0.5 * t, lx, t, h);
    }

    for (int i = 0; i < n; i++) {
        build_robot(w, &w->robots[i], &cfg[i], &start[i]);
        w->robots[i].touch = (phys_touch_t){ -1, -1 };
    }
    return w;
}

int phys_add_obstacle(phys_world_t *w, const phys_obstacle_cfg_t *o)
{
    if (!w || !o || w->nobst == PHYS_MAX_OBSTACLES || !positive(o->height_mm) || !isfinite(o->x_mm) ||
        !isfinite(o->y_mm) || !isfinite(o->theta_rad))
        return -1;
    if (w->kin) {   /* the kinematic backend's own static shapes */
        int box = o->shape == PHYS_SHAPE_BOX && positive(o->length_mm) && positive(o->width_mm);
        if (!box && !(o->shape == PHYS_SHAPE_CYLINDER && positive(o->radius_mm)))
            return -1;
        int k = kin_add_obstacle(w->kin, o->x_mm, o->y_mm, o->theta_rad, box ? o->length_mm : 0,
                                 box ? o->width_mm : 0, box ? 0 : o->radius_mm, o->is_wall);
        if (k >= 0)
            w->nobst++;
        return k;
    }
    const double h = o->height_mm * 1e-3;
    dGeomID g;
    if (o->shape == PHYS_SHAPE_BOX && positive(o->length_mm) && positive(o->width_mm)) {
        dMatrix3 R;
        g = dCreateBox(w->space, o->length_mm * 1e-3, o->width_mm * 1e-3, h);
        dRFromAxisAndAngle(R, 0, 0, 1, o->theta_rad);
        dGeomSetRotation(g, R);
    } else if (o->shape == PHYS_SHAPE_CYLINDER && positive(o->radius_mm)) {
        g = dCreateCylinder(w->space, o->radius_mm * 1e-3, h);   /* axis along z */
    } else {
        return -1;
    }
    int k = w->nobst++;
    dGeomSetPosition(g, o->x_mm * 1e-3, o->y_mm * 1e-3, 0.5 * h);
    dGeomSetCategoryBits(g, CAT_WALL);
    dGeomSetCollideBits(g, CAT_CHASSIS | CAT_BUMPER | CAT_OBJECT);
    w->obst_index[k] = k;
    w->obst_is_wall[k] = o->is_wall != 0;
    dGeomSetData(g, &w->obst_index[k]);
    w->obst[k] = g;
    return k;
}

int phys_add_object(phys_world_t *w, const phys_object_cfg_t *o)
{
    if (!w || w->kin || !o || w->nobjects == PHYS_MAX_OBJECTS || !positive(o->length_mm) || !positive(o->width_mm) ||
        !positive(o->height_mm) || !positive(o->mass_kg) || !(o->floor_mu >= 0) || !isfinite(o->floor_mu))
        return -1;
    object_t *ob = &w->objects[w->nobjects];
    const double L = o->length_mm * 1e-3, W = o->width_mm * 1e-3, H = o->height_mm * 1e-3;
    dMatrix3 R;
    dMass m;
    dRFromAxisAndAngle(R, 0, 0, 1, o->theta_rad);
    ob->body = dBodyCreate(w->world);
    dBodySetPosition(ob->body, o->x_mm * 1e-3, o->y_mm * 1e-3, 0.5 * H);
    dBodySetRotation(ob->body, R);
    dMassSetBoxTotal(&m, o->mass_kg, L, W, H);
    dBodySetMass(ob->body, &m);
    ob->geom = dCreateBox(w->space, L, W, H);
    dGeomSetBody(ob->geom, ob->body);
    dGeomSetCategoryBits(ob->geom, CAT_OBJECT);
    dGeomSetCollideBits(ob->geom, CAT_FLOOR | CAT_WALL | CAT_CHASSIS | CAT_BUMPER | CAT_OBJECT);
    dGeomSetData(ob->geom, ob);
    ob->mu = o->floor_mu;
    return w->nobjects++;
}

void phys_get_object_pose(const phys_world_t *w, int k, double *x_mm, double *y_mm, double *theta_rad)
{
    if (!w || k < 0 || k >= w->nobjects) return;
    const dReal *p = dBodyGetPosition(w->objects[k].body);
    const dReal *R = dBodyGetRotation(w->objects[k].body);
    *x_mm = p[0] * 1e3;
    *y_mm = p[1] * 1e3;
    *theta_rad = atan2(R[4], R[0]);
}

void phys_get_touch(const phys_world_t *w, int i, phys_touch_t *out)
{
    *out = (phys_touch_t){ -1, -1 };
    if (!w || i < 0 || i >= w->n) return;
    if (w->kin) {
        int k = kin_obstacle_touched(w->kin, i);
        if (k >= 0 && kin_obstacle_is_wall(w->kin, k))
            out->wall = k;
        else if (k >= 0)
            out->obstacle = k;
        if (kin_wall_touched(w->kin, i))
            out->wall = -2;
        return;
    }
    *out = w->robots[i].touch;
}

int phys_robots_touched(const phys_world_t *w, int i, int j)
{
    if (!w || i < 0 || j < 0 || i >= w->n || j >= w->n) return 0;
    if (w->kin) return i != j && kin_robots_touched(w->kin, i, j);
    return w->touched[i * w->n + j];
}

/* Note what a robot geom touched (contacts exist between a and b). */
static void record_touch(phys_world_t *w, dGeomID a, unsigned long ca, dGeomID b, unsigned long cb)
{
    if (!(ca & (CAT_CHASSIS | CAT_BUMPER)))
        return;
    robot_t *ra = dGeomGetData(a);
    int i = (int)(ra - w->robots);
    if (cb & (CAT_CHASSIS | CAT_BUMPER)) {
        int j = (int)((robot_t *)dGeomGetData(b) - w->robots);
        w->touched[i * w->n + j] = w->touched[j * w->n + i] = 1;
    } else if (cb & CAT_WALL) {
        const int *k = dGeomGetData(b);
        if (!k)
            ra->touch.wall = -2;
        else if (w->obst_is_wall[*k])
            ra->touch.wall = *k;
        else
            ra->touch.obstacle = *k;
    }
}

void phys_destroy(phys_world_t *w)
{
    if (!w) return;
    if (w->kin) { kin_destroy(w->kin); free(w); return; }
    if (w->threading) {
        dThreadingImplementationShutdownProcessing(w->threading);
        dThreadingFreeThreadPool(w->pool);
        dWorldSetStepThreadingImplementation(w->world, NULL, NULL);
        dThreadingFreeImplementation(w->threading);
    }
    dJointGroupDestroy(w->contacts);
    dSpaceDestroy(w->space);     /* destroys the geoms it holds (cleanup on) */
    dWorldDestroy(w->world);     /* destroys bodies and joints */
    free(w->robots);
    free(w->touched);
    free(w);
}

void phys_set_duty(phys_world_t *w, int i, double duty_left, double duty_right)
{
    if (!w || i < 0 || i >= w->n) return;
    double d[2] = { duty_left, duty_right };
    for (int k = 0; k < 2; k++) {
        double x = d[k];
        if (!(x == x)) x = 0;    /* NaN -> 0 */
        d[k] = x > 1 ? 1 : x < -1 ? -1 : x;
        if (!w->kin) w->robots[i].duty[k] = d[k];
    }
    if (w->kin) kin_set_duty(w->kin, i, d[0], d[1]);
}

static void near_cb(void *data, dGeomID a, dGeomID b)
{
    phys_world_t *w = data;
    dBodyID ba = dGeomGetBody(a), bb = dGeomGetBody(b);
    if (ba == bb) return;        /* same body (chassis parts) or both static */
    unsigned long ca = dGeomGetCategoryBits(a), cb = dGeomGetCategoryBits(b);

    dContact c[MAX_CONTACTS];
    int nc = dCollide(a, b, MAX_CONTACTS, &c[0].geom, sizeof c[0]);
    if (nc <= 0) return;
    record_touch(w, a, ca, b, cb);
    record_touch(w, b, cb, a, ca);

    dSurfaceParameters s;
    memset(&s, 0, sizeof s);
    s.mode = dContactSoftERP | dContactSoftCFM;
    s.soft_erp = w->soft_erp;
    s.soft_cfm = w->soft_cfm;
    dVector3 fdir = { 0, 0, 0, 0 };

    if ((ca | cb) & CAT_WHEEL) {
        const robot_t *rb = dGeomGetData((ca & CAT_WHEEL) ? a : b);
        const dReal *R = dBodyGetRotation(rb->chassis);
        double hx = R[0], hy = R[4], hn = sqrt(hx * hx + hy * hy);
        s.mu = rb->mu;
        s.mode |= dContactApprox1;
        if (hn > 1e-9) {
            fdir[0] = hx / hn;
            fdir[1] = hy / hn;
            s.mode |= dContactFDir1;
        }
    } else if ((ca & CAT_OBJECT && cb & CAT_FLOOR) || (cb & CAT_OBJECT && ca & CAT_FLOOR)) {
        const object_t *ob = dGeomGetData((ca & CAT_OBJECT) ? a : b);
        s.mu = ob->mu;           /* the object's floor friction */
        s.mode |= dContactApprox1;
    } else if ((ca | cb) & CAT_FLOOR) {
        s.mu = 0;                /* caster, chassis */
    } else {
        s.mu = BUMP_MU;          /* robot-robot, robot-wall */
        s.mode |= dContactApprox1;
    }

    for (int k = 0; k < nc; k++) {
        c[k].surface = s;
        if (s.mode & dContactFDir1) {
            c[k].fdir1[0] = fdir[0];
            c[k].fdir1[1] = fdir[1];
            c[k].fdir1[2] = 0;
        }
        dJointID j = dJointCreateContact(w->world, w->contacts, &c[k]);
        dJointAttach(j, ba, bb);
    }
}

static double wrap_pi(double x)
{
    while (x > M_PI) x -= 2 * M_PI;
    while (x < -M_PI) x += 2 * M_PI;
    return x;
}

void phys_advance(phys_world_t *w, double dt_s)
{
    if (!w || !(dt_s > 0)) return;
    if (w->kin) { kin_advance(w->kin, dt_s); return; }
    long steps = lround(dt_s / w->substep);
    unsigned long saved_seed = dRandGetSeed();
    dRandSetSeed(w->seed);
    for (int i = 0; i < w->n; i++)
        w->robots[i].touch = (phys_touch_t){ -1, -1 };
    if (w->n > 0)
        memset(w->touched, 0, (size_t)w->n * (size_t)w->n);
    for (long s = 0; s < steps; s++) {
        for (int i = 0; i < w->n; i++) {
            robot_t *rb = &w->robots[i];
            /* drive part stall * duty; the back-EMF part -stall * omega /
             * omega0 is the implicit motor row set up in build_robot() */
            for (int k = 0; k < 2; k++)
                dJointAddHingeTorque(rb->hinge[k], rb->stall_nm * rb->duty[k]);
        }
        dSpaceCollide(w->space, w, near_cb);
        if (w->use_step) dWorldStep(w->world, w->substep);
        else dWorldQuickStep(w->world, w->substep);
        dJointGroupEmpty(w->contacts);
        for (int i = 0; i < w->n; i++) {
            robot_t *rb = &w->robots[i];
            for (int k = 0; k < 2; k++) {
                double a = dJointGetHingeAngle(rb->hinge[k]);
                rb->angle[k] += wrap_pi(a - rb->last_hinge[k]);
                rb->last_hinge[k] = a;
            }
        }
    }
    w->seed = dRandGetSeed();
    dRandSetSeed(saved_seed);
}

void phys_get_pose(const phys_world_t *w, int i, phys_pose_t *out)
{
    if (!w || !out || i < 0 || i >= w->n) return;
    if (w->kin) { kin_get_pose(w->kin, i, out); return; }
    const robot_t *rb = &w->robots[i];
    const dReal *R = dBodyGetRotation(rb->chassis);
    dVector3 p, v;
    dBodyGetRelPointPos(rb->chassis, rb->axle_dx, 0, rb->axle_dz, p);
    dBodyGetRelPointVel(rb->chassis, rb->axle_dx, 0, rb->axle_dz, v);
    double th = atan2(R[4], R[0]);
    out->x_mm = p[0] * 1e3;
    out->y_mm = p[1] * 1e3;
    out->theta_rad = th;
    out->v_mm_s = (v[0] * cos(th) + v[1] * sin(th)) * 1e3;
    out->w_rad_s = dBodyGetAngularVel(rb->chassis)[2];
}

static uint16_t ticks_of(double angle, uint16_t tpr)
{
    /* + 0.5: the code wheel starts mid-tick, so a wheel standing still at
     * its start angle (numerical noise ~1e-12 rad) does not flicker
     * between 0 and 65535. */
    double t = floor(angle / (2 * M_PI) * tpr + 0.5);
    /* reduce modulo 2^16 in floating point first so huge values cannot
     * overflow the integer conversion */
    t = fmod(t, 65536.0);
    if (t < 0) t += 65536.0;
    return (uint16_t)(uint32_t)t;
}

void phys_get_encoders(const phys_world_t *w, int i, uint16_t *left, uint16_t *right)
{
    if (!w || i < 0 || i >= w->n) return;
    if (w->kin) {
        double a[2];
        kin_wheel_angles(w->kin, i, &a[0], &a[1]);
        if (left) *left = ticks_of(a[0], kin_ticks_per_rev(w->kin, i));
        if (right) *right = ticks_of(a[1], kin_ticks_per_rev(w->kin, i));
        return;
    }
    const robot_t *rb = &w->robots[i];
    if (left) *left = ticks_of(rb->angle[0], rb->ticks_per_rev);
    if (right) *right = ticks_of(rb->angle[1], rb->ticks_per_rev);
}

/* Not in physics.h: solver knob for tools/bench/bench_physics.c only (declare it
 * there). use_dworldstep = 1 selects the exact (Dantzig LCP) dWorldStep;
 * qs_iterations > 0 sets the QuickStep iteration count. */
double phys_ray_mm(const phys_world_t *w, int i, double angle_rad, double max_mm)
{
    if (!w || i < 0 || i >= w->n || !(max_mm > 0)) return max_mm;
    if (w->kin) return kin_ray_mm(w->kin, i, angle_rad, max_mm);
    const robot_t *rb = &w->robots[i];
    const dReal *p = dBodyGetPosition(rb->chassis);
    const dReal *R = dBodyGetRotation(rb->chassis);
    double th = atan2(R[4], R[0]) + angle_rad;
    dGeomID ray = dCreateRay(0, max_mm * 1e-3);
    dGeomRaySet(ray, p[0], p[1], p[2], cos(th), sin(th), 0);
    double best = max_mm * 1e-3;
    dContactGeom c;
    for (int k = 0; k < w->nwalls; k++)
        if (dCollide(ray, w->walls[k], 1, &c, sizeof c) > 0 && c.depth < best) best = c.depth;
    for (int k = 0; k < w->nobst; k++)
        if (dCollide(ray, w->obst[k], 1, &c, sizeof c) > 0 && c.depth < best) best = c.depth;
    for (int k = 0; k < w->nobjects; k++)
        if (dCollide(ray, w->objects[k].geom, 1, &c, sizeof c) > 0 && c.depth < best) best = c.depth;
    for (int j = 0; j < w->n; j++) {
        if (j == i) continue;
        const robot_t *o = &w->robots[j];
        dGeomID gs[3] = { o->g_chassis, o->g_bumper[0], o->g_bumper[1] };
        for (int k = 0; k < 3; k++)
            if (dCollide(ray, gs[k], 1, &c, sizeof c) > 0 && c.depth < best) best = c.depth;
    }
    dGeomDestroy(ray);
    return best * 1e3;
}

void phys_displace(phys_world_t *w, int i, double dx_mm, double dy_mm, double dtheta_rad)
{
    if (!w || i < 0 || i >= w->n) return;
    if (w->kin) { kin_displace(w->kin, i, dx_mm, dy_mm, dtheta_rad); return; }
    robot_t *rb = &w->robots[i];
    dVector3 axle;
    dBodyGetRelPointPos(rb->chassis, rb->axle_dx, 0, rb->axle_dz, axle);
    const double c = cos(dtheta_rad), sn = sin(dtheta_rad);
    dMatrix3 Rz;
    dRFromAxisAndAngle(Rz, 0, 0, 1, dtheta_rad);
    dBodyID bodies[3] = { rb->chassis, rb->wheel[0], rb->wheel[1] };
    for (int k = 0; k < 3; k++) {
        const dReal *pos = dBodyGetPosition(bodies[k]);
        const dReal *v = dBodyGetLinearVel(bodies[k]);
        double rx = pos[0] - axle[0], ry = pos[1] - axle[1];
        dBodySetPosition(bodies[k], axle[0] + c * rx - sn * ry + dx_mm * 1e-3,
                         axle[1] + sn * rx + c * ry + dy_mm * 1e-3, pos[2]);
        dBodySetLinearVel(bodies[k], c * v[0] - sn * v[1], sn * v[0] + c * v[1], v[2]);
        dMatrix3 R;
        dMultiply0_333(R, Rz, dBodyGetRotation(bodies[k]));
        dBodySetRotation(bodies[k], R);
    }
}

int phys_set_threads(phys_world_t *w, int n)
{
    if (!w || w->kin || w->threading || n < 2 || n > PHYS_MAX_THREADS)
        return -1;
    /* the pool's threads may run on every CPU (they take the affinity of
     * the thread that makes them); the caller keeps its own */
    cpu_set_t mine, all;
    int have = sched_getaffinity(0, sizeof mine, &mine) == 0;
    if (have) {
        CPU_ZERO(&all);
        for (long c = 0; c < sysconf(_SC_NPROCESSORS_ONLN) && c < CPU_SETSIZE; c++)
            CPU_SET((int)c, &all);
        sched_setaffinity(0, sizeof all, &all);
    }
    w->threading = dThreadingAllocateMultiThreadedImplementation();
    w->pool = w->threading ? dThreadingAllocateThreadPool((unsigned)n - 1, 0, dAllocateFlagBasicData, NULL) : NULL;
    if (have)
        sched_setaffinity(0, sizeof mine, &mine);
    if (!w->pool) {
        if (w->threading) dThreadingFreeImplementation(w->threading);
        w->threading = NULL;
        return -1;
    }
    dThreadingThreadPoolServeMultiThreadedImplementation(w->pool, w->threading);
    dWorldSetStepIslandsProcessingMaxThreadCount(w->world, (unsigned)n);
    dWorldSetStepThreadingImplementation(w->world, dThreadingImplementationGetFunctions(w->threading), w->threading);
    return 0;
}

void phys_tune(phys_world_t *w, int use_dworldstep, int qs_iterations);
void phys_tune(phys_world_t *w, int use_dworldstep, int qs_iterations)
{
    if (!w || w->kin) return;
    w->use_step = use_dworldstep != 0;
    if (qs_iterations > 0) dWorldSetQuickStepNumIterations(w->world, qs_iterations);
}
