/* bodies.c: Newton-Euler integration of the rigid bodies (include/sluice/bodies.h).
 * Translation: M dV/dt = F (3.63). Rotation: the world-frame angular momentum L obeys
 * dL/dt = T (3.64 written for a general inertia tensor, I dOmega/dt + Omega x I Omega = T), and
 * Omega = R I_b^-1 R^T L, so the gyroscopic term needs no separate treatment. The symplectic and
 * Verlet updates are those of the fluid (kernels/integrate.h) applied to (x, V) and (q, L). */
#include <math.h>
#include <stdlib.h>
#include <string.h>
#include "sluice/bodies.h"

void sl_quat_matrix(const double q[4], double R[9])
{
    double w = q[0], x = q[1], y = q[2], z = q[3];
    R[0] = 1 - 2 * (y * y + z * z); R[1] = 2 * (x * y - w * z);     R[2] = 2 * (x * z + w * y);
    R[3] = 2 * (x * y + w * z);     R[4] = 1 - 2 * (x * x + z * z); R[5] = 2 * (y * z - w * x);
    R[6] = 2 * (x * z - w * y);     R[7] = 2 * (y * z + w * x);     R[8] = 1 - 2 * (x * x + y * y);
}

/* q turned by the world-frame rotation vector th (angle |th| about th / |th|) */
static void quat_turn(const double q[4], const double th[3], double out[4])
{
    double a = sqrt(th[0] * th[0] + th[1] * th[1] + th[2] * th[2]);
    double d[4] = {1.0, 0.0, 0.0, 0.0};
    if (a > 0.0) {
        double s = sin(0.5 * a) / a;
        d[0] = cos(0.5 * a);
        d[1] = s * th[0];
        d[2] = s * th[1];
        d[3] = s * th[2];
    }
    double r[4] = {d[0] * q[0] - d[1] * q[1] - d[2] * q[2] - d[3] * q[3],
                   d[0] * q[1] + d[1] * q[0] + d[2] * q[3] - d[3] * q[2],
                   d[0] * q[2] - d[1] * q[3] + d[2] * q[0] + d[3] * q[1],
                   d[0] * q[3] + d[1] * q[2] - d[2] * q[1] + d[3] * q[0]};
    double n = sqrt(r[0] * r[0] + r[1] * r[1] + r[2] * r[2] + r[3] * r[3]);
    for (int k = 0; k < 4; k++) out[k] = r[k] / n;
}

/* Omega = R I_b^-1 R^T L */
static void angular_velocity(sl_body *b)
{
    double R[9], lb[3], wb[3];
    sl_quat_matrix(b->q, R);
    for (int r = 0; r < 3; r++) lb[r] = R[r] * b->L[0] + R[3 + r] * b->L[1] + R[6 + r] * b->L[2];
    for (int r = 0; r < 3; r++)
        wb[r] = b->inv_inertia[3 * r] * lb[0] + b->inv_inertia[3 * r + 1] * lb[1] +
                b->inv_inertia[3 * r + 2] * lb[2];
    for (int r = 0; r < 3; r++) b->w[r] = R[3 * r] * wb[0] + R[3 * r + 1] * wb[1] + R[3 * r + 2] * wb[2];
}

void sl_bodies_set_forces(sl_bodies *B, const double *sums)
{
    for (int k = 0; k < B->n; k++) {
        sl_body *b = &B->b[k];
        const double *s = sums + SL_BODY_SUMS * k;
        /* the driving body force stands for a pressure gradient, which pushes a solid as it
         * pushes the fluid it displaces: rho0 V f (for a neutrally buoyant solid, M f); reduced
         * gravity is the solid's weight less the buoyancy of a hydrostatic pressure the liquid,
         * weightless, does not carry: (M - rho0 V) g */
        double displaced = B->rho0 * b->volume;
        /* the laminar sums' torque less the rotational traction mu Omega x n they hand the
         * surface on top of the stress's (solids.c): its integral over the closed surface is
         * 2 mu V Omega, its force zero. Omega is the one the particles were placed with. With
         * a per-particle viscosity mu is the mean over the body's surface layer (rheology.h). */
        const double mu = B->spin_from_surface ? (s[7] > 0.0 ? s[6] / s[7] : 0.0)
                                               : B->spin_viscosity;
        const double spin = 2.0 * mu * b->volume_shape;
        for (int a = 0; a < 3; a++) {
            b->f_fluid[a] = s[a];
            b->t_fluid[a] = s[3 + a] - spin * b->w[a];
            b->f[a] = s[a] + b->mass * B->gravity[a] + displaced * B->body_force[a] +
                      (b->mass - displaced) * B->reduced_gravity[a];
            b->t[a] = b->t_fluid[a];
        }
        if (B->dim == 2) {
            b->f[2] = 0.0;
            b->t[0] = b->t[1] = 0.0;
        }
    }
}

