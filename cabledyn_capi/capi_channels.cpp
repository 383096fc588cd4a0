// The deck's OUTPUTS channels through the C ABI (ABI 1.3, docs/capi.md "Output channels"): how
// many, each one's token and OpenFAST unit label, and all their values at the committed state in
// one call, so a host (OpenFAST's WriteOutput) writes them beside its own channels.
#include <algorithm>
#include <string>

#include "cabledyn_core/io/channels.hpp"
#include "cabledyn_core/model/model_outputs.hpp"
#include "capi_entry.hpp"

namespace {

using cabledyn::InputError;
using cabledyn::capi::Handle;
using cabledyn::capi::Needs;

}  // namespace

extern "C" {

int CableDyn_NOutputChannels(void* handle, int* err_stat) {
  int count = 0;
  *err_stat = cabledyn::capi::entry(handle, "CableDyn_NOutputChannels", Needs::kModel, [&](Handle& h) {
    count = static_cast<int>(h.session->channels.size());
    return CD_C_OK;
  });
  return *err_stat == CD_C_OK ? count : 0;
}

void CableDyn_GetOutputChannelInfo(void* handle, int index, char* name, int name_len, char* unit, int unit_len,
                                   int* err_stat) {
  const char* const function = "CableDyn_GetOutputChannelInfo";
  *err_stat = cabledyn::capi::entry(handle, function, Needs::kModel, [&](Handle& h) {
    const auto& channels = h.session->channels;
    if (index < 0 || index >= static_cast<int>(channels.size()))
      throw InputError(function, "index",
                       "is out of range: the deck has " + std::to_string(channels.size()) + " channels (0-based)",
                       std::to_string(index));
    cabledyn::capi::copy_text(channels[static_cast<std::size_t>(index)].token, name, name_len);
    cabledyn::capi::copy_text(cabledyn::io::openfast_unit_label(channels[static_cast<std::size_t>(index)].unit), unit, unit_len);
    return CD_C_OK;
  });
}

void CableDyn_CalcOutputChannels(void* handle, double* values, int n_values, int* err_stat) {
  const char* const function = "CableDyn_CalcOutputChannels";
  *err_stat = cabledyn::capi::entry(handle, function, Needs::kModel, [&](Handle& h) {
    const auto& channels = h.session->channels;
    cabledyn::capi::require_size(n_values, static_cast<long long>(channels.size()), function, "n_values",
                                 "CableDyn_NOutputChannels");
    cabledyn::capi::require_array(values, n_values, function, "values");
    std::fill(values, values + n_values, 0.0);
    if (channels.empty()) return CD_C_OK;
    try {
      for (std::size_t k = 0; k < channels.size(); ++k)
        values[k] = cabledyn::model::channel_value(*h.session->model, channels[k]);
      cabledyn::capi::require_finite_output(values, n_values, function, "values");
    } catch (...) {
      std::fill(values, values + n_values, 0.0);
      throw;
    }
    return CD_C_OK;
  });
}

}  // extern "C"
