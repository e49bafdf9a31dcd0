/* ttb_cmd_bridge_modes.c: `ttb bridge-modes [options]`, the modes of a
   continuous beam over several spans by finite elements (ttb_fe_beam.h),
   written as the mode files ttb run --modes reads (ttb_bridge_modes.h). */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ttb_bridge_modes.h"
#include "ttb_cli.h"
#include "ttb_commands.h"
#include "ttb_fe_beam.h"
#include "ttb_fs.h"
#include "ttb_number.h"

#define MAX_SPANS 100
#define MAX_LINES 16
#define MAX_SAMPLES 1000000
#define TWO_PI 6.283185307179586
#define PI 3.14159265358979323846

static const char head[] =
    "usage: ttb bridge-modes --spans L1,L2,... --EI EI --mu MU [options]\n"
    "  the natural modes of a continuous Euler-Bernoulli beam over several spans (finite\n"
    "  elements, Hermite cubics, consistent mass; LAPACK's banded generalised eigensolver\n"
    "  dsbgvx and inverse iteration, memory growing with the unknowns), written\n"
    "  as OUT/modes.csv and OUT/shapes.csv, the files ttb run --modes NAME=modes.csv,\n"
    "  shapes.csv reads (docs/bridges.md). The beam starts at x = 0 at the first support.\n";
static const char tail[] =
    "  A frequency or modal mass that is not positive and finite (supports far stiffer\n"
    "  than the beam) stops the command; nothing is written.\n";

typedef struct options {
  double span[MAX_SPANS];
  ttb_support support[MAX_SPANS + 1];
  int nspan, nsupport, modes, elements, nlines, rayleigh;
  double EI, mu, zeta, f1, f2, dx;
  char lines_text[256], lines_shown[256]; /* the names (split in place), as given */
  const char *lines[MAX_LINES];
  const char *out;
} options;

/* The comma-separated numbers of s into v[0..max); their count or -1. */
static int numbers(const char *s, double *v, int max) {
  int n = 0;
  while (n < max) {
    char *end;
    v[n] = ttb_strtod(s, &end);
    if (end == s || !isfinite(v[n])) return -1;
    n++;
    if (*end == '\0') return n;
    if (*end != ',') return -1;
    s = end + 1;
  }
  return -1;
}

static int support(const char *s, size_t len, ttb_support *u) {
  char text[128], *end;
  memset(u, 0, sizeof *u);
  if (len >= sizeof text) return -1;
  memcpy(text, s, len);
  text[len] = '\0';
  if (strcmp(text, "pinned") == 0) u->kind = TTB_PINNED;
  else if (strcmp(text, "fixed") == 0) u->kind = TTB_FIXED;
  else if (strcmp(text, "free") == 0) u->kind = TTB_FREE;
  else if (strncmp(text, "elastic:", 8) == 0) {
    u->kind = TTB_ELASTIC;
    u->k_v = ttb_strtod(text + 8, &end);
    if (end == text + 8) return -1;
    if (*end == ':') {
      const char *r = end + 1;
      u->k_r = ttb_strtod(r, &end);
      if (end == r) return -1;
    }
    if (*end != '\0') return -1;
  } else
    return -1;
  return 0;
}

/* --supports S,... into the options *o. */
static int supports_option(void *o, const char *opt, const char *value) {
  options *b = o;
  const char *s = value;
  (void)opt;
  b->nsupport = 0;
  for (;;) {
    size_t len = strcspn(s, ",");
    if (b->nsupport > MAX_SPANS || support(s, len, &b->support[b->nsupport]))
      return ttb_cli_usage("--supports takes pinned, fixed, free or elastic:KV[:KR] for each "
                           "support, got '%s'", value);
    b->nsupport++;
    if (!s[len]) return 0;
    s += len + 1;
  }
}

/* --lines R,L: the comma-separated names into o->lines, refused when one is
   not an identifier or is given twice (two columns of one name). */
