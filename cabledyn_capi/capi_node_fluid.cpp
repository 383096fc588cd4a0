// Host-sampled fluid at the line nodes (ABI 1.4; docs/capi.md "Host-sampled fluid at the
// nodes"). The spec's coupled fluid source ("Currents", last sentence): the model publishes
// its node positions, the host (OpenFAST SeaState, a CFD code) samples velocity,
// acceleration and the local surface there, and the lines read those samples, held, over the
// next step. The samples live in an env::HostFluidField that every line's dynamics read.
#include <algorithm>
#include <cmath>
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

// A line's node positions (3 n, End A first), EI = 0 and bending lines alike.
struct NodeBlock {
  int id;
  const Eigen::VectorXd* positions;
};

// Every line in ascending deck id (the object-query order), with its committed node positions.
std::vector<NodeBlock> node_blocks(const cabledyn::model::Model& model) {
  std::vector<NodeBlock> blocks;
  for (const auto& line : model.lines()) blocks.push_back({line.id, &line.state->q});
  for (const auto& cable : model.hermite_lines()) blocks.push_back({cable.id, &cable.positions});
  std::sort(blocks.begin(), blocks.end(), [](const NodeBlock& a, const NodeBlock& b) { return a.id < b.id; });
  return blocks;
}

int node_count(const cabledyn::model::Model& model) {
  long long n = 0;
  for (const NodeBlock& block : node_blocks(model)) n += block.positions->size() / 3;
  return static_cast<int>(n);
}

// The committed node positions as the sampling points.
void publish_nodes(Session& session) {
  std::size_t index = 0;
  for (const NodeBlock& block : node_blocks(*session.model))
    for (Eigen::Index i = 0; i < block.positions->size() / 3; ++i)
      session.node_fluid->publish_point(index++, block.positions->segment<3>(3 * i));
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
    auto field = std::make_shared<cabledyn::env::HostFluidField>(static_cast<std::size_t>(node_count(model)));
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
  cabledyn::capi::require_array(velocity, 3LL * n, function, "fluid_velocity");
  cabledyn::capi::require_array(acceleration, 3LL * n, function, "fluid_acceleration");
  cabledyn::capi::require_array(waterline_z, n, function, "waterline_z");
  // Everything is checked before a sample changes: a refused call leaves the held samples.
  cabledyn::capi::require_finite_array(velocity, 3 * n, function, "fluid_velocity");
  cabledyn::capi::require_finite_array(acceleration, 3 * n, function, "fluid_acceleration");
  cabledyn::capi::require_finite_array(waterline_z, n, function, "waterline_z");
  cabledyn::model::Model& model = *session.model;
  for (int i = 0; i < n; ++i) {
    cabledyn::env::FluidSample sample;
    sample.velocity = Eigen::Vector3d(velocity + 3 * i);
    sample.acceleration = Eigen::Vector3d(acceleration + 3 * i);
    sample.surface_z = waterline_z[i];
    field.set_sample(static_cast<std::size_t>(i), sample);
  }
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
