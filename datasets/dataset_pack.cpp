#include "datasets/dataset_pack.hpp"

#include "datasets/benchmark_layouts.hpp"
#include "datasets/camera_hdf5.hpp"
#include "datasets/core/error.hpp"
#include "datasets/core/hdf5_file.hpp"
#include "datasets/core/parallel_failures.hpp"
#include "datasets/physical_limits.hpp"
#include "datasets/run_length_deflate.hpp"

#include <cmath>
#include <cstring>
#include <fmt/format.h>
#include <mutex>
#include <libdeflate.h>

namespace hf::datasets {

namespace {
// The serial HDF5 library is not thread-safe: every call into it from a pack goes through this.
std::mutex& hdf5_mutex() {
  static std::mutex m;
  core::h5::quiet_this_thread();  // packs are read from OpenMP threads
  return m;
}

// A failed HDF5 call while writing (a full disk, most often) as one line naming the output.
[[noreturn]] void write_failed(const std::filesystem::path& out, const H5::Exception& e, bool& failed) {
  failed = true;
  throw core::Error(fmt::format("{}: cannot write the pack ({})", out.string(), core::h5::failure_cause(e)));
}

constexpr int kDeflateLevel = 4;

// An extendible [0, dims...] dataset appended to one row at a time. Uncompressed datasets (the
// joints, validity, poses: rows of a few hundred bytes) hold their rows until a whole chunk of
// kRowsPerChunk is full and write it in one call (flush() writes the rest), so that a frame costs
// no HDF5 call of its own there; memory stays bounded by one chunk.
class RowAppender {
 public:
  static constexpr hsize_t kRowsPerChunk = 256;
  RowAppender() = default;
  RowAppender(H5::Group& g, const std::string& name, const H5::PredType& type, std::vector<hsize_t> row_dims,
              bool compress)
      : type_(type), row_dims_(std::move(row_dims)), row_bytes_(type.getSize()) {
    std::vector<hsize_t> dims = {0}, max = {H5S_UNLIMITED}, chunk = {compress ? 1u : kRowsPerChunk};
    for (hsize_t d : row_dims_) {
      dims.push_back(d);
      max.push_back(d);
      chunk.push_back(d);
      row_bytes_ *= d;
    }
    H5::DSetCreatPropList props;
    H5Pset_obj_track_times(props.getId(), false);
    props.setChunk(static_cast<int>(chunk.size()), chunk.data());
    if (compress) {
      props.setShuffle();
      props.setDeflate(kDeflateLevel);
    }
    H5::DataSpace space(static_cast<int>(dims.size()), dims.data(), max.data());
    ds_ = g.createDataSet(name, type, space, props);
  }
  void append(const void* row) {
    const auto* bytes = static_cast<const std::uint8_t*>(row);
    pending_.insert(pending_.end(), bytes, bytes + row_bytes_);
    if (pending_.size() >= kRowsPerChunk * row_bytes_) flush();
  }
  // Writes the rows append() holds.
  void flush() {
    if (pending_.empty()) return;
    const hsize_t n = pending_.size() / row_bytes_;
    std::vector<hsize_t> size = {rows_ + n}, offset = {rows_}, count = {n};
    for (hsize_t d : row_dims_) {
      size.push_back(d);
      offset.push_back(0);
      count.push_back(d);
    }
    ds_.extend(size.data());
    H5::DataSpace file_space = ds_.getSpace();
    file_space.selectHyperslab(H5S_SELECT_SET, count.data(), offset.data());
    H5::DataSpace mem_space(static_cast<int>(count.size()), count.data());
    ds_.write(pending_.data(), type_, mem_space, file_space);
    rows_ += n;
    pending_.clear();
  }
  // Appends one row whose chunk the caller already filtered (shuffle + deflate, as the dataset's
  // pipeline would): H5Dwrite_chunk stores the bytes as they are.
  void append_chunk(const std::vector<std::uint8_t>& stored) {
    std::vector<hsize_t> size = {rows_ + 1}, offset = {rows_};
    for (hsize_t d : row_dims_) {
      size.push_back(d);
      offset.push_back(0);
    }
    ds_.extend(size.data());
    if (H5Dwrite_chunk(ds_.getId(), H5P_DEFAULT, 0, offset.data(), stored.size(), stored.data()) < 0)
      throw H5::Exception("H5Dwrite_chunk");
    ++rows_;
  }
  H5::DataSet& dataset() { return ds_; }

