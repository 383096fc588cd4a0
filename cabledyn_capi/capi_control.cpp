// Active line control (ABI 1.3): the host's Delta L and Delta L-dot of each CONTROL channel,
// set before each step (docs/capi.md "Active line control"; model/line_control.hpp).
#include <span>
#include <string>

#include "capi_entry.hpp"

namespace {
using cabledyn::capi::Handle;
using cabledyn::capi::Needs;
}  // namespace

extern "C" {

void CableDyn_NControlChannels(void* handle, int* n_channels, int* err_stat) {
  const char* const function = "CableDyn_NControlChannels";
  *err_stat = cabledyn::capi::entry(handle, function, Needs::kModel, [&](Handle& h) {
    if (n_channels == nullptr) throw cabledyn::InputError(function, "n_channels", "is NULL");
    // Raw-array lines (CableDyn_InitLine / InitLines) have no deck and no channels.
    *n_channels = h.session->model ? h.session->model->line_control().channel_count() : 0;
    return CD_C_OK;
  });
  if (*err_stat != CD_C_OK && n_channels != nullptr) *n_channels = 0;
}

void CableDyn_SetLineControl(void* handle, int n_channels, const double* delta_l, const double* delta_l_dot,
                             int* err_stat) {
  const char* const function = "CableDyn_SetLineControl";
  *err_stat = cabledyn::capi::entry(handle, function, Needs::kModel, [&](Handle& h) {
    if (!h.session->model)
      throw cabledyn::InputError(function, "handle",
                                 "holds raw-array lines (CableDyn_InitLine / InitLines), which have no CONTROL channels");
    cabledyn::model::Model& model = *h.session->model;
    cabledyn::model::LineControl& control = model.line_control();
    cabledyn::capi::require_size(n_channels, control.channel_count(), function, "n_channels",
                                 "CableDyn_NControlChannels");
    cabledyn::capi::require_array(delta_l, n_channels, function, "delta_l");
    cabledyn::capi::require_array(delta_l_dot, n_channels, function, "delta_l_dot");
    cabledyn::capi::require_finite_array(delta_l, n_channels, function, "delta_l");
    cabledyn::capi::require_finite_array(delta_l_dot, n_channels, function, "delta_l_dot");
    const auto count = static_cast<std::size_t>(n_channels);
    control.set_targets(std::span<const double>(delta_l, count), std::span<const double>(delta_l_dot, count),
                        model.time());
    return CD_C_OK;
  });
}

}  // extern "C"
