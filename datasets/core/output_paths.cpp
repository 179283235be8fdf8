#include "datasets/core/output_paths.hpp"

#include "datasets/core/error.hpp"

#include <fmt/format.h>
#include <system_error>

namespace hf::core {

namespace fs = std::filesystem;

namespace {

bool path_exists(const fs::path& p) {
  std::error_code ec;
  return fs::exists(p, ec);
}

fs::path canonical_form(const fs::path& p) {
  std::error_code ec;
  fs::path c = fs::weakly_canonical(fs::absolute(p, ec), ec);
  return ec ? fs::absolute(p).lexically_normal() : c;
}

bool same_path(const fs::path& a, const fs::path& b) {
  std::error_code ec;
  if (path_exists(a) && path_exists(b)) return fs::equivalent(a, b, ec) && !ec;
  return canonical_form(a) == canonical_form(b);
}

// `inner` is `outer` or lies below it (both by their weakly canonical form).
bool inside(const fs::path& inner, const fs::path& outer) {
  const fs::path rel = canonical_form(inner).lexically_relative(canonical_form(outer));
  return !rel.empty() && *rel.begin() != "..";
}

[[noreturn]] void clash(const PathFlag& a, const PathFlag& b, const char* why) {
  throw Error(fmt::format("{} '{}' is the same path as {} '{}': {}", a.flag, a.path.string(), b.flag, b.path.string(), why));
}

std::vector<const PathFlag*> given(const std::vector<PathFlag>& flags) {
  std::vector<const PathFlag*> out;
  for (const PathFlag& f : flags)
    if (!f.path.empty()) out.push_back(&f);
  return out;
}

}  // namespace

void check_outputs_distinct(const std::vector<PathFlag>& input_flags, const OutputPaths& outputs) {
  const std::vector<const PathFlag*> inputs = given(input_flags), files = given(outputs.files);
  std::vector<const PathFlag*> folders = given(outputs.folders);
  const std::vector<const PathFlag*> replaced = given(outputs.replaced_folders);
  for (const PathFlag* f : files) {
    std::error_code ec;
    if (fs::is_directory(f->path, ec))
      throw Error(fmt::format("{} '{}': is a folder, not a file name", f->flag, f->path.string()));
    fs::path tmp = f->path;
    tmp += ".tmp";
    for (const PathFlag* in : inputs) {
      if (same_path(f->path, in->path)) clash(*f, *in, "an output may not replace an input");
      if (same_path(tmp, in->path))
        throw Error(fmt::format("{} '{}' is written through '{}', which is {}: an output may not replace an input", f->flag,
                                f->path.string(), tmp.string(), in->flag));
    }
  }
  folders.insert(folders.end(), replaced.begin(), replaced.end());
  for (const PathFlag* d : folders) {
    std::error_code ec;
    if (path_exists(d->path) && !fs::is_directory(d->path, ec))
      throw Error(fmt::format("{} '{}': exists and is not a folder (it is never replaced by one)", d->flag, d->path.string()));
    for (const PathFlag* in : inputs)
      if (same_path(d->path, in->path)) clash(*d, *in, "an output folder may not be an input");
  }
  for (const PathFlag* d : replaced)
    for (const PathFlag* in : inputs)
      if (inside(in->path, d->path))
        throw Error(fmt::format("{} '{}' holds {} '{}': the folder is replaced when complete, which would delete the input",
                                d->flag, d->path.string(), in->flag, in->path.string()));
  std::vector<const PathFlag*> all = files;
  all.insert(all.end(), folders.begin(), folders.end());
  for (std::size_t i = 0; i < all.size(); ++i)
    for (std::size_t j = i + 1; j < all.size(); ++j)
      if (same_path(all[i]->path, all[j]->path)) clash(*all[j], *all[i], "two outputs may not share a path");
}

fs::path checked_relative_name(const std::string& what, const std::string& name) {
  if (name.empty()) throw Error(fmt::format("{}: the name is empty", what));
  const fs::path p(name);
  if (p.is_absolute() || p.has_root_name() || p.has_root_directory())
    throw Error(fmt::format("{} '{}': an absolute path would be written outside the output folder", what, name));
  for (const fs::path& part : p)
    if (part == "..") throw Error(fmt::format("{} '{}': a '..' component would be written outside the output folder", what, name));
  return p;
}

}  // namespace hf::core
