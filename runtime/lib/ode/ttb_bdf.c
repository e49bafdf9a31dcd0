/*
 * ttb_bdf.c: the bdf method, SUNDIALS' CVODE with variable-order (q = 1..5),
 * variable-step backward differentiation formulas
 *
 *     sum_{i=0..q} alpha_i x_{n-i} = h beta_0 F(t_n, x_n),
 *
 * each step's equation solved by Newton iterations whose matrix
 * I - gamma J (gamma = h beta_0, J = dF/dx the system's Jacobian) CVODE
 * refactorises only when gamma or J have drifted (its heuristics). The
 * matrix is factorised by KLU (SuiteSparse) over J's sparsity with the
 * diagonal added, or by dense LU for small systems, or when the system has
 * no Jacobian (J then by differences).
 *
 * The order is at most 2 unless asked otherwise: BDF1 and BDF2 are A-stable,
 * so a fast mode costs no steps however lightly it is damped, while orders
 * 3 to 5 are unstable near the imaginary axis, where the lightly damped
 * modes of a track and bridge lie (ttbi: wheelset modes at 166 Hz with 2 %
 * damping, an undamped lateral one); there BDF5 took 4 (ttbi) to 26 (ttbi,
 * k_H x 100) times the steps of BDF2 at the same tolerance (ttb run ttbi
 * --method bdf --max-order 5 --rtol 1e-3 --atol 1e-6), although CVODE's
 * stability-limit detection, on here, lowers the order when it notices.
 *
 * Why CVODE's BDF and not ARKODE's implicit Runge-Kutta (DIRK) methods, both
 * in libsundials-dev: on ttbi with a 100 times stiffer contact, outputs every
 * 1 ms, BDF2 at rtol 1e-3 met 0.1 % on the peaks in 0.13 s; ESDIRK4(3)6L
 * missed it at 1e-3 (1.5e-3) and took 0.80 s at 1e-4, TRBDF2 0.93 s,
 * ARK5(4)8L's DIRK 0.45 s. A DIRK step is 6 to 8 implicit stages, each a
 * Newton solve against the moving contact's time-dependent Jacobian, and on a
 * stiff forced oscillator (10 kHz, rtol 1e-4) ESDIRK4(3)6L's error was 250
 * times the tolerance, the stage-order reduction multistep methods lack.
 *
 * The error test is CVODE's: WRMS norm of the local error with weights
 * 1 / (rtol |x_i| + atol), as dopri5's. Outputs every out_dt come from
 * CVODE's interpolating polynomial (CV_NORMAL to each output time, t_end
 * the stop time, so F is never evaluated beyond it), with xdot = F(t, x)
 * evaluated there; with out_dt = 0 after every step (CV_ONE_STEP).
 *
 * Event functions (ttb_integrate.h) are CVODE's root functions: CVODE
 * locates their sign changes on its interpolant (to about 100 rounding
 * errors of t) and returns there, so that the next step starts at the
 * switch; the crossings are reported from CVODE's root information.
 *
 * Failures follow CVODE's callback convention: a blow-up in an iterate (NaN,
 * Inf, |x_i| > 1e100) and a recoverable model failure (rhs > 0) return 1,
 * and CVODE retries with a smaller step; rhs < 0 returns -1 and stops it.
 * CVODE's return flags become ttb statuses with the step, time and state
 * component.
 */
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunlinsol/sunlinsol_klu.h>
#include <sunmatrix/sunmatrix_dense.h>
#include <sunmatrix/sunmatrix_sparse.h>

#include "ttb_integrate.h"
#include "ttb_stepper.h"

/* The automatic linear solver is dense LU up to this many states: on
   three_mass (10 states) dense LU and KLU cost the same, on ttbi (112) KLU is
   6 times faster (ttb run MODEL --method bdf --linear-solver dense|sparse). */
#define DENSE_MAX 16

