#pragma once
// XML escaping of attribute values and text for the VTK XML writers (VTU, PVD).
#include <string>

namespace wcmps::output {

/// The text with & < > " ' replaced by their XML entities.
std::string xml_escape(const std::string& text);

}  // namespace wcmps::output
