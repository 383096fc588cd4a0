#include "capi_session.hpp"

#include <algorithm>
#include <cmath>

#include "cabledyn_core/base/errors.hpp"
#include "cabledyn_core/model/model_checkpoint.hpp"
#include "capi_entry.hpp"

namespace cabledyn::capi {

void require_finite_array(const double* data, int count, const char* function, const char* name) {
  for (int k = 0; k < count; ++k)
    if (!std::isfinite(data[k]))
      throw InputError(function, std::string(name) + "[" + std::to_string(k) + "]", "is not finite",
                       format_value(data[k]));
}

void require_finite_output(const double* data, long long count, const char* function, const char* name) {
  for (long long k = 0; k < count; ++k)
    if (!std::isfinite(data[k]))
      throw ConvergenceError(function, std::string(name) + "[" + std::to_string(k) + "]",
                             "evaluated to a non-finite value", format_value(data[k]));
}

std::vector<env::FluidSample> host_fluid_samples(const double* velocity, const double* acceleration,
                                                 const double* waterline_z, int n, const char* function) {
  require_array(velocity, 3LL * n, function, "fluid_velocity");
  require_array(acceleration, 3LL * n, function, "fluid_acceleration");
  require_array(waterline_z, n, function, "waterline_z");
  require_finite_array(velocity, 3 * n, function, "fluid_velocity");
  require_finite_array(acceleration, 3 * n, function, "fluid_acceleration");
  require_finite_array(waterline_z, n, function, "waterline_z");
  std::vector<env::FluidSample> samples(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    samples[i].velocity = Eigen::Vector3d(velocity + 3 * i);
    samples[i].acceleration = Eigen::Vector3d(acceleration + 3 * i);
    samples[i].surface_z = waterline_z[i];
  }
  return samples;
}

std::unique_ptr<Session> make_session(std::unique_ptr<model::Model> model, bool aggregate) {
  auto session = std::make_unique<Session>();
  session->aggregate = aggregate;
  const auto& points = model->points();
  const auto& spec = model->spec();
  // Point route: every held point with a line end. Aggregate route: the Coupled/Vessel points
  // only, attached or not (the original's layout). Free/Connect points are the model's own
  // DOFs (the junction scheme), never the host's.
  std::vector<bool> attached(points.size(), false);
  if (aggregate) {
    for (std::size_t k = 0; k < points.size(); ++k)
      attached[k] = spec.points[k].kind == model::PointKind::kCoupled || spec.points[k].kind == model::PointKind::kVessel;
  } else {
    for (const model::LineSpec& line : spec.lines) {
      attached[model->point_index(line.end_a_point)] = true;
      attached[model->point_index(line.end_b_point)] = true;
    }
  }
  for (std::size_t k = 0; k < points.size(); ++k)
    if (spec.points[k].kind == model::PointKind::kFree) attached[k] = false;
  session->block_of_point.assign(points.size(), -1);
  for (std::size_t k = 0; k < points.size(); ++k)
    if (attached[k]) {
      session->block_of_point[k] = static_cast<int>(session->coupled_points.size());
      session->coupled_points.push_back(static_cast<int>(k));
    }
  const int tension_lines = static_cast<int>(model->lines().size());
  const int cables = static_cast<int>(model->hermite_lines().size());
  for (int k = 0; k < tension_lines; ++k) session->lines_by_id.push_back(k);
  for (int k = 0; k < cables; ++k) session->lines_by_id.push_back(-1 - k);
  const auto id_of = [&](int entry) { return entry >= 0 ? model->lines()[entry].id : model->hermite_lines()[-1 - entry].id; };
  std::sort(session->lines_by_id.begin(), session->lines_by_id.end(), [&](int a, int b) { return id_of(a) < id_of(b); });
  session->model = std::move(model);
  return session;
}

void apply_coupled_motion(Session& session, const double* q, const double* v, const double* a) {
  model::Model& model = *session.model;
  const std::vector<std::uint8_t> before = model::save_state(model);
  try {
    for (std::size_t block = 0; block < session.coupled_points.size(); ++block) {
      dynamics::EndMotion motion;
      for (int c = 0; c < 3; ++c) {
        motion.position[c] = q[3 * block + c];
        motion.velocity[c] = v[3 * block + c];
        motion.acceleration[c] = a[3 * block + c];
      }
      model.host_motion().set_current(static_cast<std::size_t>(session.coupled_points[block]), motion);
    }
    model.start_dynamics();  // ends at the new motion, interior accelerations re-solved
  } catch (...) {
    model::restore_state(model, before);
    throw;
  }
}

void coupled_loads(Session& session, double* loads) {
  model::Model& model = *session.model;
  const int n = session.coupled_dof_count();
  std::fill(loads, loads + n, 0.0);
  for (int k = 0; k < static_cast<int>(model.lines().size()); ++k) {
    const Eigen::Matrix<double, 6, 1> reaction = model.stepper(k).end_reactions(model.committed_state(k), model.time());
    const model::LineSpec& line = model.spec().lines[k];
    // The deck's ends, moved by the host's detachments (MoorDyn's BreakLine) in their order:
    // a detached end sits on its new free point, whose load stays in the model.
    int end_points[2] = {line.end_a_point, line.end_b_point};
    for (const model::Model::HostDetachment& detachment : model.host_detachments())
      for (int& point : end_points)
        if (detachment.line == line.id && detachment.point == point) point = detachment.reserve_point;
    const auto block_of = [&](int id) {  // a point added after the session's layout is free
      const auto index = static_cast<std::size_t>(model.point_index(id));
      return index < session.block_of_point.size() ? session.block_of_point[index] : -1;
    };
    const int blocks[2] = {block_of(end_points[0]), block_of(end_points[1])};
    for (int end = 0; end < 2; ++end)
      if (blocks[end] >= 0)  // a free point's end load stays in the model
        for (int c = 0; c < 3; ++c) loads[3 * blocks[end] + c] += reaction[3 * end + c];
  }
  // A bending cable gives its end reaction with its end node's inertia, at the committed
  // state (so a restored state gives the same load); a connection moment is not in the xyz
  // layout.
  for (std::size_t k = 0; k < model.hermite_lines().size(); ++k) {
    const Eigen::Matrix<double, 6, 1> reaction = model.hermite_end_reactions(static_cast<int>(k));
    const model::HermiteLineSpec& spec = model.spec().hermite_lines[k];
    const int blocks[2] = {session.block_of_point[model.point_index(spec.end_a_point)],
                           session.block_of_point[model.point_index(spec.end_b_point)]};
    for (int end = 0; end < 2; ++end)
      if (blocks[end] >= 0)
        for (int c = 0; c < 3; ++c) loads[3 * blocks[end] + c] += reaction[3 * end + c];
  }
  require_finite_output(loads, n, "coupled loads", "coupled_loads");
}

void Session::require_deck(const char* function) const {
  if (!model)
    throw InputError(function, "handle",
                     "was initialised from raw arrays (CableDyn_InitLine/InitLines): it has no deck points, "
                     "channels or objects; this call needs CableDyn_InitDeck");
}

}  // namespace cabledyn::capi
