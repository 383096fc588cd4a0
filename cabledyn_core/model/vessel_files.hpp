// Readers of the standalone vessel's files (docs/bodies_vessels.md), under the deck's
// auxiliary-record rules: comments, blank lines, whitespace columns, Fortran reals.
//  * vesselMotion: one row per time, `time x y z roll pitch yaw vx vy vz wx wy wz ax ay az alx
//    aly alz` (19 numbers; angles deg, rates rad/s, rad/s^2) or the same with a unit
//    quaternion `q0 q1 q2 q3` (scalar first, |q| within 1e-6 of 1) in place of the angles (20).
//    x y z is the displacement of the reference point from vesselRef.
//  * vesselRAO: blocks `HEADING <deg>` then rows `period surgeA surgeP swayA swayP heaveA heaveP
//    rollA rollP pitchA pitchP yawA yawP` (s; m/m, deg/m; phase lags deg).
// Errors name the file and line: DeckError "<label> <path> line N: <message> [row: ...]".
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include "cabledyn_core/object/vessel_rao.hpp"
#include "cabledyn_core/object/vessel_record.hpp"

namespace cabledyn::model {

std::vector<object::VesselRecordRow> read_vessel_motion_file(const std::string& path);
std::vector<object::VesselRecordRow> parse_vessel_motion_text(std::string_view text, const std::string& path);

object::RaoTable read_vessel_rao_file(const std::string& path);
object::RaoTable parse_vessel_rao_text(std::string_view text, const std::string& path);

}  // namespace cabledyn::model
