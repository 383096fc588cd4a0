#include "cabledyn_core/model/model_checkpoint.hpp"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstring>
#include <limits>
#include <memory>
#include <string>

#include "cabledyn_core/base/errors.hpp"
#include "cabledyn_core/dynamics/line_state_io.hpp"

namespace cabledyn::model {
namespace {

constexpr std::uint8_t kMagic[4] = {'C', 'D', 'C', 'K'};
constexpr std::size_t kHeaderSize = 40;
constexpr std::size_t kChecksumSize = 8;
constexpr int kValuesPerPoint = 9;
constexpr int kStiffnessValues = 37;  // a 6 x 6 matrix and its dt
const char* const kObject = "checkpoint";

void put_u32(std::uint32_t value, std::vector<std::uint8_t>& out) {
  for (int k = 0; k < 4; ++k) out.push_back(static_cast<std::uint8_t>(value >> (8 * k)));
}
void put_u64(std::uint64_t value, std::vector<std::uint8_t>& out) {
  for (int k = 0; k < 8; ++k) out.push_back(static_cast<std::uint8_t>(value >> (8 * k)));
}
void put_f64(double value, std::vector<std::uint8_t>& out) { put_u64(std::bit_cast<std::uint64_t>(value), out); }

std::uint32_t get_u32(const std::uint8_t* p) {
  std::uint32_t value = 0;
  for (int k = 0; k < 4; ++k) value |= static_cast<std::uint32_t>(p[k]) << (8 * k);
  return value;
}
std::uint64_t get_u64(const std::uint8_t* p) {
  std::uint64_t value = 0;
  for (int k = 0; k < 8; ++k) value |= static_cast<std::uint64_t>(p[k]) << (8 * k);
  return value;
}
double get_f64(const std::uint8_t* p) { return std::bit_cast<double>(get_u64(p)); }

// The fingerprint hashes a canonical little-endian byte stream, so it does not depend on the
// host's endianness or struct padding.
class Fingerprint {
 public:
  void add(double value) { add_bits(std::bit_cast<std::uint64_t>(value), 8); }
  void add(int value) { add_bits(static_cast<std::uint32_t>(value), 4); }
  std::uint64_t value() const noexcept { return hash_; }

