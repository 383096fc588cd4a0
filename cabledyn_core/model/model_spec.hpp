// The solver-facing description of a model: what model/ builds solver objects from. It is
// plain data, filled from a Deck (model/deck_to_spec) or by a host directly (the C ABI), so
// the model never sees deck text and the deck never sees solver types.
#pragma once

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "cabledyn_core/dynamics/hermite_line_stepper.hpp"
#include "cabledyn_core/dynamics/tension_line_stepper.hpp"
#include "cabledyn_core/env/current.hpp"
#include "cabledyn_core/env/environment.hpp"
#include "cabledyn_core/line/hermite_line.hpp"
#include "cabledyn_core/line/tension_line.hpp"
#include "cabledyn_core/object/point.hpp"
#include "cabledyn_core/object/rigid_body.hpp"
#include "cabledyn_core/object/rigid_motion.hpp"
#include "cabledyn_core/statics/point_equilibrium.hpp"

namespace cabledyn::model {

enum class PointKind {
  kFixed,    ///< an anchor, held
  kCoupled,  ///< a fairlead driven by the host or a motion file (held in statics)
  kVessel,   ///< as Coupled (standalone: a prescribed vessel point)
  kFree,     ///< a Free or Connect point: three translational DOFs (docs/points.md)
  kBody,     ///< carried by a prescribed body (PointSpec::body); position = body-frame offset
};

struct PointSpec {
  int id{0};
  PointKind kind{PointKind::kFixed};
  Eigen::Vector3d position{Eigen::Vector3d::Zero()};  ///< m, global (kFree: the initial guess)
  int deck_line{0};                                  ///< 0 when not from a deck
  object::PointParams params{};                      ///< kFree only: mass, volume, CdA, Ca
  int body{0};                                       ///< kBody only: the BodySpec id
};

/// What makes a body free (a Rigid6 row): its parameters and how it is stepped
/// (docs/bodies_vessels.md "Free Rigid6 bodies").
struct FreeBodySpec {
  object::RigidBodyParams params;
  /// bodyScheme staggered was asked for; false (the default monolithic) runs staggered too,
  /// with a note (the monolithic body scheme is not built).
  bool staggered_requested{true};
  /// bodySubstep accuracy: each step divided so that omega dt_sub <= 0.4; none: never divided.
  bool substeps{true};
  /// bodyIC deck: the body starts at its deck pose, at rest, instead of its static equilibrium.
  bool at_deck_pose{false};
};

/// A body: prescribed (a Fixed body, or a Coupled body driven by the host or held at its deck
/// pose) or free (a Rigid6 row, `free` set). It carries its kBody points rigidly
/// (docs/bodies_vessels.md).
struct BodySpec {
  int id{0};
  /// The pose and its rates; never null once the model is built. A free body: its deck pose
  /// (the initial guess of its statics and the reference of its hydrostatic restoring).
  std::shared_ptr<const object::RigidMotionSource> motion;
  std::optional<FreeBodySpec> free;
  int deck_line{0};
};

struct LineSpec {
  int id{0};
  int end_a_point{0};  ///< point id at End A (fairlead/top)
  int end_b_point{0};  ///< point id at End B (anchor)
  std::vector<line::LineSection> sections;
  bool write_positions{false};  ///< Outputs flag p
  bool write_tensions{false};   ///< Outputs flag t
  int deck_line{0};
};

/// A bending cable (every section's line type has EI > 0): a cubic-Hermite line held at both
/// ends by held points (Fixed, Coupled, Vessel, Body<N>), both ends pinned
/// (docs/theory_hermite_cable.md, "The model route").
struct HermiteLineSpec {
  int id{0};
  int end_a_point{0};  ///< point id at End A (fairlead/top)
  int end_b_point{0};  ///< point id at End B (anchor)
  std::vector<line::HermiteSection> sections;
  /// END CONNECTIONS: kind, stiffness and d0, in the frame of the object holding the end (a
  /// vessel or body point: its body axes; otherwise global axes). Omitted ends are pinned.
  line::HermiteEndConnections connections;
  /// ATTACHMENTS, one entry per attachment (a series expanded), arcs from End A
  /// (line/hermite_attachments: each acts at its nearest node).
  std::vector<line::HermiteAttachment> attachments;
  bool write_positions{false};  ///< Outputs flag p
  bool write_tensions{false};   ///< Outputs flag t
  int deck_line{0};
};

/// The finite-EI options every bending cable of the model shares (docs/options.md).
struct HermiteSettings {
  line::HermiteQuadrature quadrature;  ///< axial/bending_quadrature_order
  bool force_blend{true};              ///< alpha_force_blend
  int max_substeps{1024};              ///< recovery_max_substeps
  dynamics::TensileSafety tensile_safety{dynamics::TensileSafety::kOff};
  double tensile_strain_tolerance{2e-6};
  bool modified_newton{false};         ///< modified_newton
  bool sequenced_statics{false};       ///< cable_statics sequenced (mesh sequencing first)
  bool adaptive_mesh{false};           ///< adaptive_mesh: a fragile static mesh split and polished
  /// maxStrain: a static state with an element-mean strain above it (a line too short for its
  /// span) is refused by name; 0 disables.
  double max_strain{0.5};
  /// Reuse a tangent factor from one step in the next (standalone runs). A host-coupled model
  /// (the C ABI) turns it off: the factor is not checkpointed, so a restored run could differ.
  bool reuse_factor_across_steps{true};
};

/// A FAILURE row (docs/line_failure.md): the listed lines' ends at `point` detach onto a reserve
/// free point (massless, no volume; id = largest point id + row number) when t >= time (time >
/// 0) or when a listed line's end tension there reaches `tension` (tension > 0), whichever
/// comes first; a row fires at most once.
struct FailureSpec {
  int id{0};
  int point{0};            ///< id of the point the ends detach from
  std::vector<int> lines;  ///< ids of lines with an end on `point`
  double time{0.0};        ///< s; 0 disables the time trigger
  double tension{0.0};     ///< N; 0 disables the tension trigger
  int deck_line{0};
};

/// Prescribed motion of one point at one time of the dtM grid.
struct MotionSample {
  double time{0.0};
  int point{0};
  dynamics::EndMotion motion;
};

/// A CONTROL row: a channel commanding the End-A element of EI = 0 lines (model/line_control).
struct ControlChannelSpec {
  int channel{0};            ///< ChannelID, >= 1
  std::vector<int> line_ids;
  int deck_line{0};
};

/// A controlFile row: a channel's Delta L and its rate at a time (the standalone driver).
struct ControlSample {
  double time{0.0};          ///< s
  int channel{0};
  double delta_length{0.0};  ///< m
  double delta_rate{0.0};    ///< m/s
  int file_line{0};          ///< 0 when not from a file
};

/// How the free points (Free/Connect, FAILURE reserve points) are advanced (docs/points.md).
enum class PointScheme {
  kMonolithic,  ///< the junction Newton on the points' accelerations (bodyScheme monolithic)
  kStaggered,   ///< implicit-Euler points around the line step (bodyScheme staggered)
};

struct ClockSpec {
  std::optional<double> dt;     ///< dtM, s
  std::optional<double> t_max;  ///< TMax, s
  bool is_dynamic() const noexcept { return dt.has_value() && t_max.has_value(); }
};

struct ModelSpec {
  std::string name{"model"};
  env::Environment environment;
  std::optional<env::SteadyCurrent> current;  ///< the steady current (statics and dynamics)
  /// The dynamic sea (waves over the current), or null: then the dynamics see the current.
  /// Shared because one immutable sea is read by every line.
  std::shared_ptr<const env::FluidField> sea;
  std::vector<PointSpec> points;
  std::vector<LineSpec> lines;          ///< EI = 0 lines
  std::vector<HermiteLineSpec> hermite_lines;  ///< bending cables (EI > 0)
  HermiteSettings hermite;
  double rho_inf{0.4};
  dynamics::NewtonSettings newton;
  ClockSpec clock;
  /// The static force balance of the free points (docs/points.md).
  statics::PointEquilibriumSettings point_statics;
  /// bodyIC deck: the free points start at their deck position, at rest, instead of at their
  /// static force balance (the lines are still solved with the points held there).
  bool points_at_deck_position{false};
  /// The free points' time integration (bodyScheme; default monolithic, docs/points.md).
  PointScheme point_scheme{PointScheme::kMonolithic};
  /// motionFile rows (every Coupled/Vessel point at every grid time), sorted or not.
  std::vector<MotionSample> motion;
  /// The standalone vessel (vesselMotion or vesselRAO), or null: when set it carries every
  /// Coupled/Vessel point at the vessel-frame offset position - vessel_reference.
  std::shared_ptr<const object::RigidMotionSource> vessel;
  Eigen::Vector3d vessel_reference{Eigen::Vector3d::Zero()};  ///< vesselRef, m
  std::vector<BodySpec> bodies;
  /// FAILURE rows, in row order. The model appends one reserve point per row to its points.
  std::vector<FailureSpec> failures;
  /// CONTROL: the channels and, standalone, their controlFile rows (empty: a host sets them,
  /// Model::line_control()); control_file names the file in messages.
  std::vector<ControlChannelSpec> controls;
  std::vector<ControlSample> control_samples;
  std::string control_file;
};

}  // namespace cabledyn::model
