#include "cabledyn_core/model/sea_files.hpp"

#include <fstream>
#include <sstream>

#include "cabledyn_core/deck/diagnostics.hpp"
#include "cabledyn_core/deck/numbers.hpp"
#include "cabledyn_core/deck/paths.hpp"
#include "cabledyn_core/deck/records.hpp"

namespace cabledyn::model {
namespace {

constexpr const char* kWaterKin = "WaterKin file";
constexpr const char* kWaveKinFile = "WaterKin WaveKinFile";

deck::DeckError file_error(const std::string& path, const std::string& label, int line, std::string message,
                           std::string row = {}) {
  return deck::DeckError(path, deck::Diagnostic{line, std::move(message), std::move(row), label});
}

std::string read_text(const std::string& path, const std::string& label) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw file_error(path, label, 0, "cannot open " + label + ": " + path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// The records of a file under the deck's auxiliary-record rules (no section headers).
std::vector<std::pair<deck::Record, std::vector<deck::Token>>> records_of(const std::string& path,
                                                                          const std::string& label) {
  const std::string text = read_text(path, label);
  deck::Reporter reporter(deck::Reporter::Mode::kThrowFirst, path, label);
  deck::RecordRules rules;
  rules.section_headers = false;
  std::vector<std::pair<deck::Record, std::vector<deck::Token>>> out;
  for (deck::Record& record : deck::split_records(text, reporter, rules)) {
    std::optional<std::vector<deck::Token>> tokens = deck::tokenize(record, reporter);
    if (tokens && !tokens->empty()) out.emplace_back(std::move(record), std::move(*tokens));
  }
  return out;
}

// Column `column` (0-based) of a row as a real, or a named error quoting the row.
double real_at(const std::vector<deck::Token>& tokens, std::size_t column, const std::string& path,
               const std::string& label, int line, const std::string& row) {
  const deck::RealResult value = deck::parse_real(tokens[column].text);
  if (value.status != deck::NumberStatus::kOk || tokens[column].quoted)
    throw file_error(path, label, line,
                     "column " + std::to_string(column + 1) + " " +
                         deck::describe_number_failure(value.status == deck::NumberStatus::kOk
                                                           ? deck::NumberStatus::kNotANumber
                                                           : value.status,
                                                       tokens[column].text),
                     row);
  return value.value;
}

// The lines of a file as written (the MoorDyn-F layout is positional): a leading BOM dropped,
// a trailing CR removed from each line.
std::vector<std::string> raw_lines(const std::string& path, const std::string& label) {
  std::string text = read_text(path, label);
  if (text.rfind("\xEF\xBB\xBF", 0) == 0) text.erase(0, 3);
  std::vector<std::string> lines;
  std::istringstream stream(text);
  std::string line;
  while (std::getline(stream, line)) {
    if (!line.empty() && line.back() == '\r') line.pop_back();
    lines.push_back(line);
  }
  return lines;
}

std::vector<std::string> split_whitespace(const std::string& line) {
  std::vector<std::string> tokens;
  std::string token;
  for (char c : line) {
    if (deck::is_separator(c)) {
      if (!token.empty()) tokens.push_back(std::move(token));
      token.clear();
    } else {
      token.push_back(c);
    }
  }
  if (!token.empty()) tokens.push_back(std::move(token));
  return tokens;
}

bool opens(const std::string& path) { return static_cast<bool>(std::ifstream(path)); }

}  // namespace

std::vector<env::ElevationSample> read_wave_elevation_file(const std::string& path) {
  const std::string label = "wave_elevation.txt";
  std::vector<env::ElevationSample> rows;
  for (const auto& [record, tokens] : records_of(path, label)) {
    if (tokens.size() < 2)
      throw file_error(path, label, record.line, "expected two numbers (time elevation), found " +
                                                      std::to_string(tokens.size()), record.text);
    rows.push_back({real_at(tokens, 0, path, label, record.line, record.text),
                    real_at(tokens, 1, path, label, record.line, record.text)});
  }
  return rows;
}

std::vector<env::FrequencyRow> read_wave_frequencies_file(const std::string& path) {
  const std::string label = "wave_frequencies.txt";
  std::vector<env::FrequencyRow> rows;
  for (const auto& [record, tokens] : records_of(path, label)) {
    if (tokens.size() < 3 || tokens.size() > 4)
      throw file_error(path, label, record.line, "expected three or four numbers (omega Re Im [beta]), found " +
                                                      std::to_string(tokens.size()), record.text);
    env::FrequencyRow row;
    row.omega = real_at(tokens, 0, path, label, record.line, record.text);
    row.real = real_at(tokens, 1, path, label, record.line, record.text);
    row.imag = real_at(tokens, 2, path, label, record.line, record.text);
    if (tokens.size() == 4) row.heading = real_at(tokens, 3, path, label, record.line, record.text);
    rows.push_back(row);
  }
  return rows;
}

std::vector<env::CurrentLevel> read_current_profile_file(const std::string& path) {
  const std::string label = "current_profile.txt";
  std::vector<env::CurrentLevel> levels;
  for (const auto& [record, tokens] : records_of(path, label)) {
    if (levels.empty() && !deck::looks_numeric(tokens[0].text)) continue;  // a header row
    if (tokens.size() < 4)
      throw file_error(path, label, record.line, "expected four numbers (z ux uy uz), found " +
                                                      std::to_string(tokens.size()), record.text);
    env::CurrentLevel level;
    level.z = real_at(tokens, 0, path, label, record.line, record.text);
    for (int k = 0; k < 3; ++k) level.velocity[k] = real_at(tokens, k + 1, path, label, record.line, record.text);
    levels.push_back(level);
  }
  if (levels.empty()) throw file_error(path, label, 0, "current_profile.txt has no `z ux uy uz` rows");
  return levels;
}

WaterKinFile read_water_kin_file(const std::string& path, const std::string& deck_directory) {
  const std::vector<std::string> lines = raw_lines(path, kWaterKin);
  WaterKinFile out;
  out.path = path;
  const auto need_line = [&](int number, const char* what) -> const std::string& {
    if (static_cast<int>(lines.size()) < number)
      throw file_error(path, kWaterKin, 0, "the file ends before line " + std::to_string(number) + " (" + what + ")");
    return lines[number - 1];
  };
  const auto first_token = [&](int number, const char* what) {
    const std::vector<std::string> tokens = split_whitespace(need_line(number, what));
    if (tokens.empty()) throw file_error(path, kWaterKin, number, std::string("line is empty; expected ") + what);
    return tokens.front();
  };
  const auto real_line = [&](int number, const char* what) {
    const std::string token = first_token(number, what);
    const deck::RealResult value = deck::parse_real(token);
    if (value.status != deck::NumberStatus::kOk)
      throw file_error(path, kWaterKin, number, std::string("WaterKin ") + what + " " +
                                                    deck::describe_number_failure(value.status, token),
                       lines[number - 1]);
    return value.value;
  };
  const auto mode_line = [&](int number, const char* what, bool seastate) {
    const std::string token = first_token(number, what);
    if (seastate && deck::iequals(token, "SEASTATE")) return 2;
    const deck::IntegerResult value = deck::parse_integral_real(token);
    if (value.status != deck::NumberStatus::kOk || value.value < 0 || value.value > 2)
      throw file_error(path, kWaterKin, number,
                       std::string("WaterKin ") + what + " must be an integer 0, 1 or 2" +
                           (seastate ? " or SEASTATE" : "") + " (found \"" + token + "\")",
                       lines[number - 1]);
    return value.value;
  };

  out.wave_kin_mod = mode_line(4, "WaveKinMod", true);
  std::string file = first_token(5, "WaveKinFile");
  if (file.size() >= 2 && (file.front() == '"' || file.front() == '\'') && file.back() == file.front())
    file = file.substr(1, file.size() - 2);
  out.dt_wave = real_line(6, "dtWave");
  if (out.dt_wave < 0.0)
    throw file_error(path, kWaterKin, 6, "WaterKin dtWave must be >= 0", lines[5]);
  out.wave_dir_deg = real_line(7, "WaveDir");
  for (int number = 8; number <= 13; ++number) need_line(number, "wave grid lines");
  out.current_mod = mode_line(15, "CurrentMod", false);

  if (!file.empty() && file != "none") {
    // Relative to the deck directory first, as MoorDyn-F does, then to the WaterKin file's.
    const deck::FilePath from_deck = deck::resolve_path(file, deck_directory);
    const deck::FilePath from_file = deck::resolve_path(file, deck::directory_of(path));
    out.wave_kin_file = opens(from_deck.resolved) || !opens(from_file.resolved) ? from_deck.resolved
                                                                               : from_file.resolved;
  }
  if (out.wave_kin_mod == 1) {
    if (out.wave_kin_file.empty())
      throw file_error(path, kWaterKin, 5, "WaterKin WaveKinMod 1 needs a WaveKinFile", lines[4]);
    if (!(out.dt_wave > 0.0))
      throw file_error(path, kWaterKin, 6, "WaterKin WaveKinMod 1 needs dtWave > 0", lines[5]);
  }

  if (out.current_mod == 1) {
    // After the two header rows (16, 17) up to four more lines may precede the first data row
    // (old and new MoorDyn-F layouts); the table ends at the first line that is not numeric.
    std::size_t index = 17;
    const std::size_t last_start = std::min<std::size_t>(lines.size(), 17 + 4);
    while (index < last_start) {
      const std::vector<std::string> tokens = split_whitespace(lines[index]);
      if (!tokens.empty() && deck::looks_numeric(tokens[0])) break;
      ++index;
    }
    if (index >= last_start)
      throw file_error(path, kWaterKin, 18, "WaterKin CurrentMod 1 needs `z ux uy` rows from line 18");
    for (; index < lines.size(); ++index) {
      const std::vector<std::string> tokens = split_whitespace(lines[index]);
      if (tokens.empty() || !deck::looks_numeric(tokens[0])) break;
      const int number = static_cast<int>(index) + 1;
      if (tokens.size() < 3)
        throw file_error(path, kWaterKin, number, "expected three numbers (z ux uy)", lines[index]);
      double values[3];
      for (int k = 0; k < 3; ++k) {
        const deck::RealResult value = deck::parse_real(tokens[k]);
        if (value.status != deck::NumberStatus::kOk)
          throw file_error(path, kWaterKin, number,
                           "column " + std::to_string(k + 1) + " " + deck::describe_number_failure(value.status, tokens[k]),
                           lines[index]);
        values[k] = value.value;
      }
      out.current_rows.push_back({values[0], values[1], values[2]});
    }
  }
  return out;
}

std::vector<env::ElevationSample> read_wave_kin_history(const std::string& path) {
  const std::vector<std::string> lines = raw_lines(path, kWaveKinFile);
  std::vector<env::ElevationSample> rows;
  for (std::size_t index = 0; index < lines.size(); ++index) {
    const std::vector<std::string> tokens = split_whitespace(lines[index]);
    if (tokens.empty()) continue;
    const int number = static_cast<int>(index) + 1;
    if (rows.empty() && !deck::looks_numeric(tokens[0])) continue;  // a header before the data
    if (tokens.size() < 2) throw file_error(path, kWaveKinFile, number, "expected two numbers (time elevation)", lines[index]);
    double values[2];
    for (int k = 0; k < 2; ++k) {
      const deck::RealResult value = deck::parse_real(tokens[k]);
      if (value.status != deck::NumberStatus::kOk)
        throw file_error(path, kWaveKinFile, number,
                         "column " + std::to_string(k + 1) + " " + deck::describe_number_failure(value.status, tokens[k]),
                         lines[index]);
      values[k] = value.value;
    }
    rows.push_back({values[0], values[1]});
  }
  return rows;
}

}  // namespace cabledyn::model
