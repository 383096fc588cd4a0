#include "cabledyn_core/dynamics/line_state_io.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <string>

#include "cabledyn_core/base/errors.hpp"

namespace cabledyn::dynamics {
namespace {

constexpr std::uint8_t kMagic[4] = {'C', 'D', 'L', 'S'};
constexpr std::size_t kHeaderSize = 16;
const char* const kObject = "line state record";

void put_u32(std::uint32_t value, std::vector<std::uint8_t>& out) {
  for (int k = 0; k < 4; ++k) out.push_back(static_cast<std::uint8_t>(value >> (8 * k)));
}

void put_f64(double value, std::vector<std::uint8_t>& out) {
  const auto bits = std::bit_cast<std::uint64_t>(value);
  for (int k = 0; k < 8; ++k) out.push_back(static_cast<std::uint8_t>(bits >> (8 * k)));
}

std::uint32_t get_u32(const std::uint8_t* p) {
  std::uint32_t value = 0;
  for (int k = 0; k < 4; ++k) value |= static_cast<std::uint32_t>(p[k]) << (8 * k);
  return value;
}

double get_f64(const std::uint8_t* p) {
  std::uint64_t bits = 0;
  for (int k = 0; k < 8; ++k) bits |= static_cast<std::uint64_t>(p[k]) << (8 * k);
  return std::bit_cast<double>(bits);
}

void put_vector(const Eigen::VectorXd& vector, std::vector<std::uint8_t>& out) {
  for (Eigen::Index k = 0; k < vector.size(); ++k) put_f64(vector[k], out);
}

void get_vector(const std::uint8_t*& p, int size, Eigen::VectorXd& vector) {
  vector.resize(size);
  for (int k = 0; k < size; ++k, p += 8) vector[k] = get_f64(p);
}

}  // namespace

LineStateShape line_state_shape(const line::TensionLine& line) {
  return {line.dof_count(), line.has_friction() ? 2 * line.node_count() : 0};
}

std::size_t line_state_record_size(const LineStateShape& shape) {
  return kHeaderSize + 8 * (3 * static_cast<std::size_t>(shape.dofs) + static_cast<std::size_t>(shape.anchors) + 3);
}

void write_line_state(const TensionLineState& state, std::vector<std::uint8_t>& blob) {
  const Eigen::Index n = state.q.size();
  if (state.v.size() != n || state.a.size() != n || n % 3 != 0)
    throw InputError(kObject, "", "needs q, v and a of one size, 3 per node",
                     std::to_string(n) + ", " + std::to_string(state.v.size()) + ", " + std::to_string(state.a.size()));
  const Eigen::Index m = state.friction_anchors.size();
  if (m != 0 && m != 2 * (n / 3))
    throw InputError(kObject, "", "needs no friction anchors or 2 per node", std::to_string(m));
  blob.reserve(blob.size() + line_state_record_size({static_cast<int>(n), static_cast<int>(m)}));
  blob.insert(blob.end(), kMagic, kMagic + 4);
  put_u32(kLineStateFormatVersion, blob);
  put_u32(static_cast<std::uint32_t>(n), blob);
  put_u32(static_cast<std::uint32_t>(m), blob);
  put_vector(state.q, blob);
  put_vector(state.v, blob);
  put_vector(state.a, blob);
  put_vector(state.friction_anchors, blob);
  put_f64(state.end_a_element.controlled ? (state.end_a_element.whole_line ? 2.0 : 1.0) : 0.0, blob);
  put_f64(state.end_a_element.length, blob);
  put_f64(state.end_a_element.rate, blob);
}

std::size_t read_line_state(std::span<const std::uint8_t> bytes, const LineStateShape& shape,
                            TensionLineState& state) {
  if (bytes.size() < kHeaderSize)
    throw InputError(kObject, "", "is truncated: " + std::to_string(bytes.size()) + " bytes, no header");
  if (!std::equal(kMagic, kMagic + 4, bytes.begin()))
    throw InputError(kObject, "", "does not start with the magic \"CDLS\"");
  const std::uint32_t version = get_u32(bytes.data() + 4);
  if (version < kOldestLineStateFormatVersion || version > kLineStateFormatVersion)
    throw InputError(kObject, "", "has format version " + std::to_string(version) + ", this build reads " +
                                      std::to_string(kOldestLineStateFormatVersion) + " to " +
                                      std::to_string(kLineStateFormatVersion));
  const std::uint32_t n = get_u32(bytes.data() + 8), m = get_u32(bytes.data() + 12);
  if (n != static_cast<std::uint32_t>(shape.dofs) || m != static_cast<std::uint32_t>(shape.anchors))
    throw InputError(kObject, "", "holds " + std::to_string(n) + " DOFs and " + std::to_string(m) +
                                      " anchor values, the line needs " + std::to_string(shape.dofs) + " and " +
                                      std::to_string(shape.anchors));
  const std::size_t size = line_state_record_size(shape);
  if (bytes.size() < size)
    throw InputError(kObject, "", "is truncated: " + std::to_string(bytes.size()) + " of " + std::to_string(size) + " bytes");
  const std::uint8_t* p = bytes.data() + kHeaderSize;
  get_vector(p, shape.dofs, state.q);
  get_vector(p, shape.dofs, state.v);
  get_vector(p, shape.dofs, state.a);
  get_vector(p, shape.anchors, state.friction_anchors);
  const double controlled = get_f64(p), length = get_f64(p + 8), rate = get_f64(p + 16);
  const bool known_flag = controlled == 0.0 || controlled == 1.0 || (controlled == 2.0 && version >= 3);
  if (!known_flag || !std::isfinite(rate) || !std::isfinite(length) || (controlled != 0.0 && !(length > 0.0)))
    throw InputError(kObject, "", "holds an invalid commanded length (flag, length, rate)",
                     format_value(controlled) + ", " + format_value(length) + ", " + format_value(rate));
  state.end_a_element = {controlled != 0.0, length, rate, controlled == 2.0};
  return size;
}

std::vector<std::uint8_t> serialize_line_state(const TensionLineState& state) {
  std::vector<std::uint8_t> blob;
  write_line_state(state, blob);
  return blob;
}

TensionLineState deserialize_line_state(std::span<const std::uint8_t> blob, const LineStateShape& shape) {
  TensionLineState state;
  const std::size_t used = read_line_state(blob, shape, state);
  if (used != blob.size())
    throw InputError(kObject, "", "is followed by " + std::to_string(blob.size() - used) + " unread bytes");
  return state;
}

}  // namespace cabledyn::dynamics
