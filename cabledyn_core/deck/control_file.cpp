#include "cabledyn_core/deck/control_file.hpp"

#include <algorithm>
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

constexpr const char* kLabel = "controlFile";

DeckError control_error(const Deck& deck, int line, const std::string& row, std::string message) {
  return DeckError(deck.file_name, Diagnostic{line, std::move(message), row, kLabel});
}

std::string text_of(double value) {
  std::ostringstream out;
  out.precision(17);
  out << value;
  return out.str();
}

}  // namespace

std::vector<ControlRow> parse_control_text(std::string_view text, const Deck& deck) {
  const Options& options = deck.options;
  const int option_line = options.control_file.line;
  if (!options.dt_m.value || !options.t_max.value)
    throw DeckError(deck.file_name, Diagnostic{option_line, "controlFile needs both dtM and TMax", "", "deck"});
  const double t_max = *options.t_max.value;
  const double tolerance = 100.0 * std::numeric_limits<double>::epsilon() * std::max(1.0, t_max);

  std::set<int> channels;
  for (const Control& control : deck.controls) channels.insert(control.channel);

  Reporter reporter(Reporter::Mode::kThrowFirst, deck.file_name, kLabel);
  RecordRules rules;
  rules.section_headers = false;
  std::vector<ControlRow> rows;
  for (const Record& record : split_records(text, reporter, rules)) {
    const std::optional<std::vector<Token>> tokens = tokenize(record, reporter);
    if (!tokens || tokens->empty()) continue;
    if (!looks_numeric((*tokens)[0].text)) continue;  // a column-name row
    if (tokens->size() != 4)
      throw control_error(deck, record.line, record.text,
                          "expected 4 numbers (time channel DeltaL DeltaLdot), found " + std::to_string(tokens->size()));
    ControlRow row;
    row.line = record.line;
    const IntegerResult channel = parse_integral_real((*tokens)[1].text);
    if (channel.status != NumberStatus::kOk)
      throw control_error(deck, record.line, record.text, "column 2 " + describe_number_failure(channel.status, (*tokens)[1].text));
    row.channel = channel.value;
    double* const values[3] = {&row.time, &row.delta_length, &row.delta_rate};
    const int columns[3] = {0, 2, 3};
    for (int k = 0; k < 3; ++k) {
      const std::string& token = (*tokens)[columns[k]].text;
      const RealResult value = parse_real(token);
      if (value.status != NumberStatus::kOk)
        throw control_error(deck, record.line, record.text,
                            "column " + std::to_string(columns[k] + 1) + " " + describe_number_failure(value.status, token));
      *values[k] = value.value;
    }
    if (row.time < -tolerance) throw control_error(deck, record.line, record.text, "time must be >= 0");
    if (std::abs(row.delta_length) > 1e6)
      throw control_error(deck, record.line, record.text, "DeltaL " + text_of(row.delta_length) + " m is beyond 1e6");
    if (std::abs(row.delta_rate) > 1e4)
      throw control_error(deck, record.line, record.text, "DeltaLdot " + text_of(row.delta_rate) + " m/s is beyond 1e4");
    if (!channels.count(row.channel))
      throw control_error(deck, record.line, record.text,
                          "names channel " + std::to_string(row.channel) + ", which no CONTROL row assigns");
    rows.push_back(row);
  }
  std::stable_sort(rows.begin(), rows.end(), [](const ControlRow& a, const ControlRow& b) {
    return a.channel != b.channel ? a.channel < b.channel : a.time < b.time;
  });
  for (std::size_t k = 1; k < rows.size(); ++k)
    if (rows[k].channel == rows[k - 1].channel && !(rows[k].time - rows[k - 1].time > tolerance))
      throw control_error(deck, rows[k].line, "",
                          "channel " + std::to_string(rows[k].channel) + " has two rows at time " + text_of(rows[k].time) +
                              " (the other on line " + std::to_string(rows[k - 1].line) + ")");
  for (const int channel : channels) {
    const auto first = std::find_if(rows.begin(), rows.end(), [&](const ControlRow& r) { return r.channel == channel; });
    const auto last = std::find_if(rows.rbegin(), rows.rend(), [&](const ControlRow& r) { return r.channel == channel; });
    if (first == rows.end() || first->time > tolerance || last->time < t_max - tolerance)
      throw DeckError(deck.file_name,
                      Diagnostic{0, "controlFile must cover every CONTROL channel from t = 0 to TMax = " + text_of(t_max) +
                                        " s (channel " + std::to_string(channel) +
                                        (first == rows.end() ? " has no rows)"
                                                             : " has rows from " + text_of(first->time) + " to " +
                                                                   text_of(last->time) + " s)"),
                                 "", kLabel});
  }
  return rows;
}

std::vector<ControlRow> read_control_file(const Deck& deck) {
  const auto& file = deck.options.control_file.value;
  if (!file) return {};
  std::ifstream stream(file->resolved, std::ios::binary);
  if (!stream)
    throw DeckError(deck.file_name, Diagnostic{deck.options.control_file.line, "cannot open controlFile: " + file->resolved, "", "deck"});
  std::ostringstream text;
  text << stream.rdbuf();
  return parse_control_text(text.str(), deck);
}

}  // namespace cabledyn::deck
