#include "backends.hpp"
#include "navtune/core/error.hpp"

#include <IpIpoptApplication.hpp>
#include <IpTNLP.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <limits>
#include <mutex>

namespace navtune::optim::detail {
namespace {

using Ipopt::Index;
using Ipopt::Number;

std::string describe(Ipopt::ApplicationReturnStatus s) {
  switch (s) {
    case Ipopt::Solve_Succeeded:
      return "Ipopt: optimal solution found";
    case Ipopt::Solved_To_Acceptable_Level:
      return "Ipopt: solved to an acceptable level";
    case Ipopt::Infeasible_Problem_Detected:
      return "Ipopt: the problem is locally infeasible";
    case Ipopt::Search_Direction_Becomes_Too_Small:
      return "Ipopt: search direction became too small";
    case Ipopt::Diverging_Iterates:
      return "Ipopt: iterates diverged";
    case Ipopt::User_Requested_Stop:
      return "Ipopt: stopped on request";
    case Ipopt::Feasible_Point_Found:
      return "Ipopt: feasible point found";
    case Ipopt::Maximum_Iterations_Exceeded:
      return "Ipopt: stopped at the iteration limit before converging";
    case Ipopt::Restoration_Failed:
      return "Ipopt: restoration phase failed";
    case Ipopt::Error_In_Step_Computation:
      return "Ipopt: error in the step computation";
    case Ipopt::Maximum_CpuTime_Exceeded:
      return "Ipopt: stopped at the time limit before converging";
    case Ipopt::Not_Enough_Degrees_Of_Freedom:
      return "Ipopt: not enough degrees of freedom";
    case Ipopt::Invalid_Problem_Definition:
      return "Ipopt: invalid problem definition";
    case Ipopt::Invalid_Option:
      return "Ipopt: invalid option";
    case Ipopt::Invalid_Number_Detected:
      return "Ipopt: an evaluation returned NaN or infinity";
    case Ipopt::Unrecoverable_Exception:
      return "Ipopt: unrecoverable exception";
    case Ipopt::NonIpopt_Exception_Thrown:
      return "Ipopt: an exception was thrown by the problem";
    case Ipopt::Insufficient_Memory:
      return "Ipopt: insufficient memory";
    case Ipopt::Internal_Error:
      return "Ipopt: internal error";
    default:
      return "Ipopt: status " + std::to_string(static_cast<int>(s));
  }
}

// MUMPS, Ipopt's only linear solver in Debian's build, is not thread-safe.
std::mutex& ipopt_mutex() {
  static std::mutex m;
  return m;
}

class Nlp : public Ipopt::TNLP {
 public:
  Nlp(const Problem& p, const Watch& o, int max_evaluations, double feasible_within)
      : problem_(p), observer_(o), max_evaluations_(max_evaluations), feasible_within_(feasible_within) {}

