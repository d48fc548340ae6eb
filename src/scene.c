/* scene.c: loads a YAML scene file (libyaml document API) into sl_scene and validates it
 * (include/sluice/scene.h, DESIGN.md 6; every key is described in docs/scene.md).
 * Flow: load the document -> apply "section.key=value" overrides (any depth, e.g.
 * "fluid.rheology.flow_index=0.6") to the tree -> read every
 * section with type and range checks -> checks that need arithmetic (axes, pieces, count).
 * Every error is one line "path:line: dotted.key: what is wrong"; line 0 means the value
 * came from an override. */
#include "sluice/scene.h"
#include "params.h"

#include <yaml.h>
#include <errno.h>
#include <float.h>
#include <limits.h>
#include <math.h>
#include <stdarg.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#define OVR_LINE SIZE_MAX          /* start_mark.line of nodes made by an override */
#define MAX_PARTICLES 2147483647.0 /* 2^31-1: particle ids are uint32, kernel indices int */
#define MAX_CELLS 1e9              /* cells of the neighbour grid (src/setup.c) */
#define MAX_SNAPSHOTS 1e6          /* run.end_time / run.output_interval */
#define MAX_SCENE_BYTES (1 << 20)  /* a scene file is a few KiB */
#define MAX_DEPTH 16               /* nesting of lists and mappings (a scene needs 5) */
#define AXES "xyz"
#define PI 3.14159265358979323846

/* ---- schema: allowed keys per mapping ---- */
static const char *const K_TOP[] = {"name", "dimensions", "domain", "fluid", "forces",
                                    "numerics", "run", "backend", "analysis", "geometry", "solids",
                                    "contacts", NULL};
static const char *const K_DOMAIN[] = {"min", "max", "periodic", NULL};
static const char *const K_FLUID[] = {"density", "viscosity", "sound_speed", "rheology", NULL};
static const char *const K_RHEOLOGY[] = {"consistency", "flow_index", "yield_stress",
                                         "papanastasiou", "max_viscosity", NULL};
static const char *const K_FORCES[] = {"gravity", "body_force", "reduced_gravity", "mean_velocity",
                                       "mean_velocity_time", NULL};
static const char *const K_NUMERICS[] = {"dp", "h_over_dp", "kernel", "viscosity", "alpha",
                                         "density_diffusion", "cfl", "viscous_dt_coef",
                                         "integrator", "verlet_steps", "precision", "walls",
                                         "kernel_correction", "cell_size", "neighbour_list",
                                         "list_skin_over_h", "shifting", "shifting_free_surface",
                                         NULL};
static const char *const K_RUN[] = {"end_time", "output_interval", "density_tolerance",
                                    "body_interval", NULL};
static const char *const K_BACKEND[] = {"type", "platform", "device", NULL};
static const char *const K_ANALYSIS[] = {"reference", "average_from", "bins", NULL};
static const char *const K_PIECES[] = {"box", "fluid_block", "channel", "pipe", "obstacle",
                                       NULL};
static const char *const K_BOX[] = {"min", "max", "layers", "open_top", NULL};
static const char *const K_BLOCK[] = {"min", "max", NULL};
static const char *const K_CHANNEL[] = {"y_min", "y_max", "layers", "fill", "initial_flow", NULL};
static const char *const K_PIPE[] = {"centre", "diameter", "layers", "fill", "initial_flow", NULL};
static const char *const N_INITIAL_FLOW[] = {"rest", "steady", NULL};
static const int V_INITIAL_FLOW[] = {0, 1};
static const char *const K_OBSTACLE[] = {"min", "max", "layers", NULL};
static const char *const K_SOLID[] = {"shape", "centre", "diameter", "semi_axes", "angle",
                                      "axis", "file", "density", "velocity", "angular_velocity",
                                      "motion", "young_modulus", "poisson_ratio", "restitution",
                                      "friction", "count", "volume_fraction", "region", "seed",
                                      NULL};
static const char *const K_REGION[] = {"min", "max", NULL};
static const char *const K_CONTACTS[] = {"model", "stiffness", "solids", "walls", NULL};
/* the keys of sl_material, in its order (bit k of a mask: K_MATERIAL[k] was given) */
static const char *const K_MATERIAL[] = {"young_modulus", "poisson_ratio", "restitution",
                                         "friction", NULL};
static const char *const N_CONTACT[] = {"hertz", "linear", NULL};
static const int V_CONTACT[] = {SL_CONTACT_HERTZ, SL_CONTACT_LINEAR};
static const char *const N_SHAPE[] = {"circle", "sphere", "ellipse", "ellipsoid", "cluster", NULL};
static const int V_SHAPE[] = {SL_SHAPE_CIRCLE, SL_SHAPE_SPHERE, SL_SHAPE_ELLIPSE,
                              SL_SHAPE_ELLIPSOID, SL_SHAPE_CLUSTER};
static const char *const N_MOTION[] = {"free", "fixed", "prescribed", NULL};
static const int V_MOTION[] = {SL_MOTION_FREE, SL_MOTION_FIXED, SL_MOTION_PRESCRIBED};
/* keys of each piece kind, in the order of K_PIECES (and of sl_piece_kind) */
static const char *const *const K_PIECE_KEYS[] = {K_BOX, K_BLOCK, K_CHANNEL, K_PIPE, K_OBSTACLE};

/* mappings an override may reach, by dotted path (the top level is K_TOP) */
typedef struct section_keys { const char *name; const char *const *keys; } section_keys;
static const section_keys SECTIONS[] = {
    {"domain", K_DOMAIN}, {"fluid", K_FLUID}, {"fluid.rheology", K_RHEOLOGY},
    {"forces", K_FORCES}, {"numerics", K_NUMERICS}, {"run", K_RUN}, {"backend", K_BACKEND},
    {"analysis", K_ANALYSIS}, {"contacts", K_CONTACTS}, {"contacts.solids", K_MATERIAL},
    {"contacts.walls", K_MATERIAL}, {NULL, NULL}};

static const char *const N_CELLS[] = {"auto", "2h", "h", NULL};
static const int V_CELLS[] = {0, 1, 2};   /* sl_scene.cell_reach */
static const char *const N_NLIST[] = {"cells", "verlet", NULL};
static const int V_NLIST[] = {0, 1};      /* sl_scene.verlet_list */
static const char *const N_KERNEL[] = {"wendland", "cubic_spline", NULL};
static const int V_KERNEL[] = {SL_KERNEL_WENDLAND, SL_KERNEL_CUBIC};
static const char *const N_VISC[] = {"artificial", "laminar", NULL};
static const int V_VISC[] = {SL_VISC_ARTIFICIAL, SL_VISC_LAMINAR};
static const char *const N_INTEG[] = {"symplectic", "verlet", NULL};
static const int V_INTEG[] = {SL_INTEG_SYMPLECTIC, SL_INTEG_VERLET};
static const char *const N_PREC[] = {"float32", "float64", NULL};
static const int V_PREC[] = {0, 1};
static const char *const N_WALLS[] = {"dbc", "mdbc", NULL};
/* numerics.kernel_correction: true is the default form */
static const char *const N_KCORR[] = {"true", "false", "pair", "particle", NULL};
static const int V_KCORR[] = {SL_KC_PARTICLE, SL_KC_NONE, SL_KC_PAIR, SL_KC_PARTICLE};
static const int V_WALLS[] = {SL_WALL_DBC, SL_WALL_MDBC};
static const char *const N_BACKEND[] = {"default", "c", "opencl", "cuda", NULL};
static const int V_BACKEND[] = {SL_BACKEND_DEFAULT, SL_BACKEND_C, SL_BACKEND_OPENCL, SL_BACKEND_CUDA};
static const char *const N_REF[] = {"none", "newtonian", "power_law", "bingham",
                                    "herschel_bulkley", NULL};
static const int V_REF[] = {SL_REF_NONE, SL_REF_NEWTONIAN, SL_REF_POWER_LAW, SL_REF_BINGHAM,
                            SL_REF_HERSCHEL_BULKLEY};

/* ---- context, sections, fields ---- */
typedef struct ctx {
    const char *path;
    const unsigned char *text;     /* sl_scene_load_text: the document; NULL: read path */
    size_t text_len;
    yaml_document_t *doc;
    char *err;
    size_t errlen;
    int dim;
} ctx;

typedef struct sect {              /* a mapping being read; map NULL when absent */
    const yaml_node_t *map;
    int line;                      /* line of its key (for "missing" messages) */
    char name[64];                 /* dotted prefix, "" for the top level */
} sect;

typedef struct field {             /* one key of a sect; node NULL when absent */
    const yaml_node_t *node;
    int line;
    char key[96];
} field;

typedef struct rng { double lo, hi; int lo_strict, hi_strict; } rng;

static rng range(double lo, int lo_strict, double hi, int hi_strict)
{
    rng r;
    r.lo = lo; r.hi = hi; r.lo_strict = lo_strict; r.hi_strict = hi_strict;
    return r;
}
#define ANY range(-HUGE_VAL, 0, HUGE_VAL, 0)
#define GT(x) range((x), 1, HUGE_VAL, 0)
#define GE(x) range((x), 0, HUGE_VAL, 0)

/* ---- errors ---- */
#if defined(__GNUC__)
#define PRINTF_LIKE(f, a) __attribute__((format(printf, f, a)))
#else
#define PRINTF_LIKE(f, a)
#endif

/* Every message is one line: control characters that came from the input (a quoted key
 * "a\nb", an override or a path holding a newline) are shown as '?'. */
static void one_line(char *s)
{
    for (; *s; s++)
        if ((unsigned char)*s < 0x20 || *s == 0x7f) *s = '?';
}

static int vfail(const ctx *c, const char *prefix, const char *fmt, va_list ap)
{
    if (!c->err || c->errlen == 0) return -1;
    int k = snprintf(c->err, c->errlen, "%s", prefix);
    if (k >= 0 && (size_t)k < c->errlen) vsnprintf(c->err + k, c->errlen - (size_t)k, fmt, ap);
    one_line(c->err);
    return -1;
}

static int fail(const ctx *c, int line, const char *key, const char *fmt, ...) PRINTF_LIKE(4, 5);
static int fail(const ctx *c, int line, const char *key, const char *fmt, ...)
{
    char prefix[1400];
    va_list ap;
    snprintf(prefix, sizeof prefix, "%s:%d: %s: ", c->path, line, key);
    va_start(ap, fmt);
    vfail(c, prefix, fmt, ap);
    va_end(ap);
    return -1;
}

static int fail_ovr(const ctx *c, const char *text, const char *fmt, ...) PRINTF_LIKE(3, 4);
static int fail_ovr(const ctx *c, const char *text, const char *fmt, ...)
{
    char prefix[600];
    va_list ap;
    snprintf(prefix, sizeof prefix, "override '%.500s': ", text);
    va_start(ap, fmt);
    vfail(c, prefix, fmt, ap);
    va_end(ap);
    return -1;
}

/* ---- node helpers ---- */
static yaml_node_t *node_at(const ctx *c, int i) { return yaml_document_get_node(c->doc, i); }

static const char *text_of(const yaml_node_t *n) { return (const char *)n->data.scalar.value; }

static int line_of(const yaml_node_t *n)
{
    return n->start_mark.line == OVR_LINE ? 0 : (int)n->start_mark.line + 1;
}

static int is_plain(const yaml_node_t *n)
{
    return n->type == YAML_SCALAR_NODE && n->data.scalar.style == YAML_PLAIN_SCALAR_STYLE;
}

/* A short description of a value for "(got ...)". */
static const char *describe(const yaml_node_t *n, char *buf, size_t len)
{
    if (n->type == YAML_MAPPING_NODE) return "a mapping";
    if (n->type == YAML_SEQUENCE_NODE) return "a list";
    if (is_plain(n) && text_of(n)[0] == '\0') return "nothing";
    snprintf(buf, len, is_plain(n) ? "'%.60s'" : "the string \"%.60s\"", text_of(n));
    return buf;
}

static int in_list(const char *const *list, const char *s)
{
    for (int i = 0; list[i]; i++)
        if (strcmp(list[i], s) == 0) return i;
    return -1;
}

static void join_list(const char *const *list, char *buf, size_t len)
{
    size_t k = 0;
    buf[0] = '\0';
    for (int i = 0; list[i] && k < len; i++)
        k += (size_t)snprintf(buf + k, len - k, "%s%s", i ? ", " : "", list[i]);
}

static void join_key(char *buf, size_t len, const char *prefix, const char *key)
{
    if (snprintf(buf, len, prefix[0] ? "%s.%s" : "%s%s", prefix, key) >= (int)len)
        buf[len - 1] = '\0'; /* truncated; names are short in practice */
}

static yaml_node_pair_t *find_pair(const ctx *c, const yaml_node_t *map, const char *key)
{
    for (yaml_node_pair_t *p = map->data.mapping.pairs.start; p < map->data.mapping.pairs.top; p++) {
        const yaml_node_t *k = node_at(c, p->key);
        if (k && k->type == YAML_SCALAR_NODE && strcmp(text_of(k), key) == 0) return p;
    }
    return NULL;
}

static const char *const *keys_of_section(const char *name)
{
    for (int i = 0; SECTIONS[i].name; i++)
        if (strcmp(SECTIONS[i].name, name) == 0) return SECTIONS[i].keys;
    return NULL;
}

