/* scene.h: a scene file (YAML) loaded and validated into plain data.
 * Promise: sl_scene_load either fills *s with a complete, self-consistent scene (every value
 * in range, defaults applied) or returns non-zero with a message "file:line: key: what is wrong"
 * in err. It never writes output. Units are SI throughout; docs/scene.md lists every key. */
#ifndef SLUICE_SCENE_H
#define SLUICE_SCENE_H
#include <stddef.h>

#define SL_MAX_PIECES 32
#define SL_MAX_OVERRIDES 32
#define SL_MAX_SOLIDS 64
/* bodies a scene may make in all: explicit solids plus every copy of the items placed at random
 * (`count` or `volume_fraction`); the loader refuses more */
#define SL_MAX_PLACED 20000

typedef enum {
    SL_PIECE_BOX = 0, SL_PIECE_FLUID_BLOCK = 1, SL_PIECE_CHANNEL = 2, SL_PIECE_PIPE = 3,
    SL_PIECE_OBSTACLE = 4
} sl_piece_kind;
typedef enum { SL_INTEG_SYMPLECTIC = 0, SL_INTEG_VERLET = 1 } sl_integrator;
typedef enum { SL_BACKEND_DEFAULT = 0, SL_BACKEND_C = 1, SL_BACKEND_OPENCL = 2, SL_BACKEND_CUDA = 3 } sl_backend_kind;
typedef enum { SL_WALL_DBC = 0, SL_WALL_MDBC = 1 } sl_wall_model;
/* analytic steady profile an analysis compares against (analysis.reference) */
typedef enum {
    SL_REF_NONE = 0, SL_REF_NEWTONIAN = 1, SL_REF_POWER_LAW = 2, SL_REF_BINGHAM = 3,
    SL_REF_HERSCHEL_BULKLEY = 4
} sl_reference_kind;

typedef struct sl_piece {
    sl_piece_kind kind;
    int line;           /* line of the piece in the scene file (for messages) */
    double lo[3];       /* box / fluid_block / obstacle: lower corner [m]; channel: lo[1] = wall y_min */
    double hi[3];       /* upper corner [m]; channel: hi[1] = wall y_max */
    int layers;         /* box, channel, pipe, obstacle: boundary particle layers (>= 1) */
    int open_top;       /* box: no wall on the max side of the last axis */
    int fill;           /* channel, pipe: fill the inside with fluid */
    int initial_steady; /* channel, pipe: `initial_flow: steady`, the fluid starts with the
                         * steady laminar profile of the driving force (else at rest) */
    double centre[3];   /* pipe: a point of its axis; the axis is along x, so centre[1], centre[2] [m] */
    double radius;      /* pipe: inner radius (diameter / 2) [m] */
} sl_piece;

/* A rigid solid (thesis 3.6, eqs 3.61-3.65; docs/bodies.md): made of body particles on the
 * lattice, moved by the fluid force on them. */
typedef enum {
    SL_SHAPE_CIRCLE = 0, SL_SHAPE_SPHERE = 1, SL_SHAPE_ELLIPSE = 2, SL_SHAPE_ELLIPSOID = 3,
    SL_SHAPE_CLUSTER = 4
} sl_shape_kind;
/* free: Newton-Euler; fixed: never moves (the force on it is still measured); prescribed:
 * moves with its initial velocity and angular velocity for ever */
typedef enum { SL_MOTION_FREE = 0, SL_MOTION_FIXED = 1, SL_MOTION_PRESCRIBED = 2 } sl_motion_kind;

/* DEM contact law (thesis 3.5; docs/bodies.md "Contacts") */
typedef enum { SL_CONTACT_HERTZ = 0, SL_CONTACT_LINEAR = 1 } sl_contact_model;

