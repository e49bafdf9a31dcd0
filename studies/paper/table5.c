/*
 * table5.c: the paper's Table 5: the first four natural frequencies of the
 * right and left bridge beams and the critical speeds, with the magnetic field.
 *
 * Problem (docs/model.md, models/ttb/ttbi/system.lua, generated/ttbi.c).
 *   Bare simply supported beam of span L, E_b I_b, mu_b in a longitudinal
 *   field of dimensionless intensity H_m (paper eqs. 6-9):
 *     omega_j^2 = [E_b I_b (j pi/L)^4 + kappa_m (j pi/L)^2] / mu_b,
 *     kappa_m = H_m D_b / L^2,  D_b = E_b h^3 / (12 (1 - nu^2)),
 *     v_cr,j = d f_j (i = 1),  d = 2 l_b + 2 l_w = 20 m,
 *   the model's reports f_R1..4, vcr_R1..4, f_L1..4, vcr_L1..4. Beside them,
 *   the frequencies of the assembled track-bridge system of one side (rail,
 *   sleeper and ballast layers on the beam, 16 coordinates of ttbi, the rest
 *   held at the static equilibrium with the train before the bridge):
 *     K phi = omega^2 M phi,
 *   the mode j being the one with the largest share of its kinetic energy in
 *   the beam's mode-j coordinate bridge_<side>_qj; v_cr = d f of it. The
 *   track's mass lowers the frequencies by some 3 %.
 *   H_m = 0, 5, 10, 20, 30; the paper's values (H_m = 0) beside ours.
 *
 * Usage: table5 [output directory]   (default out/table5)
 *   writes table5.csv and prints the table.
 */
#define _XOPEN_SOURCE 700 /* M_PI */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "study.h"
#include "ttb_fs.h"
#include "ttbi.h"

#define NFIELD 5
#define NMODE 4
#define NSIDE 2

static const double field[NFIELD] = {0, 5, 10, 20, 30};

/* Per side: its name in the model, its beam, the paper's Table 5 (H_m = 0). */
typedef struct side {
  const char *tag, *beam, *keep;
  double f_paper[NMODE], vcr_paper[NMODE];
} side;

static const side sides[NSIDE] = {
    {"R", "right", "rail_R_*,sleeper_R_*,ballast_R_*,bridge_R_*",
     {0.91, 3.62, 8.14, 14.46}, {18.08, 72.32, 162.72, 289.28}},
    {"L", "left", "rail_L_*,sleeper_L_*,ballast_L_*,bridge_L_*",
     {0.94, 3.75, 8.43, 14.99}, {18.73, 74.93, 168.59, 299.72}},
};

typedef struct entry {
  double f, vcr;          /* bare beam (reports) */
  double f_sys, share;    /* assembled track-bridge mode, its beam-mode energy share */
} entry;

/* The assembled system's mode with the largest kinetic energy share in coordinate
   `coord`: its frequency [Hz] and that share. */
static int dominated_mode(const ttb_instance *in, const char *keep, const char *coord,
                          double *f, double *share, ttb_error *err) {
  int nq = in->model->nq, n, i, j, best = -1, rc;
  int *idx = malloc(sizeof(int) * (size_t)nq);
  double *om2 = malloc(sizeof(double) * (size_t)nq);
  double *sh = malloc(sizeof(double) * (size_t)nq * nq);
  if (!idx || !om2 || !sh) rc = ttb_fail(err, TTB_ENOMEM, "out of memory");
  else rc = study_modes(in, keep, &n, om2, sh, idx, err);
  for (j = 0; rc == 0 && j < n && strcmp(in->model->coord_names[idx[j]], coord) != 0; j++) {}
  if (rc == 0 && j == n) rc = ttb_fail(err, TTB_EINVAL, "%s is not among %s", coord, keep);
  for (i = 0; rc == 0 && i < n; i++)
    if (best < 0 || sh[n * i + j] > sh[n * best + j]) best = i;
  if (rc == 0) {
    *f = sqrt(om2[best]) / (2 * M_PI);
    *share = sh[n * best + j];
  }
  free(idx), free(om2), free(sh);
  return rc;
}

