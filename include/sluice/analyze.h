/* analyze.h: analyses over a run folder (docs/analysis.md).
 *   sluice analyze profile RUN [--from T] [--to T] [--bins N] [--semi] [--force] [--no-plot]
 * Promise: reads the run folder (docs/output.md) and writes only RUN/profile.csv,
 * RUN/profile_summary.txt and RUN/profile.png, each atomically, and none of them when one
 * exists already unless force is set. Return codes: 0 ok, 1 the analysis failed (no snapshot in
 * the window, unreadable file, plot failed), 2 bad command line, run folder or scene.
 *   sluice analyze trajectory RUN [--from T] [--band B] [--force] [--no-plot] [--quiet]
 * Promise: reads RUN/scene.yaml (with RUN/overrides.txt) and RUN/bodies.csv (docs/bodies.md)
 * and writes only RUN/trajectory.csv, RUN/trajectory_summary.txt and RUN/trajectory.png, each
 * atomically, none of them when one exists already unless force is set (exactly as profile).
 * With exactly one channel or pipe piece it gives r/R, x/D, the slip and the spin ratio against
 * the undisturbed steady laminar profile, and per body the equilibrium r/R and the settling
 * time; without one, positions and velocities only (those columns nan; not an error). Return
 * codes: 0 ok; 1 no row in the window, no rows at all, an unreadable file, a failed write or
 * plot; 2 bad command line, run folder or scene, a scene without solids, bodies.csv missing,
 * with a wrong header or a malformed row (the message names file:line), or an earlier analysis
 * without force. */
#ifndef SLUICE_ANALYZE_H
#define SLUICE_ANALYZE_H
#include <stddef.h>
#include "sluice/analytic.h"
#include "sluice/scene.h"

typedef struct sl_profile_options {
    double from;    /* averaging window start [s]; NAN: the scene's analysis.average_from */
    double to;      /* window end [s]; NAN or INFINITY: no end */
    int bins;       /* 0: the scene's analysis.bins */
    int semi;       /* pipe only: bins/2 equal-area semi-annuli above (z >= z_c) and below */
    int force;      /* overwrite profile.csv, profile_summary.txt, profile.png */
    int no_plot;    /* do not run tools/plot_profile.py */
    int quiet;      /* do not print the summary (it is still written to profile_summary.txt) */
} sl_profile_options;

typedef enum { SL_SIDE_ALL = 0, SL_SIDE_UPPER = 1, SL_SIDE_LOWER = 2 } sl_profile_side;

typedef struct sl_profile_bin {
    sl_profile_side side;
    double lo, hi;      /* edges: channel y - y_c (signed), pipe r [m] */
    double pos;         /* centroid: channel y - y_c, pipe (2/3)(hi^3 - lo^3)/(hi^2 - lo^2) [m] */
    double area;        /* channel: width (area per unit depth) [m]; pipe: (semi-)annulus area [m^2] */
    double u_sim;       /* mean axial velocity of the fluid samples, NAN if none [m/s] */
    double u_ref;       /* closed form averaged over the bin (NAN: HBP without analysis.reference) [m/s] */
    double u_hbp;       /* regularised exact profile averaged over the bin (= u_ref without rheology) [m/s] */
    size_t samples;     /* fluid particle samples (particles x snapshots) */
} sl_profile_bin;

typedef struct sl_profile_result {
    sl_flow_ref ref;
    int own_model;              /* 1: analysis.reference was not set, so ref is the closed form of
                                 * the fluid's own (Newtonian) model */
    int n_snapshots;            /* snapshots averaged */
    double t_first, t_last;     /* their first and last time [s] */
    size_t samples;             /* fluid samples in all bins */
    int n_bins, empty_bins;
    sl_profile_bin *bins;       /* [n_bins], semi: upper bins (centre outwards) then lower */
    double l2_ref, linf_ref;    /* relative errors of u_sim against u_ref, over bins with samples */
    double l2_hbp, linf_hbp;    /* ... against u_hbp */
    double q_sim, q_ref, q_hbp; /* flow rate: pipe [m^3/s], channel per unit depth [m^2/s] */
    double u_mean_sim, u_mean_ref, u_mean_hbp; /* flow rate / cross-section [m/s] */
    double tau_w;               /* wall shear stress from the force balance [Pa] */
    double tau_w_sim;           /* from the near-wall velocity gradient (mean of the two walls/sides) [Pa] */
    double tau_w_sim_side[2];   /* channel: lower, upper wall; semi: upper, lower side; else both the same */
    double plug_sim, plug_ref;  /* plug radius / channel plug half-width [m] */
    double plug_sim_side[2];    /* channel: lower, upper half; semi: upper, lower side */
    double re_sim, re_ref;      /* Reynolds number (Metzner-Reed) from U_sim and U_ref */
} sl_profile_result;

