// Stepping and output entry points of the C ABI: UpdateStates, UpdatePointFluidFields, Step,
// CalcOutput, CalcOutputDerivatives and GetCoupledMotion (docs/capi.md "Stepping").
#include <algorithm>
#include <climits>
#include <cmath>
#include <string>

#include "cabledyn_core/model/coupled_derivatives.hpp"
#include "cabledyn_core/model/model_checkpoint.hpp"
#include "capi_entry.hpp"

namespace {

using cabledyn::InputError;
using cabledyn::capi::Handle;
using cabledyn::capi::Needs;
using cabledyn::capi::Session;

// The three coupled input vectors of a call: present, sized and finite.
void check_motion(const Session& session, const double* q, const double* v, const double* a, int n,
                  const char* function) {
  cabledyn::capi::require_size(n, session.coupled_dof_count(), function, "n_coupled_dof", "CableDyn_NCoupledDOF");
  cabledyn::capi::require_array(q, n, function, "q_coupled");
  cabledyn::capi::require_array(v, n, function, "v_coupled");
  cabledyn::capi::require_array(a, n, function, "a_coupled");
  cabledyn::capi::require_finite_array(q, n, function, "q_coupled");
  cabledyn::capi::require_finite_array(v, n, function, "v_coupled");
  cabledyn::capi::require_finite_array(a, n, function, "a_coupled");
}

// The deck route's loads and Jacobians, line by line, summed into the coupled blocks (n x n
// column-major; the buffers arrive zeroed).
void deck_load_jacobians(const Session& session, double* loads_out, double* dload_dq, double* dload_dv,
                         double* dload_da) {
  cabledyn::model::Model& model = *session.model;
  const long long n = session.coupled_dof_count();
  for (int k = 0; k < static_cast<int>(model.lines().size()); ++k) {
    const cabledyn::dynamics::EndLoads loads = cabledyn::model::mass_condensed_end_loads(
        *model.lines()[k].line, model.committed_state(k), model.dynamic_fluid(), model.time());
    const cabledyn::model::LineSpec& line = model.spec().lines[k];
    const int block[2] = {session.block_of_point[model.point_index(line.end_a_point)],
                          session.block_of_point[model.point_index(line.end_b_point)]};
    for (int r = 0; r < 6; ++r) {
      const int row = 3 * block[r / 3] + r % 3;
      loads_out[row] += loads.force[r];
      for (int c = 0; c < 6; ++c) {
        const long long at = row + (3 * block[c / 3] + c % 3) * n;  // column-major
        dload_dq[at] += loads.d_dq(r, c);
        dload_dv[at] += loads.d_dv(r, c);
        dload_da[at] += loads.d_da(r, c);
      }
    }
  }
}

}  // namespace

