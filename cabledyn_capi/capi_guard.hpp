// The one guard every C entry point goes through: maps the core's typed errors to status
// codes, std::bad_alloc to CD_C_ALLOC_FAIL and anything else to CD_C_SOLVE_FAIL, so that no
// exception crosses the C boundary. Also holds the registry of live handles.
#pragma once

#include <memory>
#include <mutex>
#include <string>

#include "cabledyn/CableDyn_CAPI.h"
#include "cabledyn_core/base/message_sink.hpp"
#include "capi_session.hpp"

namespace cabledyn::capi {

/// What a C handle points to: its message sink, its last-error text and, once an Init call
/// succeeded, the session (model and coupled layout).
struct Handle {
  static constexpr unsigned kMagic = 0xCAB1ED00u;
  unsigned magic = kMagic;
  bool initialized = false;
  std::string last_error;
  MessageSink messages;
  std::unique_ptr<Session> session;
};

/// The handle if it is live (created and not yet closed), else nullptr.
Handle* find_live(void* raw) noexcept;
/// Registers a new handle as live.
void register_live(Handle* handle);
/// Removes raw from the live set and returns it if it was live, else nullptr; of concurrent
/// callers with the same pointer exactly one gets it back.
Handle* unregister_live(void* raw) noexcept;

/// Records text as the last error of handle, or of this thread when handle is null.
void set_last_error(Handle* handle, std::string text) noexcept;
/// The last error text of handle, or of this thread when handle is null.
std::string last_error(Handle* handle);

/// Runs body (which returns a status) and turns every exception into a status and a
/// last-error text. Always writes *err_stat when err_stat is not null.
template <class Body>
void guarded(Handle* handle, int* err_stat, Body&& body) noexcept;

int status_from_current_exception(Handle* handle) noexcept;

template <class Body>
void guarded(Handle* handle, int* err_stat, Body&& body) noexcept {
  int status = CD_C_OK;
  try {
    status = body();
  } catch (...) {
    status = status_from_current_exception(handle);
  }
  if (err_stat) *err_stat = status;
}

}  // namespace cabledyn::capi