 private:
  void add_bits(std::uint64_t bits, int bytes) {
    std::array<std::uint8_t, 8> le{};
    for (int k = 0; k < bytes; ++k) le[k] = static_cast<std::uint8_t>(bits >> (8 * k));
    hash_ = fnv1a64(std::span<const std::uint8_t>(le.data(), static_cast<std::size_t>(bytes)), hash_);
  }
  std::uint64_t hash_{0xcbf29ce484222325ull};
};

// The committed motion of point k as the model uses it.
dynamics::EndMotion point_motion(const Model& model, std::size_t k) {
  // A point a host detachment added after the host motion started is a free point: its own.
  if (model.host_motion().active() && k < model.host_motion().point_count()) return model.host_motion().current(k);
  return model.points()[k].motion;
}

std::string mismatch(std::uint64_t expected, std::uint64_t found) {
  return std::to_string(found) + " does not match this model's " + std::to_string(expected);
}

}  // namespace

std::uint64_t fnv1a64(std::span<const std::uint8_t> bytes, std::uint64_t hash) noexcept {
  for (const std::uint8_t byte : bytes) {
    hash ^= byte;
    hash *= 0x100000001b3ull;
  }
  return hash;
}

std::uint64_t model_fingerprint(const Model& model) {
  const ModelSpec& spec = model.spec();
  Fingerprint f;
  // The points a host detachment appended are state (the detachment part), not the model.
  const std::size_t deck_points = spec.points.size() - model.host_detachments().size();
  f.add(static_cast<int>(deck_points));
  for (const PointSpec& point : std::span<const PointSpec>(spec.points.data(), deck_points)) {
    f.add(point.id);
    f.add(static_cast<int>(point.kind));
    for (int k = 0; k < 3; ++k) f.add(point.position[k]);
    if (point.kind == PointKind::kFree)
      for (double value : {point.params.mass, point.params.volume, point.params.drag_area,
                           point.params.added_mass_coefficient})
        f.add(value);
  }
  f.add(static_cast<int>(spec.lines.size()));
  for (const LineSpec& line : spec.lines) {
    f.add(line.id);
    f.add(line.end_a_point);
    f.add(line.end_b_point);
    f.add(static_cast<int>(line.sections.size()));
    for (const line::LineSection& section : line.sections) {
      const line::TensionLineType& type = section.type;
      for (double value : {type.diameter, type.mass_per_length, type.axial_stiffness, type.axial_damping,
                           type.cd_normal, type.cd_tangential, type.ca_normal, type.ca_tangential, section.length})
        f.add(value);
      f.add(section.segments);
    }
  }
  const env::Environment& environment = spec.environment;
  f.add(environment.gravity);
  f.add(environment.water_density);
  f.add(environment.water_depth.value_or(-1.0));
  f.add(environment.has_bathymetry() ? 1 : 0);
  f.add(environment.seabed_stiffness);
  f.add(environment.seabed_damping);
  f.add(environment.friction.mu_axial);
  f.add(environment.friction.mu_lateral);
  f.add(spec.rho_inf);
  f.add(spec.newton.relative_tolerance);
  f.add(spec.newton.absolute_tolerance);
  f.add(spec.newton.max_iterations);
  f.add(spec.newton.max_backtracks);
  // Bending cables (absent from the stream without them, as the FAILURE rows below).
  for (const HermiteLineResult& cable : model.hermite_lines()) {
    f.add(cable.id);
    f.add(static_cast<int>(cable.line->node_count()));
    for (const auto& element : cable.line->elements())
      for (double value : {element.params.unstretched_length, element.params.axial_stiffness,
                           element.params.bending_stiffness, element.params.axial_damping,
                           element.params.mass_per_length})
        f.add(value);
  }
  // FAILURE rows (absent from the stream without them, so other models keep their fingerprint).
  for (const FailureSpec& failure : spec.failures) {
    f.add(failure.id);
    f.add(failure.point);
    f.add(static_cast<int>(failure.lines.size()));
    for (const int line : failure.lines) f.add(line);
    f.add(failure.time);
    f.add(failure.tension);
  }
  return f.value();
}

namespace {
// The junction part: counts, free-point motions, counters, cached stiffnesses.
std::size_t junction_size(const Model::JunctionMemory& memory) {
  return 8 + memory.free_points.size() * kValuesPerPoint * 8 + 16 + memory.end_stiffness.size() * kStiffnessValues * 8;
}

// The FAILURE part (only in a model with FAILURE rows): the row count, then per row its state
// (0 not fired, 1 fired by FailTime, 2 by FailTen), its firing time and one tension per line.
std::size_t failure_size(const Model& model) {
  if (model.spec().failures.empty()) return 0;
  std::size_t size = 4;
  for (const FailureSpec& failure : model.spec().failures) size += 4 + 8 + 8 * failure.lines.size();
  return size;
}

void write_failures(const Model& model, std::vector<std::uint8_t>& out) {
  if (model.spec().failures.empty()) return;
  const std::vector<Model::FailureRecord> records = model.failure_records();
  put_u32(static_cast<std::uint32_t>(records.size()), out);
  for (const Model::FailureRecord& record : records) {
    put_u32(record.fired ? (record.by_tension ? 2u : 1u) : 0u, out);
    put_f64(record.time, out);
    for (const double tension : record.tensions) put_f64(tension, out);
  }
}

// Reads the FAILURE part at offset (advanced past it); validated, the model untouched.
std::vector<Model::FailureRecord> read_failures(const Model& model, std::span<const std::uint8_t> record,
                                                std::size_t body, std::size_t& offset) {
  std::vector<Model::FailureRecord> records = model.failure_records();
  if (records.empty()) return records;
  if (body - offset < failure_size(model)) throw InputError(kObject, "size", "ends before the FAILURE record");
  const std::uint32_t count = get_u32(record.data() + offset);
  offset += 4;
  if (count != records.size()) throw InputError(kObject, "FAILURE row count", mismatch(records.size(), count));
  for (Model::FailureRecord& row : records) {
    const std::uint32_t state = get_u32(record.data() + offset);
    if (state > 2) throw InputError(kObject, "FAILURE row state", "is not 0, 1 or 2", std::to_string(state));
    row.fired = state != 0;
    row.by_tension = state == 2;
    row.time = get_f64(record.data() + offset + 4);
    offset += 12;
    for (double& tension : row.tensions) {
      tension = get_f64(record.data() + offset);
      offset += 8;
    }
    if (row.fired && !std::isfinite(row.time)) throw InputError(kObject, "FAILURE firing time", "is not finite");
  }
  return records;
}

// The host-fluid part: the sampling-point count (0: the lines read no host field), then per
// point its published position and held sample, then the time the samples were held for.
constexpr int kValuesPerSample = 11;  // position 3, velocity 3, acceleration 3, surface, pressure
std::size_t host_fluid_size(const Model& model) {
  const env::HostFluidField* field = model.host_fluid();
  return 4 + (field ? field->point_count() * kValuesPerSample * 8 + 8 : 0);
}

// The part is the last before the checksum and ends with its count, so a restore finds it from
// the end whatever the parts before it hold, and format 3 is format 4 without it.
void write_host_fluid(const Model& model, std::vector<std::uint8_t>& out) {
  const env::HostFluidField* field = model.host_fluid();
  if (field) {
    for (std::size_t i = 0; i < field->point_count(); ++i) {
      const env::FluidSample& sample = field->sample_at(i);
      for (const Eigen::Vector3d* v : {&field->points()[i], &sample.velocity, &sample.acceleration})
        for (int c = 0; c < 3; ++c) put_f64((*v)[c], out);
      put_f64(sample.surface_z, out);
      put_f64(sample.dynamic_pressure, out);
    }
    put_f64(field->held_time(), out);
  }
  put_u32(field ? static_cast<std::uint32_t>(field->point_count()) : 0u, out);
}

// Reads the host-fluid part that ends at body (body moves to its start) into a copy of the
// model's field; validated, the model untouched. Null when the model reads no host field.
std::unique_ptr<env::HostFluidField> read_host_fluid(const Model& model, std::span<const std::uint8_t> record,
                                                     std::uint32_t version, std::size_t start, std::size_t& body) {
  if (version < 4) {  // formats 2 and 3 have no host-fluid part
    if (model.host_fluid())
      throw InputError(kObject, "format version",
                       "carries no host-sampled fluid: this model reads the host's node samples", std::to_string(version));
    return nullptr;
  }
  if (body - start < 4) throw InputError(kObject, "size", "ends before the host fluid record");
  const std::uint32_t count = get_u32(record.data() + body - 4);
  body -= 4;
  const env::HostFluidField* field = model.host_fluid();
  const std::size_t expected = field ? field->point_count() : 0;
  if (count != expected)
    throw InputError(kObject, "host fluid sampling points",
                     mismatch(expected, count) + (field ? "" : " (enable the host's node fluid fields before restoring)"));
  if (!field) return nullptr;
  if (body - start < count * kValuesPerSample * 8 + 8) throw InputError(kObject, "size", "ends inside the host fluid record");
  body -= count * kValuesPerSample * 8 + 8;
  std::size_t offset = body;
  auto copy = std::make_unique<env::HostFluidField>(*field);
  for (std::size_t i = 0; i < count; ++i) {
    double values[kValuesPerSample];
    for (double& value : values) {
      value = get_f64(record.data() + offset);
      offset += 8;
    }
    env::FluidSample sample;
    sample.velocity = Eigen::Vector3d(values + 3);
    sample.acceleration = Eigen::Vector3d(values + 6);
    sample.surface_z = values[9];
    sample.dynamic_pressure = values[10];
    copy->publish_point(i, Eigen::Vector3d(values));  // throws naming the point if not finite
    copy->set_sample(i, sample);
  }
  const double held = get_f64(record.data() + offset);
  offset += 8;
  require_finite(held, kObject, "host fluid sample time");
  copy->hold(held);
  return copy;
}
}  // namespace

namespace {
constexpr int kFluidSampleValues = 7;  // velocity, acceleration, waterline z
constexpr int kHermiteEndValues = 12;  // end force [A; B], connection moment [A; B]

// A bending cable with seabed friction carries its friction anchors (2 per node) after its
// state: the part exists only for such a cable (friction on finite-EI lines came after format
// 6, and no earlier library ran one, so every older record of a model still reads as before).
std::size_t hermite_anchor_count(const HermiteLineResult& cable) {
  return cable.line->has_friction() ? 2 * static_cast<std::size_t>(cable.line->node_count()) : 0;
}

// The part format 3 adds after the junction part: the bending cables, then the host's point
// fluid. Format 2 records end with the junction part.
std::size_t extension_size(const Model& model) {
  std::size_t size = 4;
  for (const HermiteLineResult& cable : model.hermite_lines())
    size += 4 + 8 * (4 * static_cast<std::size_t>(cable.line->dof_count()) + kHermiteEndValues +
                     hermite_anchor_count(cable));
  return size + 8 + 8 * kFluidSampleValues * model.points().size();
}

// The host-detachment part (format 5, after the header): the count, then per detachment the
// point, line and new point ids, the attachment slot, the time and the end tension.
constexpr std::size_t kDetachmentSize = 4 * 4 + 2 * 8;
std::size_t detachment_size(const Model& model) { return 4 + model.host_detachments().size() * kDetachmentSize; }

void write_detachments(const Model& model, std::vector<std::uint8_t>& out) {
  put_u32(static_cast<std::uint32_t>(model.host_detachments().size()), out);
  for (const Model::HostDetachment& d : model.host_detachments()) {
    put_u32(static_cast<std::uint32_t>(d.point), out);
    put_u32(static_cast<std::uint32_t>(d.line), out);
    put_u32(static_cast<std::uint32_t>(d.reserve_point), out);
    put_u32(static_cast<std::uint32_t>(d.attachment_slot), out);
    put_f64(d.time, out);
    put_f64(d.tension, out);
  }
}

// Reads the host-detachment part at offset (advanced past it); validated, the model untouched.
std::vector<Model::HostDetachment> read_detachments(std::span<const std::uint8_t> record, std::size_t body,
                                                    std::size_t& offset) {
  if (body - offset < 4) throw InputError(kObject, "size", "ends before the host detachment record");
  const std::uint32_t count = get_u32(record.data() + offset);
  offset += 4;
  if ((body - offset) / kDetachmentSize < count)
    throw InputError(kObject, "host detachment count", "is larger than the record holds", std::to_string(count));
  std::vector<Model::HostDetachment> detachments(count);
  for (Model::HostDetachment& d : detachments) {
    d.point = static_cast<int>(get_u32(record.data() + offset));
    d.line = static_cast<int>(get_u32(record.data() + offset + 4));
    d.reserve_point = static_cast<int>(get_u32(record.data() + offset + 8));
    d.attachment_slot = static_cast<int>(get_u32(record.data() + offset + 12));
    d.time = get_f64(record.data() + offset + 16);
    d.tension = get_f64(record.data() + offset + 24);
    offset += kDetachmentSize;
    if (!std::isfinite(d.time) || !std::isfinite(d.tension) || d.tension < 0.0)
      throw InputError(kObject, "host detachment of line " + std::to_string(d.line), "has a non-finite time or tension");
  }
  return detachments;
}

bool same_detachments(const std::vector<Model::HostDetachment>& a, const std::vector<Model::HostDetachment>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t k = 0; k < a.size(); ++k)
    if (a[k].point != b[k].point || a[k].line != b[k].line || a[k].reserve_point != b[k].reserve_point ||
        a[k].attachment_slot != b[k].attachment_slot || a[k].time != b[k].time || a[k].tension != b[k].tension)
      return false;
  return true;
}

// The free-body part (format 6, after the host EA; only in a model with free bodies, so a
// record of a model without them is laid out as format 5): the count, then per free Rigid6
// body its committed position, velocity, acceleration, rotation (row-major), omega and alpha.
constexpr int kValuesPerFreeBody = 24;
std::size_t free_body_size(const Model& model) {
  const std::size_t count = model.free_body_motions().size();
  return count == 0 ? 0 : 4 + 8 * kValuesPerFreeBody * count;
}

void write_free_bodies(const Model& model, std::vector<std::uint8_t>& out) {
  const std::vector<object::RigidMotion> motions = model.free_body_motions();
  if (motions.empty()) return;
  put_u32(static_cast<std::uint32_t>(motions.size()), out);
  for (const object::RigidMotion& m : motions) {
    for (const Eigen::Vector3d* v : {&m.position, &m.velocity, &m.acceleration})
      for (int c = 0; c < 3; ++c) put_f64((*v)[c], out);
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) put_f64(m.rotation(r, c), out);
    for (const Eigen::Vector3d* v : {&m.omega, &m.alpha})
      for (int c = 0; c < 3; ++c) put_f64((*v)[c], out);
  }
}

