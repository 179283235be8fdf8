#include "eval/fingertip_visibility.hpp"

#include "datasets/core/error.hpp"
#include "datasets/cvar_labels.hpp"
#include "datasets/label_text.hpp"

#include <fmt/format.h>

namespace hf::eval {

namespace fs = std::filesystem;

namespace {
// "<folder>/<frame number>": the image path of the annotation files ("./CVAR/P1/000000_depth.png")
// and the CVAR loader's frame id ("P1/000000") give the same key.
std::string key_of(const fs::path& image) {
  const std::string name = image.filename().string();
  return fmt::format("{}/{}", image.parent_path().filename().string(), name.substr(0, name.find_first_of("_.")));
}
}  // namespace

const FingertipFlags* FingertipVisibility::find(const std::string& frame_id) const {
  const auto it = frames.find(key_of(frame_id));
  return it == frames.end() ? nullptr : &it->second;
}

void read_fingertip_visibility(const fs::path& path, FingertipVisibility& into) {
  const std::string folder = fs::absolute(path).parent_path().filename().string();
  for (const datasets::CvarFingertipVisibility& v : datasets::parse_cvar_fingertip_visibility(datasets::read_text_file(path), path.string(), folder)) {
    FingertipFlags thumb_first{};
    for (int k = 0; k < 5; ++k) thumb_first[k] = v.visible[4 - k];
    const std::string key = key_of(fs::path(folder) / v.image_name);
    if (!into.frames.emplace(key, thumb_first).second)
      throw core::Error(fmt::format("{}:{}: frame {} is listed twice", path.string(), v.line_number, key));
  }
}

}  // namespace hf::eval
