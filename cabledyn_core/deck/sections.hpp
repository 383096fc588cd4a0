// Section headers: which section a `---` record opens, or whether it closes the current one
// (docs/deck_format.md, "Section headers and aliases").
#pragma once

#include <string>
#include <string_view>

#include "cabledyn_core/deck/deck.hpp"

namespace cabledyn::deck {

struct HeaderMatch {
  enum class Result {
    kSection,  ///< opens `kind`
    kCloser,   ///< a bare dash rule, `END`, a name with `NEED` or `INPUT FILE`
    kUnknown,  ///< any other name: `unknown deck section "<NAME>"`
  };
  Result result{Result::kUnknown};
  SectionKind kind{SectionKind::kOptions};
  std::string name;  ///< the normalised name (header_name)
  /// kSection only: the text after a known name ("CHAIN STUDLESS 0.018M" of MoorDyn's
  /// "LINE TYPES Chain studless 0.018m"), empty for an exact name.
  std::string description;
};

/// Matches a header record's text against the accepted spellings.
HeaderMatch match_header(std::string_view record_text);

}  // namespace cabledyn::deck
