#include "cabledyn_core/model/line_control.hpp"

#include <algorithm>
#include <cmath>

#include "cabledyn_core/base/errors.hpp"

namespace cabledyn::model {
namespace {

std::string line_name(int id) { return "line " + std::to_string(id); }

ControlCommand mix(const ControlCommand& a, const ControlCommand& b, double s) {
  return {(1.0 - s) * a.delta_length + s * b.delta_length, (1.0 - s) * a.delta_rate + s * b.delta_rate};
}

}  // namespace

LineControl::LineControl(const std::vector<ControlChannelSpec>& channels, const std::vector<ControlSample>& samples,
                         const std::string& file_label, const std::vector<int>& line_ids,
                         const std::vector<double>& base_lengths)
    : line_channel_(line_ids.size(), 0),
      line_ids_(line_ids),
      base_lengths_(base_lengths),
      noted_(line_ids.size(), false),
      from_file_(!samples.empty()),
      file_label_(file_label.empty() ? "controlFile" : file_label) {
  int highest = 0;
  for (const ControlChannelSpec& spec : channels) {
    const std::string where = "CONTROL (deck line " + std::to_string(spec.deck_line) + ")";
    if (spec.channel < 1) throw InputError(where, "ChannelID", "must be a positive integer", std::to_string(spec.channel));
    Channel channel;
    channel.id = spec.channel;
    for (const int id : spec.line_ids) {
      const auto found = std::find(line_ids_.begin(), line_ids_.end(), id);
      if (found == line_ids_.end())
        throw InputError(where, "line " + std::to_string(id),
                         "is not an EI = 0 line of the model (CONTROL commands EI = 0 lines only)");
      const auto k = static_cast<std::size_t>(found - line_ids_.begin());
      if (line_channel_[k] != 0)
        throw InputError(where, "line " + std::to_string(id), "is assigned to more than one CONTROL channel",
                         std::to_string(line_channel_[k]) + " and " + std::to_string(spec.channel));
      line_channel_[k] = spec.channel;
      channel.lines.push_back(static_cast<int>(k));
    }
    highest = std::max(highest, spec.channel);
    channels_.push_back(std::move(channel));
  }
  for (const ControlSample& sample : samples) {
    const std::string where = file_label_ + " line " + std::to_string(sample.file_line);
    auto found = std::find_if(channels_.begin(), channels_.end(), [&](const Channel& c) { return c.id == sample.channel; });
    if (found == channels_.end())
      throw InputError(where, "channel", "is not assigned by a CONTROL row", std::to_string(sample.channel));
    if (!found->samples.empty() && !(sample.time > found->samples.back().time))
      throw InputError(where, "time", "must increase along channel " + std::to_string(sample.channel),
                       format_value(sample.time));
    if (!std::isfinite(sample.delta_length) || !std::isfinite(sample.delta_rate))
      throw InputError(where, "DeltaL/DeltaLdot", "must be finite",
                       format_value(sample.delta_length) + ", " + format_value(sample.delta_rate));
    for (const int k : found->lines)
      check_length(k, sample.channel, {sample.delta_length, sample.delta_rate}, where + " (t = " + format_value(sample.time) + " s)");
    found->samples.push_back(sample);
  }
  if (from_file_)
    for (const Channel& channel : channels_)
      if (channel.samples.empty())
        throw InputError(file_label_, "channel " + std::to_string(channel.id), "has no rows");
  committed_.assign(static_cast<std::size_t>(highest), ControlCommand{});
  target_ = committed_;
}

const LineControl::Channel* LineControl::find(int channel) const {
  for (const Channel& c : channels_)
    if (c.id == channel) return &c;
  return nullptr;
}

const std::vector<int>& LineControl::lines_of(int channel) const {
  const Channel* c = find(channel);
  if (c == nullptr) throw InputError("CONTROL", "channel", "does not exist", std::to_string(channel));
  return c->lines;
}

void LineControl::check_length(int k, int channel, const ControlCommand& command, const std::string& when) const {
  const double length = base_lengths_[static_cast<std::size_t>(k)] + command.delta_length;
  if (!(length > 0.0))
    throw InputError(line_name(line_ids_[static_cast<std::size_t>(k)]) + ", CONTROL channel " + std::to_string(channel),
                     "Delta L",
                     "makes the End-A element length non-positive (" + format_value(length) + " m, meshed " +
                         format_value(base_lengths_[static_cast<std::size_t>(k)]) + " m) " + when,
                     format_value(command.delta_length));
}

ControlCommand LineControl::at(int channel, double t) const {
  const Channel* c = find(channel);
  if (c == nullptr) return {};
  if (from_file_) {
    const std::vector<ControlSample>& rows = c->samples;
    if (t <= rows.front().time) return {rows.front().delta_length, rows.front().delta_rate};
    if (t >= rows.back().time) return {rows.back().delta_length, rows.back().delta_rate};
    const auto next = std::upper_bound(rows.begin(), rows.end(), t,
                                       [](double time, const ControlSample& row) { return time < row.time; });
    const ControlSample& b = *next;
    const ControlSample& a = *(next - 1);
    const double s = (t - a.time) / (b.time - a.time);
    return mix({a.delta_length, a.delta_rate}, {b.delta_length, b.delta_rate}, s);
  }
  const std::size_t index = static_cast<std::size_t>(channel - 1);
  if (!(step_end_ > step_start_) || t <= step_start_) return committed_[index];
  if (t >= step_end_) return target_[index];
  return mix(committed_[index], target_[index], (t - step_start_) / (step_end_ - step_start_));
}

line::ElementLength LineControl::element_of_line(int k, double t) const {
  const int channel = channel_of_line(k);
  if (channel == 0) {
    if (static_cast<std::size_t>(k) >= laws_.size() || !laws_[static_cast<std::size_t>(k)].active) return {};
    const LengthLaw& law = laws_[static_cast<std::size_t>(k)];
    return {true, law.length + law.rate * (t - law.since), law.rate, true};
  }
  const ControlCommand command = at(channel, t);
  return {true, base_lengths_[static_cast<std::size_t>(k)] + command.delta_length, command.delta_rate};
}

void LineControl::require_positive_lengths(double t) const {
  for (std::size_t k = 0; k < laws_.size(); ++k) {
    const LengthLaw& law = laws_[k];
    const double length = law.length + law.rate * (t - law.since);
    if (law.active && !(length > 0.0))
      throw InputError(law.line, "unstretched length",
                       "would reach " + format_value(length) + " m at t = " + format_value(t) + " s (set to " +
                           format_value(law.length) + " m at t = " + format_value(law.since) + " s, rate " +
                           format_value(law.rate) + " m/s); it must stay positive",
                       format_value(length));
  }
  for (const Channel& channel : channels_) {
    const ControlCommand command = at(channel.id, t);
    for (const int k : channel.lines)  // the message is built only for a refused command
      if (!(base_lengths_[static_cast<std::size_t>(k)] + command.delta_length > 0.0))
        check_length(k, channel.id, command, "at t = " + format_value(t) + " s");
  }
}

std::vector<std::string> LineControl::large_command_notes(double t) {
  std::vector<std::string> notes;
  for (const Channel& channel : channels_) {
    const ControlCommand command = at(channel.id, t);
    for (const int k : channel.lines) {
      const double base = base_lengths_[static_cast<std::size_t>(k)];
      if (noted_[static_cast<std::size_t>(k)] || (command.delta_length <= base && command.delta_length >= -0.5 * base))
        continue;
      noted_[static_cast<std::size_t>(k)] = true;
      notes.push_back(line_name(line_ids_[static_cast<std::size_t>(k)]) + ": CONTROL channel " +
                      std::to_string(channel.id) + " commands Delta L = " + format_value(command.delta_length) +
                      " m at t = " + format_value(t) + " s, beyond [-0.5, 1] x its End-A element's meshed length " +
                      format_value(base) + " m; applied unclamped (the element mesh is not refined)");
    }
  }
  return notes;
}

void LineControl::set_targets(std::span<const double> delta_length, std::span<const double> delta_rate,
                              double t) {
  const std::size_t n = committed_.size();
  if (delta_length.size() != n || delta_rate.size() != n)
    throw InputError("CONTROL", "command arrays", "must hold one value per channel (the highest ChannelID, " +
                                                      std::to_string(n) + ")",
                     std::to_string(delta_length.size()) + ", " + std::to_string(delta_rate.size()));
  for (std::size_t c = 0; c < n; ++c) {
    const std::string channel = "CONTROL channel " + std::to_string(c + 1);
    require_finite(delta_length[c], channel, "Delta L");
    require_finite(delta_rate[c], channel, "Delta L rate");
  }
  for (const Channel& channel : channels_) {
    const std::size_t c = static_cast<std::size_t>(channel.id - 1);
    for (const int k : channel.lines) check_length(k, channel.id, {delta_length[c], delta_rate[c]},
                   "(host command for the step from t = " + format_value(t) + " s)");
  }
  for (std::size_t c = 0; c < n; ++c) target_[c] = {delta_length[c], delta_rate[c]};
}

void LineControl::begin_step(double t, double t_next) noexcept {
  step_start_ = t;
  step_end_ = t_next;
}

void LineControl::commit() noexcept {
  committed_ = target_;
  // The same expression as element_of_line at the step's end, so the law's anchor is the
  // committed state's length bit for bit.
  for (LengthLaw& law : laws_)
    if (law.active) {
      law.length = law.length + law.rate * (step_end_ - law.since);
      law.since = step_end_;
    }
  step_start_ = step_end_;
}

void LineControl::set_length_law(int k, const std::string& line, double length, double rate, double since) {
  if (channel_of_line(k) != 0)
    throw InputError(line, "unstretched length",
                     "cannot be set for the whole line: its End-A element is on CONTROL channel " +
                         std::to_string(channel_of_line(k)));
  if (!std::isfinite(length) || !(length > 0.0))
    throw InputError(line, "unstretched length", "must be positive and finite", format_value(length));
  require_finite(rate, line, "unstretched-length rate");
  require_finite(since, line, "time of the unstretched length");
  if (laws_.size() <= static_cast<std::size_t>(k)) laws_.resize(static_cast<std::size_t>(k) + 1);
  laws_[static_cast<std::size_t>(k)] = {true, length, rate, since, line};
  any_length_law_ = true;
}

LineControl::LengthLaw LineControl::length_law(int k) const {
  return static_cast<std::size_t>(k) < laws_.size() ? laws_[static_cast<std::size_t>(k)] : LengthLaw{};
}

void LineControl::restore_length_laws(const std::vector<line::ElementLength>& committed,
                                      const std::vector<std::string>& lines, double t) {
  laws_.assign(committed.size(), LengthLaw{});
  any_length_law_ = false;
  for (std::size_t k = 0; k < committed.size(); ++k)
    if (committed[k].controlled && committed[k].whole_line) {
      laws_[k] = {true, committed[k].length, committed[k].rate, t, lines.at(k)};
      any_length_law_ = true;
    }
}

void LineControl::discard_targets(double t) noexcept {
  target_ = committed_;
  step_start_ = step_end_ = t;
}

void LineControl::set_committed(int channel, const ControlCommand& command) {
  const std::size_t index = static_cast<std::size_t>(channel - 1);
  committed_.at(index) = command;
  target_.at(index) = command;
}

}  // namespace cabledyn::model
