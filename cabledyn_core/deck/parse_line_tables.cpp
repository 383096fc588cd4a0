// Readers of the line tables: LINE TYPES, POINTS, LINES, SECTIONS and the optional line
// sections (SYROPE IC, END CONNECTIONS, EQUIVALENT BUOYANCY, ATTACHMENTS, FAILURE, CONTROL).
// Each reads one row's columns; ranges, ids and combinations are validation's (validate*.cpp).
#include <algorithm>
#include <cmath>

#include "cabledyn_core/deck/numbers.hpp"
#include "cabledyn_core/deck/parse_state.hpp"
#include "cabledyn_core/deck/paths.hpp"

namespace cabledyn::deck::detail {
namespace {

std::vector<std::string> split_bars(const std::string& text) {
  std::vector<std::string> parts;
  std::size_t start = 0;
  while (true) {
    const std::size_t bar = text.find('|', start);
    parts.push_back(text.substr(start, bar == std::string::npos ? std::string::npos : bar - start));
    if (bar == std::string::npos) return parts;
    start = bar + 1;
  }
}

// Reads the bar-separated parts of an EA or BA entry as reals.
bool read_parts(RowReader& row, int column, const std::vector<std::string>& parts,
                std::size_t first, std::vector<double>& values) {
  for (std::size_t i = first; i < parts.size(); ++i) {
    const RealResult result = parse_real(parts[i]);
    if (result.status != NumberStatus::kOk) {
      row.fail("column " + std::to_string(column) + " " + describe_number_failure(result.status, parts[i]));
      return false;
    }
    values.push_back(result.value);
  }
  return true;
}

void read_stiffness(ParseState& state, RowReader& row, LineType& type) {
  const std::string text = row.text(4, true);
  if (!row.ok()) return;
  type.ea_as_written = text;
  if (text.size() >= 7 && iequals(std::string_view(text).substr(0, 7), "SYROPE:")) {
    const std::vector<std::string> parts = split_bars(text.substr(7));
    if (parts.size() != 3) {
      row.fail("Syrope EA \"" + text + "\" must have three parts: SYROPE:<settings>|alpha|beta");
      return;
    }
    if (parts[0].empty() || parts[0].find_first_of(" \t") != std::string::npos) {
      row.fail("Syrope EA \"" + text + "\" needs a settings file path without spaces");
      return;
    }
    std::vector<double> values;
    if (!read_parts(row, 4, parts, 1, values)) return;
    type.ea = SyropeStiffness{resolve_path(parts[0], state.deck.directory), values[0], values[1]};
    return;
  }
  const std::vector<std::string> parts = split_bars(text);
  if (parts.size() > 3) {
    row.fail("EA \"" + text + "\" has " + std::to_string(parts.size()) +
             " bar-separated parts; at most 3 (Es|alphaMBL|vbeta) are allowed");
    return;
  }
  std::vector<double> values;
  if (!read_parts(row, 4, parts, 0, values)) return;
  if (values.size() == 1) type.ea = LinearStiffness{values[0]};
  if (values.size() == 2) type.ea = ViscoelasticStiffness{values[0], values[1]};
  if (values.size() == 3) type.ea = LoadDependentStiffness{values[0], values[1], values[2]};
}

void read_damping(RowReader& row, LineType& type) {
  const std::string text = row.text(5);
  if (!row.ok()) return;
  type.ba_as_written = text;
  const std::vector<std::string> parts = split_bars(text);
  if (parts.size() > 2) {
    row.fail("a LINE TYPES BA entry cannot have more than two bar-separated values (\"" + text + "\")");
    return;
  }
  std::vector<double> values;
  if (!read_parts(row, 5, parts, 0, values)) return;
  if (values.size() == 1) type.ba = LinearDamping{values[0]};
  if (values.size() == 2) type.ba = TwoPartDamping{values[0], values[1]};
}

double coefficient(RowReader& row, int column) {
  const double value = row.real(column);
  if (row.ok() && value < 0.0)
    row.fail("column " + std::to_string(column) + " value \"" + row.token(column).text +
             "\" is a negative drag or added-mass coefficient");
  return value;
}

bool parse_point_type(const std::string& text, Point& point) {
  point.type_as_written = text;
  // Besides the original's words, MoorDyn v2's: Anchor, Fix; Fairlead, Ves, Cpld; Point, Con.
  const auto is = [&](std::initializer_list<const char*> words) {
    return std::any_of(words.begin(), words.end(), [&](const char* word) { return iequals(text, word); });
  };
  if (is({"Fixed", "Anchor", "Fix"})) {
    point.kind = PointKind::kFixed;
  } else if (is({"Coupled", "Vessel", "Fairlead", "Ves", "Cpld"})) {
    point.kind = PointKind::kCoupled;
  } else if (is({"Connect", "Point", "Con"})) {
    point.kind = PointKind::kConnect;
  } else if (iequals(text, "Free")) {
    point.kind = PointKind::kFree;
  } else if (const int body = prefixed_number(text, "Body"); body >= 1) {
    point.kind = PointKind::kBody;
    point.object_id = body;
  } else if (const int rod_a = prefixed_number(text, "Rod", "A"); rod_a >= 1) {
    point.kind = PointKind::kRodEnd;
    point.object_id = rod_a;
    point.rod_end = RodEndSide::kA;
  } else if (const int rod_b = prefixed_number(text, "Rod", "B"); rod_b >= 1) {
    point.kind = PointKind::kRodEnd;
    point.object_id = rod_b;
    point.rod_end = RodEndSide::kB;
  } else if (const int turbine = prefixed_number(text, "Turbine"); turbine >= 1) {
    point.kind = PointKind::kTurbine;
    point.object_id = turbine;
  } else if (const int short_turbine = prefixed_number(text, "T"); short_turbine >= 1) {
    point.kind = PointKind::kTurbine;
    point.object_id = short_turbine;
  } else {
    return false;
  }
  return true;
}

// A LINES attachment: an unquoted point id, or a rod end R<N>A / Rod<N>B, taken whole.
bool read_line_end(RowReader& row, int column, LineEnd& end) {
  if (!row.ok()) return false;
  const Token& token = row.token(column);
  end.as_written = token.text;
  const IntegerResult id = parse_integer(token.text);
  if (!token.quoted && id.status == NumberStatus::kOk && id.value >= 1) {
    end.kind = LineEnd::Kind::kPoint;
    end.id = id.value;
    return true;
  }
  if (!token.quoted) {
    for (const char* prefix : {"R", "Rod"}) {
      for (const auto& [suffix, side] : {std::pair{"A", RodEndSide::kA}, std::pair{"B", RodEndSide::kB}}) {
        if (const int rod = prefixed_number(token.text, prefix, suffix); rod >= 1) {
          end.kind = LineEnd::Kind::kRodEnd;
          end.id = rod;
          end.side = side;
          return true;
        }
      }
    }
  }
  const std::string shown = token.quoted ? "\"" + token.text + "\"" : token.text;
  row.fail("malformed LINES row: attachment " + shown +
           " must be an unquoted point id or rod end (R<N>A, R<N>B)");
  return false;
}

void read_outputs(RowReader& row, int column, LineOutputs& outputs) {
  const std::string text = row.text(column);
  if (!row.ok()) return;
  outputs.as_written = text;
  if (text == "-") return;
  for (const char c : text) {
    const char flag = static_cast<char>(c >= 'A' && c <= 'Z' ? c - 'A' + 'a' : c);
    if (flag == 'p') outputs.positions = true;
    else if (flag == 't') outputs.tensions = true;
    else if (flag == 'r') outputs.range_graph = true;
    else if (std::string_view("vUDVKcsdb").find(c) != std::string_view::npos) {
      // MoorDyn v2's other per-line file columns (case-sensitive there): parsed, and refused
      // by name when the deck is run (model/deck_to_spec), since we write no such file yet.
      if (outputs.moordyn_flags.find(c) == std::string::npos) outputs.moordyn_flags += c;
    } else {
      row.fail("LINES Outputs flag \"" + std::string(1, c) + "\" in \"" + text +
               "\" is not supported (use p, t, r or -, or MoorDyn's v, U, D, V, K, c, s, d, b)");
      return;
    }
  }
}

Vec3 normalised(const Vec3& v) {
  const double norm = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  if (!(norm > 0.0) || !std::isfinite(norm)) return {0.0, 0.0, 0.0};
  return {v[0] / norm, v[1] / norm, v[2] / norm};
}

}  // namespace

int prefixed_number(std::string_view text, std::string_view prefix, std::string_view suffix) {
  if (text.size() <= prefix.size() + suffix.size()) return -1;
  if (!iequals(text.substr(0, prefix.size()), prefix)) return -1;
  if (!iequals(text.substr(text.size() - suffix.size()), suffix)) return -1;
  const std::string_view digits = text.substr(prefix.size(), text.size() - prefix.size() - suffix.size());
  for (const char c : digits)
    if (c < '0' || c > '9') return -1;
  const IntegerResult number = parse_integer(digits);
  return number.status == NumberStatus::kOk ? number.value : -1;
}

void read_line_type_header(ParseState& state, const Record& record) {
  if (state.line_type_data_seen) return;
  const std::string upper = to_upper(record.text);
  // MoorDyn v1's names in its order (Can Cat Cdn Cdt): MoorDyn v2 reads these columns by
  // position as Cd Ca CdAx CaAx whatever the header says, so the values mean that.
  std::vector<std::string> names;
  for (std::size_t i = 0; i < upper.size();) {
    while (i < upper.size() && is_separator(upper[i])) ++i;
    const std::size_t start = i;
    while (i < upper.size() && !is_separator(upper[i])) ++i;
    if (i > start) names.push_back(upper.substr(start, i - start));
  }
  const auto at = [&](const char* name) { return std::find(names.begin(), names.end(), name) - names.begin(); };
  const auto count = static_cast<std::ptrdiff_t>(names.size());
  const bool moordyn_v1 = at("CAN") < count && at("CDN") < count && at("CAN") < at("CDN");
  if (upper.find("CDAX") != std::string::npos || upper.find("CAAX") != std::string::npos || moordyn_v1)
    state.line_type_order = HydroColumnOrder::kMoorDyn;
  else if (upper.find("CDT") != std::string::npos || upper.find("CD_T") != std::string::npos)
    state.line_type_order = HydroColumnOrder::kCableDyn;
}

void read_line_type(ParseState& state, RowReader& row) {
  state.line_type_data_seen = true;
  if (!row.check_plain_tokens({4})) return;
  if (!row.require_columns({10, 11, 13, 14},
                           "LINE TYPES row needs 10 cols (TypeName Diam MassDenInAir EA BA/-zeta EI "
                           "Cd_n Cd_t Ca_n Ca_t), 14 cols (with GAs GJ Irt Irn after EI), or MoorDyn's 11 "
                           "or 13 cols (Cd Ca CdAx CaAx then Cl [dF cF])"))
    return;
  LineType type;
  type.line = row.line();
  type.name = row.text(1);
  type.diameter = row.real(2);
  type.mass_per_length = row.real(3);
  read_stiffness(state, row, type);
  read_damping(row, type);
  type.ei = row.real(6);
  int hydro = 7;
  if (row.size() == 14) {
    type.section_columns = SectionColumns{row.real(7), row.real(8), row.real(9), row.real(10)};
    hydro = 11;
  }
  const double c1 = coefficient(row, hydro);
  const double c2 = coefficient(row, hydro + 1);
  const double c3 = coefficient(row, hydro + 2);
  const double c4 = coefficient(row, hydro + 3);
  const bool viv_columns = row.size() == 11 || row.size() == 13;
  if (viv_columns) {
    // MoorDyn v2 reads the columns after EI by position: Cd Ca CdAx CaAx Cl [dF cF].
    VivCoefficients viv;
    viv.lift_coefficient = coefficient(row, 11);
    if (row.size() == 13) {
      viv.frequency_range = coefficient(row, 12);
      viv.frequency_centre = coefficient(row, 13);
    }
    type.viv = viv;
  }
  type.column_order = viv_columns ? HydroColumnOrder::kMoorDyn
                      : row.size() == 10 ? state.line_type_order
                                         : HydroColumnOrder::kCableDyn;
  if (type.column_order == HydroColumnOrder::kMoorDyn) {
    type.cd_normal = c1;  // Cd Ca CdAx CaAx
    type.ca_normal = c2;
    type.cd_tangential = c3;
    type.ca_tangential = c4;
  } else {
    type.cd_normal = c1;  // Cd_n Cd_t Ca_n Ca_t
    type.cd_tangential = c2;
    type.ca_normal = c3;
    type.ca_tangential = c4;
  }
  if (row.ok()) state.deck.line_types.push_back(std::move(type));
}

void read_point(ParseState& state, RowReader& row) {
  if (!row.check_plain_tokens()) return;
  if (!row.require_columns({5, 9}, "POINTS row needs 5 cols (ID Type X Y Z) or 9 cols "
                                    "(ID Type X Y Z Mass Vol CdA Ca)"))
    return;
  Point point;
  point.line = row.line();
  point.id = row.integer(1);
  const std::string type = row.text(2);
  if (row.ok() && !parse_point_type(type, point))
    row.fail("POINTS type \"" + type + "\" is not supported (Fixed, Coupled, Vessel, Connect, Free, "
             "Body<N>, Rod<N>A, Rod<N>B, Turbine<J>, T<J>; MoorDyn's Anchor, Fix, Fairlead, Ves, Cpld, "
             "Point, Con)");
  point.position = {row.real(3), row.real(4), row.real(5)};
  point.short_form = row.size() == 5;
  if (!point.short_form) {
    point.mass = row.real(6);
    point.volume = row.real(7);
    point.cda = row.real(8);
    point.ca = row.real(9);
  }
  if (row.ok()) state.deck.points.push_back(std::move(point));
}

void read_line(ParseState& state, RowReader& row) {
  if (!row.check_plain_tokens()) return;
  if (!row.require_columns({3, 4, 7},
                           "LINES row needs 3 cols (ID NodeA NodeB), 4 cols (ID NodeA NodeB Outputs), "
                           "or the stock 7 cols (ID LineType AttachA AttachB UnstrLen NumSegs Outputs)"))
    return;
  Line line;
  line.line = row.line();
  line.id = row.integer(1);
  if (row.size() == 7) {
    line.form = LineRowForm::kMoorDyn;
    LineSection section;
    section.type_name = row.text(2);
    read_line_end(row, 3, line.end_a);
    read_line_end(row, 4, line.end_b);
    section.length = row.real(5);
    section.num_segs = row.integer(6);
    section.implicit = true;
    section.line = row.line();
    read_outputs(row, 7, line.outputs);
    line.sections.push_back(std::move(section));
  } else {
    line.form = row.size() == 3 ? LineRowForm::kThreeColumns : LineRowForm::kFourColumns;
    read_line_end(row, 2, line.end_a);
    read_line_end(row, 3, line.end_b);
    if (row.size() == 4) read_outputs(row, 4, line.outputs);
  }
  if (row.ok()) state.deck.lines.push_back(std::move(line));
}

void read_section(ParseState& state, RowReader& row) {
  if (!row.check_plain_tokens()) return;
  if (!row.require_columns({4}, "SECTIONS row needs 4 cols (LineID LineType Length NumSegs)")) return;
  SectionRow section;
  section.line_id = row.integer(1);
  section.section.type_name = row.text(2);
  section.section.length = row.real(3);
  section.section.num_segs = row.integer(4);
  section.section.line = row.line();
  if (row.ok()) state.section_rows.push_back(std::move(section));
}

void read_syrope_ic(ParseState& state, RowReader& row) {
  if (row.size() < 3) {
    row.fail("SYROPE IC row needs the line ids, Tmax0 and Tmean0 (Line(s) Tmax0 Tmean0)");
    return;
  }
  if (!state.lines_section_seen) {
    row.fail("SYROPE IC must come after the LINES section that defines its lines");
    return;
  }
  std::string list;
  for (int column = 1; column <= row.size() - 2; ++column) {
    if (row.token(column).quoted) {
      row.fail("SYROPE IC line ids must be unquoted");
      return;
    }
    list += (column > 1 ? " " : "") + row.token(column).text;
  }
  SyropeIc ic;
  ic.line = row.line();
  ic.line_ids = comma_id_list(row, list, "SYROPE IC line list");
  ic.t_max0 = row.real(row.size() - 1);
  ic.t_mean0 = row.real(row.size());
  if (row.ok()) state.deck.syrope_ic.push_back(std::move(ic));
}

void read_end_connection(ParseState& state, RowReader& row) {
  if (!row.check_plain_tokens()) return;
  if (!row.require_columns({6, 10, 11},
                           "END CONNECTIONS row needs 6 columns (LineID End Stiffness EzX EzY EzZ), or "
                           "10 or 11 with the torsion columns (TorsStiffness NxX NxY NxZ [Pretwist])"))
    return;
  EndConnection connection;
  connection.line = row.line();
  connection.line_id = row.integer(1);
  const std::string end = row.text(2);
  connection.end_as_written = end;
  if (iequals(end, "A") || iequals(end, "EndA") || iequals(end, "End_A")) {
    connection.end = LineEndSide::kA;
  } else if (iequals(end, "B") || iequals(end, "EndB") || iequals(end, "End_B")) {
    connection.end = LineEndSide::kB;
  } else if (row.ok()) {
    row.fail("END CONNECTIONS End \"" + end + "\" must be A, EndA, End_A, B, EndB or End_B");
  }
  const std::string stiffness = row.text(3);
  connection.bending.as_written = stiffness;
  if (iequals(stiffness, "Pinned") || iequals(stiffness, "Free") || iequals(stiffness, "Zero")) {
    connection.bending.kind = BendingRestraint::Kind::kPinned;
  } else if (iequals(stiffness, "Rigid") || iequals(stiffness, "Infinity") || iequals(stiffness, "Inf")) {
    connection.bending.kind = BendingRestraint::Kind::kRigid;
  } else if (row.ok()) {
    const RealResult value = parse_real(stiffness);
    if (value.status == NumberStatus::kNotANumber)
      row.fail("END CONNECTIONS Stiffness \"" + stiffness +
               "\" must be a number >= 0, Pinned, Free, Zero, Rigid, Infinity or Inf");
    else if (value.status != NumberStatus::kOk)
      row.fail("column 3 " + describe_number_failure(value.status, stiffness));
    connection.bending.kind = value.value == 0.0 ? BendingRestraint::Kind::kPinned
                                                 : BendingRestraint::Kind::kSpring;
    connection.bending.stiffness = value.value;
  }
  connection.direction_as_written = {row.real(4), row.real(5), row.real(6)};
  connection.direction = normalised(connection.direction_as_written);
  if (row.size() >= 10) {
    TorsionRestraint torsion;
    const std::string text = row.text(7);
    torsion.as_written = text;
    if (iequals(text, "Free")) {
      torsion.kind = TorsionRestraint::Kind::kFree;
    } else if (iequals(text, "Rigid")) {
      torsion.kind = TorsionRestraint::Kind::kRigid;
    } else if (row.ok()) {
      const RealResult value = parse_real(text);
      if (value.status != NumberStatus::kOk || value.value < 0.0)
        row.fail("END CONNECTIONS torsional stiffness \"" + text +
                 "\" must be finite and non-negative, Free, or Rigid");
      torsion.kind = value.value == 0.0 ? TorsionRestraint::Kind::kFree : TorsionRestraint::Kind::kSpring;
      torsion.stiffness = value.value;
    }
    torsion.normal_as_written = {row.real(8), row.real(9), row.real(10)};
    torsion.normal = normalised(torsion.normal_as_written);
    if (row.size() == 11) torsion.pretwist_deg = row.real(11);
    connection.torsion = torsion;
  }
  if (row.ok()) state.deck.end_connections.push_back(std::move(connection));
}

void read_equivalent_buoyancy(ParseState& state, RowReader& row) {
  if (!row.check_plain_tokens()) return;
  if (!row.require_columns({3}, "EQUIVALENT BUOYANCY row needs 3 cols (LineType Diam SubmergedWeightNpm)"))
    return;
  EquivalentBuoyancy buoyancy;
  buoyancy.line = row.line();
  buoyancy.type_name = row.text(1);
  buoyancy.diameter = row.real(2);
  buoyancy.submerged_weight = row.real(3);
  if (row.ok()) state.deck.equivalent_buoyancy.push_back(std::move(buoyancy));
}

void read_attachment(ParseState& state, RowReader& row) {
  if (!row.check_plain_tokens()) return;
  if (!row.require_columns({6, 7}, "ATTACHMENTS row needs 6 cols (LineID ArcLength Mass Volume CdA Ca) "
                                    "or 7 with CdAx"))
    return;
  Attachment attachment;
  attachment.line = row.line();
  attachment.line_id = row.integer(1);
  const Token& arc = row.token(2);
  attachment.arc_as_written = arc.text;
  if (row.ok() && arc.quoted) row.fail("column 2 value \"" + arc.text + "\" must be an unquoted number");
  if (row.ok()) {
    std::vector<std::string> parts;
    std::size_t start = 0;
    while (true) {
      const std::size_t colon = arc.text.find(':', start);
      parts.push_back(arc.text.substr(start, colon == std::string::npos ? std::string::npos : colon - start));
      if (colon == std::string::npos) break;
      start = colon + 1;
    }
    if (parts.size() != 1 && parts.size() != 3) {
      row.fail("ATTACHMENTS ArcLength \"" + arc.text + "\" must be one arc length or first:pitch:last");
    } else {
      double values[3] = {0.0, 0.0, 0.0};
      for (std::size_t i = 0; i < parts.size() && row.ok(); ++i) {
        const RealResult value = parse_real(parts[i]);
        if (value.status != NumberStatus::kOk)
          row.fail("column 2 " + describe_number_failure(value.status, parts[i]));
        values[i] = value.value;
      }
      attachment.first = values[0];
      attachment.pitch = parts.size() == 3 ? values[1] : 0.0;
      attachment.last = parts.size() == 3 ? values[2] : values[0];
      attachment.count = 1;
      if (parts.size() == 3) {
        // Validation rejects a non-positive pitch, first > last and an over-long series (-1).
        const double steps = attachment.pitch > 0.0 ? (attachment.last - attachment.first) / attachment.pitch : -1.0;
        attachment.count = steps < 0.0 ? 0 : (steps > 1.0e6 ? -1 : static_cast<int>(std::floor(steps + 1e-9)) + 1);
      }
    }
  }
  attachment.mass = row.real(3);
  attachment.volume = row.real(4);
  attachment.cda = row.real(5);
  attachment.ca = row.real(6);
  if (row.size() == 7) attachment.cdax = row.real(7);
  if (row.ok()) state.deck.attachments.push_back(std::move(attachment));
}

void read_failure(ParseState& state, RowReader& row) {
  if (row.size() < 5) {
    row.fail("FAILURE row needs 5 cols (FailID Point Line(s) FailTime FailTen)");
    return;
  }
  if (row.size() > 5) {
    row.fail("FAILURE row has trailing content (write the line list comma-separated without spaces, as 1,2)");
    return;
  }
  Failure failure;
  failure.line = row.line();
  failure.id = row.integer(1);
  const Token& point = row.token(2);
  failure.point_as_written = point.text;
  if (row.ok()) {
    const IntegerResult id = parse_integer(point.text);
    const int p_id = prefixed_number(point.text, "P");
    if (!point.quoted && id.status == NumberStatus::kOk && id.value >= 1) {
      failure.point_id = id.value;
    } else if (!point.quoted && p_id >= 1) {
      failure.point_id = p_id;
    } else if (!point.quoted && (prefixed_number(point.text, "R", "A") >= 1 ||
                                 prefixed_number(point.text, "R", "B") >= 1 ||
                                 prefixed_number(point.text, "Rod", "A") >= 1 ||
                                 prefixed_number(point.text, "Rod", "B") >= 1)) {
      row.fail("FAILURE at a rod end (R<n>A/R<n>B) is not supported (\"" + point.text + "\")");
    } else {
      row.fail("FAILURE Point \"" + point.text + "\" must be P<n> or a point id");
    }
  }
  if (row.ok() && row.token(3).quoted) row.fail("FAILURE line ids must be unquoted");
  if (row.ok()) failure.line_ids = comma_id_list(row, row.token(3).text, "FAILURE line list");
  failure.fail_time = row.real(4);
  failure.fail_tension = row.real(5);
  if (row.ok()) state.deck.failures.push_back(std::move(failure));
}

void read_control(ParseState& state, RowReader& row) {
  if (row.size() < 2) {
    row.fail("CONTROL row needs 2 cols (ChannelID Line(s))");
    return;
  }
  if (row.size() > 2) {
    row.fail("CONTROL row has trailing content (write the line list comma-separated without spaces, as 1,2)");
    return;
  }
  Control control;
  control.line = row.line();
  control.channel = row.integer(1);
  if (row.ok() && row.token(2).quoted) row.fail("CONTROL line ids must be unquoted");
  if (row.ok()) control.line_ids = comma_id_list(row, row.token(2).text, "CONTROL line list");
  if (row.ok()) state.deck.controls.push_back(std::move(control));
}

}  // namespace cabledyn::deck::detail