/* what a contact needs of a solid or of the walls */
typedef struct sl_material {
    double young_modulus;       /* `young_modulus` E [Pa], > 0 */
    double poisson_ratio;       /* `poisson_ratio` nu [-], in [0, 0.5) */
    double restitution;         /* `restitution` e [-], in (0, 1] */
    double friction;            /* `friction` Coulomb mu [-], >= 0 */
} sl_material;

/* `contacts` section: present = DEM contacts between solids and with the walls are on */
typedef struct sl_contacts_cfg {
    int on;                     /* the section is present */
    sl_contact_model model;     /* `contacts.model`: hertz (default) | linear */
    double stiffness;           /* `contacts.stiffness` linear normal stiffness k_n [N/m]
                                 * (2D: per metre of depth); required for linear only */
    sl_material solids;         /* `contacts.solids`: every solid's material unless it sets its
                                 * own keys */
    sl_material walls;          /* `contacts.walls`: the walls' material (box, channel, pipe,
                                 * obstacle faces) */
} sl_contacts_cfg;

/* random placement of one solids item (docs/bodies.md "Random placement") */
typedef struct sl_placement {
    int on;                     /* `count` or `volume_fraction` given (then no `centre`) */
    int count;                  /* `count`: bodies to place (from volume_fraction if that is given) */
    double volume_fraction;     /* `volume_fraction` of the region [-], 0 when count is given */
    double lo[3], hi[3];        /* `region.min`, `region.max` [m] (default: the domain) */
    unsigned long seed;         /* `seed` (default 1) */
} sl_placement;

typedef struct sl_solid {
    int line;                   /* line of the item in the scene file */
    sl_shape_kind shape;        /* `shape` */
    sl_motion_kind motion;      /* `motion` */
    double centre[3];           /* `centre` [m] (cluster: where the points' centroid goes) */
    double semi[3];             /* `diameter` / 2 on every axis, or `semi_axes` [m] */
    double angle;               /* `angle` [rad]: about z in 2D, about `axis` in 3D */
    double axis[3];             /* `axis` (3D, unit length after loading) */
    double density;             /* `density` [kg/m^3] */
    double velocity[3];         /* `velocity` [m/s] */
    double omega[3];            /* `angular_velocity` [rad/s]: omega[2] in 2D */
    char file[1024];            /* cluster: `file`, resolved against the scene's folder */
    sl_material material;       /* `contacts.solids`, overridden by the item's own
                                 * young_modulus, poisson_ratio, restitution, friction */
    sl_placement placement;     /* random positions instead of `centre` */
} sl_solid;

/* Herschel-Bulkley-Papanastasiou fluid (thesis 3.2, docs/physics.md):
 *   mu_eff = k gdot^(n-1) + tau_y (1 - exp(-m gdot)) / gdot, capped at mu_max,
 * with gdot = sqrt(2 D:D) the shear rate (simple shear u = gdot y gives gdot). */
typedef struct sl_rheology {
    int on;             /* `fluid.rheology` present */
    double k;           /* `consistency` [Pa s^n] */
    double n;           /* `flow_index` [-] */
    double tau_y;       /* `yield_stress` [Pa] */
    double m;           /* `papanastasiou` [s] */
    double mu_max;      /* `max_viscosity` [Pa s] */
} sl_rheology;