typedef struct bdf {
  ttb_eval e;
  const ttb_integrate_opts *o;
  double t_end, h_min;
  void *mem;          /* CVODE */
  SUNLinearSolver ls;
  N_Vector s1, s2;    /* scratch for the messages */
  int last;           /* status of the last evaluation, 0 when it succeeded */
  int last_in_jac;    /* ... and it was the Jacobian's */
  int sparse;         /* KLU, else dense LU */
  int njv;            /* entries of the system's Jacobian */
  double *jv;         /* their values, in jac_sparsity order */
  sunindextype nnz;   /* entries of J's pattern with the diagonal added */
  sunindextype *colptr, *rowval, *pos; /* that pattern; pos[k]: place of entry k */
  char msg[512];      /* CVODE's last error message */
  double *xdot;       /* scratch for the event functions */
  int *roots;         /* CVODE's root information */
  ttb_error *err;     /* for a failing event function */
  int event_rc;       /* its status */
} bdf;

/* The event functions as CVODE's root functions (they see F(t, y) too). */
static int cv_roots(realtype t, N_Vector y, realtype *g, void *user) {
  bdf *b = user;
  const ttb_events *ev = b->o->events;
  const double *x = N_VGetArrayPointer(y);
  if (ttb_eval_rhs(&b->e, t, x, b->xdot) ||
      (b->event_rc = ev->eval(ev->ctx, t, x, b->xdot, g, b->err))) {
    if (!b->event_rc) b->event_rc = ttb_fail(b->err, TTB_EMODEL, "%s: rhs failed at an event "
                                             "search, t = %.10g s", ttb_system_label(b->e.sys), t);
    return -1;
  }
  return 0;
}

/* The crossings CVODE returned at t, in the order of the functions. */
static int report_roots(bdf *b, double t, ttb_error *err) {
  const ttb_events *ev = b->o->events;
  int i, rc;
  CVodeGetRootInfo(b->mem, b->roots);
  for (i = 0; i < ev->n; i++)
    if (b->roots[i] && (rc = ev->crossed(ev->ctx, i, t, b->roots[i] > 0 ? 1 : -1, err)))
      return rc;
  return 0;
}

static int cv_rhs(realtype t, N_Vector y, N_Vector ydot, void *user) {
  bdf *b = user;
  int rc = ttb_eval_rhs(&b->e, t, N_VGetArrayPointer(y), N_VGetArrayPointer(ydot));
  b->last = rc;
  b->last_in_jac = 0;
  if (rc == 0) return 0;
  return rc == TTB_EMODEL && b->e.rc < 0 ? -1 : 1;
}

/* J = dF/dx at (t, y) into CVODE's matrix, from the system's sparse values. */
static int cv_jac(realtype t, N_Vector y, N_Vector fy, SUNMatrix J, void *user, N_Vector tmp1,
                  N_Vector tmp2, N_Vector tmp3) {
  bdf *b = user;
  const ttb_system *s = b->e.sys;
  const ttb_sparsity *sp = s->jac_sparsity;
  const double *x = N_VGetArrayPointer(y);
  const int n = s->nx;
  int rc, j, k;
  (void)fy, (void)tmp1, (void)tmp2, (void)tmp3;
  b->last_in_jac = 1;
  if ((b->last = ttb_eval_check(&b->e, t, x))) return 1;
  if ((rc = s->jac(t, x, NULL, b->jv, s->params))) {
    b->e.rc = rc;
    b->e.t = t;
    b->last = TTB_EMODEL;
    return rc < 0 ? -1 : 1;
  }
  if (b->sparse) {
    double *a = SUNSparseMatrix_Data(J);
    /* CVODE zeroes the pattern too before calling: it is written each time */
    memcpy(SUNSparseMatrix_IndexPointers(J), b->colptr, sizeof(sunindextype) * (size_t)(n + 1));
    memcpy(SUNSparseMatrix_IndexValues(J), b->rowval, sizeof(sunindextype) * (size_t)b->nnz);
    memset(a, 0, sizeof(double) * (size_t)b->nnz);
    for (k = 0; k < b->njv; k++) a[b->pos[k]] = b->jv[k];
  } else {
    double *a = SUNDenseMatrix_Data(J); /* column-major */
    memset(a, 0, sizeof(double) * (size_t)n * (size_t)n);
    for (j = 0; j < n; j++)
      for (k = sp->colind[j]; k < sp->colind[j + 1]; k++)
        a[sp->row[k] + (size_t)j * (size_t)n] = b->jv[k];
  }
  return 0;
}

