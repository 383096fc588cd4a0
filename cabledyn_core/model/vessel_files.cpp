#include "cabledyn_core/model/vessel_files.hpp"

#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>

#include <Eigen/Geometry>

#include "cabledyn_core/base/errors.hpp"
#include "cabledyn_core/deck/diagnostics.hpp"
#include "cabledyn_core/deck/numbers.hpp"
#include "cabledyn_core/deck/records.hpp"
#include "cabledyn_core/math/euler_angles.hpp"

namespace cabledyn::model {
namespace {

constexpr const char* kMotionLabel = "vesselMotion";
constexpr const char* kRaoLabel = "vesselRAO";

// Messages read "<label> <path> line N: ...", so they name the file.
deck::DeckError file_error(const std::string& path, const std::string& label, int line, std::string message,
                           std::string row = {}) {
  return deck::DeckError(path, deck::Diagnostic{line, std::move(message), std::move(row), label + " " + path});
}

std::string read_text(const std::string& path, const std::string& label) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw file_error(path, label, 0, "cannot open " + label + ": " + path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

using Row = std::pair<deck::Record, std::vector<deck::Token>>;

std::vector<Row> records_of(std::string_view text, const std::string& path, const std::string& label) {
  deck::Reporter reporter(deck::Reporter::Mode::kThrowFirst, path, label + " " + path);
  deck::RecordRules rules;
  rules.section_headers = false;
  std::vector<Row> out;
  for (deck::Record& record : deck::split_records(std::string(text), reporter, rules)) {
    std::optional<std::vector<deck::Token>> tokens = deck::tokenize(record, reporter);
    if (tokens && !tokens->empty()) out.emplace_back(std::move(record), std::move(*tokens));
  }
  return out;
}

double real_at(const Row& row, std::size_t column, const std::string& path, const std::string& label) {
  const deck::Token& token = row.second[column];
  const deck::RealResult value = deck::parse_real(token.text);
  if (value.status != deck::NumberStatus::kOk || token.quoted)
    throw file_error(path, label, row.first.line,
                     "column " + std::to_string(column + 1) + " " +
                         deck::describe_number_failure(
                             value.status == deck::NumberStatus::kOk ? deck::NumberStatus::kNotANumber : value.status,
                             token.text),
                     row.first.text);
  return value.value;
}

Eigen::Vector3d vector_at(const Row& row, std::size_t first, const std::string& path, const std::string& label) {
  return {real_at(row, first, path, label), real_at(row, first + 1, path, label), real_at(row, first + 2, path, label)};
}

}  // namespace

std::vector<object::VesselRecordRow> parse_vessel_motion_text(std::string_view text, const std::string& path) {
  std::vector<object::VesselRecordRow> rows;
  for (const Row& row : records_of(text, path, kMotionLabel)) {
    const std::size_t n = row.second.size();
    if (n != 19 && n != 20)
      throw file_error(path, kMotionLabel, row.first.line,
                       "expected 19 values (time, x y z, roll pitch yaw, rates) or 20 (a quaternion in place of "
                       "the angles), found " + std::to_string(n),
                       row.first.text);
    object::VesselRecordRow out;
    out.line = row.first.line;
    out.time = real_at(row, 0, path, kMotionLabel);
    out.displacement = vector_at(row, 1, path, kMotionLabel);
    std::size_t next = 4;
    if (n == 19) {
      const Eigen::Vector3d deg = vector_at(row, 4, path, kMotionLabel);
      out.rotation = math::vessel_rotation(math::vessel_angles_from_degrees(deg[0], deg[1], deg[2]));
      next = 7;
    } else {
      const Eigen::Quaterniond q(real_at(row, 4, path, kMotionLabel), real_at(row, 5, path, kMotionLabel),
                                 real_at(row, 6, path, kMotionLabel), real_at(row, 7, path, kMotionLabel));
      if (std::abs(q.norm() - 1.0) > 1e-6)
        throw file_error(path, kMotionLabel, row.first.line,
                         "quaternion q0 q1 q2 q3 must have unit norm (within 1e-6); |q| = " + format_value(q.norm()),
                         row.first.text);
      out.rotation = q.normalized().toRotationMatrix();
      next = 8;
    }
    out.velocity = vector_at(row, next, path, kMotionLabel);
    out.omega = vector_at(row, next + 3, path, kMotionLabel);
    out.acceleration = vector_at(row, next + 6, path, kMotionLabel);
    out.alpha = vector_at(row, next + 9, path, kMotionLabel);
    rows.push_back(out);
  }
  if (rows.empty()) throw file_error(path, kMotionLabel, 0, "vesselMotion file has no rows: " + path);
  return rows;
}

std::vector<object::VesselRecordRow> read_vessel_motion_file(const std::string& path) {
  return parse_vessel_motion_text(read_text(path, kMotionLabel), path);
}

object::RaoTable parse_vessel_rao_text(std::string_view text, const std::string& path) {
  std::vector<object::RaoBlock> blocks;
  constexpr double kDeg = std::numbers::pi / 180.0;
  for (const Row& row : records_of(text, path, kRaoLabel)) {
    std::string first = row.second.front().text;
    for (char& c : first) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
    if (first == "HEADING") {
      if (row.second.size() != 2)
        throw file_error(path, kRaoLabel, row.first.line, "a HEADING row holds one heading in degrees", row.first.text);
      object::RaoBlock block;
      block.heading_deg = real_at(row, 1, path, kRaoLabel);
      block.line = row.first.line;
      blocks.push_back(block);
      continue;
    }
    if (blocks.empty())
      throw file_error(path, kRaoLabel, row.first.line, "a period row before the first HEADING row", row.first.text);
    if (row.second.size() != 13)
      throw file_error(path, kRaoLabel, row.first.line,
                       "expected 13 values (period, then amplitude and phase of surge, sway, heave, roll, pitch, "
                       "yaw), found " + std::to_string(row.second.size()),
                       row.first.text);
    object::RaoValues values;
    for (int j = 0; j < 6; ++j) {
      double amplitude = real_at(row, 1 + 2 * j, path, kRaoLabel);
      const double lag = real_at(row, 2 + 2 * j, path, kRaoLabel) * kDeg;
      if (amplitude < 0.0)
        throw file_error(path, kRaoLabel, row.first.line,
                         "RAO amplitude must be >= 0 (column " + std::to_string(2 + 2 * j) + ")", row.first.text);
      if (j >= 3) amplitude *= kDeg;  // deg/m -> rad/m
      values[j] = std::polar(amplitude, -lag);
    }
    blocks.back().periods.push_back(real_at(row, 0, path, kRaoLabel));
    blocks.back().values.push_back(values);
  }
  try {
    return object::RaoTable(std::move(blocks), std::string(kRaoLabel) + " " + path);
  } catch (const InputError& error) {
    throw deck::DeckError(path, deck::Diagnostic{0, error.what(), "", kRaoLabel});
  }
}

object::RaoTable read_vessel_rao_file(const std::string& path) {
  return parse_vessel_rao_text(read_text(path, kRaoLabel), path);
}

}  // namespace cabledyn::model
