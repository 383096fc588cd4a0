#include "cabledyn_core/dynamics/raw_truss.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>
#include <memory>
#include <string>

#include <Eigen/SparseCore>
#include <Eigen/SparseLU>

#include "cabledyn_core/base/errors.hpp"

namespace cabledyn::dynamics {

namespace {

using Sparse = Eigen::SparseMatrix<double>;
using Triplets = std::vector<Eigen::Triplet<double>>;

constexpr double kRelativeTolerance = 1e-8;
constexpr int kMaxIterations = 30;
constexpr int kMaxHalvings = 12;
constexpr int kMaxDepth = 6;  // dt / 64
constexpr double kSharedTolerance = 1e-10;

std::string line_name(int k) { return "raw line " + std::to_string(k + 1); }

// Rows and columns `rows` x `cols` of a square sparse matrix (index lists into it).
Sparse sub_matrix(const Sparse& full, const std::vector<int>& rows, const std::vector<int>& cols) {
  std::vector<int> row_of(full.rows(), -1), col_of(full.cols(), -1);
  for (std::size_t i = 0; i < rows.size(); ++i) row_of[rows[i]] = static_cast<int>(i);
  for (std::size_t j = 0; j < cols.size(); ++j) col_of[cols[j]] = static_cast<int>(j);
  Triplets triplets;
  for (int c = 0; c < full.outerSize(); ++c)
    for (Sparse::InnerIterator it(full, c); it; ++it)
      if (row_of[it.row()] >= 0 && col_of[it.col()] >= 0)
        triplets.emplace_back(row_of[it.row()], col_of[it.col()], it.value());
  Sparse out(static_cast<int>(rows.size()), static_cast<int>(cols.size()));
  out.setFromTriplets(triplets.begin(), triplets.end());
  return out;
}

Eigen::VectorXd gather(const Eigen::VectorXd& x, const std::vector<int>& index) {
  Eigen::VectorXd out(static_cast<int>(index.size()));
  for (std::size_t i = 0; i < index.size(); ++i) out[static_cast<int>(i)] = x[index[i]];
  return out;
}

}  // namespace

struct RawTrussSystem::Line {
  std::string name;
  RawLineSpec spec;
  std::vector<int> free, prescribed;  // DOF indices (prescribed in the caller's order)
  std::vector<int> system_dof;        // coupled index of each prescribed DOF
  Sparse mass;                        // consistent, 3 n x 3 n
  Sparse mass_ff;
  // Its factorisation, formed once: the mass does not change (UpdateStates, Jacobians).
  std::unique_ptr<Eigen::SparseLU<Sparse>> mass_ff_lu;
  double force_floor{0.0};            // absolute floor of the residual scale, N

  // Internal force f_int(q) (tension positive pulls the nodes together) and, if asked, the
  // tangent dF/dq as triplets. A slack element of a tension-only line carries nothing.
  void internal(const Eigen::VectorXd& q, bool tension_only, Eigen::VectorXd& force, Triplets* tangent) const {
    force.setZero(q.size());
    for (std::size_t e = 0; e < spec.elements.size(); ++e) {
      const int a = spec.elements[e][0], b = spec.elements[e][1];
      const Eigen::Vector3d chord = q.segment<3>(3 * b) - q.segment<3>(3 * a);
      const double l = chord.norm();
      if (!(l > 0.0)) throw ConvergenceError(name + " element " + std::to_string(e + 1), "length", "is zero: its direction is undefined");
      const Eigen::Vector3d t = chord / l;
      const double l0 = spec.unstretched_length[e], ea = spec.axial_stiffness[e];
      const double strain = l / l0 - 1.0;
      if (tension_only && strain <= 0.0) continue;
      const double tension = ea * strain;
      force.segment<3>(3 * a) -= tension * t;
      force.segment<3>(3 * b) += tension * t;
      if (!tangent) continue;
      const Eigen::Matrix3d k = (ea / l0) * t * t.transpose() + (tension / l) * (Eigen::Matrix3d::Identity() - t * t.transpose());
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) {
          tangent->emplace_back(3 * a + i, 3 * a + j, k(i, j));
          tangent->emplace_back(3 * b + i, 3 * b + j, k(i, j));
          tangent->emplace_back(3 * a + i, 3 * b + j, -k(i, j));
          tangent->emplace_back(3 * b + i, 3 * a + j, -k(i, j));
        }
    }
  }

