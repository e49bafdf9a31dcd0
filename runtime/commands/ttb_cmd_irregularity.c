/* ttb_cmd_irregularity.c: `ttb irregularity [options]`, seeded random rail
   profiles of a track spectrum (ttb_irregularity.h) and their realised
   spectrum over the target (ttb_psd.h, ttb_spectrum_plot.h). */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "ttb_cli.h"
#include "ttb_commands.h"
#include "ttb_fs.h"
#include "ttb_irregularity.h"
#include "ttb_psd.h"
#include "ttb_rails.h"
#include "ttb_spectrum_plot.h"

#define TWO_PI 6.283185307179586
#define TARGET_POINTS 400 /* of the target curve in the figure */

static const char head[] =
    "usage: ttb irregularity [options]\n"
    "  writes random vertical profiles of the right and left rails, x from X to X + L,\n"
    "  as FILE.csv (x [m], zeta_R [m], zeta_L [m]: what ttb run --input reads) and\n"
    "  FILE.png, their spectrum (Welch's averaged periodogram) over the target one.\n"
    "  Each is r(x) = sum_k a_k cos(W_k x - phi_k), a_k = sqrt(2 G(W_k) dW) (eq. 10; G\n"
    "  integrated over each line's share of the band), over the lines W_k = k dW in the\n"
    "  band, phases from the seed (the same on every machine).\n";

typedef struct options {
  ttb_rails r; /* the spectrum and rails' options (ttb_rails.h, shared with ttb sweep) */
  const char *out;
  int no_plot;
} options;

/* A spectrum or rails option (ttb_rails_option) into the ttb_rails *r. */
static int rails_option(void *r, const char *opt, const char *value) {
  ttb_error err;
  if (ttb_rails_option(r, opt + 2, value, opt, &err)) return ttb_cli_usage("%s", err.msg);
  return 0;
}

/* With help: 1 when argv holds --help (the usage printed), else 0. Without:
   argv's options into o, and 0 or the exit status (printed). */
static int parse(int argc, char **argv, options *o, int help) {
  const ttb_option table[] = {
      TTB_OPTION_CALL("--spectrum", &o->r, rails_option,
       "  --spectrum S       one-sided G(W) [m^2/(rad/m)], W in rad/m (docs/irregularity.md):\n"
       "                       paper        the paper's eq. 10, G = 2 A_r (W/w_0)^-2, w_0 = 1/(2 pi)\n"
       "                                    rad/m, A_r = 7.959e-6 (the german-low level)\n"
       "                       german-low   high-speed lines, low interference (the default):\n"
       "                                    G = A_v W_c^2 / ((W^2 + W_r^2)(W^2 + W_c^2)),\n"
       "                                    A_v = 4.032e-7 m^2 rad/m, W_c = 0.8246, W_r = 0.0206\n"
       "                       german-high  the same with A_v = 1.080e-6 m^2 rad/m\n"
       "                       fra1..fra6   US FRA track classes, G = 0.25 A_v W_c^2 / (W^2 (W^2 +\n"
       "                                    W_c^2)), W_c = 0.8245, A_v = 1.2107 .. 0.0339 cm^2 rad/m\n"),
      TTB_OPTION_CALL("--amplitude", &o->r, rails_option,
       "  --amplitude A      the spectrum's A_r [m^2/(rad/m)] or A_v [m^2 rad/m] instead\n"),
      TTB_OPTION_CALL("--band", &o->r, rails_option,
       "  --band A:B         wavelengths from A to B m (default 1:120)\n"),
      TTB_OPTION_CALL("--from", &o->r, rails_option,
       "  --from X           first position [m] (default 0)\n"),
      TTB_OPTION_CALL("--length", &o->r, rails_option, "  --length L         [m] (default 200)\n"),
      TTB_OPTION_CALL("--dx", &o->r, rails_option,
       "  --dx H             spacing [m] (default 0.05: 20 points to the shortest wavelength\n"
       "                     keep the spline's curvature, which ttbi_rigid uses, within 1 %)\n"),
      TTB_OPTION_CALL("--seed", &o->r, rails_option,
       "  --seed N           0 to 2^64 - 1 (default 1)\n"),
      TTB_OPTION_CALL("--correlation", &o->r, rails_option,
       "  --correlation R    of the left rail with the right, -1 to 1 (default 0: independent\n"
       "                     rails; 1: identical)\n"),
      TTB_OPTION_CALL("--names", &o->r, rails_option,
       "  --names R[,L]      the columns (default zeta_R,zeta_L; one name: one rail; two\n"
       "                     distinct names, not x)\n"),
      TTB_OPTION_STRING("--out", &o->out,
       "  --out FILE.csv     (default out/irregularity.csv; FILE.png beside it)\n"),
      TTB_OPTION_FLAG("--no-plot", &o->no_plot,
       "  --no-plot          write no figure (an older FILE.png is removed)\n"),
  };
  ttb_error err;
  int i, rc;
  if (help) return ttb_options_help(argc, argv, head, table, TTB_OPTIONS(table), NULL);
  if ((rc = ttb_options_parse(table, TTB_OPTIONS(table), argc, argv, NULL, 0))) return rc;
  if (ttb_rails_check(&o->r, &err)) return ttb_cli_usage("%s", err.msg);
  for (i = 0; i < o->r.nrails; i++)
    if (strcmp(o->r.names[i], "x") == 0)
      return ttb_cli_usage("%s", "--names: x is the file's position column: call the rails "
                           "otherwise");
  return 0;
}

