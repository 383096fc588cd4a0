#include <cctype>
#include "cabledyn_core/deck/parser.hpp"

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include "cabledyn_core/deck/numbers.hpp"
#include "cabledyn_core/deck/parse_state.hpp"
#include "cabledyn_core/deck/paths.hpp"
#include "cabledyn_core/deck/records.hpp"
#include "cabledyn_core/deck/sections.hpp"
#include "cabledyn_core/deck/validate.hpp"

namespace cabledyn::deck {
namespace {

using detail::ParseState;
using detail::RowReader;

/// Largest deck file read_deck accepts (a deck is a few kilobytes; this only guards memory).
constexpr std::uintmax_t kMaxDeckBytes = 256u * 1024u * 1024u;

void read_table_row(ParseState& state, SectionKind kind, RowReader& row) {
  switch (kind) {
    case SectionKind::kLineTypes: return detail::read_line_type(state, row);
    case SectionKind::kBodies: return detail::read_body(state, row);
    case SectionKind::kRodTypes: return detail::read_rod_type(state, row);
    case SectionKind::kRods: return detail::read_rod(state, row);
    case SectionKind::kPoints: return detail::read_point(state, row);
    case SectionKind::kLines: return detail::read_line(state, row);
    case SectionKind::kSections: return detail::read_section(state, row);
    case SectionKind::kSyropeIc: return detail::read_syrope_ic(state, row);
    case SectionKind::kEndConnections: return detail::read_end_connection(state, row);
    case SectionKind::kEquivalentBuoyancy: return detail::read_equivalent_buoyancy(state, row);
    case SectionKind::kAttachments: return detail::read_attachment(state, row);
    case SectionKind::kFailure: return detail::read_failure(state, row);
    case SectionKind::kControl: return detail::read_control(state, row);
    case SectionKind::kTurbines: return detail::read_turbine(state, row);
    case SectionKind::kExternalLoads: return detail::read_external_load(state, row);
    case SectionKind::kOptions:
    case SectionKind::kOutputs:
      return;
  }
}

// A row that failed to read still names its id (its first token): later references to it are
// not reported.
void remember_dropped(ParseState& state, SectionKind kind, const std::string& first) {
  const IntegerResult id = parse_integer(first);
  const auto add = [&](std::set<int>& ids) {
    if (id.status == NumberStatus::kOk) ids.insert(id.value);
  };
  switch (kind) {
    case SectionKind::kPoints: return add(state.dropped.points);
    case SectionKind::kLines: return add(state.dropped.lines);
    case SectionKind::kBodies: return add(state.dropped.bodies);
    case SectionKind::kRods: return add(state.dropped.rods);
    case SectionKind::kTurbines: return add(state.dropped.turbines);
    case SectionKind::kLineTypes: state.dropped.line_types.insert(to_upper(first)); return;
    case SectionKind::kRodTypes: state.dropped.rod_types.insert(to_upper(first)); return;
    default: return;
  }
}

// OUTPUTS: channels separated by whitespace or commas, quoted or not; a row starting with END
// closes the list.
void read_outputs_row(ParseState& state, RowReader& row, bool& closed) {
  if (!row.token(1).quoted && iequals(row.token(1).text, "END")) {
    closed = true;
    return;
  }
  for (int column = 1; column <= row.size() && row.ok(); ++column) {
    const std::string& text = row.token(column).text;
    std::size_t start = 0;
    while (start <= text.size()) {
      std::size_t stop = start;
      while (stop < text.size() && text[stop] != ',' && !is_separator(text[stop])) ++stop;
      const std::string name = text.substr(start, stop - start);
      if (name.size() > kMaxIdentifierLength) {
        row.fail("OUTPUTS channel name \"" + name + "\" is longer than " +
                 std::to_string(kMaxIdentifierLength) + " characters");
        return;
      }
      if (!name.empty()) state.deck.outputs.push_back(OutputChannel{name, row.line()});
      start = stop + 1;
    }
  }
}

bool moving_point(PointKind kind) {
  return kind == PointKind::kCoupled || kind == PointKind::kBody || kind == PointKind::kFree ||
         kind == PointKind::kConnect || kind == PointKind::kTurbine;
}

// Attaches SECTIONS rows to their lines, then swaps the lines written anchor first.
void finish_lines(ParseState& state) {
  Deck& deck = state.deck;
  for (detail::SectionRow& row : state.section_rows) {
    const auto line = std::find_if(deck.lines.begin(), deck.lines.end(),
                                   [&](const Line& l) { return l.id == row.line_id; });
    if (line == deck.lines.end()) {
      if (!state.dropped.line(row.line_id))
        state.reporter.error(row.section.line,
                             "SECTIONS row references undefined LINE id " + std::to_string(row.line_id));
      continue;
    }
    if (line->form == LineRowForm::kMoorDyn) {
      state.reporter.error(row.section.line, "LINE " + std::to_string(line->id) +
                                                 " is a 7-column MoorDyn row and cannot also have "
                                                 "SECTIONS rows");
      continue;
    }
    line->sections.push_back(row.section);
  }

  for (Line& line : deck.lines) {
    if (line.end_a.kind != LineEnd::Kind::kPoint || line.end_b.kind != LineEnd::Kind::kPoint) continue;
    const Point* a = find_point(deck, line.end_a.id);
    const Point* b = find_point(deck, line.end_b.id);
    if (!a || !b || a->kind != PointKind::kFixed || !moving_point(b->kind)) continue;
    std::swap(line.end_a, line.end_b);
    std::reverse(line.sections.begin(), line.sections.end());
    line.swapped = true;
  }

  for (EndConnection& connection : deck.end_connections) {
    const Line* line = find_line(deck, connection.line_id);
    if (!line || !line->swapped) continue;
    connection.end = connection.end == LineEndSide::kA ? LineEndSide::kB : LineEndSide::kA;
    for (double& component : connection.direction) component = -component;
    connection.swapped = true;
  }

  // A stock-order line measures its attachments from the anchor it listed first.
  for (Attachment& attachment : deck.attachments) {
    const Line* line = find_line(deck, attachment.line_id);
    if (!line || !line->swapped) continue;
    double length = 0.0;
    for (const LineSection& section : line->sections) length += section.length;
    const double first = length - attachment.last;
    attachment.last = length - attachment.first;
    attachment.first = first;
  }
}

// True if the deck's first non-blank line names MoorDyn, as MoorDyn's own input files open
// ("--- MoorDyn Input File ---", "MoorDyn v2 input file ..."): the superset rule for a MoorDyn
// deck without TMax (docs/deck_format.md) applies only to those.
bool has_moordyn_banner(std::string_view text) {
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    const std::string_view row = text.substr(start, end - start);
    if (row.find_first_not_of(" \t\r") != std::string_view::npos) {
      std::string lower(row.substr(0, std::min<std::size_t>(row.size(), 200)));
      for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
      return lower.find("moordyn") != std::string::npos;
    }
    start = end + 1;
  }
  return false;
}

Deck read_text(std::string_view text, std::string file_name, Reporter& reporter, DroppedIds& dropped) {
  ParseState state(reporter, file_name, directory_of(file_name));
  state.deck.moordyn_banner = has_moordyn_banner(text);
  RecordRules rules;
  rules.keep_rejected = true;
  const std::vector<Record> records = split_records(text, reporter, rules);
  // The open section; none before the first header and after a closer.
  bool open = false;
  SectionKind current = SectionKind::kOptions;
  bool outputs_closed = false;
  // The first word of a rejected row; a non-ASCII byte ends it too (the row may have been
  // rejected for a non-ASCII space between its first two words).
  const auto first_word = [](const std::string& row_text) {
    std::size_t end = 0;
    while (end < row_text.size() && !is_separator(row_text[end]) &&
           static_cast<unsigned char>(row_text[end]) < 0x80)
      ++end;
    std::string word = row_text.substr(0, end);
    if (word.size() >= 2 && (word.front() == '"' || word.front() == '\'')) word = word.substr(1);
    if (!word.empty() && (word.back() == '"' || word.back() == '\'')) word.pop_back();
    return word;
  };
  for (const Record& record : records) {
    if (record.rejected) {
      // A rejected header hides which section follows: close it and report no references.
      if (record.header) {
        open = false;
        state.dropped.unknown_section = true;
      } else if (open) {
        remember_dropped(state, current, first_word(record.text));
      }
      continue;
    }
    if (record.header) {
      const HeaderMatch match = match_header(record.text);
      if (match.result == HeaderMatch::Result::kSection) {
        open = true;
        current = match.kind;
        state.deck.headers.push_back(SectionHeader{match.kind, match.name, record.line});
        if (match.kind == SectionKind::kLines) state.lines_section_seen = true;
        if (match.kind == SectionKind::kOutputs) outputs_closed = false;
      } else {
        open = false;
        if (match.result == HeaderMatch::Result::kUnknown) {
          reporter.row_error(record.line, record.text, "unknown deck section \"" + match.name + "\"");
          state.dropped.unknown_section = true;
        }
      }
      continue;
    }
    if (!open) continue;
    Record tokenized = record;
    if (current == SectionKind::kOptions) tokenized.text = detail::strip_option_description(record.text);
    const std::optional<std::vector<Token>> tokens = tokenize(tokenized, reporter);
    if (!tokens) remember_dropped(state, current, first_word(record.text));
    if (!tokens || tokens->empty()) continue;
    RowReader row(record, *tokens, reporter);
    if (current == SectionKind::kOutputs) {
      if (!outputs_closed) read_outputs_row(state, row, outputs_closed);
      continue;
    }
    if (current == SectionKind::kOptions) {
      detail::read_option(state, row);
      continue;
    }
    const bool data = std::any_of(tokens->begin(), tokens->end(),
                                  [](const Token& t) { return looks_numeric(t.text); });
    if (!data) {
      if (current == SectionKind::kLineTypes) detail::read_line_type_header(state, record);
      if (current == SectionKind::kRodTypes) detail::read_rod_type_header(state, row);
      continue;
    }
    read_table_row(state, current, row);
    if (!row.ok()) remember_dropped(state, current, row.token(1).text);
  }
  finish_lines(state);
  detail::finish_options(state);
  dropped = state.dropped;
  return std::move(state.deck);
}

std::string read_file(const std::filesystem::path& path, Reporter& reporter, bool& readable) {
  readable = false;
  const std::string name = path.string();
  std::error_code error;
  if (std::filesystem::is_directory(path, error)) {
    reporter.error(0, "cannot read deck \"" + name + "\": it is a directory");
    return {};
  }
  std::ifstream file(path, std::ios::binary);
  if (!file) {
    reporter.error(0, "cannot read deck \"" + name + "\": " + std::strerror(errno));
    return {};
  }
  const std::uintmax_t size = std::filesystem::file_size(path, error);
  if (!error && size > kMaxDeckBytes) {
    reporter.error(0, "cannot read deck \"" + name + "\": it is larger than 256 MiB");
    return {};
  }
  std::ostringstream text;
  text << file.rdbuf();
  if (file.bad()) {
    reporter.error(0, "cannot read deck \"" + name + "\": read error");
    return {};
  }
  readable = true;
  return text.str();
}

}  // namespace

