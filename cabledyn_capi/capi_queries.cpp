// Size and object queries of the C ABI (docs/capi.md "Queries", "Object queries"): counts,
// object inventory, line values along a line, point states and OUTPUTS channels, all read
// from the committed state.
#include <algorithm>
#include <cmath>
#include <span>
#include <string>
#include <string_view>

#include "cabledyn_core/io/channels.hpp"
#include "cabledyn_core/io/node_geometry.hpp"
#include "cabledyn_core/model/model_outputs.hpp"
#include "capi_entry.hpp"

namespace {

using cabledyn::InputError;
using cabledyn::capi::Handle;
using cabledyn::capi::Needs;
using cabledyn::capi::Session;

constexpr int kMaxTokenLength = 64;

// A counting query: its value, or 0 with the status in *err_stat.
template <class Count>
int count_query(void* handle, const char* function, int* err_stat, Count&& count) {
  int value = 0;
  *err_stat = cabledyn::capi::entry(handle, function, Needs::kModel, [&](Handle& h) {
    value = count(*h.session);
    return CD_C_OK;
  });
  return *err_stat == CD_C_OK ? value : 0;
}

void require_index(int index, int count, const char* function, const char* what) {
  if (index < 0 || index >= count)
    throw InputError(function, "index", std::string("is out of range: the model has ") + std::to_string(count) + " " +
                                            what + " (0-based indices)",
                     std::to_string(index));
}

// EI = 0 lines and bending cables.
int line_count(const Session& session) { return static_cast<int>(session.lines_by_id.size()); }

int object_count(const Session& session, int kind, const char* function) {
  session.require_deck(function);
  switch (kind) {
    case CD_C_OBJ_LINE: return line_count(session);
    case CD_C_OBJ_POINT: return session.point_count();
    case CD_C_OBJ_BODY:
    case CD_C_OBJ_ROD: return 0;  // bodies and rods arrive with their issue
    default: throw InputError(function, "kind", "is not one of CD_C_OBJ_LINE .. CD_C_OBJ_ROD", std::to_string(kind));
  }
}

[[noreturn]] void throw_unknown_quantity(int quantity, const char* function) {
  throw InputError(function, "quantity", "is not one of CD_C_LINE_POSITION .. CD_C_LINE_SEGMENT_TENSION",
                   std::to_string(quantity));
}

// One quantity along a bending cable, End A first, as its OUTPUTS channels give it: node
// centrelines and their rates, node tensions, the cable's own curvature and EI kappa (the
// connection moment at a restrained end), the angles of the exact tangent r', element-mean
// axial forces per segment.
std::vector<double> cable_values(const cabledyn::model::HermiteLineResult& cable, int quantity, const char* function) {
  const int nodes = cable.line->node_count();
  const auto as_vector = [](const Eigen::VectorXd& x) { return std::vector<double>(x.data(), x.data() + x.size()); };
  std::vector<double> values;
  switch (quantity) {
    case CD_C_LINE_POSITION: return as_vector(cable.positions);
    case CD_C_LINE_VELOCITY: return as_vector(cable.velocities);
    case CD_C_LINE_ACCELERATION: return as_vector(cable.accelerations);
    case CD_C_LINE_TENSION: return cabledyn::model::node_tensions(cable);
    case CD_C_LINE_CURVATURE: return cable.node_curvature;
    case CD_C_LINE_BEND_MOMENT: return cable.node_bend_moment;
    case CD_C_LINE_DECLINATION:
    case CD_C_LINE_AZIMUTH:
      for (int i = 0; i < nodes; ++i) {
        const cabledyn::io::TangentAngles angles = cabledyn::io::tangent_angles(cable.state->q.segment<3>(6 * i + 3));
        values.push_back(quantity == CD_C_LINE_DECLINATION ? angles.declination : angles.azimuth);
      }
      return values;
    case CD_C_LINE_SEGMENT_TENSION: return cable.element_tension;
    default: throw_unknown_quantity(quantity, function);
  }
}

// One quantity along an EI = 0 line, End A first.
std::vector<double> tension_line_values(const cabledyn::model::LineResult& line, int quantity, const char* function) {
  const int nodes = line.line->node_count();
  const std::span<const double> q(line.state->q.data(), static_cast<std::size_t>(line.state->q.size()));
  std::vector<double> values;
  switch (quantity) {
    case CD_C_LINE_POSITION: return {q.begin(), q.end()};
    case CD_C_LINE_VELOCITY: return {line.state->v.data(), line.state->v.data() + 3 * nodes};
    case CD_C_LINE_ACCELERATION: return {line.state->a.data(), line.state->a.data() + 3 * nodes};
    case CD_C_LINE_TENSION: return cabledyn::model::node_tensions(line);
    case CD_C_LINE_CURVATURE: return cabledyn::io::node_curvatures(q);
    case CD_C_LINE_BEND_MOMENT: return std::vector<double>(static_cast<std::size_t>(nodes), 0.0);  // EI = 0
    case CD_C_LINE_DECLINATION:
    case CD_C_LINE_AZIMUTH:
      for (int i = 0; i < nodes; ++i) {
        const cabledyn::io::TangentAngles angles = cabledyn::io::node_tangent_angles(q, i);
        values.push_back(quantity == CD_C_LINE_DECLINATION ? angles.declination : angles.azimuth);
      }
      return values;
    case CD_C_LINE_SEGMENT_TENSION: return line.element_tension;
    default: throw_unknown_quantity(quantity, function);
  }
}

void copy3(const Eigen::Vector3d& from, double* to) {
  if (to != nullptr)
    for (int c = 0; c < 3; ++c) to[c] = from[c];
}

}  // namespace