  bool get_nlp_info(Index& n, Index& m, Index& nnz_jac, Index& nnz_h, IndexStyleEnum& style) override {
    n = static_cast<Index>(problem_.start.size());
    m = static_cast<Index>(problem_.constraints.size());
    nnz_jac = n * m;
    nnz_h = 0;
    style = C_STYLE;
    return true;
  }
  bool get_bounds_info(Index n, Number* xl, Number* xu, Index m, Number* gl, Number* gu) override {
    for (Index i = 0; i < n; ++i) {
      xl[i] = problem_.lower[i];
      xu[i] = problem_.upper[i];
    }
    for (Index j = 0; j < m; ++j) {
      gl[j] = -1e19;  // Ipopt's -infinity
      gu[j] = 0.0;
    }
    return true;
  }
  bool get_starting_point(Index n, bool init_x, Number* x, bool, Number*, Number*, Index, bool, Number*) override {
    if (init_x)
      for (Index i = 0; i < n; ++i) x[i] = problem_.start[i];
    return true;
  }
  bool eval_f(Index n, const Number* x, bool, Number& f) override {
    return guarded([&] {
      f = value_at(x, n);
      return std::isfinite(f);
    });
  }
  bool eval_grad_f(Index n, const Number* x, bool, Number* g) override {
    return guarded([&] {
      std::vector<double> grad;
      const std::vector<double> xv(x, x + n);
      const double f = problem_.objective(xv, &grad);
      ++evaluations_;
      remember(xv, f);
      for (Index i = 0; i < n; ++i) g[i] = grad[i];
      return true;
    });
  }
  bool eval_g(Index n, const Number* x, bool, Index m, Number* g) override {
    return guarded([&] {
      const std::vector<double> xv(x, x + n);
      bool finite = true;  // an undefined constraint is an evaluation error: Ipopt cuts the step
      for (Index j = 0; j < m; ++j) {
        g[j] = problem_.constraints[j](xv, nullptr);
        finite = finite && std::isfinite(g[j]);
      }
      return finite;
    });
  }
  bool eval_jac_g(Index n, const Number* x, bool, Index m, Index, Index* rows, Index* cols, Number* values) override {
    return guarded([&] {
      if (!values) {
        for (Index j = 0; j < m; ++j)
          for (Index i = 0; i < n; ++i) {
            rows[j * n + i] = j;
            cols[j * n + i] = i;
          }
        return true;
      }
      const std::vector<double> xv(x, x + n);
      bool finite = true;
      for (Index j = 0; j < m; ++j) {
        std::vector<double> grad;
        problem_.constraints[j](xv, &grad);
        for (Index i = 0; i < n; ++i) {
          values[j * n + i] = grad[i];
          finite = finite && std::isfinite(grad[i]);
        }
      }
      return finite;
    });
  }
  bool intermediate_callback(Ipopt::AlgorithmMode, Index iter, Number obj, Number, Number, Number, Number, Number,
                             Number, Number, Index, const Ipopt::IpoptData*,
                             Ipopt::IpoptCalculatedQuantities*) override {
    iterations_ = iter;
    if (failure_) return false;
    if (observer_ && !observer_(static_cast<int>(iter), obj, best_, best_x_)) return false;
    // Ipopt has no evaluation limit of its own; checked here, after each iteration, so the last
    // iteration's line search may take the count a few evaluations past the limit.
    if (max_evaluations_ > 0 && evaluations_ >= max_evaluations_) {
      evaluation_limit_reached_ = true;
      return false;
    }
    return true;
  }
  void finalize_solution(Ipopt::SolverReturn, Index n, const Number* x, const Number*, const Number*, Index,
                         const Number*, const Number*, Number obj, const Ipopt::IpoptData*,
                         Ipopt::IpoptCalculatedQuantities*) override {
    final_x_.assign(x, x + n);
    final_value_ = obj;
  }

  std::exception_ptr failure_;
  int evaluations_ = 0;
  int iterations_ = 0;
  bool evaluation_limit_reached_ = false;
  double best_ = std::numeric_limits<double>::infinity();
  std::vector<double> best_x_;
  std::vector<double> final_x_;
  double final_value_ = std::numeric_limits<double>::quiet_NaN();

 private:
  template <class F>
  bool guarded(F&& f) {
    if (failure_) return false;
    try {
      return f();
    } catch (...) {
      failure_ = std::current_exception();
      return false;
    }
  }
  double value_at(const Number* x, Index n) {
    const std::vector<double> xv(x, x + n);
    const double f = problem_.objective(xv, nullptr);
    ++evaluations_;
    remember(xv, f);
    return f;
  }
  // The best feasible point so far (every point without constraints); with constraints the
  // feasibility check evaluates them (a caller that caches its evaluations answers from the cache).
  void remember(const std::vector<double>& x, double f) {
    if (!(f < best_) || !feasible(x)) return;
    best_ = f;
    best_x_ = x;
  }

 public:
  bool feasible(const std::vector<double>& x) const {
    for (const Function& g : problem_.constraints)
      if (!(g(x, nullptr) <= feasible_within_)) return false;
    return true;
  }

