#include "attack_point_ipopt.hpp"

#include <coin/IpIpoptApplication.hpp>
#include <coin/IpSolveStatistics.hpp>
#include <coin/IpTNLP.hpp>

#include <algorithm>
#include <cmath>
#include <mutex>
#include <sstream>

namespace tptdg {
namespace {

using Ipopt::Index;
using Ipopt::Number;

// One problem object is reused for every solve (its data change, its structure does not). Every
// solve is a fresh OptimizeTNLP: ReOptimizeTNLP would save ~0.1 ms but carry the previous
// solve's internal state into this one, so results would depend on what was solved before (and
// on thread timing when figures are built in parallel).
//
// Scaling: Ipopt's variables u are the offset from the start in units of L = min(|start - xE|,
// target size), the length over which f bends, so z = start + L u; the objective is
// gamma f / L, whose gradient in u has a norm between 1 - gamma and 1 + gamma whatever gamma is
// (f itself has 1/gamma: 100 for gamma = 0.01); h is divided by L |grad h(start)|, so its
// gradient in u is a unit vector at the start. The Apollonius disk is the same scaled f <= 0: a
// constraint that is a monotone function of the objective leaves the barrier problem's
// minimiser where the objective's is, so Ipopt's barrier term does not pull the answer inwards
// even when the disk barely meets the target (B just below 0).
template <int D>
class AttackProblem final : public Ipopt::TNLP {
 public:
  // The Hessian's lower triangle, row by row: D (D + 1) / 2 entries.
  static constexpr int k_hessian_entries = D * (D + 1) / 2;

  void set(const TargetSet<D>& target, const AttackObjectiveOf<D>& f, const Vec<D>& start) {
    target_ = &target;
    f_ = f;
    start_ = start;
    length_ = std::min((start - f.evader).norm(), target.size());
    constraint_scale_ = 1.0 / (length_ * target.jet(start).gradient.norm());
    have_solution = false;
  }
  /// False when the start gives no usable scaling (grad h = 0 there, or on the evader).
  bool well_posed() const { return length_ > 0.0 && std::isfinite(constraint_scale_); }

