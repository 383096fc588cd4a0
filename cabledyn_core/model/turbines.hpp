// TURBINES of a standalone farm deck (docs/bodies_vessels.md, "Turbines"; docs/deck_format.md,
// "TURBINES"): each turbine J is a prescribed rigid body whose Turbine<J> points ride on it at
// their turbine-local offsets. Without a motionFile it holds the pose its PtfmInit gives, the
// MoorDyn-F initial-displacement transform
//   r = (X0, Y0, Z0) + (PtfmSurge, PtfmSway, PtfmHeave),  R = Rz(yaw) Ry(pitch) Rx(roll)
// (angles in degrees; R maps turbine axes to global axes, the OrcaFlex vessel convention of
// math::vessel_rotation), so a point at local p sits at r + R p. With a motionFile its rows
// (deck/motion_file, TurbineMotionRow) drive it: r = x, R = R(q), with the rows' rates, and
// between rows the quintic interpolant of object::VesselRecord.
#pragma once

#include <vector>

#include "cabledyn_core/deck/deck.hpp"
#include "cabledyn_core/deck/motion_file.hpp"
#include "cabledyn_core/model/model_spec.hpp"

namespace cabledyn::model {

/// The BodySpec id of turbine J: -J, apart from every BODIES id (>= 1), so a turbine has no
/// Body<N> OUTPUTS channels and never meets a deck body.
constexpr int turbine_body_id(int turbine) noexcept { return -turbine; }

/// The pose PtfmInit gives a turbine (formulas above), at rest.
object::RigidMotion turbine_initial_pose(const deck::Turbine& turbine);

/// One prescribed body per TURBINES row, in row order: held at its initial pose when `rows`
/// is empty, else driven by the turbine's rows (every turbine must have rows then).
/// @throws InputError naming "motionFile turbine J" and the file line for rows the record
///         refuses (a pitch of +-90 deg, where the interpolant's Euler rates are undefined).
std::vector<BodySpec> turbine_bodies(const deck::Deck& deck, const std::vector<deck::TurbineMotionRow>& rows);

}  // namespace cabledyn::model