/* CVODE's messages go into b->msg instead of stderr; its warnings are dropped. */
static void cv_error(int code, const char *module, const char *function, char *msg, void *user) {
  bdf *b = user;
  if (code < 0) snprintf(b->msg, sizeof b->msg, "%s %s: %s", module, function, msg);
}

/* The pattern of I - gamma J: the system's (rows ascending in each column)
   with the diagonal added where it is missing. */
static int build_pattern(bdf *b, const ttb_system *s, ttb_error *err) {
  const ttb_sparsity *sp = s->jac_sparsity;
  const int n = s->nx;
  sunindextype at = 0;
  int j, k;
  if (sp->nrow != n || sp->ncol != n)
    return ttb_fail(err, TTB_EINVAL, "%s: Jacobian sparsity is %d x %d for %d states",
                    ttb_system_label(s), sp->nrow, sp->ncol, n);
  b->njv = sp->colind[n];
  b->jv = malloc(sizeof(double) * (size_t)(b->njv + 1));
  b->colptr = malloc(sizeof(sunindextype) * ((size_t)n + 1 + (size_t)b->njv + (size_t)n +
                                             (size_t)b->njv + 1));
  if (!b->jv || !b->colptr)
    return ttb_fail(err, TTB_ENOMEM, "%s: out of memory for the Jacobian", ttb_system_label(s));
  b->rowval = b->colptr + n + 1;
  b->pos = b->rowval + b->njv + n;
  for (j = 0; j < n; j++) {
    int diag = 0;
    b->colptr[j] = at;
    for (k = sp->colind[j]; k < sp->colind[j + 1]; k++) {
      int r = sp->row[k];
      if (k > sp->colind[j] && r <= sp->row[k - 1])
        return ttb_fail(err, TTB_EINVAL,
                        "%s: Jacobian sparsity: rows of column %d are not ascending",
                        ttb_system_label(s), j);
      if (!diag && r > j) b->rowval[at++] = j;
      diag = diag || r >= j;
      b->pos[k] = at;
      b->rowval[at++] = r;
    }
    if (!diag) b->rowval[at++] = j;
  }
  b->colptr[n] = b->nnz = at;
  return 0;
}

/* State component with the largest weighted local error estimate. */
static int worst_component(void *mem, N_Vector v, N_Vector w) {
  const double *e = N_VGetArrayPointer(v), *ew = N_VGetArrayPointer(w);
  int i, worst = 0, n = (int)N_VGetLength(v);
  double big = -1.0;
  if (CVodeGetEstLocalErrors(mem, v) || CVodeGetErrWeights(mem, w)) return 0;
  for (i = 0; i < n; i++)
    if (!(fabs(e[i] * ew[i]) <= big)) {
      big = fabs(e[i] * ew[i]);
      worst = i;
      if (isnan(big)) break;
    }
  return worst;
}

