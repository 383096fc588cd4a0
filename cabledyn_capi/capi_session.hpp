// What an initialised C handle holds: the model, the coupled-DOF layout of the ABI (one xyz
// block per deck point attached to a line end, in POINTS order) and the host's point fluid
// fields. Plain C++; the extern "C" functions over it are in capi_*.cpp.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "cabledyn_core/deck/deck.hpp"
#include "cabledyn_core/dynamics/raw_truss.hpp"
#include "cabledyn_core/env/host_fluid.hpp"
#include "cabledyn_core/io/channels.hpp"
#include "cabledyn_core/model/model.hpp"

namespace cabledyn::deck {
struct Deck;
}

namespace cabledyn::capi {

struct Session {
  /// A deck model (CableDyn_InitDeck), or null on a raw-array handle.
  std::unique_ptr<model::Model> model;
  /// The structural-only lines of CableDyn_InitLine / CableDyn_InitLines, or null on a deck
  /// handle. Exactly one of model and raw is set.
  std::unique_ptr<dynamics::RawTrussSystem> raw;
  /// Point index (into model->points()) of each coupled xyz block, in block order.
  std::vector<int> coupled_points;
  /// Block of each point, or -1 for a point no line end is attached to.
  std::vector<int> block_of_point;
  /// Every line in ascending deck id (the object-query order): k >= 0 is model->lines()[k]
  /// (EI = 0), -1 - k is model->hermite_lines()[k] (finite EI).
  std::vector<int> lines_by_id;
  /// Ids of the deck's `Connect` points: the model keeps Free and Connect as one kind, the
  /// object query tells them apart (subtype 3 Free, 4 Connect).
  std::vector<int> connect_point_ids;
  /// The aggregate route (a deck with finite-EI lines, docs/capi.md): the layout is the
  /// Coupled/Vessel points only, every Step must use the deck's dtM, still water only.
  bool aggregate{false};
  double dt_m{0.0};  ///< s, the deck's dtM on the aggregate route
  /// Host-sampled fluid at the line nodes (ABI 1.4, capi_node_fluid.cpp), read by every
  /// line's dynamics; null until CableDyn_EnableNodeFluidFields.
  std::shared_ptr<env::HostFluidField> node_fluid;
  /// The deck's OUTPUTS channels, deck order (CableDyn_CalcOutputChannels).
  std::vector<io::ChannelSpec> channels;

  int coupled_dof_count() const noexcept {
    return raw ? raw->coupled_dof_count() : 3 * static_cast<int>(coupled_points.size());
  }
  /// Raw-array handles have no deck points.
  int point_count() const noexcept { return raw ? 0 : static_cast<int>(model->points().size()); }
  /// Throws InputError unless the handle holds a deck model (what `function` reads).
  void require_deck(const char* function) const;
};

/// Throws InputError naming the deck line for deck content no host-coupled face runs (the
/// host owns the motion and the sea clock; line failure, control, turbines, bodies, vessels).
/// Defined in capi_init.cpp; the MoorDyn face applies the same rules, except that it moves
/// Coupled bodies (face_moves_coupled_bodies: every other body kind is still refused by name).
void refuse_host_owned_features(const deck::Deck& deck, bool host_sets_controls = false,
                                bool face_moves_coupled_bodies = false);

/// A session over a model whose statics and initial accelerations are solved: host motion
/// activated at the points' positions, soft non-convergence committed, layout built.
std::unique_ptr<Session> make_session(std::unique_ptr<model::Model> model, bool aggregate = false);

/// A host's fluid samples of n points or nodes from its three arrays (velocity and local
/// acceleration 3 per point, waterline z 1), each checked present and finite first
/// (InputError naming the array). UpdatePointFluidFields and UpdateNodeFluidFields.
std::vector<env::FluidSample> host_fluid_samples(const double* velocity, const double* acceleration,
                                                 const double* waterline_z, int n, const char* function);

/// Sets every coupled block's committed motion to (q, v, a) and re-solves the interior
/// accelerations at the model time (UpdateStates); atomic: on any failure the model is
/// restored as it was and the error rethrown.
void apply_coupled_motion(Session& session, const double* q, const double* v, const double* a);

/// The loads of the committed state at the coupled DOFs (n = coupled_dof_count()), summed
/// over the lines attached to each point (EI = 0 lines: the end reaction with the end inertia;
/// bending cables: the end force without it). Throws ConvergenceError naming the DOF if one is
/// not finite.
void coupled_loads(Session& session, double* loads);


}  // namespace cabledyn::capi
