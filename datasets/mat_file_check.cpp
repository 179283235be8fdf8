#include "datasets/mat_file_check.hpp"

#include "datasets/core/error.hpp"
#include "datasets/mat_file_bytes.hpp"

#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <fmt/format.h>
#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace hf::datasets {

namespace {

// Data types and array classes of the Level-5 format (MAT-File Format, tables 1-1 and 1-3).
enum : std::uint32_t {
  miINT8 = 1, miUINT8 = 2, miINT16 = 3, miUINT16 = 4, miINT32 = 5, miUINT32 = 6, miSINGLE = 7, miDOUBLE = 9,
  miINT64 = 12, miUINT64 = 13, miMATRIX = 14, miCOMPRESSED = 15, miUTF8 = 16, miUTF16 = 17, miUTF32 = 18
};
enum : std::uint32_t { mxCELL = 1, mxSTRUCT = 2, mxOBJECT = 3, mxCHAR = 4, mxSPARSE = 5, mxDOUBLE = 6, mxUINT64 = 15 };
constexpr std::uint32_t kComplexFlag = 0x0800;
constexpr int kMaxNesting = 16;             // cells and structs inside each other; NYU files nest 1 deep
constexpr std::uint32_t kMaxRank = 32;
constexpr std::uint32_t kMaxNameBytes = 4096;  // MATLAB names have at most 63 characters

// Bytes per element of a numeric data type, 0 for any other type.
std::uint64_t numeric_width(std::uint32_t type) {
  switch (type) {
    case miINT8: case miUINT8: return 1;
    case miINT16: case miUINT16: return 2;
    case miINT32: case miUINT32: case miSINGLE: return 4;
    case miDOUBLE: case miINT64: case miUINT64: return 8;
    default: return 0;
  }
}

struct Tag {
  std::uint32_t type = 0;
  std::uint32_t bytes = 0;
  bool small = false;             // small data element format: the data sit in the tag
  unsigned char payload[4] = {};  // the data of a small element
};

// Walks one miMATRIX element through its bytes, checking each sub-element against the bytes its
// array has left (`left`), without reading more than the element holds.
class MatrixWalker {
 public:
  MatrixWalker(MatElementBytes& in, bool little_endian) : in_(in), little_endian_(little_endian) {}