 private:
  H5::DataSet ds_;
  H5::PredType type_ = H5::PredType::NATIVE_UINT8;
  std::vector<hsize_t> row_dims_;
  std::size_t row_bytes_ = 1;
  std::vector<std::uint8_t> pending_;
  hsize_t rows_ = 0;
};

// Per-frame image datasets are chunked one frame per chunk. Reading a chunk's stored bytes
// (H5Dread_chunk) under the library lock and undoing the filters (deflate, then shuffle) outside
// it lets several threads decode frames at once; any other layout falls back to a hyperslab read.
class FrameChunks {
 public:
  FrameChunks() = default;
  FrameChunks(H5::DataSet ds, std::size_t element_size, hsize_t h, hsize_t w)
      : ds_(std::move(ds)), element_size_(element_size), pixels_(h * w) {
    H5::DSetCreatPropList props = ds_.getCreatePlist();
    if (props.getLayout() != H5D_CHUNKED) return;
    std::array<hsize_t, 3> chunk{};
    if (props.getChunk(3, chunk.data()) != 3 || chunk[0] != 1 || chunk[1] != h || chunk[2] != w) return;
    const int n = props.getNfilters();
    std::vector<H5Z_filter_t> filters;
    for (int i = 0; i < n; ++i) {
      unsigned flags = 0, config = 0;
      std::size_t nelem = 0;
      char name[64];
      filters.push_back(props.getFilter(i, flags, nelem, nullptr, sizeof(name), name, config));
    }
    if (filters == std::vector<H5Z_filter_t>{H5Z_FILTER_SHUFFLE, H5Z_FILTER_DEFLATE}) direct_ = kShuffleDeflate;
    else if (filters == std::vector<H5Z_filter_t>{H5Z_FILTER_DEFLATE}) direct_ = kDeflate;
    else if (filters.empty()) direct_ = kRaw;
  }

  // Stored bytes of frame i (call with the HDF5 lock held) and their filter mask.
  std::vector<std::uint8_t> read_stored(std::size_t i, std::uint32_t& mask) {
    const std::array<hsize_t, 3> offset = {i, 0, 0};
    hsize_t size = 0;
    if (H5Dget_chunk_storage_size(ds_.getId(), offset.data(), &size) < 0) throw H5::Exception("H5Dget_chunk_storage_size");
    std::vector<std::uint8_t> bytes(size);
    if (H5Dread_chunk(ds_.getId(), H5P_DEFAULT, offset.data(), &mask, bytes.data()) < 0) throw H5::Exception("H5Dread_chunk");
    return bytes;
  }

  // Stored bytes -> native elements (no HDF5 call; safe without the lock).
  void decode(const std::vector<std::uint8_t>& stored, std::uint32_t mask, void* out, const std::string& where) const {
    const std::size_t n = pixels_ * element_size_;
    const bool deflated = direct_ != kRaw && !(mask & (direct_ == kShuffleDeflate ? 2u : 1u));
    const bool shuffled = direct_ == kShuffleDeflate && !(mask & 1u);
    std::vector<std::uint8_t> plain;
    const std::uint8_t* src = stored.data();
    if (deflated) {
      struct Free {
        void operator()(libdeflate_decompressor* d) const { libdeflate_free_decompressor(d); }
      };
      thread_local std::unique_ptr<libdeflate_decompressor, Free> inflater(libdeflate_alloc_decompressor());
      if (!inflater) throw core::Error(fmt::format("{}: libdeflate could not allocate a decompressor", where));
      plain.resize(n);
      std::size_t len = 0;
      if (libdeflate_zlib_decompress(inflater.get(), stored.data(), stored.size(), plain.data(), n, &len) != LIBDEFLATE_SUCCESS || len != n)
        throw core::Error(fmt::format("{}: a frame's compressed chunk is corrupt", where));
      src = plain.data();
    } else if (stored.size() != n) {
      throw core::Error(fmt::format("{}: a frame's chunk holds {} bytes, expected {}", where, stored.size(), n));
    }
    auto* dst = static_cast<std::uint8_t*>(out);
    if (shuffled && element_size_ > 1) {
      for (std::size_t b = 0; b < element_size_; ++b)
        for (std::size_t k = 0; k < pixels_; ++k) dst[k * element_size_ + b] = src[b * pixels_ + k];
    } else {
      std::memcpy(dst, src, n);
    }
  }