static void save_start(sl_body *b)
{
    memcpy(b->x_n, b->x, sizeof b->x);
    memcpy(b->v_n, b->v, sizeof b->v);
    memcpy(b->L_n, b->L, sizeof b->L);
    memcpy(b->q_n, b->q, sizeof b->q);
}

static void turn(sl_body *b, const double w[3], double dt)
{
    double th[3] = {w[0] * dt, w[1] * dt, w[2] * dt};
    quat_turn(b->q, th, b->q);
}

/* symplectic predictor: x' = x + dt/2 V, V' = V + dt/2 F/M, q' = q turned by Omega dt/2,
 * L' = L + dt/2 T */
void sl_bodies_predict(sl_bodies *B, double dt)
{
    const double hdt = 0.5 * dt;
    for (int k = 0; k < B->n; k++) {
        sl_body *b = &B->b[k];
        save_start(b);
        if (b->motion == SL_MOTION_FIXED) continue;
        for (int a = 0; a < 3; a++) b->x[a] = b->x_n[a] + hdt * b->v_n[a];
        turn(b, b->w, hdt);
        if (b->motion == SL_MOTION_PRESCRIBED) continue;
        for (int a = 0; a < 3; a++) {
            b->v[a] = b->v_n[a] + hdt * b->f[a] / b->mass;
            b->L[a] = b->L_n[a] + hdt * b->t[a];
        }
        angular_velocity(b);
    }
}

/* symplectic corrector: V1 = V^n + dt F'/M, x1 = x' + dt/2 V1, L1 = L^n + dt T', and
 * q1 = q^n turned by Omega' dt, with Omega' from L^n + dt/2 T' at q' (the midpoint rule: second
 * order in the orientation, where turning q' by Omega1 dt/2 would be first) */
void sl_bodies_correct(sl_bodies *B, double dt)
{
    const double hdt = 0.5 * dt;
    for (int k = 0; k < B->n; k++) {
        sl_body *b = &B->b[k];
        if (b->motion == SL_MOTION_FIXED) continue;
        if (b->motion == SL_MOTION_FREE) {
            for (int a = 0; a < 3; a++) {
                b->v[a] = b->v_n[a] + dt * b->f[a] / b->mass;
                b->L[a] = b->L_n[a] + hdt * b->t[a];
            }
            angular_velocity(b);
            for (int a = 0; a < 3; a++) b->L[a] = b->L_n[a] + dt * b->t[a];
        }
        for (int a = 0; a < 3; a++) b->x[a] += hdt * b->v[a];
        double w_mid[3];
        memcpy(w_mid, b->w, sizeof w_mid);
        memcpy(b->q, b->q_n, sizeof b->q);
        turn(b, w_mid, dt);
        if (b->motion == SL_MOTION_FREE) angular_velocity(b);
    }
}

/* Verlet (3.21-3.23): x1 = x + dt V + dt^2/2 F/M, V1 = V^{n-1} + 2 dt F/M (Euler every
 * verlet_steps steps: V1 = V + dt F/M); the same for L, and q turned by Omega dt. x_n, L_n hold
 * V and L of step n-1. */
