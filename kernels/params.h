/* params.h: the parameter block every kernel reads (one struct, same layout on host and device).
 * All REAL members first, then 32-bit integers, so that no compiler inserts padding between them.
 * The integer switches are also passed to OpenCL as -DSL_CFG_<name> so that programs are
 * specialised to the modules a scene uses; the C backend reads them from here. */
#ifndef SL_PARAMS_H
#define SL_PARAMS_H
#include "portable.h"

/* a body particle of body b has kind SL_KIND_BODY + b (bodies.h) */
enum { SL_KIND_FLUID = 0, SL_KIND_BOUNDARY = 1, SL_KIND_BODY = 2 };
enum { SL_KERNEL_WENDLAND = 0, SL_KERNEL_CUBIC = 1 };
enum { SL_VISC_ARTIFICIAL = 0, SL_VISC_LAMINAR = 1 };
enum { SL_WALLS_DBC = 0, SL_WALLS_MDBC = 1 };
/* numerics.kernel_correction: off, each particle's laminar sum rescaled, or each pair's term */
enum { SL_KC_NONE = 0, SL_KC_PARTICLE = 1, SL_KC_PAIR = 2 };
enum { SL_HEALTH_OK = 0, SL_HEALTH_NAN = 1, SL_HEALTH_DENSITY = 2, SL_HEALTH_DOMAIN = 3 };

typedef struct sl_params {
    /* smoothing and cells */
    REAL h;            /* smoothing length [m] */
    REAL support;      /* kernel support radius 2h [m] */
    REAL support2;     /* (2h)^2 [m^2] */
    REAL kernel_norm;  /* alpha_D of the kernel [1/m^dim] */
    REAL grad_norm;    /* alpha_D / h^2, the scale of F = W'/r [1/m^(dim+2)] */
    REAL eta2;         /* 0.01 h^2 [m^2] */
    REAL lo[3];        /* domain lower corner [m] */
    REAL len[3];       /* domain lengths [m] */
    REAL cell_size[3]; /* cell edge per axis (>= (2h + skin) / cell_reach) [m] */
    REAL inv_cell[3];  /* 1 / cell_size [1/m] */
    REAL list_r2;      /* Verlet list: (2h + skin)^2, the radius of its entries [m^2] */
    /* fluid */
    REAL rho0;         /* reference density [kg/m^3] */
    REAL c0;           /* reference sound speed [m/s] */
    REAL tait_b;       /* B = c0^2 rho0 / gamma [Pa] */
    REAL mass;         /* particle mass rho0 dp^dim [kg] */
    REAL nu0;          /* kinematic viscosity [m^2/s] (laminar) */
    REAL alpha;        /* artificial viscosity coefficient [-] */
    REAL delta;        /* delta-SPH coefficient [-] */
    REAL gravity[3];   /* [m/s^2] */
    REAL body_force[3];/* constant body force per unit mass [m/s^2] */
    REAL rho_tol;      /* health: largest |rho/rho0 - 1| allowed for fluid [-] */
    /* Herschel-Bulkley-Papanastasiou rheology (rheology.h) */
    REAL hbp_k;        /* consistency [Pa s^n] */
    REAL hbp_n;        /* flow index [-] */
    REAL hbp_tau_y;    /* yield stress [Pa] */
    REAL hbp_m;        /* Papanastasiou exponent [s] */
    REAL hbp_mu_max;   /* viscosity cap [Pa s] */
    REAL visc_dt_over_cfl; /* C / cfl: the per-particle limit C h^2 rho / mu, before the CFL factor */
    REAL mdbc_det_min; /* mDBC: smallest |det A| for the first-order extrapolation [-] */
    REAL shift_coef;   /* particle shifting: A in -A h |v| dt grad C (shifting.h) [-] */
    REAL shift_free_surface; /* no shift where div r falls below this [-] */
    /* integer switches (also -D flags for OpenCL) */
    sl_i32 dim;        /* 2 or 3 */
    sl_i32 kernel_kind;/* SL_KERNEL_* ("kernel" is an OpenCL keyword) */
    sl_i32 visc;       /* SL_VISC_* */
    sl_i32 use_delta;  /* density diffusion (delta-SPH) on */
    sl_i32 hydrostatic;/* hydrostatic correction of the diffusion term (gravity non-zero) */
    sl_i32 rheology;   /* HBP effective viscosity per particle (needs visc = laminar) */
    sl_i32 walls;      /* SL_WALLS_*: DBC or mDBC boundary density and velocity */
    sl_i32 kernel_corr;   /* SL_KC_*: laminar term renormalised by its discrete second moment (fluid.h) */
    sl_i32 periodic_x; /* axis wraps (cell grid and positions) */
    sl_i32 periodic_y;
    sl_i32 periodic_z;
    sl_i32 bodies;     /* rigid bodies present: body particles take the fluid force (fluid.h) */
    sl_i32 cell_reach; /* 1: cells of edge >= 2h, 3^dim stencil; 2: edge >= h, 5^dim (cells.h) */
    sl_i32 verlet_list;/* pair passes walk a Verlet list kept across steps (cells.h) */
    sl_i32 list_stride;/* Verlet list entries per particle (run-time: the list grows) */
    sl_i32 ncell[3];   /* cells per axis */
    sl_i32 n;          /* particle count */
} sl_params;

#endif