extern "C" {

int CableDyn_NCoupledDOF(void* handle, int* err_stat) {
  return count_query(handle, "CableDyn_NCoupledDOF", err_stat, [](const Session& s) { return s.coupled_dof_count(); });
}

int CableDyn_NPoints(void* handle, int* err_stat) {
  return count_query(handle, "CableDyn_NPoints", err_stat, [](const Session& s) { return s.point_count(); });
}

int CableDyn_NLines(void* handle, int* err_stat) {
  return count_query(handle, "CableDyn_NLines", err_stat,
                     [](const Session& s) { return s.raw ? s.raw->line_count() : line_count(s); });
}

int CableDyn_NObjects(void* handle, int kind, int* err_stat) {
  return count_query(handle, "CableDyn_NObjects", err_stat,
                     [&](const Session& s) { return object_count(s, kind, "CableDyn_NObjects"); });
}

void CableDyn_GetObjectInfo(void* handle, int kind, int index, int* id, int* n_nodes, int* subtype, int* err_stat) {
  const char* const function = "CableDyn_GetObjectInfo";
  *err_stat = cabledyn::capi::entry(handle, function, Needs::kModel, [&](Handle& h) {
    const Session& session = *h.session;
    require_index(index, object_count(session, kind, function), function, "objects of this kind");
    int values[3] = {0, 1, 0};
    if (kind == CD_C_OBJ_LINE) {
      const int entry = session.lines_by_id[index];
      if (entry >= 0) {
        const auto& line = session.model->lines()[entry];
        values[0] = line.id;
        values[1] = line.line->node_count();
        values[2] = 0;  // EI = 0
      } else {
        const auto& cable = session.model->hermite_lines()[-1 - entry];
        values[0] = cable.id;
        values[1] = cable.line->node_count();
        values[2] = 1;  // finite EI
      }
    } else {
      const auto& point = session.model->points()[index];
      values[0] = point.id;
      // The original's 1 Fixed, 2 Coupled, 3 Free, 4 Connect (the deck's word: the model
      // keeps Free and Connect as one kind).
      using Kind = cabledyn::model::PointKind;
      const auto& connect = session.connect_point_ids;
      const bool is_connect = std::find(connect.begin(), connect.end(), point.id) != connect.end();
      values[2] = point.kind == Kind::kFixed ? 1 : point.kind == Kind::kFree ? (is_connect ? 4 : 3) : 2;
    }
    if (id) *id = values[0];
    if (n_nodes) *n_nodes = values[1];
    if (subtype) *subtype = values[2];
    return CD_C_OK;
  });
}

void CableDyn_GetLineValues(void* handle, int index, int quantity, double* out, int n_out, int* err_stat) {
  const char* const function = "CableDyn_GetLineValues";
  *err_stat = cabledyn::capi::entry(handle, function, Needs::kModel, [&](Handle& h) {
    const Session& session = *h.session;
    session.require_deck(function);
    require_index(index, line_count(session), function, "lines");
    const int entry = session.lines_by_id[index];
    const std::vector<double> values =
        entry < 0 ? cable_values(session.model->hermite_lines()[-1 - entry], quantity, function)
                  : tension_line_values(session.model->lines()[entry], quantity, function);
    cabledyn::capi::require_size(n_out, static_cast<long long>(values.size()), function, "n_out",
                                 "the value count of this quantity");
    cabledyn::capi::require_array(out, n_out, function, "out");
    cabledyn::capi::require_finite_output(values.data(), n_out, function, "out");
    std::copy(values.begin(), values.end(), out);
    return CD_C_OK;
  });
}

void CableDyn_GetPointState(void* handle, int index, double* pos, double* vel, double* force, int* err_stat) {
  const char* const function = "CableDyn_GetPointState";
  *err_stat = cabledyn::capi::entry(handle, function, Needs::kModel, [&](Handle& h) {
    const Session& session = *h.session;
    session.require_deck(function);
    require_index(index, session.point_count(), function, "points");
    const cabledyn::model::PointResult& point = session.model->points()[index];
    for (const Eigen::Vector3d* v : {&point.motion.position, &point.motion.velocity, &point.force})
      if (!v->allFinite()) throw cabledyn::ConvergenceError(function, "point " + std::to_string(point.id), "state is not finite");
    copy3(point.motion.position, pos);
    copy3(point.motion.velocity, vel);
    copy3(point.force, force);
    return CD_C_OK;
  });
}

void CableDyn_GetBodyState(void* handle, int index, double* pose, double* vel, double* acc, double* wrench,
                           int* err_stat) {
  (void)pose, (void)vel, (void)acc, (void)wrench;
  const char* const function = "CableDyn_GetBodyState";
  *err_stat = cabledyn::capi::entry(handle, function, Needs::kModel, [&](Handle&) {
    require_index(index, 0, function, "bodies");
    return CD_C_OK;
  });
}

void CableDyn_GetRodState(void* handle, int index, double* nodes, int n_nodes, double* pose, double* vel,
                          double* wrench, int* err_stat) {
  (void)nodes, (void)n_nodes, (void)pose, (void)vel, (void)wrench;
  const char* const function = "CableDyn_GetRodState";
  *err_stat = cabledyn::capi::entry(handle, function, Needs::kModel, [&](Handle&) {
    require_index(index, 0, function, "rods");
    return CD_C_OK;
  });
}

void CableDyn_EvalChannel(void* handle, const char* token, int token_len, double* value, int* err_stat) {
  const char* const function = "CableDyn_EvalChannel";
  *value = 0.0;
  *err_stat = cabledyn::capi::entry(handle, function, Needs::kModel, [&](Handle& h) {
    if (token == nullptr) throw InputError(function, "token", "is NULL");
    if (token_len < 1) throw InputError(function, "token_len", "must be at least 1", std::to_string(token_len));
    std::string_view text(token, static_cast<std::size_t>(token_len));
    text = text.substr(0, text.find('\0'));
    while (!text.empty() && (text.back() == ' ' || text.back() == '\t')) text.remove_suffix(1);
    if (text.empty()) throw InputError(function, "token", "is empty");
    if (text.size() > kMaxTokenLength)
      throw InputError(function, "token", "is longer than 64 characters", std::to_string(text.size()));
    h.session->require_deck(function);
    const cabledyn::model::Model& model = *h.session->model;
    const cabledyn::io::ChannelSpec channel = cabledyn::io::parse_channel(text, 0, cabledyn::model::output_catalog(model));
    cabledyn::model::require_evaluable(std::span(&channel, 1));
    const double result = cabledyn::model::channel_value(model, channel);
    cabledyn::capi::require_finite_output(&result, 1, function, "value");
    *value = result;
    return CD_C_OK;
  });
}

}  // extern "C"
