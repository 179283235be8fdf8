#include "datasets/mat_file.hpp"

#include "datasets/core/error.hpp"
#include "datasets/mat_file_check.hpp"

#include <cstdint>
#include <fmt/format.h>
#include <matio.h>
#include <mutex>
#include <system_error>

namespace hf::datasets {

namespace {

// matio reports problems through a global log callback; keep the last message of this thread so that
// it can be put into the one-line error instead of being printed.
thread_local std::string last_matio_message;
void capture_matio_log(int /*level*/, char* message) { last_matio_message = message ? message : ""; }
void install_matio_log() {
  static std::once_flag once;
  std::call_once(once, [] { Mat_LogInitFunc("handforge", capture_matio_log); });
}
std::string matio_detail() {
  std::string m = std::move(last_matio_message);
  last_matio_message.clear();
  return m.empty() ? std::string() : fmt::format(" ({})", m);
}

struct VarDeleter {
  void operator()(matvar_t* v) const { Mat_VarFree(v); }
};
using VarPtr = std::unique_ptr<matvar_t, VarDeleter>;

template <typename T>
void append_as_double(const void* data, std::size_t n, std::vector<double>& out) {
  const T* p = static_cast<const T*>(data);
  for (std::size_t i = 0; i < n; ++i) out.push_back(static_cast<double>(p[i]));
}

std::string shape_of(const matvar_t* v) {
  std::string s;
  for (int i = 0; i < v->rank; ++i) s += fmt::format("{}{}", i ? "x" : "", v->dims[i]);
  return s;
}

std::size_t element_count(const matvar_t* v) {
  std::size_t n = 1;
  for (int i = 0; i < v->rank; ++i) n *= v->dims[i];
  return n;
}

// The characters of a char array, row by row (MATLAB stores them column-major).
std::vector<std::string> char_rows(const matvar_t* v, const std::string& where) {
  if (v->class_type != MAT_C_CHAR || v->rank != 2 || v->data == nullptr)
    throw core::Error(fmt::format("{}: expected a char array, found class {} of shape {}", where, static_cast<int>(v->class_type),
                            shape_of(v)));
  const std::size_t rows = v->dims[0], cols = v->dims[1];
  const std::size_t width = static_cast<std::size_t>(v->data_size > 0 ? v->data_size : 1);
  if (width != 1 && width != 2 && width != 4) throw core::Error(fmt::format("{}: unsupported character width {}", where, width));
  if (v->nbytes < rows * cols * width) throw core::Error(fmt::format("{}: char data is shorter than its shape", where));
  std::vector<std::string> out(rows);
  for (std::size_t r = 0; r < rows; ++r)
    for (std::size_t c = 0; c < cols; ++c) {
      const std::size_t i = r + rows * c;
      std::uint32_t code = 0;
      if (width == 1) code = static_cast<const std::uint8_t*>(v->data)[i];
      else if (width == 2) code = static_cast<const std::uint16_t*>(v->data)[i];
      else code = static_cast<const std::uint32_t*>(v->data)[i];
      out[r] += code < 128 ? static_cast<char>(code) : '?';  // joint names are ASCII
    }
  return out;
}

}  // namespace

std::size_t MatArray::offset(const std::vector<std::size_t>& index) const {
  if (index.size() != dims.size())
    throw core::Error(fmt::format("MAT variable '{}': index of {} dimensions for a {}-D array", name, index.size(), dims.size()));
  std::size_t off = 0, stride = 1;
  for (std::size_t k = 0; k < dims.size(); ++k) {
    if (index[k] >= dims[k])
      throw core::Error(fmt::format("MAT variable '{}': index {} of dimension {} is outside {}", name, index[k], k, dims[k]));
    off += index[k] * stride;
    stride *= dims[k];
  }
  return off;
}

std::string MatArray::shape_string() const {
  std::string s;
  for (std::size_t i = 0; i < dims.size(); ++i) s += fmt::format("{}{}", i ? "x" : "", dims[i]);
  return s;
}

struct MatFile::Handle {
  mat_t* mat = nullptr;
  mutable std::mutex mutex;  // a matio handle has one file position
  ~Handle() {
    if (mat) Mat_Close(mat);
  }
};

MatFile::MatFile(const std::filesystem::path& path) : path_(path), handle_(std::make_unique<Handle>()) {
  install_matio_log();
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) throw core::Error(fmt::format("{}: cannot open (no such file)", path.string()));
  // matio trusts every size a file declares: the whole structure is checked before it reads any.
  check_mat_file_structure(path);
  handle_->mat = Mat_Open(path.string().c_str(), MAT_ACC_RDONLY);
  if (!handle_->mat) throw core::Error(fmt::format("{}: not a MAT file{}", path.string(), matio_detail()));
}

