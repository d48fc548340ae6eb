/* setup.c: geometry generators (box tanks, fluid blocks, 2D channels, 3D pipes, obstacles) on a
 * lattice of spacing dp, and the derived model constants. Particles sit at lo + (i + 1/2) dp, so
 * that a wall's inner face lies half a spacing from its first layer (the DBC interface of thesis
 * 3.4.1). Every wall particle also gets its mDBC ghost offset: twice the vector to the nearest
 * point of the interface (flat faces along the normal, box and obstacle corners through the
 * corner, the pipe radially). */
#include <math.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>
#include "setup.h"
#include "params.h"
#include "sph_kernel.h"
#include "sluice/backend.h"
#include "sluice/analytic.h"

/* lattice points along an extent len, in floating point (no overflow): the nearest integer when
 * len is a multiple of dp within rounding, else floor(len / dp) */
static double lattice_points(double len, double dp)
{
    double q = len / dp;
    double r = floor(q + 0.5);
    return fabs(q - r) < 1e-6 * (q > 1.0 ? q : 1.0) ? r : floor(q);
}

/* only called once sl_setup_check_size has bounded every extent by SL_SETUP_MAX_PARTICLES dp */
static long lattice_count(double len, double dp)
{
    return (long)lattice_points(len, dp);
}

/* cells of the neighbour grid with cells of edge >= 2h / reach (an axis of NaN or less than one
 * cell counts one) */
static double grid_cells(const sl_scene *sc, int reach)
{
    double support = 2.0 * sc->h_over_dp * sc->dp, cells = 1.0;
    for (int a = 0; a < sc->dim; a++) {
        double n = floor((sc->domain_hi[a] - sc->domain_lo[a]) * reach / support);
        cells *= n > 1.0 ? n : 1.0;
    }
    return cells;
}

/* numerics.cell_size. The 5^3 stencil of cells of h spans 125 h^3 against the 216 h^3 of the 3^3
 * stencil of cells of 2h, so the distance test meets 42 % fewer candidates, but the rows it walks
 * are shorter and five times as many. Measured (docs/performance.md): 3D at h/dp = 1.73, 135
 * neighbours, interaction 1.14x faster; 3D at h/dp = 1.3 (60-73 neighbours) 0.9-1.0x; 2D 0.96x.
 * So `auto` takes cells of h in 3D from h/dp = 1.5, unless the grid would then hold more than 8
 * cells per particle (a sparse domain: the cell tables, 8 B a cell, would outweigh the gain) or
 * more than the 1e9 cells setup accepts. */
static int cell_reach_for(const sl_scene *sc)
{
    if (sc->cell_reach == 1 || sc->cell_reach == 2) return sc->cell_reach;
    if (sc->dim != 3 || sc->h_over_dp < 1.5) return 1;
    double cells = grid_cells(sc, 2);
    return cells <= 8.0 * sl_setup_estimate(sc) && cells <= SL_SETUP_MAX_CELLS ? 2 : 1;
}