/* ---- loading ---- */
static int syntax_error(const ctx *c, const yaml_parser_t *p)
{
    char ctxt[200] = "";
    if (p->context)
        snprintf(ctxt, sizeof ctxt, " (%s at line %d)", p->context, (int)p->context_mark.line + 1);
    if (!c->err || c->errlen == 0) return -1;
    snprintf(c->err, c->errlen, "%s:%d: %s%s", c->path, (int)p->problem_mark.line + 1,
             p->problem ? p->problem : "YAML error", ctxt);
    one_line(c->err);
    return -1;
}

/* After the first document: a second one in the same file is an error. */
static int check_single_document(const ctx *c, yaml_parser_t *p)
{
    yaml_document_t extra;
    if (!yaml_parser_load(p, &extra)) return syntax_error(c, p);
    const yaml_node_t *root = yaml_document_get_root_node(&extra);
    int line = root ? line_of(root) : 0;
    yaml_document_delete(&extra);
    if (root) return fail(c, line, "(top level)", "only one YAML document per scene file");
    return 0;
}

/* "path: what": an error about the file as a whole */
static int fail_file(const ctx *c, const char *fmt, ...) PRINTF_LIKE(2, 3);
static int fail_file(const ctx *c, const char *fmt, ...)
{
    char prefix[1100];
    va_list ap;
    snprintf(prefix, sizeof prefix, "%s: ", c->path);
    va_start(ap, fmt);
    vfail(c, prefix, fmt, ap);
    va_end(ap);
    return -1;
}

/* libyaml's scanner takes time quadratic in the nesting depth (200000 '[' take minutes): the
 * event stream is checked for depth before the document is built (a scene nests 5 deep). */
static int check_depth(const ctx *c, const unsigned char *text, size_t len)
{
    yaml_parser_t p;
    yaml_event_t e;
    int depth = 0, rc = 0, done = 0;
    if (!yaml_parser_initialize(&p)) return fail(c, 0, "(top level)", "out of memory");
    yaml_parser_set_input_string(&p, text, len);
    while (!done && rc == 0) {
        if (!yaml_parser_parse(&p, &e)) {
            rc = syntax_error(c, &p);
            break;
        }
        if (e.type == YAML_SEQUENCE_START_EVENT || e.type == YAML_MAPPING_START_EVENT) depth++;
        if (e.type == YAML_SEQUENCE_END_EVENT || e.type == YAML_MAPPING_END_EVENT) depth--;
        if (depth > MAX_DEPTH)
            rc = fail(c, (int)e.start_mark.line + 1, "(top level)", "lists and mappings nested "
                      "more than %d deep (a scene needs 5)", MAX_DEPTH);
        done = e.type == YAML_STREAM_END_EVENT;
        yaml_event_delete(&e);
    }
    yaml_parser_delete(&p);
    return rc;
}

/* Parses the document from the len bytes at text. */
static int parse_doc(const ctx *c, const unsigned char *text, size_t len)
{
    yaml_parser_t p;
    if (len > MAX_SCENE_BYTES)
        return fail_file(c, "too large: more than %d bytes (a scene is a few KiB)", MAX_SCENE_BYTES);
    if (check_depth(c, text, len)) return -1;
    if (!yaml_parser_initialize(&p)) return fail(c, 0, "(top level)", "out of memory");
    yaml_parser_set_input_string(&p, text, len);
    int rc = yaml_parser_load(&p, c->doc) ? 0 : syntax_error(c, &p);
    if (rc == 0 && yaml_document_get_root_node(c->doc) && check_single_document(c, &p) != 0) {
        yaml_document_delete(c->doc);
        rc = -1;
    }
    yaml_parser_delete(&p);
    return rc;
}

/* the file c->path (read whole, up to one byte past the limit), or c->text when it is set */
static int parse_source(const ctx *c)
{
    if (c->text) return parse_doc(c, c->text, c->text_len);
    FILE *f = fopen(c->path, "rb");
    if (!f) return fail_file(c, "cannot open: %s", strerror(errno));
    unsigned char *buf = malloc(MAX_SCENE_BYTES + 1);
    size_t n = buf ? fread(buf, 1, MAX_SCENE_BYTES + 1, f) : 0;
    int bad = ferror(f), rc;
    fclose(f);
    if (!buf) rc = fail_file(c, "out of memory");
    else if (bad) rc = fail_file(c, "cannot read: %s", strerror(errno));
    else rc = parse_doc(c, buf, n);
    free(buf);
    return rc;
}

/* Loads c->doc; on success the root is a mapping and the caller must delete the document. */
static int load_doc(const ctx *c)
{
    if (parse_source(c)) return -1;
    const yaml_node_t *root = yaml_document_get_root_node(c->doc);
    if (root && root->type == YAML_MAPPING_NODE) return 0;
    if (!root) fail(c, 1, "(top level)", "the scene file is empty");
    else fail(c, line_of(root), "(top level)", "a scene must be a mapping of sections (got %s)",
              root->type == YAML_SEQUENCE_NODE ? "a list" : "a single value");
    yaml_document_delete(c->doc);
    return -1;
}

/* ---- overrides ---- */
static void trim_copy(char *dst, const char *s, size_t n)
{
    while (n > 0 && (*s == ' ' || *s == '\t')) { s++; n--; }
    while (n > 0 && (s[n - 1] == ' ' || s[n - 1] == '\t')) n--;
    memcpy(dst, s, n);
    dst[n] = '\0';
}

/* "a.b.key=val": the dotted path split at the dots, at most OVR_DEPTH names */
#define OVR_DEPTH 4
typedef struct ovr_path { int n; char seg[OVR_DEPTH][64]; } ovr_path;

/* "sec.key=val", "sec.sub.key=val" or "key=val" -> parts; NULL, or why it is malformed. */
static const char *split_override(const char *t, ovr_path *path, char *val)
{
    const char *eq = strchr(t, '=');
    if (!eq) return "expected section.key=value (e.g. numerics.dp=0.02)";
    if (strlen(eq + 1) >= 512) return "the value is longer than 511 characters";
    path->n = 0;
    for (const char *s = t;;) {
        const char *dot = memchr(s, '.', (size_t)(eq - s));
        const char *stop = dot ? dot : eq;
        if (path->n == OVR_DEPTH) return "a path has at most 4 names (section.sub.key)";
        if (stop - s >= 64) return "a name in the path is longer than 63 characters";
        trim_copy(path->seg[path->n], s, (size_t)(stop - s));
        if (path->seg[path->n++][0] == '\0')
            return "empty name in the path (expected section.key=value, e.g. numerics.dp=0.02)";
        if (!dot) break;
        s = dot + 1;
    }
    trim_copy(val, eq + 1, strlen(eq + 1));
    return NULL;
}

/* the first n names of the path joined by dots */
static void path_prefix(const ovr_path *p, int n, char *buf, size_t len)
{
    size_t k = 0;
    buf[0] = '\0';
    for (int i = 0; i < n && k < len; i++)
        k += (size_t)snprintf(buf + k, len - k, "%s%s", i ? "." : "", p->seg[i]);
}

static int check_top_override(const ctx *c, const char *text, const char *key)
{
    char list[256];
    if (strcmp(key, "name") == 0 || strcmp(key, "dimensions") == 0) return 0;
    if (strcmp(key, "geometry") == 0) return fail_ovr(c, text, "geometry cannot be overridden");
    if (keys_of_section(key)) return fail_ovr(c, text, "%s is a section: give %s.<key>=value", key, key);
    join_list(K_TOP, list, sizeof list);
    return fail_ovr(c, text, "%s: unknown key (allowed: %s)", key, list);
}

/* Every name but the last must be a mapping of the schema (SECTIONS), the last a key of it. */
static int check_override_path(const ctx *c, const char *text, const ovr_path *p)
{
    char list[256], name[300], parent[300];
    if (p->n == 1) return check_top_override(c, text, p->seg[0]);
    if (strcmp(p->seg[0], "geometry") == 0) return fail_ovr(c, text, "geometry cannot be overridden");
    for (int i = 0; i < p->n; i++) {
        path_prefix(p, i, parent, sizeof parent);
        path_prefix(p, i + 1, name, sizeof name);
        const char *const *keys = i ? keys_of_section(parent) : K_TOP;
        int known = in_list(keys, p->seg[i]) >= 0, section = keys_of_section(name) != NULL;
        join_list(keys, list, sizeof list);
        if (i == 0 && !section && !known)
            return fail_ovr(c, text, "%s: unknown section (allowed: %s)", name, list);
        if (!known) return fail_ovr(c, text, "%s: unknown key (allowed: %s)", name, list);
        if (i < p->n - 1 && !section) return fail_ovr(c, text, "%s is a value, not a section", name);
        if (i == p->n - 1 && section)
            return fail_ovr(c, text, "%s is a section: give %s.<key>=value", name, name);
    }
    return 0;
}

static int add_scalar(const ctx *c, const char *text)
{
    int i = yaml_document_add_scalar(c->doc, NULL, (yaml_char_t *)text, (int)strlen(text),
                                     YAML_PLAIN_SCALAR_STYLE);
    if (i) node_at(c, i)->start_mark.line = OVR_LINE;
    return i;
}

/* "a, b, c" (the inside of [...]) -> a flow sequence of plain scalars; 0 on failure. */
static int add_list(const ctx *c, const char *inner, size_t n)
{
    char item[512];
    int seq = yaml_document_add_sequence(c->doc, NULL, YAML_FLOW_SEQUENCE_STYLE);
    if (!seq) return 0;
    node_at(c, seq)->start_mark.line = OVR_LINE;
    trim_copy(item, inner, n);
    if (item[0] == '\0') return seq;
    for (const char *s = inner, *end = inner + n; s <= end;) {
        const char *comma = memchr(s, ',', (size_t)(end - s));
        const char *stop = comma ? comma : end;
        trim_copy(item, s, (size_t)(stop - s));
        int it = add_scalar(c, item);
        if (!it || !yaml_document_append_sequence_item(c->doc, seq, it)) return 0;
        s = stop + 1;
    }
    return seq;
}

static int add_value(const ctx *c, const char *val)
{
    size_t n = strlen(val);
    if (n >= 2 && val[0] == '[' && val[n - 1] == ']') return add_list(c, val + 1, n - 2);
    return add_scalar(c, val);
}

/* Index of the mapping under key of mapping map (name: its dotted path, for messages), created
 * empty when absent; 0 on error. */
static int child_map(const ctx *c, const char *text, int map, const char *key, const char *name)
{
    yaml_node_pair_t *p = find_pair(c, node_at(c, map), key);
    if (p && node_at(c, p->value)->type == YAML_MAPPING_NODE) return p->value;
    if (p) {
        fail_ovr(c, text, "%s in the scene file is not a mapping", name);
        return 0;
    }
    int k = add_scalar(c, key);
    int m = k ? yaml_document_add_mapping(c->doc, NULL, YAML_BLOCK_MAPPING_STYLE) : 0;
    if (m) node_at(c, m)->start_mark.line = OVR_LINE;
    if (m && yaml_document_append_mapping_pair(c->doc, map, k, m)) return m;
    fail_ovr(c, text, "out of memory");
    return 0;
}

static int set_pair(const ctx *c, const char *text, int map, const char *key, int value)
{
    yaml_node_pair_t *p = find_pair(c, node_at(c, map), key);
    if (p) {
        p->value = value;
        return 0;
    }
    int k = add_scalar(c, key);
    if (!k || !yaml_document_append_mapping_pair(c->doc, map, k, value))
        return fail_ovr(c, text, "out of memory");
    return 0;
}

static int apply_override(const ctx *c, const char *text)
{
    char val[512], name[300];
    ovr_path p;
    const char *why = text ? split_override(text, &p, val) : "expected section.key=value";
    if (why) return fail_ovr(c, text ? text : "(null)", "%s", why);
    if (check_override_path(c, text, &p)) return -1;
    int map = 1; /* node 1 is the root mapping */
    for (int i = 0; i < p.n - 1 && map; i++) {
        path_prefix(&p, i + 1, name, sizeof name);
        map = child_map(c, text, map, p.seg[i], name);
    }
    if (!map) return -1;
    int value = add_value(c, val);
    if (!value) return fail_ovr(c, text, "cannot store the value (not valid UTF-8?)");
    return set_pair(c, text, map, p.seg[p.n - 1], value);
}

static int apply_overrides(const ctx *c, const char *const *ov, int n)
{
    for (int i = 0; i < n; i++)
        if (apply_override(c, ov[i])) return -1;
    return 0;
}

/* ---- key checks and sections ---- */
static int check_duplicate(const ctx *c, const yaml_node_t *map, const yaml_node_pair_t *p,
                           const char *name)
{
    const char *key = text_of(node_at(c, p->key));
    for (const yaml_node_pair_t *q = map->data.mapping.pairs.start; q < p; q++) {
        const yaml_node_t *k = node_at(c, q->key);
        if (k->type == YAML_SCALAR_NODE && strcmp(text_of(k), key) == 0)
            return fail(c, line_of(node_at(c, p->key)), name, "duplicate key (first given at line %d)",
                        line_of(k));
    }
    return 0;
}