  bool direct() const { return direct_ != kNone; }
  H5::DataSet& dataset() { return ds_; }

 private:
  enum Mode { kNone, kRaw, kDeflate, kShuffleDeflate };
  H5::DataSet ds_;
  std::size_t element_size_ = 1;
  std::size_t pixels_ = 0;
  Mode direct_ = kNone;
};

// The stored form of an image chunk under the pack's pipeline: byte shuffle, then deflate as a
// zlib stream (RFC 1950), the bytes HDF5's own deflate filter stores and any reader inflates. The
// run-length encoder (datasets/run_length_deflate.hpp) codes the mostly-empty synthetic frames
// several times faster than a match search; libdeflate compresses in one call on the whole chunk,
// several times faster than zlib's streaming deflate at the same level (labeling/README.md). The
// compressor and the compressed scratch are per thread, reused from frame to frame: a frame's
// buffers (150 kB and more) would otherwise be fresh pages to fault in and zero each time.
// `shuffled`: the chunk's bytes in shuffle order (byte 0 of every element, then byte 1, ...).
std::vector<std::uint8_t> deflate_chunk(std::span<const std::uint8_t> shuffled, ChunkEncoder encoder) {
  thread_local std::vector<std::uint8_t> compressed;
  if (encoder == ChunkEncoder::kRunLength) {
    run_length_zlib(shuffled, compressed);
    return compressed;
  }
  struct Free {
    void operator()(libdeflate_compressor* c) const { libdeflate_free_compressor(c); }
  };
  thread_local std::unique_ptr<libdeflate_compressor, Free> compressor(libdeflate_alloc_compressor(kDeflateLevel));
  if (!compressor) throw core::Error("pack: libdeflate could not allocate a compressor");
  const std::size_t n = shuffled.size();
  compressed.resize(libdeflate_zlib_compress_bound(compressor.get(), n));
  const std::size_t len = libdeflate_zlib_compress(compressor.get(), shuffled.data(), n, compressed.data(), compressed.size());
  if (len == 0) throw core::Error("pack: libdeflate could not compress a frame");
  return {compressed.begin(), compressed.begin() + static_cast<std::ptrdiff_t>(len)};
}

// The depth image as the shuffled bytes of DepthImage::to_raw_mm(0) (whole millimetres, 0 where
// invalid or out of range): the low bytes of all pixels, then the high bytes, written straight
// into per-thread scratch instead of through a fresh raw image and a second pass.
std::span<const std::uint8_t> shuffled_raw_depth(const DepthImage& depth) {
  thread_local std::vector<std::uint8_t> bytes;
  const std::size_t n = depth.size();
  bytes.resize(2 * n);
  const std::span<const float> mm = depth.depth_mm();
  const std::span<const std::uint8_t> valid = depth.valid_mask();
  std::uint8_t* low = bytes.data();
  std::uint8_t* high = bytes.data() + n;
  for (std::size_t i = 0; i < n; ++i) {
    // std::round(d) in [1, 65535) without the libm call: d in [0.5, 65534.5) rounds into it
    // (NaN fails the test), and a non-negative d rounds half away from zero to trunc(d) + (frac >= 0.5).
    std::uint16_t raw = 0;
    const float d = mm[i];
    if (valid[i] && d >= 0.5f && d < 65534.5f) {
      const auto whole = static_cast<std::uint16_t>(d);
      raw = static_cast<std::uint16_t>(whole + (d - static_cast<float>(whole) >= 0.5f ? 1 : 0));
    }
    low[i] = static_cast<std::uint8_t>(raw);
    high[i] = static_cast<std::uint8_t>(raw >> 8);
  }
  return bytes;
}

}  // namespace

ChunkEncoder chunk_encoder_from_name(const std::string& name) {
  if (name == "run-length") return ChunkEncoder::kRunLength;
  if (name == "libdeflate") return ChunkEncoder::kLibdeflate;
  throw core::Error(fmt::format("unknown chunk encoder '{}' (run-length or libdeflate)", name));
}

const char* chunk_encoder_name(ChunkEncoder e) { return e == ChunkEncoder::kRunLength ? "run-length" : "libdeflate"; }

// ---------------------------------------------------------------------------------------------

struct DatasetPackWriter::Impl {
  PackHeader header;
  const BenchmarkJoints* joints = nullptr;
  core::h5::AtomicFile file;
  RowAppender depth, parts, xyz, uvd, valid, canon_xyz, canon_valid, pose;
  std::vector<std::string> ids, sequences;
  std::size_t count = 0;
  bool failed = false;  // an HDF5 write failed
  Impl(const std::filesystem::path& p, PackHeader h) : header(std::move(h)), file(p) {}
};

DatasetPackWriter::DatasetPackWriter(const std::filesystem::path& path, PackHeader header) {
  std::lock_guard lock(hdf5_mutex());
  impl_ = std::make_unique<Impl>(path, std::move(header));
  Impl& m = *impl_;
  m.joints = &benchmark_joints(m.header.joint_layout);
  const Camera& c = m.header.camera;
  if (c.width_px <= 0 || c.height_px <= 0) throw core::Error(fmt::format("{}: camera has no image size", path.string()));
  try {
  H5::Group root = m.file.file().openGroup("/");
  const hsize_t h = c.height_px, w = c.width_px, j = m.joints->layout.size();
  m.depth = RowAppender(root, "depth_mm", H5::PredType::NATIVE_UINT16, {h, w}, true);
  if (m.header.with_parts) m.parts = RowAppender(root, "parts", H5::PredType::NATIVE_UINT8, {h, w}, true);
  m.xyz = RowAppender(root, "joints_xyz_mm", H5::PredType::NATIVE_FLOAT, {j, 3}, false);
  m.uvd = RowAppender(root, "joints_uvd", H5::PredType::NATIVE_FLOAT, {j, 3}, false);
  m.valid = RowAppender(root, "joints_valid", H5::PredType::NATIVE_UINT8, {j}, false);
  m.canon_xyz = RowAppender(root, "canonical_xyz_mm", H5::PredType::NATIVE_FLOAT, {canonical::kCount, 3}, false);
  m.canon_valid = RowAppender(root, "canonical_valid", H5::PredType::NATIVE_UINT8, {canonical::kCount}, false);
  if (!m.header.pose_param_names.empty()) {
    m.pose = RowAppender(root, "pose", H5::PredType::NATIVE_FLOAT, {m.header.pose_param_names.size()}, false);
    core::h5::write_attribute(m.pose.dataset(), "names", nlohmann::json(m.header.pose_param_names).dump());
  }
  } catch (const H5::Exception& e) {
    write_failed(path, e, m.failed);
  }
}

DatasetPackWriter::~DatasetPackWriter() {
  std::lock_guard lock(hdf5_mutex());
  // After a failed write nothing of the file may be closed (see AtomicFile::abandon).
  if (impl_ && impl_->failed) {
    impl_->file.abandon();
    static_cast<void>(impl_.release());
  }
  impl_.reset();
}

std::size_t DatasetPackWriter::size() const { return impl_->count; }

namespace {
EncodedFrame encode_frame(const PackHeader& header, const BenchmarkJoints& joints, const std::string& where,
                          const Frame& f, std::span<const double> pose_params) {
  const Camera& c = header.camera;
  if (f.depth.width() != c.width_px || f.depth.height() != c.height_px)
    throw core::Error(fmt::format("{}: frame '{}' is {}x{}, the pack's camera {}x{}", where, f.id, f.depth.width(),
                            f.depth.height(), c.width_px, c.height_px));
  const int nj = joints.layout.size();
  if (f.joints.size() != nj)
    throw core::Error(fmt::format("{}: frame '{}' has {} joints, layout {} has {}", where, f.id, f.joints.size(),
                            header.joint_layout, nj));
  if (header.with_parts && (!f.parts || f.parts->labels.size() != f.depth.size()))
    throw core::Error(fmt::format("{}: frame '{}' has no part labels of the image's size", where, f.id));
  if (pose_params.size() != header.pose_param_names.size())
    throw core::Error(fmt::format("{}: frame '{}' has {} pose parameters, expected {}", where, f.id, pose_params.size(),
                            header.pose_param_names.size()));
  EncodedFrame e;
  e.depth_chunk = deflate_chunk(shuffled_raw_depth(f.depth), header.chunk_encoder);
  if (header.with_parts) e.parts_chunk = deflate_chunk(f.parts->labels, header.chunk_encoder);  // one-byte elements shuffle to themselves
  e.xyz.resize(3 * nj);
  e.uvd.resize(3 * nj);
  for (int i = 0; i < nj; ++i) {
    const Eigen::Vector3d p = f.joints.xyz_mm.col(i);
    const Eigen::Vector3d q = f.joints.valid[i] ? c.xyz_to_uvd(p) : Eigen::Vector3d::Zero();
    for (int k = 0; k < 3; ++k) {
      e.xyz[3 * i + k] = static_cast<float>(p[k]);
      e.uvd[3 * i + k] = static_cast<float>(q[k]);
    }
  }
  e.valid = f.joints.valid;
  const JointPositions canon = joints.to_canonical.apply(f.joints);
  e.cxyz.resize(3 * canonical::kCount);
  for (int i = 0; i < canonical::kCount; ++i)
    for (int k = 0; k < 3; ++k) e.cxyz[3 * i + k] = static_cast<float>(canon.valid[i] ? canon.xyz_mm(k, i) : 0.0);
  e.canon_valid = canon.valid;
  e.pose.assign(pose_params.begin(), pose_params.end());
  e.id = f.id;
  e.sequence = f.sequence;
  return e;
}
}  // namespace

void DatasetPackWriter::write(EncodedFrame& e) {
  Impl& m = *impl_;
  std::lock_guard lock(hdf5_mutex());
  try {
  m.depth.append_chunk(e.depth_chunk);
  if (m.header.with_parts) m.parts.append_chunk(e.parts_chunk);
  m.xyz.append(e.xyz.data());
  m.uvd.append(e.uvd.data());
  m.valid.append(e.valid.data());
  m.canon_xyz.append(e.cxyz.data());
  m.canon_valid.append(e.canon_valid.data());
  if (!e.pose.empty()) m.pose.append(e.pose.data());
  } catch (const H5::Exception& x) {
    write_failed(m.file.path(), x, m.failed);
  }
  m.ids.push_back(e.id);
  m.sequences.push_back(e.sequence);
  ++m.count;
}

void DatasetPackWriter::append(const Frame& f, std::span<const double> pose_params) {
  EncodedFrame e = encode(f, pose_params);
  write(e);
}

EncodedFrame DatasetPackWriter::encode(const Frame& f, std::span<const double> pose_params) const {
  return encode_frame(impl_->header, *impl_->joints, impl_->file.path().string(), f, pose_params);
}

void DatasetPackWriter::append_encoded(EncodedFrame& encoded) { write(encoded); }

void DatasetPackWriter::append_batch(std::span<const Frame* const> frames,
                                     std::span<const std::vector<double>> pose_params) {
  Impl& m = *impl_;
  if (!pose_params.empty() && pose_params.size() != frames.size())
    throw core::Error(fmt::format("{}: {} pose vectors for {} frames", m.file.path().string(), pose_params.size(), frames.size()));
  std::vector<EncodedFrame> encoded(frames.size());
  core::ParallelFailures failures;
  const std::string where = m.file.path().string();
#pragma omp parallel for schedule(dynamic, 1)
  for (std::size_t i = 0; i < frames.size(); ++i)
    failures.run(i, [&] {
      encoded[i] = encode_frame(m.header, *m.joints, where, *frames[i],
                                pose_params.empty() ? std::span<const double>{} : std::span<const double>(pose_params[i]));
    });
  failures.rethrow();
  for (EncodedFrame& e : encoded) write(e);
}

void DatasetPackWriter::commit() {
  std::lock_guard lock(hdf5_mutex());
  Impl& m = *impl_;
  try {
  for (RowAppender* rows : {&m.xyz, &m.uvd, &m.valid, &m.canon_xyz, &m.canon_valid, &m.pose}) rows->flush();
  H5::Group root = m.file.file().openGroup("/");
  core::h5::write_string_array(root, "frame_id", m.ids);
  core::h5::write_string_array(root, "sequence", m.sequences);
  core::h5::write_string_array(root, "joint_names", m.joints->layout.joint_names());
  const Camera& c = m.header.camera;
  core::h5::write_attribute(root, "format", std::string(kPackFormat));
  core::h5::write_attribute(root, "format_version", std::int64_t{kPackFormatVersion});
  core::h5::write_attribute(root, "joint_layout", m.header.joint_layout);
  h5::write_camera(root, c);
  core::h5::write_attribute(root, "frame_count", static_cast<std::int64_t>(m.count));
  core::h5::write_provenance(root, m.header.provenance);
  root.close();
  } catch (const H5::Exception& e) {
    write_failed(m.file.path(), e, m.failed);
  }
  try {
    m.file.commit();
  } catch (...) {
    m.failed = true;
    throw;
  }
}

// ---------------------------------------------------------------------------------------------
struct DatasetPack::Impl {
  std::filesystem::path path;
  PackHeader header;
  const BenchmarkJoints* joints = nullptr;
  std::size_t count = 0;
  H5::H5File file;
  mutable FrameChunks depth, parts;
  // Joints, validity and poses are small: read whole at open, so a frame read touches only its images.
  std::vector<float> xyz, pose;
  std::vector<std::uint8_t> valid;
  std::vector<std::string> ids, sequences;

