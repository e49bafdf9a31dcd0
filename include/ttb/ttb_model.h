/*
 * ttb_model.h: the descriptor through which the runtime knows a model.
 *
 * The generator (ttbgen) emits, for every model, one constant `ttb_model`
 * named `<model>_model` and the functions it points to. Integrators, the
 * static-equilibrium solver, writers, sweeps and the fitter see a model only
 * through this struct; none of them knows which physics it integrates.
 *
 * State layout: x = [q_0 .. q_{nq-1}, dq_0/dt .. dq_{nq-1}/dt], nx = 2 nq.
 * The model is the first-order system dx/dt = F(t, x; p) obtained from
 * M(t, q; p) q'' = f(t, q, q'; p).
 *
 * Calling convention (after SUNDIALS and CasADi generated code):
 *  - every function returns 0 on success, > 0 for a recoverable failure at
 *    this point (e.g. a state-dependent mass matrix that is singular here),
 *    < 0 for a fatal one; see ttb_status.
 *  - `p` holds all np parameters (defaults in param_defaults);
 *    `w` is the work array of nwork doubles filled by precompute(p, w) once per
 *    parameter set (parameter-only subexpressions, factorised constant mass
 *    matrix); every other function reads it and never writes it, so one w may be
 *    shared by concurrent evaluations.
 *  - a NULL output pointer means "not wanted".
 *  - sparse matrices are compressed-column (CSC): nrow, ncol, colind[ncol+1],
 *    row[nnz]; values in the same order.
 */
#ifndef TTB_MODEL_H
#define TTB_MODEL_H

#ifdef __cplusplus
extern "C" {
#endif

#define TTB_MODEL_ABI 6 /* bumped whenever this struct changes */

/* precompute's return for a substructure property out of its range. */
#define TTB_PRECOMPUTE_PROPERTY (-2)

typedef struct ttb_sparsity {
  int nrow, ncol;
  const int *colind; /* ncol + 1 entries */
  const int *row;    /* colind[ncol] entries */
} ttb_sparsity;

/* What the mass matrix depends on, decided by the generator. How it is solved
   is told by mass_rank: 0 for a full factorisation (once in precompute when
   constant, at every evaluation otherwise), r > 0 for M = M0(p) + V V^T with
   M0 factorised once and V of r columns (a low-rank, Woodbury update). */
typedef enum ttb_mass_kind {
  TTB_MASS_CONSTANT = 0, /* M(p)                 */
  TTB_MASS_TIME = 1,     /* M(t; p)              */
  TTB_MASS_STATE = 2     /* M(t, q; p)           */
} ttb_mass_kind;

typedef struct ttb_model {
  int abi;            /* TTB_MODEL_ABI of the generator that emitted it */
  const char *name;   /* model name, a C identifier                      */
  const char *source; /* the model file it was generated from            */
  const char *hash;   /* content hash of the model and library sources   */

  int nq, nx, np, nfit, ny, nwork;
  ttb_mass_kind mass_kind;
  int mass_rank; /* columns of the low-rank update V, 0 when none */

  const char *const *coord_names;  /* nq */
  const char *const *coord_units;  /* nq */
  const char *const *coord_descr;  /* nq, one line each ("" when none) */
  const char *const *param_names;  /* np */
  const char *const *param_units;  /* np */
  const char *const *param_descr;  /* np, one line each */
  const double *param_defaults;    /* np */
  const int *fit_params;           /* nfit indices into p: parameters marked fit = true */
  const char *const *output_names; /* ny */
  const char *const *output_units; /* ny */
  const int *output_relative;      /* ny flags: report as change from the initial value */
  const int *output_event;         /* ny flags: an event function of the state (no q''),
                                      its zero crossings located (ttb_integrate.h) */

  int ninput;     /* inputs: functions of position (e.g. a rail irregularity) */
  int input_base; /* w[input_base + k] holds the offset in w of input k's table
                     (ttb_spline.h), 0 for none: the input is then zero */
  const char *const *input_names;  /* ninput */
  const char *const *input_units;  /* ninput */
  const char *const *input_descr;  /* ninput, one line each */
  int nreport;                     /* derived quantities of the parameters alone */
  const char *const *report_names; /* nreport */
  const char *const *report_units; /* nreport */
  int narg;                        /* structural arguments: arg() in the model file */
  const char *const *arg_names;    /* narg */
  const double *arg_values;        /* narg, the values it was generated with */
  const char *const *arg_descr;    /* narg, one line each */

  const ttb_sparsity *jac_x_sparsity;  /* nx x nx pattern of dF/dx          */
  const ttb_sparsity *stiff_sparsity;  /* nq x nq pattern of dg/dq (static)  */

  /* Default end time of a run for parameters p; NULL when the model names none. */
  int (*duration)(const double *p, double *t_end);
  /* Fill w from p. Returns 1 + k when the constant mass matrix is not positive
     definite, k being the coordinate whose pivot failed;
     TTB_PRECOMPUTE_PROPERTY when a substructure's property is not finite or
     a stiffness or damping is negative (ttb_subsys.h). */
  int (*precompute)(const double *p, double *w);
  /* xdot = F(t, x). A state-dependent mass matrix that is not positive definite
     at x returns 1 + k, k the coordinate whose pivot failed. */
  int (*rhs)(double t, const double *x, const double *p, const double *w, double *xdot);
  /* jac = dF/dx values in jac_x_sparsity order; xdot optionally F itself. */
  int (*jac_x)(double t, const double *x, const double *p, const double *w, double *xdot,
               double *jac);
  /* jac = dF/dp_fit, dense nx x nfit, column-major. */
  int (*jac_p)(double t, const double *x, const double *p, const double *w, double *jac);
  /* y = outputs; xdot = F(t, x) as returned by rhs (outputs may use q''). */
  int (*outputs)(double t, const double *x, const double *xdot, const double *p,
                 const double *w, double *y);
  /* Output sensitivities, dense column-major, each NULL when not wanted:
     Jx = dy/dx (ny x nx), Ja = dy/dq'' (ny x nq), Jp = dy/dp_fit (ny x nfit);
     the total derivative of an output along a trajectory is
     Jx dx + Ja dq'' + Jp dp. */
  int (*outputs_jac)(double t, const double *x, const double *xdot, const double *p,
                     const double *w, double *Jx, double *Ja, double *Jp);
  /* G = dg/dp_fit of the static residual, dense nq x nfit, column-major;
     NULL when no parameter is marked fit. */
  int (*static_jac_p)(double t, const double *q, const double *p, const double *w, double *G);
  /* M = the mass matrix at (t, q), dense nq x nq, column-major. */
  int (*mass)(double t, const double *q, const double *p, const double *w, double *M);
  /* r = the derived quantities (report() in the model file); NULL when none. */
  int (*reports)(const double *p, double *r);
  /* Static equilibrium residual g(q) = dV/dq - Q(t, q, q' = 0) and its Jacobian
     K = dg/dq (values in stiff_sparsity order); either output may be NULL. */
  int (*static_residual)(double t, const double *q, const double *p, const double *w,
                         double *g, double *K);
} ttb_model;

#ifdef __cplusplus
}
#endif
#endif