/* The analysis on an already loaded scene (tests, or a caller that loaded RUN/scene.yaml). */
int sl_analyze_profile_scene(const char *run, const sl_scene *sc, const sl_profile_options *o,
                             sl_profile_result *res, char *err, size_t errlen);
/* Loads RUN/scene.yaml with the overrides in RUN/overrides.txt, then the above. */
int sl_analyze_profile(const char *run, const sl_profile_options *o, sl_profile_result *res,
                       char *err, size_t errlen);
void sl_profile_result_free(sl_profile_result *res);

#define SL_TRAJECTORY_BAND 0.02  /* default settling band, in r/R */
#define SL_TRAJECTORY_TAIL 0.25  /* default window: this last fraction of the record's time span */

typedef struct sl_trajectory_options {
    double from;    /* window start [s]; NAN: the last SL_TRAJECTORY_TAIL of the record */
    double band;    /* settling band in r/R; <= 0 or NAN: SL_TRAJECTORY_BAND */
    int force;      /* overwrite trajectory.csv, trajectory_summary.txt, trajectory.png */
    int no_plot;    /* do not run tools/plot_trajectory.py */
    int quiet;      /* do not print the summary */
} sl_trajectory_options;

typedef struct sl_trajectory_body {
    int body;                   /* index in bodies.csv */
    size_t rows, window_rows;   /* its rows; those with t >= from */
    double t_first, t_last;     /* [s] */
    double x_first[3], x_last[3]; /* centre at its first and last row [m] */
    double v_mean[3];           /* mean velocity over the window [m/s] */
    /* channel or pipe only (else NAN): */
    double r_first, r_last;     /* r/R at the first and last row */
    double xd_last;             /* x/D at the last row ((x - x_first) / D) */
    double r_eq, r_std;         /* mean and (population) std of r/R over the window */
    double t_settle, xd_settle; /* first row after which |r/R - r_eq| <= band for good; NAN: not settled */
    double slip;                /* mean of vx - u_fluid(r) over the window [m/s] */
    double spin;                /* mean spin ratio over the window rows where it is finite */
} sl_trajectory_body;

typedef struct sl_trajectory_result {
    int radial;                 /* 1: exactly one channel or pipe (r/R etc. computed) */
    sl_flow_ref ref;            /* the undisturbed flow (radial): closed form ref.kind ... */
    int regularised;            /* ... or, 1, the exact regularised HBP profile (reference none + rheology) */
    size_t rows;                /* rows of bodies.csv */
    double t_first, t_last;     /* record span [s] */
    double from;                /* window start used [s] */
    int from_given;             /* from came from the options */
    double band;                /* settling band used (r/R) */
    int n_bodies;               /* bodies with rows, in index order */
    sl_trajectory_body *bodies;
    int eq_bodies;              /* bodies with a finite r_eq */
    double eq_abs_mean;         /* mean |r_eq| over them */
    double eq_spread;           /* max - min |r_eq| (in R) */
    double eq_spread_dp;        /* the same in numerics.dp (NAN without dp) */
} sl_trajectory_result;

/* The analysis on an already loaded scene, and from RUN/scene.yaml + RUN/overrides.txt. Call
 * sl_trajectory_result_free whatever they return. */
int sl_analyze_trajectory_scene(const char *run, const sl_scene *sc, const sl_trajectory_options *o,
                                sl_trajectory_result *res, char *err, size_t errlen);
int sl_analyze_trajectory(const char *run, const sl_trajectory_options *o, sl_trajectory_result *res,
                          char *err, size_t errlen);
void sl_trajectory_result_free(sl_trajectory_result *res);

/* `sluice analyze ...`: argv[0] = "analyze". Prints messages; returns the exit status. */
int sl_analyze_main(int argc, char **argv);

#endif