  // Row i of an image dataset as native elements.
  template <typename T>
  std::vector<T> read_image(FrameChunks& chunks, std::size_t i, const H5::PredType& type) const {
    std::vector<T> out;
    if (!chunks.direct()) {
      std::lock_guard lock(hdf5_mutex());
      read_row(chunks.dataset(), i, type, out);
      return out;
    }
    std::uint32_t mask = 0;
    std::vector<std::uint8_t> stored;
    {
      std::lock_guard lock(hdf5_mutex());
      stored = chunks.read_stored(i, mask);
    }
    out.resize(static_cast<std::size_t>(header.camera.width_px) * header.camera.height_px);
    chunks.decode(stored, mask, out.data(), path.string());
    return out;
  }

  // Reads row `i` of a [N, ...] dataset into `out`.
  template <typename T>
  void read_row(H5::DataSet& ds, std::size_t i, const H5::PredType& type, std::vector<T>& out) const {
    H5::DataSpace space = ds.getSpace();
    std::vector<hsize_t> dims(space.getSimpleExtentNdims());
    space.getSimpleExtentDims(dims.data());
    std::vector<hsize_t> offset(dims.size(), 0), count = dims;
    offset[0] = i;
    count[0] = 1;
    std::size_t n = 1;
    for (std::size_t k = 1; k < dims.size(); ++k) n *= dims[k];
    out.resize(n);
    space.selectHyperslab(H5S_SELECT_SET, count.data(), offset.data());
    H5::DataSpace mem(static_cast<int>(count.size()), count.data());
    ds.read(out.data(), type, mem, space);
  }
};

DatasetPack::DatasetPack(const std::filesystem::path& path) : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  m.path = path;
  const std::string where = path.string();
  std::lock_guard lock(hdf5_mutex());
  m.file = core::h5::open_read(path);
  try {
    H5::Group root = m.file.openGroup("/");
    if (!core::h5::has_attribute(root, "format") || core::h5::read_string_attribute(root, "format", where) != kPackFormat)
      throw core::Error(fmt::format("{}: not a handforge dataset pack (attribute 'format' is not '{}')", where, kPackFormat));
    const std::int64_t version = core::h5::read_int_attribute(root, "format_version", where);
    if (version < 1 || version > kPackFormatVersion)
      throw core::Error(fmt::format("{}: pack format version {} is not supported (this build reads versions 1 to {})", where,
                              version, kPackFormatVersion));
    m.header.camera = h5::read_camera(root, where);
    const Camera& c = m.header.camera;
    m.header.joint_layout = core::h5::read_string_attribute(root, "joint_layout", where);
    m.header.provenance = core::h5::read_provenance(root, where);
    try {
      m.joints = &benchmark_joints(m.header.joint_layout);
    } catch (const core::Error& e) {
      throw core::Error(fmt::format("{}: attribute 'joint_layout': {}", where, e.what()));
    }
    m.count = static_cast<std::size_t>(core::h5::read_int_attribute(root, "frame_count", where));
    for (const char* name : {"depth_mm", "joints_xyz_mm", "joints_valid", "canonical_xyz_mm", "canonical_valid"})
      if (!root.nameExists(name)) throw core::Error(fmt::format("{}: missing dataset '{}'", where, name));
    const hsize_t h = c.height_px, w = c.width_px;
    m.depth = FrameChunks(root.openDataSet("depth_mm"), sizeof(std::uint16_t), h, w);
    m.header.with_parts = root.nameExists("parts");
    if (m.header.with_parts) m.parts = FrameChunks(root.openDataSet("parts"), 1, h, w);
    const std::size_t nj = static_cast<std::size_t>(m.joints->layout.size());
    const auto read_all = [&](const char* name, auto& out, std::size_t per_frame) {
      std::vector<hsize_t> dims;
      out = core::h5::read_dataset<typename std::decay_t<decltype(out)>::value_type>(root, name, &dims, where);
      if (dims.empty() || dims[0] != m.count || out.size() != m.count * per_frame)
        throw core::Error(fmt::format("{}: '{}' does not hold {} values for each of {} frames", where, name, per_frame, m.count));
    };
    read_all("joints_xyz_mm", m.xyz, 3 * nj);
    read_all("joints_valid", m.valid, nj);
    if (root.nameExists("pose")) {
      H5::DataSet pose = root.openDataSet("pose");
      m.header.pose_param_names =
          nlohmann::json::parse(core::h5::read_string_attribute(pose, "names", where + ":/pose")).get<std::vector<std::string>>();
      read_all("pose", m.pose, m.header.pose_param_names.size());
    }
    H5::DataSpace space = m.depth.dataset().getSpace();
    std::array<hsize_t, 3> dims{};
    if (space.getSimpleExtentNdims() != 3) throw core::Error(fmt::format("{}: 'depth_mm' is not [N, H, W]", where));
    space.getSimpleExtentDims(dims.data());
    if (dims[0] != m.count || dims[1] != static_cast<hsize_t>(c.height_px) || dims[2] != static_cast<hsize_t>(c.width_px))
      throw core::Error(fmt::format("{}: 'depth_mm' is {}x{}x{}, the header says {} frames of {}x{}", where, dims[0], dims[1],
                              dims[2], m.count, c.width_px, c.height_px));
    m.ids = core::h5::read_string_array(root, "frame_id", m.count, where);
    m.sequences = core::h5::read_string_array(root, "sequence", m.count, where);
    if (root.nameExists("joint_names")) {  // format version 2 names the layout's joints
      const std::vector<std::string>& expected = m.joints->layout.joint_names();
      if (core::h5::read_string_array(root, "joint_names", expected.size(), where) != expected)
        throw core::Error(fmt::format("{}: dataset 'joint_names' does not list the joints of layout '{}' in order", where,
                                      m.header.joint_layout));
    }
    // Every joint marked valid must be a place a sensor could see (physical_limits.hpp).
    for (std::size_t f = 0; f < m.count; ++f)
      for (std::size_t j = 0; j < nj; ++j)
        if (m.valid[f * nj + j]) {
          const float* p = m.xyz.data() + (f * nj + j) * 3;
          check_joint_xyz(Eigen::Vector3d(p[0], p[1], p[2]), fmt::format("{}: frame {} '{}'", where, f, m.ids[f]),
                          fmt::format("joints_xyz_mm of {}", m.joints->layout.joint_name(static_cast<int>(j))));
        }
  } catch (const H5::Exception& e) {
    throw core::Error(fmt::format("{}: malformed dataset pack ({})", where, e.getDetailMsg()));
  } catch (const nlohmann::json::exception& e) {
    throw core::Error(fmt::format("{}: malformed pose names ({})", where, e.what()));
  }
}

