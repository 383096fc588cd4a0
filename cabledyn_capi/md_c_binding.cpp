#include "md_c_binding.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "cabledyn_core/base/errors.hpp"
#include "cabledyn_core/deck/parser.hpp"
#include "cabledyn_core/model/deck_to_spec.hpp"
#include "cabledyn_core/model/model_checkpoint.hpp"
#include "cabledyn_core/model/model_outputs.hpp"
#include "cabledyn/moordyn/MoorDyn_C.h"
#include "capi_entry.hpp"

namespace cabledyn::capi::md_c {

namespace {

// The name a deck passed as text carries in messages; it has no directory part, so relative
// auxiliary paths resolve against the working directory, as the Fortran binding's do.
constexpr const char* kTextDeckName = "MD_C_Init input string";

// OpenFAST's EqualRealNos for doubles: |a - b| <= max(|a + b|, 1) 100 eps / 2.
bool equal_real(double a, double b) {
  const double scale = std::max(std::abs(a + b), 1.0);
  return std::abs(a - b) <= scale * 50.0 * std::numeric_limits<double>::epsilon();
}

bool carried_by_node(model::PointKind kind) {
  return kind == model::PointKind::kCoupled || kind == model::PointKind::kVessel;
}

// MoorDyn's rule: the host's g, rho and depth hold unless the deck sets its own.
void apply_host_environment(deck::Deck& deck, const InitArguments& args) {
  const char* const function = "MD_C_Init";
  deck::Options& options = deck.options;
  if (!options.gravity.given()) {
    if (!(std::isfinite(args.gravity) && args.gravity >= 0.0))
      throw InputError(function, "g", "must be finite and >= 0 (the deck sets no g)", format_value(args.gravity));
    options.gravity.value = args.gravity;
  }
  if (!options.water_density.given()) {
    if (!(std::isfinite(args.water_density) && args.water_density >= 0.0))
      throw InputError(function, "rho", "must be finite and >= 0 (the deck sets no rhoW)",
                       format_value(args.water_density));
    options.water_density.value = args.water_density;
  }
  if (!options.water_depth.given() && !options.bathymetry_file.given()) {
    if (!(std::isfinite(args.water_depth) && args.water_depth > 0.0))
      throw InputError(function, "depth", "must be finite and > 0 (the deck sets no WtrDpth)",
                       format_value(args.water_depth));
    options.water_depth.value = args.water_depth;
  }
}

}  // namespace

ChannelHeader Binding::init(const InitArguments& args) {
  const char* const function = "MD_C_Init";
  end();
  if (args.interp_order != 1 && args.interp_order != 2)
    throw InputError(function, "InterpOrder", "must be 1 (linear) or 2 (quadratic)",
                     std::to_string(args.interp_order));
  if (!(std::isfinite(args.dt) && args.dt > 0.0))
    throw InputError(function, "DT", "must be finite and > 0", format_value(args.dt));
  for (int k = 0; k < 6; ++k)
    if (!std::isfinite(args.ptfm_init[k]))
      throw InputError(function, "PtfmInit[" + std::to_string(k) + "]", "is not finite",
                       format_value(args.ptfm_init[k]));

  deck::ParseSettings settings;
  settings.use = deck::DeckUse::kCoupled;
  deck::Deck deck = args.text_passed ? deck::parse_deck(args.deck, kTextDeckName, settings)
                                     : deck::read_deck(args.deck, settings);
  if (deck.options.water_kin.value.kind == deck::WaterKinSpec::Kind::kSeaState)
    throw InputError("deck line " + std::to_string(deck.options.water_kin.line), "WaterKin SEASTATE",
                     std::string(wave_field_given_ ? "reads the SeaState wave field given by MD_C_SetWaveFieldData, "
                                                   : "needs a SeaState wave field (MD_C_SetWaveFieldData), ") +
                         "a Fortran object of OpenFAST's SeaState module that CableDyn's MD_C face cannot sample: "
                         "run the deck in OpenFAST through the CableDyn module (openfast_glue/moordyn), which samples "
                         "SeaState at the line nodes, or give the deck its own waves (WaterKin)");
  refuse_host_owned_features(deck);
  apply_host_environment(deck, args);
  model::ModelSpec spec = model::deck_to_spec(deck);
  // A correction restores the state and steps again: every bending-cable step from its
  // committed state alone (no factor kept from the step before), so that is bit-identical.
  spec.hermite.reuse_factor_across_steps = false;

  // The coupled points' deck coordinates are where they are with the node at its initial
  // pose (the binding's motion mesh: a node at PtfmInit mapped rigidly onto points at their
  // deck coordinates); their platform-frame offsets follow. The statics start there.
  NodeMotion initial;
  initial.position = Eigen::Vector3d(args.ptfm_init[0], args.ptfm_init[1], args.ptfm_init[2]);
  initial.angles = Eigen::Vector3d(args.ptfm_init[3], args.ptfm_init[4], args.ptfm_init[5]);
  const Eigen::Matrix3d R0 = platform_rotation(initial.angles);
  std::vector<Eigen::Vector3d> offsets(spec.points.size(), Eigen::Vector3d::Zero());
  for (std::size_t k = 0; k < spec.points.size(); ++k)
    if (carried_by_node(spec.points[k].kind)) {
      offsets[k] = R0.transpose() * (spec.points[k].position - initial.position);
      // equal to the deck position to round-off, and bit-consistent with later calls
      spec.points[k].position = carried_point_motion(initial, R0, offsets[k]).position;
    }

  auto model = std::make_unique<model::Model>(std::move(spec), &messages_);
  std::vector<io::ChannelToken> tokens;
  for (const auto& channel : deck.outputs) tokens.push_back({channel.name, channel.line});
  std::vector<io::ChannelSpec> channels = io::parse_channels(tokens, model::output_catalog(*model));
  model::require_evaluable(channels);
  for (const io::ChannelSpec& channel : channels) io::require_openfast_channel_length(channel);
  if (channels.size() > static_cast<std::size_t>(MD_C_MAX_CHANNELS))
    throw InputError(function, "OUTPUTS", "lists more channels than the binding's name buffers hold (at most " +
                                              std::to_string(MD_C_MAX_CHANNELS) + ")",
                     std::to_string(channels.size()));

  std::vector<Eigen::Vector3d> positions;
  for (const auto& point : model->spec().points) positions.push_back(point.position);
  model->host_motion().activate(positions);
  model->set_commit_unconverged(true);
  model->solve_statics();
  model->start_dynamics();
  std::unique_ptr<Session> session = make_session(std::move(model));

  ChannelHeader header;
  for (const io::ChannelSpec& channel : channels) {
    header.names.push_back(channel.token);
    header.units.push_back(io::openfast_unit_label(channel.unit));
  }
  carried_.clear();
  offsets_.clear();
  for (const int point : session->coupled_points) {
    carried_.push_back(carried_by_node(session->model->spec().points[static_cast<std::size_t>(point)].kind));
    offsets_.push_back(offsets[static_cast<std::size_t>(point)]);
  }
  channels_ = std::move(channels);
  interp_order_ = args.interp_order;
  dt_ = args.dt;
  steps_ = 0;
  previous_time_ = -args.dt;  // InputTimePrev: no call has been made
  inputs_.fill(initial);
  state_at_time_ = model::save_state(*session->model);
  motions_.resize(session->coupled_points.size());
  loads_.resize(static_cast<std::size_t>(session->coupled_dof_count()));
  session_ = std::move(session);
  return header;
}

void Binding::block_motions(const NodeMotion& node, std::vector<dynamics::EndMotion>& motions) const {
  const Eigen::Matrix3d R = platform_rotation(node.angles);
  const model::HostMotion& host = session_->model->host_motion();
  for (std::size_t block = 0; block < carried_.size(); ++block)
    motions[block] = carried_[block] ? carried_point_motion(node, R, offsets_[block])
                                     : host.current(static_cast<std::size_t>(session_->coupled_points[block]));
}

bool Binding::update_states(double time, double time_next, const NodeMotion& node) {
  const char* const function = "MD_C_UpdateStates";
  if (!std::isfinite(time)) throw InputError(function, "Time", "is not finite", format_value(time));
  if (!std::isfinite(time_next)) throw InputError(function, "TimeNext", "is not finite", format_value(time_next));
  // The step is the Init dt (the Fortran binding steps N dt too); a host stepping another
  // interval would be integrated wrongly, so it is refused.
  if (std::abs((time_next - time) - dt_) > 1e-6 * dt_)
    throw InputError(function, "TimeNext - Time", "must equal the DT given to MD_C_Init = " + format_value(dt_),
                     format_value(time_next - time));
  model::Model& model = *session_->model;
  const bool correction = equal_real(time, previous_time_);
  if (correction) {
    model::restore_state(model, state_at_time_);  // repeat t -> t + dt with the new inputs
  } else {
    state_at_time_ = model::save_state(model);
    previous_time_ = time;
    if (interp_order_ > 1) inputs_[2] = inputs_[1];
    inputs_[1] = inputs_[0];
    ++steps_;
  }
  inputs_[0] = node;

  block_motions(node, motions_);
  model::HostMotion& host = model.host_motion();
  for (std::size_t block = 0; block < motions_.size(); ++block)
    host.set_target(static_cast<std::size_t>(session_->coupled_points[block]), motions_[block]);
  try {
    model.advance(dt_);  // commits every line or none; a soft non-convergence commits
  } catch (...) {
    host.discard_targets();
    throw;
  }
  return model.last_step_converged();
}

void Binding::evaluate(const NodeMotion& node, const std::vector<dynamics::EndMotion>& motions, NodeLoads& loads,
                       std::vector<double>& outputs) {
  coupled_loads(*session_, loads_.data());
  loads = NodeLoads{};
  for (std::size_t block = 0; block < carried_.size(); ++block)
    if (carried_[block])
      add_point_load(loads, node.position, motions[block].position, Eigen::Vector3d(loads_.data() + 3 * block));
  model::channel_values(*session_->model, channels_, outputs);
  require_finite_output(outputs.data(), static_cast<long long>(outputs.size()), "MD_C_CalcOutput", "outputs");
  require_finite_output(loads.force.data(), 3, "MD_C_CalcOutput", "force");
  require_finite_output(loads.moment.data(), 3, "MD_C_CalcOutput", "moment");
}

void Binding::calc_output(const NodeMotion& node, NodeLoads& loads, std::vector<double>& outputs) {
  block_motions(node, motions_);
  const model::HostMotion& host = session_->model->host_motion();
  bool same = true;
  for (std::size_t block = 0; block < motions_.size() && same; ++block) {
    const dynamics::EndMotion& now = host.current(static_cast<std::size_t>(session_->coupled_points[block]));
    same = now.position == motions_[block].position && now.velocity == motions_[block].velocity &&
           now.acceleration == motions_[block].acceleration;
  }
  if (same) {  // the usual call: the motion UpdateStates stepped to
    evaluate(node, motions_, loads, outputs);
    return;
  }
  // Another motion: evaluate the loads with the ends there (interior accelerations re-solved,
  // as UpdateStates does in the core ABI), then put the state back bit for bit.
  model::Model& model = *session_->model;
  const std::vector<std::uint8_t> saved = model::save_state(model);
  std::vector<double> q(loads_.size()), v(loads_.size()), a(loads_.size());
  for (std::size_t block = 0; block < motions_.size(); ++block)
    for (int c = 0; c < 3; ++c) {
      q[3 * block + c] = motions_[block].position[c];
      v[3 * block + c] = motions_[block].velocity[c];
      a[3 * block + c] = motions_[block].acceleration[c];
    }
  try {
    apply_coupled_motion(*session_, q.data(), v.data(), a.data());
    evaluate(node, motions_, loads, outputs);
  } catch (...) {
    model::restore_state(model, saved);
    throw;
  }
  model::restore_state(model, saved);
}

void Binding::end() noexcept {
  session_.reset();
  channels_.clear();
  carried_.clear();
  offsets_.clear();
  state_at_time_.clear();
  motions_.clear();
  loads_.clear();
  steps_ = 0;
}

Binding& binding() {
  static Binding instance;
  return instance;
}

std::mutex& binding_mutex() {
  static std::mutex mutex;
  return mutex;
}

}  // namespace cabledyn::capi::md_c