  // The array whose miMATRIX tag declared `bytes`, at nesting `depth` (0 for the variable).
  void matrix(std::uint64_t bytes, int depth) {
    if (depth > kMaxNesting) throw core::Error(fmt::format("cells or structs nest deeper than {} levels", kMaxNesting));
    std::uint64_t left = bytes;
    const Tag flags_tag = tag(left, "array flags");
    if (flags_tag.type != miUINT32 || flags_tag.bytes != 8)
      throw core::Error(fmt::format("array flags are of type {} with {} bytes (expected miUINT32, 8 bytes)", flags_tag.type,
                              flags_tag.bytes));
    const std::vector<unsigned char> flags = take(flags_tag, left);
    const std::uint32_t array_flags = u32(flags.data());
    const std::uint32_t cls = array_flags & 0xff;
    const bool complex = (array_flags & kComplexFlag) != 0;

    const Tag dims_tag = tag(left, "dimensions");
    if (dims_tag.type != miINT32 || dims_tag.bytes % 4 != 0 || dims_tag.bytes == 0 || dims_tag.bytes > 4 * kMaxRank)
      throw core::Error(fmt::format("dimensions are of type {} with {} bytes (expected miINT32, 1 to {} dimensions)",
                              dims_tag.type, dims_tag.bytes, kMaxRank));
    const std::vector<unsigned char> dims_bytes = take(dims_tag, left);
    std::vector<std::uint64_t> dims;
    std::uint64_t elements = 1;
    bool overflow = false;
    for (std::size_t k = 0; k < dims_bytes.size(); k += 4) {
      dims.push_back(u32(dims_bytes.data() + k));
      if (dims.back() != 0 && elements > std::numeric_limits<std::uint64_t>::max() / dims.back()) overflow = true;
      elements *= dims.back();
    }
    const std::string shape = shape_of(dims);
    if (overflow) throw core::Error(fmt::format("shape {} has more elements than 64 bits count", shape));

    const Tag name_tag = tag(left, "name");
    if (name_tag.type != miINT8 || name_tag.bytes > kMaxNameBytes)
      throw core::Error(fmt::format("name is of type {} with {} bytes (expected miINT8, at most {})", name_tag.type,
                              name_tag.bytes, kMaxNameBytes));
    const std::vector<unsigned char> name = take(name_tag, left);
    if (depth == 0) variable = std::string(name.begin(), name.end());

    if (cls == mxCELL) {
      // Every cell is a miMATRIX element with at least its 8-byte tag.
      if (elements > left / 8)
        throw core::Error(fmt::format("cell array of shape {} has {} cells but only {} bytes", shape, elements, left));
      for (std::uint64_t i = 0; i < elements; ++i) child(left, depth, fmt::format("cell {}", i));
    } else if (cls == mxSTRUCT || cls == mxOBJECT) {
      if (cls == mxOBJECT) {
        const Tag class_tag = tag(left, "class name");
        if (class_tag.type != miINT8 || class_tag.bytes > kMaxNameBytes)
          throw core::Error(fmt::format("class name is of type {} with {} bytes", class_tag.type, class_tag.bytes));
        pass(class_tag, left);
      }
      const Tag length_tag = tag(left, "field name length");
      if (length_tag.type != miINT32 || length_tag.bytes != 4)
        throw core::Error(fmt::format("field name length is of type {} with {} bytes (expected miINT32, 4 bytes)",
                                length_tag.type, length_tag.bytes));
      const std::uint32_t name_length = u32(take(length_tag, left).data());
      if (name_length > kMaxNameBytes) throw core::Error(fmt::format("field names of {} bytes each", name_length));
      const Tag names_tag = tag(left, "field names");
      if (names_tag.type != miINT8 || (name_length == 0 ? names_tag.bytes != 0 : names_tag.bytes % name_length != 0))
        throw core::Error(fmt::format("field names are of type {} with {} bytes for names of {} bytes", names_tag.type,
                                names_tag.bytes, name_length));
      const std::vector<unsigned char> names = take(names_tag, left);
      const std::uint64_t fields = name_length == 0 ? 0 : names.size() / name_length;
      if (fields != 0 && elements > left / 8 / fields)
        throw core::Error(fmt::format("struct array of shape {} with {} fields has only {} bytes", shape, fields, left));
      for (std::uint64_t e = 0; fields != 0 && e < elements; ++e)
        for (std::uint64_t f = 0; f < fields; ++f) {
          const auto* first = names.data() + f * name_length;
          const std::string field(first, std::find(first, first + name_length, '\0'));
          child(left, depth, fmt::format("element {} field '{}'", e, field));
        }
    } else if (cls == mxCHAR) {
      const Tag data = tag(left, "character data");
      check_char_data(data, elements, shape);
      pass(data, left);
    } else if (cls == mxSPARSE) {
      // Row indices, column starts and values: each must fit; matio sizes them from their tags.
      for (const char* part : {"row indices", "column starts"}) {
        const Tag t = tag(left, part);
        if (t.type != miINT32) throw core::Error(fmt::format("sparse {} are of type {} (expected miINT32)", part, t.type));
        pass(t, left);
      }
      for (int part = 0; part < (complex ? 2 : 1); ++part) {
        const Tag t = tag(left, "sparse values");
        if (numeric_width(t.type) == 0 || t.bytes % numeric_width(t.type) != 0)
          throw core::Error(fmt::format("sparse values are of type {} with {} bytes", t.type, t.bytes));
        pass(t, left);
      }
    } else if (cls >= mxDOUBLE && cls <= mxUINT64) {
      for (int part = 0; part < (complex ? 2 : 1); ++part) {
        const char* what = part == 0 ? "real part" : "imaginary part";
        const Tag data = tag(left, what);
        const std::uint64_t width = numeric_width(data.type);
        if (width == 0) throw core::Error(fmt::format("{} of shape {} is of type {} (not numeric)", what, shape, data.type));
        if (elements > data.bytes / width || elements * width != data.bytes)
          throw core::Error(fmt::format("{} of shape {} holds {} bytes of {}-byte values, expected {} values", what, shape,
                                  data.bytes, width, elements));
        pass(data, left);
      }
    } else {
      throw core::Error(fmt::format("array class {} is not supported (numeric, logical, char, sparse, cell, struct or object)",
                              cls));
    }
    in_.skip(left);  // padding after the last sub-element
  }

  std::string variable;  // the variable's name once its header is read
  std::string context;   // where inside the variable the walk is ("cell 18")