static int check_keys(const ctx *c, const yaml_node_t *map, const char *prefix,
                      const char *const *allowed)
{
    char name[160], list[256], buf[80];
    for (const yaml_node_pair_t *p = map->data.mapping.pairs.start; p < map->data.mapping.pairs.top; p++) {
        const yaml_node_t *k = node_at(c, p->key);
        if (k->type != YAML_SCALAR_NODE)
            return fail(c, line_of(k), prefix[0] ? prefix : "(top level)",
                        "keys must be names (got %s)", describe(k, buf, sizeof buf));
        join_key(name, sizeof name, prefix, text_of(k));
        if (in_list(allowed, text_of(k)) < 0) {
            join_list(allowed, list, sizeof list);
            return fail(c, line_of(k), name, "unknown key (allowed: %s)", list);
        }
        if (check_duplicate(c, map, p, name)) return -1;
    }
    return 0;
}

/* Opens parent.key as a mapping whose keys must be in allowed. */
static int open_section(const ctx *c, const sect *parent, const char *key,
                        const char *const *allowed, int required, sect *out)
{
    char buf[80];
    const yaml_node_pair_t *p = parent->map ? find_pair(c, parent->map, key) : NULL;
    join_key(out->name, sizeof out->name, parent->name, key);
    out->map = NULL;
    out->line = parent->line;
    if (!p) return required ? fail(c, parent->line, out->name, "missing (required section)") : 0;
    out->line = line_of(node_at(c, p->key));
    const yaml_node_t *v = node_at(c, p->value);
    if (v->type != YAML_MAPPING_NODE)
        return fail(c, line_of(v), out->name, "must be a mapping of keys (got %s)",
                    describe(v, buf, sizeof buf));
    out->map = v;
    return check_keys(c, v, out->name, allowed);
}

static int field_get(const ctx *c, const sect *s, const char *key, int required, field *f)
{
    const yaml_node_pair_t *p = s->map ? find_pair(c, s->map, key) : NULL;
    join_key(f->key, sizeof f->key, s->name, key);
    f->node = p ? node_at(c, p->value) : NULL;
    f->line = f->node ? line_of(f->node) : s->line;
    if (!f->node && required) return fail(c, s->line, f->key, "missing (required)");
    return 0;
}

static int line_of_key(const ctx *c, const sect *s, const char *key)
{
    field f;
    field_get(c, s, key, 0, &f);
    return f.line;
}

/* ---- scalar parsing ---- */
static int is_yaml_special(const char *t)
{
    if (*t == '+' || *t == '-') t++;
    return strcmp(t, ".nan") == 0 || strcmp(t, ".NaN") == 0 || strcmp(t, ".NAN") == 0 ||
           strcmp(t, ".inf") == 0 || strcmp(t, ".Inf") == 0 || strcmp(t, ".INF") == 0;
}

static int parse_num(const ctx *c, const yaml_node_t *n, const char *key, double *out)
{
    char buf[80];
    if (!is_plain(n)) return fail(c, line_of(n), key, "must be a number (got %s)", describe(n, buf, sizeof buf));
    const char *t = text_of(n);
    char *end;
    if (is_yaml_special(t)) return fail(c, line_of(n), key, "must be a finite number (got %.60s)", t);
    double v = strtod(t, &end);
    if (end == t || *end != '\0')
        return fail(c, line_of(n), key, "must be a number (got %s)", describe(n, buf, sizeof buf));
    if (!isfinite(v)) return fail(c, line_of(n), key, "must be a finite number (got %.60s)", t);
    *out = v;
    return 0;
}

static int parse_int(const ctx *c, const yaml_node_t *n, const char *key, int *out)
{
    double v;
    if (parse_num(c, n, key, &v)) return -1;
    if (fabs(v) > INT_MAX || v != (double)(long)v)
        return fail(c, line_of(n), key, "must be an integer (got %.60s)", text_of(n));
    *out = (int)v;
    return 0;
}

static int parse_bool(const ctx *c, const yaml_node_t *n, const char *key, int *out)
{
    char buf[80];
    if (is_plain(n) && strcmp(text_of(n), "true") == 0) { *out = 1; return 0; }
    if (is_plain(n) && strcmp(text_of(n), "false") == 0) { *out = 0; return 0; }
    return fail(c, line_of(n), key, "must be true or false (got %s)", describe(n, buf, sizeof buf));
}

static int check_range(const ctx *c, int line, const char *key, double v, rng r)
{
    if (v < r.lo || (r.lo_strict && v == r.lo))
        return fail(c, line, key, "must be %s %g (got %g)", r.lo_strict ? ">" : ">=", r.lo, v);
    if (v > r.hi || (r.hi_strict && v == r.hi))
        return fail(c, line, key, "must be %s %g (got %g)", r.hi_strict ? "<" : "<=", r.hi, v);
    return 0;
}

/* A list node of exactly count entries. */
static int check_list(const ctx *c, const yaml_node_t *n, const char *key, const char *what,
                      int count)
{
    char buf[80];
    if (n->type != YAML_SEQUENCE_NODE)
        return fail(c, line_of(n), key, "must be a list of %d %s (got %s)", count, what,
                    describe(n, buf, sizeof buf));
    long len = (long)(n->data.sequence.items.top - n->data.sequence.items.start);
    if (len != count)
        return fail(c, line_of(n), key, "must be a list of %d %s (got %ld %s)", count, what, len,
                    len == 1 ? "entry" : "entries");
    return 0;
}

static const yaml_node_t *item_at(const ctx *c, const yaml_node_t *seq, int i, const char *key,
                                  char *ikey, size_t len)
{
    snprintf(ikey, len, "%s[%d]", key, i);
    return node_at(c, seq->data.sequence.items.start[i]);
}

/* ---- typed fields ---- */
static int num_field(const ctx *c, const sect *s, const char *key, int required, double def,
                     rng r, double *out)
{
    field f;
    *out = def;
    if (field_get(c, s, key, required, &f)) return -1;
    if (!f.node) return 0;
    if (parse_num(c, f.node, f.key, out)) return -1;
    return check_range(c, f.line, f.key, *out, r);
}

static int int_field(const ctx *c, const sect *s, const char *key, int def, rng r, int *out)
{
    field f;
    *out = def;
    if (field_get(c, s, key, 0, &f)) return -1;
    if (!f.node) return 0;
    if (parse_int(c, f.node, f.key, out)) return -1;
    return check_range(c, f.line, f.key, *out, r);
}

static int bool_field(const ctx *c, const sect *s, const char *key, int def, int *out)
{
    field f;
    *out = def;
    if (field_get(c, s, key, 0, &f)) return -1;
    return f.node ? parse_bool(c, f.node, f.key, out) : 0;
}

static int enum_field(const ctx *c, const sect *s, const char *key, const char *const *names,
                      const int *values, int *out)
{
    field f;
    char list[160], buf[80];
    *out = values[0];
    if (field_get(c, s, key, 0, &f)) return -1;
    if (!f.node) return 0;
    int i = f.node->type == YAML_SCALAR_NODE ? in_list(names, text_of(f.node)) : -1;
    if (i >= 0) { *out = values[i]; return 0; }
    join_list(names, list, sizeof list);
    return fail(c, f.line, f.key, "must be one of: %s (got %s)", list, describe(f.node, buf, sizeof buf));
}

/* A list of exactly count (<= 3) numbers; out is zeroed first. */
static int list_field(const ctx *c, const sect *s, const char *key, int required, int count,
                      double out[3])
{
    field f;
    char ikey[112];
    out[0] = out[1] = out[2] = 0.0;
    if (field_get(c, s, key, required, &f)) return -1;
    if (!f.node) return 0;
    if (check_list(c, f.node, f.key, "numbers", count)) return -1;
    for (int i = 0; i < count; i++) {
        const yaml_node_t *it = item_at(c, f.node, i, f.key, ikey, sizeof ikey);
        if (parse_num(c, it, ikey, &out[i])) return -1;
    }
    return 0;
}

static int vec_field(const ctx *c, const sect *s, const char *key, int required, double out[3])
{
    return list_field(c, s, key, required, c->dim, out);
}

static int bvec_field(const ctx *c, const sect *s, const char *key, int out[3])
{
    field f;
    char ikey[112];
    out[0] = out[1] = out[2] = 0;
    if (field_get(c, s, key, 0, &f)) return -1;
    if (!f.node) return 0;
    if (check_list(c, f.node, f.key, "booleans", c->dim)) return -1;
    for (int i = 0; i < c->dim; i++) {
        const yaml_node_t *it = item_at(c, f.node, i, f.key, ikey, sizeof ikey);
        if (parse_bool(c, it, ikey, &out[i])) return -1;
    }
    return 0;
}

/* ---- sections ---- */
static void file_stem(const char *path, char *out, size_t len)
{
    const char *base = strrchr(path, '/');
    base = base ? base + 1 : path;
    const char *dot = strrchr(base, '.');
    size_t n = dot && dot != base ? (size_t)(dot - base) : strlen(base);
    if (n >= len) n = len - 1;
    memcpy(out, base, n);
    out[n] = '\0';
}

static int read_name(const ctx *c, const sect *root, sl_scene *s)
{
    field f;
    char buf[80];
    snprintf(s->path, sizeof s->path, "%s", c->path);
    file_stem(c->path, s->name, sizeof s->name);
    if (field_get(c, root, "name", 0, &f) || !f.node) return f.node ? -1 : 0;
    if (f.node->type != YAML_SCALAR_NODE)
        return fail(c, f.line, "name", "must be a string (got %s)", describe(f.node, buf, sizeof buf));
    size_t n = strlen(text_of(f.node));
    if (n == 0 || n >= sizeof s->name)
        return fail(c, f.line, "name", "must be 1 to %d characters (got %zu)", (int)sizeof s->name - 1, n);
    memcpy(s->name, text_of(f.node), n + 1);
    return 0;
}

static int read_dimensions(ctx *c, const sect *root, sl_scene *s)
{
    field f;
    if (field_get(c, root, "dimensions", 1, &f) || parse_int(c, f.node, f.key, &s->dim)) return -1;
    if (s->dim != 2 && s->dim != 3) return fail(c, f.line, f.key, "must be 2 or 3 (got %d)", s->dim);
    c->dim = s->dim;
    return 0;
}

static int read_domain(const ctx *c, const sect *root, sl_scene *s, sect *d)
{
    if (open_section(c, root, "domain", K_DOMAIN, 1, d) || vec_field(c, d, "min", 1, s->domain_lo) ||
        vec_field(c, d, "max", 1, s->domain_hi) || bvec_field(c, d, "periodic", s->periodic))
        return -1;
    for (int a = 0; a < c->dim; a++)
        if (!(s->domain_hi[a] > s->domain_lo[a]))
            return fail(c, line_of_key(c, d, "max"), "domain.max", "must be > domain.min on every axis "
                        "(axis %c: max %g <= min %g)", AXES[a], s->domain_hi[a], s->domain_lo[a]);
    return 0;
}

/* fluid.rheology: Herschel-Bulkley-Papanastasiou; r->on = 0 when the mapping is absent */
static int read_rheology(const ctx *c, const sect *fl, sl_rheology *r)
{
    sect h;
    char key[96];
    if (open_section(c, fl, "rheology", K_RHEOLOGY, 0, &h)) return -1;
    if (!h.map) return 0;
    r->on = 1;
    if (find_pair(c, fl->map, "viscosity"))
        return fail(c, line_of_key(c, fl, "viscosity"), "fluid.viscosity", "give either "
                    "fluid.viscosity (Newtonian) or fluid.rheology, not both");
    if (num_field(c, &h, "consistency", 1, 0.0, GT(0.0), &r->k) ||
        num_field(c, &h, "flow_index", 0, 1.0, range(0.1, 0, 3.0, 0), &r->n) ||
        num_field(c, &h, "yield_stress", 0, 0.0, GE(0.0), &r->tau_y) ||
        num_field(c, &h, "papanastasiou", 0, 0.0, GE(0.0), &r->m) ||
        num_field(c, &h, "max_viscosity", 1, 0.0, GT(0.0), &r->mu_max))
        return -1;
    join_key(key, sizeof key, h.name, "papanastasiou");
    if (r->tau_y > 0.0 && !(r->m > 0.0))
        return fail(c, line_of_key(c, &h, "papanastasiou"), key, "must be > 0 when yield_stress "
                    "> 0 (the regularisation keeps the viscosity finite) (got %g)", r->m);
    join_key(key, sizeof key, h.name, "max_viscosity");
    if (r->n == 1.0 && r->mu_max < r->k)
        return fail(c, line_of_key(c, &h, "max_viscosity"), key, "must be >= consistency = %g "
                    "when flow_index is 1 (the cap would replace the viscosity) (got %g)",
                    r->k, r->mu_max);
    return 0;
}

static int read_fluid(const ctx *c, const sect *root, sl_scene *s, sect *f)
{
    return open_section(c, root, "fluid", K_FLUID, 1, f) ||
           num_field(c, f, "density", 1, 0.0, GT(0.0), &s->rho0) ||
           num_field(c, f, "viscosity", 0, 1.0e-6, GE(0.0), &s->nu) ||
           num_field(c, f, "sound_speed", 1, 0.0, GT(0.0), &s->c0) ||
           read_rheology(c, f, &s->rheology) ? -1 : 0;
}

/* reduced_gravity replaces gravity (the liquid's weight is then carried by a hydrostatic
 * pressure the run leaves out); both at once would count the solids' weight twice */
