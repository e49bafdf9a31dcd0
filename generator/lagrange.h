// lagrange.h: stage 2, the Euler–Lagrange equations of a Model.
//
//   L = T - V,  p_i = dT/dq'_i,
//   M_ij = d p_i / d q'_j,
//   f_i  = Q_i - dD/dq'_i + dL/dq_i - sum_k (dp_i/dq_k) q'_k - dp_i/dt,
//   M(t, q) q'' = f(t, q, q'),   R = M q'' - f  (q'' as symbols),
// with the time derivative total, so moving contacts bring their own terms.
// Static equilibrium solves g(q) = dV/dq - Q(t, q, q' = 0) = 0; its Jacobian
// K = dg/dq, like every other Jacobian, is taken on the optimiser's graph (dag.h).
// A substructure's field points z_k are not coordinates: the equations of the
// coordinates hold them as known functions of the state, and the forces on the
// substructure are lam_k = -dV/dz_k - dD/dz_k + F de/dz_k, which the runtime
// spreads over the DOFs by the shape functions (ttb_subsys.h).
//
// The mass matrix is also split as M = M0(p) + sum_k v_k v_k^T when the
// kinetic energy is a constant part plus squares c (a . q' + b)^2 whose a
// varies (v = sqrt(2c) a): a moving mass adds one such column per point.
#pragma once
#include <vector>

#include "model.h"

namespace ttb {

using ExMatrix = std::vector<std::vector<GiNaC::ex>>;

enum class MassKind { Constant = 0, Time = 1, State = 2 };  // as ttb_mass_kind

struct Equations {
  const Model *model = nullptr;
  ExMatrix M;                       // nq x nq, symmetric
  std::vector<GiNaC::ex> f;         // nq
  std::vector<GiNaC::ex> R;         // nq, M q'' - f
  MassKind mass_kind = MassKind::Constant;
  bool low_rank = false;            // solve as M0 + V V^T
  ExMatrix M0;                      // nq x nq, parameters only (when low_rank)
  std::vector<std::vector<GiNaC::ex>> V;  // r columns of nq (when low_rank)
  std::vector<GiNaC::ex> g;         // static residual, nq
  // Per field point k (model.h FieldPoint), the force lam_k the rest of the
  // model puts on the substructure there, spread by the shape functions:
  //   lam_k = -dV/dz_k (torder 0) - dD/dz_k (torder 1) + the loads' F de/dz_k,
  // and lamS_k, the same at rest (q' = 0, the field's rates 0).
  std::vector<GiNaC::ex> lam, lamS;
};

Equations derive(const Model &m);

// The state vector x = [q, q'] as symbols, in order.
std::vector<GiNaC::ex> state_symbols(const Model &m);

}  // namespace ttb
