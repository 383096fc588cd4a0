// Version, create/close and last-error entry points of the C ABI.
#include <algorithm>
#include <cstring>
#include <new>
#include <string>

#include "cabledyn_core/base/version.hpp"
#include "capi_entry.hpp"
#include "capi_guard.hpp"

namespace {

using cabledyn::capi::Handle;

constexpr const char* kBadHandle = "CableDyn C API: bad handle";

using cabledyn::capi::copy_text;

}  // namespace

extern "C" {

void CableDyn_GetVersion(int* major, int* minor, int* patch, int* abi_version) {
  *major = cabledyn::kVersionMajor;
  *minor = cabledyn::kVersionMinor;
  *patch = cabledyn::kVersionPatch;
  *abi_version = cabledyn::kAbiVersion;
}

void CableDyn_GetVersionString(char* version, int version_len) {
  const std::string text = std::string("CableDyn ") + cabledyn::kVersionString + " C-ABI " +
                           std::to_string(cabledyn::kAbiVersion);
  copy_text(text, version, version_len);
}

int CableDyn_GetAbiMinor(void) { return cabledyn::kAbiMinor; }

void CableDyn_Create(void** handle, int* err_stat) {
  if (handle == nullptr) {
    cabledyn::capi::set_last_error(nullptr, "CableDyn_Create: handle pointer is NULL");
    *err_stat = CD_C_BAD_INPUT;
    return;
  }
  *handle = nullptr;
  cabledyn::capi::guarded(nullptr, err_stat, [&] {
    auto* created = new Handle();
    try {
      cabledyn::capi::register_live(created);
    } catch (...) {
      delete created;
      throw;
    }
    *handle = created;
    return CD_C_OK;
  });
}

void CableDyn_Close(void** handle, int* err_stat) {
  if (handle == nullptr || *handle == nullptr) {
    *err_stat = CD_C_OK;
    return;
  }
  Handle* live = cabledyn::capi::unregister_live(*handle);
  if (live == nullptr) {
    cabledyn::capi::set_last_error(nullptr, kBadHandle);
    *err_stat = CD_C_BAD_HANDLE;
    return;
  }
  delete live;
  *handle = nullptr;
  *err_stat = CD_C_OK;
}

bool CableDyn_IsInitialized(void* handle) {
  Handle* live = cabledyn::capi::find_live(handle);
  return live != nullptr && live->initialized;
}

void CableDyn_GetLastError(void* handle, char* message, int message_len) {
  try {
    Handle* live = cabledyn::capi::find_live(handle);
    if (handle != nullptr && live == nullptr) {
      copy_text(kBadHandle, message, message_len);
      return;
    }
    copy_text(cabledyn::capi::last_error(live), message, message_len);
  } catch (...) {
    copy_text("CableDyn C API: could not read the last error", message, message_len);
  }
}

}  // extern "C"
