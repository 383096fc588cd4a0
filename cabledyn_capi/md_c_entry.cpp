// The extern "C" functions of OpenFAST's MoorDyn C-binding face (include/cabledyn/moordyn/
// MoorDyn_C.h): argument conversion from the binding's by-reference floats and strings, the
// process-wide lock, and the error contract: no exception crosses, every failure is
// ErrID_Fatal (4) with "<function>: <message>" in the 8197-character buffer; a step that did
// not converge (its best iterate committed) is ErrID_Warn (2).
#include <algorithm>
#include <cmath>
#include <cstring>
#include <new>
#include <string>
#include <string_view>
#include <vector>

#include "cabledyn/moordyn/MoorDyn_C.h"
#include "cabledyn_core/base/errors.hpp"
#include "md_c_binding.hpp"

namespace {

using cabledyn::InputError;
namespace md_c = cabledyn::capi::md_c;

// Writes status and text ("" for success); the text is cut to ErrMsgLen characters.
void report(int status, const std::string& text, int* err_stat, char* err_msg) noexcept {
  if (err_stat != nullptr) *err_stat = status;
  if (err_msg == nullptr) return;
  const std::size_t n = std::min<std::size_t>(text.size(), MD_C_ERRMSG_LEN - 1);
  std::memcpy(err_msg, text.data(), n);
  err_msg[n] = '\0';
}

// Runs body under the binding's lock; every exception becomes ErrID_Fatal with its text.
template <class Body>
void run(const char* function, int* err_stat, char* err_msg, Body&& body) noexcept {
  std::string text;
  int status = MD_C_ERRID_NONE;
  try {
    const std::lock_guard<std::mutex> lock(md_c::binding_mutex());
    status = body(text);
  } catch (const std::bad_alloc&) {
    status = MD_C_ERRID_FATAL;
    text = "out of memory";
  } catch (const std::exception& error) {
    status = MD_C_ERRID_FATAL;
    try {
      text = error.what();
    } catch (...) {
      text.clear();
    }
  } catch (...) {
    status = MD_C_ERRID_FATAL;
    text = "unknown failure";
  }
  try {
    if (status != MD_C_ERRID_NONE) {
      const std::string prefix = std::string(function) + ": ";
      if (text.rfind(prefix, 0) != 0) text = prefix + text;
    }
  } catch (...) {
    // Out of memory while naming the function: the text stays as it is.
  }
  report(status, status == MD_C_ERRID_NONE ? std::string() : text, err_stat, err_msg);
}

void require_initialised(const char* function) {
  if (!md_c::binding().initialized())
    throw InputError(function, "", "MoorDyn is not initialised (no MD_C_Init has succeeded)");
}

template <class T>
const T& require_scalar(const T* value, const char* function, const char* name) {
  if (value == nullptr) throw InputError(function, name, "is NULL");
  return *value;
}

// The deck argument: the text with its NUL line separators turned into newlines, or the path
// up to its first NUL with trailing blanks removed (FileNameFromCString).
std::string deck_argument(bool text_passed, const char* const* string, int length, const char* function) {
  if (string == nullptr || *string == nullptr) throw InputError(function, "InputFileString", "is NULL");
  if (length < 1) throw InputError(function, "InputFileStringLength", "must be at least 1", std::to_string(length));
  std::string value(*string, static_cast<std::size_t>(length));
  if (text_passed) {
    std::replace(value.begin(), value.end(), '\0', '\n');
    return value;
  }
  value.resize(std::min(value.find('\0'), value.size()));
  while (!value.empty() && (value.back() == ' ' || value.back() == '\t')) value.pop_back();
  if (value.empty()) throw InputError(function, "InputFileString", "is an empty path");
  return value;
}

// A finite double as the binding's float; one beyond the float range is an error, never an
// infinity returned as success.
float to_float(double value, const char* array, int index) {
  const float result = static_cast<float>(value);
  if (!std::isfinite(result))
    throw cabledyn::ConvergenceError("MD_C_CalcOutput", std::string(array) + "[" + std::to_string(index) + "]",
                                     "is outside the float range", cabledyn::format_value(value));
  return result;
}

// A 20-character blank-padded field per name, then one NUL (the Fortran ChanLen layout).
void write_fields(const std::vector<std::string>& values, char* buffer) {
  char* at = buffer;
  for (const std::string& value : values) {
    std::memset(at, ' ', MD_C_CHANNEL_LEN);
    std::memcpy(at, value.data(), std::min<std::size_t>(value.size(), MD_C_CHANNEL_LEN));
    at += MD_C_CHANNEL_LEN;
  }
  *at = '\0';
}

}  // namespace