 private:
  const Problem& problem_;
  const Watch& observer_;
  const int max_evaluations_;
  const double feasible_within_;
};

}  // namespace

Result minimise_ipopt(const Problem& problem, const Settings& settings, const Watch& observer) {
  std::lock_guard<std::mutex> lock(ipopt_mutex());
  Ipopt::SmartPtr<Nlp> nlp =
      new Nlp(problem, observer, settings.max_evaluations, settings.first_order.constraint_tolerance);
  Ipopt::SmartPtr<Ipopt::IpoptApplication> app = IpoptApplicationFactory();
  app->Options()->SetStringValue("sb", "yes");  // no banner on stdout
  app->Options()->SetIntegerValue("print_level", 0);
  app->Options()->SetStringValue("hessian_approximation", "limited-memory");
  app->Options()->SetIntegerValue("max_iter", settings.max_iterations);
  app->Options()->SetNumericValue("tol", settings.relative_tolerance);
  if (settings.max_seconds > 0) app->Options()->SetNumericValue("max_cpu_time", settings.max_seconds);
  // Ipopt's own scaling only ever scales a steep objective down. A flat one (gradient far below
  // 1, common when tuning variances in log scale) would leave the barrier term dominant and the
  // iterates stuck near the start, so scale the objective's largest initial partial to 1. Across
  // the committed studies the objective at the start spans 0.016 to 2,700 and its largest partial
  // 2.5e-4 to 1.7 (docs/tuning.md): this makes every study's scaled gradient start at 1, whatever
  // the objective's units. Scaling by 1/f instead (the gradient would be the elasticities) would
  // leave paper-imu's largest at 3e-5. Ipopt's gradient-based NLP scaling (the default) then only
  // acts on constraints, since the scaled objective's gradient is below its 100 threshold.
  {
    std::vector<double> g0;
    const double f0 = problem.objective(problem.start, &g0);
    double largest = 0.0;
    for (double g : g0) largest = std::max(largest, std::abs(g));
    if (std::isfinite(f0) && largest > 0.0 && std::isfinite(largest))
      app->Options()->SetNumericValue("obj_scaling_factor", std::clamp(1.0 / largest, 1e-8, 1e8));
  }
  app->Options()->SetStringValue("mu_strategy", "adaptive");
  // Initialize("") keeps Ipopt from silently reading ./ipopt.opt from the working directory.
  if (app->Initialize("") != Ipopt::Solve_Succeeded) throw InvalidArgument("Ipopt failed to initialise");
  const Ipopt::ApplicationReturnStatus status = app->OptimizeTNLP(Ipopt::SmartPtr<Ipopt::TNLP>(GetRawPtr(nlp)));
  if (nlp->failure_) std::rethrow_exception(nlp->failure_);
  Result r;
  r.status =
      nlp->evaluation_limit_reached_ ? "Ipopt: stopped at the evaluation limit before converging" : describe(status);
  r.success = status == Ipopt::Solve_Succeeded || status == Ipopt::Solved_To_Acceptable_Level;
  r.iterations = nlp->iterations_;
  r.evaluations = nlp->evaluations_;
  // Ipopt's final point, unless an earlier evaluated (feasible) point was better, possible when it
  // stops early; with constraints also when its final point is infeasible and a feasible one was seen.
  const bool final_usable =
      !nlp->final_x_.empty() && (problem.constraints.empty() || nlp->best_x_.empty() || nlp->feasible(nlp->final_x_));
  if (final_usable && !(nlp->best_ < nlp->final_value_)) {
    r.x = nlp->final_x_;
    r.value = nlp->final_value_;
    // Ipopt's optimality test (scaled KKT error below tol, or below acceptable_tol for 15
    // iterations) is first order, and holds at its final point only.
    if (r.success && !nlp->evaluation_limit_reached_) {
      r.converged = true;
      r.criterion =
          status == Ipopt::Solve_Succeeded
              ? "Ipopt's optimality (scaled KKT error below " + short_number(settings.relative_tolerance) + ")"
              : "Ipopt's acceptable level (scaled KKT error below its acceptable tolerance)";
    }
  } else if (!nlp->best_x_.empty()) {
    r.x = nlp->best_x_;
    r.value = nlp->best_;
  } else {
    r.x = problem.start;
    r.value = std::numeric_limits<double>::quiet_NaN();
  }
  return r;
}

}  // namespace navtune::optim::detail