static void derive_model(const sl_scene *sc, sl_model *m)
{
    memset(m, 0, sizeof(*m));
    m->dim = sc->dim;
    m->kernel = sc->kernel;
    m->visc = sc->visc;
    m->float64 = sc->float64;
    m->h = sc->h_over_dp * sc->dp;
    m->support = 2.0 * m->h;
    m->kernel_norm = sl_kernel_norm_host(sc->kernel, sc->dim, m->h);
    m->eta2 = 0.01 * m->h * m->h;
    m->cell_reach = cell_reach_for(sc);
    m->verlet_list = sc->verlet_list != 0;
    m->list_skin = m->verlet_list ? sc->list_skin_over_h * m->h : 0.0;
    for (int a = 0; a < 3; a++) {
        m->periodic[a] = a < sc->dim ? sc->periodic[a] : 0;
        m->lo[a] = a < sc->dim ? sc->domain_lo[a] : 0.0;
        m->len[a] = a < sc->dim ? sc->domain_hi[a] - sc->domain_lo[a] : 1.0;
        double nc = a < sc->dim ? floor(m->len[a] * m->cell_reach / (m->support + m->list_skin))
                                : 1.0;
        m->ncell[a] = nc >= 1.0 && nc <= SL_SETUP_MAX_CELLS ? (int)nc : 1; /* bounded by refuse_cells */
        m->cell_size[a] = m->len[a] / m->ncell[a];
        m->gravity[a] = sc->gravity[a];
        m->body_force[a] = sc->body_force[a];
    }
    m->rho0 = sc->rho0;
    m->c0 = sc->c0;
    m->tait_b = sc->c0 * sc->c0 * sc->rho0 / 7.0;
    m->mass = sc->rho0 * pow(sc->dp, sc->dim);
    m->nu0 = sc->nu;
    m->alpha = sc->alpha;
    m->delta = sc->delta;
    m->use_delta = sc->delta > 0.0;
    double g2 = m->gravity[0] * m->gravity[0] + m->gravity[1] * m->gravity[1] +
                m->gravity[2] * m->gravity[2];
    m->hydrostatic = m->use_delta && g2 > 0.0;
    m->rho_tol = sc->rho_tol;
    m->walls = sc->walls == SL_WALL_MDBC ? SL_WALLS_MDBC : SL_WALLS_DBC;
    m->mdbc_det_min = 1.0e-3;
    m->kernel_corr = sc->visc == SL_VISC_LAMINAR ? sc->kernel_correction : SL_KC_NONE;
    m->shifting = sc->shifting > 0.0;
    m->shift_coef = sc->shifting;
    m->shift_free_surface = sc->shifting_free_surface;
    if (sc->rheology.on) {
        m->rheology = 1;
        m->hbp_k = sc->rheology.k;
        m->hbp_n = sc->rheology.n;
        m->hbp_tau_y = sc->rheology.tau_y;
        m->hbp_m = sc->rheology.m;
        m->hbp_mu_max = sc->rheology.mu_max;
        m->nu0 = 0.0;
    }
    m->cfl = sc->cfl;
    m->viscous_dt_coef = sc->viscous_dt_coef;
}

double sl_setup_viscous_dt(const sl_model *m)
{
    /* with a rheology the limit is per particle, from its own viscosity (kernels/fluid.h) */
    if (m->visc != SL_VISC_LAMINAR || m->rheology || m->nu0 <= 0.0) return INFINITY;
    return m->viscous_dt_coef * m->h * m->h / m->nu0;
}

/* ---- size estimate and refusal, before any allocation ---- */

/* particles of a box's wall shell, slab by slab as add_box generates them */
static double box_points(const sl_piece *p, double dp, int dim)
{
    double total = 0.0, layers = p->layers;
    int top = dim - 1;
    for (int a = 0; a < dim; a++)
        for (int side = 0; side < 2; side++) {
            if (side == 1 && a == top && p->open_top) continue;
            double slab = 1.0;
            for (int b = 0; b < dim; b++) {
                double ni = lattice_points(p->hi[b] - p->lo[b], dp);
                double outer = ni + layers + (b == top && p->open_top ? 0.0 : layers);
                slab *= b == a ? layers : b < a ? ni : outer;
            }
            total += slab;
        }
    return total;
}

/* an upper bound of a pipe's particles: per x slice, rings of round(2 pi r / dp) particles and
 * the lattice cells whose centres lie in the disc (each cell inside radius R + dp / sqrt 2) */
static double pipe_points(const sl_piece *p, double dp)
{
    double ring = 0.0, nx = lattice_points(p->hi[0] - p->lo[0], dp);
    double rd = p->radius / dp + M_SQRT1_2;
    for (int k = 0; k < p->layers; k++)
        ring += floor(2.0 * M_PI * (p->radius + (k + 0.5) * dp) / dp + 0.5);
    return nx * (ring + (p->fill ? M_PI * rd * rd : 0.0));
}

static double channel_points(const sl_piece *p, double dp)
{
    double nx = lattice_points(p->hi[0] - p->lo[0], dp);
    double walls = 2.0 * nx * lattice_points(p->layers * dp, dp);
    return walls + (p->fill ? nx * lattice_points(p->hi[1] - p->lo[1], dp) : 0.0);
}

/* an obstacle: its block's lattice less the core deeper than `layers` from every face */
static double obstacle_points(const sl_piece *p, double dp, int dim)
{
    double block = 1.0, core = 1.0;
    for (int a = 0; a < dim; a++) {
        double n = lattice_points(p->hi[a] - p->lo[a], dp), inner = n - 2.0 * p->layers;
        block *= n;
        core *= inner > 0.0 ? inner : 0.0;
    }
    return block - core;
}