void sl_bodies_verlet(sl_bodies *B, double dt, int euler)
{
    for (int k = 0; k < B->n; k++) {
        sl_body *b = &B->b[k];
        if (b->motion == SL_MOTION_FIXED) continue;
        if (b->motion == SL_MOTION_PRESCRIBED) {
            for (int a = 0; a < 3; a++) b->x[a] += dt * b->v[a];
            turn(b, b->w, dt);
            continue;
        }
        /* the turn uses Omega at mid-step (L + dt/2 T at q turned by Omega dt/2): the midpoint
         * rule, second order in the orientation */
        double L[3], w[3], q[4];
        memcpy(L, b->L, sizeof L);
        memcpy(q, b->q, sizeof q);
        turn(b, b->w, 0.5 * dt);
        for (int a = 0; a < 3; a++) b->L[a] = L[a] + 0.5 * dt * b->t[a];
        angular_velocity(b);
        memcpy(w, b->w, sizeof w);
        memcpy(b->L, L, sizeof L);
        memcpy(b->q, q, sizeof q);
        for (int a = 0; a < 3; a++) {
            double acc = b->f[a] / b->mass, v = b->v[a], L = b->L[a];
            b->x[a] += dt * v + 0.5 * dt * dt * acc;
            b->v[a] = euler ? v + dt * acc : b->v_n[a] + 2.0 * dt * acc;
            b->L[a] = euler ? L + dt * b->t[a] : b->L_n[a] + 2.0 * dt * b->t[a];
            b->v_n[a] = v;
            b->L_n[a] = L;
        }
        turn(b, w, dt);
        angular_velocity(b);
    }
}

static double wrap(double x, double lo, double len)
{
    double y = fmod(x - lo, len);
    if (y < 0.0) y += len;
    return lo + y;
}

void sl_bodies_state(const sl_bodies *B, double *state)
{
    for (int k = 0; k < B->n; k++) {
        const sl_body *b = &B->b[k];
        double *s = state + SL_BODY_STATE * k;
        for (int a = 0; a < 3; a++) {
            s[a] = B->periodic[a] ? wrap(b->x[a], B->lo[a], B->len[a]) : b->x[a];
            s[3 + a] = b->v[a];
            s[6 + a] = b->w[a];
        }
        sl_quat_matrix(b->q, s + 9);
        int analytic = b->shape != SL_SHAPE_CLUSTER;
        for (int a = 0; a < 3; a++) s[18 + a] = analytic ? b->semi[a] : 0.0;
        s[21] = analytic && b->semi[0] > 0.0 ? 1.0 : 0.0;
    }
}

void sl_bodies_free(sl_bodies *B)
{
    free(B->b);
    free(B->first);
    free(B->r0);
    memset(B, 0, sizeof(*B));
}

int sl_bodies_copy(sl_bodies *dst, const sl_bodies *src)
{
    sl_bodies t = *src;
    t.b = malloc((src->n > 0 ? src->n : 1) * sizeof(sl_body));
    t.first = malloc((src->n + 1) * sizeof(uint32_t));
    t.r0 = malloc((src->np > 0 ? 3 * src->np : 1) * sizeof(double));
    if (!t.b || !t.first || !t.r0) {
        free(t.b); free(t.first); free(t.r0);
        return -1;
    }
    memcpy(t.b, src->b, src->n * sizeof(sl_body));
    memcpy(t.first, src->first, (src->n + 1) * sizeof(uint32_t));
    memcpy(t.r0, src->r0, 3 * src->np * sizeof(double));
    sl_bodies_free(dst);
    *dst = t;
    return 0;
}

/* the members that change with time, in struct order: x v L w q x_n v_n L_n q_n f_fluid
 * t_fluid f t */
#define SL_BODY_DYNAMIC(X) X(x, 3) X(v, 3) X(L, 3) X(w, 3) X(q, 4) X(x_n, 3) X(v_n, 3) \
    X(L_n, 3) X(q_n, 4) X(f_fluid, 3) X(t_fluid, 3) X(f, 3) X(t, 3)

void sl_bodies_pack(const sl_bodies *B, double *out)
{
    for (int k = 0; k < B->n; k++) {
        double *o = out + SL_BODY_PACKED * k;
#define PACK(m, len) memcpy(o, B->b[k].m, len * sizeof(double)); o += len;
        SL_BODY_DYNAMIC(PACK)
#undef PACK
    }
}

void sl_bodies_unpack(sl_bodies *B, const double *in)
{
    for (int k = 0; k < B->n; k++) {
        const double *o = in + SL_BODY_PACKED * k;
#define UNPACK(m, len) memcpy(B->b[k].m, o, len * sizeof(double)); o += len;
        SL_BODY_DYNAMIC(UNPACK)
#undef UNPACK
    }
}
