// Checkpoint and restore (ABI 1.2): the committed state of a handle as one validated byte
// record (model/model_checkpoint.hpp has the layout), and back.
#include <cstring>
#include <span>
#include <string>

#include "cabledyn_core/model/model_checkpoint.hpp"
#include "capi_entry.hpp"

namespace {
using cabledyn::InputError;
using cabledyn::capi::Handle;
using cabledyn::capi::Needs;
}  // namespace

extern "C" {

void CableDyn_CheckpointSize(void* handle, int64_t* n_bytes, int* err_stat) {
  const char* const function = "CableDyn_CheckpointSize";
  *err_stat = cabledyn::capi::entry(handle, function, Needs::kModel, [&](Handle& h) {
    if (n_bytes == nullptr) throw InputError(function, "n_bytes", "is NULL");
    *n_bytes = static_cast<int64_t>(h.session->raw ? h.session->raw->record_size()
                                                    : cabledyn::model::checkpoint_size(*h.session->model));
    return CD_C_OK;
  });
  if (*err_stat != CD_C_OK && n_bytes != nullptr) *n_bytes = 0;
}

void CableDyn_Checkpoint(void* handle, unsigned char* buffer, int64_t buffer_len, int* err_stat) {
  const char* const function = "CableDyn_Checkpoint";
  *err_stat = cabledyn::capi::entry(handle, function, Needs::kModel, [&](Handle& h) {
    const auto* raw = h.session->raw.get();
    const long long size = static_cast<long long>(raw ? raw->record_size() : cabledyn::model::checkpoint_size(*h.session->model));
    cabledyn::capi::require_size(buffer_len, size, function, "buffer_len", "CableDyn_CheckpointSize");
    cabledyn::capi::require_array(buffer, buffer_len, function, "buffer");
    const std::vector<std::uint8_t> record = raw ? raw->save() : cabledyn::model::save_state(*h.session->model);
    std::memcpy(buffer, record.data(), record.size());
    return CD_C_OK;
  });
}

void CableDyn_Restore(void* handle, const unsigned char* buffer, int64_t buffer_len, int* err_stat) {
  const char* const function = "CableDyn_Restore";
  *err_stat = cabledyn::capi::entry(handle, function, Needs::kModel, [&](Handle& h) {
    if (buffer_len < 0) throw InputError(function, "buffer_len", "must be >= 0", std::to_string(buffer_len));
    cabledyn::capi::require_array(buffer, buffer_len == 0 ? 1 : buffer_len, function, "buffer");
    const std::span<const std::uint8_t> record(buffer, static_cast<std::size_t>(buffer_len));
    if (h.session->raw) {
      h.session->raw->restore(record);
      return CD_C_OK;
    }
    // The host point and node fluid are model state (format 4): the restore sets them too.
    cabledyn::model::restore_state(*h.session->model, record);
    return CD_C_OK;
  });
}

}  // extern "C"
