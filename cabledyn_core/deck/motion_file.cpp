#include "cabledyn_core/deck/motion_file.hpp"

#include <cmath>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>

#include "cabledyn_core/deck/numbers.hpp"
#include "cabledyn_core/deck/records.hpp"

namespace cabledyn::deck {
namespace {

constexpr const char* kLabel = "motionFile";

DeckError motion_error(const Deck& deck, int line, const std::string& row, std::string message) {
  return DeckError(deck.file_name, Diagnostic{line, std::move(message), row, kLabel});
}

// The dtM/TMax grid a motionFile's times must lie on.
struct TimeGrid {
  double dt{0.0};
  long steps{0};
  double tolerance{0.0};
};

TimeGrid time_grid(const Deck& deck) {
  const Options& options = deck.options;
  if (!options.dt_m.value || !options.t_max.value)
    throw DeckError(deck.file_name, Diagnostic{options.motion_file.line, "motionFile needs both dtM and TMax", "", "deck"});
  const double dt = *options.dt_m.value, t_max = *options.t_max.value;
  return {dt, std::lround(t_max / dt), 100.0 * std::numeric_limits<double>::epsilon() * std::max(1.0, t_max)};
}

// The data records of the file, each with its tokens (column-name rows skipped).
std::vector<std::pair<Record, std::vector<Token>>> data_records(std::string_view text, const Deck& deck) {
  Reporter reporter(Reporter::Mode::kThrowFirst, deck.file_name, kLabel);
  RecordRules rules;
  rules.section_headers = false;
  std::vector<std::pair<Record, std::vector<Token>>> out;
  for (const Record& record : split_records(text, reporter, rules)) {
    std::optional<std::vector<Token>> tokens = tokenize(record, reporter);
    if (!tokens || tokens->empty()) continue;
    if (!looks_numeric((*tokens)[0].text)) continue;  // a column-name row
    out.emplace_back(record, std::move(*tokens));
  }
  return out;
}

// Column `column` (0-based) of a row as a real, or an error naming the column and the token.
double real_column(const Deck& deck, const Record& record, const std::vector<Token>& tokens, int column) {
  const std::string& token = tokens[static_cast<std::size_t>(column)].text;
  const RealResult value = parse_real(token);
  if (value.status != NumberStatus::kOk)
    throw motion_error(deck, record.line, record.text,
                       "column " + std::to_string(column + 1) + " " + describe_number_failure(value.status, token));
  return value.value;
}

int id_column(const Deck& deck, const Record& record, const std::vector<Token>& tokens) {
  const IntegerResult id = parse_integral_real(tokens[1].text);
  if (id.status != NumberStatus::kOk)
    throw motion_error(deck, record.line, record.text, "column 2 " + describe_number_failure(id.status, tokens[1].text));
  return id.value;
}

// The grid step of a row's time, or an error when it is off the grid.
long grid_step(const Deck& deck, const Record& record, const TimeGrid& grid, double time) {
  const long step = std::lround(time / grid.dt);
  if (step < 0 || step > grid.steps || std::abs(time - static_cast<double>(step) * grid.dt) > grid.tolerance)
    throw motion_error(deck, record.line, record.text, "time is outside the dtM/TMax grid");
  return step;
}

std::string read_text(const Deck& deck) {
  const auto& file = deck.options.motion_file.value;
  std::ifstream stream(file->resolved, std::ios::binary);
  if (!stream)
    throw DeckError(deck.file_name, Diagnostic{deck.options.motion_file.line, "cannot open motionFile: " + file->resolved, "", "deck"});
  std::ostringstream text;
  text << stream.rdbuf();
  return text.str();
}

}  // namespace

std::vector<MotionRow> parse_motion_text(std::string_view text, const Deck& deck) {
  const TimeGrid grid = time_grid(deck);
  std::set<int> coupled;
  for (const Point& point : deck.points)
    if (point.kind == PointKind::kCoupled) coupled.insert(point.id);

  std::vector<MotionRow> rows;
  std::set<std::pair<long, int>> seen;  // (grid step, point)
  for (const auto& [record, tokens] : data_records(text, deck)) {
    if (tokens.size() < 11)
      throw motion_error(deck, record.line, record.text,
                         "expected 11 numbers (time point_id x y z vx vy vz ax ay az), found " +
                             std::to_string(tokens.size()));
    MotionRow row;
    row.line = record.line;
    row.time = real_column(deck, record, tokens, 0);
    row.point = id_column(deck, record, tokens);
    for (int column = 2; column < 11; ++column) row.values[column - 2] = real_column(deck, record, tokens, column);
    const double limit[3] = {1e6, 1e4, 1e6};  // position, velocity, acceleration
    for (int k = 0; k < 9; ++k)
      if (std::abs(row.values[k]) > limit[k / 3])
        throw motion_error(deck, record.line, record.text,
                           "column " + std::to_string(k + 3) + " value is beyond " + std::to_string(static_cast<int>(limit[k / 3])));
    const long step = grid_step(deck, record, grid, row.time);
    if (!coupled.count(row.point))
      throw motion_error(deck, record.line, record.text,
                         "references point id " + std::to_string(row.point) + ", which is not Coupled/Vessel");
    if (!seen.emplace(step, row.point).second)
      throw motion_error(deck, record.line, record.text,
                         "duplicate row for point " + std::to_string(row.point) + " at this time");
    row.time = static_cast<double>(step) * grid.dt;
    rows.push_back(row);
  }
  if (seen.size() != coupled.size() * static_cast<std::size_t>(grid.steps + 1))
    throw DeckError(deck.file_name, Diagnostic{0, "motionFile must provide every Coupled/Vessel point at every dtM time", "", kLabel});
  return rows;
}

std::vector<MotionRow> read_motion_file(const Deck& deck) {
  if (!deck.options.motion_file.value || !deck.turbines.empty()) return {};
  return parse_motion_text(read_text(deck), deck);
}

std::vector<TurbineMotionRow> parse_turbine_motion_text(std::string_view text, const Deck& deck) {
  const TimeGrid grid = time_grid(deck);
  std::map<int, long> rows_of_turbine;
  for (const Turbine& turbine : deck.turbines) rows_of_turbine[turbine.id] = 0;
  std::vector<TurbineMotionRow> rows;
  std::set<std::pair<long, int>> seen;  // (grid step, turbine)
  for (const auto& [record, tokens] : data_records(text, deck)) {
    if (tokens.size() != 21)
      throw motion_error(deck, record.line, record.text,
                         "a TURBINES deck's motionFile rows are turbine rows: expected 21 numbers (time J x y z q0 q1 "
                         "q2 q3 vx vy vz wx wy wz ax ay az alx aly alz), found " + std::to_string(tokens.size()));
    TurbineMotionRow row;
    row.line = record.line;
    row.turbine = id_column(deck, record, tokens);
    std::array<double, 21> v{};
    for (int column = 0; column < 21; ++column)
      if (column != 1) v[static_cast<std::size_t>(column)] = real_column(deck, record, tokens, column);
    row.time = v[0];
    for (int k = 0; k < 3; ++k) {
      row.position[k] = v[2 + k];
      row.velocity[k] = v[9 + k];
      row.omega[k] = v[12 + k];
      row.acceleration[k] = v[15 + k];
      row.alpha[k] = v[18 + k];
    }
    for (int k = 0; k < 4; ++k) row.quaternion[k] = v[5 + k];
    // Column ranges, 1-based: position 3-5, quaternion 6-9, velocity 10-12, angular velocity
    // 13-15, acceleration 16-18, angular acceleration 19-21.
    for (int column = 2; column < 21; ++column) {
      if (column >= 5 && column < 9) continue;
      const double limit = column < 5 ? 1e6 : column < 15 ? 1e4 : 1e6;
      if (std::abs(v[column]) > limit)
        throw motion_error(deck, record.line, record.text,
                           "column " + std::to_string(column + 1) + " value " + tokens[column].text + " is beyond " +
                               (limit == 1e4 ? "1e4" : "1e6") + " in magnitude");
    }
    const double norm = std::sqrt(v[5] * v[5] + v[6] * v[6] + v[7] * v[7] + v[8] * v[8]);
    if (std::abs(norm - 1.0) > 1e-6) {
      std::ostringstream value;
      value.precision(10);
      value << norm;
      throw motion_error(deck, record.line, record.text,
                         "quaternion q0 q1 q2 q3 (columns 6-9) must have unit norm (within 1e-6); |q| = " +
                             value.str());
    }
    const long step = grid_step(deck, record, grid, row.time);
    const auto turbine = rows_of_turbine.find(row.turbine);
    if (turbine == rows_of_turbine.end())
      throw motion_error(deck, record.line, record.text,
                         "references turbine " + std::to_string(row.turbine) + ", which is not in the TURBINES section");
    if (!seen.emplace(step, row.turbine).second)
      throw motion_error(deck, record.line, record.text,
                         "duplicate row for turbine " + std::to_string(row.turbine) + " at this time");
    ++turbine->second;
    row.time = static_cast<double>(step) * grid.dt;
    rows.push_back(row);
  }
  for (const auto& [id, count] : rows_of_turbine)
    if (count != grid.steps + 1)
      throw DeckError(deck.file_name,
                      Diagnostic{0, "motionFile must provide every turbine at every dtM time (turbine " +
                                        std::to_string(id) + " has " + std::to_string(count) + " of " +
                                        std::to_string(grid.steps + 1) + " rows)",
                                 "", kLabel});
  return rows;
}

std::vector<TurbineMotionRow> read_turbine_motion_file(const Deck& deck) {
  if (!deck.options.motion_file.value) return {};
  return parse_turbine_motion_text(read_text(deck), deck);
}

}  // namespace cabledyn::deck