static int lines_option(void *o, const char *opt, const char *value) {
  options *b = o;
  char *p;
  int k;
  (void)opt;
  snprintf(b->lines_text, sizeof b->lines_text, "%s", value);
  snprintf(b->lines_shown, sizeof b->lines_shown, "%s", value);
  b->nlines = 0;
  for (p = b->lines_text; b->nlines < MAX_LINES;) {
    size_t len = strcspn(p, ","), i;
    if (len == 0) goto bad;
    for (i = 0; i < len; i++)
      if (!(p[i] == '_' || (p[i] >= 'a' && p[i] <= 'z') || (p[i] >= 'A' && p[i] <= 'Z') ||
            (i > 0 && p[i] >= '0' && p[i] <= '9')))
        goto bad;
    for (k = 0; k < b->nlines; k++)
      if (strlen(b->lines[k]) == len && strncmp(b->lines[k], p, len) == 0) goto bad;
    b->lines[b->nlines++] = p;
    if (!p[len]) return 0;
    p[len] = '\0';
    p += len + 1;
  }
bad:
  return ttb_cli_usage("--lines takes up to 16 distinct names (letters, digits, _), got '%s'",
                       value);
}

static int spans_option(void *o, const char *opt, const char *value) {
  options *b = o;
  (void)opt;
  if ((b->nspan = numbers(value, b->span, MAX_SPANS)) < 0)
    return ttb_cli_usage("--spans takes up to 100 lengths L1,L2,... [m], got '%s'", value);
  return 0;
}

/* --zeta Z: the ratio of every mode, instead of --rayleigh. */
static int zeta_option(void *o, const char *opt, const char *value) {
  options *b = o;
  b->rayleigh = 0;
  return ttb_cli_number(opt, value, &b->zeta) ? TTB_EXIT_USAGE : 0;
}

static int rayleigh_option(void *o, const char *opt, const char *value) {
  options *b = o;
  char text[128];
  double z[3];
  (void)opt;
  snprintf(text, sizeof text, "%s", value);
  for (char *c = text; *c; c++) if (*c == ':') *c = ',';
  if (numbers(text, z, 3) != 3 || !(z[1] > 0 && z[2] > z[1] && z[2] <= 1e5))
    return ttb_cli_usage("--rayleigh takes ZETA:F1:F2, 0 < F1 < F2 <= 1e5 [Hz], got '%s'", value);
  b->zeta = z[0], b->f1 = z[1], b->f2 = z[2], b->rayleigh = 1;
  return 0;
}

/* With help: 1 when argv holds --help (the usage printed), else 0. Without:
   argv's options into o, and 0 or the exit status (printed). */
