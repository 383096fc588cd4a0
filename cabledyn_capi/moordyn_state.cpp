// The MoorDyn face's state calls: Serialize / Deserialize (the core checkpoint record in
// 64-bit words), SaveState / LoadState and Save / Load (the same record in a file), and the
// VTK savers (not built). Every restore is validated by the core before anything changes
// (model/model_checkpoint: size, magic, version, checksum, model fingerprint).
//
// Serialized words: word 0 the record's byte count, then the record's bytes in order, the
// last word zero-padded. MoorDyn_Deserialize has no length argument, so the count is checked
// against this model's record size before any further word is read.
#include <cstring>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include "cabledyn_core/base/errors.hpp"
#include "cabledyn_core/model/model_checkpoint.hpp"
#include "moordyn_system.hpp"

namespace {

using cabledyn::InputError;
using cabledyn::moordyn_face::System;
namespace face = cabledyn::moordyn_face;

std::size_t word_count(std::size_t bytes) { return 1 + (bytes + 7) / 8; }

int save_file(System& s, const char* filepath, const char* function) {
  face::require_pointer(filepath, function, "filepath");
  face::require_initialized(s, function);
  const std::vector<std::uint8_t> record = cabledyn::model::save_state(*s.session->model);
  std::ofstream out(filepath, std::ios::binary | std::ios::trunc);
  if (out) out.write(reinterpret_cast<const char*>(record.data()), static_cast<std::streamsize>(record.size()));
  if (!out)
    return face::refuse(&s, function, std::string("cannot write the state file \"") + filepath + "\"",
                        MOORDYN_INVALID_OUTPUT_FILE);
  return MOORDYN_SUCCESS;
}

int load_file(System& s, const char* filepath, const char* function) {
  face::require_pointer(filepath, function, "filepath");
  face::require_initialized(s, function);
  std::ifstream in(filepath, std::ios::binary);
  if (!in)
    return face::refuse(&s, function, std::string("cannot open the state file \"") + filepath + "\"",
                        MOORDYN_INVALID_INPUT_FILE);
  const std::vector<std::uint8_t> record((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  cabledyn::model::restore_state(*s.session->model, record);
  return MOORDYN_SUCCESS;
}

}  // namespace

extern "C" {

int MoorDyn_Serialize(MoorDyn system, size_t* size, uint64_t* data) {
  const char* const function = "MoorDyn_Serialize";
  return face::system_entry(system, function, [&](System& s) {
    face::require_initialized(s, function);
    const std::vector<std::uint8_t> record = cabledyn::model::save_state(*s.session->model);
    const std::size_t words = word_count(record.size());
    if (size) *size = words * sizeof(uint64_t);
    if (data) {
      std::vector<uint64_t> out(words, 0);
      out[0] = record.size();
      std::memcpy(out.data() + 1, record.data(), record.size());
      std::memcpy(data, out.data(), words * sizeof(uint64_t));
    }
    return MOORDYN_SUCCESS;
  });
}

int MoorDyn_Deserialize(MoorDyn system, const uint64_t* data) {
  const char* const function = "MoorDyn_Deserialize";
  return face::system_entry(system, function, [&](System& s) {
    face::require_pointer(data, function, "data");
    face::require_initialized(s, function);
    cabledyn::model::Model& model = *s.session->model;
    const std::size_t expected = cabledyn::model::checkpoint_size(model);
    if (data[0] != expected)
      throw InputError(function, "data[0] (record size)",
                       "is not this system's state size " + std::to_string(expected) +
                           " bytes: the data is not a MoorDyn_Serialize record of this system",
                       std::to_string(data[0]));
    std::vector<std::uint8_t> record(expected);
    std::memcpy(record.data(), data + 1, expected);
    cabledyn::model::restore_state(model, record);
    return MOORDYN_SUCCESS;
  });
}

int MoorDyn_SaveState(MoorDyn system, const char* filepath) {
  return face::system_entry(system, "MoorDyn_SaveState", [&](System& s) { return save_file(s, filepath, "MoorDyn_SaveState"); });
}
int MoorDyn_LoadState(MoorDyn system, const char* filepath) {
  return face::system_entry(system, "MoorDyn_LoadState", [&](System& s) { return load_file(s, filepath, "MoorDyn_LoadState"); });
}
int MoorDyn_Save(MoorDyn system, const char* filepath) {
  return face::system_entry(system, "MoorDyn_Save", [&](System& s) { return save_file(s, filepath, "MoorDyn_Save"); });
}
int MoorDyn_Load(MoorDyn system, const char* filepath) {
  return face::system_entry(system, "MoorDyn_Load", [&](System& s) { return load_file(s, filepath, "MoorDyn_Load"); });
}

int MoorDyn_SaveVTK(MoorDyn system, const char* filename) {
  (void)filename;
  return face::system_entry(system, "MoorDyn_SaveVTK", [&](System& s) {
    return face::refuse(&s, "MoorDyn_SaveVTK", "CableDyn is built without VTK", MOORDYN_NON_IMPLEMENTED);
  });
}

}  // extern "C"
