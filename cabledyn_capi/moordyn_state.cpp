// The MoorDyn face's state calls: Serialize / Deserialize (the core checkpoint record in
// 64-bit words), SaveState / LoadState and Save / Load (the same record in a file), and the
// VTK savers (not built). Every restore is validated by the core before anything changes
// (model/model_checkpoint: size, magic, version, checksum, model fingerprint).
//
// The face's record is the core's, followed, when the deck has Coupled bodies, by the bodies'
// block: per body (BODIES order) its committed x then xd (12 IEEE-754 doubles, little-endian),
// then an FNV-1a 64 checksum of those bytes. The bodies' points are the model's Coupled
// points, whose motion the core record already holds; the block adds the 6-DOF state their
// next step and the body getters read.
//
// Serialized words: word 0 the record's byte count, then the record's bytes in order, the
// last word zero-padded. MoorDyn_Deserialize has no length argument, so the count is checked
// against this model's record size before any further word is read.
#include <cstddef>
#include <cstring>
#include <fstream>
#include <iterator>
#include <span>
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

std::size_t body_block_size(const System& s) {
  return s.coupled_bodies.empty() ? 0 : s.coupled_bodies.size() * 12 * sizeof(double) + sizeof(std::uint64_t);
}

void put_u64(std::uint64_t bits, std::vector<std::uint8_t>& out) {
  for (int k = 0; k < 8; ++k) out.push_back(static_cast<std::uint8_t>(bits >> (8 * k)));
}
std::uint64_t get_u64(const std::uint8_t* in) {
  std::uint64_t bits = 0;
  for (int k = 0; k < 8; ++k) bits |= static_cast<std::uint64_t>(in[k]) << (8 * k);
  return bits;
}

std::vector<std::uint8_t> face_record(const System& s) {
  std::vector<std::uint8_t> record = cabledyn::model::save_state(*s.session->model);
  if (s.coupled_bodies.empty()) return record;
  const std::size_t start = record.size();
  for (const auto& body : s.coupled_bodies)
    for (const auto* v : {&body.x, &body.xd})
      for (int c = 0; c < 6; ++c) {
        std::uint64_t bits = 0;
        std::memcpy(&bits, &(*v)[c], sizeof bits);
        put_u64(bits, record);
      }
  put_u64(cabledyn::model::fnv1a64(std::span<const std::uint8_t>(record.data() + start, record.size() - start)), record);
  return record;
}

std::size_t face_record_size(const System& s) {
  return cabledyn::model::checkpoint_size(*s.session->model) + body_block_size(s);
}

// Validates the bodies' block, then restores the core record (which validates itself before
// changing anything), then the bodies: nothing changes unless everything is valid.
void restore_face_record(System& s, const std::vector<std::uint8_t>& record, const char* function) {
  const std::size_t block = body_block_size(s);
  if (record.size() < block)
    throw InputError(function, "state record", "is shorter than this system's Coupled bodies' block",
                     std::to_string(record.size()) + " bytes");
  const std::size_t core = record.size() - block;
  std::vector<cabledyn::moordyn_face::CoupledBody::Vector6d> states;
  if (block > 0) {
    const std::uint8_t* data = record.data() + core;
    const std::size_t payload = block - sizeof(std::uint64_t);
    if (get_u64(data + payload) != cabledyn::model::fnv1a64(std::span<const std::uint8_t>(data, payload)))
      throw InputError(function, "state record",
                       "has a Coupled bodies' block whose checksum does not match: it is not a record of this "
                       "system, or it is damaged");
    for (std::size_t k = 0; k < 2 * s.coupled_bodies.size(); ++k) {
      cabledyn::moordyn_face::CoupledBody::Vector6d v;
      for (int c = 0; c < 6; ++c) {
        const std::uint64_t bits = get_u64(data + (6 * k + c) * sizeof(double));
        std::memcpy(&v[c], &bits, sizeof bits);
      }
      states.push_back(v);
    }
  }
  cabledyn::model::restore_state(*s.session->model,
                                 std::vector<std::uint8_t>(record.begin(), record.begin() + static_cast<std::ptrdiff_t>(core)));
  for (std::size_t b = 0; b < s.coupled_bodies.size(); ++b) {
    s.coupled_bodies[b].x = states[2 * b];
    s.coupled_bodies[b].xd = states[2 * b + 1];
  }
}

int save_file(System& s, const char* filepath, const char* function) {
  face::require_pointer(filepath, function, "filepath");
  face::require_initialized(s, function);
  const std::vector<std::uint8_t> record = face_record(s);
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
  restore_face_record(s, record, function);
  return MOORDYN_SUCCESS;
}

}  // namespace

extern "C" {

int MoorDyn_Serialize(MoorDyn system, size_t* size, uint64_t* data) {
  const char* const function = "MoorDyn_Serialize";
  return face::system_entry(system, function, [&](System& s) {
    face::require_initialized(s, function);
    const std::vector<std::uint8_t> record = face_record(s);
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
    const std::size_t expected = face_record_size(s);
    if (data[0] != expected)
      throw InputError(function, "data[0] (record size)",
                       "is not this system's state size " + std::to_string(expected) +
                           " bytes: the data is not a MoorDyn_Serialize record of this system",
                       std::to_string(data[0]));
    std::vector<std::uint8_t> record(expected);
    std::memcpy(record.data(), data + 1, expected);
    restore_face_record(s, record, function);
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