// Reads the free-body part at offset (advanced past it); validated, the model untouched.
std::vector<object::RigidMotion> read_free_bodies(const Model& model, std::span<const std::uint8_t> record,
                                                  std::uint32_t version, std::size_t body, std::size_t& offset) {
  const std::size_t expected = model.free_body_motions().size();
  if (expected == 0) return {};
  if (version < 6)
    throw InputError(kObject, "format version", "carries no free-body state: this model has free Rigid6 bodies",
                     std::to_string(version));
  if (body - offset < 4) throw InputError(kObject, "size", "ends before the free-body record");
  const std::uint32_t count = get_u32(record.data() + offset);
  offset += 4;
  if (count != expected) throw InputError(kObject, "free body count", mismatch(expected, count));
  if (body - offset < 8 * kValuesPerFreeBody * static_cast<std::size_t>(count))
    throw InputError(kObject, "size", "ends inside the free-body record");
  std::vector<object::RigidMotion> motions(count);
  for (object::RigidMotion& m : motions) {
    for (Eigen::Vector3d* v : {&m.position, &m.velocity, &m.acceleration})
      for (int c = 0; c < 3; ++c, offset += 8) (*v)[c] = get_f64(record.data() + offset);
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c, offset += 8) m.rotation(r, c) = get_f64(record.data() + offset);
    for (Eigen::Vector3d* v : {&m.omega, &m.alpha})
      for (int c = 0; c < 3; ++c, offset += 8) (*v)[c] = get_f64(record.data() + offset);
    if (!m.position.allFinite() || !m.velocity.allFinite() || !m.acceleration.allFinite() ||
        !m.rotation.allFinite() || !m.omega.allFinite() || !m.alpha.allFinite())
      throw InputError(kObject, "free body motion", "is not finite");
  }
  return motions;
}