static double piece_points(const sl_scene *sc, const sl_piece *p)
{
    double n = 1.0;
    if (p->kind == SL_PIECE_BOX) return box_points(p, sc->dp, sc->dim);
    if (p->kind == SL_PIECE_PIPE) return pipe_points(p, sc->dp);
    if (p->kind == SL_PIECE_CHANNEL) return channel_points(p, sc->dp);
    if (p->kind == SL_PIECE_OBSTACLE) return obstacle_points(p, sc->dp, sc->dim);
    for (int a = 0; a < sc->dim; a++) n *= lattice_points(p->hi[a] - p->lo[a], sc->dp);
    return n;
}

double sl_setup_estimate(const sl_scene *sc)
{
    double n = 0.0;
    for (int k = 0; k < sc->n_pieces; k++) n += piece_points(sc, &sc->pieces[k]);
    return n;
}

/* the longest extent of a piece in units of dp (the generators count lattice points in long) */
static double piece_span(const sl_scene *sc, const sl_piece *p)
{
    double span = p->kind == SL_PIECE_PIPE ? 2.0 * (p->radius / sc->dp + p->layers) : 0.0;
    for (int a = 0; a < sc->dim && !isnan(span); a++) {
        double l = (p->hi[a] - p->lo[a]) / sc->dp;
        if (!(l <= span)) span = l; /* a NaN extent ends the loop as the span */
    }
    return span;
}

/* bytes per particle: the host arrays (every array of sl_particles counted at 8 B, an upper
 * bound that follows the struct) and one backend's buffers in working precision, as `sluice
 * check` lists them (sorted fields twice: their last-good copy; sort keys and scratch) */
static double bytes_per_particle(const sl_model *m)
{
    size_t arrays = (sizeof(sl_particles) - offsetof(sl_particles, x)) / sizeof(double *);
    double rs = m->float64 ? 8.0 : 4.0, b = 8.0 * (double)arrays;
    for (int f = 0; f < SL_F_COUNT; f++)
        if (sl_field_present(m, (sl_field)f)) b += rs * (f < SL_F_SORTED_COUNT ? 2.0 : 1.0);
    return b + 2.0 * 4 * 2 + 2.0 * 12 + rs + 4.0 + 12.0 +
           (double)sl_model_nlist_bytes_per_particle(m) +   /* the C backend's, the largest */
           (double)sl_model_vlist_bytes_per_particle(m);
}

static int refuse_scene(const sl_scene *sc, char *err, size_t errlen)
{
    if (sc->n_pieces < 0 || sc->n_pieces > SL_MAX_PIECES) {
        snprintf(err, errlen, "%s: geometry: %d pieces (limit %d)", sc->path, sc->n_pieces,
                 SL_MAX_PIECES);
        return -1;
    }
    if (sc->dp > 0.0 && isfinite(sc->dp) && sc->dim >= 2 && sc->dim <= 3 &&
        sc->h_over_dp >= 1.0 && sc->h_over_dp <= 3.0)
        return 0;
    snprintf(err, errlen, "%s: numerics.dp: needs a finite dp > 0, h_over_dp in [1, 3] and 2 or 3 "
             "dimensions (got dp %g, h_over_dp %g, dimensions %d)", sc->path, sc->dp,
             sc->h_over_dp, sc->dim);
    return -1;
}

/* why the generators cannot walk piece p, or NULL: they need a known kind, 1 to 8 wall
 * layers, max > min on every axis and a positive pipe radius */
static const char *piece_problem(const sl_scene *sc, const sl_piece *p)
{
    if ((unsigned)p->kind > SL_PIECE_OBSTACLE) return "unknown piece kind";
    if (p->kind != SL_PIECE_FLUID_BLOCK && (p->layers < 1 || p->layers > 8))
        return "layers must be 1 to 8";
    for (int a = 0; a < sc->dim; a++)
        if (!(p->hi[a] > p->lo[a])) return "max must be > min on every axis";
    if (p->kind == SL_PIECE_PIPE && !(p->radius > 0.0)) return "the radius must be > 0";
    return NULL;
}

