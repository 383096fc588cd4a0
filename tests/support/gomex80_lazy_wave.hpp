// The Gulf of Mexico 80 m lazy-wave power cable of Lozon et al. (2025), as the original
// CableDyn's deck examples/lozon_gomex80_power_cable.dat states it (copied here as numbers):
// two line types (bare 0.160 m, buoy 0.290 m; EA 4.69e8 N, EI 1.99e4 N m^2, Cd_n 1.2, Cd_t 0.1,
// Ca_n 1.0), three sections of 68.114 / 50 / 52.101 m, End A at (5, 0, -14), End B on the 80 m
// seabed at (125, 0, -80). The deck's mesh is 448 / 320 / 256 elements.
#pragma once

#include <Eigen/Core>

#include "cabledyn_core/env/environment.hpp"
#include "cabledyn_core/line/hermite_line.hpp"

namespace cabledyn::test {

inline const Eigen::Vector3d kGomex80HangOff{5.0, 0.0, -14.0};
inline const Eigen::Vector3d kGomex80Anchor{125.0, 0.0, -80.0};

inline line::HermiteSection gomex80_section(const char* name, double diameter, double mass, double length,
                                            int segments) {
  line::HermiteSection s;
  s.type.name = name;
  s.type.diameter = diameter;
  s.type.mass_per_length = mass;
  s.type.axial_stiffness = 4.69e8;
  s.type.axial_damping = 0.0;
  s.type.cd_normal = 1.2;
  s.type.cd_tangential = 0.1;
  s.type.ca_normal = 1.0;
  s.bending_stiffness = 1.99e4;
  s.length = length;
  s.segments = segments;
  return s;
}

/// The cable meshed into bare_a / buoy / bare_b elements (the deck: 448 / 320 / 256), in 80 m of
/// water with the default seabed (kBot 1e5, cBot 1e4), rhoW 1025, g 9.80665.
inline line::HermiteLine gomex80_lazy_wave(int bare_a = 448, int buoy = 320, int bare_b = 256) {
  env::Environment environment;
  environment.water_depth = 80.0;
  return line::HermiteLine("line 1",
                           {gomex80_section("bare", 0.160, 36.70, 68.114, bare_a),
                            gomex80_section("buoy", 0.290, 59.53, 50.000, buoy),
                            gomex80_section("bare", 0.160, 36.70, 52.101, bare_b)},
                           environment);
}

}  // namespace cabledyn::test