  Vec<D> solution = Vec<D>::Zero();
  bool have_solution = false;

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override {
    n = D;
    m = 2;
    nnz_jac_g = 2 * D;
    nnz_h_lag = k_hessian_entries;
    index_style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Index, Number* x_l, Number* x_u, Index, Number* g_l, Number* g_u) override {
    // No bounds on u: a box around the start changed no answer on the test families and made
    // each solve ~35% slower (Ipopt's bound multipliers).
    for (int k = 0; k < D; ++k) {
      x_l[k] = -1e20;
      x_u[k] = 1e20;
    }
    g_l[0] = g_u[0] = 0.0;  // h(z) = 0
    g_l[1] = -1e20;         // gamma f(z) / L <= 0
    g_u[1] = 0.0;
    return true;
  }
  bool get_starting_point(Index, bool init_x, Number* x, bool init_z, Number*, Number*, Index, bool init_lambda,
                          Number*) override {
    if (!init_x || init_z || init_lambda) return false;
    for (int k = 0; k < D; ++k) x[k] = 0.0;
    return true;
  }
  bool eval_f(Index, const Number* x, bool, Number& obj_value) override {
    obj_value = objective_scale() * f_.value(point(x));
    return std::isfinite(obj_value);
  }
  bool eval_grad_f(Index, const Number* x, bool, Number* grad_f) override {
    const Vec<D> g = f_.gamma * f_.jet(point(x)).gradient;
    for (int k = 0; k < D; ++k) grad_f[k] = g[k];
    return is_finite<D>(g);
  }
  bool eval_g(Index, const Number* x, bool, Index, Number* g) override {
    const Vec<D> z = point(x);
    g[0] = constraint_scale_ * target_->h(z);
    g[1] = objective_scale() * f_.value(z);
    return std::isfinite(g[0]) && std::isfinite(g[1]);
  }
  bool eval_jac_g(Index, const Number* x, bool, Index, Index, Index* i_row, Index* j_col,
                  Number* values) override {
    if (values == nullptr) {
      for (int k = 0; k < 2 * D; ++k) {  // row 0: h, row 1: f
        i_row[k] = k / D;
        j_col[k] = k % D;
      }
      return true;
    }
    const Vec<D> z = point(x);
    const Vec<D> gh = constraint_scale_ * length_ * target_->jet(z).gradient;
    const Vec<D> gf = f_.gamma * f_.jet(z).gradient;
    for (int k = 0; k < D; ++k) {
      values[k] = gh[k];
      values[D + k] = gf[k];
    }
    return is_finite<D>(gh) && is_finite<D>(gf);
  }
  bool eval_h(Index, const Number* x, bool, Number obj_factor, Index, const Number* lambda, bool,
              Index, Index* i_row, Index* j_col, Number* values) override {
    if (values == nullptr) {  // lower triangle, row by row: (0,0), (1,0), (1,1), (2,0), ...
      int k = 0;
      for (int r = 0; r < D; ++r) {
        for (int c = 0; c <= r; ++c, ++k) {
          i_row[k] = r;
          j_col[k] = c;
        }
      }
      return true;
    }
    // d^2/du^2 of (gamma f / L) is gamma L H_f; of (h / (L |grad h0|)) it is L H_h / |grad h0|.
    const Vec<D> z = point(x);
    const Mat<D> H = (obj_factor + lambda[1]) * f_.gamma * length_ * f_.jet(z).hessian +
                   lambda[0] * constraint_scale_ * length_ * length_ * target_->jet(z).hessian;
    int k = 0;
    for (int r = 0; r < D; ++r) {
      for (int c = 0; c <= r; ++c) values[k++] = H(r, c);
    }
    return std::isfinite(H.sum());
  }
  void finalize_solution(Ipopt::SolverReturn, Index, const Number* x, const Number*, const Number*, Index,
                         const Number*, const Number*, Number, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {
    solution = point(x);
    have_solution = true;
  }

 private:
  Vec<D> point(const Number* x) const { return start_ + length_ * Eigen::Map<const Vec<D>>(x); }
  double objective_scale() const { return f_.gamma / length_; }

  const TargetSet<D>* target_ = nullptr;
  AttackObjectiveOf<D> f_{};
  Vec<D> start_ = Vec<D>::Zero();
  double length_ = 1.0, constraint_scale_ = 1.0;
};

std::mutex g_ipopt_mutex;

// One application for every dimension (its options do not depend on D), one problem per D.
Ipopt::IpoptApplication& application() {
  static Ipopt::SmartPtr<Ipopt::IpoptApplication> app = [] {
    Ipopt::SmartPtr<Ipopt::IpoptApplication> a = IpoptApplicationFactory();
    a->Options()->SetIntegerValue("print_level", 0);
    a->Options()->SetStringValue("sb", "yes");
    a->Options()->SetNumericValue("tol", 1e-13);
    a->Options()->SetNumericValue("constr_viol_tol", 1e-13);
    a->Options()->SetIntegerValue("max_iter", 200);
    // The start is the best of a dense boundary scan, already close to the optimum: a small
    // fixed barrier parameter converges in 2-3 iterations where the defaults take 6. Ipopt 3.11
    // calls getrusage() hundreds of times per iteration, so iterations are what cost here.
    a->Options()->SetStringValue("mu_strategy", "monotone");
    a->Options()->SetNumericValue("mu_init", 1e-6);
    a->Options()->SetIntegerValue("mumps_mem_percent", 5);
    std::istringstream no_options_file;  // ignore any ./ipopt.opt in the working directory
    a->Initialize(no_options_file);
    return a;
  }();
  return *app;
}

template <int D>
AttackProblem<D>& problem() {
  static Ipopt::SmartPtr<AttackProblem<D>> p = new AttackProblem<D>;
  return *p;
}

const char* describe(Ipopt::ApplicationReturnStatus s) {
  switch (s) {
    case Ipopt::Solve_Succeeded: return "optimal";
    case Ipopt::Solved_To_Acceptable_Level: return "acceptable";
    case Ipopt::Infeasible_Problem_Detected: return "Ipopt: infeasible problem";
    case Ipopt::Maximum_Iterations_Exceeded: return "Ipopt: maximum iterations exceeded";
    case Ipopt::Restoration_Failed: return "Ipopt: restoration failed";
    case Ipopt::Error_In_Step_Computation: return "Ipopt: error in step computation";
    case Ipopt::Invalid_Number_Detected: return "Ipopt: invalid number (NaN or Inf) in a function";
    default: return "Ipopt: failed";
  }
}

}  // namespace

template <int D>
IpoptOutcomeOf<D> solve_attack_with_ipopt(const TargetSet<D>& target, const AttackObjectiveOf<D>& f,
                                          const Vec<D>& start) {
  std::lock_guard lock(g_ipopt_mutex);
  Ipopt::IpoptApplication& app = application();
  AttackProblem<D>& problem_d = problem<D>();
  problem_d.set(target, f, start);
  IpoptOutcomeOf<D> out;
  out.point = start;
  if (!problem_d.well_posed()) {
    out.status = "Ipopt not run: grad h vanishes at the start (a corner)";
    return out;
  }
  const Ipopt::SmartPtr<Ipopt::TNLP> tnlp = &problem_d;
  const Ipopt::ApplicationReturnStatus status = app.OptimizeTNLP(tnlp);
  if (problem_d.have_solution) out.point = problem_d.solution;
  out.converged = status == Ipopt::Solve_Succeeded || status == Ipopt::Solved_To_Acceptable_Level;
  out.status = describe(status);
  if (Ipopt::IsValid(app.Statistics())) out.iterations = app.Statistics()->IterationCount();
  return out;
}

template <int D>
void finish_with_ipopt(const TargetSet<D>& target, const AttackObjectiveOf<D>& f, const Vec<D>& seed,
                       double seed_value, double scale, double tolerance, const char* scan,
                       AttackPointOf<D>& out) {
  const IpoptOutcomeOf<D> ipopt = solve_attack_with_ipopt<D>(target, f, seed);
  const double v = f.value(ipopt.point);
  // Ipopt is local and starts from the global scan's best: an answer that is not converged,
  // not on the boundary or worse than that start (a kink of a non-smooth boundary can send it
  // off) is not returned; the certified start is.
  const bool feasible = std::abs(target.h(ipopt.point)) <= 1e-9 * scale && v <= tolerance;
  out.iterations = ipopt.iterations;
  if (ipopt.converged && feasible && v <= seed_value + tolerance) {
    out.point = ipopt.point;
    out.objective = v;
    out.converged = true;
    out.status = ipopt.status;
  } else {
    out.point = seed;
    out.objective = seed_value;
    out.converged = false;
    const std::string why = !ipopt.converged ? ipopt.status
                            : !feasible      ? "Ipopt converged off the boundary"
                                             : "Ipopt converged to a worse point than its start";
    out.status = why + "; the best point of " + scan + " is returned";
  }
}

template void finish_with_ipopt(const TargetSet<2>&, const AttackObjectiveOf<2>&, const Vec<2>&, double, double,
                                double, const char*, AttackPointOf<2>&);
template void finish_with_ipopt(const TargetSet<3>&, const AttackObjectiveOf<3>&, const Vec<3>&, double, double,
                                double, const char*, AttackPointOf<3>&);
template IpoptOutcomeOf<2> solve_attack_with_ipopt(const TargetSet<2>&, const AttackObjectiveOf<2>&, const Vec<2>&);
template IpoptOutcomeOf<3> solve_attack_with_ipopt(const TargetSet<3>&, const AttackObjectiveOf<3>&, const Vec<3>&);

}  // namespace tptdg
