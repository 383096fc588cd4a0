// The coupled-load derivatives of one EI = 0 line as the C ABI defines them
// (CableDyn_CalcOutputDerivatives, docs/capi.md): the instantaneous response of the end
// loads to the end motion, with the interior positions and velocities held and the interior
// accelerations eliminated through the consistent mass (added mass included):
//   dL/dq = -(K_cc - M_cf M_ff^-1 K_fc),  dL/dv = -(C_cc - M_cf M_ff^-1 C_fc),
//   dL/da = -(M_cc - M_cf M_ff^-1 M_fc),
// with K = dR/dq, C = dR/dv and M the mass of the residual R = M a + f_int - f_ext.
// They are the exact derivatives of "set the end motion, re-solve the interior accelerations,
// read the end reactions" (UpdateStates then CalcOutput), which is how they are verified.
// (dynamics::TensionLineStepper::end_loads_with_derivatives condenses the interior
// quasi-statically instead: the zero-frequency stiffness of a re-equilibrated line.)
#pragma once

#include "cabledyn_core/dynamics/tension_line_stepper.hpp"
#include "cabledyn_core/env/fluid_field.hpp"
#include "cabledyn_core/line/tension_line.hpp"

namespace cabledyn::model {

/// End loads [A; B] (N, the force of the line on what holds its ends) and their derivatives
/// at state (whose interior accelerations should satisfy the equations of motion) and time t.
/// fluid may be null (still water). Throws ConvergenceError naming the line if its interior
/// mass matrix cannot be factorised. Allocates (not a step operation).
dynamics::EndLoads mass_condensed_end_loads(const line::TensionLine& line,
                                            const dynamics::TensionLineState& state,
                                            const env::FluidField* fluid, double t);

}  // namespace cabledyn::model
