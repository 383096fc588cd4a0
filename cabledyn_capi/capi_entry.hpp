// The shape of every per-handle C entry point: check the handle (CD_C_BAD_HANDLE) and, where
// a model is needed, the initialisation (CD_C_NOT_INITIALIZED); run the body under the guard
// so no exception crosses the ABI; prefix any error text with the function's name; clear the
// handle's last error on success (docs/capi.md "Diagnostics").
#pragma once

#include <algorithm>
#include <cstring>
#include <string>

#include "cabledyn_core/base/errors.hpp"
#include "capi_guard.hpp"

namespace cabledyn::capi {

inline constexpr const char* kBadHandle = "CableDyn C API: bad handle";

enum class Needs { kHandle, kModel };

template <class Body>
int entry(void* raw, const char* function, Needs needs, Body&& body) noexcept {
  Handle* handle = find_live(raw);
  if (handle == nullptr) {
    set_last_error(nullptr, kBadHandle);
    return CD_C_BAD_HANDLE;
  }
  if (needs == Needs::kModel && !handle->session) {
    set_last_error(handle, std::string(function) +
                               ": the handle is not initialised (no CableDyn_InitDeck has succeeded)");
    return CD_C_NOT_INITIALIZED;
  }
  int status = CD_C_OK;
  try {
    status = body(*handle);
  } catch (...) {
    status = status_from_current_exception(handle);
    try {
      const std::string prefix = std::string(function) + ": ";
      if (handle->last_error.rfind(prefix, 0) != 0) handle->last_error = prefix + handle->last_error;
      if (handle->last_error.size() > CD_C_MESSAGE_MAX) handle->last_error.resize(CD_C_MESSAGE_MAX);
    } catch (...) {
      // Out of memory while naming the function: the core's text stays.
    }
  }
  if (status == CD_C_OK) handle->last_error.clear();
  return status;
}

/// Copies text into a caller's buffer of out_len bytes, NUL-terminated and truncated to
/// out_len - 1; a NULL buffer or out_len < 1 is a no-op.
inline void copy_text(const std::string& text, char* out, int out_len) noexcept {
  if (out == nullptr || out_len <= 0) return;
  const auto n = std::min<std::size_t>(text.size(), static_cast<std::size_t>(out_len - 1));
  std::memcpy(out, text.data(), n);
  out[n] = '\0';
}

/// Throws InputError unless an array needed for count values is given.
inline void require_array(const void* data, long long count, const char* function, const char* name) {
  if (data == nullptr && count > 0)
    throw InputError(function, name, "is NULL but " + std::to_string(count) + " values are required");
}

/// Throws InputError unless a size argument equals what the model expects.
inline void require_size(long long given, long long expected, const char* function, const char* name,
                         const char* query) {
  if (given != expected)
    throw InputError(function, name, "must equal " + std::string(query) + " = " + std::to_string(expected),
                     std::to_string(given));
}

/// Throws InputError naming the array and the 0-based index of its first non-finite value.
void require_finite_array(const double* data, int count, const char* function, const char* name);

/// Throws ConvergenceError naming the array and index if a value about to be returned is not
/// finite (no NaN is ever returned as success).
void require_finite_output(const double* data, long long count, const char* function, const char* name);

}  // namespace cabledyn::capi