/* Table entries of every side and mode at intensity hm. */
static int compute(double hm, entry e[NSIDE][NMODE], ttb_error *err) {
  static const char *const names[1] = {"H_m"};
  ttb_instance *in;
  char name[32];
  int s, j, rc = 0;
  if (!(in = study_instance(&ttbi_model, names, &hm, 1, 1, err))) return err->status;
  for (s = 0; s < NSIDE && rc == 0; s++)
    for (j = 0; j < NMODE && rc == 0; j++) {
      snprintf(name, sizeof name, "f_%s%d", sides[s].tag, j + 1);
      if ((rc = ttb_instance_report(in, name, &e[s][j].f, err))) break;
      snprintf(name, sizeof name, "vcr_%s%d", sides[s].tag, j + 1);
      if ((rc = ttb_instance_report(in, name, &e[s][j].vcr, err))) break;
      snprintf(name, sizeof name, "bridge_%s_q%d", sides[s].tag, j + 1);
      rc = dominated_mode(in, sides[s].keep, name, &e[s][j].f_sys, &e[s][j].share, err);
    }
  ttb_instance_free(in);
  return rc;
}

int main(int argc, char **argv) {
  const char *dir = argc > 1 ? argv[1] : "out/table5";
  static entry e[NFIELD][NSIDE][NMODE];
  char path[4096];
  ttb_atomic a;
  ttb_error err;
  int h, s, j, rc = 0;

  for (h = 0; h < NFIELD && rc == 0; h++) rc = compute(field[h], e[h], &err);
  if (rc || (rc = ttb_mkdirs(dir, &err))) goto done;
  snprintf(path, sizeof path, "%s/table5.csv", dir);
  if ((rc = ttb_atomic_open(&a, path, &err))) goto done;
  fputs("hm,beam,mode,f_bare [Hz],vcr_bare [m/s],f_paper [Hz],vcr_paper [m/s],"
        "f_track_bridge [Hz],vcr_track_bridge [m/s],beam_mode_energy_share\n", a.fp);
  printf("Table 5: bridge beam frequencies f_j and critical speeds v_cr,j = d f_j, d = 20 m\n"
         "bare: the beam alone (reports); track-bridge: rail, sleepers, ballast and beam of one "
         "side (ttb_modes)\n");
  for (h = 0; h < NFIELD; h++) {
    printf("\nH_m = %g\n  %-5s %4s %10s %8s %12s %8s %16s %18s %6s\n", field[h], "beam", "mode",
           "f bare", "(paper)", "v_cr bare", "(paper)", "f track-bridge", "v_cr track-bridge",
           "share");
    for (s = 0; s < NSIDE; s++)
      for (j = 0; j < NMODE; j++) {
        const entry *x = &e[h][s][j];
        double d = x->vcr / x->f, fp = sides[s].f_paper[j], vp = sides[s].vcr_paper[j];
        char fps[16] = "-", vps[16] = "-";
        if (h == 0) {
          snprintf(fps, sizeof fps, "%g", fp);
          snprintf(vps, sizeof vps, "%g", vp);
        }
        fprintf(a.fp, "%g,%s,%d,%.10g,%.10g,%s,%s,%.10g,%.10g,%.4f\n", field[h], sides[s].beam,
                j + 1, x->f, x->vcr, h ? "" : fps, h ? "" : vps, x->f_sys, d * x->f_sys,
                x->share);
        printf("  %-5s %4d %10.4f %8s %12.3f %8s %16.4f %18.3f %5.0f%%\n", sides[s].beam, j + 1,
               x->f, fps, x->vcr, vps, x->f_sys, d * x->f_sys, 100 * x->share);
      }
  }
  if ((rc = ttb_atomic_commit(&a, &err))) goto done;
  printf("\nwrote %s\n", path);
done:
  if (rc) fprintf(stderr, "table5: %s\n", err.msg);
  return rc ? 1 : 0;
}
