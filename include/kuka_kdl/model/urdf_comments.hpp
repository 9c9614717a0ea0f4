/// \file
/// \brief What a URDF's own XML comments say is not measured (kuka_kdl::model): the values they call ASSUMED
///        or INFERRED. The shipped kr16ks and kr6 say so of their effort limits, the KR 16 KS base column, the
///        KR 6's c4 and wrist speeds (urdf/README.md); the 3-D page marks each where it shows it.
#pragma once

#include <string>
#include <vector>

namespace kuka_kdl::model {

/// \brief One ASSUMED or INFERRED mark in a comment.
struct AssumedValue {
  std::string joint;     ///< the joint whose element holds the comment, or empty (a comment about the model)
  std::string quantity;  ///< the word before the mark in a joint's comment ("effort"), or empty
  std::string text;      ///< the comment's sentence that holds the mark, whitespace collapsed
};

/// \brief The values that the XML comments of \p urdf_text call ASSUMED or INFERRED (upper case): one per
///        mark, in document order (tinyxml2's comment nodes); a comment inside a <joint> element is that
///        joint's. Never throws: text that is not well-formed XML gives nothing.
std::vector<AssumedValue> assumedValues(const std::string& urdf_text);

}  // namespace kuka_kdl::model