static int check_reduced_gravity(const ctx *c, const sect *f, const sl_scene *s)
{
    int rg = 0, g = 0;
    for (int a = 0; a < 3; a++) {
        rg |= s->reduced_gravity[a] != 0.0;
        g |= s->gravity[a] != 0.0;
    }
    if (rg && g)
        return fail(c, line_of_key(c, f, "reduced_gravity"), "forces.reduced_gravity",
                    "cannot be combined with a non-zero forces.gravity (reduced_gravity stands for "
                    "gravity on the solids less their buoyancy, with the liquid weightless; give one "
                    "or the other)");
    return 0;
}

/* forces.mean_velocity switches the flow-rate drive on (src/drive.c); its time only with it */
static int read_drive(const ctx *c, const sect *f, sl_scene *s)
{
    field u, t;
    if (field_get(c, f, "mean_velocity", 0, &u) || field_get(c, f, "mean_velocity_time", 0, &t) ||
        num_field(c, f, "mean_velocity", 0, 0.0, ANY, &s->mean_velocity) ||
        num_field(c, f, "mean_velocity_time", 0, 0.1, GT(0.0), &s->mean_velocity_time))
        return -1;
    s->drive = u.node != NULL;
    if (!s->drive && t.node)
        return fail(c, line_of_key(c, f, "mean_velocity_time"), "forces.mean_velocity_time",
                    "is the response time of the flow-rate drive, which forces.mean_velocity "
                    "switches on; give forces.mean_velocity too, or leave it out");
    return 0;
}

static int read_forces(const ctx *c, const sect *root, sl_scene *s, sect *f)
{
    return open_section(c, root, "forces", K_FORCES, 0, f) ||
           vec_field(c, f, "gravity", 0, s->gravity) ||
           vec_field(c, f, "body_force", 0, s->body_force) ||
           vec_field(c, f, "reduced_gravity", 0, s->reduced_gravity) ||
           check_reduced_gravity(c, f, s) || read_drive(c, f, s) ? -1 : 0;
}

static int read_h_over_dp(const ctx *c, const sect *n, sl_scene *s)
{
    if (num_field(c, n, "h_over_dp", 0, 1.3, ANY, &s->h_over_dp)) return -1;
    int line = line_of_key(c, n, "h_over_dp");
    if (s->h_over_dp < 1.0)
        return fail(c, line, "numerics.h_over_dp", "must be >= 1 (h must not be smaller than dp) "
                    "(got %g)", s->h_over_dp);
    return check_range(c, line, "numerics.h_over_dp", s->h_over_dp, range(1.0, 0, 3.0, 0));
}

/* numerics.viscosity: artificial by default, laminar (and only laminar) with fluid.rheology */
static int read_visc_model(const ctx *c, const sect *n, sl_scene *s)
{
    if (enum_field(c, n, "viscosity", N_VISC, V_VISC, &s->visc)) return -1;
    if (!s->rheology.on) return 0;
    if (!find_pair(c, n->map, "viscosity")) {
        s->visc = SL_VISC_LAMINAR;
        return 0;
    }
    if (s->visc == SL_VISC_LAMINAR) return 0;
    return fail(c, line_of_key(c, n, "viscosity"), "numerics.viscosity", "must be laminar with "
                "fluid.rheology (the artificial viscosity ignores the rheology) (got artificial)");
}

static int read_numerics_space(const ctx *c, const sect *n, sl_scene *s)
{
    int walls;
    if (num_field(c, n, "dp", 1, 0.0, GT(0.0), &s->dp) || read_h_over_dp(c, n, s) ||
        enum_field(c, n, "kernel", N_KERNEL, V_KERNEL, &s->kernel) || read_visc_model(c, n, s) ||
        enum_field(c, n, "walls", N_WALLS, V_WALLS, &walls) ||
        enum_field(c, n, "kernel_correction", N_KCORR, V_KCORR, &s->kernel_correction) ||
        enum_field(c, n, "cell_size", N_CELLS, V_CELLS, &s->cell_reach) ||
        enum_field(c, n, "neighbour_list", N_NLIST, V_NLIST, &s->verlet_list) ||
        num_field(c, n, "list_skin_over_h", 0, 0.2, range(0.0, 1, 1.0, 0), &s->list_skin_over_h))
        return -1;
    if (!s->verlet_list && find_pair(c, n->map, "list_skin_over_h"))
        return fail(c, line_of_key(c, n, "list_skin_over_h"), "numerics.list_skin_over_h",
                    "applies to numerics.neighbour_list: verlet only (the scene keeps cells)");
    s->walls = (sl_wall_model)walls;
    return num_field(c, n, "alpha", 0, 0.01, GE(0.0), &s->alpha) ||
           num_field(c, n, "density_diffusion", 0, 0.1, range(0.0, 0, 1.0, 0), &s->delta) ? -1 : 0;
}

static int read_numerics_time(const ctx *c, const sect *n, sl_scene *s)
{
    int integ;
    if (num_field(c, n, "cfl", 0, 0.2, range(0.0, 1, 1.0, 0), &s->cfl) ||
        num_field(c, n, "viscous_dt_coef", 0, 0.125, range(0.0, 1, 1.0, 0), &s->viscous_dt_coef) ||
        enum_field(c, n, "integrator", N_INTEG, V_INTEG, &integ) ||
        int_field(c, n, "verlet_steps", 40, GE(1.0), &s->verlet_steps) ||
        enum_field(c, n, "precision", N_PREC, V_PREC, &s->float64))
        return -1;
    s->integrator = (sl_integrator)integ;
    return 0;
}

/* particle shifting (kernels/shifting.h): A = 0 is off; the free-surface threshold on div r
 * defaults to 1.5 in 2D and 2.75 in 3D, below the bulk value (the dimension) and above that of a
 * particle whose support is cut in half */
static int read_numerics_shifting(const ctx *c, const sect *n, sl_scene *s)
{
    const double fs_default = s->dim == 3 ? 2.75 : 1.5;
    if (num_field(c, n, "shifting", 0, 0.0, range(0.0, 0, 10.0, 0), &s->shifting) ||
        num_field(c, n, "shifting_free_surface", 0, fs_default, range(0.0, 0, s->dim, 1),
                  &s->shifting_free_surface))
        return -1;
    if (s->shifting == 0.0 && find_pair(c, n->map, "shifting_free_surface"))
        return fail(c, line_of_key(c, n, "shifting_free_surface"),
                    "numerics.shifting_free_surface", "applies only with numerics.shifting > 0 "
                    "(the scene does not shift particles)");
    return 0;
}

static int read_numerics(const ctx *c, const sect *root, sl_scene *s, sect *n)
{
    return open_section(c, root, "numerics", K_NUMERICS, 1, n) || read_numerics_space(c, n, s) ||
           read_numerics_time(c, n, s) || read_numerics_shifting(c, n, s) ? -1 : 0;
}

static int read_run(const ctx *c, const sect *root, sl_scene *s)
{
    sect r;
    if (open_section(c, root, "run", K_RUN, 1, &r) ||
        num_field(c, &r, "end_time", 1, 0.0, GT(0.0), &s->t_end) ||
        num_field(c, &r, "density_tolerance", 0, 0.1, GT(0.0), &s->rho_tol) ||
        num_field(c, &r, "output_interval", 0, s->t_end / 20.0, GT(0.0), &s->output_interval) ||
        num_field(c, &r, "body_interval", 0, s->output_interval, GT(0.0), &s->body_interval))
        return -1;
    if (s->output_interval > s->t_end)
        return fail(c, line_of_key(c, &r, "output_interval"), "run.output_interval",
                    "must be <= run.end_time = %g (got %g)", s->t_end, s->output_interval);
    if (s->t_end / s->output_interval > MAX_SNAPSHOTS)
        return fail(c, line_of_key(c, &r, "output_interval"), "run.output_interval",
                    "end_time / output_interval = %.3g snapshots (limit 1e6): raise "
                    "run.output_interval (got %g)", s->t_end / s->output_interval,
                    s->output_interval);
    return 0;
}

static int read_backend(const ctx *c, const sect *root, sl_scene *s)
{
    sect b;
    int type;
    if (open_section(c, root, "backend", K_BACKEND, 0, &b) ||
        enum_field(c, &b, "type", N_BACKEND, V_BACKEND, &type) ||
        int_field(c, &b, "platform", -1, GE(0.0), &s->platform) ||
        int_field(c, &b, "device", -1, GE(0.0), &s->device))
        return -1;
    s->backend = (sl_backend_kind)type;
    return 0;
}

static int read_analysis(const ctx *c, const sect *root, sl_scene *s, sect *a)
{
    int ref;
    if (open_section(c, root, "analysis", K_ANALYSIS, 0, a) ||
        enum_field(c, a, "reference", N_REF, V_REF, &ref) ||
        num_field(c, a, "average_from", 0, 0.75 * s->t_end, GE(0.0), &s->average_from) ||
        int_field(c, a, "bins", 40, range(2.0, 0, 1000.0, 0), &s->bins))
        return -1;
    s->reference = (sl_reference_kind)ref;
    if (!(s->average_from < s->t_end))
        return fail(c, line_of_key(c, a, "average_from"), "analysis.average_from",
                    "must be < run.end_time = %g (got %g)", s->t_end, s->average_from);
    return 0;
}

/* ---- geometry pieces ---- */
static int check_corners(const ctx *c, const sect *ps, const sl_piece *p)
{
    char key[96];
    join_key(key, sizeof key, ps->name, "max");
    for (int a = 0; a < c->dim; a++)
        if (!(p->hi[a] > p->lo[a]))
            return fail(c, line_of_key(c, ps, "max"), key, "must be > min on every axis "
                        "(axis %c: max %g <= min %g)", AXES[a], p->hi[a], p->lo[a]);
    return 0;
}

static int read_box(const ctx *c, const sect *ps, sl_piece *p)
{
    p->kind = SL_PIECE_BOX;
    if (vec_field(c, ps, "min", 1, p->lo) || vec_field(c, ps, "max", 1, p->hi) ||
        int_field(c, ps, "layers", 3, range(1.0, 0, 8.0, 0), &p->layers) ||
        bool_field(c, ps, "open_top", 0, &p->open_top))
        return -1;
    return check_corners(c, ps, p);
}

static int read_fluid_block(const ctx *c, const sect *ps, sl_piece *p)
{
    p->kind = SL_PIECE_FLUID_BLOCK;
    if (vec_field(c, ps, "min", 1, p->lo) || vec_field(c, ps, "max", 1, p->hi)) return -1;
    return check_corners(c, ps, p);
}

/* `initial_flow`: rest (default) or steady, the latter only for a filled channel or pipe */
static int read_initial_flow(const ctx *c, const sect *ps, sl_piece *p)
{
    char key[96];
    if (enum_field(c, ps, "initial_flow", N_INITIAL_FLOW, V_INITIAL_FLOW, &p->initial_steady))
        return -1;
    join_key(key, sizeof key, ps->name, "initial_flow");
    if (p->initial_steady && !p->fill)
        return fail(c, line_of_key(c, ps, "initial_flow"), key, "steady needs fill: true (the "
                    "profile is the inside's)");
    return 0;
}

static int read_channel(const ctx *c, const sect *ps, const sl_scene *s, sl_piece *p)
{
    p->kind = SL_PIECE_CHANNEL;
    if (c->dim != 2) return fail(c, ps->line, ps->name, "channel is 2D only (dimensions is %d)", c->dim);
    if (num_field(c, ps, "y_min", 1, 0.0, ANY, &p->lo[1]) ||
        num_field(c, ps, "y_max", 1, 0.0, ANY, &p->hi[1]) ||
        int_field(c, ps, "layers", 3, range(1.0, 0, 8.0, 0), &p->layers) ||
        bool_field(c, ps, "fill", 1, &p->fill) || read_initial_flow(c, ps, p))
        return -1;
    p->lo[0] = s->domain_lo[0];
    p->hi[0] = s->domain_hi[0];
    char key[96];
    join_key(key, sizeof key, ps->name, "y_max");
    if (!(p->hi[1] > p->lo[1]))
        return fail(c, line_of_key(c, ps, "y_max"), key, "must be > y_min (got %g <= %g)",
                    p->hi[1], p->lo[1]);
    return 0;
}

static int read_pipe(const ctx *c, const sect *ps, const sl_scene *s, sl_piece *p)
{
    double yz[3], d;
    char key[96];
    p->kind = SL_PIECE_PIPE;
    if (c->dim != 3) return fail(c, ps->line, ps->name, "pipe is 3D only (dimensions is %d)", c->dim);
    if (list_field(c, ps, "centre", 1, 2, yz) ||
        num_field(c, ps, "diameter", 1, 0.0, GT(0.0), &d) ||
        int_field(c, ps, "layers", 3, range(1.0, 0, 8.0, 0), &p->layers) ||
        bool_field(c, ps, "fill", 1, &p->fill) || read_initial_flow(c, ps, p))
        return -1;
    join_key(key, sizeof key, ps->name, "diameter");
    if (d < 4.0 * s->dp)
        return fail(c, line_of_key(c, ps, "diameter"), key, "must be >= 4 numerics.dp = %g (a few "
                    "particles across) (got %g)", 4.0 * s->dp, d);
    double outer = 0.5 * d + p->layers * s->dp;
    p->centre[0] = 0.0;
    p->centre[1] = yz[0];
    p->centre[2] = yz[1];
    p->radius = 0.5 * d;
    p->lo[0] = s->domain_lo[0];
    p->hi[0] = s->domain_hi[0];
    for (int a = 1; a < 3; a++) {
        p->lo[a] = p->centre[a] - outer;
        p->hi[a] = p->centre[a] + outer;
    }
    return 0;
}

