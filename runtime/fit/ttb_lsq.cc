// ttb_lsq.cc: the Ceres Solver glue of the fitter.
#include "ttb_lsq.h"

#include <ceres/ceres.h>

#include <Eigen/Dense>
#include <chrono>
#include <cmath>
#include <cstring>
#include <memory>
#include <vector>

namespace {

// The residuals and Jacobian at the last theta asked for, shared by every
// residual block: Ceres evaluates the blocks one after the other at the same
// theta, the first one pays for the runs.
struct Cache {
  const ttb_lsq_problem *p;
  std::vector<double> theta, r, J;
  bool valid = false, has_j = false;
  long evaluations = 0;
  ttb_error err{};

  bool get(const double *x, bool need_j) {
    const int n = p->n;
    if (valid && std::memcmp(x, theta.data(), sizeof(double) * n) == 0 && (has_j || !need_j))
      return true;
    theta.assign(x, x + n);
    evaluations++;
    int rc = p->eval(p->ctx, x, r.data(), need_j ? J.data() : nullptr, &err);
    valid = rc == 0;
    has_j = valid && need_j;
    return valid;
  }
};

class Residual : public ceres::CostFunction {
 public:
  Residual(Cache *c, long i) : c_(c), i_(i) {
    set_num_residuals(1);
    mutable_parameter_block_sizes()->push_back(c->p->n);
  }
  bool Evaluate(double const *const *x, double *r, double **jac) const override {
    bool need_j = jac && jac[0];
    if (!c_->get(x[0], need_j)) return false;
    r[0] = c_->r[i_];
    if (need_j) std::memcpy(jac[0], &c_->J[i_ * c_->p->n], sizeof(double) * c_->p->n);
    return true;
  }

 private:
  Cache *c_;
  long i_;
};

class Progress : public ceres::IterationCallback {
 public:
  explicit Progress(FILE *log) : log_(log) {}
  ceres::CallbackReturnType operator()(const ceres::IterationSummary &s) override {
    if (log_)
      std::fprintf(log_, "  iteration %3d  cost %-14.8g |step| %-10.3g %s\n", s.iteration, s.cost,
                   s.step_norm, s.step_is_successful ? "" : "(rejected)");
    return ceres::SOLVER_CONTINUE;
  }

 private:
  FILE *log_;
};

ceres::LossFunction *loss(const ttb_lsq_problem *p) {
  switch (p->loss) {
    case TTB_LOSS_HUBER: return new ceres::HuberLoss(p->loss_scale);
    case TTB_LOSS_CAUCHY: return new ceres::CauchyLoss(p->loss_scale);
    default: return nullptr;
  }
}

}  // namespace

extern "C" int ttb_lsq_solve(const ttb_lsq_problem *p, double *theta, ttb_lsq_result *res,
                             ttb_error *err) {
  auto start = std::chrono::steady_clock::now();
  Cache cache;
  cache.p = p;
  cache.r.resize(p->m);
  cache.J.resize(static_cast<size_t>(p->m) * p->n);
  std::memset(res->message, 0, sizeof res->message);
  res->cov_ok = 0;
  if (!cache.get(theta, true)) {
    if (err) *err = cache.err;
    return cache.err.status ? cache.err.status : TTB_ENOCONV;
  }

  ceres::Problem::Options po;
  po.loss_function_ownership = ceres::TAKE_OWNERSHIP;
  po.cost_function_ownership = ceres::TAKE_OWNERSHIP;
  ceres::Problem problem(po);
  for (long i = 0; i < p->m; i++) problem.AddResidualBlock(new Residual(&cache, i), loss(p), theta);
  for (int k = 0; p->lower && k < p->n; k++)
    if (std::isfinite(p->lower[k])) problem.SetParameterLowerBound(theta, k, p->lower[k]);
  for (int k = 0; p->upper && k < p->n; k++)
    if (std::isfinite(p->upper[k])) problem.SetParameterUpperBound(theta, k, p->upper[k]);

  ceres::Solver::Options so;
  so.linear_solver_type = ceres::DENSE_QR;
  so.max_num_iterations = p->max_iterations;
  so.function_tolerance = p->tolerance;
  so.parameter_tolerance = p->tolerance;
  so.gradient_tolerance = 1e-3 * p->tolerance;
  so.logging_type = ceres::SILENT;
  so.num_threads = 1;  // the runs behind one evaluation run in parallel instead
  Progress progress(p->log);
  so.callbacks.push_back(&progress);
  so.update_state_every_iteration = false;
  ceres::Solver::Summary summary;
  ceres::Solve(so, &problem, &summary);

  res->iterations = static_cast<int>(summary.iterations.size()) - 1;
  res->cost0 = summary.initial_cost;
  res->cost = summary.final_cost;
  res->converged = summary.termination_type == ceres::CONVERGENCE;
  std::snprintf(res->message, sizeof res->message, "%s", summary.message.c_str());

  if (summary.termination_type == ceres::FAILURE || !summary.IsSolutionUsable()) {
    res->evaluations = cache.evaluations;
    res->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return ttb_fail(err, TTB_ENOCONV, "the solver failed: %s%s%s", summary.message.c_str(),
                    cache.valid ? "" : "; last evaluation: ", cache.valid ? "" : cache.err.msg);
  }

  ceres::Covariance::Options co;
  co.algorithm_type = ceres::DENSE_SVD;
  co.min_reciprocal_condition_number = 1e-14;
  co.null_space_rank = -1; // pseudo-inverse: parameters without effect are flagged apart
  ceres::Covariance cov(co);
  std::vector<std::pair<const double *, const double *>> blocks{{theta, theta}};
  if (res->cov && cov.Compute(blocks, &problem))
    res->cov_ok = cov.GetCovarianceBlock(theta, theta, res->cov);
  res->evaluations = cache.evaluations;
  res->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return 0;
}

extern "C" void ttb_lsq_scaled_eigen(long m, int n, const double *J, double *colnorm,
                                     double *eval, double *evec) {
  Eigen::Map<const Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>> A(J, m, n);
  Eigen::VectorXd d = A.colwise().norm().transpose();
  for (int k = 0; k < n; k++) {
    colnorm[k] = d[k];
    if (!(d[k] > 0.0)) d[k] = 1.0;
  }
  Eigen::MatrixXd As = A * d.cwiseInverse().asDiagonal();
  Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(As.transpose() * As);
  for (int k = 0; k < n; k++) {
    eval[k] = es.eigenvalues()[k];
    for (int i = 0; i < n; i++) evec[i + k * n] = es.eigenvectors()(i, k);
  }
}
