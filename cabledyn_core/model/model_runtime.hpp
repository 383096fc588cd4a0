// The model's private runtime structs, shared by model.cpp and the line-system files. Not part
// of the public API: include only from model/*.cpp.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cabledyn_core/model/model.hpp"
#include "cabledyn_core/object/point.hpp"
#include "cabledyn_core/statics/point_line_resolve.hpp"

namespace cabledyn::model {

struct Model::LineRuntime {
  LineSpec spec;
  int point_a{-1}, point_b{-1};  // indices into spec_.points
  int index{-1};                 // into lines_ (the CONTROL channel lookup)
  std::unique_ptr<line::TensionLine> line;
  std::unique_ptr<dynamics::TensionLineStepper> stepper;
  dynamics::TensionLineState committed;
  dynamics::TensionLineState trial;
  /// The junction scheme's cached condensed dynamic end stiffness K_e (6 x 6) and the dt it
  /// was formed at (its mass and damping weights depend on dt).
  statics::Matrix6 end_stiffness{statics::Matrix6::Zero()};
  double end_stiffness_dt{0.0};
};

/// A bending cable: its mesh, stepper and committed/trial states. Its ends are held points.
struct Model::HermiteRuntime {
  HermiteLineSpec spec;
  int point_a{-1}, point_b{-1};  // indices into spec_.points
  std::unique_ptr<line::HermiteLine> line;  // the deck mesh, or the static solve's refined one
  std::unique_ptr<dynamics::HermiteLineStepper> stepper;
  // What the stepper is built from, so it is rebuilt on the statics' mesh.
  dynamics::GeneralisedAlpha scheme;
  dynamics::HermiteStepperSettings stepper_settings;
  const env::FluidField* fluid{nullptr};
  dynamics::HermiteLineState committed;
  dynamics::HermiteLineState trial;
  Eigen::Matrix<double, 6, 1> end_force{Eigen::Matrix<double, 6, 1>::Zero()};  // of committed
  Eigen::Matrix<double, 6, 1> trial_end_force{Eigen::Matrix<double, 6, 1>::Zero()};
  // The END CONNECTIONS moments on the holding objects [A; B], N m (zero at pinned ends).
  Eigen::Matrix<double, 6, 1> end_moment{Eigen::Matrix<double, 6, 1>::Zero()};
  Eigen::Matrix<double, 6, 1> trial_end_moment{Eigen::Matrix<double, 6, 1>::Zero()};
  bool dynamic{false};  // start_dynamics() ran: end forces come from the stepper
};

/// A Free or Connect point: its parameters and its committed state (position, velocity,
/// acceleration), and the line ends attached to it.
struct Model::FreePoint {
  int point{-1};  // index into spec_.points
  std::string name;
  object::PointParams params;
  dynamics::EndMotion committed;
  struct Attachment {
    int line{-1};      // index into lines_
    bool end_b{false};  // which end of that line
  };
  std::vector<Attachment> attachments;
  /// A lower bound of the force scale its junction residual is judged against (N). Zero for a
  /// deck point; for a reserve point the force it held when it failed or the heaviest element
  /// of its lines: its own weight is zero and its line-end force tends to zero, so the force
  /// alone would never scale the residual (docs/line_failure.md).
  double force_floor{0.0};
};

/// One FAILURE row at run time: its reserve point and whether it fired.
struct Model::FailureRuntime {
  FailureSpec spec;
  int point{-1};    // index of the failing point in spec_.points
  int reserve{-1};  // index of the reserve point in spec_.points
  std::vector<int> lines;  // indices into lines_, in the row's order
  bool fired{false};
};

/// The line ends and free points as the deck gave them, before any failure (for replay).
struct Model::InitialTopology {
  std::vector<int> point_a, point_b;  // per line
  std::vector<FreePoint> free_points;  // the deck's free points (their attachments)
  std::vector<int> system_lines;
};

/// The state the junction scheme advances: every free point and every system line.
struct Model::SystemState {
  std::vector<dynamics::EndMotion> points;       // per free point
  std::vector<dynamics::TensionLineState> lines;  // per system line (system_lines_ order)
};

/// A free Rigid6 body: its parameters and committed motion, and during a step the staggered
/// predictor's motion at the step's end (what its points carry to the lines then).
struct Model::FreeBody {
  int body{-1};  // index into spec_.bodies
  std::string name;
  object::RigidBodyParams params;
  object::RigidMotion committed;
  object::RigidMotion predicted;
  double step_end{0.0};   // t + dt of the step under way
  bool stepping{false};   // between the predictor and the corrector
  double length_scale{1.0};  // its largest attachment arm (m), at least 1
};

}  // namespace cabledyn::model