 private:
  std::uint32_t u32(const unsigned char* p) const {
    return little_endian_ ? std::uint32_t{p[0]} | std::uint32_t{p[1]} << 8 | std::uint32_t{p[2]} << 16 | std::uint32_t{p[3]} << 24
                          : std::uint32_t{p[3]} | std::uint32_t{p[2]} << 8 | std::uint32_t{p[1]} << 16 | std::uint32_t{p[0]} << 24;
  }

  static std::string shape_of(const std::vector<std::uint64_t>& dims) {
    std::string s;
    for (std::size_t i = 0; i < dims.size(); ++i) s += fmt::format("{}{}", i ? "x" : "", dims[i]);
    return s;
  }

  // The next tag; its data (and padding to 8 bytes, where there is room) must fit in `left`.
  Tag tag(std::uint64_t& left, const char* what) {
    if (left < 8) throw core::Error(fmt::format("no room for the {} tag ({} bytes left in the array)", what, left));
    unsigned char raw[8];
    in_.read(raw, 8);
    left -= 8;
    Tag t;
    const std::uint32_t first = u32(raw);
    if (first >> 16) {
      t.small = true;
      t.type = first & 0xffff;
      t.bytes = first >> 16;
      if (t.bytes > 4) throw core::Error(fmt::format("the small {} element declares {} bytes (at most 4)", what, t.bytes));
      std::copy(raw + 4, raw + 8, t.payload);
      return t;
    }
    t.type = first;
    t.bytes = u32(raw + 4);
    if (t.bytes > left)
      throw core::Error(fmt::format("the {} element declares {} bytes, {} are left in the array", what, t.bytes, left));
    return t;
  }

  static std::uint64_t padding(const Tag& t) { return t.small ? 0 : (8 - t.bytes % 8) % 8; }

  // The data of `t` (a header field: small enough to hold), consuming its padding.
  std::vector<unsigned char> take(const Tag& t, std::uint64_t& left) {
    if (t.small) {
      std::vector<unsigned char> out(t.payload, t.payload + sizeof t.payload);
      out.resize(t.bytes);  // tag() has checked bytes <= 4
      return out;
    }
    std::vector<unsigned char> out(t.bytes);
    in_.read(out.data(), out.size());
    left -= t.bytes;
    const std::uint64_t pad = std::min(padding(t), left);
    in_.skip(pad);
    left -= pad;
    return out;
  }

  void pass(const Tag& t, std::uint64_t& left) {
    if (t.small) return;
    const std::uint64_t n = t.bytes + std::min(padding(t), left - t.bytes);
    in_.skip(n);
    left -= n;
  }

  void check_char_data(const Tag& data, std::uint64_t elements, const std::string& shape) const {
    const std::uint64_t n = data.bytes;
    bool ok = false;
    switch (data.type) {
      case miINT8: case miUINT8: ok = n == elements; break;
      case miINT16: case miUINT16: ok = elements <= n / 2 && n == 2 * elements; break;
      case miUTF8: ok = n >= elements && n / 4 <= elements; break;                     // 1 to 4 bytes a character
      case miUTF16: ok = n % 2 == 0 && n / 2 >= elements && n / 4 <= elements; break;  // 1 or 2 code units
      case miUTF32: case miINT32: case miUINT32: ok = elements <= n / 4 && n == 4 * elements; break;
      default: break;
    }
    if (!ok)
      throw core::Error(fmt::format("character data of shape {} is of type {} with {} bytes for {} characters", shape, data.type,
                              n, elements));
  }

  // One miMATRIX inside a cell or struct (an empty one is a bare tag with 0 bytes).
  void child(std::uint64_t& left, int depth, const std::string& where) {
    const std::string outer = context;
    context = outer.empty() ? where : outer + ", " + where;
    const Tag t = tag(left, "array");
    if (t.small || t.type != miMATRIX) throw core::Error(fmt::format("an element of type {} where an array belongs", t.type));
    if (t.bytes > 0) matrix(t.bytes, depth + 1);
    left -= t.bytes;
    const std::uint64_t pad = std::min(padding(t), left);
    in_.skip(pad);
    left -= pad;
    context = outer;
  }

  MatElementBytes& in_;
  bool little_endian_;
};

struct FileCloser {
  void operator()(std::FILE* f) const { std::fclose(f); }
};

}  // namespace

