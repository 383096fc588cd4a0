// The structural-only lines of the C ABI's CableDyn_InitLine / CableDyn_InitLines
// (docs/capi.md "Raw-array lines"): caller-meshed two-node EI = 0 axial elements on any node
// graph, a consistent mass, no gravity, buoyancy, seabed, hydrodynamics or damping, and no
// static solve. The caller prescribes the listed DOFs (positions, velocities and accelerations
// at the end of each step); the rest follow the Chung-Hulbert generalised-alpha method with
// Newton at a relative residual tolerance of 1e-8, 30 iterations and 12 line-search halvings.
// Lines may share prescribed DOFs through a coupled map (loads summed there).
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include <Eigen/Core>

#include "cabledyn_core/dynamics/generalised_alpha.hpp"

namespace cabledyn::dynamics {

/// One caller-meshed line; indices are 0-based here (the ABI converts its 1-based ones).
struct RawLineSpec {
  int node_count{0};
  std::vector<std::array<int, 2>> elements;  ///< node pair of each element
  std::vector<double> unstretched_length;    ///< m, > 0, one per element
  std::vector<double> axial_stiffness;       ///< EA, N, > 0
  std::vector<double> mass_per_length;       ///< kg/m, > 0
  std::vector<int> prescribed_dofs;          ///< DOF d is node d / 3, component d % 3
  Eigen::VectorXd q0, v0;                    ///< 3 node_count each
};

/// What one step did, over all lines and all attempts.
struct RawStepReport {
  bool converged{true};
  bool stalled{false};   ///< a line search ran out of halvings
  int max_iterations{0}; ///< the largest Newton iteration count of one line
};

class RawTrussSystem {
 public:
  /// coupled_map: empty (each line's prescribed DOFs concatenated, line order) or one 0-based
  /// system DOF per prescribed DOF of every line (every line then has exactly six). Throws
  /// InputError naming the line and the value for anything out of range; ConvergenceError
  /// if the initial accelerations cannot be solved (a singular free mass).
  RawTrussSystem(std::vector<RawLineSpec> lines, std::vector<int> coupled_map, bool tension_only,
                 double rho_inf);
  ~RawTrussSystem();
  RawTrussSystem(const RawTrussSystem&) = delete;
  RawTrussSystem& operator=(const RawTrussSystem&) = delete;

  int line_count() const noexcept { return static_cast<int>(states_.size()); }
  int coupled_dof_count() const noexcept { return coupled_dofs_; }

  /// The committed coupled motion (q, v, a, coupled_dof_count() each). Throws InputError when
  /// lines sharing a system DOF differ there by more than 1e-10 (until a step or an update
  /// makes them equal).
  void coupled_motion(double* q, double* v, double* a) const;

  /// Sets the prescribed DOFs to (q, v, a) without advancing time, keeps the free positions
  /// and velocities and re-solves the free accelerations. Atomic.
  void update_states(const double* q, const double* v, const double* a);

  /// One step of dt with the prescribed motion at its end. A step that does not converge is
  /// retried as two halves (the prescribed motion linear in between), down to dt / 64; if that
  /// fails too, the full step's best iterate is committed and reported unconverged. Throws
  /// ConvergenceError (nothing committed) on a hard failure: a singular tangent or a
  /// non-finite state.
  RawStepReport step(double dt, const double* q, const double* v, const double* a);

  /// The loads by the lines on the host at the coupled DOFs, L = -R with R the reaction of
  /// M a + f_int at the prescribed DOFs, summed over the lines sharing a DOF.
  void loads(double* out) const;

  /// The analytic load Jacobians at the committed state (n x n, column-major), the exact
  /// derivatives of update_states then loads (interior positions and velocities held, interior
  /// accelerations eliminated through the consistent mass): dL/dq = -(K_cc - M_cf M_ff^-1 K_fc),
  /// dL/dv = 0 (no damping), dL/da = -(M_cc - M_cf M_ff^-1 M_fc); summed over shared DOFs.
  void load_jacobians(double* dload_dq, double* dload_dv, double* dload_da) const;

  /// The committed state of line k (3 per node): for checkpoints and queries.
  struct LineState {
    Eigen::VectorXd q, v, a;
  };
  const LineState& state(int k) const { return states_.at(k); }
  /// Sets every line's committed state (sizes checked: InputError).
  void set_states(const std::vector<LineState>& states);
  /// The committed state as one byte record (little-endian): "CDRW", format 1, the record
  /// size, a fingerprint of the lines (connectivity, lengths, stiffness, mass, prescribed DOFs,
  /// map, law, rho_inf), each line's q, v, a, and an FNV-1a 64 checksum. Restoring it and
  /// stepping on is bit-identical to not stopping.
  std::vector<std::uint8_t> save() const;
  std::size_t record_size() const;
  /// Validates everything (size, magic, version, checksum, fingerprint) before changing
  /// anything; throws InputError "checkpoint: ..." naming what does not match.
  void restore(std::span<const std::uint8_t> record);

  /// Axial force of each element of line k at its committed state (N; 0 on a slack element).
  std::vector<double> element_tension(int k) const;

 private:
  struct Line;
  bool step_line(const Line& line, const LineState& start, LineState& end, double dt,
                 RawStepReport& report) const;
  bool interval(const Line& line, const LineState& start, LineState& end, double dt, int depth,
                RawStepReport& report) const;
  void solve_free_accelerations(const Line& line, LineState& state) const;
  static void set_prescribed(const Line& line, const double* q, const double* v, const double* a, LineState& state);

  std::uint64_t fingerprint() const;

  std::vector<Line> lines_;
  std::vector<LineState> states_;
  int coupled_dofs_{0};
  bool tension_only_{false};
  double rho_inf_{0.8};
  GeneralisedAlpha scheme_;
};

}  // namespace cabledyn::dynamics
