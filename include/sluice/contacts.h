/* contacts.h: DEM contacts between rigid bodies and with the walls (thesis 3.5-3.6, eqs 3.33-3.48,
 * 3.55-3.60 and the DEM time-step limit 5.11; docs/bodies.md "Contacts").
 *
 * Every pair (body, body) or (body, wall) that touches has one contact: its normal, overlap and
 * point come from the analytic surfaces when both sides are round (circle, sphere) or a wall,
 * and otherwise from the body particles that face each other (DCDEM, Cummins et al. 2011: the
 * deepest pair of facing particles, each a sphere of diameter dp), so that ellipses and clusters
 * collide where their surfaces meet. The force law (Hertz-Mindlin with Tsuji damping, or a
 * linear spring-dashpot) runs on the host in double precision, in pair order, after the fluid
 * force has been summed: no kernel, so the bodies stay bit-identical across backends.
 *
 * The tangential spring of each contact is kept across steps (Coulomb-capped, eq 3.36) and
 * advanced with the relative tangential velocity of the last evaluation of the step (the
 * midpoint for the symplectic scheme). Promise: the forces are a pure function of the bodies'
 * state and the committed contact list, so a checkpointed list resumes a run exactly. */
#ifndef SLUICE_CONTACTS_H
#define SLUICE_CONTACTS_H
#include <stddef.h>
#include "sluice/bodies.h"
#include "sluice/scene.h"

typedef enum { SL_DEM_PLANE = 0, SL_DEM_PIPE = 1, SL_DEM_BLOCK = 2 } sl_dem_wall_kind;

/* a wall surface: plane (inner face of a box or channel), pipe (inside of a cylinder about x)
 * or block (outside of an obstacle) */
typedef struct sl_dem_wall {
    sl_dem_wall_kind kind;
    double n[3], d;           /* plane: the fluid side is n.x > d (n unit) */
    double lo[3], hi[3];      /* plane: the face's extent (its box); block: the obstacle */
    double c[3], r;           /* pipe: a point of the axis and the radius [m] */
} sl_dem_wall;

/* one contact: bodies i < j, or body i and wall w with j = -1 - w */
typedef struct sl_contact {
    int i, j;
    double xi[3];             /* tangential spring displacement at the start of the step [m] */
    /* from the last evaluation: */
    double n[3];              /* unit normal from i towards j */
    double vt[3];             /* tangential relative velocity of j against i at the point */
    double delta;             /* overlap [m] (<= 0: near, not touching) */
    double approach;          /* normal approach speed [m/s] (> 0: closing) */
    double kn, kt, fn;        /* normal and tangential stiffness, normal force (for the caps) */
    double m_eff;             /* effective mass at the point along the normal [kg] */
    double mu;
} sl_contact;

typedef struct sl_contacts {
    int on;
    sl_contact_model model;
    double stiffness;         /* linear k_n [N/m] */
    sl_material wall_material;
    double dp;
    int nwalls;
    sl_dem_wall *walls;
    size_t n, cap;            /* contacts, sorted by (i, j) */
    sl_contact *c;
    size_t n_new, cap_new;    /* the list being built by an evaluation */
    sl_contact *c_new;
    int *surface;             /* per body: offsets into surf (nbodies + 1) */
    int *surf;                /* body-particle indices (into the body table) on each body's surface */
    double *rot;              /* per body: rotation matrix of the present evaluation (9 each) */
} sl_contacts;

/* the walls from the scene's geometry, the bodies' surface particles; C->on = 0 when the scene
 * has no contacts section or no bodies */
int  sl_contacts_init(sl_contacts *C, const sl_scene *sc, const sl_bodies *B, char *err,
                      size_t errlen);
void sl_contacts_free(sl_contacts *C);
int  sl_contacts_copy(sl_contacts *dst, const sl_contacts *src);
/* adds the contact forces and torques at the bodies' present state to their f and t; tau is
 * the time since the start of the step (the tangential springs are xi + tau vt) */
void sl_contacts_forces(sl_contacts *C, sl_bodies *B, double tau);
/* the end of a step of dt: springs advanced with the last evaluation's vt, pairs that no
 * longer touch forgotten */
void sl_contacts_commit(sl_contacts *C, double dt);
/* eq 5.11: 1/50 of the Hertz contact time of every touching or closing pair (linear: of
 * pi / omega0); INFINITY when none. dt_hint: the step about to be taken (for closing pairs) */
double sl_contacts_dt(const sl_contacts *C, double dt_hint);

/* checkpoint: 5 doubles per contact (i, j, xi) */
#define SL_CONTACT_PACKED 5
void sl_contacts_pack(const sl_contacts *C, double *out);
int  sl_contacts_unpack(sl_contacts *C, const double *in, size_t n);


#endif