Deck parse_deck(std::string_view text, std::string file_name, const ParseSettings& settings) {
  Reporter reporter(Reporter::Mode::kThrowFirst, file_name);
  DroppedIds dropped;
  Deck deck = read_text(text, std::move(file_name), reporter, dropped);
  validate_deck(deck, settings.use, reporter, dropped, settings.host_sets_controls);
  return deck;
}

Deck read_deck(const std::filesystem::path& path, const ParseSettings& settings) {
  Reporter reporter(Reporter::Mode::kThrowFirst, path.string());
  bool readable = false;
  const std::string text = read_file(path, reporter, readable);
  Deck deck = parse_deck(text, path.string(), settings);
  if (settings.check_files) {
    resolve_moordyn_seafloor_path(deck);
    check_auxiliary_files(deck, reporter);
  }
  return deck;
}

CheckReport check_deck_text(std::string_view text, std::string file_name, const ParseSettings& settings) {
  Reporter reporter(Reporter::Mode::kCollect, file_name);
  DroppedIds dropped;
  CheckReport report;
  report.deck = read_text(text, std::move(file_name), reporter, dropped);
  validate_deck(*report.deck, settings.use, reporter, dropped, settings.host_sets_controls);
  report.diagnostics = reporter.diagnostics();
  return report;
}

CheckReport check_deck(const std::filesystem::path& path, const ParseSettings& settings) {
  Reporter reporter(Reporter::Mode::kCollect, path.string());
  bool readable = false;
  const std::string text = read_file(path, reporter, readable);
  CheckReport report;
  if (!readable) {
    report.diagnostics = reporter.diagnostics();
    return report;
  }
  DroppedIds dropped;
  report.deck = read_text(text, path.string(), reporter, dropped);
  validate_deck(*report.deck, settings.use, reporter, dropped, settings.host_sets_controls);
  if (settings.check_files) {
    resolve_moordyn_seafloor_path(*report.deck);
    check_auxiliary_files(*report.deck, reporter);
  }
  report.diagnostics = reporter.diagnostics();
  return report;
}

}  // namespace cabledyn::deck
