// Damped Newton iteration with finite-difference Jacobian and truncated-SVD steps (see newton.hpp).
#include "helix/analysis/newton.hpp"

#include <cmath>
#include <cstdio>
#include <limits>

namespace helix::analysis {
namespace {

VecX ones_if_empty(const VecX& v, Eigen::Index n) { return v.size() == n ? v : VecX::Ones(n); }

bool all_finite(const VecX& v) { return v.allFinite(); }

// Max |r_i / s_i| and its index.
double scaled_max(const VecX& r, const VecX& s, int* index) {
  Eigen::Index i = 0;
  const double m = r.cwiseQuotient(s).cwiseAbs().maxCoeff(&i);
  if (index) *index = static_cast<int>(i);
  return m;
}

struct Step {
  VecX dx;
  std::vector<int> free_variables;
  bool ok = true;  // false: the SVD refused the matrix (dx is then empty)
};

// "" when every column of J is finite, else which column is not and why it may be.
std::string jacobian_problem(const MatX& J, const VecX& x, const VecX& scale, double relative_step) {
  for (Eigen::Index j = 0; j < J.cols(); ++j) {
    if (J.col(j).allFinite()) continue;
    char text[200];
    std::snprintf(text, sizeof text,
                  "finite-difference Jacobian column %d is not finite (step %.3g on x = %.6g%s)", static_cast<int>(j),
                  relative_step * scale[j], x[j], x[j] + relative_step * scale[j] == x[j] ? ": lost in round-off" : "");
    return text;
  }
  return "";
}

// Minimum-norm least-squares step of the scaled system (Dr^-1 J Dx) dxs = -Dr^-1 r, truncated SVD.
Step newton_step(const MatX& J, const VecX& r, const VecX& xs, const VecX& rs, double threshold) {
  const MatX Js = rs.cwiseInverse().asDiagonal() * J * xs.asDiagonal();
  Step step;
  const double largest_column = Js.colwise().norm().maxCoeff();
  for (Eigen::Index j = 0; j < Js.cols(); ++j)
    if (!(Js.col(j).norm() > threshold * largest_column)) step.free_variables.push_back(static_cast<int>(j));
  // Eigen's JacobiSVD returns early on a non-finite matrix with info() = InvalidInput and leaves its
  // singular values and U, V uninitialised: solve() would read them. Refuse instead.
  Eigen::JacobiSVD<MatX> svd(Js, Eigen::ComputeThinU | Eigen::ComputeThinV);
  if (svd.info() != Eigen::Success) {
    step.ok = false;
    return step;
  }
  svd.setThreshold(threshold);
  const VecX dxs = svd.solve(-r.cwiseQuotient(rs));
  step.dx = xs.cwiseProduct(dxs);
  return step;
}

}  // namespace

MatX forward_difference_jacobian(const ResidualFunction& f, const VecX& x, const VecX& f0, const VecX& scale,
                                 double relative_step, int* evaluations) {
  MatX J(f0.size(), x.size());
  VecX xp = x;
  for (Eigen::Index j = 0; j < x.size(); ++j) {
    const double h = relative_step * scale[j];
    xp[j] = x[j] + h;
    // A step lost in round-off (a tiny scale) differences nothing: the column is NaN, not 0/0 by chance.
    if (xp[j] == x[j]) J.col(j).setConstant(std::numeric_limits<double>::quiet_NaN());
    else J.col(j) = (f(xp) - f0) / h;
    xp[j] = x[j];
  }
  if (evaluations) *evaluations += static_cast<int>(x.size());
  return J;
}

NewtonResult solve_newton(const ResidualFunction& f, const VecX& x0, const NewtonOptions& o) {
  NewtonResult res;
  res.x = x0;
  res.residual = f(x0);
  res.evaluations = 1;
  const VecX xs = ones_if_empty(o.variable_scale, x0.size());
  const VecX rs = ones_if_empty(o.residual_scale, res.residual.size());
  bool fresh = false;
  if (o.initial_jacobian && o.initial_jacobian->rows() == res.residual.size() &&
      o.initial_jacobian->cols() == x0.size())
    res.jacobian = *o.initial_jacobian;
  if (!all_finite(res.residual)) {
    res.message = "residual is not finite at the starting point";
    return res;
  }
  if (o.on_iterate) o.on_iterate(res.x);
  // Iterate: Jacobian (fresh or reused), SVD step, backtracking line search on ||r_scaled||.
  while (true) {
    res.residual_max_scaled = scaled_max(res.residual, rs, &res.worst_residual);
    if (res.residual_max_scaled <= o.tolerance) {
      res.converged = true;
      return res;
    }
    if (res.iterations >= o.max_iterations) {
      res.message = "no convergence in " + std::to_string(o.max_iterations) + " iterations";
      return res;
    }
    if (res.jacobian.size() == 0) {
      res.jacobian = forward_difference_jacobian(f, res.x, res.residual, xs, o.fd_relative_step, &res.evaluations);
      fresh = true;
    }
    if (const std::string problem = jacobian_problem(res.jacobian, res.x, xs, o.fd_relative_step); !problem.empty()) {
      if (!fresh) {  // a reused Jacobian: take a fresh one before giving up
        res.jacobian.resize(0, 0);
        continue;
      }
      res.message = problem;
      return res;
    }
    Step step = newton_step(res.jacobian, res.residual, xs, rs, o.singular_threshold);
    if (!step.ok) {
      res.message = "the SVD of the scaled Jacobian failed (non-finite variable or residual scales)";
      return res;
    }
    res.free_variables = step.free_variables;
    const double step_max = step.dx.cwiseQuotient(xs).cwiseAbs().maxCoeff();
    if (step_max > o.max_step) step.dx *= o.max_step / step_max;
    const double norm0 = res.residual.cwiseQuotient(rs).norm();
    double alpha = 1.0;
    bool accepted = false;
    for (int k = 0; k <= o.max_backtracks; ++k, alpha *= 0.5) {
      const VecX x_try = res.x + alpha * step.dx;
      const VecX r_try = f(x_try);
      ++res.evaluations;
      const double norm_try = all_finite(r_try) ? r_try.cwiseQuotient(rs).norm() : INFINITY;
      // Armijo-type sufficient decrease on the residual norm.
      if (norm_try <= (1.0 - 1e-4 * alpha) * norm0) {
        accepted = true;
        res.x = x_try;
        res.residual = r_try;
        if (o.on_iterate) o.on_iterate(res.x);
        if (norm_try > o.reuse_jacobian_below_ratio * norm0) res.jacobian.resize(0, 0);  // stale: recompute next
        break;
      }
    }
    ++res.iterations;
    if (!accepted) {
      if (!fresh) {  // a reused Jacobian may be the reason: retry with a fresh one
        res.jacobian.resize(0, 0);
        continue;
      }
      res.residual_max_scaled = scaled_max(res.residual, rs, &res.worst_residual);
      res.message = "line search failed: no step reduces the residual";
      return res;
    }
    fresh = false;  // the Jacobian, if kept, was taken at the previous point
  }
}

}  // namespace helix::analysis