std::size_t record_size(const Model& model, std::uint32_t version) {
  std::size_t size = kHeaderSize + model.points().size() * kValuesPerPoint * 8 + kChecksumSize +
                     failure_size(model) + (version >= 4 ? host_fluid_size(model) : 0) +
                     junction_size(model.junction_memory());
  for (const LineResult& line : model.lines())
    size += dynamics::line_state_record_size(dynamics::line_state_shape(*line.line));
  if (version >= 5) size += 8 * model.lines().size() + detachment_size(model);  // host EA, detachments
  if (version >= 6) size += free_body_size(model);
  return version >= 3 ? size + extension_size(model) : size;
}

void write_extension(const Model& model, std::vector<std::uint8_t>& out) {
  put_u32(static_cast<std::uint32_t>(model.hermite_lines().size()), out);
  for (int k = 0; k < static_cast<int>(model.hermite_lines().size()); ++k) {
    const Model::HermiteMemory memory = model.hermite_memory(k);
    put_u32(static_cast<std::uint32_t>(memory.state.q.size()), out);
    for (const Eigen::VectorXd* v : {&memory.state.q, &memory.state.v, &memory.state.a, &memory.state.force})
      for (Eigen::Index i = 0; i < v->size(); ++i) put_f64((*v)[i], out);
    const std::size_t anchors = hermite_anchor_count(model.hermite_lines()[k]);
    for (std::size_t i = 0; i < anchors; ++i)
      put_f64(i < static_cast<std::size_t>(memory.state.friction_anchors.size()) ? memory.state.friction_anchors[i] : 0.0, out);
    for (int i = 0; i < 6; ++i) put_f64(memory.end_force[i], out);
    for (int i = 0; i < 6; ++i) put_f64(memory.end_moment[i], out);
  }
  const Model::HostPointFluid& fluid = model.host_point_fluid();
  put_f64(fluid.density, out);
  for (const env::FluidSample& sample : fluid.samples) {
    for (int c = 0; c < 3; ++c) put_f64(sample.velocity[c], out);
    for (int c = 0; c < 3; ++c) put_f64(sample.acceleration[c], out);
    put_f64(sample.surface_z, out);
  }
}