static int parse(int argc, char **argv, options *o, int help) {
  const ttb_option table[] = {
      TTB_OPTION_CALL("--spans", o, spans_option,
       "  --spans L1,L2,...  span lengths [m] (up to 100 spans, each 0.5 to 1000 m)\n"),
      TTB_OPTION_NUMBER("--EI", &o->EI,
       "  --EI EI            bending stiffness [N m^2] (1e4 to 1e15)\n"),
      TTB_OPTION_NUMBER("--mu", &o->mu, "  --mu MU            mass per length [kg/m] (1 to 1e6)\n"),
      TTB_OPTION_CALL("--supports", o, supports_option,
       "  --supports S,...   one per support from x = 0 (spans + 1 of them; default all pinned):\n"
       "                       pinned, fixed, free, elastic:KV[:KR] (vertical stiffness KV\n"
       "                       [N/m], rotational KR [N m/rad], default 0)\n"),
      TTB_OPTION_WHOLE("--modes", &o->modes, 1, 10000,
       "  --modes N          how many modes (default 8)\n"),
      TTB_OPTION_CALL("--zeta", o, zeta_option,
       "  --zeta Z           the damping ratio of every mode (default 0.02)\n"),
      TTB_OPTION_CALL("--rayleigh", o, rayleigh_option,
       "  --rayleigh Z:F1:F2 Rayleigh damping C = a M + b K with the ratio Z at F1 and F2 Hz:\n"
       "                     zeta_j = a / (2 w_j) + b w_j / 2, a = 2 Z w1 w2 / (w1 + w2),\n"
       "                     b = 2 Z / (w1 + w2) (instead of --zeta)\n"),
      TTB_OPTION_WHOLE("--elements", &o->elements, 1, 1000,
       "  --elements E       per span (default 50; at most 50000 unknowns, 2 per node, in all;\n"
       "                     the frequencies err by about\n"
       "                     (beta l)^4 / 1440, beta l = pi / elements per half-wave)\n"),
      TTB_OPTION_CALL("--lines", o, lines_option,
       "  --lines R,L        rail lines over the deck, distinct (default R,L: the shipped\n"
       "                     models')\n"),
      TTB_OPTION_NUMBER("--dx", &o->dx,
       "  --dx H             spacing of the shape samples [m] (default: the shortest span / 400)\n"),
      TTB_CLI_OUT_OPTION(&o->out,
       "  --out DIR          (default out/)\n"),
  };
  int rc;
  if (help) return ttb_options_help(argc, argv, head, table, TTB_OPTIONS(table), tail);
  if ((rc = ttb_options_parse(table, TTB_OPTIONS(table), argc, argv, NULL, 0))) return rc;
  if (!o->nspan || !(o->EI != 0) || !(o->mu != 0))
    return ttb_cli_usage("%s", "give the bridge: --spans L1,L2,... --EI EI --mu MU");
  if (!o->nsupport)
    for (o->nsupport = 0; o->nsupport <= o->nspan; o->nsupport++)
      o->support[o->nsupport].kind = TTB_PINNED;
  if (o->nsupport != o->nspan + 1) {
    fprintf(stderr, "ttb: --supports: %d given, but %d spans have %d supports\n", o->nsupport,
            o->nspan, o->nspan + 1);
    return TTB_EXIT_USAGE;
  }
  if (!(o->zeta >= 0 && o->zeta < 1)) {
    fprintf(stderr, "ttb: damping ratio %g: must lie in [0, 1)\n", o->zeta);
    return TTB_EXIT_USAGE;
  }
  if (o->dx != 0 && !(o->dx > 0)) {
    fprintf(stderr, "ttb: --dx %g: the spacing must be positive\n", o->dx);
    return TTB_EXIT_USAGE;
  }
  return 0;
}

static double shape(const void *ctx, int line, int mode, double x) {
  (void)line; /* one deck: every line has the beam's shape */
  return ttb_fe_shape((const ttb_fe_modes *)ctx, mode, x);
}

/* zeta[j] of each mode: the given ratio, or Rayleigh's. */
static int damping(const options *o, const ttb_fe_modes *md, double *zeta) {
  const double w1 = TWO_PI * o->f1, w2 = TWO_PI * o->f2;
  const double a = 2 * o->zeta * w1 * w2 / (w1 + w2), b = 2 * o->zeta / (w1 + w2);
  int j;
  for (j = 0; j < md->n; j++) {
    const double w = TWO_PI * md->f[j];
    zeta[j] = o->rayleigh ? a / (2 * w) + b * w / 2 : o->zeta;
    if (!(zeta[j] < 1)) {
      fprintf(stderr, "ttb: Rayleigh damping gives mode %d (%g Hz) the ratio %g, not below 1: "
              "fewer modes, or frequencies F1, F2 closer to theirs\n", j + 1, md->f[j], zeta[j]);
      return -1;
    }
  }
  return 0;
}

/* A note when the highest mode has fewer than 10 elements to its half-wave
   pi / beta, beta^4 = omega^2 mu / EI: its frequency errs by about
   (pi / N)^4 / 1440 (ttb_fe_beam.h). */
static void coarse_note(const options *o, const ttb_fe_modes *md) {
  const double w = TWO_PI * md->f[md->n - 1], beta = pow(w * w * o->mu / o->EI, 0.25);
  double l = 0, N;
  int s;
  for (s = 0; s < o->nspan; s++) l = fmax(l, o->span[s] / o->elements);
  N = PI / beta / l;
  if (N < 10)
    printf("note: mode %d has %.3g elements to its half-wave: its frequency errs by about %.2g "
           "(more --elements for less)\n", md->n, N, pow(PI / N, 4) / 1440);
}

