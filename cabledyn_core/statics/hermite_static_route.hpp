// One attempt of the Hermite static solve on one mesh (internal to statics/): the catenary
// seed and the continuation in lambda EI (spec "Static equilibrium / Hermite path", steps 1
// and 2), or a polish at full EI from a given state (a prolonged or split mesh, a buoyancy
// stage), then the polish at the static tolerance (step 3) and the physical-branch audit
// (step 4). It reports how it failed instead of throwing, so that statics/hermite_cable_statics
// can choose the next route (refinement, grading, the fallback list); the error it would have
// thrown is kept to be rethrown when no route is left.
#pragma once

#include <exception>
#include <optional>
#include <string>

#include <Eigen/Core>

#include "cabledyn_core/base/message_sink.hpp"
#include "cabledyn_core/line/hermite_line.hpp"
#include "cabledyn_core/statics/hermite_cable_statics.hpp"

namespace cabledyn::statics::detail {

enum class RouteFailure {
  kNone,
  kContinuation,  ///< a continuation stage stalled (lambda < 1)
  kBudget,        ///< the continuation ran out of its iteration budget
  kPolish,        ///< the full-EI stage (the polish) did not converge
  kFold,          ///< an element turns by L0 kappa > 0.7
  kUnstable,      ///< the tangent is not positive definite
  kSelfContact,   ///< two non-adjacent parts closer than their diameters
  kElement,       ///< the element refused a state (a singular tangent)
};

const char* failure_name(RouteFailure failure);

struct RouteStart {
  /// Null: the catenary seed and the continuation in EI. Otherwise the state (on this mesh)
  /// polished at full EI.
  const Eigen::VectorXd* state{nullptr};
  /// Minimiser iterations allowed over the whole continuation; 0: no budget.
  long iteration_budget{0};
  /// Run the audit of step 4 (off for an intermediate stage of a continuation in buoyancy).
  bool audit{true};
};

struct RouteAttempt {
  std::optional<HermiteCableStatics> solution;
  RouteFailure failure{RouteFailure::kNone};
  std::exception_ptr error;  ///< what the route would throw
  std::string reason;        ///< its message
  Eigen::VectorXd last_state;  ///< the last accepted iterate (diagnosis, a failed polish)
  int iterations{0};
};

RouteAttempt run_route(const line::HermiteLine& line, const Eigen::Vector3d& r_a, const Eigen::Vector3d& r_b,
                       const HermiteCableStaticsSettings& settings, const RouteStart& start);

/// The three-element (length-weighted) mean of the element-mean axial forces centred on each
/// element (one neighbour at a line end), N.
std::vector<double> three_element_means(const line::HermiteLine& line, const std::vector<double>& element_force);

}  // namespace cabledyn::statics::detail