// What the extension holds, parsed and validated; the model untouched.
struct Extension {
  std::vector<Model::HermiteMemory> cables;
  Model::HostPointFluid fluid;
};

Extension read_extension(const Model& model, std::span<const std::uint8_t> record, std::size_t offset,
                         std::size_t end) {
  Extension out;
  if (end - offset != extension_size(model))
    throw InputError(kObject, "size", "of the bending-cable and point-fluid record does not match this model's");
  const std::uint32_t count = get_u32(record.data() + offset);
  offset += 4;
  if (count != model.hermite_lines().size())
    throw InputError(kObject, "bending cable count", mismatch(model.hermite_lines().size(), count));
  for (int k = 0; k < static_cast<int>(count); ++k) {
    Model::HermiteMemory memory = model.hermite_memory(k);
    const std::uint32_t dofs = get_u32(record.data() + offset);
    offset += 4;
    if (dofs != memory.state.q.size())
      throw InputError(kObject, "DOF count of bending cable " + std::to_string(model.hermite_lines()[k].id),
                       mismatch(memory.state.q.size(), dofs));
    for (Eigen::VectorXd* v : {&memory.state.q, &memory.state.v, &memory.state.a, &memory.state.force}) {
      v->resize(dofs);
      for (std::uint32_t i = 0; i < dofs; ++i, offset += 8) (*v)[i] = get_f64(record.data() + offset);
      if (!v->allFinite())
        throw InputError(kObject, "state of bending cable " + std::to_string(model.hermite_lines()[k].id),
                         "is not finite");
    }
    const std::size_t anchors = hermite_anchor_count(model.hermite_lines()[k]);
    memory.state.friction_anchors.resize(static_cast<Eigen::Index>(anchors));
    for (std::size_t i = 0; i < anchors; ++i, offset += 8) memory.state.friction_anchors[i] = get_f64(record.data() + offset);
    if (!memory.state.friction_anchors.allFinite())
      throw InputError(kObject, "friction anchors of bending cable " + std::to_string(model.hermite_lines()[k].id),
                       "are not finite");
    for (int i = 0; i < 6; ++i, offset += 8) memory.end_force[i] = get_f64(record.data() + offset);
    for (int i = 0; i < 6; ++i, offset += 8) memory.end_moment[i] = get_f64(record.data() + offset);
    out.cables.push_back(std::move(memory));
  }
  out.fluid.density = get_f64(record.data() + offset);
  offset += 8;
  if (!(out.fluid.density >= 0.0) || !std::isfinite(out.fluid.density))
    throw InputError(kObject, "point fluid density", "must be finite and >= 0", format_value(out.fluid.density));
  out.fluid.samples.resize(model.points().size());
  for (env::FluidSample& sample : out.fluid.samples) {
    for (int c = 0; c < 3; ++c, offset += 8) sample.velocity[c] = get_f64(record.data() + offset);
    for (int c = 0; c < 3; ++c, offset += 8) sample.acceleration[c] = get_f64(record.data() + offset);
    sample.surface_z = get_f64(record.data() + offset);
    offset += 8;
    if (!sample.velocity.allFinite() || !sample.acceleration.allFinite() || !std::isfinite(sample.surface_z))
      throw InputError(kObject, "point fluid sample", "is not finite");
  }
  return out;
}
}  // namespace