  Sparse stiffness(const Eigen::VectorXd& q, bool tension_only) const {
    Eigen::VectorXd force;
    Triplets triplets;
    internal(q, tension_only, force, &triplets);
    Sparse k(q.size(), q.size());
    k.setFromTriplets(triplets.begin(), triplets.end());
    return k;
  }
};

RawTrussSystem::RawTrussSystem(std::vector<RawLineSpec> specs, std::vector<int> coupled_map, bool tension_only,
                               double rho_inf)
    : tension_only_(tension_only), rho_inf_(rho_inf), scheme_(GeneralisedAlpha::from_rho_inf(rho_inf)) {
  if (specs.empty()) throw InputError("raw lines", "count", "must be at least 1");
  std::size_t prescribed_total = 0;
  for (const RawLineSpec& s : specs) prescribed_total += s.prescribed_dofs.size();
  if (!coupled_map.empty() && coupled_map.size() != prescribed_total)
    throw InputError("raw lines", "coupled map", "needs one entry per prescribed DOF", std::to_string(coupled_map.size()));
  int next = 0;
  for (std::size_t k = 0; k < specs.size(); ++k) {
    Line line;
    line.name = line_name(static_cast<int>(k));
    line.spec = std::move(specs[k]);
    const RawLineSpec& s = line.spec;
    const std::string name = line_name(static_cast<int>(k));
    const int n = 3 * s.node_count;
    if (s.node_count < 2) throw InputError(name, "node count", "must be at least 2", std::to_string(s.node_count));
    if (s.elements.empty()) throw InputError(name, "element count", "must be at least 1", "0");
    if (s.q0.size() != n || s.v0.size() != n) throw InputError(name, "q0/v0", "need 3 values per node");
    if (!s.q0.allFinite() || !s.v0.allFinite()) throw InputError(name, "q0/v0", "must be finite");
    const std::size_t m = s.elements.size();
    if (s.unstretched_length.size() != m || s.axial_stiffness.size() != m || s.mass_per_length.size() != m)
      throw InputError(name, "element arrays", "need one l0, EA and rho_A per element");
    Triplets mass;
    double largest_ea = 0.0;
    for (std::size_t e = 0; e < m; ++e) {
      const std::string element = name + " element " + std::to_string(e + 1);
      for (const int node : s.elements[e])
        if (node < 0 || node >= s.node_count) throw InputError(element, "node", "is out of range", std::to_string(node + 1));
      if (s.elements[e][0] == s.elements[e][1]) throw InputError(element, "nodes", "must be two different nodes", std::to_string(s.elements[e][0] + 1));
      const double values[3] = {s.unstretched_length[e], s.axial_stiffness[e], s.mass_per_length[e]};
      const char* labels[3] = {"l0", "ea", "rho_a"};
      for (int v = 0; v < 3; ++v)
        if (!(std::isfinite(values[v]) && values[v] > 0.0)) throw InputError(element, labels[v], "must be finite and > 0", format_value(values[v]));
      largest_ea = std::max(largest_ea, s.axial_stiffness[e]);
      // Consistent mass of a two-node bar: rho_A l0 / 6 [2 1; 1 2] per component.
      const double share = s.mass_per_length[e] * s.unstretched_length[e] / 6.0;
      const int a = s.elements[e][0], b = s.elements[e][1];
      for (int c = 0; c < 3; ++c) {
        mass.emplace_back(3 * a + c, 3 * a + c, 2 * share);
        mass.emplace_back(3 * b + c, 3 * b + c, 2 * share);
        mass.emplace_back(3 * a + c, 3 * b + c, share);
        mass.emplace_back(3 * b + c, 3 * a + c, share);
      }
    }
    line.mass.resize(n, n);
    line.mass.setFromTriplets(mass.begin(), mass.end());
    line.force_floor = 1e-12 * largest_ea;
    std::vector<bool> is_prescribed(n, false);
    for (const int d : s.prescribed_dofs) {
      if (d < 0 || d >= n) throw InputError(name, "fixed DOF", "is out of range [1, 3 n_nodes]", std::to_string(d + 1));
      if (is_prescribed[d]) throw InputError(name, "fixed DOF", "is listed twice", std::to_string(d + 1));
      is_prescribed[d] = true;
      line.prescribed.push_back(d);
    }
    for (int d = 0; d < n; ++d)
      if (!is_prescribed[d]) line.free.push_back(d);
    line.mass_ff = sub_matrix(line.mass, line.free, line.free);
    if (!line.free.empty()) {
      line.mass_ff_lu = std::make_unique<Eigen::SparseLU<Sparse>>(line.mass_ff);
      if (line.mass_ff_lu->info() != Eigen::Success) throw ConvergenceError(name, "free mass", "is singular");
    }
    if (coupled_map.empty()) {
      for (std::size_t j = 0; j < line.prescribed.size(); ++j) line.system_dof.push_back(next++);
    } else {
      if (line.prescribed.size() != 6)
        throw InputError(name, "fixed DOFs", "must be exactly 6 with a coupled map", std::to_string(line.prescribed.size()));
      for (int j = 0; j < 6; ++j) {
        const int dof = coupled_map[6 * k + j];
        if (dof < 0) throw InputError(name, "coupled map entry", "must be positive", std::to_string(dof + 1));
        line.system_dof.push_back(dof);
        next = std::max(next, dof + 1);
      }
    }
    lines_.push_back(std::move(line));
  }
  coupled_dofs_ = next;
  if (!coupled_map.empty()) {
    std::vector<bool> used(next, false);
    for (const int dof : coupled_map) used[dof] = true;
    for (int d = 0; d < next; ++d)
      if (!used[d]) throw InputError("raw lines", "coupled map", "must use every system DOF from 1 to its largest entry; missing", std::to_string(d + 1));
  }
  for (Line& line : lines_) {
    LineState state{line.spec.q0, line.spec.v0, Eigen::VectorXd::Zero(line.spec.q0.size())};
    solve_free_accelerations(line, state);
    states_.push_back(std::move(state));
  }
}