/* a piece the generators can walk, at most 2^31-1 dp long along any axis */
static int refuse_piece(const sl_scene *sc, int k, char *err, size_t errlen)
{
    static const char *const kinds[] = {"box", "fluid_block", "channel", "pipe", "obstacle"};
    const sl_piece *p = &sc->pieces[k];
    const char *why = piece_problem(sc, p);
    if (why) {
        snprintf(err, errlen, "%s:%d: geometry[%d]: %s (kind %d, layers %d)", sc->path, p->line, k,
                 why, (int)p->kind, p->layers);
        return -1;
    }
    double span = piece_span(sc, p);
    if (span <= SL_SETUP_MAX_PARTICLES) return 0;
    snprintf(err, errlen, "%s:%d: geometry[%d].%s: spans ~%.3g numerics.dp = %g m along an axis "
             "(limit %.0f): shrink the piece or coarsen numerics.dp", sc->path, p->line, k,
             kinds[p->kind], span, sc->dp, SL_SETUP_MAX_PARTICLES);
    return -1;
}

/* the neighbour grid: cells of edge >= 2h (or h, cell_reach_for) over the domain, counted in
 * floating point */
static int refuse_cells(const sl_scene *sc, char *err, size_t errlen, double *cells)
{
    int reach = cell_reach_for(sc);
    *cells = grid_cells(sc, reach);
    if (*cells <= SL_SETUP_MAX_CELLS) return 0;
    snprintf(err, errlen, "%s: domain: the neighbour grid would have ~%.3g cells of %s = %g m "
             "(limit 1e9): shrink domain.min/max or coarsen numerics.dp", sc->path, *cells,
             reach == 2 ? "h" : "2h", 2.0 * sc->h_over_dp * sc->dp / reach);
    return -1;
}

static int refuse_count(const sl_scene *sc, double n, char *err, size_t errlen)
{
    if (n <= SL_SETUP_MAX_PARTICLES) return 0;
    snprintf(err, errlen, "%s: numerics.dp: the geometry pieces at dp = %g m would make ~%.3g "
             "particles (limit %.0f = 2^31-1: particle ids and kernel indices are 32-bit): coarsen "
             "numerics.dp or shrink the geometry", sc->path, sc->dp, n, SL_SETUP_MAX_PARTICLES);
    return -1;
}

static int refuse_memory(const sl_scene *sc, double n, double cells, double ram_bytes, char *err,
                         size_t errlen)
{
    sl_model m;
    derive_model(sc, &m);
    double per = bytes_per_particle(&m), need = n * per + 8.0 * cells;
    if (ram_bytes <= 0.0 || need <= ram_bytes) return 0;
    snprintf(err, errlen, "%s: numerics.dp: ~%.3g particles at dp = %g m need ~%.3g GiB (%.0f B "
             "per particle: host arrays and one backend's buffers) but this machine has %.3g GiB "
             "of physical memory: coarsen numerics.dp or shrink the geometry", sc->path, n, sc->dp,
             need / 1073741824.0, per, ram_bytes / 1073741824.0);
    return -1;
}

int sl_setup_check_size(const sl_scene *sc, double ram_bytes, double *count, char *err,
                        size_t errlen)
{
    double cells, n = 0.0;
    if (count) *count = 0.0;
    if (refuse_scene(sc, err, errlen)) return -1;
    for (int k = 0; k < sc->n_pieces; k++)
        if (refuse_piece(sc, k, err, errlen)) return -1;
    if (refuse_cells(sc, err, errlen, &cells)) return -1;
    n = sl_setup_estimate(sc);
    if (count) *count = n;
    return refuse_count(sc, n, err, errlen) || refuse_memory(sc, n, cells, ram_bytes, err, errlen)
           ? -1 : 0;
}

double sl_setup_physical_memory(void)
{
    long pages = sysconf(_SC_PHYS_PAGES), size = sysconf(_SC_PAGESIZE);
    return pages > 0 && size > 0 ? (double)pages * (double)size : 0.0;
}

/* every lattice point of [lo, hi] (spacing dp, offset dp/2) */
static int fill_lattice(sl_particles *pt, const double lo[3], const double hi[3], double dp,
                        int dim, int32_t kind)
{
    long n[3] = {1, 1, 1};
    for (int a = 0; a < dim; a++) n[a] = lattice_count(hi[a] - lo[a], dp);
    for (long k = 0; k < n[2]; k++)
        for (long j = 0; j < n[1]; j++)
            for (long i = 0; i < n[0]; i++) {
                double r[3] = {lo[0] + (i + 0.5) * dp, lo[1] + (j + 0.5) * dp,
                               dim == 3 ? lo[2] + (k + 0.5) * dp : 0.0};
                if (sl_particles_push(pt, r, 0.0, kind) != 0) return -1;
            }
    return 0;
}

