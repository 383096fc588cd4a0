// What a Model reports: the OUTPUTS channels, the static profile table, the per-line files and
// the statics JSON, evaluated from its committed state as plain data for io/.
// docs/outputs.md lists the channels and which are evaluated today.
#pragma once

#include <span>
#include <vector>

#include "cabledyn_core/io/channels.hpp"
#include "cabledyn_core/io/elements_table.hpp"
#include "cabledyn_core/io/output_files.hpp"
#include "cabledyn_core/io/statics_json.hpp"
#include "cabledyn_core/model/model.hpp"

namespace cabledyn::model {

/// The catalog the OUTPUTS tokens are checked against.
io::OutputCatalog output_catalog(const Model& model);

/// Refuses (InputError naming the deck line) any channel of a family this model cannot
/// evaluate yet: body and rod channels.
void require_evaluable(std::span<const io::ChannelSpec> channels);

/// The value of one channel at the model's committed state (SI, angles in degrees).
double channel_value(const Model& model, const io::ChannelSpec& channel);

/// Fills values (one per channel, resized) at the committed state.
void channel_values(const Model& model, std::span<const io::ChannelSpec> channels,
                    std::vector<double>& values);

/// Node tensions of a line as Ten<L>N<J>: interior nodes the mean of the two neighbouring
/// element tensions, end nodes the line-end force magnitude.
std::vector<double> node_tensions(const LineResult& line);
/// The same for a bending cable: interior nodes the length-weighted mean of the two
/// neighbouring element-mean axial forces.
std::vector<double> node_tensions(const HermiteLineResult& line);

/// The static profile rows of every line (static.out).
std::vector<io::StaticProfileLine> static_profile(const Model& model);

/// The element extrema of every bending cable at the committed state (.elements.out).
std::vector<io::ElementExtremaLine> element_extrema(const Model& model);

/// The statics JSON report.
io::StaticsReport statics_report(const Model& model);

}  // namespace cabledyn::model