extern "C" {

void CableDyn_UpdateStates(void* handle, const double* q_coupled, const double* v_coupled,
                           const double* a_coupled, int n_coupled_dof, int* err_stat) {
  const char* const function = "CableDyn_UpdateStates";
  *err_stat = cabledyn::capi::entry(handle, function, Needs::kModel, [&](Handle& h) {
    check_motion(*h.session, q_coupled, v_coupled, a_coupled, n_coupled_dof, function);
    if (h.session->raw) {
      h.session->raw->update_states(q_coupled, v_coupled, a_coupled);  // atomic
      return CD_C_OK;
    }
    cabledyn::capi::apply_coupled_motion(*h.session, q_coupled, v_coupled, a_coupled);
    return CD_C_OK;
  });
}

void CableDyn_UpdatePointFluidFields(void* handle, const double* fluid_velocity,
                                     const double* fluid_acceleration, const double* waterline_z,
                                     int n_point, double fluid_density, int* err_stat) {
  const char* const function = "CableDyn_UpdatePointFluidFields";
  *err_stat = cabledyn::capi::entry(handle, function, Needs::kModel, [&](Handle& h) {
    Session& session = *h.session;
    session.require_deck(function);  // raw-array handles have no point system
    if (session.aggregate)
      throw InputError(function, "handle",
                       "holds a deck with finite-EI lines (the aggregate route), which runs in still water: "
                       "host point fluid fields are not offered on it");
    cabledyn::capi::require_size(n_point, session.point_count(), function, "n_point", "CableDyn_NPoints");
    std::vector<cabledyn::env::FluidSample> samples = cabledyn::capi::host_fluid_samples(
        fluid_velocity, fluid_acceleration, waterline_z, n_point, function);
    if (!(std::isfinite(fluid_density) && fluid_density >= 0.0))
      throw InputError(function, "fluid_density", "must be finite and >= 0", cabledyn::format_value(fluid_density));
    // The model holds them (the Free/Connect points' hydrodynamics, held over the next steps;
    // the checkpoint carries them), replaced whole: the call is atomic.
    cabledyn::model::Model::HostPointFluid held;
    held.density = fluid_density;
    held.samples = std::move(samples);
    session.model->set_host_point_fluid(std::move(held));
    return CD_C_OK;
  });
}

void CableDyn_Step(void* handle, double dt, const double* q_coupled, const double* v_coupled,
                   const double* a_coupled, int n_coupled_dof, bool* converged, bool* stalled,
                   int* n_iter, int* err_stat) {
  const char* const function = "CableDyn_Step";
  *converged = false;
  *stalled = false;
  *n_iter = 0;
  *err_stat = cabledyn::capi::entry(handle, function, Needs::kModel, [&](Handle& h) {
    Session& session = *h.session;
    if (!(std::isfinite(dt) && dt > 0.0))
      throw InputError(function, "dt", "must be finite and > 0", cabledyn::format_value(dt));
    check_motion(session, q_coupled, v_coupled, a_coupled, n_coupled_dof, function);
    // The aggregate route steps at the deck's dtM only (to 1e-6 relative, the MD_C face's rule).
    if (session.aggregate && !(std::abs(dt - session.dt_m) <= 1e-6 * session.dt_m))
      throw InputError(function, "dt",
                       "must equal the deck's dtM = " + cabledyn::format_value(session.dt_m) +
                           " s on a deck with finite-EI lines (the aggregate route)",
                       cabledyn::format_value(dt));
    if (session.raw) {
      // Commits every line or none (a hard failure throws before anything changes).
      const cabledyn::dynamics::RawStepReport report = session.raw->step(dt, q_coupled, v_coupled, a_coupled);
      *converged = report.converged;
      *stalled = report.stalled;
      *n_iter = report.max_iterations;
      return CD_C_OK;
    }
    cabledyn::model::Model& model = *session.model;
    cabledyn::model::HostMotion& motion = model.host_motion();
    for (std::size_t block = 0; block < session.coupled_points.size(); ++block) {
      cabledyn::dynamics::EndMotion target;
      for (int c = 0; c < 3; ++c) {
        target.position[c] = q_coupled[3 * block + c];
        target.velocity[c] = v_coupled[3 * block + c];
        target.acceleration[c] = a_coupled[3 * block + c];
      }
      motion.set_target(static_cast<std::size_t>(session.coupled_points[block]), target);
    }
    // A hard failure commits no line, but a failed attempt may leave caches behind (the
    // junction scheme's end stiffnesses): the state at t is put back from a record of it.
    const std::vector<std::uint8_t> before = cabledyn::model::save_state(model);
    try {
      model.advance(dt);  // commits all lines or none (the soft non-convergence commits)
    } catch (...) {
      // Nothing was committed: drop the targets so the model reads as it was at t.
      motion.discard_targets();
      model.line_control().discard_targets(model.time());
      cabledyn::model::restore_state(model, before);
      throw;
    }
    *converged = model.last_step_converged();
    *n_iter = model.last_step_max_iterations();
    return CD_C_OK;
  });
}

void CableDyn_CalcOutput(void* handle, double* coupled_loads, int n_coupled_dof, int* err_stat) {
  const char* const function = "CableDyn_CalcOutput";
  *err_stat = cabledyn::capi::entry(handle, function, Needs::kModel, [&](Handle& h) {
    Session& session = *h.session;
    cabledyn::capi::require_size(n_coupled_dof, session.coupled_dof_count(), function, "n_coupled_dof",
                                 "CableDyn_NCoupledDOF");
    cabledyn::capi::require_array(coupled_loads, n_coupled_dof, function, "coupled_loads");
    std::fill(coupled_loads, coupled_loads + n_coupled_dof, 0.0);
    try {
      if (session.raw) {
        session.raw->loads(coupled_loads);
        cabledyn::capi::require_finite_output(coupled_loads, n_coupled_dof, function, "coupled_loads");
      } else {
        cabledyn::capi::coupled_loads(session, coupled_loads);
      }
    } catch (...) {
      std::fill(coupled_loads, coupled_loads + n_coupled_dof, 0.0);
      throw;
    }
    return CD_C_OK;
  });
}

void CableDyn_CalcOutputDerivatives(void* handle, const double* q_coupled, const double* v_coupled,
                                    const double* a_coupled, int n_coupled_dof, double eps_fd,
                                    double* coupled_loads, double* dload_dq, double* dload_dv,
                                    double* dload_da, double* added_mass, int* err_stat) {
  const char* const function = "CableDyn_CalcOutputDerivatives";
  *err_stat = cabledyn::capi::entry(handle, function, Needs::kModel, [&](Handle& h) {
    Session& session = *h.session;
    const int n = n_coupled_dof;
    cabledyn::capi::require_size(n, session.coupled_dof_count(), function, "n_coupled_dof", "CableDyn_NCoupledDOF");
    const long long nn = static_cast<long long>(n) * n;
    if (nn > INT_MAX) throw InputError(function, "n_coupled_dof", "squared exceeds the int range", std::to_string(n));
    check_motion(session, q_coupled, v_coupled, a_coupled, n, function);
    if (!(eps_fd >= 0.0)) throw InputError(function, "eps_fd", "must be >= 0", cabledyn::format_value(eps_fd));
    cabledyn::capi::require_array(coupled_loads, n, function, "coupled_loads");
    double* const blocks[4] = {dload_dq, dload_dv, dload_da, added_mass};
    const char* const names[4] = {"dload_dq", "dload_dv", "dload_da", "added_mass"};
    for (int k = 0; k < 4; ++k) cabledyn::capi::require_array(blocks[k], nn, function, names[k]);
    const auto clear = [&] {
      std::fill(coupled_loads, coupled_loads + n, 0.0);
      for (double* block : blocks) std::fill(block, block + nn, 0.0);
    };
    clear();
    if (session.aggregate)
      throw InputError(function, "handle",
                       "holds a deck with finite-EI lines (the aggregate route): the analytic load Jacobians "
                       "are not offered for bending cables");
    // Per-line condensation holds each line's ends: exact only when no end is a free point.
    if (session.model)
      for (const auto& point : session.model->spec().points)
        if (point.kind == cabledyn::model::PointKind::kFree)
          throw InputError(function, "point " + std::to_string(point.id),
                           "is a Free/Connect point: the analytic load Jacobians do not condense the junction "
                           "scheme yet, so they are not offered for models with free points");
    try {
      // The operating point becomes the state (documented: not restored afterwards).
      if (session.raw) {
        session.raw->update_states(q_coupled, v_coupled, a_coupled);
        session.raw->loads(coupled_loads);
        session.raw->load_jacobians(dload_dq, dload_dv, dload_da);
      } else {
        cabledyn::capi::apply_coupled_motion(session, q_coupled, v_coupled, a_coupled);
        deck_load_jacobians(session, coupled_loads, dload_dq, dload_dv, dload_da);
      }
      for (long long k = 0; k < nn; ++k) added_mass[k] = -dload_da[k];
      cabledyn::capi::require_finite_output(coupled_loads, n, function, "coupled_loads");
      for (int k = 0; k < 4; ++k) cabledyn::capi::require_finite_output(blocks[k], nn, function, names[k]);
    } catch (...) {
      clear();
      throw;
    }
    return CD_C_OK;
  });
}

void CableDyn_GetCoupledMotion(void* handle, double* q_coupled, double* v_coupled, double* a_coupled,
                               int n_coupled_dof, int* err_stat) {
  const char* const function = "CableDyn_GetCoupledMotion";
  *err_stat = cabledyn::capi::entry(handle, function, Needs::kModel, [&](Handle& h) {
    const Session& session = *h.session;
    const int n = n_coupled_dof;
    cabledyn::capi::require_size(n, session.coupled_dof_count(), function, "n_coupled_dof", "CableDyn_NCoupledDOF");
    cabledyn::capi::require_array(q_coupled, n, function, "q_coupled");
    cabledyn::capi::require_array(v_coupled, n, function, "v_coupled");
    cabledyn::capi::require_array(a_coupled, n, function, "a_coupled");
    if (session.raw) {
      session.raw->coupled_motion(q_coupled, v_coupled, a_coupled);
      return CD_C_OK;
    }
    const cabledyn::model::HostMotion& motion = session.model->host_motion();
    for (std::size_t block = 0; block < session.coupled_points.size(); ++block) {
      const cabledyn::dynamics::EndMotion& m = motion.current(static_cast<std::size_t>(session.coupled_points[block]));
      for (int c = 0; c < 3; ++c) {
        q_coupled[3 * block + c] = m.position[c];
        v_coupled[3 * block + c] = m.velocity[c];
        a_coupled[3 * block + c] = m.acceleration[c];
      }
    }
    return CD_C_OK;
  });
}

}  // extern "C"