/* lattice coordinates of a box along one axis: the interior points from the lower face, and
 * the wall layers outward from each face, so that every wall keeps its layers whether or not
 * the extent is a multiple of dp; v holds lattice_count(hi - lo) + 2 layers entries */
typedef struct { double *v; long n; } coord_list;

static void axis_coords(coord_list *c, double lo, double hi, double dp, int layers, int low_layers,
                        int interior, int high_layers)
{
    long ni = lattice_count(hi - lo, dp);
    c->n = 0;
    for (int k = layers - 1; low_layers && k >= 0; k--) c->v[c->n++] = lo - (k + 0.5) * dp;
    for (long i = 0; interior && i < ni; i++) c->v[c->n++] = lo + (i + 0.5) * dp;
    for (int k = 0; high_layers && k < layers; k++) c->v[c->n++] = hi + (k + 0.5) * dp;
}

/* ghost offset of the last particle pushed, a wall of box p: to its mirror image through the
 * nearest point of the inner box (a face, an edge or a corner) */
static void box_ghost(sl_particles *pt, const sl_piece *p, int dim)
{
    size_t i = pt->n - 1;
    double r[3] = {pt->x[i], pt->y[i], pt->z[i]}, o[3] = {0, 0, 0};
    for (int a = 0; a < dim; a++) {
        double c = r[a] < p->lo[a] ? p->lo[a] : r[a] > p->hi[a] ? p->hi[a] : r[a];
        o[a] = 2.0 * (c - r[a]);
    }
    pt->gox[i] = o[0];
    pt->goy[i] = o[1];
    pt->goz[i] = o[2];
}

/* push the points of one slab: the product of the coordinate lists of its axes */
static int push_slab(sl_particles *pt, const sl_piece *p, const coord_list c[3], int dim)
{
    long nz = dim == 3 ? c[2].n : 1;
    for (long k = 0; k < nz; k++)
        for (long j = 0; j < c[1].n; j++)
            for (long i = 0; i < c[0].n; i++) {
                double r[3] = {c[0].v[i], c[1].v[j], dim == 3 ? c[2].v[k] : 0.0};
                if (sl_particles_push(pt, r, 0.0, SL_KIND_BOUNDARY) != 0) return -1;
                box_ghost(pt, p, dim);
            }
    return 0;
}

/* The wall shell is split into slabs without overlap: a point belongs to the slab of the first
 * axis along which it lies outside the interior. Slab (a, side): the layers of that side along
 * a, interior points along earlier axes, interior and both layer sets along later axes. */
static int add_box(sl_particles *pt, const sl_piece *p, double dp, int dim)
{
    coord_list c[3] = {{NULL, 0}, {NULL, 0}, {NULL, 0}};
    int top = dim - 1, rc = 0;
    for (int b = 0; b < dim && rc == 0; b++) {
        size_t cap = (size_t)(lattice_count(p->hi[b] - p->lo[b], dp) + 2 * p->layers);
        c[b].v = malloc(cap * sizeof(double));
        rc = c[b].v ? 0 : -1;
    }
    for (int a = 0; a < dim && rc == 0; a++)
        for (int side = 0; side < 2 && rc == 0; side++) {
            if (side == 1 && a == top && p->open_top) continue;
            for (int b = 0; b < dim; b++) {
                int lowl = 0, inner = 1, highl = 0;
                if (b == a) { inner = 0; lowl = side == 0; highl = side == 1; }
                else if (b > a) { lowl = 1; highl = !(b == top && p->open_top); }
                axis_coords(&c[b], p->lo[b], p->hi[b], dp, p->layers, lowl, inner, highl);
            }
            rc = push_slab(pt, p, c, dim);
        }
    for (int b = 0; b < 3; b++) free(c[b].v);
    return rc;
}

/* ghost offsets of particles first..n-1 of a plane wall whose interface is y = face */
static void plane_ghosts(sl_particles *pt, size_t first, double face)
{
    for (size_t i = first; i < pt->n; i++) pt->goy[i] = 2.0 * (face - pt->y[i]);
}