static int read_obstacle(const ctx *c, const sect *ps, sl_piece *p)
{
    p->kind = SL_PIECE_OBSTACLE;
    if (vec_field(c, ps, "min", 1, p->lo) || vec_field(c, ps, "max", 1, p->hi) ||
        int_field(c, ps, "layers", 3, range(1.0, 0, 8.0, 0), &p->layers))
        return -1;
    return check_corners(c, ps, p);
}

static int read_piece(const ctx *c, const yaml_node_t *item, int i, const sl_scene *s, sl_piece *p)
{
    sect parent, ps;
    parent.map = item;
    parent.line = line_of(item);
    snprintf(parent.name, sizeof parent.name, "geometry[%d]", i);
    memset(p, 0, sizeof *p);
    p->line = parent.line;
    char list[160];
    join_list(K_PIECES, list, sizeof list);
    if (item->type != YAML_MAPPING_NODE ||
        item->data.mapping.pairs.top - item->data.mapping.pairs.start != 1)
        return fail(c, parent.line, parent.name, "must be a mapping with exactly one key naming the "
                    "piece (%s)", list);
    if (check_keys(c, item, parent.name, K_PIECES)) return -1;
    const char *kind = text_of(node_at(c, item->data.mapping.pairs.start->key));
    int k = in_list(K_PIECES, kind);
    if (open_section(c, &parent, kind, K_PIECE_KEYS[k], 1, &ps)) return -1;
    switch (k) {
    case SL_PIECE_BOX: return read_box(c, &ps, p);
    case SL_PIECE_FLUID_BLOCK: return read_fluid_block(c, &ps, p);
    case SL_PIECE_CHANNEL: return read_channel(c, &ps, s, p);
    case SL_PIECE_PIPE: return read_pipe(c, &ps, s, p);
    default: return read_obstacle(c, &ps, p);
    }
}

static int read_geometry(const ctx *c, const sect *root, sl_scene *s)
{
    field f;
    char buf[80];
    if (field_get(c, root, "geometry", 1, &f)) return -1;
    if (f.node->type != YAML_SEQUENCE_NODE)
        return fail(c, f.line, f.key, "must be a list of pieces (got %s)", describe(f.node, buf, sizeof buf));
    long n = (long)(f.node->data.sequence.items.top - f.node->data.sequence.items.start);
    if (n < 1) return fail(c, f.line, f.key, "must list at least one piece");
    if (n > SL_MAX_PIECES) return fail(c, f.line, f.key, "at most %d pieces (got %ld)", SL_MAX_PIECES, n);
    for (int i = 0; i < (int)n; i++)
        if (read_piece(c, node_at(c, f.node->data.sequence.items.start[i]), i, s, &s->pieces[i])) return -1;
    s->n_pieces = (int)n;
    return 0;
}

/* ---- checks that need arithmetic ---- */
static const char *piece_name(const sl_piece *p, int i, char *buf, size_t len)
{
    snprintf(buf, len, "geometry[%d].%s", i, K_PIECES[p->kind]);
    return buf;
}

static int check_axis(const ctx *c, const sect *d, const sl_scene *s, int a)
{
    double len = s->domain_hi[a] - s->domain_lo[a], support = 2.0 * s->h_over_dp * s->dp;
    double slack = 1e-9 * len;
    if (!s->periodic[a] && len + slack < support)
        return fail(c, line_of_key(c, d, "max"), "domain.max", "axis %c length %g is shorter than "
                    "the kernel support 2h = %g", AXES[a], len, support);
    if (!s->periodic[a]) return 0;
    int line = line_of_key(c, d, "periodic");
    if (len + slack < 3.0 * support)
        return fail(c, line, "domain.periodic", "periodic axis %c needs length >= 3*2h = %g (got %g)",
                    AXES[a], 3.0 * support, len);
    double q = len / s->dp, k = q < 9e15 ? (double)(long long)(q + 0.5) : q; /* round (q >= 0) */
    if (fabs(len - k * s->dp) > 1e-6 * len)
        return fail(c, line, "domain.periodic", "periodic axis %c length %g is not an integer "
                    "multiple of numerics.dp = %g", AXES[a], len, s->dp);
    return 0;
}

static int check_axes(const ctx *c, const sect *d, const sl_scene *s)
{
    for (int a = 0; a < c->dim; a++)
        if (check_axis(c, d, s, a)) return -1;
    return 0;
}

/* the drive holds the mean x velocity of a flow that leaves and re-enters along x */
static int check_drive(const ctx *c, const sect *frc, const sl_scene *s)
{
    if (!s->drive) return 0;
    int line = line_of_key(c, frc, "mean_velocity");
    if (!s->periodic[0])
        return fail(c, line, "forces.mean_velocity", "drives the mean x velocity of a flow "
                    "periodic along x, but domain.periodic[0] is false");
    if (!(fabs(s->mean_velocity) < s->c0))
        return fail(c, line, "forces.mean_velocity", "|%g| m/s must be below fluid.sound_speed = "
                    "%g m/s (weakly compressible SPH needs a Mach number well below 1; 10 x the "
                    "largest velocity is usual)", s->mean_velocity, s->c0);
    return 0;
}

static int inside(const sl_scene *s, int a, double lo, double hi)
{
    double slack = 1e-9 * (s->domain_hi[a] - s->domain_lo[a]);
    return lo >= s->domain_lo[a] - slack && hi <= s->domain_hi[a] + slack;
}

static int check_box(const ctx *c, const sl_scene *s, const sl_piece *p, const char *name)
{
    double wall = p->layers * s->dp;
    for (int a = 0; a < c->dim; a++) {
        double lo = p->lo[a] - wall, hi = p->hi[a] + (p->open_top && a == c->dim - 1 ? 0.0 : wall);
        if (!inside(s, a, lo, hi))
            return fail(c, p->line, name, "box with its %d wall layers (dp %g) spans %c in [%g, %g], "
                        "outside the domain [%g, %g]", p->layers, s->dp, AXES[a], lo, hi,
                        s->domain_lo[a], s->domain_hi[a]);
    }
    return 0;
}

/* a fluid block or an obstacle (what) fills [min, max], which must lie inside the domain */
static int check_in_domain(const ctx *c, const sl_scene *s, const sl_piece *p, const char *name,
                           const char *what)
{
    for (int a = 0; a < c->dim; a++)
        if (!inside(s, a, p->lo[a], p->hi[a]))
            return fail(c, p->line, name, "%s outside the domain (%c in [%g, %g], domain [%g, %g])",
                        what, AXES[a], p->lo[a], p->hi[a], s->domain_lo[a], s->domain_hi[a]);
    return 0;
}

static int check_channel(const ctx *c, const sl_scene *s, const sl_piece *p, const char *name)
{
    double wall = p->layers * s->dp, lo = p->lo[1] - wall, hi = p->hi[1] + wall;
    if (!s->periodic[0])
        return fail(c, p->line, name, "a channel needs domain.periodic[0] true (it spans the domain along x)");
    if (!inside(s, 1, lo, hi))
        return fail(c, p->line, name, "walls with %d layers (dp %g) span y in [%g, %g], outside the "
                    "domain [%g, %g]", p->layers, s->dp, lo, hi, s->domain_lo[1], s->domain_hi[1]);
    return 0;
}

static int check_pipe(const ctx *c, const sl_scene *s, const sl_piece *p, const char *name)
{
    if (!s->periodic[0] || s->periodic[1] || s->periodic[2])
        return fail(c, p->line, name, "a pipe needs domain.periodic [true, false, false] (it spans "
                    "the domain along x; its wall closes y and z)");
    for (int a = 1; a < 3; a++)
        if (!inside(s, a, p->lo[a], p->hi[a]))
            return fail(c, p->line, name, "wall with %d layers (dp %g) spans %c in [%g, %g], outside "
                        "the domain [%g, %g]", p->layers, s->dp, AXES[a], p->lo[a], p->hi[a],
                        s->domain_lo[a], s->domain_hi[a]);
    return 0;
}

/* the box holding the fluid a piece fills: a fluid block, the gap of a filled channel, the
 * bounding box of the inside of a filled pipe */
static int fluid_extent(const sl_piece *p, double lo[3], double hi[3])
{
    if (p->kind == SL_PIECE_BOX || p->kind == SL_PIECE_OBSTACLE ||
        (p->kind != SL_PIECE_FLUID_BLOCK && !p->fill))
        return 0;
    memcpy(lo, p->lo, 3 * sizeof(double));
    memcpy(hi, p->hi, 3 * sizeof(double));
    if (p->kind == SL_PIECE_PIPE)
        for (int a = 1; a < 3; a++) {
            lo[a] = p->centre[a] - p->radius;
            hi[a] = p->centre[a] + p->radius;
        }
    return 1;
}

/* nearest and farthest distance in the (y, z) plane from point (y, z) to the box [lo, hi] */
static void yz_distances(const double lo[3], const double hi[3], double y, double z,
                         double *dmin, double *dmax)
{
    double near2 = 0.0, far2 = 0.0, pt[3] = {0.0, y, z};
    for (int a = 1; a < 3; a++) {
        double below = lo[a] - pt[a], above = pt[a] - hi[a];
        double gap = below > 0.0 ? below : above > 0.0 ? above : 0.0;
        double far = fabs(pt[a] - lo[a]) > fabs(pt[a] - hi[a]) ? pt[a] - lo[a] : pt[a] - hi[a];
        near2 += gap * gap;
        far2 += far * far;
    }
    *dmin = sqrt(near2);
    *dmax = sqrt(far2);
}

/* nearest and farthest distance in the (y, z) plane from the axis of pipe q to the box
 * [lo, hi]; 0 when the box and the pipe share no x range */
static int box_axis_distances(const double lo[3], const double hi[3], const sl_piece *q,
                              double slack, double *dmin, double *dmax)
{
    if (hi[0] - lo[0] <= slack || q->hi[0] - lo[0] <= slack || hi[0] - q->lo[0] <= slack) return 0;
    yz_distances(lo, hi, q->centre[1], q->centre[2], dmin, dmax);
    return 1;
}

/* distance in the (y, z) plane between the axes of two pipes */
static double axis_distance(const sl_piece *p, const sl_piece *q)
{
    return hypot(p->centre[1] - q->centre[1], p->centre[2] - q->centre[2]);
}

/* Does the fluid of piece p share space with the fluid of pipe q (the disc of radius R)?
 * Exact for circles: another pipe's disc, or a block's box (which spans part of x). */
static int fluid_hits_pipe_fluid(const sl_piece *p, const sl_piece *q, double slack)
{
    double lo[3], hi[3], dmin, dmax;
    if (p->kind == SL_PIECE_PIPE) return axis_distance(p, q) < p->radius + q->radius - slack;
    fluid_extent(p, lo, hi);
    return box_axis_distances(lo, hi, q, slack, &dmin, &dmax) && dmin < q->radius - slack;
}

/* Does the fluid of piece p reach into the wall ring of pipe q (radius R to R + layers dp)?
 * Exact for circles, as above. */
static int fluid_hits_pipe_wall(const sl_scene *s, const sl_piece *p, const sl_piece *q, double slack)
{
    double lo[3], hi[3], dmin, dmax, r_in = q->radius, r_out = q->radius + q->layers * s->dp;
    if (p->kind == SL_PIECE_PIPE) {
        double d = axis_distance(p, q);
        dmin = d - p->radius;
        dmax = d + p->radius;
    } else {
        fluid_extent(p, lo, hi);
        if (!box_axis_distances(lo, hi, q, slack, &dmin, &dmax)) return 0;
    }
    return dmin < r_out - slack && dmax > r_in + slack;
}

/* do [lo, hi] and [qlo, qhi] share a positive volume (beyond a rounding slack)? */
static int boxes_overlap(const double lo[3], const double hi[3], const double qlo[3],
                         const double qhi[3], int dim, double slack)
{
    for (int a = 0; a < dim; a++) {
        double l = lo[a] > qlo[a] ? lo[a] : qlo[a], h = hi[a] < qhi[a] ? hi[a] : qhi[a];
        if (h - l <= slack) return 0;
    }
    return 1;
}

/* does the box [lo, hi] reach into the two plane walls of channel q (2D)? */
static int box_hits_channel_walls(const sl_scene *s, const double lo[3], const double hi[3],
                                  const sl_piece *q, double slack)
{
    double w = q->layers * s->dp;
    double blo[3] = {q->lo[0], q->lo[1] - w, 0}, bhi[3] = {q->hi[0], q->lo[1], 0};
    double tlo[3] = {q->lo[0], q->hi[1], 0}, thi[3] = {q->hi[0], q->hi[1] + w, 0};
    return boxes_overlap(lo, hi, blo, bhi, 2, slack) || boxes_overlap(lo, hi, tlo, thi, 2, slack);
}

