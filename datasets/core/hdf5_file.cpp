#include "datasets/core/hdf5_file.hpp"

#include "datasets/core/error.hpp"

#include <atomic>
#include <cctype>
#include <cstdio>
#include <cstdlib>
#include <algorithm>
#include <cstring>
#include <fmt/format.h>
#include <system_error>

namespace hf::core::h5 {

namespace {
thread_local std::string last_cause;

// The innermost entry comes first when walking upward; a system call's failure carries
// "error message = '...'" (the strerror text of its errno), the most useful part to show.
herr_t keep_innermost(unsigned n, const H5E_error2_t* entry, void*) {
  if (n != 0) return 0;
  const std::string desc = entry->desc ? entry->desc : "";
  const std::string key = "error message = '";
  const std::size_t at = desc.find(key);
  if (at != std::string::npos) {
    const std::size_t end = desc.find('\'', at + key.size());
    last_cause = desc.substr(at + key.size(), end == std::string::npos ? std::string::npos : end - at - key.size());
  } else {
    char minor[256] = {0};
    H5Eget_msg(entry->min_num, nullptr, minor, sizeof(minor));
    last_cause = minor[0] ? std::string(minor) : desc;
  }
  return 0;
}

herr_t record_failure(hid_t stack, void*) {
  H5Ewalk2(stack, H5E_WALK_UPWARD, keep_innermost, nullptr);
  return 0;
}
}  // namespace

void quiet_this_thread() {
  thread_local bool quiet = false;
  if (quiet) return;
  H5Eset_auto2(H5E_DEFAULT, record_failure, nullptr);
  quiet = true;
}

namespace {
// Library code that opens files without open_read() still runs quiet on the main thread.
const bool main_thread_quiet = (quiet_this_thread(), true);
}  // namespace

std::string failure_cause(const H5::Exception& e) {
  std::string cause = last_cause.empty() ? e.getDetailMsg() : last_cause;
  if (!cause.empty()) cause[0] = static_cast<char>(std::tolower(static_cast<unsigned char>(cause[0])));
  last_cause.clear();
  return cause;
}

namespace {
template <typename T> H5::PredType type_of();
template <> H5::PredType type_of<std::uint8_t>() { return H5::PredType::NATIVE_UINT8; }
template <> H5::PredType type_of<std::uint16_t>() { return H5::PredType::NATIVE_UINT16; }
template <> H5::PredType type_of<std::int32_t>() { return H5::PredType::NATIVE_INT32; }
template <> H5::PredType type_of<std::uint32_t>() { return H5::PredType::NATIVE_UINT32; }
template <> H5::PredType type_of<std::int64_t>() { return H5::PredType::NATIVE_INT64; }
template <> H5::PredType type_of<float>() { return H5::PredType::NATIVE_FLOAT; }
template <> H5::PredType type_of<double>() { return H5::PredType::NATIVE_DOUBLE; }
}  // namespace

AtomicFile::AtomicFile(std::filesystem::path path)
    : path_(std::move(path)), tmp_(std::filesystem::path(path_) += ".tmp"), live_(tmp_) {
  quiet_this_thread();
  try {
    // Groups created by the library carry no timestamps either (see write_dataset).
    H5::FileCreatPropList fcpl;
    H5Pset_obj_track_times(fcpl.getId(), false);
    file_ = std::make_unique<H5::H5File>(tmp_.string(), H5F_ACC_TRUNC, fcpl);
  } catch (const H5::Exception& e) {
    throw Error(fmt::format("{}: cannot create HDF5 file ({})", tmp_.string(), failure_cause(e)));
  }
}

namespace {
std::atomic<bool> abandoned{false};

extern "C" void exit_before_hdf5_teardown() {
  if (!abandoned.load()) return;
  std::fflush(nullptr);
  std::_Exit(1);
}
}  // namespace

void end_without_hdf5_teardown_after_abandon() { std::atexit(exit_before_hdf5_teardown); }

AtomicFile::~AtomicFile() {
  if (committed_ || !file_) return;
  try {
    file_->close();
  } catch (...) {
    abandon();
  }
  std::error_code ec;
  std::filesystem::remove(tmp_, ec);
}

void AtomicFile::abandon() noexcept {
  std::error_code ec;
  std::filesystem::remove(tmp_, ec);
  if (!file_) return;
  static_cast<void>(file_.release());  // deliberately not destroyed: its destructor would close it
  abandoned = true;
}

void AtomicFile::commit() {
  try {
    file_->flush(H5F_SCOPE_GLOBAL);
    file_->close();
  } catch (const H5::Exception& e) {
    abandon();
    throw Error(fmt::format("{}: cannot write ({})", path_.string(), failure_cause(e)));
  }
  std::error_code ec;
  std::filesystem::rename(tmp_, path_, ec);
  if (ec) throw Error(fmt::format("{}: cannot rename from {} ({})", path_.string(), tmp_.string(), ec.message()));
  committed_ = true;
}

H5::H5File open_read(const std::filesystem::path& path) {
  quiet_this_thread();
  if (!std::filesystem::exists(path)) throw Error(fmt::format("{}: no such file", path.string()));
  if (std::filesystem::is_directory(path)) throw Error(fmt::format("{}: is a folder, not an HDF5 file", path.string()));
  try {
    if (!H5::H5File::isHdf5(path.string())) throw Error(fmt::format("{}: not an HDF5 file", path.string()));
    return H5::H5File(path.string(), H5F_ACC_RDONLY);
  } catch (const H5::Exception& e) {
    throw Error(fmt::format("{}: cannot open HDF5 file ({})", path.string(), failure_cause(e)));
  }
}

void write_attribute(H5::H5Object& obj, const std::string& name, const std::string& value) {
  H5::StrType type(H5::PredType::C_S1, value.empty() ? 1 : value.size());
  type.setCset(H5T_CSET_UTF8);
  H5::Attribute a = obj.createAttribute(name, type, H5::DataSpace(H5S_SCALAR));
  a.write(type, value.empty() ? std::string(1, '\0') : value);
}

void write_attribute(H5::H5Object& obj, const std::string& name, double value) {
  obj.createAttribute(name, H5::PredType::NATIVE_DOUBLE, H5::DataSpace(H5S_SCALAR))
      .write(H5::PredType::NATIVE_DOUBLE, &value);
}

void write_attribute(H5::H5Object& obj, const std::string& name, std::int64_t value) {
  obj.createAttribute(name, H5::PredType::NATIVE_INT64, H5::DataSpace(H5S_SCALAR))
      .write(H5::PredType::NATIVE_INT64, &value);
}

bool has_attribute(const H5::H5Object& obj, const std::string& name) { return obj.attrExists(name); }

namespace {
H5::Attribute open_attribute(const H5::H5Object& obj, const std::string& name, const std::string& where) {
  if (!obj.attrExists(name)) throw Error(fmt::format("{}: missing attribute '{}'", where, name));
  return obj.openAttribute(name);
}
}  // namespace

std::string read_string_attribute(const H5::H5Object& obj, const std::string& name, const std::string& where) {
  H5::Attribute a = open_attribute(obj, name, where);
  if (a.getTypeClass() != H5T_STRING) throw Error(fmt::format("{}: attribute '{}' is not a string", where, name));
  std::string value;
  a.read(a.getStrType(), value);
  while (!value.empty() && value.back() == '\0') value.pop_back();
  return value;
}

double read_double_attribute(const H5::H5Object& obj, const std::string& name, const std::string& where) {
  H5::Attribute a = open_attribute(obj, name, where);
  if (a.getTypeClass() != H5T_FLOAT && a.getTypeClass() != H5T_INTEGER)
    throw Error(fmt::format("{}: attribute '{}' is not a number", where, name));
  double v = 0;
  a.read(H5::PredType::NATIVE_DOUBLE, &v);
  return v;
}

std::int64_t read_int_attribute(const H5::H5Object& obj, const std::string& name, const std::string& where) {
  H5::Attribute a = open_attribute(obj, name, where);
  if (a.getTypeClass() != H5T_INTEGER) throw Error(fmt::format("{}: attribute '{}' is not an integer", where, name));
  std::int64_t v = 0;
  a.read(H5::PredType::NATIVE_INT64, &v);
  return v;
}

void write_provenance(H5::H5Object& obj, const Provenance& p) {
  write_attribute(obj, "tool", p.tool);
  write_attribute(obj, "version", p.version);
  write_attribute(obj, "git_revision", p.git_revision);
  write_attribute(obj, "seed", static_cast<std::int64_t>(p.seed));
  write_attribute(obj, "config", p.config.dump());
}

Provenance read_provenance(const H5::H5Object& obj, const std::string& where) {
  Provenance p;
  p.tool = read_string_attribute(obj, "tool", where);
  p.version = read_string_attribute(obj, "version", where);
  p.git_revision = read_string_attribute(obj, "git_revision", where);
  p.seed = static_cast<std::uint64_t>(read_int_attribute(obj, "seed", where));
  const std::string config = read_string_attribute(obj, "config", where);
  try {
    p.config = nlohmann::json::parse(config);
  } catch (const nlohmann::json::exception& e) {
    throw Error(fmt::format("{}: attribute 'config' is not JSON ({})", where, e.what()));
  }
  return p;
}

template <typename T>
void write_dataset(H5::Group& group, const std::string& name, const std::vector<hsize_t>& dims, const T* data,
                   const std::vector<hsize_t>& chunk, int deflate_level) {
  H5::DataSpace space(static_cast<int>(dims.size()), dims.data());
  H5::DSetCreatPropList props;
  H5Pset_obj_track_times(props.getId(), false);  // no timestamps: the same inputs give the same bytes
  if (!chunk.empty()) {
    props.setChunk(static_cast<int>(chunk.size()), chunk.data());
    if (deflate_level > 0) {
      props.setShuffle();
      props.setDeflate(deflate_level);
    }
  }
  H5::DataSet ds = group.createDataSet(name, type_of<T>(), space, props);
  ds.write(data, type_of<T>());
}

template <typename T>
std::vector<T> read_dataset(const H5::Group& group, const std::string& name, std::vector<hsize_t>* dims,
                            const std::string& where) {
  if (!group.nameExists(name)) throw Error(fmt::format("{}: missing dataset '{}'", where, name));
  try {
    H5::DataSet ds = group.openDataSet(name);
    H5::DataSpace space = ds.getSpace();
    std::vector<hsize_t> d(space.getSimpleExtentNdims());
    space.getSimpleExtentDims(d.data());
    std::size_t n = 1;
    for (hsize_t x : d) n *= x;
    std::vector<T> out(n);
    if (n > 0) ds.read(out.data(), type_of<T>());
    if (dims) *dims = d;
    return out;
  } catch (const H5::Exception& e) {
    throw Error(fmt::format("{}: cannot read dataset '{}' ({})", where, name, e.getDetailMsg()));
  }
}

H5::Group create_ordered_group(H5::Group& parent, const std::string& name) {
  const hid_t gcpl = H5Pcreate(H5P_GROUP_CREATE);
  // Tracking creation order needs a version-2 object header, which would also hold modification
  // times unless they are switched off: the same model must give the same bytes.
  if (gcpl < 0 || H5Pset_link_creation_order(gcpl, H5P_CRT_ORDER_TRACKED | H5P_CRT_ORDER_INDEXED) < 0 ||
      H5Pset_obj_track_times(gcpl, false) < 0) {
    if (gcpl >= 0) H5Pclose(gcpl);
    throw Error(fmt::format("cannot make the property list of group '{}'", name));
  }
  const hid_t id = H5Gcreate2(parent.getId(), name.c_str(), H5P_DEFAULT, gcpl, H5P_DEFAULT);
  H5Pclose(gcpl);
  if (id < 0) throw H5::GroupIException("create_ordered_group", fmt::format("cannot create group '{}'", name));
  H5Gclose(id);
  return parent.openGroup(name);
}

void write_string_array(H5::Group& group, const std::string& name, const std::vector<std::string>& values) {
  // Fixed-length strings as wide as the longest (null-padded): variable-length strings live in
  // HDF5's global heap, whose unused bytes are not cleared, so the same names would not give the
  // same file bytes. Fixed-length strings chunk and deflate like numbers.
  std::size_t width = 1;
  for (const std::string& v : values) width = std::max(width, v.size());
  H5::StrType type(H5::PredType::C_S1, width);
  type.setCset(H5T_CSET_UTF8);
  type.setStrpad(H5T_STR_NULLPAD);
  const hsize_t n = values.size();
  H5::DSetCreatPropList props;
  H5Pset_obj_track_times(props.getId(), false);  // no timestamps: the same names give the same bytes
  if (n > 0) {
    const hsize_t chunk = std::min<hsize_t>(n, std::max<hsize_t>(1, (1 << 16) / width));
    props.setChunk(1, &chunk);
    props.setDeflate(4);
  }
  H5::DataSet ds = group.createDataSet(name, type, H5::DataSpace(1, &n), props);
  if (n == 0) return;
  std::vector<char> buffer(n * width, '\0');
  for (std::size_t i = 0; i < values.size(); ++i) std::memcpy(buffer.data() + i * width, values[i].data(), values[i].size());
  ds.write(buffer.data(), type);
}

namespace {

// Format version 1: the strings joined by '\n' as uint8 (an empty dataset is zero strings).
std::vector<std::string> split_joined(const std::vector<std::uint8_t>& bytes, std::size_t expected) {
  std::vector<std::string> out;
  if (bytes.empty() && expected == 0) return out;
  out.emplace_back();
  for (std::uint8_t b : bytes) {
    if (b == '\n') out.emplace_back();
    else out.back() += static_cast<char>(b);
  }
  return out;
}

}  // namespace

std::vector<std::string> read_string_array(const H5::Group& group, const std::string& name, std::size_t expected,
                                           const std::string& where) {
  if (!group.nameExists(name)) throw Error(fmt::format("{}: missing dataset '{}'", where, name));
  std::vector<std::string> out;
  try {
    H5::DataSet ds = group.openDataSet(name);
    H5::DataSpace space = ds.getSpace();
    if (space.getSimpleExtentNdims() != 1) throw Error(fmt::format("{}: dataset '{}' is not one-dimensional", where, name));
    hsize_t n = 0;
    space.getSimpleExtentDims(&n);
    const H5T_class_t type_class = ds.getTypeClass();
    if (type_class == H5T_INTEGER && ds.getDataType().getSize() == 1) {
      out = split_joined(read_dataset<std::uint8_t>(group, name, nullptr, where), expected);
    } else if (type_class != H5T_STRING) {
      throw Error(fmt::format("{}: dataset '{}' holds neither strings nor joined names", where, name));
    } else if (n > 0) {
      const H5::StrType stored = ds.getStrType();
      if (stored.isVariableStr()) {
        H5::StrType memory(H5::PredType::C_S1, H5T_VARIABLE);
        memory.setCset(stored.getCset());
        std::vector<char*> pointers(n, nullptr);
        ds.read(pointers.data(), memory);
        for (char* p : pointers) out.emplace_back(p ? p : "");
        H5Dvlen_reclaim(memory.getId(), space.getId(), H5P_DEFAULT, pointers.data());
      } else {
        const std::size_t width = stored.getSize();
        std::vector<char> buffer(n * width);
        ds.read(buffer.data(), stored);
        for (hsize_t i = 0; i < n; ++i) {
          const char* p = buffer.data() + i * width;
          std::size_t len = 0;
          while (len < width && p[len] != '\0') ++len;
          out.emplace_back(p, len);
        }
      }
    }
  } catch (const H5::Exception& e) {
    throw Error(fmt::format("{}: cannot read dataset '{}' ({})", where, name, e.getDetailMsg()));
  }
  if (out.size() != expected)
    throw Error(fmt::format("{}: dataset '{}' holds {} names, {} expected", where, name, out.size(), expected));
  return out;
}

#define HF_H5_INSTANTIATE(T)                                                                                      \
  template void write_dataset<T>(H5::Group&, const std::string&, const std::vector<hsize_t>&, const T*,           \
                                 const std::vector<hsize_t>&, int);                                               \
  template std::vector<T> read_dataset<T>(const H5::Group&, const std::string&, std::vector<hsize_t>*,           \
                                          const std::string&);
HF_H5_INSTANTIATE(std::uint8_t)
HF_H5_INSTANTIATE(std::uint16_t)
HF_H5_INSTANTIATE(std::int32_t)
HF_H5_INSTANTIATE(std::uint32_t)
HF_H5_INSTANTIATE(std::int64_t)
HF_H5_INSTANTIATE(float)
HF_H5_INSTANTIATE(double)
#undef HF_H5_INSTANTIATE

}  // namespace hf::core::h5
