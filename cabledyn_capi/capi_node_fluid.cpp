// Host-sampled fluid at the line nodes (ABI 1.4; docs/capi.md "Host-sampled fluid at the
// nodes"). The spec's coupled fluid source ("Currents", last sentence): the model publishes
// its node positions, the host (OpenFAST SeaState, a CFD code) samples velocity,
// acceleration and the local surface there, and the lines read those samples, held, over the
// next step. The samples live in an env::HostFluidField that every line's dynamics read.
#include <memory>
#include <string>
#include <utility>
#include <vector>

#include "capi_entry.hpp"

namespace {

using cabledyn::InputError;
using cabledyn::capi::Handle;
using cabledyn::capi::Needs;
using cabledyn::capi::Session;

// Line entry k of Session::lines_by_id (the object-query order, ascending deck id): its
// committed node positions, 3 per node, End A first, EI = 0 and bending lines alike.
const Eigen::VectorXd& node_positions(const cabledyn::model::Model& model, int entry) {
  return entry >= 0 ? model.lines()[static_cast<std::size_t>(entry)].state->q
                    : model.hermite_lines()[static_cast<std::size_t>(-1 - entry)].positions;
}

int node_count(const Session& session) {
  Eigen::Index n = 0;
  for (const int entry : session.lines_by_id) n += node_positions(*session.model, entry).size() / 3;
  return static_cast<int>(n);
}

// The committed node positions as the sampling points.
void publish_nodes(Session& session) {
  std::size_t index = 0;
  for (const int entry : session.lines_by_id) {
    const Eigen::VectorXd& q = node_positions(*session.model, entry);
    for (Eigen::Index i = 0; i < q.size() / 3; ++i) session.node_fluid->publish_point(index++, q.segment<3>(3 * i));
  }
}

Session& deck_session(Handle& handle, const char* function) {
  handle.session->require_deck(function);  // raw-array lines have no fluid
  return *handle.session;
}

void require_enabled(const Session& session, const char* function) {
  if (!session.node_fluid)
    throw InputError(function, "node fluid fields", "are not enabled: call CableDyn_EnableNodeFluidFields first");
}

int enable(Handle& handle, int* n_nodes) {
  const char* const function = "CableDyn_EnableNodeFluidFields";
  if (n_nodes == nullptr) throw InputError(function, "n_nodes", "is NULL");
  Session& session = deck_session(handle, function);
  cabledyn::model::Model& model = *session.model;
  if (session.aggregate)
    throw InputError(function, "handle",
                     "holds a deck with finite-EI lines (the aggregate route), which runs in still water, as the "
                     "original's: its lines read no host fluid");
  if (!session.node_fluid) {
    // The host's samples are the whole fluid: a deck sea or current beside them would be
    // counted twice.
    const cabledyn::model::ModelSpec& spec = model.spec();
    if (spec.sea)
      throw InputError(function, "deck sea (WaterKin kinematics)",
                       "is set: the host's node samples replace the deck's fluid, so the deck must have none");
    if (spec.current)
      throw InputError(function, "deck current",
                       "is set: the host's node samples carry the current, so the deck must have none");
    if (model.time() != 0.0)
      throw InputError(function, "model time", "must be 0: enable the node fields before the first CableDyn_Step",
                       cabledyn::format_value(model.time()));
    auto field = std::make_shared<cabledyn::env::HostFluidField>(static_cast<std::size_t>(node_count(session)));
    session.node_fluid = field;
    try {
      publish_nodes(session);
      model.use_dynamic_fluid(field);
      model.start_dynamics();  // still water until the first samples: the same accelerations
    } catch (...) {
      session.node_fluid.reset();
      throw;
    }
  }
  *n_nodes = static_cast<int>(session.node_fluid->point_count());
  return CD_C_OK;
}

int update(Handle& handle, const double* velocity, const double* acceleration, const double* waterline_z,
           int n_nodes) {
  const char* const function = "CableDyn_UpdateNodeFluidFields";
  Session& session = deck_session(handle, function);
  require_enabled(session, function);
  cabledyn::env::HostFluidField& field = *session.node_fluid;
  const int n = static_cast<int>(field.point_count());
  cabledyn::capi::require_size(n_nodes, n, function, "n_nodes", "CableDyn_NFluidNodes");
  // Everything is checked before a sample changes: a refused call leaves the held samples.
  const std::vector<cabledyn::env::FluidSample> samples =
      cabledyn::capi::host_fluid_samples(velocity, acceleration, waterline_z, n, function);
  cabledyn::model::Model& model = *session.model;
  for (std::size_t i = 0; i < samples.size(); ++i) field.set_sample(i, samples[i]);
  field.hold(model.time());
  // Samples given before the first step are part of the initial condition: the initial
  // accelerations are re-solved in the fluid they describe.
  if (model.time() == 0.0) model.start_dynamics();
  return CD_C_OK;
}

}  // namespace

extern "C" {

void CableDyn_EnableNodeFluidFields(void* handle, int* n_nodes, int* err_stat) {
  *err_stat = cabledyn::capi::entry(handle, "CableDyn_EnableNodeFluidFields", Needs::kModel,
                                    [&](Handle& h) { return enable(h, n_nodes); });
  if (*err_stat != CD_C_OK && n_nodes != nullptr) *n_nodes = 0;
}

int CableDyn_NFluidNodes(void* handle, int* err_stat) {
  int n = 0;
  *err_stat = cabledyn::capi::entry(handle, "CableDyn_NFluidNodes", Needs::kModel, [&](Handle& h) {
    n = h.session->node_fluid ? static_cast<int>(h.session->node_fluid->point_count()) : 0;
    return CD_C_OK;
  });
  return *err_stat == CD_C_OK ? n : 0;
}

void CableDyn_GetFluidNodeCoordinates(void* handle, double* r, int n_nodes, int* err_stat) {
  const char* const function = "CableDyn_GetFluidNodeCoordinates";
  *err_stat = cabledyn::capi::entry(handle, function, Needs::kModel, [&](Handle& h) {
    Session& session = deck_session(h, function);
    require_enabled(session, function);
    const int n = static_cast<int>(session.node_fluid->point_count());
    cabledyn::capi::require_size(n_nodes, n, function, "n_nodes", "CableDyn_NFluidNodes");
    cabledyn::capi::require_array(r, 3LL * n, function, "r");
    publish_nodes(session);  // the committed positions, after whatever step came last
    const auto points = session.node_fluid->points();
    for (int i = 0; i < n; ++i)
      for (int c = 0; c < 3; ++c) r[3 * i + c] = points[static_cast<std::size_t>(i)][c];
    return CD_C_OK;
  });
}

void CableDyn_UpdateNodeFluidFields(void* handle, const double* fluid_velocity, const double* fluid_acceleration,
                                    const double* waterline_z, int n_nodes, int* err_stat) {
  *err_stat = cabledyn::capi::entry(handle, "CableDyn_UpdateNodeFluidFields", Needs::kModel, [&](Handle& h) {
    return update(h, fluid_velocity, fluid_acceleration, waterline_z, n_nodes);
  });
}

}  // extern "C"