/* does the fluid of piece p (its box [lo, hi]) reach into the boundary particles of piece q? */
static int fluid_hits_walls(const sl_scene *s, const sl_piece *p, const double lo[3],
                            const double hi[3], const sl_piece *q, double slack)
{
    double w = q->layers * s->dp, elo[3] = {0, 0, 0}, ehi[3] = {0, 0, 0};
    if (q->kind == SL_PIECE_PIPE) return fluid_hits_pipe_wall(s, p, q, slack);
    if (q->kind == SL_PIECE_BOX) {
        for (int a = 0; a < s->dim; a++) {
            elo[a] = q->lo[a] - w;
            ehi[a] = q->hi[a] + (q->open_top && a == s->dim - 1 ? 0.0 : w);
        }
        if (!boxes_overlap(lo, hi, elo, ehi, s->dim, slack)) return 0;
        for (int a = 0; a < s->dim; a++)
            if (lo[a] < q->lo[a] - slack || hi[a] > q->hi[a] + slack) return 1;
        return 0;
    }
    return q->kind == SL_PIECE_CHANNEL && box_hits_channel_walls(s, lo, hi, q, slack);
}

/* does the fluid of piece p (its box [lo, hi]) share space with the fluid of piece q? */
static int fluids_overlap(const sl_scene *s, const sl_piece *p, const double lo[3],
                          const double hi[3], const sl_piece *q, double slack)
{
    double qlo[3], qhi[3];
    if (!fluid_extent(q, qlo, qhi)) return 0;
    if (q->kind == SL_PIECE_PIPE) return fluid_hits_pipe_fluid(p, q, slack);
    if (p->kind == SL_PIECE_PIPE) return fluid_hits_pipe_fluid(q, p, slack);
    return boxes_overlap(lo, hi, qlo, qhi, s->dim, slack);
}

/* fluid must not overlap walls or other fluid: coincident particles double the mass */
static int check_overlaps(const ctx *c, const sl_scene *s)
{
    char name[64], other[64];
    double slack = 1e-9 * s->dp;
    for (int i = 0; i < s->n_pieces; i++) {
        double lo[3], hi[3];
        if (!fluid_extent(&s->pieces[i], lo, hi)) continue;
        piece_name(&s->pieces[i], i, name, sizeof name);
        for (int j = 0; j < s->n_pieces; j++) {
            if (j == i) continue;
            const sl_piece *q = &s->pieces[j];
            piece_name(q, j, other, sizeof other);
            int clash = fluid_hits_walls(s, &s->pieces[i], lo, hi, q, slack) ||
                        (j > i && fluids_overlap(s, &s->pieces[i], lo, hi, q, slack));
            if (clash)
                return fail(c, s->pieces[i].line, name, "its fluid overlaps %s (pieces must not "
                            "share space: particles would coincide)", other);
        }
    }
    return 0;
}

/* does the box [lo, hi] share space with the walls of box q? The wall shell is the union of
 * one slab per face (none on top when open_top), each spanning the walls of the other axes. */
static int box_hits_box_walls(const sl_scene *s, const double lo[3], const double hi[3],
                              const sl_piece *q, double slack)
{
    double w = q->layers * s->dp;
    int top = s->dim - 1;
    for (int a = 0; a < s->dim; a++)
        for (int side = 0; side < 2; side++) {
            double slo[3] = {0, 0, 0}, shi[3] = {0, 0, 0};
            if (side == 1 && a == top && q->open_top) continue;
            for (int b = 0; b < s->dim; b++) {
                slo[b] = q->lo[b] - w;
                shi[b] = q->hi[b] + (b == top && q->open_top ? 0.0 : w);
            }
            if (side == 0) shi[a] = q->lo[a];
            else slo[a] = q->hi[a];
            if (boxes_overlap(lo, hi, slo, shi, s->dim, slack)) return 1;
        }
    return 0;
}

/* does the box [lo, hi] reach into pipe q: its wall ring, or its disc when filled? */
static int box_hits_pipe(const sl_scene *s, const double lo[3], const double hi[3],
                         const sl_piece *q, double slack)
{
    double dmin, dmax, r_out = q->radius + q->layers * s->dp;
    if (!box_axis_distances(lo, hi, q, slack, &dmin, &dmax)) return 0;
    return dmin < r_out - slack && (q->fill || dmax > q->radius + slack);
}

/* does obstacle o share space with the fluid or the walls of piece q? The whole block counts,
 * its hollow inside too: it stands for a solid. */
static int obstacle_hits(const sl_scene *s, const sl_piece *o, const sl_piece *q, double slack)
{
    double lo[3], hi[3];
    if (q->kind == SL_PIECE_BOX) return box_hits_box_walls(s, o->lo, o->hi, q, slack);
    if (q->kind == SL_PIECE_PIPE) return box_hits_pipe(s, o->lo, o->hi, q, slack);
    if (q->kind == SL_PIECE_OBSTACLE)
        return boxes_overlap(o->lo, o->hi, q->lo, q->hi, s->dim, slack);
    if (q->kind == SL_PIECE_CHANNEL && box_hits_channel_walls(s, o->lo, o->hi, q, slack)) return 1;
    return fluid_extent(q, lo, hi) && boxes_overlap(o->lo, o->hi, lo, hi, s->dim, slack);
}

/* obstacles must not overlap fluid or other walls: coincident particles */
static int check_obstacle_overlaps(const ctx *c, const sl_scene *s)
{
    char name[64], other[64];
    double slack = 1e-9 * s->dp;
    for (int i = 0; i < s->n_pieces; i++) {
        const sl_piece *o = &s->pieces[i];
        if (o->kind != SL_PIECE_OBSTACLE) continue;
        piece_name(o, i, name, sizeof name);
        for (int j = 0; j < s->n_pieces; j++) {
            const sl_piece *q = &s->pieces[j];
            if (j == i || !obstacle_hits(s, o, q, slack)) continue;
            piece_name(q, j, other, sizeof other);
            return fail(c, o->line, name, "overlaps %s (pieces must not share space: particles "
                        "would coincide)", other);
        }
    }
    return 0;
}

static int check_pieces(const ctx *c, const sl_scene *s)
{
    char name[64];
    for (int i = 0; i < s->n_pieces; i++) {
        const sl_piece *p = &s->pieces[i];
        piece_name(p, i, name, sizeof name);
        int rc = p->kind == SL_PIECE_BOX ? check_box(c, s, p, name)
               : p->kind == SL_PIECE_FLUID_BLOCK ? check_in_domain(c, s, p, name, "fluid block")
               : p->kind == SL_PIECE_CHANNEL ? check_channel(c, s, p, name)
               : p->kind == SL_PIECE_PIPE ? check_pipe(c, s, p, name)
               : check_in_domain(c, s, p, name, "obstacle");
        if (rc) return -1;
    }
    return check_overlaps(c, s) || check_obstacle_overlaps(c, s) ? -1 : 0;
}

/* Volume [m^dim] the piece fills with particles (a box: its wall shell; an obstacle: the shell
 * of its block, layers deep). */
static double piece_volume(const sl_scene *s, const sl_piece *p)
{
    double wall = p->layers * s->dp, inner = 1.0, outer = 1.0, hollow = 1.0;
    if (p->kind == SL_PIECE_PIPE) {
        double r = p->radius, ro = p->radius + wall, disc = p->fill ? r * r : 0.0;
        return PI * (ro * ro - r * r + disc) * (p->hi[0] - p->lo[0]);
    }
    if (p->kind == SL_PIECE_CHANNEL)
        return (p->hi[0] - p->lo[0]) * (2.0 * wall + (p->fill ? p->hi[1] - p->lo[1] : 0.0));
    for (int a = 0; a < s->dim; a++) {
        double len = p->hi[a] - p->lo[a];
        inner *= len;
        outer *= len + wall * (p->open_top && a == s->dim - 1 ? 1.0 : 2.0);
        hollow *= len > 2.0 * wall ? len - 2.0 * wall : 0.0;
    }
    if (p->kind == SL_PIECE_OBSTACLE) return inner - hollow;
    return p->kind == SL_PIECE_BOX ? outer - inner : inner;
}

static int check_count(const ctx *c, const sect *n, const sl_scene *s)
{
    double cell = 1.0, count = 0.0;
    for (int a = 0; a < s->dim; a++) cell *= s->dp;
    for (int i = 0; i < s->n_pieces; i++) count += piece_volume(s, &s->pieces[i]) / cell;
    if (count <= MAX_PARTICLES) return 0;
    return fail(c, line_of_key(c, n, "dp"), "numerics.dp", "the geometry pieces at dp = %g m "
                "would make ~%.3g particles (limit 2147483647 = 2^31-1: particle ids are 32-bit): "
                "coarsen numerics.dp or shrink the geometry", s->dp, count);
}

/* the neighbour grid: cells of edge >= 2h (or h with `numerics.cell_size: h`; `auto` takes h
 * only where that stays within 8 cells per particle, src/setup.c) over the domain, counted
 * before setup builds it */
static int check_grid(const ctx *c, const sect *d, const sl_scene *s)
{
    int reach = s->cell_reach == 2 ? 2 : 1;
    double cells = 1.0, edge = 2.0 * s->h_over_dp * s->dp / reach;
    for (int a = 0; a < s->dim; a++) {
        double n = floor((s->domain_hi[a] - s->domain_lo[a]) / edge);
        cells *= n > 1.0 ? n : 1.0;
    }
    if (cells <= MAX_CELLS) return 0;
    return fail(c, line_of_key(c, d, "max"), "domain.max", "the neighbour grid over the domain "
                "would have ~%.3g cells of %s = %g m (limit 1e9): shrink domain.min/max or "
                "coarsen numerics.dp", cells, reach == 2 ? "h" : "2h", edge);
}

/* ---- the working precision's range ---- */
typedef struct num_limits { double lo, hi; const char *type; } num_limits;

static num_limits working_limits(const sl_scene *s)
{
    num_limits l = {DBL_MIN, DBL_MAX, "float64"};
    if (!s->float64) { l.lo = FLT_MIN; l.hi = FLT_MAX; l.type = "float32"; }
    return l;
}

/* a derived constant the kernels divide by or multiply with: positive and normal */
static int check_derived_one(const ctx *c, int line, const char *key, const char *what, double v,
                             const num_limits *l)
{
    if (v >= l->lo && v <= l->hi) return 0; /* NaN fails */
    return fail(c, line, key, "%s = %g is not a positive normal %s number (numerics.precision; "
                "the values are too extreme to simulate)", what, v, l->type);
}

/* a value the kernels read: representable in the working precision (largest component of v) */
static int check_input(const ctx *c, const sect *sec, const char *key, const double *v, int n,
                       const num_limits *l)
{
    char name[96];
    for (int i = 0; i < n; i++) {
        if (fabs(v[i]) <= l->hi) continue;
        join_key(name, sizeof name, sec->name, key);
        return fail(c, line_of_key(c, sec, key), name, "%g is beyond the largest %s number %g "
                    "(numerics.precision)", v[i], l->type, l->hi);
    }
    return 0;
}

static int check_inputs(const ctx *c, const sect *dom, const sect *fl, const sect *frc,
                        const sl_scene *s, const num_limits *l)
{
    int d = s->dim;
    return check_input(c, dom, "min", s->domain_lo, d, l) ||
           check_input(c, dom, "max", s->domain_hi, d, l) ||
           check_input(c, fl, "density", &s->rho0, 1, l) ||
           check_input(c, fl, "sound_speed", &s->c0, 1, l) ||
           check_input(c, fl, "viscosity", &s->nu, 1, l) ||
           check_input(c, frc, "gravity", s->gravity, d, l) ||
           check_input(c, frc, "body_force", s->body_force, d, l) ||
           check_input(c, frc, "reduced_gravity", s->reduced_gravity, d, l) ||
           check_input(c, frc, "mean_velocity", &s->mean_velocity, 1, l) ? -1 : 0;
}

static int check_rheology_range(const ctx *c, const sect *fl, const sl_scene *s, double h,
                                const num_limits *l)
{
    sect rh;
    const sl_rheology *r = &s->rheology;
    if (!r->on || open_section(c, fl, "rheology", K_RHEOLOGY, 0, &rh)) return 0;
    return check_input(c, &rh, "consistency", &r->k, 1, l) ||
           check_input(c, &rh, "yield_stress", &r->tau_y, 1, l) ||
           check_input(c, &rh, "papanastasiou", &r->m, 1, l) ||
           check_derived_one(c, line_of_key(c, &rh, "max_viscosity"), "fluid.rheology.max_viscosity",
                             "viscous_dt_coef h^2 density / max_viscosity (the smallest viscous "
                             "time-step limit)", s->viscous_dt_coef * h * h * s->rho0 / r->mu_max, l);
}

/* gravity over the domain's diagonal D: the largest hydrostatic pressure rho0 g D and its ratio
 * to the Tait stiffness, 7 g D / c0^2 (the kernels raise rho / rho0 = (1 + ratio)^(1/7) to 7) */
