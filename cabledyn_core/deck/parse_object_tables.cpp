// Readers of the object tables: BODIES, EXTERNAL LOADS, TURBINES, ROD TYPES and RODS.
#include "cabledyn_core/deck/numbers.hpp"
#include "cabledyn_core/deck/parse_state.hpp"

namespace cabledyn::deck::detail {
namespace {

bool all_equal(const std::vector<double>& values, std::size_t count) {
  for (std::size_t i = 1; i < count; ++i)
    if (values[i] != values[0]) return false;
  return true;
}

// The MoorDyn v2 BODIES row: ID Attachment X0 Y0 Z0 r0 p0 y0 Mass CG* I* Volume CdA* Ca*.
void read_moordyn_body(RowReader& row, Body& body) {
  body.form = BodyRowForm::kMoorDyn;
  const std::string& type = body.type_as_written;
  if (iequals(type, "Free")) {
    body.kind = BodyKind::kRigid6;
  } else if (iequals(type, "Coupled") || iequals(type, "Vessel")) {
    body.kind = BodyKind::kCoupled;
  } else if (iequals(type, "CoupledPinned")) {
    body.kind = BodyKind::kCoupledPinned;
  } else if (iequals(type, "Fixed") || iequals(type, "Anchor") || iequals(type, "Fix")) {
    body.kind = BodyKind::kFixed;
  } else {
    row.fail("BODIES attachment \"" + type + "\" is not supported in a MoorDyn v2 row (Free, Fixed, Coupled, "
             "Vessel, CoupledPinned)");
  }
  body.position = {row.real(3), row.real(4), row.real(5)};
  body.attitude_deg = {row.real(6), row.real(7), row.real(8)};
  body.mass = row.real(9);
  const std::vector<double> cg = row.bar_list(10, 3);
  if (row.ok() && cg.size() == 2) row.fail("BODIES CG \"" + row.token(10).text + "\" must be z or x|y|z");
  if (row.ok()) body.center_of_gravity = cg.size() == 1 ? Vec3{0.0, 0.0, cg[0]} : Vec3{cg[0], cg[1], cg[2]};
  const std::vector<double> inertia = row.bar_list(11, 3);
  if (row.ok() && inertia.size() == 2)
    row.fail("BODIES I \"" + row.token(11).text + "\" must be one value or Ixx|Iyy|Izz");
  if (row.ok())
    body.inertia = inertia.size() == 1 ? Vec3{inertia[0], inertia[0], inertia[0]}
                                       : Vec3{inertia[0], inertia[1], inertia[2]};
  body.has_inertia = true;
  body.volume = row.real(12);
  const std::vector<double> cda = row.bar_list(13, 6);
  if (row.ok()) {
    const std::string& text = row.token(13).text;
    if (cda.size() == 4 || cda.size() == 5)
      row.fail("BODIES CdA \"" + text + "\" must be one value, CdA|CdA_rot, or 3 or 6 entries");
    else if (cda.size() == 2 && cda[1] != 0.0)
      row.fail("BODIES CdA \"" + text + "\" has a non-zero rotational drag area, which is not supported");
    else if (cda.size() >= 3 && !all_equal(cda, 3))
      row.fail("BODIES CdA \"" + text + "\" is anisotropic, which is not supported (the body drag is isotropic)");
    else if (cda.size() == 6 && (cda[3] != 0.0 || cda[4] != 0.0 || cda[5] != 0.0))
      row.fail("BODIES CdA \"" + text + "\" has a non-zero rotational drag area, which is not supported");
    if (row.ok()) body.cda = cda[0];
  }
  const std::vector<double> ca = row.bar_list(14, 3);
  if (row.ok()) {
    const std::string& text = row.token(14).text;
    if (ca.size() == 2)
      row.fail("BODIES Ca \"" + text + "\" must be one value or 3 entries");
    else if (ca.size() == 3 && !all_equal(ca, 3))
      row.fail("BODIES Ca \"" + text + "\" is anisotropic, which is not supported (the body added mass is isotropic)");
    if (row.ok()) body.ca = ca[0];
  }
}

// The CableDyn BODIES row: ID Type X Y Z Roll Pitch Yaw Mass Vol C33 C44 C55 CdA Ca [Ixx Iyy Izz].
void read_cabledyn_body(RowReader& row, Body& body) {
  body.form = BodyRowForm::kCableDyn;
  const std::string& type = body.type_as_written;
  if (iequals(type, "Point3")) {
    body.kind = BodyKind::kPoint3;
  } else if (iequals(type, "Rigid6")) {
    body.kind = BodyKind::kRigid6;
  } else if (iequals(type, "Coupled") || iequals(type, "Vessel")) {
    body.kind = BodyKind::kCoupled;
  } else if (iequals(type, "CoupledPinned")) {
    body.kind = BodyKind::kCoupledPinned;
  } else if (iequals(type, "Fixed") || iequals(type, "Anchor") || iequals(type, "Fix")) {
    body.kind = BodyKind::kFixed;
  } else {
    row.fail("BODIES type \"" + type + "\" is not supported (Point3, Rigid6, Coupled, Vessel, CoupledPinned, Fixed)");
  }
  body.position = {row.real(3), row.real(4), row.real(5)};
  body.attitude_deg = {row.real(6), row.real(7), row.real(8)};
  body.mass = row.real(9);
  body.volume = row.real(10);
  body.c33 = row.real(11);
  body.c44 = row.real(12);
  body.c55 = row.real(13);
  body.cda = row.real(14);
  body.ca = row.real(15);
  if (row.size() == 18) {
    body.inertia = {row.real(16), row.real(17), row.real(18)};
    body.has_inertia = true;
  }
}

// A one-entry or three-entry per-axis value (EXTERNAL LOADS Blin, Bquad).
Vec3 per_axis(RowReader& row, int column, const char* name) {
  const std::vector<double> values = row.bar_list(column, 3);
  if (!row.ok()) return {0.0, 0.0, 0.0};
  if (values.size() == 2) {
    row.fail(std::string("EXTERNAL LOADS ") + name + " \"" + row.token(column).text +
             "\" must be one value or three (x|y|z)");
    return {0.0, 0.0, 0.0};
  }
  return values.size() == 1 ? Vec3{values[0], values[0], values[0]} : Vec3{values[0], values[1], values[2]};
}

bool parse_rod_kind(const std::string& text, Rod& rod) {
  rod.kind_as_written = text;
  const auto is = [&text](std::initializer_list<const char*> names) {
    for (const char* name : names)
      if (iequals(text, name)) return true;
    return false;
  };
  if (is({"Free", "Point", "Con"})) rod.kind = RodKind::kFree;
  else if (is({"Fixed", "Anchor", "Fix"})) rod.kind = RodKind::kFixed;
  else if (is({"Pinned", "Pin"})) rod.kind = RodKind::kPinned;
  else if (is({"Coupled", "Cpld", "Vessel", "Ves"})) rod.kind = RodKind::kCoupled;
  else if (const int body = prefixed_number(text, "Body"); body >= 1) {
    rod.kind = RodKind::kBody;
    rod.body_id = body;
  } else if (const int pinned = prefixed_number(text, "Body", "Pinned"); pinned >= 1) {
    rod.kind = RodKind::kBodyPinned;
    rod.body_id = pinned;
  } else if (const int pin = prefixed_number(text, "Body", "Pin"); pin >= 1) {
    rod.kind = RodKind::kBodyPinned;
    rod.body_id = pin;
  } else {
    return false;
  }
  return true;
}

}  // namespace

void read_body(ParseState& state, RowReader& row) {
  if (!row.check_plain_tokens()) return;
  if (!row.require_columns({14, 15, 18},
                           "BODIES row needs 15 cols (ID Type X Y Z Roll Pitch Yaw Mass Vol C33 C44 C55 "
                           "CdA Ca) plus optional Ixx Iyy Izz, or the 14 cols of a MoorDyn v2 row (ID "
                           "Attachment X0 Y0 Z0 r0 p0 y0 Mass CG I Volume CdA Ca)"))
    return;
  Body body;
  body.line = row.line();
  body.id = row.integer(1);
  body.type_as_written = row.text(2);
  if (!row.ok()) return;
  if (row.size() == 14) read_moordyn_body(row, body);
  else read_cabledyn_body(row, body);
  if (row.ok()) state.deck.bodies.push_back(std::move(body));
}

void read_external_load(ParseState& state, RowReader& row) {
  if (!row.check_plain_tokens()) return;
  if (!row.require_columns({6}, "EXTERNAL LOADS row needs 6 cols (ID Object Fext Blin Bquad CSys, "
                                 "or ID Object CSys Fext Blin Bquad)"))
    return;
  ExternalLoad load;
  load.line = row.line();
  load.id = row.integer(1);
  load.object_as_written = row.text(2);
  if (!row.ok()) return;
  if (const int body = prefixed_number(load.object_as_written, "Body"); body >= 1) {
    load.body_id = body;
  } else if (prefixed_number(load.object_as_written, "Rod") >= 1 ||
             prefixed_number(load.object_as_written, "Point") >= 1 ||
             prefixed_number(load.object_as_written, "P") >= 1 ||
             prefixed_number(load.object_as_written, "R") >= 1) {
    row.fail("EXTERNAL LOADS on rod and point objects are not supported (\"" + load.object_as_written +
             "\"); they apply to Rigid6 bodies only");
    return;
  } else {
    row.fail("EXTERNAL LOADS Object \"" + load.object_as_written + "\" must be Body<N>");
    return;
  }
  const std::string third = row.token(3).text;
  load.csys_third = iequals(third, "G") || iequals(third, "L") || third == "-";
  const int csys = load.csys_third ? 3 : 6;
  const int fext = load.csys_third ? 4 : 3;
  const std::string frame = row.text(csys);
  if (iequals(frame, "G") || frame == "-") load.frame = ExternalLoad::Frame::kGlobal;
  else if (iequals(frame, "L")) load.frame = ExternalLoad::Frame::kLocal;
  else if (row.ok()) row.fail("EXTERNAL LOADS CSys \"" + frame + "\" must be G, L or -");
  const std::vector<double> force = row.bar_list(fext, 3);
  if (row.ok()) {
    if (force.size() == 3) load.force = {force[0], force[1], force[2]};
    else if (force.size() != 1 || force[0] != 0.0)
      row.fail("EXTERNAL LOADS Fext \"" + row.token(fext).text + "\" must be 0 or f1|f2|f3");
  }
  load.linear_damping = per_axis(row, fext + 1, "Blin");
  load.quadratic_damping = per_axis(row, fext + 2, "Bquad");
  if (row.ok()) state.deck.external_loads.push_back(std::move(load));
}

void read_turbine(ParseState& state, RowReader& row) {
  if (!row.check_plain_tokens()) return;
  if (!row.require_columns({4, 10}, "TURBINES row needs 4 cols (J X0 Y0 Z0) or 10 with PtfmSurge PtfmSway "
                                     "PtfmHeave PtfmRoll PtfmPitch PtfmYaw"))
    return;
  Turbine turbine;
  turbine.line = row.line();
  turbine.id = row.integer(1);
  turbine.position = {row.real(2), row.real(3), row.real(4)};
  if (row.size() == 10) {
    for (int k = 0; k < 6; ++k) turbine.platform_init[static_cast<std::size_t>(k)] = row.real(5 + k);
    turbine.has_platform_init = true;
  }
  if (row.ok()) state.deck.turbines.push_back(std::move(turbine));
}

void read_rod_type_header(ParseState& state, RowReader& row) {
  if (state.rod_type_data_seen) return;
  for (int column = 6; column <= 7 && column <= row.size(); ++column) {
    const std::string upper = to_upper(row.token(column).text);
    if (upper.find("CDAX") != std::string::npos || upper.find("CAAX") != std::string::npos) {
      row.fail("ROD TYPES columns 6-7 are the MoorDyn CdEnd CaEnd, but this header names \"" +
               row.token(column).text + "\" there (the column order of earlier CableDyn decks): move "
               "the axial coefficients to columns 8-9 (CdAx CaAx) and set CdEnd CaEnd (0 keeps the "
               "earlier model)");
      return;
    }
  }
}

void read_rod_type(ParseState& state, RowReader& row) {
  state.rod_type_data_seen = true;
  if (!row.check_plain_tokens()) return;
  if (!row.require_columns({7, 9}, "ROD TYPES row needs 7 cols (Name Diam Mass Cd Ca CdEnd CaEnd) or 9 "
                                    "with CdAx CaAx"))
    return;
  RodType type;
  type.line = row.line();
  type.name = row.text(1);
  type.diameter = row.real(2);
  type.mass_per_length = row.real(3);
  type.cd = row.real(4);
  type.ca = row.real(5);
  type.cd_end = row.real(6);
  type.ca_end = row.real(7);
  if (row.size() == 9) {
    type.cd_axial = row.real(8);
    type.ca_axial = row.real(9);
    type.has_axial_columns = true;
  }
  if (row.ok()) state.deck.rod_types.push_back(std::move(type));
}

void read_rod(ParseState& state, RowReader& row) {
  if (!row.check_plain_tokens()) return;
  if (!row.require_columns({10, 11}, "RODS row needs 10 cols (ID RodType Type XA YA ZA XB YB ZB NumSegs) "
                                      "or 11 with Outputs"))
    return;
  Rod rod;
  rod.line = row.line();
  rod.id = row.integer(1);
  rod.type_name = row.text(2);
  const std::string kind = row.text(3);
  if (row.ok() && (iequals(kind, "CoupledPinned") || iequals(kind, "VesselPinned")))
    row.fail("RODS type \"" + kind + "\" is not supported (CoupledPinned and VesselPinned rods are "
             "rejected by name)");
  else if (row.ok() && !parse_rod_kind(kind, rod))
    row.fail("RODS type \"" + kind + "\" is not supported (Free, Fixed, Pinned, Coupled, Vessel, Body<N>, "
             "Body<N>Pinned, or the MoorDyn aliases Anchor, Fix, Pin, Point, Con, Ves, Cpld, Body<N>Pin)");
  rod.end_a = {row.real(4), row.real(5), row.real(6)};
  rod.end_b = {row.real(7), row.real(8), row.real(9)};
  rod.num_segs = row.integer(10);
  if (row.size() == 11) {
    const std::string outputs = row.text(11);
    rod.outputs_as_written = outputs;
    if (iequals(outputs, "p")) rod.output_positions = true;
    else if (outputs != "-" && row.ok()) row.fail("RODS Outputs \"" + outputs + "\" must be - or p");
  }
  if (row.ok()) state.deck.rods.push_back(std::move(rod));
}

}  // namespace cabledyn::deck::detail