static int add_channel(sl_particles *pt, const sl_piece *p, double dp)
{
    double lo[3] = {p->lo[0], p->lo[1] - p->layers * dp, 0};
    double hi[3] = {p->hi[0], p->lo[1], 0};
    size_t first = pt->n;
    if (fill_lattice(pt, lo, hi, dp, 2, SL_KIND_BOUNDARY) != 0) return -1;
    plane_ghosts(pt, first, p->lo[1]);
    lo[1] = p->hi[1];
    hi[1] = p->hi[1] + p->layers * dp;
    first = pt->n;
    if (fill_lattice(pt, lo, hi, dp, 2, SL_KIND_BOUNDARY) != 0) return -1;
    plane_ghosts(pt, first, p->hi[1]);
    if (!p->fill) return 0;
    lo[1] = p->lo[1];
    hi[1] = p->hi[1];
    return fill_lattice(pt, lo, hi, dp, 2, SL_KIND_FLUID);
}

/* A pipe along x through (centre[1], centre[2]): in every lattice slice x = lo + (i + 1/2) dp,
 * `layers` rings of wall particles at radii R + (k + 1/2) dp with round(2 pi r / dp) particles
 * each (odd rings turned by half a spacing), so that the interface lies at R exactly; fluid on the
 * square lattice of the cross-section centred on the axis, where r < R: the lattice cells whose
 * centres lie in the disc, whose area matches pi R^2 to O(dp/R)^(3/2) (a stricter cut, r < R - dp/4,
 * left 4.5% of the area empty at 20 particles across). */
static int add_pipe(sl_particles *pt, const sl_piece *p, double dp)
{
    const double R = p->radius, cy = p->centre[1], cz = p->centre[2];
    long nx = lattice_count(p->hi[0] - p->lo[0], dp);
    long half = (long)ceil(R / dp);
    for (long i = 0; i < nx; i++) {
        double x = p->lo[0] + (i + 0.5) * dp;
        for (int k = 0; k < p->layers; k++) {
            double rk = R + (k + 0.5) * dp;
            long nk = lround(2.0 * M_PI * rk / dp);
            for (long j = 0; j < nk; j++) {
                double th = 2.0 * M_PI * (j + 0.5 * (k & 1)) / nk;
                double r[3] = {x, cy + rk * cos(th), cz + rk * sin(th)};
                if (sl_particles_push(pt, r, 0.0, SL_KIND_BOUNDARY) != 0) return -1;
                size_t b = pt->n - 1;
                pt->goy[b] = -2.0 * (rk - R) * cos(th);
                pt->goz[b] = -2.0 * (rk - R) * sin(th);
            }
        }
        if (!p->fill) continue;
        for (long a = -half; a < half; a++)
            for (long c = -half; c < half; c++) {
                double dy = (a + 0.5) * dp, dz = (c + 0.5) * dp;
                if (sqrt(dy * dy + dz * dz) >= R) continue;
                double r[3] = {x, cy + dy, cz + dz};
                if (sl_particles_push(pt, r, 0.0, SL_KIND_FLUID) != 0) return -1;
            }
    }
    return 0;
}

/* ghost offset of the last particle pushed, a wall of obstacle p: to its mirror image through the
 * nearest face of the block, outward into the fluid; a particle as near to two or three faces
 * (an edge or a corner of the shell) is mirrored through the edge or corner point */
static void obstacle_ghost(sl_particles *pt, const sl_piece *p, double dp, int dim)
{
    size_t i = pt->n - 1;
    double r[3] = {pt->x[i], pt->y[i], pt->z[i]}, face[3], depth[3], o[3] = {0, 0, 0};
    double nearest = INFINITY;
    for (int a = 0; a < dim; a++) {
        int low = r[a] - p->lo[a] <= p->hi[a] - r[a];
        face[a] = low ? p->lo[a] : p->hi[a];
        depth[a] = fabs(r[a] - face[a]);
        if (depth[a] < nearest) nearest = depth[a];
    }
    for (int a = 0; a < dim; a++)
        if (depth[a] < nearest + 1e-6 * dp) o[a] = 2.0 * (face[a] - r[a]);
    pt->gox[i] = o[0];
    pt->goy[i] = o[1];
    pt->goz[i] = o[2];
}