/* The message for CVODE's return flag (< 0). */
static int fail(bdf *b, int flag, ttb_error *err) {
  const ttb_system *sys = b->e.sys;
  const ttb_integrate_opts *o = b->o;
  void *mem = b->mem;
  N_Vector s1 = b->s1;
  const char *label = ttb_system_label(sys);
  long nst = 0;
  double t = 0.0, h = 0.0;
  char advice[96], name[160], ctx[128];
  int i;
  CVodeGetNumSteps(mem, &nst);
  CVodeGetCurrentTime(mem, &t);
  CVodeGetCurrentStep(mem, &h);
  snprintf(advice, sizeof advice, "try tighter tolerances, e.g. --rtol %g", o->rtol / 10.0);
  if (b->last && (flag == CV_RHSFUNC_FAIL || flag == CV_FIRST_RHSFUNC_ERR ||
                  flag == CV_REPTD_RHSFUNC_ERR || flag == CV_UNREC_RHSFUNC_ERR ||
                  flag == CV_CONV_FAILURE || flag == CV_LSETUP_FAIL)) {
    if (b->last == TTB_EMODEL && b->last_in_jac) {
      snprintf(ctx, sizeof ctx, "(its Jacobian) at step %ld, t = %.10g s", nst + 1, b->e.t);
      return ttb_system_explain(sys, b->e.rc, ctx, err);
    }
    return ttb_eval_fail(&b->e, b->last, nst + 1, t, advice, err);
  }
  switch (flag) {
  case CV_ERR_FAILURE:
    i = worst_component(mem, s1, b->s2);
    if (CVodeGetDky(mem, t, 0, s1)) N_VConst(NAN, s1);
    return ttb_fail(err, TTB_ESTEP,
                    "%s: the error test failed repeatedly at step %ld, t = %.10g s, with step "
                    "size %g (h_min = %g); state component %s = %g has the largest error; the "
                    "solution may be singular here",
                    label, nst + 1, t, h, b->h_min,
                    ttb_system_state_name(sys, i, name, sizeof name), N_VGetArrayPointer(s1)[i]);
  case CV_CONV_FAILURE:
    return ttb_fail(err, TTB_ENOCONV,
                    "%s: the Newton iteration failed to converge repeatedly at step %ld, "
                    "t = %.10g s, with step size %g: the Jacobian may not be the rhs's, or the "
                    "solution is singular here; %s",
                    label, nst + 1, t, h, advice);
  case CV_LSETUP_FAIL:
  case CV_LSOLVE_FAIL:
    i = b->sparse ? (int)SUNLinSol_KLUGetCommon(b->ls)->singular_col
                  : (int)SUNLinSolLastFlag(b->ls) - 1;
    return ttb_fail(err, TTB_ESINGULAR,
                    "%s: the Newton matrix I - gamma J is singular at step %ld, t = %.10g s "
                    "(%s LU, column of state component %s)",
                    label, nst + 1, t, b->sparse ? "sparse" : "dense",
                    i >= 0 && i < sys->nx ? ttb_system_state_name(sys, i, name, sizeof name)
                                          : "unknown");
  case CV_TOO_MUCH_WORK:
    return ttb_fail(err, TTB_EMAXSTEP,
                    "%s: bdf: the step limit of %ld steps (--max-steps) reached at t = %.10g s "
                    "before t_end = %g s; raise --max-steps or loosen the tolerances",
                    label, ttb_integrate_max_steps(o), t, b->t_end);
  case CV_TOO_MUCH_ACC:
    return ttb_fail(err, TTB_EINVAL,
                    "%s: tolerances rtol %g, atol %g are too tight for double precision at "
                    "t = %.10g s",
                    label, o->rtol, o->atol, t);
  }
  return ttb_fail(err, TTB_EINVAL, "%s: CVODE failed (%s) at step %ld, t = %.10g s: %s", label,
                  CVodeGetReturnFlagName(flag), nst + 1, t, b->msg);
}

/* The linear solver for o on sys: KLU or dense LU (*sparse), or TTB_EINVAL. */
static int choose_solver(const ttb_system *sys, const ttb_integrate_opts *o, int *sparse,
                         ttb_error *err) {
  if (o->linear_solver == TTB_LINEAR_SPARSE && !sys->jac)
    return ttb_fail(err, TTB_EINVAL,
                    "%s has no Jacobian: method bdf needs the dense linear solver for it",
                    ttb_system_label(sys));
  *sparse = o->linear_solver == TTB_LINEAR_SPARSE ||
            (o->linear_solver == TTB_LINEAR_AUTO && sys->jac && sys->nx > DENSE_MAX);
  return 0;
}

