/* sph_kernel.h: smoothing kernels W(r, h) with support 2h, and the gradient factor
 * F(r) = (1/r) dW/dr, so that grad_a W_ab = F(r_ab) * r_ab (r_ab = r_a - r_b).
 *
 * Wendland C2 (thesis eq 3.4). The thesis prints (1-q)^4 (4q+1) on 0 <= q <= 1 with the
 * normalisations 7/(4 pi h^2) and 21/(16 pi h^3); those constants belong to the standard form
 * with support 2h (Wendland 1995 as used in DualSPHysics, Crespo et al. 2015):
 *     W = alpha_D (1 - q/2)^4 (2q + 1),  0 <= q <= 2,  q = r/h,
 *     alpha_D = 7/(4 pi h^2) in 2D, 21/(16 pi h^3) in 3D.  We use that standard form.
 * Cubic spline (thesis eq 3.3; Monaghan & Lattanzio 1985). The thesis prints (3-q)^3/4 on
 * 1 <= q <= 2; the standard form is (2-q)^3/4, which is what makes W continuous at q = 1 and
 * zero at q = 2. alpha_D = 10/(7 pi h^2) in 2D, 1/(pi h^3) in 3D. */
#ifndef SL_SPH_KERNEL_H
#define SL_SPH_KERNEL_H
#include "params.h"

#if !defined(SL_OPENCL_C) && !defined(SL_CUDA_C)
/* alpha_D for the host (double precision); kernels read it from the parameter block */
static INLINE double sl_kernel_norm_host(int kind, int dim, double h)
{
    const double pi = 3.14159265358979323846;
    if (kind == SL_KERNEL_WENDLAND)
        return dim == 2 ? 7.0 / (4.0 * pi * h * h) : 21.0 / (16.0 * pi * h * h * h);
    return dim == 2 ? 10.0 / (7.0 * pi * h * h) : 1.0 / (pi * h * h * h);
}
#endif

/* W(q) with q = r/h; zero outside the support */
static INLINE REAL sl_kernel_w(CONST sl_params *P, REAL q)
{
    if (q >= R(2.0)) return R(0.0);
    if (CFG(kernel_kind) == SL_KERNEL_WENDLAND) {
        REAL a = R(1.0) - R(0.5) * q;
        REAL a2 = a * a;
        return P->kernel_norm * a2 * a2 * (R(2.0) * q + R(1.0));
    }
    if (q <= R(1.0)) return P->kernel_norm * (R(1.0) - R(1.5) * q * q + R(0.75) * q * q * q);
    REAL b = R(2.0) - q;
    return P->kernel_norm * R(0.25) * b * b * b;
}

/* F = (1/r) dW/dr as a function of q = r/h (negative inside the support) */
static INLINE REAL sl_kernel_f(CONST sl_params *P, REAL q)
{
    if (q >= R(2.0)) return R(0.0);
    if (CFG(kernel_kind) == SL_KERNEL_WENDLAND) {
        REAL a = R(1.0) - R(0.5) * q;
        return P->grad_norm * R(-5.0) * a * a * a;
    }
    if (q <= R(1.0)) return P->grad_norm * (R(-3.0) + R(2.25) * q);
    REAL b = R(2.0) - q;
    return P->grad_norm * R(-0.75) * b * b / q;
}

#endif
