// Line failure (spec "Attached objects and line ends", "Line failure"; docs/line_failure.md):
// a FAILURE row detaches the listed lines' ends from a point at a prescribed time or when the
// end tension reaches a threshold, whichever comes first, onto a reserve free point allocated
// here at construction. From then on the reserve point is a junction of the monolithic scheme
// (model/line_system_dynamics.cpp) like any Free point: massless and without volume, so it
// moves with the line ends it holds, whose end force it drives to zero. A host's detachment
// (MoorDyn's BreakLine: detach_line_end) does the same for one line end at once, onto a free
// point appended to the model then; the checkpoint replays the detachments.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>

#include "cabledyn_core/base/errors.hpp"
#include "cabledyn_core/io/fortran_format.hpp"
#include "cabledyn_core/model/model_runtime.hpp"

namespace cabledyn::model {
namespace {

// The time trigger fires at the first committed time t >= FailTime, within round-off of the
// accumulated clock (a FailTime on the dtM grid fires at that grid time).
bool time_reached(double t, double fail_time) {
  return fail_time > 0.0 && t >= fail_time - 1e-9 * std::max(1.0, fail_time);
}

std::string time_text(double t) {
  char buffer[64];
  std::snprintf(buffer, sizeof buffer, "%.4f", t);
  return buffer;
}

}  // namespace

std::string failure_event_text(const FailureEvent& event) {
  std::string text = "CableDyn: FAILURE " + std::to_string(event.id) + " triggered at t = " + time_text(event.time) +
                     " s";
  if (event.ends.empty())
    return text + ": every line it lists was already detached from point " + std::to_string(event.point) +
           " by an earlier row (no effect)";
  text += ", detaching line end(s) onto reserve point " + std::to_string(event.reserve_point) + ":";
  for (std::size_t k = 0; k < event.ends.size(); ++k) {
    const FailureEvent::End& end = event.ends[k];
    text += (k ? ", line " : " line ") + std::to_string(end.line) + (end.end_b ? " End B" : " End A") +
            " from point " + std::to_string(event.point) + " at tension " + io::format_es(end.tension, 12, 5, 3) +
            " N";
  }
  return text + (event.by_tension ? " (FailTen reached)" : " (FailTime reached)");
}

void Model::build_failures() {
  if (spec_.failures.empty()) return;
  int largest_id = 0;
  for (const PointSpec& point : spec_.points) largest_id = std::max(largest_id, point.id);
  std::vector<FailureRuntime> rows;
  std::vector<PointSpec> reserves;
  for (std::size_t r = 0; r < spec_.failures.size(); ++r) {
    const FailureSpec& failure = spec_.failures[r];
    const std::string name = "FAILURE " + std::to_string(failure.id);
    FailureRuntime row;
    row.spec = failure;
    row.point = point_index(failure.point);
    if (row.point < 0)
      throw InputError(name, "Point", "refers to a point that does not exist", std::to_string(failure.point));
    if (failure.lines.empty()) throw InputError(name, "Line(s)", "lists no line");
    for (const int id : failure.lines) {
      const int l = line_index(id);
      if (l < 0 && hermite_line_index(id) >= 0)
        throw InputError(name, "Line(s)", "lists a finite-EI line: FAILURE detaches EI = 0 lines only",
                         std::to_string(id));
      if (l < 0) throw InputError(name, "Line(s)", "refers to a line that does not exist", std::to_string(id));
      if (lines_[l]->point_a != row.point && lines_[l]->point_b != row.point)
        throw InputError(name, "Line(s)", "lists line " + std::to_string(id) + ", which is not attached to point " +
                                              std::to_string(failure.point));
      row.lines.push_back(l);
    }
    require_finite(failure.time, name, "FailTime");
    require_finite(failure.tension, name, "FailTen");
    if (failure.time < 0.0 || failure.tension < 0.0 || !(failure.time > 0.0 || failure.tension > 0.0))
      throw InputError(name, "triggers", "need FailTime > 0 or FailTen > 0 (0 disables one; neither negative)",
                       format_value(failure.time) + " s, " + format_value(failure.tension) + " N");
    // The reserve point: massless, no volume, at the failing point's place until it is used.
    PointSpec reserve;
    reserve.id = largest_id + failure.id;
    reserve.kind = PointKind::kFree;
    reserve.position = point_motion(row.point, 0.0).position;
    reserve.deck_line = failure.deck_line;
    reserves.push_back(reserve);
    row.reserve = static_cast<int>(spec_.points.size() + r);
    rows.push_back(std::move(row));
  }
  // A deck Free point that the rows could strip of every line must still have a mass to move on.
  for (const FreePoint& free : free_points_) {
    std::size_t detachable = 0;
    for (const FreePoint::Attachment& attachment : free.attachments)
      for (const FailureRuntime& row : rows)
        if (row.point == free.point &&
            std::find(row.lines.begin(), row.lines.end(), attachment.line) != row.lines.end()) {
          ++detachable;
          break;
        }
    if (detachable == free.attachments.size() && !(free.params.mass > 0.0))
      throw InputError(free.name, "Mass", "must be positive: FAILURE rows can detach every line of this Free point, "
                                          "which would then have nothing to move it",
                       format_value(free.params.mass));
  }
  for (const PointSpec& reserve : reserves) {
    spec_.points.push_back(reserve);
    PointResult result;
    result.id = reserve.id;
    result.kind = reserve.kind;
    result.motion.position = reserve.position;
    point_results_.push_back(result);
    body_of_point_.push_back(-1);
    free_of_point_.push_back(-1);
  }
  failures_ = std::move(rows);
  initial_topology_ = std::make_unique<InitialTopology>();
  for (const auto& runtime : lines_) {
    initial_topology_->point_a.push_back(runtime->point_a);
    initial_topology_->point_b.push_back(runtime->point_b);
  }
  initial_topology_->free_points = free_points_;
  initial_topology_->system_lines = system_lines_;
}

void Model::check_failures() {
  bool any = false;
  for (std::size_t r = 0; r < failures_.size(); ++r) {
    const FailureRuntime& row = failures_[r];
    if (row.fired) continue;
    const bool by_time = time_reached(time_, row.spec.time);
    bool by_tension = false;
    if (row.spec.tension > 0.0)
      for (const int l : row.lines) {
        const LineRuntime& runtime = *lines_[l];
        const int end = runtime.point_a == row.point ? 0 : runtime.point_b == row.point ? 1 : -1;
        if (end >= 0 && line_results_[l].end_force.segment<3>(3 * end).norm() >= row.spec.tension) by_tension = true;
      }
    if (!by_time && !by_tension) continue;
    fire_failure(r, by_tension && !by_time, time_, nullptr);
    any = true;
  }
  if (any) refresh_results();
}

void Model::fire_failure(std::size_t r, bool by_tension, double time, const std::vector<double>* replay_tensions) {
  FailureRuntime& row = failures_[r];
  row.fired = true;
  FailureEvent event;
  event.id = row.spec.id;
  event.point = spec_.points[row.point].id;
  event.reserve_point = spec_.points[row.reserve].id;
  event.time = time;
  event.by_tension = by_tension;
  FreePoint reserve;
  reserve.point = row.reserve;
  reserve.name = "point " + std::to_string(event.reserve_point);
  // Its state starts at the failing point's motion at this instant (a replay's is overwritten).
  reserve.committed = point_motion(row.point, time_);
  const int failing_free = free_of_point_[row.point];
  for (std::size_t k = 0; k < row.lines.size(); ++k) {
    const int l = row.lines[k];
    LineRuntime& runtime = *lines_[l];
    const int end = runtime.point_a == row.point ? 0 : runtime.point_b == row.point ? 1 : -1;
    if (end < 0) continue;  // an earlier row moved it
    const bool end_b = end == 1;
    const double tension =
        replay_tensions ? (*replay_tensions)[k] : line_results_[l].end_force.segment<3>(3 * end).norm();
    (end_b ? runtime.point_b : runtime.point_a) = row.reserve;
    if (failing_free >= 0) {
      auto& attachments = free_points_[failing_free].attachments;
      attachments.erase(std::remove_if(attachments.begin(), attachments.end(),
                                       [&](const FreePoint::Attachment& a) { return a.line == l && a.end_b == end_b; }),
                        attachments.end());
    }
    reserve.attachments.push_back({l, end_b});
    reserve.force_floor = std::max({reserve.force_floor, tension, runtime.line->largest_element_weight()});
    // The system lines stay in line order, whatever order the rows fire in.
    const auto at = std::lower_bound(system_lines_.begin(), system_lines_.end(), l);
    if (at == system_lines_.end() || *at != l) system_lines_.insert(at, l);
    event.ends.push_back({runtime.spec.id, end_b, tension});
  }
  if (!reserve.attachments.empty()) {
    free_of_point_[row.reserve] = static_cast<int>(free_points_.size());
    free_points_.push_back(std::move(reserve));
  }
  if (!replay_tensions && messages_) messages_->info(failure_event_text(event));
  failure_events_.push_back(std::move(event));
}

std::vector<Model::FailureRecord> Model::failure_records() const {
  std::vector<FailureRecord> records(failures_.size());
  for (std::size_t r = 0; r < failures_.size(); ++r) {
    FailureRecord& record = records[r];
    record.tensions.assign(failures_[r].lines.size(), std::numeric_limits<double>::quiet_NaN());
    record.fired = failures_[r].fired;
    for (const FailureEvent& event : failure_events_) {
      if (event.id != failures_[r].spec.id) continue;
      record.time = event.time;
      record.by_tension = event.by_tension;
      for (const FailureEvent::End& end : event.ends)
        for (std::size_t k = 0; k < failures_[r].lines.size(); ++k)
          if (spec_.lines[failures_[r].lines[k]].id == end.line) record.tensions[k] = end.tension;
    }
  }
  return records;
}

void Model::set_failure_records(const std::vector<FailureRecord>& records) {
  if (records.size() != failures_.size())
    throw InputError(spec_.name, "failure records", "count does not match the FAILURE rows",
                     std::to_string(records.size()));
  for (std::size_t r = 0; r < records.size(); ++r)
    if (records[r].fired && records[r].tensions.size() != failures_[r].lines.size())
      throw InputError(spec_.name, "failure record of FAILURE " + std::to_string(failures_[r].spec.id),
                       "has the wrong number of tensions", std::to_string(records[r].tensions.size()));
  if (failures_.empty()) return;
  // Back to the deck's line ends, then the fired rows again in the order they fired: by time,
  // rows of one step in row order, as check_failures() fires them.
  for (std::size_t l = 0; l < lines_.size(); ++l) {
    lines_[l]->point_a = initial_topology_->point_a[l];
    lines_[l]->point_b = initial_topology_->point_b[l];
  }
  const std::size_t deck_free = initial_topology_->free_points.size();
  free_points_.resize(deck_free);
  for (std::size_t k = 0; k < deck_free; ++k)
    free_points_[k].attachments = initial_topology_->free_points[k].attachments;
  for (FailureRuntime& row : failures_) {
    row.fired = false;
    free_of_point_[row.reserve] = -1;
  }
  system_lines_ = initial_topology_->system_lines;
  failure_events_.clear();
  std::vector<std::size_t> order;
  for (std::size_t r = 0; r < records.size(); ++r)
    if (records[r].fired) order.push_back(r);
  std::stable_sort(order.begin(), order.end(),
                   [&](std::size_t x, std::size_t y) { return records[x].time < records[y].time; });
  for (const std::size_t r : order) fire_failure(r, records[r].by_tension, records[r].time, &records[r].tensions);
}

int Model::detach_line_end(int point_id, int line_id) { return detach(point_id, line_id, nullptr); }

int Model::detach(int point_id, int line_id, const HostDetachment* replay) {
  const std::string line_text = "line " + std::to_string(line_id), point_text = "point " + std::to_string(point_id);
  if (!spec_.failures.empty())
    throw InputError(spec_.name, "line detachment",
                     "is not available in a model with FAILURE rows (their replay owns which line end sits on "
                     "which point)");
  const int p = point_index(point_id);
  if (p < 0) throw InputError(point_text, "detachment", "the point does not exist", std::to_string(point_id));
  const int l = line_index(line_id);
  if (l < 0 && hermite_line_index(line_id) >= 0)
    throw InputError(line_text, "detachment", "is a bending cable (EI > 0): only EI = 0 lines detach");
  if (l < 0) throw InputError(line_text, "detachment", "the line does not exist", std::to_string(line_id));
  LineRuntime& runtime = *lines_[l];
  const int end = runtime.point_a == p ? 0 : runtime.point_b == p ? 1 : -1;
  if (end < 0) throw InputError(line_text, "detachment", "the line is not attached to " + point_text);
  const bool end_b = end == 1;
  const int failing_free = free_of_point_[p];
  int slot = -1;
  if (failing_free >= 0) {
    const auto& attachments = free_points_[failing_free].attachments;
    for (std::size_t k = 0; k < attachments.size(); ++k)
      if (attachments[k].line == l && attachments[k].end_b == end_b) slot = static_cast<int>(k);
    if (attachments.size() == 1 && !(free_points_[failing_free].params.mass > 0.0))
      throw InputError(point_text, "detachment",
                       "would leave this massless Free point without lines, with nothing to move it");
  }
  int largest_id = 0;
  for (const PointSpec& point : spec_.points) largest_id = std::max(largest_id, point.id);
  const double tension = replay ? replay->tension : line_results_[l].end_force.segment<3>(3 * end).norm();
  const double time = replay ? replay->time : time_;

  // The new point: massless, no volume, at the point's motion now (a replay's is overwritten).
  FreePoint free;
  free.committed = point_motion(p, time_);
  PointSpec reserve;
  reserve.id = largest_id + 1;
  reserve.kind = PointKind::kFree;
  reserve.position = free.committed.position;
  spec_.points.push_back(reserve);
  PointResult result;
  result.id = reserve.id;
  result.kind = reserve.kind;
  result.motion = free.committed;
  point_results_.push_back(result);
  body_of_point_.push_back(-1);
  host_point_fluid_.samples.push_back(env::FluidSample{});
  const int r = static_cast<int>(spec_.points.size()) - 1;
  free.point = r;
  free.name = "point " + std::to_string(reserve.id);
  free.attachments.push_back({l, end_b});
  free.force_floor = std::max(tension, runtime.line->largest_element_weight());
  (end_b ? runtime.point_b : runtime.point_a) = r;
  if (failing_free >= 0) {
    auto& attachments = free_points_[failing_free].attachments;
    attachments.erase(attachments.begin() + slot);
  }
  const auto at = std::lower_bound(system_lines_.begin(), system_lines_.end(), l);
  if (at == system_lines_.end() || *at != l) system_lines_.insert(at, l);
  free_of_point_.push_back(static_cast<int>(free_points_.size()));
  free_points_.push_back(std::move(free));
  host_detachments_.push_back({point_id, line_id, reserve.id, time, tension, slot});
  if (!replay && messages_)
    messages_->info("CableDyn: " + line_text + (end_b ? " End B" : " End A") + " detached from " + point_text +
                    " at t = " + time_text(time) + " s onto new free point " + std::to_string(reserve.id) +
                    " (host call), at tension " + io::format_es(tension, 12, 5, 3) + " N");
  refresh_results();
  return reserve.id;
}

void Model::undo_last_host_detachment() {
  const HostDetachment detachment = host_detachments_.back();
  const FreePoint& free = free_points_.back();  // the newest free point is the newest detachment's
  const FreePoint::Attachment attachment = free.attachments.front();
  const int p = point_index(detachment.point);
  LineRuntime& runtime = *lines_[attachment.line];
  (attachment.end_b ? runtime.point_b : runtime.point_a) = p;
  if (free_of_point_[p] >= 0) {
    auto& attachments = free_points_[free_of_point_[p]].attachments;
    attachments.insert(attachments.begin() + detachment.attachment_slot, attachment);
  }
  free_points_.pop_back();
  free_of_point_.pop_back();
  spec_.points.pop_back();
  point_results_.pop_back();
  body_of_point_.pop_back();
  host_point_fluid_.samples.pop_back();
  const bool on_free = free_of_point_[runtime.point_a] >= 0 || free_of_point_[runtime.point_b] >= 0;
  if (!on_free) system_lines_.erase(std::find(system_lines_.begin(), system_lines_.end(), attachment.line));
  host_detachments_.pop_back();
}

void Model::set_host_detachments(const std::vector<HostDetachment>& detachments) {
  while (!host_detachments_.empty()) undo_last_host_detachment();
  for (const HostDetachment& detachment : detachments) detach(detachment.point, detachment.line, &detachment);
  refresh_results();
}

}  // namespace cabledyn::model
