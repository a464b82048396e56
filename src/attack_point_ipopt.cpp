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
class AttackProblem final : public Ipopt::TNLP {
 public:
  void set(const Target& target, const AttackObjective& f, const Vec2& start) {
    target_ = &target;
    f_ = f;
    start_ = start;
    length_ = std::min((start - f.evader).norm(), target.size());
    constraint_scale_ = 1.0 / (length_ * target.jet(start).gradient.norm());
    have_solution = false;
  }
  /// False when the start gives no usable scaling (grad h = 0 there, or on the evader).
  bool well_posed() const { return length_ > 0.0 && std::isfinite(constraint_scale_); }

  Vec2 solution = Vec2::Zero();
  bool have_solution = false;

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac_g, Index& nnz_h_lag,
                    IndexStyleEnum& index_style) override {
    n = 2;
    m = 2;
    nnz_jac_g = 4;
    nnz_h_lag = 3;
    index_style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Index, Number* x_l, Number* x_u, Index, Number* g_l, Number* g_u) override {
    // No bounds on u: a box around the start changed no answer on the test families and made
    // each solve ~35% slower (Ipopt's bound multipliers).
    x_l[0] = x_l[1] = -1e20;
    x_u[0] = x_u[1] = 1e20;
    g_l[0] = g_u[0] = 0.0;  // h(z) = 0
    g_l[1] = -1e20;         // gamma f(z) / L <= 0
    g_u[1] = 0.0;
    return true;
  }
  bool get_starting_point(Index, bool init_x, Number* x, bool init_z, Number*, Number*, Index, bool init_lambda,
                          Number*) override {
    if (!init_x || init_z || init_lambda) return false;
    x[0] = x[1] = 0.0;
    return true;
  }
  bool eval_f(Index, const Number* x, bool, Number& obj_value) override {
    obj_value = objective_scale() * f_.value(point(x));
    return std::isfinite(obj_value);
  }
  bool eval_grad_f(Index, const Number* x, bool, Number* grad_f) override {
    const Vec2 g = f_.gamma * f_.jet(point(x)).gradient;
    grad_f[0] = g.x();
    grad_f[1] = g.y();
    return is_finite(g);
  }
  bool eval_g(Index, const Number* x, bool, Index, Number* g) override {
    const Vec2 z = point(x);
    g[0] = constraint_scale_ * target_->h(z);
    g[1] = objective_scale() * f_.value(z);
    return std::isfinite(g[0]) && std::isfinite(g[1]);
  }
  bool eval_jac_g(Index, const Number* x, bool, Index, Index, Index* i_row, Index* j_col,
                  Number* values) override {
    if (values == nullptr) {
      const Index rows[4] = {0, 0, 1, 1}, cols[4] = {0, 1, 0, 1};
      for (int k = 0; k < 4; ++k) {
        i_row[k] = rows[k];
        j_col[k] = cols[k];
      }
      return true;
    }
    const Vec2 z = point(x);
    const Vec2 gh = constraint_scale_ * length_ * target_->jet(z).gradient;
    const Vec2 gf = f_.gamma * f_.jet(z).gradient;
    values[0] = gh.x();
    values[1] = gh.y();
    values[2] = gf.x();
    values[3] = gf.y();
    return is_finite(gh) && is_finite(gf);
  }
  bool eval_h(Index, const Number* x, bool, Number obj_factor, Index, const Number* lambda, bool,
              Index, Index* i_row, Index* j_col, Number* values) override {
    if (values == nullptr) {  // lower triangle: (0,0), (1,0), (1,1)
      i_row[0] = 0; j_col[0] = 0;
      i_row[1] = 1; j_col[1] = 0;
      i_row[2] = 1; j_col[2] = 1;
      return true;
    }
    // d^2/du^2 of (gamma f / L) is gamma L H_f; of (h / (L |grad h0|)) it is L H_h / |grad h0|.
    const Vec2 z = point(x);
    const Mat2 H = (obj_factor + lambda[1]) * f_.gamma * length_ * f_.jet(z).hessian +
                   lambda[0] * constraint_scale_ * length_ * length_ * target_->jet(z).hessian;
    values[0] = H(0, 0);
    values[1] = H(1, 0);
    values[2] = H(1, 1);
    return std::isfinite(H.sum());
  }
  void finalize_solution(Ipopt::SolverReturn, Index, const Number* x, const Number*, const Number*, Index,
                         const Number*, const Number*, Number, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {
    solution = point(x);
    have_solution = true;
  }

 private:
  Vec2 point(const Number* x) const { return start_ + length_ * Vec2(x[0], x[1]); }
  double objective_scale() const { return f_.gamma / length_; }

  const Target* target_ = nullptr;
  AttackObjective f_{};
  Vec2 start_ = Vec2::Zero();
  double length_ = 1.0, constraint_scale_ = 1.0;
};

std::mutex g_ipopt_mutex;

struct Solver {
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app;
  Ipopt::SmartPtr<AttackProblem> problem = new AttackProblem;
};

Solver& solver() {
  static Solver s{[] {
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
  }()};
  return s;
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

IpoptOutcome solve_attack_with_ipopt(const Target& target, const AttackObjective& f, const Vec2& start) {
  std::lock_guard lock(g_ipopt_mutex);
  Solver& s = solver();
  s.problem->set(target, f, start);
  IpoptOutcome out;
  out.point = start;
  if (!s.problem->well_posed()) {
    out.status = "Ipopt not run: grad h vanishes at the start (a corner)";
    return out;
  }
  const Ipopt::SmartPtr<Ipopt::TNLP> tnlp = Ipopt::GetRawPtr(s.problem);
  const Ipopt::ApplicationReturnStatus status = s.app->OptimizeTNLP(tnlp);
  if (s.problem->have_solution) out.point = s.problem->solution;
  out.converged = status == Ipopt::Solve_Succeeded || status == Ipopt::Solved_To_Acceptable_Level;
  out.status = describe(status);
  if (Ipopt::IsValid(s.app->Statistics())) out.iterations = s.app->Statistics()->IterationCount();
  return out;
}

}  // namespace tptdg
