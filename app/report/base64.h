// RFC 4648 base64 (with padding), for data: URIs in self-contained HTML reports.
#pragma once

#include <string>
#include <string_view>

namespace hmloco::app {

std::string Base64Encode(std::string_view bytes);
// Throws std::invalid_argument on a character outside the alphabet or a bad length.
std::string Base64Decode(std::string_view text);

}  // namespace hmloco::app
