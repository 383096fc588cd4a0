#include "cabledyn_core/io/elements_table.hpp"

#include <cmath>

#include "cabledyn_core/io/fortran_format.hpp"
#include "cabledyn_core/io/table_writer.hpp"

namespace cabledyn::io {

std::string elements_table_title() {
  return "CableDyn continuous Hermite-element extrema (public order End A -> End B)";
}

void write_elements_table(const std::string& path, std::span<const ElementExtremaLine> lines) {
  static const std::vector<std::string> kHeader{
      "LineID",          "Element",          "ReferenceArcStart",     "ReferenceArcEnd",
      "PeakXi",          "PeakReferenceArc", "PeakCurvature",         "BendMomentAtPeak",
      "MinimumAxialResultant", "MinimumXi",  "MaximumAxialResultant", "MaximumXi"};
  static const std::vector<std::string> kUnits{"(-)", "(-)", "(m)",   "(m)",   "(-)", "(m)",
                                               "(1/m)", "(N.m)", "(N)", "(-)", "(N)", "(-)"};
  const auto values_of = [](const ElementExtremaRow& row) {
    const double peak_arc = row.arc_start + row.peak_xi * (row.arc_end - row.arc_start);
    return std::vector<double>{row.arc_start,     row.arc_end,       row.peak_xi,
                               peak_arc,          row.peak_curvature, row.bend_moment_at_peak,
                               row.minimum_axial, row.minimum_xi,    row.maximum_axial,
                               row.maximum_xi};
  };
  // Check everything first: the file is written whole or not at all.
  for (const ElementExtremaLine& line : lines)
    for (std::size_t e = 0; e < line.elements.size(); ++e) {
      const std::vector<double> values = values_of(line.elements[e]);
      for (std::size_t k = 0; k < values.size(); ++k)
        if (!std::isfinite(values[k]))
          require_finite_output(values[k], path,
                                "line " + std::to_string(line.line_id) + " element " + std::to_string(e + 1),
                                kHeader[k + 2], "the file is not written");
    }

  std::string text = elements_table_title() + "\n";
  append_tab_line(text, kHeader);
  append_tab_line(text, kUnits);
  for (const ElementExtremaLine& line : lines)
    for (std::size_t e = 0; e < line.elements.size(); ++e) {
      append_i0(text, line.line_id);
      text += '\t';
      append_i0(text, static_cast<long long>(e + 1));
      for (const double value : values_of(line.elements[e])) {
        text += '\t';
        append_real(text, value, kValueFormat);
      }
      text += '\n';
    }
  OutputFile file(path);
  file.write(text);
  file.close();
}

}  // namespace cabledyn::io