RawTrussSystem::~RawTrussSystem() = default;

void RawTrussSystem::solve_free_accelerations(const Line& line, LineState& state) const {
  if (line.free.empty()) return;
  Eigen::VectorXd force;
  line.internal(state.q, tension_only_, force, nullptr);
  Eigen::VectorXd a_prescribed = state.a;
  for (const int d : line.free) a_prescribed[d] = 0.0;
  const Eigen::VectorXd rhs = -gather(force + line.mass * a_prescribed, line.free);
  const Eigen::VectorXd a_free = line.mass_ff_lu->solve(rhs);
  if (!a_free.allFinite()) throw ConvergenceError(line.name, "initial accelerations", "are not finite");
  for (std::size_t i = 0; i < line.free.size(); ++i) state.a[line.free[i]] = a_free[static_cast<int>(i)];
}

// One generalised-alpha step of one line from `start`; `end` arrives with the prescribed DOFs
// at their end values and leaves with the free ones. Returns whether Newton converged (the
// best iterate is in `end` either way); throws on a singular tangent or a non-finite state.
bool RawTrussSystem::step_line(const Line& line, const LineState& start, LineState& end, double dt,
                               RawStepReport& report) const {
  const GeneralisedAlpha& g = scheme_;
  const double beta_dt2 = g.beta * dt * dt;
  // Constant-acceleration predictor for the free DOFs.
  for (const int d : line.free) {
    end.a[d] = start.a[d];
    end.q[d] = start.q[d] + dt * start.v[d] + dt * dt * 0.5 * start.a[d];
  }
  Eigen::VectorXd force, a_alpha, q_alpha;
  const auto residual = [&](const LineState& s, double& scale) {
    q_alpha = (1.0 - g.alpha_f) * s.q + g.alpha_f * start.q;
    a_alpha = (1.0 - g.alpha_m) * s.a + g.alpha_m * start.a;
    line.internal(q_alpha, tension_only_, force, nullptr);
    const Eigen::VectorXd inertia = line.mass * a_alpha;
    const Eigen::VectorXd r = gather(inertia + force, line.free);
    scale = std::max({gather(inertia, line.free).lpNorm<Eigen::Infinity>(),
                      gather(force, line.free).lpNorm<Eigen::Infinity>(), line.force_floor});
    return r;
  };
  const auto set_free = [&](LineState& s, const Eigen::VectorXd& q_free) {
    for (std::size_t i = 0; i < line.free.size(); ++i) {
      const int d = line.free[i];
      s.q[d] = q_free[static_cast<int>(i)];
      s.a[d] = (s.q[d] - start.q[d] - dt * start.v[d] - dt * dt * (0.5 - g.beta) * start.a[d]) / beta_dt2;
      s.v[d] = start.v[d] + dt * ((1.0 - g.gamma) * start.a[d] + g.gamma * s.a[d]);
    }
  };
  if (line.free.empty()) return true;
  set_free(end, gather(end.q, line.free));
  double scale = 0.0;
  Eigen::VectorXd r = residual(end, scale);
  int iterations = 0;
  bool converged = r.lpNorm<Eigen::Infinity>() <= kRelativeTolerance * scale;
  double tangent_norm = 0.0;  // infinity norm of the last tangent (the round-off floor below)
  while (!converged && iterations < kMaxIterations) {
    ++iterations;
    const Sparse k = line.stiffness(q_alpha, tension_only_);
    const Sparse tangent = (1.0 - g.alpha_m) / beta_dt2 * line.mass_ff +
                           (1.0 - g.alpha_f) * sub_matrix(k, line.free, line.free);
    Eigen::VectorXd row_sums = Eigen::VectorXd::Zero(tangent.rows());
    for (int c = 0; c < tangent.outerSize(); ++c)
      for (Sparse::InnerIterator it(tangent, c); it; ++it) row_sums[it.row()] += std::abs(it.value());
    tangent_norm = row_sums.maxCoeff();
    Eigen::SparseLU<Sparse> lu(tangent);
    if (lu.info() != Eigen::Success) throw ConvergenceError(line.name, "step tangent", "is singular");
    const Eigen::VectorXd dx = lu.solve(-r);
    if (!dx.allFinite()) throw ConvergenceError(line.name, "Newton update", "is not finite");
    const Eigen::VectorXd x = gather(end.q, line.free);
    const double norm = r.lpNorm<Eigen::Infinity>();
    double step = 1.0;
    LineState trial = end;
    Eigen::VectorXd trial_r;
    double trial_scale = 0.0;
    int halvings = 0;
    while (true) {
      set_free(trial, x + step * dx);
      trial_r = residual(trial, trial_scale);
      if (trial_r.allFinite() && trial_r.lpNorm<Eigen::Infinity>() < norm) break;
      if (++halvings > kMaxHalvings) break;
      step *= 0.5;
    }
    if (halvings > kMaxHalvings) {
      // No decrease left: accepted if the residual is at the round-off floor of the
      // equations (eps |q| |tangent|: stiff bars cancel large element forces at every node),
      // otherwise a stall.
      const double floor = std::numeric_limits<double>::epsilon() * x.lpNorm<Eigen::Infinity>() * tangent_norm;
      if (norm <= floor) converged = true;
      else report.stalled = true;
      break;
    }
    end = trial;
    r = trial_r;
    scale = trial_scale;
    converged = r.lpNorm<Eigen::Infinity>() <= kRelativeTolerance * scale;
  }
  report.max_iterations = std::max(report.max_iterations, iterations);
  if (!(end.q.allFinite() && end.v.allFinite() && end.a.allFinite()))
    throw ConvergenceError(line.name, "step", "gave a non-finite state");
  return converged;
}