/* CVODE set up for b's system from (t0, y), the linear solver b->ls over
   *a; non-zero when a call failed. */
static int setup(bdf *b, N_Vector y, double t0, SUNContext sun, SUNMatrix *a) {
  const ttb_system *sys = b->e.sys;
  const ttb_integrate_opts *o = b->o;
  void *mem = b->mem;
  int n = sys->nx;
  if (CVodeSetErrHandlerFn(mem, cv_error, b) || CVodeInit(mem, cv_rhs, t0, y) ||
      CVodeSStolerances(mem, o->rtol, o->atol) || CVodeSetUserData(mem, b) ||
      CVodeSetStopTime(mem, b->t_end) || CVodeSetMinStep(mem, b->h_min) ||
      CVodeSetMaxStep(mem, o->h_max > 0.0 ? o->h_max : b->t_end - t0) ||
      CVodeSetMaxOrd(mem, o->max_order > 0 ? o->max_order : TTB_BDF_ORDER) ||
      CVodeSetStabLimDet(mem, SUNTRUE) || (o->dt > 0.0 && CVodeSetInitStep(mem, o->dt)))
    return -1;
  *a = b->sparse ? SUNSparseMatrix(n, n, b->nnz, CSC_MAT, sun) : SUNDenseMatrix(n, n, sun);
  if (!*a) return -1;
  b->ls = b->sparse ? SUNLinSol_KLU(y, *a, sun) : SUNLinSol_Dense(y, *a, sun);
  if (!b->ls || CVodeSetLinearSolver(mem, b->ls, *a)) return -1;
  if (sys->jac && CVodeSetJacFn(mem, cv_jac)) return -1;
  return o->events && o->events->n > 0 ? CVodeRootInit(mem, o->events->n, cv_roots) : 0;
}

/* Hands the solution to out at every output time, or after every step with
   out_dt = 0, with xdot = F(t, x) (xdot: nx scratch). */
static int march(bdf *b, N_Vector y, double *xdot, double t0, ttb_output_fn out, void *ctx,
                 ttb_error *err) {
  const ttb_integrate_opts *o = b->o;
  const long nout = o->out_dt > 0.0 ? ttb_output_count(t0, b->t_end, o->out_dt) : 0;
  double *x = N_VGetArrayPointer(y), t = t0;
  long j, nst = 0;
  int rc, flag;
  char advice[96];
  for (j = 1; t < b->t_end; j++) {
    double tout = nout ? ttb_output_time(t0, b->t_end, o->out_dt, j, nout) : b->t_end;
    CVodeGetNumSteps(b->mem, &nst);
    if (nst >= ttb_integrate_max_steps(o)) return fail(b, CV_TOO_MUCH_WORK, err);
    CVodeSetMaxNumSteps(b->mem, ttb_integrate_max_steps(o) - nst);
    if ((flag = CVode(b->mem, tout, y, &t, nout ? CV_NORMAL : CV_ONE_STEP)) < 0)
      return b->event_rc ? b->event_rc : fail(b, flag, err);
    if (flag == CV_ROOT_RETURN) {
      if ((rc = report_roots(b, t, err))) return rc;
      if (nout) { /* the output time is still ahead */
        j--;
        continue;
      }
    }
    if (flag == CV_TSTOP_RETURN || (nout && j == nout)) t = b->t_end;
    if ((rc = ttb_eval_rhs(&b->e, t, x, xdot))) {
      snprintf(advice, sizeof advice, "try tighter tolerances, e.g. --rtol %g", o->rtol / 10.0);
      CVodeGetNumSteps(b->mem, &nst);
      return ttb_eval_fail(&b->e, rc, nst, t, advice, err);
    }
    if ((rc = out(ctx, t, x, xdot, err))) return rc;
  }
  return 0;
}

