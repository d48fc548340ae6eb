/* bodies.h: rigid solids carried by the fluid (thesis 3.6, eqs 3.61-3.65; docs/bodies.md).
 * A body is a set of body particles (kind SL_KIND_BODY + body index) that move rigidly. The
 * backend sums the fluid force on each body's particles in one fixed order (kernels/bodies.h);
 * this module integrates the Newton-Euler equations of every body in double precision on the
 * host, with the same scheme as the fluid, and hands the backend the state that places the
 * particles (eq 3.65). The host arithmetic is the same whatever the backend, so bodies stay
 * bit-identical across backends whenever the sums are.
 *
 * Promise: sl_solids_build either turns the scene's solids into bodies and body particles
 * (ids contiguous per body, after every other particle) or fails with a message naming the
 * solid; the integrators never fail. */
#ifndef SLUICE_BODIES_H
#define SLUICE_BODIES_H
#include <stddef.h>
#include <stdint.h>
#include "sluice/model.h"
#include "sluice/particles.h"
#include "sluice/scene.h"

/* per body, the state a backend places the particles from: centre (wrapped into periodic
 * axes), velocity, angular velocity, rotation matrix (row-major), semi-axes and 1 when the
 * shape is analytic (circle, sphere, ellipse, ellipsoid; 0 for a cluster): the mDBC ghost
 * offsets of its particles come from that surface (kernels/bodies.h) */
#define SL_BODY_STATE 22
/* per body, what the backend returns: fluid force [N], torque about the centre [N m], and with a
 * per-particle viscosity the sum of its surface layer's viscosities [Pa s] and their count */
#define SL_BODY_SUMS 8

typedef struct sl_body {
    sl_motion_kind motion;
    int solid;                /* index of the scene's solids item it came from */
    sl_shape_kind shape;      /* circle and sphere contacts use the analytic surface */
    double semi[3];           /* semi-axes (circle, sphere: the radius on every axis) [m] */
    sl_material material;     /* for contacts */
    double mass;              /* density x particles x dp^dim [kg] (per metre of depth in 2D) */
    double volume;            /* particles x dp^dim [m^dim] */
    double volume_shape;      /* the analytic shape's volume (cluster: = volume) [m^dim] */
    double inertia[9];        /* body frame, about the centre of mass [kg m^2] */
    double inv_inertia[9];
    double radius;            /* largest distance of a body particle from the centre [m] */
    double x[3];              /* centre of mass, not wrapped into periodic axes [m] */
    double v[3];              /* velocity [m/s] */
    double L[3];              /* angular momentum, world frame [kg m^2/s] */
    double w[3];              /* angular velocity, world frame [rad/s] */
    double q[4];              /* orientation quaternion (w, x, y, z) */
    double x_n[3], v_n[3], L_n[3], q_n[4]; /* state at the start of the step (Verlet: v, L at n-1) */
    double f_fluid[3], t_fluid[3];          /* fluid force and torque at the last rates [N], [N m] */
    double f[3], t[3];                      /* total force and torque [N], [N m] */
} sl_body;

typedef struct sl_bodies {
    int n, dim;
    sl_body *b;
    size_t np;                /* body particles */
    uint32_t id0;             /* id of the first body particle; body k's are id0 + first[k].. */
    uint32_t *first;          /* n + 1 offsets into the body-particle table */
    double *r0;               /* 3 np: each body particle's offset from its centre, body frame [m] */
    double gravity[3], body_force[3], rho0;   /* from the model */
    double reduced_gravity[3];                /* `forces.reduced_gravity`: on solids only */
    double spin_viscosity;    /* mu of the rotational traction correction (sl_bodies_set_forces);
                               * 0 where it does not apply [Pa s] */
    int spin_from_surface;    /* 1: that mu is each body's surface-layer mean, from its sums
                               * (a per-particle viscosity) */
    int periodic[3];
    double lo[3], len[3];
} sl_bodies;

/* from the scene's solids: converts the fluid particles inside each shape into body particles
 * (or adds the shape's own lattice when no fluid is there; a cluster's points come from its
 * file), reorders pt so that body particles come last, renumbers ids 0..n-1 and sets m->n and
 * m->nbodies. With no solids B->n = 0 and nothing changes. */
int  sl_solids_build(const sl_scene *sc, sl_model *m, sl_particles *pt, sl_bodies *B,
                     char *err, size_t errlen);
void sl_bodies_free(sl_bodies *B);
int  sl_bodies_copy(sl_bodies *dst, const sl_bodies *src);   /* deep copy (last good state) */
/* the backend's sums (SL_BODY_SUMS per body) into each body's force and torque, with gravity
 * and the pressure-gradient share of the body force added, and the laminar term's rotational
 * traction taken off the torque: -2 mu V Omega (docs/bodies.md, "Torque") */
void sl_bodies_set_forces(sl_bodies *B, const double *sums);
void sl_bodies_predict(sl_bodies *B, double dt);
void sl_bodies_correct(sl_bodies *B, double dt);
void sl_bodies_verlet(sl_bodies *B, double dt, int euler);
/* the dynamic state of every body as SL_BODY_PACKED doubles each (checkpoints); unpack
 * restores it into bodies built from the same scene */
#define SL_BODY_PACKED 41
void sl_bodies_pack(const sl_bodies *B, double *out);
void sl_bodies_unpack(sl_bodies *B, const double *in);
/* SL_BODY_STATE doubles per body */
void sl_bodies_state(const sl_bodies *B, double *state);
void sl_quat_matrix(const double q[4], double R[9]);

#endif