// The interval [t, t + dt] as two halves while a step does not converge, the prescribed motion
// linear in between, to kMaxDepth halvings.
bool RawTrussSystem::interval(const Line& line, const LineState& start, LineState& end, double dt, int depth,
                              RawStepReport& report) const {
  RawStepReport attempt;
  LineState trial = end;
  if (step_line(line, start, trial, dt, attempt)) {
    end = trial;
    report.max_iterations = std::max(report.max_iterations, attempt.max_iterations);
    return true;
  }
  report.max_iterations = std::max(report.max_iterations, attempt.max_iterations);
  if (depth >= kMaxDepth) return false;
  LineState middle = end;
  for (const int d : line.prescribed) {
    middle.q[d] = 0.5 * (start.q[d] + end.q[d]);
    middle.v[d] = 0.5 * (start.v[d] + end.v[d]);
    middle.a[d] = 0.5 * (start.a[d] + end.a[d]);
  }
  if (!interval(line, start, middle, 0.5 * dt, depth + 1, report)) return false;
  return interval(line, middle, end, 0.5 * dt, depth + 1, report);
}

// The prescribed DOFs of one line at the coupled motion (q, v, a).
void RawTrussSystem::set_prescribed(const Line& line, const double* q, const double* v, const double* a,
                                    LineState& state) {
  for (std::size_t j = 0; j < line.prescribed.size(); ++j) {
    const int d = line.prescribed[j], c = line.system_dof[j];
    state.q[d] = q[c];
    state.v[d] = v[c];
    state.a[d] = a[c];
  }
}