void check_mat_file_structure(const std::filesystem::path& path) {
  const std::unique_ptr<std::FILE, FileCloser> file(std::fopen(path.string().c_str(), "rb"));
  if (!file) throw core::Error(fmt::format("{}: cannot open", path.string()));
  std::FILE* f = file.get();
  unsigned char header[128];
  const bool full_header = std::fread(header, 1, sizeof header, f) == sizeof header;
  // Level 4 files have no header text and let a few bytes declare any matrix size: the datasets
  // all use Level 5, so anything else is refused. The version 0x0100 and the 16-bit 'MI' marker
  // must both be in the file's byte order ("\x00\x01IM" little-endian, "\x01\x00MI" big-endian):
  // with any other marker matio falls back to reading the file as Level 4.
  const bool little_endian = full_header && header[124] == 0x00 && header[125] == 0x01 && header[126] == 'I' && header[127] == 'M';
  const bool big_endian = full_header && header[124] == 0x01 && header[125] == 0x00 && header[126] == 'M' && header[127] == 'I';
  if (!little_endian && !big_endian)
    throw core::Error(fmt::format("{}: not a MAT file of Level 5 (no 128-byte Level-5 header)", path.string()));
  std::fseek(f, 0, SEEK_END);
  const long size = std::ftell(f);
  auto u32 = [&](const unsigned char* p) {
    return little_endian ? std::uint32_t{p[0]} | std::uint32_t{p[1]} << 8 | std::uint32_t{p[2]} << 16 | std::uint32_t{p[3]} << 24
                         : std::uint32_t{p[3]} | std::uint32_t{p[2]} << 8 | std::uint32_t{p[1]} << 16 | std::uint32_t{p[0]} << 24;
  };

  long offset = 128;
  for (int element = 0; offset < size; ++element) {
    unsigned char raw[8];
    std::fseek(f, offset, SEEK_SET);
    if (std::fread(raw, 1, 8, f) != 8)
      throw core::Error(fmt::format("{}: MAT file is truncated (element {} has no complete tag)", path.string(), element));
    const std::uint32_t type = u32(raw), bytes = u32(raw + 4);
    if (offset + 8 + static_cast<long>(bytes) > size)
      throw core::Error(fmt::format("{}: MAT file is truncated (element {} needs {} bytes at offset {}, the file has {})",
                              path.string(), element, bytes, offset + 8, size));
    if (type != miMATRIX && type != miCOMPRESSED)
      throw core::Error(fmt::format("{}: element {} at offset {} has data type {} (expected miMATRIX or miCOMPRESSED)",
                              path.string(), element, offset, type));
    std::unique_ptr<MatElementBytes> in;
    MatInflatedBytes* inflated = nullptr;
    std::unique_ptr<MatrixWalker> walker;
    try {
      std::uint64_t matrix_bytes = bytes;
      if (type == miCOMPRESSED) {
        auto z = std::make_unique<MatInflatedBytes>(f, offset + 8, bytes);
        inflated = z.get();
        in = std::move(z);
        unsigned char inner[8];
        in->read(inner, 8);
        if (u32(inner) != miMATRIX)
          throw core::Error(fmt::format("compressed data hold an element of type {} (expected miMATRIX)", u32(inner)));
        matrix_bytes = u32(inner + 4);
        // Deflate expands at most 1032:1 (a 258-byte match coded in 2 bits): a larger claim is corrupt.
        if (matrix_bytes > 1032ull * bytes + 64)
          throw core::Error(fmt::format("compressed data of {} bytes declare an array of {} bytes (deflate expands at most 1032:1)",
                                  bytes, matrix_bytes));
      } else {
        in = std::make_unique<MatStoredBytes>(f, offset + 8, bytes);
      }
      walker = std::make_unique<MatrixWalker>(*in, little_endian);
      walker->matrix(matrix_bytes, 0);
      if (inflated) {
        const std::uint64_t extra = inflated->finish();
        if (extra > 7) throw core::Error(fmt::format("compressed data hold {} bytes after the array", extra));
      }
    } catch (const core::Error& e) {
      std::string where = fmt::format("element {}", element);
      if (walker && !walker->variable.empty()) where = fmt::format("variable '{}' (element {})", walker->variable, element);
      if (walker && !walker->context.empty()) where += ", " + walker->context;
      throw core::Error(fmt::format("{}: {}: {}", path.string(), where, e.what()));
    }
    offset += 8 + static_cast<long>(bytes);
    if (type != miCOMPRESSED && bytes % 8) offset += 8 - bytes % 8;  // stored elements are padded to 8 bytes
  }
}

}  // namespace hf::datasets