static int check_hydrostatic(const ctx *c, const sect *frc, const sl_scene *s, const num_limits *l)
{
    double g = 0.0, d = 0.0;
    for (int a = 0; a < s->dim; a++) {
        double len = s->domain_hi[a] - s->domain_lo[a];
        g = hypot(g, s->gravity[a]);
        d = hypot(d, len);
    }
    if (g == 0.0) return 0;
    int line = line_of_key(c, frc, "gravity");
    return check_derived_one(c, line, "forces.gravity", "density x |gravity| x the domain's "
                             "diagonal (the largest hydrostatic pressure)", s->rho0 * g * d, l) ||
           check_derived_one(c, line, "forces.gravity", "1 + 7 |gravity| x the domain's diagonal "
                             "/ sound_speed^2 (the largest hydrostatic density ratio^7)",
                             1.0 + 7.0 * g * d / (s->c0 * s->c0), l);
}

/* constants setup.c and the backends derive (the kernel normalisations 1/h^dim and
 * 1/h^(dim+2), the distance guard 0.01 h^2, the Tait stiffness, the particle mass, the viscous
 * time-step limit) and the inputs the kernels read: values that each pass their range can still
 * overflow or underflow together, or in float32 */
static int check_derived(const ctx *c, const sect *dom, const sect *fl, const sect *frc,
                         const sect *n, const sl_scene *s)
{
    num_limits l = working_limits(s);
    double h = s->h_over_dp * s->dp, hd = s->dim == 3 ? h * h * h : h * h;
    double mass = s->rho0 * (s->dim == 3 ? s->dp * s->dp * s->dp : s->dp * s->dp);
    int ldp = line_of_key(c, n, "dp");
    if (check_inputs(c, dom, fl, frc, s, &l) ||
        check_derived_one(c, ldp, "numerics.dp", "h^dimensions", hd, &l) ||
        check_derived_one(c, ldp, "numerics.dp", "0.01 h^2 (the kernels' distance guard eta^2)",
                          0.01 * h * h, &l) ||
        check_derived_one(c, ldp, "numerics.dp", "1 / h^dimensions (the kernel normalisation)",
                          1.0 / hd, &l) ||
        check_derived_one(c, ldp, "numerics.dp", "1 / h^(dimensions + 2) (the kernel gradient "
                          "normalisation)", 1.0 / (hd * h * h), &l) ||
        check_derived_one(c, line_of_key(c, fl, "sound_speed"), "fluid.sound_speed",
                          "sound_speed^2 x density / 7 (the Tait stiffness)",
                          s->c0 * s->c0 * s->rho0 / 7.0, &l) ||
        check_derived_one(c, line_of_key(c, fl, "density"), "fluid.density",
                          "density x dp^dimensions (the particle mass)", mass, &l) ||
        check_hydrostatic(c, frc, s, &l) || check_rheology_range(c, fl, s, h, &l))
        return -1;
    if (s->visc == SL_VISC_LAMINAR && !s->rheology.on && s->nu > 0.0)
        return check_derived_one(c, line_of_key(c, fl, "viscosity"), "fluid.viscosity",
                                 "viscous_dt_coef h^2 / viscosity (the viscous time-step limit)",
                                 s->viscous_dt_coef * h * h / s->nu, &l);
    return 0;
}

/* analysis.reference: the scene must be the flow the analytic profile describes */
static int check_reference(const ctx *c, const sect *a, const sl_scene *s)
{
    const sl_rheology *r = &s->rheology;
    const char *name = N_REF[s->reference];
    int line = line_of_key(c, a, "reference"), ducts = 0;
    if (s->reference == SL_REF_NONE) return 0;
    for (int i = 0; i < s->n_pieces; i++)
        ducts += s->pieces[i].kind == SL_PIECE_CHANNEL || s->pieces[i].kind == SL_PIECE_PIPE;
    if (ducts != 1)
        return fail(c, line, "analysis.reference", "%s needs exactly one channel or pipe piece in "
                    "geometry (found %d)", name, ducts);
    if ((s->body_force[0] == 0.0 && !s->drive) || s->body_force[1] != 0.0 || s->body_force[2] != 0.0)
        return fail(c, line, "analysis.reference", "%s needs forces.body_force along x only (non-zero "
                    "x, zero y and z; got [%g, %g, %g])", name, s->body_force[0], s->body_force[1],
                    s->body_force[2]);
    if (s->drive && s->mean_velocity == 0.0)
        return fail(c, line, "analysis.reference", "%s: forces.mean_velocity is 0, so the steady "
                    "flow it would be compared with is rest", name);
    switch (s->reference) {
    case SL_REF_NEWTONIAN:
        if (r->on && (r->n != 1.0 || r->tau_y != 0.0))
            return fail(c, line, "analysis.reference", "newtonian needs a Newtonian fluid: no "
                        "fluid.rheology, or one with flow_index 1 and yield_stress 0 (got flow_index "
                        "%g, yield_stress %g)", r->n, r->tau_y);
        return 0;
    case SL_REF_POWER_LAW:
        if (!r->on)
            return fail(c, line, "analysis.reference", "power_law needs fluid.rheology (with "
                        "yield_stress 0)");
        if (r->tau_y != 0.0)
            return fail(c, line, "analysis.reference", "power_law needs fluid.rheology.yield_stress "
                        "0 (got %g)", r->tau_y);
        return 0;
    case SL_REF_BINGHAM:
        if (!r->on)
            return fail(c, line, "analysis.reference", "bingham needs fluid.rheology (with "
                        "flow_index 1 and yield_stress > 0)");
        if (r->n != 1.0)
            return fail(c, line, "analysis.reference", "bingham needs fluid.rheology.flow_index 1 "
                        "(got %g)", r->n);
        if (!(r->tau_y > 0.0))
            return fail(c, line, "analysis.reference", "bingham needs fluid.rheology.yield_stress "
                        "> 0 (got %g)", r->tau_y);
        return 0;
    default: /* SL_REF_HERSCHEL_BULKLEY */
        if (!r->on)
            return fail(c, line, "analysis.reference", "herschel_bulkley needs fluid.rheology (with "
                        "yield_stress > 0)");
        if (!(r->tau_y > 0.0))
            return fail(c, line, "analysis.reference", "herschel_bulkley needs "
                        "fluid.rheology.yield_stress > 0 (got %g)", r->tau_y);
        return 0;
    }
}

/* ---- the whole scene ---- */

/* ---- solids ---- */
static int solid_shape_fits_dim(const ctx *c, const sect *ss, sl_solid *o)
{
    static const int dims[] = {2, 3, 2, 3, 0};
    char key[96];
    join_key(key, sizeof key, ss->name, "shape");
    if (dims[o->shape] != 0 && dims[o->shape] != c->dim)
        return fail(c, line_of_key(c, ss, "shape"), key, "%s is a %dD shape (dimensions is %d)",
                    N_SHAPE[o->shape], dims[o->shape], c->dim);
    return 0;
}

/* diameter (circle, sphere) or semi_axes (ellipse, ellipsoid): the semi-axes, each >= dp */
static int read_solid_size(const ctx *c, const sect *ss, const sl_scene *s, sl_solid *o)
{
    char key[96];
    int round = o->shape == SL_SHAPE_CIRCLE || o->shape == SL_SHAPE_SPHERE;
    const char *want = round ? "diameter" : "semi_axes", *other = round ? "semi_axes" : "diameter";
    join_key(key, sizeof key, ss->name, other);
    if (find_pair(c, ss->map, other))
        return fail(c, line_of_key(c, ss, other), key, "is not a key of a %s (give %s)",
                    N_SHAPE[o->shape], want);
    if (round) {
        double d;
        if (num_field(c, ss, "diameter", 1, 0.0, GT(0.0), &d)) return -1;
        o->semi[0] = o->semi[1] = o->semi[2] = 0.5 * d;
    } else if (vec_field(c, ss, "semi_axes", 1, o->semi)) {
        return -1;
    }
    join_key(key, sizeof key, ss->name, want);
    for (int a = 0; a < c->dim; a++)
        if (!(2.0 * o->semi[a] >= 2.0 * s->dp))
            return fail(c, line_of_key(c, ss, want), key, "the solid must be at least 2 numerics.dp "
                        "= %g across on every axis (got %g along %c)", 2.0 * s->dp,
                        2.0 * o->semi[a], AXES[a]);
    return 0;
}

/* the cluster file, relative to the scene file's folder unless absolute */
static int read_solid_file(const ctx *c, const sect *ss, sl_solid *o)
{
    field f;
    char buf[80];
    if (find_pair(c, ss->map, "diameter") || find_pair(c, ss->map, "semi_axes"))
        return fail(c, ss->line, ss->name, "a cluster takes its points from `file`, not diameter "
                    "or semi_axes");
    if (field_get(c, ss, "file", 1, &f)) return -1;
    if (f.node->type != YAML_SCALAR_NODE || !*text_of(f.node))
        return fail(c, f.line, f.key, "must be a file name (got %s)", describe(f.node, buf, sizeof buf));
    const char *name = text_of(f.node), *slash = strrchr(c->path, '/');
    int dir = name[0] != '/' && slash ? (int)(slash - c->path) + 1 : 0;
    int n = snprintf(o->file, sizeof o->file, "%.*s%s", dir, c->path, name);
    if (n < 0 || n >= (int)sizeof o->file) return fail(c, f.line, f.key, "path too long");
    return 0;
}

static int read_solid_orientation(const ctx *c, const sect *ss, sl_solid *o)
{
    char key[96];
    if (num_field(c, ss, "angle", 0, 0.0, ANY, &o->angle)) return -1;
    o->axis[2] = 1.0;
    if (c->dim == 2) {
        join_key(key, sizeof key, ss->name, "axis");
        if (find_pair(c, ss->map, "axis"))
            return fail(c, line_of_key(c, ss, "axis"), key, "2D solids turn about z: no axis");
        return 0;
    }
    if (!find_pair(c, ss->map, "axis")) return 0;
    if (vec_field(c, ss, "axis", 1, o->axis)) return -1;
    double len = sqrt(o->axis[0] * o->axis[0] + o->axis[1] * o->axis[1] + o->axis[2] * o->axis[2]);
    join_key(key, sizeof key, ss->name, "axis");
    if (!(len > 0.0)) return fail(c, line_of_key(c, ss, "axis"), key, "must not be the zero vector");
    for (int a = 0; a < 3; a++) o->axis[a] /= len;
    return 0;
}

static int read_solid_motion(const ctx *c, const sect *ss, sl_solid *o)
{
    field f;
    if (vec_field(c, ss, "velocity", 0, o->velocity) ||
        enum_field(c, ss, "motion", N_MOTION, V_MOTION, (int *)&o->motion))
        return -1;
    if (c->dim == 2) {
        if (num_field(c, ss, "angular_velocity", 0, 0.0, ANY, &o->omega[2])) return -1;
    } else if (vec_field(c, ss, "angular_velocity", 0, o->omega)) {
        return -1;
    }
    if (o->motion != SL_MOTION_FIXED) return 0;
    if (field_get(c, ss, "velocity", 0, &f)) return -1;
    int moving = o->velocity[0] != 0.0 || o->velocity[1] != 0.0 || o->velocity[2] != 0.0 ||
                 o->omega[0] != 0.0 || o->omega[1] != 0.0 || o->omega[2] != 0.0;
    if (moving)
        return fail(c, ss->line, ss->name, "a fixed solid takes no velocity or angular_velocity "
                    "(use motion: prescribed)");
    return 0;
}

/* ---- contacts (DEM) ---- */

/* the material keys present in mapping m (range-checked) into out; bit k of *mask is set for
 * K_MATERIAL[k] */
static int read_material_keys(const ctx *c, const sect *m, sl_material *out, int *mask)
{
    double *v[4] = {&out->young_modulus, &out->poisson_ratio, &out->restitution, &out->friction};
    const rng r[4] = {GT(0.0), range(0.0, 0, 0.5, 1), range(0.0, 1, 1.0, 0), GE(0.0)};
    for (int k = 0; k < 4; k++) {
        if (!m->map || !find_pair(c, m->map, K_MATERIAL[k])) continue;
        if (num_field(c, m, K_MATERIAL[k], 1, 0.0, r[k], v[k])) return -1;
        *mask |= 1 << k;
    }
    return 0;
}

/* the material keys a contact law needs: hertz all four, linear restitution and friction (its
 * stiffness is given) */
static int material_needs(const sl_contacts_cfg *k)
{
    return k->model == SL_CONTACT_HERTZ ? 15 : 12;
}

/* contacts: on = 1 when the section is present; *solids_mask: the keys contacts.solids gives */
static int read_contacts(const ctx *c, const sect *root, sl_scene *s, int *solids_mask)
{
    sect k, ms, mw;
    sl_contacts_cfg *o = &s->contacts;
    int model, wmask = 0;
    char key[96];
    *solids_mask = 0;
    if (open_section(c, root, "contacts", K_CONTACTS, 0, &k)) return -1;
    if (!k.map) return 0;
    o->on = 1;
    if (enum_field(c, &k, "model", N_CONTACT, V_CONTACT, &model)) return -1;
    o->model = (sl_contact_model)model;
    if (o->model == SL_CONTACT_HERTZ && find_pair(c, k.map, "stiffness"))
        return fail(c, line_of_key(c, &k, "stiffness"), "contacts.stiffness", "only with model "
                    "linear (hertz takes its stiffness from young_modulus and poisson_ratio)");
    if (o->model == SL_CONTACT_LINEAR && !find_pair(c, k.map, "stiffness"))
        return fail(c, k.line, "contacts.stiffness", "missing (required with model linear)");
    if ((o->model == SL_CONTACT_LINEAR &&
         num_field(c, &k, "stiffness", 1, 0.0, GT(0.0), &o->stiffness)) ||
        open_section(c, &k, "solids", K_MATERIAL, 0, &ms) ||
        read_material_keys(c, &ms, &o->solids, solids_mask) ||
        open_section(c, &k, "walls", K_MATERIAL, 1, &mw) ||
        read_material_keys(c, &mw, &o->walls, &wmask))
        return -1;
    int need = material_needs(o);
    for (int i = 0; i < 4; i++) {
        join_key(key, sizeof key, mw.name, K_MATERIAL[i]);
        if ((need & (1 << i)) && !(wmask & (1 << i)))
            return fail(c, mw.line, key, "missing (required with model %s)", N_CONTACT[model]);
    }
    return 0;
}