RawStepReport RawTrussSystem::step(double dt, const double* q, const double* v, const double* a) {
  if (!(std::isfinite(dt) && dt > 0.0)) throw InputError("raw lines", "dt", "must be finite and > 0", format_value(dt));
  RawStepReport report;
  std::vector<LineState> next = states_;
  for (std::size_t k = 0; k < lines_.size(); ++k) {
    const Line& line = lines_[k];
    set_prescribed(line, q, v, a, next[k]);
    LineState end = next[k];
    if (interval(line, states_[k], end, dt, 0, report)) {
      next[k] = end;
      continue;
    }
    // Subdivision did not cover the interval: the full step's best iterate, reported.
    RawStepReport full;
    step_line(line, states_[k], next[k], dt, full);
    report.converged = false;
    report.stalled = report.stalled || full.stalled;
    report.max_iterations = std::max(report.max_iterations, full.max_iterations);
  }
  states_ = std::move(next);  // every line stepped: commit all
  return report;
}

void RawTrussSystem::update_states(const double* q, const double* v, const double* a) {
  std::vector<LineState> next = states_;
  for (std::size_t k = 0; k < lines_.size(); ++k) {
    const Line& line = lines_[k];
    set_prescribed(line, q, v, a, next[k]);
    solve_free_accelerations(line, next[k]);
  }
  states_ = std::move(next);
}

void RawTrussSystem::coupled_motion(double* q, double* v, double* a) const {
  std::vector<bool> seen(coupled_dofs_, false);
  for (std::size_t k = 0; k < lines_.size(); ++k) {
    const Line& line = lines_[k];
    for (std::size_t j = 0; j < line.prescribed.size(); ++j) {
      const int d = line.prescribed[j], c = line.system_dof[j];
      const double values[3] = {states_[k].q[d], states_[k].v[d], states_[k].a[d]};
      double* out[3] = {q, v, a};
      for (int m = 0; m < 3; ++m) {
        if (seen[c] && std::abs(out[m][c] - values[m]) > kSharedTolerance)
          throw InputError("coupled DOF " + std::to_string(c + 1), "shared state",
                           "differs between the lines that share it by more than 1e-10 (a Step or UpdateStates sets it)",
                           format_value(out[m][c] - values[m]));
        out[m][c] = values[m];
      }
      seen[c] = true;
    }
  }
}

void RawTrussSystem::loads(double* out) const {
  std::fill(out, out + coupled_dofs_, 0.0);
  for (std::size_t k = 0; k < lines_.size(); ++k) {
    const Line& line = lines_[k];
    Eigen::VectorXd force;
    line.internal(states_[k].q, tension_only_, force, nullptr);
    const Eigen::VectorXd reaction = line.mass * states_[k].a + force;
    for (std::size_t j = 0; j < line.prescribed.size(); ++j) out[line.system_dof[j]] -= reaction[line.prescribed[j]];
  }
}

