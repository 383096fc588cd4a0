#include "cabledyn_core/deck/sections.hpp"

#include <array>
#include <utility>

#include "cabledyn_core/deck/records.hpp"

namespace cabledyn::deck {
namespace {

struct Spelling {
  const char* name;
  SectionKind kind;
};

constexpr std::array kSpellings{
    Spelling{"LINE TYPES", SectionKind::kLineTypes},
    Spelling{"LINETYPES", SectionKind::kLineTypes},
    Spelling{"LINE DICTIONARY", SectionKind::kLineTypes},
    Spelling{"BODIES", SectionKind::kBodies},
    Spelling{"BODY", SectionKind::kBodies},
    Spelling{"BODY LIST", SectionKind::kBodies},        // MoorDyn v2
    Spelling{"BODY PROPERTIES", SectionKind::kBodies},  // MoorDyn v2
    Spelling{"ROD TYPES", SectionKind::kRodTypes},
    Spelling{"RODTYPES", SectionKind::kRodTypes},
    Spelling{"ROD DICTIONARY", SectionKind::kRodTypes},
    Spelling{"RODS", SectionKind::kRods},
    Spelling{"ROD LIST", SectionKind::kRods},
    Spelling{"ROD PROPERTIES", SectionKind::kRods},
    Spelling{"POINTS", SectionKind::kPoints},
    Spelling{"CONNECTION PROPERTIES", SectionKind::kPoints},
    Spelling{"POINT PROPERTIES", SectionKind::kPoints},
    Spelling{"CONNECTS", SectionKind::kPoints},
    Spelling{"POINT LIST", SectionKind::kPoints},       // MoorDyn v2
    Spelling{"NODE PROPERTIES", SectionKind::kPoints},  // MoorDyn v2
    Spelling{"LINES", SectionKind::kLines},
    Spelling{"LINE PROPERTIES", SectionKind::kLines},
    Spelling{"LINE LIST", SectionKind::kLines},  // MoorDyn v2
    Spelling{"SECTIONS", SectionKind::kSections},
    Spelling{"SYROPE IC", SectionKind::kSyropeIc},
    Spelling{"END CONNECTIONS", SectionKind::kEndConnections},
    Spelling{"END CONNECTION", SectionKind::kEndConnections},
    Spelling{"EQUIVALENT BUOYANCY", SectionKind::kEquivalentBuoyancy},
    Spelling{"EQUIVALENT SECTIONS", SectionKind::kEquivalentBuoyancy},
    Spelling{"BUOYANCY SECTIONS", SectionKind::kEquivalentBuoyancy},
    Spelling{"ATTACHMENTS", SectionKind::kAttachments},
    Spelling{"LINE ATTACHMENTS", SectionKind::kAttachments},
    Spelling{"CLUMPS", SectionKind::kAttachments},
    Spelling{"FAILURE", SectionKind::kFailure},
    Spelling{"FAILURES", SectionKind::kFailure},
    Spelling{"CONTROL", SectionKind::kControl},
    Spelling{"CONTROLS", SectionKind::kControl},
    Spelling{"TURBINES", SectionKind::kTurbines},
    Spelling{"TURBINE", SectionKind::kTurbines},
    Spelling{"EXTERNAL LOADS", SectionKind::kExternalLoads},
    Spelling{"EXTERNAL LOAD", SectionKind::kExternalLoads},
    Spelling{"OPTIONS", SectionKind::kOptions},
    Spelling{"SOLVER OPTIONS", SectionKind::kOptions},
    Spelling{"OUTPUTS", SectionKind::kOutputs},
    Spelling{"OUTPUT", SectionKind::kOutputs},
};

}  // namespace

HeaderMatch match_header(std::string_view record_text) {
  HeaderMatch match;
  match.name = header_name(record_text);
  if (match.name.empty() || match.name == "END" ||
      match.name.find("NEED") != std::string::npos ||
      match.name.find("INPUT FILE") != std::string::npos) {
    match.result = HeaderMatch::Result::kCloser;
    return match;
  }
  for (const Spelling& spelling : kSpellings) {
    if (match.name == spelling.name) {
      match.result = HeaderMatch::Result::kSection;
      match.kind = spelling.kind;
      return match;
    }
  }
  // Superset: a known name followed by a space and a description ("LINE TYPES Chain studless
  // 0.018m"), which MoorDyn v2 reads as that section (it looks for the name inside the
  // header). The longest known name wins, so "LINE TYPES X" is never "LINE ...".
  std::size_t longest = 0;
  for (const Spelling& spelling : kSpellings) {
    const std::string_view name = spelling.name;
    if (name.size() > longest && match.name.size() > name.size() + 1 &&
        match.name.compare(0, name.size(), name) == 0 && match.name[name.size()] == ' ') {
      longest = name.size();
      match.result = HeaderMatch::Result::kSection;
      match.kind = spelling.kind;
      match.description = match.name.substr(name.size() + 1);
    }
  }
  if (longest > 0) return match;
  match.result = HeaderMatch::Result::kUnknown;
  return match;
}

}  // namespace cabledyn::deck
