// The state of OpenFAST's MoorDyn C-binding face (MD_C_*; docs/capi.md "The OpenFAST MoorDyn
// C binding"). The Fortran binding keeps one instance in module data; so does this face: one
// Binding per process (binding()), used under binding_mutex(). It holds a core Session, the
// interface node's map onto the coupled points, the OUTPUTS channels, and the binding's time
// bookkeeping: the state at t before the latest UpdateStates (restored when a call repeats
// its time: a correction step) and the node inputs at t + dt, t and t - dt.
#pragma once

#include <array>
#include <cstdint>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "cabledyn_core/base/message_sink.hpp"
#include "cabledyn_core/io/channels.hpp"
#include "capi_session.hpp"
#include "md_c_platform.hpp"

namespace cabledyn::capi::md_c {

/// MD_C_Init's inputs, converted from the C arguments.
struct InitArguments {
  bool text_passed{false};  ///< true: deck is the text; false: deck is a path
  std::string deck;
  double dt{0.0};                          ///< s
  double gravity{0.0};                     ///< m/s^2, where the deck gives no g
  double water_density{0.0};               ///< kg/m^3, where the deck gives no rhoW
  double water_depth{0.0};                 ///< m, where the deck gives no WtrDpth or bathymetry
  std::array<double, 6> ptfm_init{};       ///< x, y, z (m), Rx, Ry, Rz (rad)
  int interp_order{0};
};

/// The OUTPUTS header MD_C_Init returns.
struct ChannelHeader {
  std::vector<std::string> names;  ///< as written in the deck, at most 20 characters
  std::vector<std::string> units;  ///< OpenFAST spelling, e.g. "(N)", "(m/s2)"
};

class Binding {
 public:
  /// Clears the binding (as the Fortran binding destroys its data first), then reads the
  /// deck, builds the model with the coupled points carried at ptfm_init and solves the
  /// statics. @throws InputError, ConvergenceError; the binding stays cleared on failure.
  ChannelHeader init(const InitArguments& args);

  /// Steps the state from time to time_next (the Init dt) with the node at time_next; a
  /// call repeating the previous call's time restores the state at time first (correction).
  /// @return false if the step did not converge and its best iterate was committed.
  bool update_states(double time, double time_next, const NodeMotion& node);

  /// Loads on the node and the channel values of the current state with the node at the
  /// given motion; the state is unchanged. outputs is resized to the channel count.
  void calc_output(const NodeMotion& node, NodeLoads& loads, std::vector<double>& outputs);

  /// Releases the model.
  void end() noexcept;

  /// MD_C_SetWaveFieldData: whether the host handed over a SeaState wave field (kept across
  /// Init and End calls, as the binding's InitInp). The field itself is a Fortran object of
  /// OpenFAST's SeaState module, which this library cannot read: a deck asking for it
  /// (WaterKin SEASTATE) is refused by name at init, and otherwise it is not read.
  void set_wave_field(const void* field) noexcept { wave_field_given_ = field != nullptr; }

  bool initialized() const noexcept { return session_ != nullptr; }
  std::size_t channel_count() const noexcept { return channels_.size(); }
  /// Messages of the model (notes and warnings), kept across Init calls.
  MessageSink& messages() noexcept { return messages_; }

 private:
  /// Motion of every coupled block with the node at `node` (fixed blocks keep theirs).
  void block_motions(const NodeMotion& node, std::vector<dynamics::EndMotion>& motions) const;
  void evaluate(const NodeMotion& node, const std::vector<dynamics::EndMotion>& motions, NodeLoads& loads,
                std::vector<double>& outputs);

  std::unique_ptr<Session> session_;
  MessageSink messages_;
  std::vector<io::ChannelSpec> channels_;
  std::vector<bool> carried_;                 ///< per coupled block: moves with the node
  std::vector<Eigen::Vector3d> offsets_;      ///< per coupled block: platform-frame offset (m)
  int interp_order_{1};
  bool wave_field_given_{false};
  double dt_{0.0};
  long long steps_{0};                        ///< UpdateStates calls that advanced time (N_Global)
  double previous_time_{0.0};                 ///< time of the latest UpdateStates (InputTimePrev)
  std::vector<std::uint8_t> state_at_time_;   ///< the state at previous_time_ (STATE_LAST)
  /// Node inputs as the binding keeps them: [0] at t + dt, [1] at t, [2] at t - dt (order 2).
  std::array<NodeMotion, 3> inputs_{};
  std::vector<dynamics::EndMotion> motions_;  ///< scratch: block motions
  std::vector<double> loads_;                 ///< scratch: coupled loads, 3 per block
};

/// The process-wide binding and the lock its calls hold.
Binding& binding();
std::mutex& binding_mutex();

}  // namespace cabledyn::capi::md_c
