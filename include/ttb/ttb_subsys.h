/*
 * ttb_subsys.h: a model with linear substructures (ttb_substructure.h),
 * composed at run time from its generated core and the sparse kernels.
 *
 * The generator emits the core: the equations of the model's own
 * coordinates q_g (the vehicle, the couplings, the nonlinear parts), in which
 * every field point z_k (a substructure's deflection, slope or curvature at
 * a moving or fixed position x_k(t), of its DOFs' values, velocities or
 * accelerations) is a known value, and the forces lam_k the core puts on the
 * substructures at those points. The whole state is
 *     x = [q_g, u_1 .. u_S, q_g', u_1' .. u_S'],
 * and the composer writes the descriptor's functions (ttb_model.h) from
 *     z_k   = sum_i N_i^(order_k)(x_k) u[dof_i]      (u' for torder 1, u'' for 2)
 *     q_g'' = the core's, with z
 *     u''   = Minv (f_g - K u - C u' + sum_k N^(order_k)(x_k) lam_k)
 * and the Jacobians by the chain rule through z: a point touches the 4 DOFs
 * of the element under it. The patterns of the whole model's Jacobians are
 * built once, when the generated library is loaded (ttb_subsys_init): the
 * core's rows against every DOF of the lines its points read, the
 * substructures' own K and C patterns, and the point forces' rows.
 *
 * The static residual is g = [g_g; K u - f_g - sum_k N lamS_k], lamS the
 * forces at rest, and its Jacobian alike.
 *
 * Generated code calls these; nothing else needs to.
 */
#ifndef TTB_SUBSYS_H
#define TTB_SUBSYS_H

#include "ttb_model.h"
#include "ttb_substructure.h"

#ifdef __cplusplus
extern "C" {
#endif

typedef struct ttb_subsys_point {
  int sub, line, order, torder;
} ttb_subsys_point;

typedef struct ttb_subsys_built ttb_subsys_built;

typedef struct ttb_subsys {
  /* written by the generator */
  int ng, nz, nsub, nq;  /* core coordinates, field points, substructures, all coordinates */
  long core_nwork;       /* the core's part of w; the substructures' follow */
  const ttb_sub_spec *specs;
  const ttb_subsys_point *points;
  const char *const *core_names, *const *core_units, *const *core_descr;
  const ttb_sparsity *core_jac;   /* 2 ng x (2 ng + nz): d[q', q'']/d[x_g, z] */
  const ttb_sparsity *core_stiff; /* ng x (ng + nz): dg/d[q_g, z] */
  const ttb_sparsity *lam_jac;    /* nz x (2 ng + nz): dlam/d[x_g, z], structural */
  const ttb_sparsity *lam_stiff;  /* nz x (ng + nz): dlamS/d[q_g, z], structural */
  int (*core_precompute)(const double *p, double *w);
  int (*core_props)(const double *p, const double *w, double *props);
  int (*core_positions)(double t, const double *p, const double *w, double *pos);
  int (*core_rhs)(double t, const double *x, const double *p, const double *w, double *xdot,
                  double *lam);
  int (*core_jac_x)(double t, const double *x, const double *p, const double *w, double *xdot,
                    double *jac, double *lam, double *dlam);
  int (*core_outputs)(double t, const double *x, const double *xdot, const double *p,
                      const double *w, double *y);
  int (*core_mass)(double t, const double *q, const double *p, const double *w, double *M);
  int (*core_static)(double t, const double *q, const double *p, const double *w, double *g,
                     double *K, double *lam, double *dlam);
  /* a model with fitted parameters (ttb_subsys_sens.c; else nfit 0, NULL): the
     core's derivatives by them at fixed field points, and the point forces';
     ny the outputs */
  int nfit, ny;
  int (*core_jac_p)(double t, const double *x, const double *p, const double *w, double *jac,
                    double *dlam);
  int (*core_outputs_jac)(double t, const double *x, const double *xdot, const double *p,
                          const double *w, double *Jx, double *Ja, double *Jp);
  int (*core_static_jac_p)(double t, const double *q, const double *p, const double *w,
                           double *G, double *dlam);
  /* filled by ttb_subsys_init (arrays of nq, the whole model's patterns) */
  const char **coord_names, **coord_units, **coord_descr;
  ttb_sparsity *jac, *stiff;
  ttb_subsys_built *built; /* NULL until init succeeded */
} ttb_subsys;

/* Builds the substructures, names every coordinate and the patterns; on
   failure (out of memory) built stays NULL and every function returns -1. */
void ttb_subsys_init(ttb_subsys *s);
void ttb_subsys_free(ttb_subsys *s);

/* The descriptor's functions (ttb_model.h), composed. precompute returns
   1 + k for coordinate k whose mass is not positive, TTB_PRECOMPUTE_PROPERTY
   (ttb_model.h) for a property of a substructure that is not finite or a
   stiffness or damping that is negative, -1 when the layout could not be
   built at load. */
int ttb_subsys_precompute(const ttb_subsys *s, const double *p, double *w);
int ttb_subsys_rhs(const ttb_subsys *s, double t, const double *x, const double *p,
                   const double *w, double *xdot);
int ttb_subsys_jac_x(const ttb_subsys *s, double t, const double *x, const double *p,
                     const double *w, double *xdot, double *jac);
int ttb_subsys_outputs(const ttb_subsys *s, double t, const double *x, const double *xdot,
                       const double *p, const double *w, double *y);
int ttb_subsys_mass(const ttb_subsys *s, double t, const double *q, const double *p,
                    const double *w, double *M);
int ttb_subsys_static_residual(const ttb_subsys *s, double t, const double *q, const double *p,
                               const double *w, double *g, double *K);

/* The sensitivities by the fitted parameters (ttb_subsys_sens.c), for a
   model whose fitted parameters enter neither a substructure's properties
   nor a field point's position (the generator refuses those): K, C, M, f_g
   and the shape functions at the points do not depend on them, so
     dF/dp = [0; dq_g''/dp; 0; Minv sum_k N_k dlam_k/dp],
     dg/dp = [dg_g/dp; -sum_k N_k dlamS_k/dp],
   and an output's dy/dz_k spreads over the DOFs under point k (of u, u' or
   u'' by its time order) by N_k. Dense as ttb_model.h lays them out. */
int ttb_subsys_jac_p(const ttb_subsys *s, double t, const double *x, const double *p,
                     const double *w, double *jac);
int ttb_subsys_outputs_jac(const ttb_subsys *s, double t, const double *x, const double *xdot,
                           const double *p, const double *w, double *Jx, double *Ja, double *Jp);
int ttb_subsys_static_jac_p(const ttb_subsys *s, double t, const double *q, const double *p,
                            const double *w, double *G);

/* Accessors for ttb_subsys_sens.c: xc = [q_g, q_g', z] and the points'
   positions pos from the whole x (xdot for the accelerations' points, may be
   NULL: those are then 0); substructure k, its first index in q and its
   Minv in w. */
int ttb_subsys_core_state(const ttb_subsys *s, double t, const double *x, const double *xdot,
                          const double *p, const double *w, double *xc, double *pos);
const ttb_sub *ttb_subsys_sub(const ttb_subsys *s, int k);
int ttb_subsys_first(const ttb_subsys *s, int k);
const double *ttb_subsys_minv(const ttb_subsys *s, const double *w, int k);

#ifdef __cplusplus
}
#endif
#endif