MatFile::~MatFile() = default;

std::vector<std::string> MatFile::variable_names() const {
  std::lock_guard lock(handle_->mutex);
  std::vector<std::string> names;
  Mat_Rewind(handle_->mat);
  while (matvar_t* v = Mat_VarReadNextInfo(handle_->mat)) {
    VarPtr guard(v);
    if (v->name) names.emplace_back(v->name);
  }
  matio_detail();
  return names;
}

bool MatFile::has(const std::string& name) const {
  for (const std::string& n : variable_names())
    if (n == name) return true;
  return false;
}

std::vector<std::size_t> MatFile::dims(const std::string& name) const {
  VarPtr info;
  {
    std::lock_guard lock(handle_->mutex);
    Mat_Rewind(handle_->mat);
    info.reset(Mat_VarReadInfo(handle_->mat, name.c_str()));
  }
  if (!info) {
    const std::string detail = matio_detail();
    if (!has(name)) throw core::Error(fmt::format("{}: no variable '{}'", path_.string(), name));
    throw core::Error(fmt::format("{}: variable '{}' cannot be read{}", path_.string(), name, detail));
  }
  return std::vector<std::size_t>(info->dims, info->dims + info->rank);
}

matvar_t* MatFile::read_variable(const std::string& name, const std::string& where) const {
  VarPtr v;
  {
    std::lock_guard lock(handle_->mutex);
    Mat_Rewind(handle_->mat);
    v.reset(Mat_VarRead(handle_->mat, name.c_str()));
  }
  if (!v) {
    const std::string detail = matio_detail();
    if (!has(name)) throw core::Error(fmt::format("{}: no variable '{}'", path_.string(), name));
    throw core::Error(fmt::format("{} cannot be read{}", where, detail));
  }
  return v.release();
}

MatArray MatFile::read_array(const std::string& name) const {
  const std::string where = fmt::format("{}: variable '{}'", path_.string(), name);
  const VarPtr v(read_variable(name, where));
  if (v->isComplex) throw core::Error(fmt::format("{} is complex, expected a real array", where));
  if (v->data == nullptr && element_count(v.get()) > 0) throw core::Error(fmt::format("{} has no data", where));
  MatArray out;
  out.name = name;
  for (int i = 0; i < v->rank; ++i) out.dims.push_back(v->dims[i]);
  const std::size_t n = element_count(v.get());
  if (n > 0 && v->data_size > 0 && v->nbytes < n * static_cast<std::size_t>(v->data_size))
    throw core::Error(fmt::format("{}: data is shorter than its shape {}", where, shape_of(v.get())));
  out.data.reserve(n);
  switch (v->class_type) {
    case MAT_C_DOUBLE: append_as_double<double>(v->data, n, out.data); break;
    case MAT_C_SINGLE: append_as_double<float>(v->data, n, out.data); break;
    case MAT_C_INT8: append_as_double<std::int8_t>(v->data, n, out.data); break;
    case MAT_C_UINT8: append_as_double<std::uint8_t>(v->data, n, out.data); break;
    case MAT_C_INT16: append_as_double<std::int16_t>(v->data, n, out.data); break;
    case MAT_C_UINT16: append_as_double<std::uint16_t>(v->data, n, out.data); break;
    case MAT_C_INT32: append_as_double<std::int32_t>(v->data, n, out.data); break;
    case MAT_C_UINT32: append_as_double<std::uint32_t>(v->data, n, out.data); break;
    case MAT_C_INT64: append_as_double<std::int64_t>(v->data, n, out.data); break;
    case MAT_C_UINT64: append_as_double<std::uint64_t>(v->data, n, out.data); break;
    default: throw core::Error(fmt::format("{} is not a numeric array (MAT class {})", where, static_cast<int>(v->class_type)));
  }
  return out;
}