/* the solid's own material keys over contacts.solids (solids_mask: the keys that one gives);
 * refused without a contacts section */
static int read_solid_material(const ctx *c, const sect *ss, const sl_scene *s, int solids_mask,
                               sl_solid *o)
{
    char key[96];
    int mask = 0;
    if (!s->contacts.on) {
        for (int i = 0; i < 4; i++) {
            join_key(key, sizeof key, ss->name, K_MATERIAL[i]);
            if (find_pair(c, ss->map, K_MATERIAL[i]))
                return fail(c, line_of_key(c, ss, K_MATERIAL[i]), key, "a contact material key, "
                            "but the scene has no contacts section: add `contacts:` to switch "
                            "DEM contacts on");
        }
        return 0;
    }
    o->material = s->contacts.solids;
    if (read_material_keys(c, ss, &o->material, &mask)) return -1;
    mask |= solids_mask;
    int need = material_needs(&s->contacts);
    for (int i = 0; i < 4; i++) {
        join_key(key, sizeof key, ss->name, K_MATERIAL[i]);
        if ((need & (1 << i)) && !(mask & (1 << i)))
            return fail(c, ss->line, key, "missing: give it here or in contacts.solids (required "
                        "with contacts.model %s)", N_CONTACT[s->contacts.model]);
    }
    return 0;
}

/* ---- where a solid goes: `centre`, or random placement (count / volume_fraction) ---- */

/* centre, or count / volume_fraction with region and seed (the count from a volume fraction is
 * set later by solid_count, once the size is known) */
static int read_solid_where(const ctx *c, const sect *ss, const sl_scene *s, sl_solid *o)
{
    sl_placement *p = &o->placement;
    char key[96];
    int has_count = find_pair(c, ss->map, "count") != NULL;
    int has_phi = find_pair(c, ss->map, "volume_fraction") != NULL;
    const char *by = has_count ? "count" : "volume_fraction";
    if (has_count && has_phi) {
        join_key(key, sizeof key, ss->name, "volume_fraction");
        return fail(c, line_of_key(c, ss, "volume_fraction"), key, "give either count or "
                    "volume_fraction, not both");
    }
    if (!has_count && !has_phi) {
        static const char *const only[] = {"region", "seed"};
        for (int i = 0; i < 2; i++) {
            join_key(key, sizeof key, ss->name, only[i]);
            if (find_pair(c, ss->map, only[i]))
                return fail(c, line_of_key(c, ss, only[i]), key, "only with count or "
                            "volume_fraction (random placement)");
        }
        return vec_field(c, ss, "centre", 1, o->centre);
    }
    p->on = 1;
    join_key(key, sizeof key, ss->name, "centre");
    if (find_pair(c, ss->map, "centre"))
        return fail(c, line_of_key(c, ss, "centre"), key, "not with %s: the bodies are placed at "
                    "random in `region` (default: the whole domain)", by);
    join_key(key, sizeof key, ss->name, "volume_fraction");
    if (has_phi && o->shape == SL_SHAPE_CLUSTER)
        return fail(c, line_of_key(c, ss, "volume_fraction"), key, "not for a cluster (its "
                    "volume is known only from its points): give count");
    int seed;
    if (int_field(c, ss, "count", 0, GE(1.0), &p->count) ||
        num_field(c, ss, "volume_fraction", 0, 0.0, range(0.0, 1, 0.6, 1), &p->volume_fraction) ||
        int_field(c, ss, "seed", 1, GE(0.0), &seed))
        return -1;
    p->seed = (unsigned long)seed;
    sect rg;
    if (open_section(c, ss, "region", K_REGION, 0, &rg)) return -1;
    if (!rg.map) {
        memcpy(p->lo, s->domain_lo, sizeof p->lo);
        memcpy(p->hi, s->domain_hi, sizeof p->hi);
        return 0;
    }
    if (vec_field(c, &rg, "min", 1, p->lo) || vec_field(c, &rg, "max", 1, p->hi)) return -1;
    for (int a = 0; a < c->dim; a++) {
        for (int end = 0; end < 2; end++) {
            double v = end ? p->hi[a] : p->lo[a];
            join_key(key, sizeof key, rg.name, K_REGION[end]);
            if (!inside(s, a, v, v))
                return fail(c, line_of_key(c, &rg, K_REGION[end]), key, "outside the domain "
                            "(%c = %g, domain [%g, %g])", AXES[a], v, s->domain_lo[a],
                            s->domain_hi[a]);
        }
        join_key(key, sizeof key, rg.name, "max");
        if (!(p->hi[a] > p->lo[a]))
            return fail(c, line_of_key(c, &rg, "max"), key, "must be > %s.min on every axis "
                        "(axis %c: max %g <= min %g)", rg.name, AXES[a], p->hi[a], p->lo[a]);
    }
    return 0;
}

/* volume_fraction: count = round(phi x region volume / shape volume), at least 1 */
static int solid_count(const ctx *c, const sect *ss, sl_solid *o)
{
    sl_placement *p = &o->placement;
    char key[96];
    if (!p->on || p->volume_fraction == 0.0) return 0;
    double region = 1.0, shape = c->dim == 2 ? PI * o->semi[0] * o->semi[1]
                                             : 4.0 / 3.0 * PI * o->semi[0] * o->semi[1] * o->semi[2];
    for (int a = 0; a < c->dim; a++) region *= p->hi[a] - p->lo[a];
    double n = floor(p->volume_fraction * region / shape + 0.5);
    join_key(key, sizeof key, ss->name, "volume_fraction");
    if (!(n <= SL_MAX_PLACED))
        return fail(c, line_of_key(c, ss, "volume_fraction"), key, "%g of the region makes %.3g "
                    "bodies (limit %d): lower it, shrink the region or enlarge the solid",
                    p->volume_fraction, n, SL_MAX_PLACED);
    p->count = n < 1.0 ? 1 : (int)n;
    return 0;
}

static int read_solid(const ctx *c, const yaml_node_t *item, int i, const sl_scene *s,
                      int solids_mask, sl_solid *o)
{
    sect ss;
    char buf[80];
    ss.map = item;
    ss.line = line_of(item);
    snprintf(ss.name, sizeof ss.name, "solids[%d]", i);
    memset(o, 0, sizeof *o);
    o->line = ss.line;
    if (item->type != YAML_MAPPING_NODE)
        return fail(c, ss.line, ss.name, "must be a mapping of keys (got %s)", describe(item, buf, sizeof buf));
    if (check_keys(c, item, ss.name, K_SOLID)) return -1;
    field shape;
    char key[96];
    if (field_get(c, &ss, "shape", 1, &shape)) return -1;
    if (enum_field(c, &ss, "shape", N_SHAPE, V_SHAPE, (int *)&o->shape) ||
        solid_shape_fits_dim(c, &ss, o) || read_solid_where(c, &ss, s, o) ||
        num_field(c, &ss, "density", 1, 0.0, GT(0.0), &o->density) ||
        (o->shape == SL_SHAPE_CLUSTER ? read_solid_file(c, &ss, o) : read_solid_size(c, &ss, s, o)) ||
        read_solid_orientation(c, &ss, o) || read_solid_motion(c, &ss, o) ||
        solid_count(c, &ss, o) || read_solid_material(c, &ss, s, solids_mask, o))
        return -1;
    join_key(key, sizeof key, ss.name, "file");
    if (o->shape != SL_SHAPE_CLUSTER && find_pair(c, item, "file"))
        return fail(c, line_of_key(c, &ss, "file"), key, "only a cluster reads a file");
    join_key(key, sizeof key, ss.name, "centre");
    for (int a = 0; a < c->dim && !o->placement.on; a++)
        if (!inside(s, a, o->centre[a], o->centre[a]))
            return fail(c, line_of_key(c, &ss, "centre"), key, "outside the domain (%c = %g, "
                        "domain [%g, %g])", AXES[a], o->centre[a], s->domain_lo[a], s->domain_hi[a]);
    return 0;
}

static int read_solids(const ctx *c, const sect *root, sl_scene *s, int solids_mask)
{
    field f;
    char buf[80], key[96];
    long bodies = 0;
    if (field_get(c, root, "solids", 0, &f)) return -1;
    if (!f.node) return 0;
    if (f.node->type != YAML_SEQUENCE_NODE)
        return fail(c, f.line, f.key, "must be a list of solids (got %s)", describe(f.node, buf, sizeof buf));
    long n = (long)(f.node->data.sequence.items.top - f.node->data.sequence.items.start);
    if (n > SL_MAX_SOLIDS) return fail(c, f.line, f.key, "at most %d solids (got %ld)", SL_MAX_SOLIDS, n);
    for (int i = 0; i < (int)n; i++) {
        const yaml_node_t *item = node_at(c, f.node->data.sequence.items.start[i]);
        sl_solid *o = &s->solids[i];
        if (read_solid(c, item, i, s, solids_mask, o)) return -1;
        bodies += o->placement.on ? o->placement.count : 1;
        if (bodies <= SL_MAX_PLACED) continue;
        sect ss;
        ss.map = item;
        ss.line = o->line;
        snprintf(ss.name, sizeof ss.name, "solids[%d]", i);
        const char *by = o->placement.volume_fraction > 0.0 ? "volume_fraction" : "count";
        snprintf(key, sizeof key, "solids[%d]%s%s", i, o->placement.on ? "." : "",
                 o->placement.on ? by : "");
        return fail(c, o->placement.on ? line_of_key(c, &ss, by) : o->line, key, "solids[0] to "
                    "solids[%d] make %ld bodies, more than the limit %d (SL_MAX_PLACED)", i,
                    bodies, SL_MAX_PLACED);
    }
    s->n_solids = (int)n;
    return 0;
}

/* contacts first: the solids take their default material from contacts.solids */
static int read_bodies(const ctx *c, const sect *root, sl_scene *s)
{
    int solids_mask;
    return read_contacts(c, root, s, &solids_mask) || read_solids(c, root, s, solids_mask) ? -1 : 0;
}

static int read_scene(ctx *c, sl_scene *s)
{
    sect root, dom, flu, frc, num, ana;
    root.map = yaml_document_get_root_node(c->doc);
    root.line = line_of(root.map);
    root.name[0] = '\0';
    return check_keys(c, root.map, "", K_TOP) || read_name(c, &root, s) ||
           read_dimensions(c, &root, s) || read_domain(c, &root, s, &dom) ||
           read_fluid(c, &root, s, &flu) || read_forces(c, &root, s, &frc) ||
           read_numerics(c, &root, s, &num) || read_run(c, &root, s) ||
           read_backend(c, &root, s) || read_analysis(c, &root, s, &ana) ||
           read_geometry(c, &root, s) || read_bodies(c, &root, s) ||
           check_derived(c, &dom, &flu, &frc, &num, s) ||
           check_axes(c, &dom, s) || check_drive(c, &frc, s) || check_pieces(c, s) || check_reference(c, &ana, s) ||
           check_count(c, &num, s) || check_grid(c, &dom, s) ? -1 : 0;
}

static int load_scene(ctx *c, const char *const *overrides, int n_overrides, sl_scene *s)
{
    yaml_document_t doc;
    c->doc = &doc;
    c->dim = 0;
    if (c->err && c->errlen) c->err[0] = '\0';
    if (!s || n_overrides < 0 || (n_overrides > 0 && !overrides))
        return fail(c, 0, "(arguments)", "sl_scene_load called with invalid arguments");
    memset(s, 0, sizeof *s);
    if (load_doc(c)) return -1;
    int rc = apply_overrides(c, overrides, n_overrides) || read_scene(c, s) ? -1 : 0;
    yaml_document_delete(&doc);
    return rc;
}

int sl_scene_load(const char *path, const char *const *overrides, int n_overrides,
                  sl_scene *s, char *err, size_t errlen)
{
    ctx c;
    memset(&c, 0, sizeof c);
    c.path = path ? path : "(null)";
    c.err = err;
    c.errlen = errlen;
    if (!path) return fail(&c, 0, "(arguments)", "sl_scene_load called with invalid arguments");
    return load_scene(&c, overrides, n_overrides, s);
}

int sl_scene_load_text(const char *name, const char *text, size_t len,
                       const char *const *overrides, int n_overrides, sl_scene *s, char *err,
                       size_t errlen)
{
    ctx c;
    memset(&c, 0, sizeof c);
    c.path = name ? name : "(text)";
    c.text = (const unsigned char *)(text ? text : "");
    c.text_len = text ? len : 0;
    c.err = err;
    c.errlen = errlen;
    return load_scene(&c, overrides, n_overrides, s);
}