int ttb_cmd_bridge_modes(int argc, char **argv) {
  options o;
  ttb_fe_beam b;
  ttb_fe_modes md;
  ttb_fileset fs;
  ttb_error err;
  double *zeta = NULL, *x = NULL, length, shortest;
  char mpath[8192], spath[8192], comment[512];
  long nx, i;
  int rc, s, j;
  memset(&o, 0, sizeof o);
  o.modes = 8, o.elements = 50, o.zeta = 0.02, o.out = "out";
  lines_option(&o, "--lines", "R,L");
  if (parse(argc, argv, &o, 1)) return 0;
  if ((rc = parse(argc, argv, &o, 0))) return rc;
  b.nspan = o.nspan, b.span = o.span, b.support = o.support, b.EI = o.EI, b.mu = o.mu;
  b.elements = o.elements;
  if (ttb_fe_beam_modes(&b, o.modes, &md, &err)) {
    fprintf(stderr, "ttb: %s\n", err.msg);
    return EXIT_FAILURE;
  }
  length = ttb_fe_beam_length(&b);
  for (s = 0, shortest = o.span[0]; s < o.nspan; s++) shortest = fmin(shortest, o.span[s]);
  if (o.dx == 0) o.dx = shortest / 400;
  if (!(ceil(length / o.dx) + 1 <= MAX_SAMPLES)) {
    fprintf(stderr, "ttb: --dx %g: %.3g samples over %g m, more than %d\n", o.dx,
            ceil(length / o.dx) + 1, length, MAX_SAMPLES);
    ttb_fe_modes_free(&md);
    return TTB_EXIT_USAGE;
  }
  nx = (long)ceil(length / o.dx) + 1;
  zeta = malloc(sizeof *zeta * (size_t)md.n);
  x = malloc(sizeof *x * (size_t)nx);
  rc = !zeta || !x ? (fprintf(stderr, "ttb: out of memory\n"), -1) : damping(&o, &md, zeta);
  if (rc == 0) {
    ttb_bridge_modal_data d = {md.n, md.f, md.m, zeta, o.nlines, o.lines, shape, &md};
    for (i = 0; i < nx; i++) x[i] = i == nx - 1 ? length : length * (double)i / (double)(nx - 1);
    snprintf(comment, sizeof comment, "ttb bridge-modes: %d span%s, %g m in all, EI %g N m^2, "
             "mu %g kg/m, %d elements per span", o.nspan, o.nspan > 1 ? "s" : "", length, o.EI,
             o.mu, o.elements);
    printf("%s\nmode     f [Hz]        m [kg]   zeta\n", comment);
    for (j = 0; j < md.n; j++)
      printf("%4d  %10.6g  %12.6g  %.4g\n", j + 1, md.f[j], md.m[j], zeta[j]);
    coarse_note(&o, &md);
    if ((rc = ttb_fileset_open(&fs, o.out, &err)) == 0) {
      if (ttb_fileset_path(&fs, "modes.csv", mpath, sizeof mpath) ||
          ttb_fileset_path(&fs, "shapes.csv", spath, sizeof spath))
        rc = ttb_fail(&err, TTB_EIO, "cannot write into %s", o.out);
      else
        rc = ttb_bridge_modes_write(mpath, spath, &d, x, nx, comment, &err);
      if (rc) ttb_fileset_abort(&fs);
      else rc = ttb_fileset_commit(&fs, NULL, &err);
    }
    if (rc) fprintf(stderr, "ttb: %s\n", err.msg);
    else printf("wrote %s/modes.csv and %s/shapes.csv (%ld positions, lines %s)\n", o.out, o.out,
                nx, o.lines_shown);
  }
  free(zeta);
  free(x);
  ttb_fe_modes_free(&md);
  return rc ? EXIT_FAILURE : 0;
}
