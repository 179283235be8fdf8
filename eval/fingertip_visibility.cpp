#include "eval/fingertip_visibility.hpp"

#include "datasets/core/error.hpp"

#include <fmt/format.h>
#include <fstream>
#include <sstream>

namespace hf::eval {

namespace {
// "<folder>/<frame number>": the image path of the annotation files ("./CVAR/P1/000000_depth.png")
// and the CVAR loader's frame id ("P1/000000") give the same key.
std::string key_of(const std::filesystem::path& image) {
  const std::string name = image.filename().string();
  return fmt::format("{}/{}", image.parent_path().filename().string(), name.substr(0, name.find_first_of("_.")));
}
}  // namespace

const FingertipFlags* FingertipVisibility::find(const std::string& frame_id) const {
  const auto it = frames.find(key_of(frame_id));
  return it == frames.end() ? nullptr : &it->second;
}

void read_fingertip_visibility(const std::filesystem::path& path, FingertipVisibility& into) {
  std::ifstream in(path);
  if (!in) throw Error(fmt::format("{}: cannot open", path.string()));
  const std::string folder = std::filesystem::absolute(path).parent_path().filename().string();
  std::string line;
  int line_no = 0;
  while (std::getline(in, line)) {
    ++line_no;
    std::istringstream ss(line);
    std::string name;
    if (!(ss >> name)) continue;
    std::array<std::string, 5> tok;
    FingertipFlags pinky_first{};
    for (int k = 0; k < 5; ++k) {
      if (!(ss >> tok[k]) || (tok[k] != "0" && tok[k] != "1"))
        throw Error(fmt::format("{}:{}: expected an image name and five 0/1 visibility flags", path.string(), line_no));
      pinky_first[k] = tok[k] == "1" ? 1 : 0;
    }
    std::string extra;
    if (ss >> extra)
      throw Error(fmt::format("{}:{}: more than five visibility flags ('{}')", path.string(), line_no, extra));
    FingertipFlags thumb_first{};
    for (int k = 0; k < 5; ++k) thumb_first[k] = pinky_first[4 - k];
    const std::string key = key_of(std::filesystem::path(folder) / name);
    if (!into.frames.emplace(key, thumb_first).second)
      throw Error(fmt::format("{}:{}: frame {} is listed twice", path.string(), line_no, key));
  }
}

}  // namespace hf::eval