std::size_t checkpoint_size(const Model& model) { return record_size(model, kCheckpointFormatVersion); }

std::vector<std::uint8_t> save_state(const Model& model) {
  std::vector<std::uint8_t> out;
  out.reserve(checkpoint_size(model));
  out.insert(out.end(), std::begin(kMagic), std::end(kMagic));
  put_u32(kCheckpointFormatVersion, out);
  put_u64(checkpoint_size(model), out);
  put_u64(model_fingerprint(model), out);
  put_f64(model.time(), out);
  put_u32(static_cast<std::uint32_t>(model.points().size()), out);
  put_u32(static_cast<std::uint32_t>(model.lines().size()), out);
  write_detachments(model, out);
  for (std::size_t k = 0; k < model.points().size(); ++k) {
    const dynamics::EndMotion motion = point_motion(model, k);
    for (const Eigen::Vector3d* v : {&motion.position, &motion.velocity, &motion.acceleration})
      for (int c = 0; c < 3; ++c) put_f64((*v)[c], out);
  }
  for (const LineResult& line : model.lines()) dynamics::write_line_state(*line.state, out);
  for (const LineResult& line : model.lines()) put_f64(line.line->host_axial_stiffness(), out);
  write_free_bodies(model, out);
  write_failures(model, out);
  const Model::JunctionMemory memory = model.junction_memory();
  put_u32(static_cast<std::uint32_t>(memory.free_points.size()), out);
  put_u32(static_cast<std::uint32_t>(memory.end_stiffness.size()), out);
  for (const dynamics::EndMotion& motion : memory.free_points)
    for (const Eigen::Vector3d* v : {&motion.position, &motion.velocity, &motion.acceleration})
      for (int c = 0; c < 3; ++c) put_f64((*v)[c], out);
  put_u32(static_cast<std::uint32_t>(memory.steps_since_refresh), out);
  put_u32(static_cast<std::uint32_t>(memory.last_iterations), out);
  put_u64(static_cast<std::uint64_t>(memory.steps), out);
  for (std::size_t j = 0; j < memory.end_stiffness.size(); ++j) {
    for (int k = 0; k < 36; ++k) put_f64(memory.end_stiffness[j].data()[k], out);
    put_f64(memory.end_stiffness_dt[j], out);
  }
  write_extension(model, out);
  write_host_fluid(model, out);
  put_u64(fnv1a64(out), out);
  return out;
}

