// Active line control (spec "Attached objects and line ends", "Active line control"): CONTROL
// channels, each commanding Delta L and its rate for the End-A element of its EI = 0 lines,
// L0 = L0_base + Delta L (docs/line_control.md). The commands come from a controlFile
// (standalone: each column linear in time between the file's rows) or from a host each step
// (the C ABI's CableDyn_SetLineControl, OpenFAST's CableDeltaL / CableDeltaLdot): the committed
// command at the model time and the target at the end of the step being taken, blended
// linearly across it. This class holds the channels and their commands only; the model applies
// them to its lines (model.cpp) and the line step takes them at its alpha level. It also holds
// a host's whole-line length laws (MoorDyn's SetLineUnstretchedLength/Vel), which the model
// applies through the same path as a whole-line command (line::ElementLength::whole_line).
#pragma once

#include <span>
#include <string>
#include <vector>

#include "cabledyn_core/line/tension_line.hpp"
#include "cabledyn_core/model/model_spec.hpp"

namespace cabledyn::model {

/// One channel's command: Delta L (m, + pays out: the element longer) and its rate (m/s).
struct ControlCommand {
  double delta_length{0.0};
  double delta_rate{0.0};
};

class LineControl {
 public:
  LineControl() = default;

  /// The channels of the spec over the model's EI = 0 lines: line_ids[k] is line k's deck id,
  /// base_lengths[k] its End-A element's meshed length. Throws InputError naming the CONTROL
  /// row (deck line) for a line id that is not an EI = 0 line of the model or a line in two
  /// channels, and naming the controlFile line for a row of an unassigned channel, rows of one
  /// channel out of time order, or a command that makes an End-A element length non-positive.
  LineControl(const std::vector<ControlChannelSpec>& channels, const std::vector<ControlSample>& samples,
              const std::string& file_label, const std::vector<int>& line_ids,
              const std::vector<double>& base_lengths);

  /// Nothing commanded: no channel and no host whole-line length.
  bool empty() const noexcept { return channels_.empty() && !any_length_law_; }
  bool from_file() const noexcept { return from_file_; }
  /// The highest ChannelID: the length of a host's command arrays (channel c at index c - 1).
  int channel_count() const noexcept { return static_cast<int>(committed_.size()); }
  /// The channel commanding line k's End-A element (0: none).
  int channel_of_line(int k) const {
    return static_cast<std::size_t>(k) < line_channel_.size() ? line_channel_[static_cast<std::size_t>(k)] : 0;
  }

  /// The command of a channel at time t: the controlFile's interpolation; from a host, the
  /// committed command up to the step's start and its blend toward the target across the step.
  ControlCommand at(int channel, double t) const;
  /// Line k's command at time t: in a channel, its End-A element L0_base + Delta L and the
  /// rate; under a host's whole-line length law, L(t) = L_s + v (t - t_s) and v (whole_line).
  line::ElementLength element_of_line(int k, double t) const;
  /// Throws InputError naming the line, the channel, the command and the time if a command at t
  /// makes a controlled element's length non-positive.
  void require_positive_lengths(double t) const;
  /// Notes for commands beyond one meshed element length or below minus half of it (the
  /// original's one-time warning; applied unclamped), each line reported once per run.
  std::vector<std::string> large_command_notes(double t);

  // ---- Host commands (the C ABI).
  /// Sets the target of every channel (arrays of channel_count() values) for the step from
  /// the model time t. Throws InputError naming the channel and value (and the line and t for
  /// a Delta L that makes its End-A element non-positive) for a non-finite value or such a
  /// Delta L; nothing changes then.
  void set_targets(std::span<const double> delta_length, std::span<const double> delta_rate, double t);
  /// The step being taken runs from t to t_next (the blend of at()).
  void begin_step(double t, double t_next) noexcept;
  /// A step succeeded: the targets become the committed commands at t_next.
  void commit() noexcept;
  /// A step failed or a state was restored: the targets become the committed commands again,
  /// at time t.
  void discard_targets(double t) noexcept;
  /// Replaces channel c's committed command and target (a restored state).
  void set_committed(int channel, const ControlCommand& command);
  const ControlCommand& committed(int channel) const { return committed_.at(static_cast<std::size_t>(channel - 1)); }
  const ControlCommand& target(int channel) const { return target_.at(static_cast<std::size_t>(channel - 1)); }
  /// The lines (indices) channel c commands.
  const std::vector<int>& lines_of(int channel) const;

  // ---- A host's whole-line unstretched length (MoorDyn's SetLineUnstretchedLength / Vel,
  // docs/line_control.md "Whole-line length"): line k follows L(t) = length + rate (t - since)
  // from the model time `since` on, every element scaled from its meshed length. The law is
  // re-anchored at every commit (length at the committed time, since = that time), so the
  // committed state's length and rate restore it exactly (restore_length_laws).
  struct LengthLaw {
    bool active{false};
    double length{0.0};  ///< m, at `since`
    double rate{0.0};    ///< m/s
    double since{0.0};   ///< s
    std::string line;    ///< the line's name in messages
  };
  /// Sets line k's law. Throws InputError naming the line for a line in a CONTROL channel, a
  /// non-positive or non-finite length or a non-finite rate; nothing changes then.
  void set_length_law(int k, const std::string& line, double length, double rate, double since);
  /// Line k's law (inactive when none was set).
  LengthLaw length_law(int k) const;
  /// The laws of a restored state: line k's from its committed command when that is a
  /// whole-line one (anchored at t), none otherwise.
  void restore_length_laws(const std::vector<line::ElementLength>& committed, const std::vector<std::string>& lines,
                           double t);

 private:
  struct Channel {
    int id{0};
    std::vector<int> lines;              // model line indices
    std::vector<ControlSample> samples;  // time order (controlFile)
  };
  const Channel* find(int channel) const;
  void check_length(int line, int channel, const ControlCommand& command, const std::string& when) const;

  std::vector<Channel> channels_;
  std::vector<int> line_channel_;      // per model line: channel id or 0
  std::vector<int> line_ids_;
  std::vector<double> base_lengths_;
  std::vector<bool> noted_;            // large_command_notes: reported once per line
  bool from_file_{false};
  std::string file_label_;
  std::vector<ControlCommand> committed_, target_;  // host commands by channel - 1
  std::vector<LengthLaw> laws_;  // by model line index (sized on first use)
  bool any_length_law_{false};
  double step_start_{0.0}, step_end_{0.0};
};

}  // namespace cabledyn::model