/* The figure: the target over the band, each rail's estimate (segments as
   long as the profile allows, at least the longest wavelength, at most a
   quarter of it when it is longer). */
static int figure(const char *path, const options *o, const ttb_irregularity *r,
                  ttb_error *err) {
  const int nrails = o->r.nrails;
  const double lo = TWO_PI / o->r.g.lambda_max, hi = TWO_PI / o->r.g.lambda_min;
  double W[TARGET_POINTS], G[TARGET_POINTS];
  long seg = (long)fmin((double)r->n, fmax((double)r->n / 4, o->r.g.lambda_max / r->dx)) / 2 * 2;
  ttb_spectrum_curve c[3];
  ttb_psd psd[2];
  char labels[2][128], title[512];
  int k, rc = 0, made = 0;
  for (k = 0; k < TARGET_POINTS; k++) {
    W[k] = lo * pow(hi / lo, (double)k / (TARGET_POINTS - 1));
    G[k] = ttb_spectrum_psd(&o->r.g.spectrum, W[k]);
  }
  c[0].label = "target", c[0].omega = W, c[0].G = G, c[0].n = TARGET_POINTS, c[0].dots = 0;
  for (k = 0; k < nrails && rc == 0; k++, made++) {
    if ((rc = ttb_psd_welch(r->rail[k], r->n, r->dx, seg, &psd[k], err))) break;
    snprintf(labels[k], sizeof labels[k], "%s, Welch: %ld segment%s of %g m", o->r.names[k],
             psd[k].segments, psd[k].segments == 1 ? "" : "s", (double)seg * r->dx);
    c[k + 1].label = labels[k], c[k + 1].omega = psd[k].omega, c[k + 1].G = psd[k].G;
    c[k + 1].n = psd[k].nfreq, c[k + 1].dots = 1;
  }
  snprintf(title, sizeof title, "spectrum %s (%s = %.4g), band %g to %g m, %ld lines, seed %llu",
           o->r.g.spectrum.name, o->r.g.spectrum.family == TTB_SPECTRUM_PAPER ? "A_r" : "A_v",
           o->r.g.spectrum.A, o->r.g.lambda_min, o->r.g.lambda_max, r->k_hi - r->k_lo + 1,
           (unsigned long long)o->r.g.seed);
  if (rc == 0) rc = ttb_spectrum_plot(path, title, "m^2/(rad/m)", c, 1 + nrails, lo / 2, hi * 2, err);
  for (k = 0; k < made; k++) ttb_psd_free(&psd[k]);
  return rc;
}