namespace {
// The junction part of a record (after the line and FAILURE parts), then the whole state into
// the model. Throws before changing anything but the model's failure state (the caller's).
void read_junction_and_apply(Model& model, std::span<const std::uint8_t> record, std::size_t body, std::size_t offset,
                             std::uint32_t version, double time, const std::vector<dynamics::EndMotion>& motions,
                             const std::vector<dynamics::TensionLineState>& states,
                             const std::vector<double>& host_axial_stiffness) {
  // Format 3 carries the bending cables and the host's point fluid after the junction part.
  const std::size_t extension = version >= 3 ? extension_size(model) : 0;
  if (body - offset < extension) throw InputError(kObject, "size", "ends before the bending-cable record");
  const std::size_t record_end = body;
  body -= extension;
  const auto lines = static_cast<std::uint32_t>(states.size());
  Model::JunctionMemory memory = model.junction_memory();
  if (body - offset < 8) throw InputError(kObject, "size", "ends before the junction record");
  const std::uint32_t free_count = get_u32(record.data() + offset), system_count = get_u32(record.data() + offset + 4);
  offset += 8;
  if (free_count != memory.free_points.size())
    throw InputError(kObject, "free point count", mismatch(memory.free_points.size(), free_count));
  if (system_count != memory.end_stiffness.size())
    throw InputError(kObject, "system line count", mismatch(memory.end_stiffness.size(), system_count));
  if (body - offset != junction_size(memory) - 8)
    throw InputError(kObject, "size", "of the junction record does not match this model's");
  for (dynamics::EndMotion& motion : memory.free_points) {
    for (Eigen::Vector3d* v : {&motion.position, &motion.velocity, &motion.acceleration})
      for (int c = 0; c < 3; ++c, offset += 8) (*v)[c] = get_f64(record.data() + offset);
    if (!motion.position.allFinite() || !motion.velocity.allFinite() || !motion.acceleration.allFinite())
      throw InputError(kObject, "free point motion", "is not finite");
  }
  memory.steps_since_refresh = static_cast<int>(get_u32(record.data() + offset));
  memory.last_iterations = static_cast<int>(get_u32(record.data() + offset + 4));
  memory.steps = static_cast<long>(get_u64(record.data() + offset + 8));
  offset += 16;
  for (std::size_t j = 0; j < memory.end_stiffness.size(); ++j) {
    for (int k = 0; k < 36; ++k, offset += 8) memory.end_stiffness[j].data()[k] = get_f64(record.data() + offset);
    memory.end_stiffness_dt[j] = get_f64(record.data() + offset);
    offset += 8;
  }
  if (offset != body) throw InputError(kObject, "size", "has trailing bytes after the junction record");
  Extension parsed;
  if (version >= 3) {
    parsed = read_extension(model, record, body, record_end);
  } else {
    // Format 2 predates bending cables in a checkpoint and the host's point fluid (off).
    if (!model.hermite_lines().empty())
      throw InputError(kObject, "format version", "2 carries no bending cables: this model has finite-EI lines",
                       std::to_string(version));
    parsed.fluid.samples.assign(model.points().size(), env::FluidSample{});
  }
  require_finite(time, kObject, "model time");
  for (std::size_t k = 0; k < motions.size(); ++k)
    for (const Eigen::Vector3d* v : {&motions[k].position, &motions[k].velocity, &motions[k].acceleration})
      if (!v->allFinite()) throw InputError(kObject, "motion of point index " + std::to_string(k), "is not finite");

  model.set_time(time);
  if (model.host_motion().active())
    for (std::size_t k = 0; k < std::min(motions.size(), model.host_motion().point_count()); ++k)
      model.host_motion().set_current(k, motions[k]);
  for (std::uint32_t k = 0; k < lines; ++k) dynamics::assign_state(states[k], model.committed_state(static_cast<int>(k)));
  model.set_junction_memory(memory);
  for (std::size_t k = 0; k < parsed.cables.size(); ++k) model.set_hermite_memory(static_cast<int>(k), parsed.cables[k]);
  model.set_host_point_fluid(std::move(parsed.fluid));
  // A host's whole-line length laws follow the committed commands; its EA the host-EA part.
  std::vector<line::ElementLength> commands;
  std::vector<std::string> names;
  for (std::uint32_t k = 0; k < lines; ++k) {
    commands.push_back(states[k].end_a_element);
    names.push_back("line " + std::to_string(model.lines()[k].id));
  }
  model.line_control().restore_length_laws(commands, names, time);
  for (std::uint32_t k = 0; k < lines; ++k) model.set_line_axial_stiffness(static_cast<int>(k), host_axial_stiffness[k]);
  model.refresh();
}
}  // namespace

namespace {
// The rest of a restore once the record's host detachments are the model's.
void restore_after_detachments(Model& model, std::span<const std::uint8_t> record, std::uint32_t version,
                               std::size_t body, std::size_t offset);
}  // namespace

void restore_state(Model& model, std::span<const std::uint8_t> record) {
  if (record.size() < kHeaderSize + kChecksumSize)
    throw InputError(kObject, "size", "is too short for a checkpoint header (truncated?)",
                     std::to_string(record.size()) + " bytes");
  if (std::memcmp(record.data(), kMagic, 4) != 0)
    throw InputError(kObject, "magic", "is not \"CDCK\": this buffer is not a CableDyn checkpoint");
  const std::uint32_t version = get_u32(record.data() + 4);
  if (version < kOldestCheckpointFormatVersion || version > kCheckpointFormatVersion)
    throw InputError(kObject, "format version", "is not supported (this library reads versions " +
                                                    std::to_string(kOldestCheckpointFormatVersion) + " to " +
                                                    std::to_string(kCheckpointFormatVersion) + ")",
                     std::to_string(version));
  const std::uint64_t stated = get_u64(record.data() + 8);
  if (stated != record.size())
    throw InputError(kObject, "size", "differs from the size its header states (truncated or padded?)",
                     std::to_string(record.size()) + " bytes, header says " + std::to_string(stated));
  const std::size_t body = record.size() - kChecksumSize;
  const std::uint64_t checksum = get_u64(record.data() + body);
  if (checksum != fnv1a64(record.first(body)))
    throw InputError(kObject, "checksum", "does not match its content (the buffer is corrupted)");
  const std::uint64_t fingerprint = get_u64(record.data() + 16);
  if (fingerprint != model_fingerprint(model))
    throw InputError(kObject, "model fingerprint",
                     "is that of another model (a checkpoint restores only into a model of the same deck)");
  // Format 5: the host's detachments, replayed first (they add points); undone on failure.
  std::size_t offset = kHeaderSize;
  const std::vector<Model::HostDetachment> previous_detachments = model.host_detachments();
  const std::vector<Model::HostDetachment> detachments =
      version >= 5 ? read_detachments(record, body, offset) : std::vector<Model::HostDetachment>{};
  const bool replay = !same_detachments(detachments, previous_detachments);
  // A replay rebuilds the free points: their committed motions and point fluid are put back too.
  const Model::JunctionMemory previous_memory = model.junction_memory();
  const Model::HostPointFluid previous_point_fluid = model.host_point_fluid();
  try {
    if (replay) model.set_host_detachments(detachments);
    restore_after_detachments(model, record, version, body, offset);
  } catch (...) {
    if (replay) {
      model.set_host_detachments(previous_detachments);
      model.set_junction_memory(previous_memory);
      model.set_host_point_fluid(previous_point_fluid);
      model.refresh();
    }
    throw;
  }
}