extern "C" {

void MD_C_Init(const int* input_file_passed, const char* const* input_file_string, const int* input_file_string_length,
               const double* dt, const float* g, const float* rho, const float* depth, const float ptfm_init[6],
               const int* interp_order, int* num_channels, char* channel_names, char* channel_units, int* err_stat,
               char* err_msg) {
  const char* const function = "MD_C_Init";
  if (num_channels != nullptr) *num_channels = 0;
  run(function, err_stat, err_msg, [&](std::string&) {
    md_c::binding().end();  // as the Fortran binding: the old model goes first
    if (num_channels == nullptr) throw InputError(function, "NumChannels", "is NULL");
    if (channel_names == nullptr) throw InputError(function, "OutputChannelNames", "is NULL");
    if (channel_units == nullptr) throw InputError(function, "OutputChannelUnits", "is NULL");
    if (ptfm_init == nullptr) throw InputError(function, "PtfmInit", "is NULL");
    channel_names[0] = '\0';
    channel_units[0] = '\0';
    md_c::InitArguments args;
    args.text_passed = require_scalar(input_file_passed, function, "InputFilePassed") == 1;
    args.deck = deck_argument(args.text_passed, input_file_string,
                              require_scalar(input_file_string_length, function, "InputFileStringLength"), function);
    args.dt = require_scalar(dt, function, "DT");
    args.gravity = static_cast<double>(require_scalar(g, function, "g"));
    args.water_density = static_cast<double>(require_scalar(rho, function, "rho"));
    args.water_depth = static_cast<double>(require_scalar(depth, function, "depth"));
    for (int k = 0; k < 6; ++k) args.ptfm_init[static_cast<std::size_t>(k)] = static_cast<double>(ptfm_init[k]);
    args.interp_order = require_scalar(interp_order, function, "InterpOrder");
    const md_c::ChannelHeader header = md_c::binding().init(args);
    write_fields(header.names, channel_names);
    write_fields(header.units, channel_units);
    *num_channels = static_cast<int>(header.names.size());
    return MD_C_ERRID_NONE;
  });
}

void MD_C_UpdateStates(const double* time, const double* time_next, const float positions[6],
                       const float velocities[6], const float accelerations[6], int* err_stat, char* err_msg) {
  const char* const function = "MD_C_UpdateStates";
  run(function, err_stat, err_msg, [&](std::string& text) {
    require_initialised(function);
    const double t = require_scalar(time, function, "Time");
    const double t_next = require_scalar(time_next, function, "TimeNext");
    const md_c::NodeMotion node = md_c::node_motion_from_floats(positions, velocities, accelerations, function);
    if (md_c::binding().update_states(t, t_next, node)) return MD_C_ERRID_NONE;
    text = "the step from t = " + cabledyn::format_value(t) + " s to " + cabledyn::format_value(t_next) +
           " s did not converge; its best iterate was committed";
    return MD_C_ERRID_WARN;
  });
}

void MD_C_CalcOutput(const double* time, const float positions[6], const float velocities[6],
                     const float accelerations[6], float forces[6], float* outputs, int* err_stat, char* err_msg) {
  const char* const function = "MD_C_CalcOutput";
  md_c::Binding& binding = md_c::binding();
  run(function, err_stat, err_msg, [&](std::string&) {
    if (forces == nullptr) throw InputError(function, "FORCES", "is NULL");
    std::fill(forces, forces + 6, 0.0f);
    require_initialised(function);
    if (outputs == nullptr && binding.channel_count() > 0) throw InputError(function, "OUTPUTS", "is NULL");
    if (outputs != nullptr) std::fill(outputs, outputs + binding.channel_count(), 0.0f);
    const double t = require_scalar(time, function, "Time");
    if (!std::isfinite(t)) throw InputError(function, "Time", "is not finite", cabledyn::format_value(t));
    const md_c::NodeMotion node = md_c::node_motion_from_floats(positions, velocities, accelerations, function);
    md_c::NodeLoads loads;
    std::vector<double> values;
    binding.calc_output(node, loads, values);
    float force_values[6];
    for (int c = 0; c < 3; ++c) {
      force_values[c] = to_float(loads.force[c], "FORCES", c);
      force_values[3 + c] = to_float(loads.moment[c], "FORCES", 3 + c);
    }
    std::vector<float> output_values(values.size());
    for (std::size_t k = 0; k < values.size(); ++k)
      output_values[k] = to_float(values[k], "OUTPUTS", static_cast<int>(k));
    // written only once everything converted: on failure both stay zero
    std::copy(output_values.begin(), output_values.end(), outputs);
    std::copy(force_values, force_values + 6, forces);
    return MD_C_ERRID_NONE;
  });
}

void MD_C_SetWaveFieldData(const void* wave_field) {
  try {
    const std::lock_guard<std::mutex> lock(md_c::binding_mutex());
    md_c::binding().set_wave_field(wave_field);
  } catch (...) {
    // The lock failed: the call has no status to report it in; the flag stays as it was.
  }
}

void MD_C_End(int* err_stat, char* err_msg) {
  run("MD_C_End", err_stat, err_msg, [&](std::string&) {
    md_c::binding().end();
    return MD_C_ERRID_NONE;
  });
}

}  // extern "C"