void RawTrussSystem::load_jacobians(double* dload_dq, double* dload_dv, double* dload_da) const {
  const int n = coupled_dofs_;
  std::fill(dload_dq, dload_dq + static_cast<long long>(n) * n, 0.0);
  std::fill(dload_dv, dload_dv + static_cast<long long>(n) * n, 0.0);
  std::fill(dload_da, dload_da + static_cast<long long>(n) * n, 0.0);
  for (std::size_t k = 0; k < lines_.size(); ++k) {
    const Line& line = lines_[k];
    // The interior accelerations eliminated through the consistent mass, the interior positions
    // and velocities held (as the deck route, model/coupled_derivatives.hpp):
    // S_cc - M_cf M_ff^-1 S_fc for S = K and S = M.
    const Sparse k_full = line.stiffness(states_[k].q, tension_only_);
    Eigen::MatrixXd kc = Eigen::MatrixXd(sub_matrix(k_full, line.prescribed, line.prescribed));
    Eigen::MatrixXd mc = Eigen::MatrixXd(sub_matrix(line.mass, line.prescribed, line.prescribed));
    if (!line.free.empty()) {
      const Eigen::SparseLU<Sparse>& lu = *line.mass_ff_lu;
      const Eigen::MatrixXd m_fc = Eigen::MatrixXd(sub_matrix(line.mass, line.free, line.prescribed));
      const Eigen::MatrixXd k_fc = Eigen::MatrixXd(sub_matrix(k_full, line.free, line.prescribed));
      const Eigen::MatrixXd m_cf = m_fc.transpose();  // the mass is symmetric
      kc -= m_cf * Eigen::MatrixXd(lu.solve(k_fc));
      mc -= m_cf * Eigen::MatrixXd(lu.solve(m_fc));
      if (!kc.allFinite() || !mc.allFinite()) throw ConvergenceError(line.name, "load Jacobians", "are not finite");
    }
    for (std::size_t i = 0; i < line.prescribed.size(); ++i)
      for (std::size_t j = 0; j < line.prescribed.size(); ++j) {
        const long long at = line.system_dof[i] + static_cast<long long>(line.system_dof[j]) * n;
        dload_dq[at] -= kc(static_cast<int>(i), static_cast<int>(j));
        dload_da[at] -= mc(static_cast<int>(i), static_cast<int>(j));
      }
  }
}

void RawTrussSystem::set_states(const std::vector<LineState>& states) {
  if (states.size() != states_.size()) throw InputError("raw lines", "state", "has the wrong number of lines");
  for (std::size_t k = 0; k < states.size(); ++k) {
    const int n = static_cast<int>(states_[k].q.size());
    if (states[k].q.size() != n || states[k].v.size() != n || states[k].a.size() != n)
      throw InputError(line_name(static_cast<int>(k)), "state", "has the wrong size");
  }
  states_ = states;
}

std::vector<double> RawTrussSystem::element_tension(int k) const {
  const Line& line = lines_.at(k);
  std::vector<double> out;
  for (std::size_t e = 0; e < line.spec.elements.size(); ++e) {
    const int a = line.spec.elements[e][0], b = line.spec.elements[e][1];
    const double l = (states_[k].q.segment<3>(3 * b) - states_[k].q.segment<3>(3 * a)).norm();
    const double tension = line.spec.axial_stiffness[e] * (l / line.spec.unstretched_length[e] - 1.0);
    out.push_back(tension_only_ ? std::max(tension, 0.0) : tension);
  }
  return out;
}

namespace {

constexpr std::uint32_t kRecordVersion = 1;
constexpr std::size_t kHeaderBytes = 4 + 4 + 8 + 8;

std::uint64_t fnv1a(const std::uint8_t* data, std::size_t size, std::uint64_t hash = 0xcbf29ce484222325ull) {
  for (std::size_t i = 0; i < size; ++i) {
    hash ^= data[i];
    hash *= 0x100000001b3ull;
  }
  return hash;
}

// Little-endian whatever the host.
void put_u64(std::vector<std::uint8_t>& out, std::uint64_t value) {
  for (int b = 0; b < 8; ++b) out.push_back(static_cast<std::uint8_t>(value >> (8 * b)));
}
void put_f64(std::vector<std::uint8_t>& out, double value) { put_u64(out, std::bit_cast<std::uint64_t>(value)); }
std::uint64_t get_u64(const std::uint8_t* p) {
  std::uint64_t value = 0;
  for (int b = 0; b < 8; ++b) value |= static_cast<std::uint64_t>(p[b]) << (8 * b);
  return value;
}

}  // namespace

