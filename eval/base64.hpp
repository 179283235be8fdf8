#pragma once
// Base64 (RFC 4648, standard alphabet, padded): how the HTML report embeds its PNG figures so that
// the page is one self-contained file.
#include <string>
#include <string_view>

namespace hf::eval {

std::string base64_encode(std::string_view bytes);

}  // namespace hf::eval
