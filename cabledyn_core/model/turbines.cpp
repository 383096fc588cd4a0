#include "cabledyn_core/model/turbines.hpp"

#include <algorithm>
#include <map>
#include <memory>
#include <string>

#include <Eigen/Geometry>

#include "cabledyn_core/base/errors.hpp"
#include "cabledyn_core/math/euler_angles.hpp"
#include "cabledyn_core/object/vessel_record.hpp"

namespace cabledyn::model {
namespace {

Eigen::Vector3d vec(const std::array<double, 3>& v) { return {v[0], v[1], v[2]}; }

}  // namespace

object::RigidMotion turbine_initial_pose(const deck::Turbine& turbine) {
  const std::array<double, 6>& init = turbine.platform_init;
  object::RigidMotion pose;
  pose.position = Eigen::Vector3d(turbine.position[0], turbine.position[1], turbine.position[2]) +
                  Eigen::Vector3d(init[0], init[1], init[2]);
  pose.rotation = math::vessel_rotation(math::vessel_angles_from_degrees(init[3], init[4], init[5]));
  return pose;
}

std::vector<BodySpec> turbine_bodies(const deck::Deck& deck, const std::vector<deck::TurbineMotionRow>& rows) {
  // A turbine's rows as a vessel record about the origin: the record's displacement is then
  // the global reference position x, and its pose r + R p the carried point's.
  std::map<int, std::vector<object::VesselRecordRow>> records;
  for (const deck::TurbineMotionRow& row : rows) {
    object::VesselRecordRow out;
    out.time = row.time;
    out.displacement = vec(row.position);
    const Eigen::Quaterniond q(row.quaternion[0], row.quaternion[1], row.quaternion[2], row.quaternion[3]);
    out.rotation = q.normalized().toRotationMatrix();
    out.velocity = vec(row.velocity);
    out.omega = vec(row.omega);
    out.acceleration = vec(row.acceleration);
    out.alpha = vec(row.alpha);
    out.line = row.line;
    records[row.turbine].push_back(out);
  }
  for (auto& [id, series] : records)
    std::sort(series.begin(), series.end(),
              [](const object::VesselRecordRow& a, const object::VesselRecordRow& b) { return a.time < b.time; });

  std::vector<BodySpec> bodies;
  for (const deck::Turbine& turbine : deck.turbines) {
    BodySpec body;
    body.id = turbine_body_id(turbine.id);
    body.deck_line = turbine.line;
    if (rows.empty()) {
      const object::RigidMotion pose = turbine_initial_pose(turbine);
      body.motion = std::make_shared<object::HeldPose>(pose.position, pose.rotation);
    } else {
      const auto found = records.find(turbine.id);
      if (found == records.end())
        throw InputError("motionFile", "turbine " + std::to_string(turbine.id), "has no rows");
      body.motion = std::make_shared<object::VesselRecord>(found->second, Eigen::Vector3d::Zero(),
                                                           "motionFile turbine " + std::to_string(turbine.id));
    }
    bodies.push_back(std::move(body));
  }
  return bodies;
}

}  // namespace cabledyn::model