std::uint64_t RawTrussSystem::fingerprint() const {
  std::vector<std::uint8_t> bytes;
  put_u64(bytes, lines_.size());
  put_u64(bytes, tension_only_ ? 1 : 0);
  put_f64(bytes, rho_inf_);
  for (const Line& line : lines_) {
    put_u64(bytes, static_cast<std::uint64_t>(line.spec.node_count));
    for (std::size_t e = 0; e < line.spec.elements.size(); ++e) {
      put_u64(bytes, static_cast<std::uint64_t>(line.spec.elements[e][0]));
      put_u64(bytes, static_cast<std::uint64_t>(line.spec.elements[e][1]));
      put_f64(bytes, line.spec.unstretched_length[e]);
      put_f64(bytes, line.spec.axial_stiffness[e]);
      put_f64(bytes, line.spec.mass_per_length[e]);
    }
    for (std::size_t j = 0; j < line.prescribed.size(); ++j) {
      put_u64(bytes, static_cast<std::uint64_t>(line.prescribed[j]));
      put_u64(bytes, static_cast<std::uint64_t>(line.system_dof[j]));
    }
  }
  return fnv1a(bytes.data(), bytes.size());
}

std::size_t RawTrussSystem::record_size() const {
  std::size_t values = 0;
  for (const LineState& state : states_) values += 3 * static_cast<std::size_t>(state.q.size());
  return kHeaderBytes + 8 + 8 * values + 8;
}

std::vector<std::uint8_t> RawTrussSystem::save() const {
  std::vector<std::uint8_t> out{'C', 'D', 'R', 'W'};
  for (int b = 0; b < 4; ++b) out.push_back(static_cast<std::uint8_t>(kRecordVersion >> (8 * b)));
  put_u64(out, record_size());
  put_u64(out, fingerprint());
  put_u64(out, states_.size());
  for (const LineState& state : states_)
    for (const Eigen::VectorXd* v : {&state.q, &state.v, &state.a})
      for (int i = 0; i < v->size(); ++i) put_f64(out, (*v)[i]);
  put_u64(out, fnv1a(out.data(), out.size()));
  return out;
}

void RawTrussSystem::restore(std::span<const std::uint8_t> record) {
  const std::size_t expected = record_size();
  if (record.size() != expected)
    throw InputError("checkpoint", "size", "does not match this raw-array model (" + std::to_string(expected) + " bytes)",
                     std::to_string(record.size()));
  if (std::memcmp(record.data(), "CDRW", 4) != 0)
    throw InputError("checkpoint", "magic", "is not a raw-array record (\"CDRW\"): it comes from another kind of model");
  const std::uint32_t version = static_cast<std::uint32_t>(get_u64(record.data() + 4) & 0xffffffffu);
  if (version != kRecordVersion) throw InputError("checkpoint", "format version", "is not 1", std::to_string(version));
  if (get_u64(record.data() + 8) != expected) throw InputError("checkpoint", "stated size", "does not match the record");
  const std::uint64_t checksum = fnv1a(record.data(), record.size() - 8);
  if (get_u64(record.data() + record.size() - 8) != checksum)
    throw InputError("checkpoint", "checksum", "does not match: the record is corrupted");
  if (get_u64(record.data() + 16) != fingerprint())
    throw InputError("checkpoint", "fingerprint", "belongs to other raw-array lines (mesh, properties or layout differ)");
  std::vector<LineState> states = states_;
  const std::uint8_t* p = record.data() + kHeaderBytes + 8;
  for (LineState& state : states)
    for (Eigen::VectorXd* v : {&state.q, &state.v, &state.a})
      for (int i = 0; i < v->size(); ++i, p += 8) {
        (*v)[i] = std::bit_cast<double>(get_u64(p));
        if (!std::isfinite((*v)[i])) throw InputError("checkpoint", "state", "holds a non-finite value");
      }
  states_ = std::move(states);
}

}  // namespace cabledyn::dynamics