/* is lattice index i of n within `layers` of either end? */
static int in_shell(long i, long n, int layers)
{
    return i < layers || n - 1 - i < layers;
}

/* An obstacle: the lattice points of its block within `layers` of a face, as walls. */
static int add_obstacle(sl_particles *pt, const sl_piece *p, double dp, int dim)
{
    long n[3] = {1, 1, 1};
    for (int a = 0; a < dim; a++) n[a] = lattice_count(p->hi[a] - p->lo[a], dp);
    for (long k = 0; k < n[2]; k++)
        for (long j = 0; j < n[1]; j++)
            for (long i = 0; i < n[0]; i++) {
                int shell = in_shell(i, n[0], p->layers) || in_shell(j, n[1], p->layers) ||
                            (dim == 3 && in_shell(k, n[2], p->layers));
                if (!shell) continue;
                double r[3] = {p->lo[0] + (i + 0.5) * dp, p->lo[1] + (j + 0.5) * dp,
                               dim == 3 ? p->lo[2] + (k + 0.5) * dp : 0.0};
                if (sl_particles_push(pt, r, 0.0, SL_KIND_BOUNDARY) != 0) return -1;
                obstacle_ghost(pt, p, dp, dim);
            }
    return 0;
}

/* a region filled with fluid and the particles it generated */
typedef struct fluid_region { double lo[3], hi[3]; size_t first, last; } fluid_region;

static double dot_up(const double up[3], double x, double y, double z)
{
    return x * up[0] + y * up[1] + z * up[2];
}

/* highest level (along -g) of a region's corners: its free surface */
static double region_top(const fluid_region *r, const double up[3], int dim)
{
    double top = -INFINITY;
    for (int c = 0; c < (1 << dim); c++) {
        double v[3] = {0, 0, 0};
        for (int a = 0; a < dim; a++) v[a] = (c >> a) & 1 ? r->hi[a] : r->lo[a];
        double l = dot_up(up, v[0], v[1], v[2]);
        if (l > top) top = l;
    }
    return top;
}

/* is the point under (or beside, within the support) the region, looking along gravity? */
static int under_region(const fluid_region *r, const double up[3], const double x[3], int dim,
                        double reach)
{
    for (int a = 0; a < dim; a++)
        if (fabs(up[a]) < 0.5 && (x[a] < r->lo[a] - reach || x[a] > r->hi[a] + reach)) return 0;
    return 1;
}

/* Hydrostatic Tait density: fluid below the surface of its own region, walls below the highest
 * region above them (within 2h sideways); dry walls stay at rho0. Horizontal means the axes
 * across gravity, exact when gravity lies along an axis. */
static void hydrostatic_density(const sl_model *m, sl_particles *pt, const fluid_region *reg,
                                int nreg)
{
    double g = sqrt(m->gravity[0] * m->gravity[0] + m->gravity[1] * m->gravity[1] +
                    m->gravity[2] * m->gravity[2]);
    for (size_t i = 0; i < pt->n; i++) pt->rho[i] = m->rho0;
    if (g == 0.0) return;
    double up[3] = {-m->gravity[0] / g, -m->gravity[1] / g, -m->gravity[2] / g};
    for (size_t i = 0; i < pt->n; i++) {
        double x[3] = {pt->x[i], pt->y[i], pt->z[i]}, surface = -INFINITY;
        for (int k = 0; k < nreg; k++) {
            int mine = i >= reg[k].first && i < reg[k].last;
            if (pt->kind[i] == SL_KIND_FLUID ? !mine : !under_region(&reg[k], up, x, m->dim, m->support))
                continue;
            double top = region_top(&reg[k], up, m->dim);
            if (top > surface) surface = top;
        }
        double depth = surface - dot_up(up, x[0], x[1], x[2]);
        if (depth > 0.0) pt->rho[i] = m->rho0 * pow(1.0 + m->rho0 * g * depth / m->tait_b, 1.0 / 7.0);
    }
}

static int check_periodic_cells(const sl_scene *sc, const sl_model *m, char *err, size_t errlen)
{
    for (int a = 0; a < sc->dim; a++)
        if (m->periodic[a] && m->ncell[a] < 2 * m->cell_reach + 1) {
            snprintf(err, errlen, "%s: domain: periodic axis %c holds %d cells of %s%s, needs %d",
                     sc->path, "xyz"[a], m->ncell[a], m->cell_reach == 2 ? "h" : "2h",
                     m->verlet_list ? " (and the Verlet skin)" : "", 2 * m->cell_reach + 1);
            return -1;
        }
    return 0;
}


