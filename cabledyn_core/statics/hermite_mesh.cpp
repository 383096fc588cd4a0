#include "cabledyn_core/statics/hermite_mesh.hpp"

#include <algorithm>
#include <cmath>

#include "cabledyn_core/base/errors.hpp"
#include "cabledyn_core/line/hermite_element.hpp"

namespace cabledyn::statics {
namespace {

// A refinement factor above this (elements 1/4096 of the deck's) is not a mesh the statics
// could solve in its budget: the caller reports the mesh instead.
constexpr int kLargestFactor = 4096;

std::vector<double> lengths_of(const line::HermiteSection& section) {
  if (!section.element_lengths.empty()) return section.element_lengths;
  return std::vector<double>(section.segments, section.length / section.segments);
}

void set_lengths(line::HermiteSection& section, std::vector<double> lengths) {
  section.segments = static_cast<int>(lengths.size());
  section.element_lengths = std::move(lengths);
}

}  // namespace

double bending_length(const line::HermiteElementData& element) {
  const double w = std::abs(element.submerged_weight);
  if (!(w > 0.0)) return HUGE_VAL;
  return std::cbrt(element.params.bending_stiffness / w);
}

int refinement_factor(const line::HermiteLine& line) {
  int factor = 1;
  for (const line::HermiteElementData& element : line.elements()) {
    const double limit = 0.5 * bending_length(element);
    while (factor < kLargestFactor && element.params.unstretched_length / factor > limit) factor *= 2;
  }
  return factor;
}

std::vector<line::HermiteSection> refined_sections(const std::vector<line::HermiteSection>& sections, int factor) {
  std::vector<line::HermiteSection> out = sections;
  for (line::HermiteSection& section : out) {
    if (section.element_lengths.empty()) {
      section.segments *= factor;
      continue;
    }
    std::vector<double> lengths;
    for (double length : section.element_lengths)
      for (int k = 0; k < factor; ++k) lengths.push_back(length / factor);
    set_lengths(section, std::move(lengths));
  }
  return out;
}

std::vector<line::HermiteSection> graded_sections(const std::vector<line::HermiteSection>& sections, int end,
                                                  double first_length, double ratio) {
  std::vector<line::HermiteSection> out = sections;
  line::HermiteSection& section = end == 0 ? out.front() : out.back();
  std::vector<double> lengths = lengths_of(section);
  if (end == 1) std::reverse(lengths.begin(), lengths.end());  // work from the graded end
  const double base = lengths.front();
  if (!(first_length < base) || !(ratio > 1.0)) return out;
  // The geometric run from the end, then the rest of the section in equal elements <= base.
  std::vector<double> graded;
  double used = 0.0;
  for (double h = first_length; h < base && used + h < section.length; h *= ratio) {
    graded.push_back(h);
    used += h;
  }
  const double rest = section.length - used;
  if (rest > 0.0) {
    const int count = std::max(1, static_cast<int>(std::ceil(rest / base - 1e-9)));
    for (int k = 0; k < count; ++k) graded.push_back(rest / count);
  }
  if (end == 1) std::reverse(graded.begin(), graded.end());
  set_lengths(section, std::move(graded));
  return out;
}

std::vector<line::HermiteSection> split_sections(const line::HermiteLine& line, const std::vector<int>& elements) {
  std::vector<bool> split(line.element_count(), false);
  for (int e : elements)
    if (e >= 0 && e < line.element_count()) split[e] = true;
  std::vector<line::HermiteSection> out = line.sections();
  int e = 0;
  for (line::HermiteSection& section : out) {
    std::vector<double> lengths;
    for (double length : lengths_of(section)) {
      if (split[e]) {
        lengths.push_back(0.5 * length);
        lengths.push_back(0.5 * length);
      } else {
        lengths.push_back(length);
      }
      ++e;
    }
    set_lengths(section, std::move(lengths));
  }
  return out;
}

std::vector<line::HermiteSection> coarsened_sections(const std::vector<line::HermiteSection>& sections) {
  std::vector<line::HermiteSection> out = sections;
  for (line::HermiteSection& section : out) {
    section.element_lengths.clear();
    section.segments = std::max(1, (section.segments + 1) / 2);
  }
  return out;
}

std::unique_ptr<line::HermiteLine> line_on(const line::HermiteLine& like,
                                           const std::vector<line::HermiteSection>& sections) {
  return std::make_unique<line::HermiteLine>(like.name(), sections, like.environment(), like.quadrature(),
                                             like.attachment_set());
}

Eigen::VectorXd prolong_state(const line::HermiteLine& from, const Eigen::VectorXd& q_from,
                              const line::HermiteLine& to) {
  const std::vector<double>& arc_from = from.node_arc_length();
  const std::vector<double>& arc_to = to.node_arc_length();
  const double total = from.unstretched_length();
  if (std::abs(total - to.unstretched_length()) > 1e-9 * total)
    throw InputError(to.name(), "remeshed state", "the two meshes differ in unstretched length",
                     format_value(to.unstretched_length()));
  Eigen::VectorXd q(to.dof_count());
  const double match = 1e-12 * total;  // a node of both meshes, to round-off
  for (int i = 0; i < to.node_count(); ++i) {
    const double s = std::clamp(arc_to[i], 0.0, total);
    const auto it = std::lower_bound(arc_from.begin(), arc_from.end(), s - match);
    const int j = static_cast<int>(it - arc_from.begin());
    if (j < from.node_count() && std::abs(arc_from[j] - s) <= match) {
      q.segment<6>(6 * i) = q_from.segment<6>(6 * j);
      continue;
    }
    const int e = std::clamp(j - 1, 0, from.element_count() - 1);
    const double L0 = from.elements()[e].params.unstretched_length;
    const double xi = std::clamp((s - arc_from[e]) / L0, 0.0, 1.0);
    const line::HermiteShapes shapes = line::hermite_shapes(xi, L0);
    const line::Vec12 qe = from.element_dofs(q_from, e);
    q.segment<3>(6 * i) = line::hermite_combine(shapes.h, qe);
    q.segment<3>(6 * i + 3) = line::hermite_combine(shapes.d1, qe) / L0;
  }
  // The ends exactly (held positions and end tangents).
  q.head<6>() = q_from.head<6>();
  q.tail<6>() = q_from.tail<6>();
  return q;
}

}  // namespace cabledyn::statics
