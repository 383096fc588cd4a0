// The KINSOL fallback of the point force balance (spec "Rigid-body initial condition"; the
// nonlinear solver where the trust region fails): KINSOL's line-search Newton on R(x) = 0 with
// a dense direct linear solver fed the system's Jacobian. Everything KINSOL allocates hangs
// off one SUNContext owned by this call, so concurrent models do not share state.
#include <cstdlib>
#include <memory>

#include <kinsol/kinsol.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_config.h>
#include <sundials/sundials_context.h>
#include <sunlinsol/sunlinsol_dense.h>
#include <sunmatrix/sunmatrix_dense.h>

#include "cabledyn_core/base/errors.hpp"
#include "cabledyn_core/statics/point_equilibrium.hpp"

namespace cabledyn::statics {
namespace {

struct KinsolProblem {
  PointSystem* system{nullptr};
  Eigen::VectorXd last_x;
  PointSystemEvaluation last;
  bool have_last{false};
  bool used_difference{false};
};

Eigen::Map<Eigen::VectorXd> view(N_Vector v) {
  return {N_VGetArrayPointer(v), static_cast<Eigen::Index>(N_VGetLength(v))};
}

bool evaluate(KinsolProblem& problem, const Eigen::VectorXd& x) {
  try {
    problem.last = problem.system->evaluate(x);
    problem.system->accept();  // KINSOL's iterates warm-start the next line re-solves
    problem.last_x = x;
    problem.have_last = problem.last.residual.allFinite();
    return problem.have_last;
  } catch (const Error&) {
    problem.have_last = false;
    return false;
  }
}

int residual_callback(N_Vector u, N_Vector f, void* data) {
  auto& problem = *static_cast<KinsolProblem*>(data);
  const Eigen::VectorXd x = view(u);
  if (!evaluate(problem, x)) return 1;  // recoverable: KINSOL shortens the step
  view(f) = problem.last.residual;
  return 0;
}

int jacobian_callback(N_Vector u, N_Vector, SUNMatrix jacobian, void* data, N_Vector, N_Vector) {
  auto& problem = *static_cast<KinsolProblem*>(data);
  const Eigen::VectorXd x = view(u);
  if (!problem.have_last || problem.last_x != x) {
    if (!evaluate(problem, x)) return 1;
  }
  Eigen::MatrixXd matrix = problem.last.jacobian;
  if (!problem.last.analytic) {
    matrix = difference_jacobian(*problem.system, x, 1e-6 * problem.system->length_scale());
    problem.used_difference = true;
  }
  const int n = static_cast<int>(x.size());
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) SM_ELEMENT_D(jacobian, i, j) = matrix(i, j);
  return 0;
}

std::string flag_name(long flag) {
  char* name = KINGetReturnFlagName(flag);
  std::string out = name ? name : "unknown flag";
  std::free(name);
  return out;
}

}  // namespace

bool solve_point_equilibrium_kinsol(PointSystem& system, Eigen::VectorXd& x, double tolerance,
                                    int max_iterations, int& iterations, std::string& reason) {
  const int n = static_cast<int>(x.size());
  SUNContext context = nullptr;
  if (SUNContext_Create(nullptr, &context) != 0) {
    reason = "could not create a SUNDIALS context";
    return false;
  }
  KinsolProblem problem;
  problem.system = &system;
  N_Vector u = N_VNew_Serial(n, context);
  N_Vector scale = N_VNew_Serial(n, context);
  SUNMatrix matrix = SUNDenseMatrix(n, n, context);
  SUNLinearSolver solver = SUNLinSol_Dense(u, matrix, context);
  void* memory = KINCreate(context);
  view(u) = x;
  N_VConst(1.0, scale);
  bool ok = memory && u && scale && matrix && solver;
  long flag = 0;
  if (ok) {
    ok = KINInit(memory, residual_callback, u) == KIN_SUCCESS &&
         KINSetUserData(memory, &problem) == KIN_SUCCESS &&
         KINSetLinearSolver(memory, solver, matrix) == KINLS_SUCCESS &&
         KINSetJacFn(memory, jacobian_callback) == KINLS_SUCCESS &&
         KINSetFuncNormTol(memory, tolerance) == KIN_SUCCESS &&
         KINSetScaledStepTol(memory, 1e-14) == KIN_SUCCESS &&
         KINSetNumMaxIters(memory, max_iterations) == KIN_SUCCESS &&
         KINSetMaxSetupCalls(memory, 1) == KIN_SUCCESS;  // a fresh Jacobian every iteration
    if (!ok) reason = "KINSOL could not be set up";
  }
  if (ok) {
    flag = KINSol(memory, u, KIN_LINESEARCH, scale, scale);
    long count = 0;
    KINGetNumNonlinSolvIters(memory, &count);
    iterations = static_cast<int>(count);
    ok = flag == KIN_SUCCESS || flag == KIN_INITIAL_GUESS_OK;
    if (!ok) reason = flag_name(flag);
    // The accepted state must be the returned x: evaluate there once more.
    x = view(u);
    if (ok && !evaluate(problem, x)) {
      ok = false;
      reason = "the final iterate cannot be evaluated";
    }
  }
  KINFree(&memory);
  SUNLinSolFree(solver);
  SUNMatDestroy(matrix);
  N_VDestroy(scale);
  N_VDestroy(u);
  SUNContext_Free(&context);
  return ok;
}

}  // namespace cabledyn::statics