namespace {
void restore_after_detachments(Model& model, std::span<const std::uint8_t> record, std::uint32_t version,
                               std::size_t body, std::size_t offset) {
  const std::size_t expected_size = record_size(model, version);
  const std::uint32_t points = get_u32(record.data() + 32), lines = get_u32(record.data() + 36);
  if (points != model.points().size())
    throw InputError(kObject, "point count", mismatch(model.points().size(), points));
  if (lines != model.lines().size())
    throw InputError(kObject, "line count", mismatch(model.lines().size(), lines));
  // With FAILURE rows the junction part's size follows the record's fired rows, and the
  // host-fluid part names its own mismatch: the whole size is checked after them (below); the
  // parts between are read with bounds.
  const bool failures = !model.spec().failures.empty();
  if (record.size() < offset + points * kValuesPerPoint * 8 + kChecksumSize)
    throw InputError(kObject, "size", mismatch(expected_size, record.size()));

  // Parse everything into temporaries first: the model changes only when all of it is valid.
  std::vector<dynamics::EndMotion> motions(points);
  for (dynamics::EndMotion& motion : motions)
    for (Eigen::Vector3d* v : {&motion.position, &motion.velocity, &motion.acceleration})
      for (int c = 0; c < 3; ++c, offset += 8) (*v)[c] = get_f64(record.data() + offset);
  std::vector<dynamics::TensionLineState> states(lines);
  for (std::uint32_t k = 0; k < lines; ++k) {
    const auto shape = dynamics::line_state_shape(*model.lines()[k].line);
    offset += dynamics::read_line_state(record.subspan(offset, body - offset), shape, states[k]);
  }
  // Format 5: the EA a host set on each line (NaN: the deck's); older records: the deck's.
  std::vector<double> host_axial_stiffness(lines, std::numeric_limits<double>::quiet_NaN());
  if (version >= 5) {
    if (body - offset < 8 * static_cast<std::size_t>(lines)) throw InputError(kObject, "size", "ends before the host EA record");
    for (std::uint32_t k = 0; k < lines; ++k, offset += 8) {
      const double value = get_f64(record.data() + offset);
      if (!std::isnan(value) && !(std::isfinite(value) && value > 0.0))
        throw InputError(kObject, "host EA of line " + std::to_string(model.lines()[k].id), "is not NaN or positive",
                         format_value(value));
      host_axial_stiffness[k] = value;
    }
  }
  const std::vector<object::RigidMotion> free_bodies = read_free_bodies(model, record, version, body, offset);
  const std::vector<Model::FailureRecord> failure_records = read_failures(model, record, body, offset);
  // The host-fluid part is the record's last: what is before it parses as format 3.
  std::size_t body_before_fluid = body;
  const std::unique_ptr<env::HostFluidField> host_fluid =
      read_host_fluid(model, record, version, offset, body_before_fluid);
  if (!failures && record.size() != expected_size)
    throw InputError(kObject, "size", mismatch(expected_size, record.size()));
  // The fired rows set which line ends sit on which points, and so the junction part's layout:
  // they are replayed now and undone if the rest of the record does not fit.
  const std::vector<Model::FailureRecord> previous_failures = model.failure_records();
  const Model::JunctionMemory previous_memory = model.junction_memory();
  const std::vector<object::RigidMotion> previous_bodies = model.free_body_motions();
  if (failures) model.set_failure_records(failure_records);
  // The host field goes in before the state is refreshed (the refresh reads it); the lines
  // hold it by address, so it is assigned in place and assigned back on failure.
  std::unique_ptr<env::HostFluidField> previous_fluid;
  if (host_fluid) {
    previous_fluid = std::make_unique<env::HostFluidField>(*model.host_fluid());
    *model.host_fluid() = *host_fluid;
  }
  try {
    if (failures && record.size() != record_size(model, version))
      throw InputError(kObject, "size", mismatch(record_size(model, version), record.size()));
    model.set_free_body_motions(free_bodies);  // before the refresh that ends the apply
    read_junction_and_apply(model, record, body_before_fluid, offset, version, get_f64(record.data() + 24), motions,
                            states, host_axial_stiffness);
  } catch (...) {
    if (previous_fluid) *model.host_fluid() = *previous_fluid;
    model.set_free_body_motions(previous_bodies);
    if (failures) {
      model.set_failure_records(previous_failures);
      model.set_junction_memory(previous_memory);
    }
    throw;
  }
}

}  // namespace

}  // namespace cabledyn::model