/* dir and stem of the output file "dir/stem.csv". */
static int output_names(const char *out, char *dir, char *csv, char *png, size_t size) {
  const char *slash = strrchr(out, '/'), *base = slash ? slash + 1 : out;
  size_t n = strlen(base);
  if (n < 5 || strcmp(base + n - 4, ".csv") != 0 || n + 1 > size) return -1;
  snprintf(dir, size, "%.*s", slash ? (int)(slash - out) : 1, slash ? out : ".");
  if (!dir[0]) snprintf(dir, size, "/");
  snprintf(csv, size, "%s", base);
  snprintf(png, size, "%.*s.png", (int)(n - 4), base);
  return 0;
}

int ttb_cmd_irregularity(int argc, char **argv) {
  options o;
  ttb_irregularity r;
  ttb_fileset fs;
  ttb_error err;
  char dir[4096], csv[256], png[256], path[8192], text[512];
  const char *names[2] = {o.r.names[0], o.r.names[1]}, *stale[] = {png, NULL};
  int rc;
  double lo, hi;
  memset(&o, 0, sizeof o);
  ttb_rails_defaults(&o.r);
  o.out = "out/irregularity.csv";
  if (parse(argc, argv, &o, 1)) return 0;
  if ((rc = parse(argc, argv, &o, 0))) return rc;
  if (output_names(o.out, dir, csv, png, sizeof csv))
    return ttb_cli_usage("--out takes a file name ending in .csv, got '%s'", o.out);
  if (ttb_irregularity_generate(&o.r.g, &r, &err)) {
    fprintf(stderr, "ttb: %s\n", err.msg);
    return EXIT_FAILURE;
  }
  lo = TWO_PI / o.r.g.lambda_max, hi = TWO_PI / o.r.g.lambda_min;
  printf("%s\n", ttb_spectrum_describe(&o.r.g.spectrum, text, sizeof text));
  printf("band %g to %g m (W = %.6g to %.6g rad/m): N = %ld lines W_k = k dW, k = %ld to %ld, "
         "dW = %.6g rad/m (the profile repeats every %g m)\n", o.r.g.lambda_min, o.r.g.lambda_max,
         lo, hi, r.k_hi - r.k_lo + 1, r.k_lo, r.k_hi, r.domega, r.period);
  printf("RMS: %.4g mm over the band (the spectrum's integral, which the lines carry over a "
         "period)\n", 1e3 * sqrt(r.variance));
  if (o.r.g.dx > o.r.g.lambda_min / 20)
    printf("note: %g points to the shortest wavelength: the profile's spline curvature errs up to "
           "%.2g %% there (ttbi_rigid reads it; --dx %g for 1 %%)\n", o.r.g.lambda_min / o.r.g.dx,
           100 * pow(TWO_PI * o.r.g.dx / o.r.g.lambda_min, 2) / 12, o.r.g.lambda_min / 20);
  if ((rc = ttb_fileset_open(&fs, dir, &err)) == 0) {
    if (ttb_fileset_path(&fs, csv, path, sizeof path) ||
        (rc = ttb_irregularity_write(path, &o.r.g, &r, names, o.r.nrails, &err)))
      rc = rc ? rc : ttb_fail(&err, TTB_EIO, "cannot write into %s", dir);
    if (!rc && !o.no_plot && !ttb_fileset_path(&fs, png, path, sizeof path)) {
      rc = figure(path, &o, &r, &err);
      if (rc == TTB_ENOGNUPLOT) {
        fprintf(stderr, "warning: %s\n", err.msg);
        rc = 0, o.no_plot = 1;
      }
    }
    if (rc) ttb_fileset_abort(&fs);
    else rc = ttb_fileset_commit(&fs, stale, &err);
  }
  if (!rc) printf("wrote %s/%s (%ld positions from x = %g m, %s)\n", dir, csv, r.n, r.x0,
                  o.r.nrails == 2 ? "both rails" : "one rail");
  if (!rc && !o.no_plot) printf("wrote %s/%s\n", dir, png);
  ttb_irregularity_free(&r);
  if (rc) {
    fprintf(stderr, "ttb: %s\n", err.msg);
    return EXIT_FAILURE;
  }
  return 0;
}