std::vector<std::string> MatFile::read_strings(const std::string& name) const {
  const std::string where = fmt::format("{}: variable '{}'", path_.string(), name);
  const VarPtr v(read_variable(name, where));
  if (v->class_type == MAT_C_CHAR) return char_rows(v.get(), where);
  if (v->class_type != MAT_C_CELL) throw core::Error(fmt::format("{} is neither a cell of char nor a char array", where));
  std::vector<std::string> out;
  const std::size_t n = element_count(v.get());
  for (std::size_t i = 0; i < n; ++i) {
    matvar_t* cell = Mat_VarGetCell(v.get(), static_cast<int>(i));
    if (!cell) throw core::Error(fmt::format("{}: cell {} is missing", where, i));
    std::vector<std::string> rows = char_rows(cell, fmt::format("{} cell {}", where, i));
    std::string joined;
    for (const std::string& r : rows) joined += r;
    out.push_back(std::move(joined));
  }
  return out;
}

void write_mat_file(const std::filesystem::path& path, const std::vector<MatVariable>& variables) {
  install_matio_log();
  std::filesystem::path tmp = path;
  tmp += ".tmp";
  std::error_code ec;
  std::filesystem::remove(tmp, ec);
  mat_t* mat = Mat_CreateVer(tmp.string().c_str(), nullptr, MAT_FT_MAT5);
  if (!mat) throw core::Error(fmt::format("{}: cannot create MAT file{}", tmp.string(), matio_detail()));
  auto fail = [&](const std::string& msg) {
    Mat_Close(mat);
    std::filesystem::remove(tmp, ec);
    throw core::Error(msg);
  };
  for (const MatVariable& var : variables) {
    VarPtr v;
    if (!var.strings.empty()) {
      std::size_t cell_dims[2] = {1, var.strings.size()};
      v.reset(Mat_VarCreate(var.name.c_str(), MAT_C_CELL, MAT_T_CELL, 2, cell_dims, nullptr, 0));
      if (!v) fail(fmt::format("{}: cannot create cell variable '{}'", path.string(), var.name));
      for (std::size_t i = 0; i < var.strings.size(); ++i) {
        std::size_t char_dims[2] = {1, var.strings[i].size()};
        // UTF-16 as MATLAB writes chars: matio 1.5 reads back a compressed cell of 8-bit char
        // elements wrongly (every cell after the first is lost). matio copies the characters and
        // the cell owns the element.
        std::vector<std::uint16_t> utf16(var.strings[i].begin(), var.strings[i].end());
        matvar_t* s = Mat_VarCreate(nullptr, MAT_C_CHAR, MAT_T_UINT16, 2, char_dims, utf16.data(), 0);
        if (!s) fail(fmt::format("{}: cannot create string {} of '{}'", path.string(), i, var.name));
        Mat_VarSetCell(v.get(), static_cast<int>(i), s);
      }
    } else {
      std::size_t n = 1;
      for (std::size_t d : var.dims) n *= d;
      if (n != var.data.size())
        fail(fmt::format("{}: variable '{}' has {} values for its shape", path.string(), var.name, var.data.size()));
      std::vector<std::size_t> dims = var.dims;
      v.reset(Mat_VarCreate(var.name.c_str(), MAT_C_DOUBLE, MAT_T_DOUBLE, static_cast<int>(dims.size()), dims.data(),
                            const_cast<double*>(var.data.data()), 0));
      if (!v) fail(fmt::format("{}: cannot create variable '{}'", path.string(), var.name));
    }
    if (Mat_VarWrite(mat, v.get(), MAT_COMPRESSION_ZLIB) != 0)
      fail(fmt::format("{}: cannot write variable '{}'{}", path.string(), var.name, matio_detail()));
  }
  if (Mat_Close(mat) != 0) {
    std::filesystem::remove(tmp, ec);
    throw core::Error(fmt::format("{}: cannot close MAT file", tmp.string()));
  }
  std::filesystem::rename(tmp, path, ec);
  if (ec) throw core::Error(fmt::format("{}: cannot rename from {} ({})", path.string(), tmp.string(), ec.message()));
}

}  // namespace hf::datasets