static int bdf_integrate(const ttb_system *sys, double t0, const double *x0, double t_end,
                         const ttb_integrate_opts *o, ttb_output_fn out, void *ctx,
                         ttb_integrate_stats *stats, ttb_error *err) {
  const int n = sys->nx;
  bdf b;
  SUNContext sun = NULL;
  N_Vector y = NULL;
  SUNMatrix a = NULL;
  double *buf = NULL;
  int rc;

  memset(&b, 0, sizeof b);
  b.e.sys = sys;
  b.e.nx = n;
  b.o = o;
  b.t_end = t_end;
  b.h_min = o->h_min > 0.0 ? o->h_min : ttb_default_h_min(t0, t_end);
  b.err = err;
  if (o->events && o->events->n > 0 &&
      (!(b.xdot = malloc(sizeof(double) * (size_t)n)) ||
       !(b.roots = malloc(sizeof(int) * (size_t)o->events->n)))) {
    free(b.xdot);
    return ttb_fail(err, TTB_ENOMEM, "%s: out of memory for method bdf", ttb_system_label(sys));
  }
  if ((rc = choose_solver(sys, o, &b.sparse, err))) return rc;
  if (sys->jac && (rc = build_pattern(&b, sys, err))) goto done;
  if (!(buf = malloc(sizeof(double) * 2 * (size_t)n)) || SUNContext_Create(NULL, &sun) ||
      !(y = N_VMake_Serial(n, buf, sun)) || !(b.s1 = N_VNew_Serial(n, sun)) ||
      !(b.s2 = N_VNew_Serial(n, sun))) {
    rc = ttb_fail(err, TTB_ENOMEM, "%s: out of memory for method bdf", ttb_system_label(sys));
    goto done;
  }
  memcpy(buf, x0, sizeof(double) * (size_t)n);
  if ((rc = ttb_eval_rhs(&b.e, t0, buf, buf + n))) {
    rc = ttb_eval_fail(&b.e, rc, 0, t0, "the initial state is not finite", err);
    goto done;
  }
  if ((rc = out(ctx, t0, buf, buf + n, err))) goto done;
  if (!(b.mem = CVodeCreate(CV_BDF, sun)) || setup(&b, y, t0, sun, &a)) {
    rc = ttb_fail(err, TTB_ENOMEM, "%s: method bdf cannot be set up: %s", ttb_system_label(sys),
                  b.msg[0] ? b.msg : "out of memory");
    goto done;
  }
  rc = march(&b, y, buf + n, t0, out, ctx, err);
done:
  if (stats) {
    long netf = 0, ncfn = 0;
    memset(stats, 0, sizeof *stats);
    stats->nrhs = b.e.nrhs;
    stats->t = rc ? t0 : t_end;
    if (b.mem) {
      CVodeGetNumSteps(b.mem, &stats->steps);
      CVodeGetNumErrTestFails(b.mem, &netf);
      CVodeGetNumNonlinSolvConvFails(b.mem, &ncfn);
      stats->rejected = netf + ncfn;
      CVodeGetNumJacEvals(b.mem, &stats->njac);
      CVodeGetNumLinSolvSetups(b.mem, &stats->nsetup);
      if (rc) CVodeGetCurrentTime(b.mem, &stats->t);
    }
  }
  CVodeFree(&b.mem);
  if (b.ls) SUNLinSolFree(b.ls);
  if (a) SUNMatDestroy(a);
  if (y) N_VDestroy(y);
  if (b.s1) N_VDestroy(b.s1);
  if (b.s2) N_VDestroy(b.s2);
  if (sun) SUNContext_Free(&sun);
  free(buf);
  free(b.jv);
  free(b.colptr);
  free(b.xdot);
  free(b.roots);
  return rc;
}

static const ttb_stepper_type bdf_type = {"bdf", 5, 1, 0, NULL, NULL, bdf_integrate, 0.0, NULL, NULL};
const ttb_stepper_type *const ttb_bdf = &bdf_type;