/* `initial_flow: steady`: the fluid of a filled channel or pipe starts with the steady profile
 * the driving force gives (src/analytic.c: Newtonian closed form, or the exact profile of the
 * regularised HBP model the solver runs), u along x as a function of the distance from the
 * centreline or axis; everything else starts at rest */
static int initial_flow(const sl_scene *sc, sl_particles *pt, char *err, size_t errlen)
{
    int any = 0;
    for (int k = 0; k < sc->n_pieces; k++) any |= sc->pieces[k].initial_steady;
    if (!any) return 0;
    sl_flow_ref f;
    if (sl_flow_ref_from_scene(sc, &f, err, errlen) != 0) return -1;
    f.kind = SL_REF_NEWTONIAN;
    for (size_t i = 0; i < pt->n; i++) {
        if (pt->kind[i] != SL_KIND_FLUID) continue;
        double s = f.geometry == SL_FLOW_CHANNEL
                       ? fabs(pt->y[i] - f.centre[1])
                       : hypot(pt->y[i] - f.centre[1], pt->z[i] - f.centre[2]);
        if (s > f.half_width) continue;
        pt->vx[i] = sc->rheology.on ? sl_flow_hbp_velocity(&f, s) : sl_flow_ref_velocity(&f, s);
    }
    return 0;
}

int sl_setup_build(const sl_scene *sc, sl_model *m, sl_particles *pt, char *err, size_t errlen)
{
    fluid_region reg[SL_MAX_PIECES];
    int nreg = 0;
    double estimate;
    memset(pt, 0, sizeof(*pt));
    if (sl_setup_check_size(sc, sl_setup_physical_memory(), &estimate, err, errlen) != 0) return -1;
    derive_model(sc, m);
    if (check_periodic_cells(sc, m, err, errlen) != 0) return -1;
    /* the estimate is an upper bound: the arrays are allocated once */
    if (sl_particles_init(pt, sc->dim, (size_t)estimate + 1) != 0) goto oom;
    for (int k = 0; k < sc->n_pieces; k++) {
        const sl_piece *p = &sc->pieces[k];
        size_t first = pt->n;
        int rc = 0;
        if (p->kind == SL_PIECE_BOX) rc = add_box(pt, p, sc->dp, sc->dim);
        else if (p->kind == SL_PIECE_FLUID_BLOCK)
            rc = fill_lattice(pt, p->lo, p->hi, sc->dp, sc->dim, SL_KIND_FLUID);
        else if (p->kind == SL_PIECE_PIPE) rc = add_pipe(pt, p, sc->dp);
        else if (p->kind == SL_PIECE_OBSTACLE) rc = add_obstacle(pt, p, sc->dp, sc->dim);
        else rc = add_channel(pt, p, sc->dp);
        if (rc != 0) goto oom;
        int filled = (p->kind == SL_PIECE_CHANNEL || p->kind == SL_PIECE_PIPE) && p->fill;
        if (p->kind == SL_PIECE_FLUID_BLOCK || filled) {
            fluid_region *r = &reg[nreg++];
            memcpy(r->lo, p->lo, sizeof(r->lo));
            memcpy(r->hi, p->hi, sizeof(r->hi));
            if (p->kind == SL_PIECE_PIPE)
                for (int a = 1; a < 3; a++) {
                    r->lo[a] = p->centre[a] - p->radius;
                    r->hi[a] = p->centre[a] + p->radius;
                }
            r->first = first;
            r->last = pt->n;
        }
    }
    if (pt->n == 0 || pt->n > 0x7fffffffu) {
        snprintf(err, errlen, "%s: geometry: the scene generates %zu particles", sc->path, pt->n);
        sl_particles_free(pt);
        return -1;
    }
    hydrostatic_density(m, pt, reg, nreg);
    if (initial_flow(sc, pt, err, errlen) != 0) {
        sl_particles_free(pt);
        return -1;
    }
    m->n = pt->n;
    return 0;
oom:
    snprintf(err, errlen, "%s: geometry: out of memory generating ~%.3g particles", sc->path,
             estimate);
    sl_particles_free(pt);
    return -1;
}