typedef struct sl_scene {
    char path[1024];            /* file it came from */
    char name[128];             /* `name`, default: file stem */
    int dim;                    /* `dimensions`: 2 or 3 */

    double domain_lo[3], domain_hi[3]; /* `domain.min`, `domain.max` [m]; unused axes 0 */
    int periodic[3];            /* `domain.periodic` */

    double rho0;                /* `fluid.density` [kg/m^3] */
    double nu;                  /* `fluid.viscosity` kinematic [m^2/s] */
    double c0;                  /* `fluid.sound_speed` [m/s] */
    sl_rheology rheology;       /* `fluid.rheology` (non-Newtonian; on = 0: Newtonian nu) */

    double gravity[3];          /* `forces.gravity` [m/s^2] */
    double body_force[3];       /* `forces.body_force` [m/s^2] */
    double reduced_gravity[3];  /* `forces.reduced_gravity` [m/s^2]: on solids only, (m - rho0 V) g */
    int drive;                  /* `forces.mean_velocity` given: the flow-rate drive (src/drive.c) */
    double mean_velocity;       /* `forces.mean_velocity` [m/s]: the fluid's mean x velocity held */
    double mean_velocity_time;  /* `forces.mean_velocity_time` [s]: the drive's response time */

    double dp;                  /* `numerics.dp` particle spacing [m] */
    double h_over_dp;           /* `numerics.h_over_dp` [-], >= 1 */
    int kernel;                 /* `numerics.kernel`: SL_KERNEL_WENDLAND | SL_KERNEL_CUBIC */
    int visc;                   /* `numerics.viscosity`: SL_VISC_ARTIFICIAL | SL_VISC_LAMINAR */
    double alpha;               /* `numerics.alpha` artificial viscosity [-] */
    double delta;               /* `numerics.density_diffusion` delta-SPH coefficient [-], 0 = off */
    double cfl;                 /* `numerics.cfl` [-] */
    double viscous_dt_coef;     /* `numerics.viscous_dt_coef` C in dt <= C h^2/nu [-] */
    sl_integrator integrator;   /* `numerics.integrator` */
    int verlet_steps;           /* `numerics.verlet_steps` */
    int float64;                /* `numerics.precision`: float32 (0) | float64 (1) */
    sl_wall_model walls;        /* `numerics.walls`: dbc | mdbc */
    int kernel_correction;   /* `numerics.kernel_correction`: SL_KC_* (kernels/params.h) */
    int cell_reach;          /* `numerics.cell_size`: 0 auto, 1 cells of 2h, 2 cells of h */
    int verlet_list;         /* `numerics.neighbour_list`: cells (0) | verlet (1) */
    double list_skin_over_h; /* `numerics.list_skin_over_h`: the Verlet list's skin / h [-] */
    double shifting;         /* `numerics.shifting`: A of particle shifting, 0 = off [-] */
    double shifting_free_surface; /* `numerics.shifting_free_surface`: div r threshold [-] */

    double t_end;               /* `run.end_time` [s] */
    double output_interval;     /* `run.output_interval` [s] */
    double rho_tol;             /* `run.density_tolerance` [-] */
    double body_interval;       /* `run.body_interval` [s]: rows of RUN/bodies.csv (default
                                 * run.output_interval) */

    sl_backend_kind backend;    /* `backend.type` */
    int platform, device;       /* `backend.platform`, `backend.device` (-1: first available) */

    sl_reference_kind reference;/* `analysis.reference`: analytic steady profile */
    double average_from;        /* `analysis.average_from` [s]: start of the averaging window */
    int bins;                   /* `analysis.bins`: radial bins of the profile */

    int n_pieces;
    sl_piece pieces[SL_MAX_PIECES]; /* `geometry` list, in file order */

    sl_contacts_cfg contacts;   /* `contacts` (on = 0: solids pass through each other and
                                 * the walls are felt only through the fluid) */

    int n_solids;
    sl_solid solids[SL_MAX_SOLIDS]; /* `solids` list, in file order */
} sl_scene;

/* Overrides "section.key=value" (e.g. "numerics.dp=0.01") are applied to the YAML tree before
 * validation, so an override is checked exactly like a value written in the file. */
int sl_scene_load(const char *path, const char *const *overrides, int n_overrides,
                  sl_scene *s, char *err, size_t errlen);
/* The same from the len bytes at text (no NUL needed) instead of a file: name stands for the
 * path in messages and in s->path, and gives the default scene name (its stem). */
int sl_scene_load_text(const char *name, const char *text, size_t len,
                       const char *const *overrides, int n_overrides, sl_scene *s, char *err,
                       size_t errlen);

#endif