DatasetPack::~DatasetPack() {
  std::lock_guard lock(hdf5_mutex());
  impl_.reset();
}

std::size_t DatasetPack::size() const { return impl_->count; }
const JointLayout& DatasetPack::layout() const { return impl_->joints->layout; }
Camera DatasetPack::camera() const { return impl_->header.camera; }
std::string DatasetPack::name() const { return impl_->path.stem().string(); }
const PackHeader& DatasetPack::header() const { return impl_->header; }
bool DatasetPack::has_parts() const { return impl_->header.with_parts; }
const std::filesystem::path& DatasetPack::path() const { return impl_->path; }

Frame DatasetPack::load(std::size_t index) const {
  Impl& m = *impl_;
  if (index >= m.count) throw core::Error(fmt::format("{}: frame {} out of range ({} frames)", m.path.string(), index, m.count));
  std::vector<std::uint16_t> raw;
  std::vector<std::uint8_t> parts;
  try {
    raw = m.read_image<std::uint16_t>(m.depth, index, H5::PredType::NATIVE_UINT16);
    if (m.header.with_parts) parts = m.read_image<std::uint8_t>(m.parts, index, H5::PredType::NATIVE_UINT8);
  } catch (const H5::Exception& e) {
    throw core::Error(fmt::format("{}: cannot read frame {} ({})", m.path.string(), index, e.getDetailMsg()));
  }
  const Camera& c = m.header.camera;
  Frame f;
  f.id = m.ids[index];
  f.sequence = m.sequences[index];
  f.camera = c;
  f.depth = DepthImage::from_raw(raw, c.width_px, c.height_px, 1.0, {}, true);
  f.layout = &m.joints->layout;
  const int nj = m.joints->layout.size();
  f.joints = JointPositions(nj);
  const float* xyz = m.xyz.data() + index * 3 * nj;
  for (int i = 0; i < nj; ++i) {
    f.joints.xyz_mm.col(i) = Eigen::Vector3d(xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]);
    f.joints.valid[i] = m.valid[index * nj + i];
  }
  if (m.header.with_parts) f.parts = PartLabelImage{c.width_px, c.height_px, std::move(parts)};
  return f;
}

std::vector<double> DatasetPack::pose(std::size_t index) const {
  const Impl& m = *impl_;
  const std::size_t p = m.header.pose_param_names.size();
  if (p == 0) return {};
  if (index >= m.count) throw core::Error(fmt::format("{}: frame {} out of range ({} frames)", m.path.string(), index, m.count));
  return {m.pose.begin() + index * p, m.pose.begin() + (index + 1) * p};
}

}  // namespace hf::datasets
