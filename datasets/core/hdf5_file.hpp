#pragma once
// Small helpers over the HDF5 C++ API shared by dataset packs and model files: atomic creation
// (write to a temporary name, rename on commit), string and scalar attributes, and chunked,
// compressed datasets. Errors become hf::core::Error naming the file and the object.
#include "datasets/core/live_temporaries.hpp"
#include "datasets/core/provenance.hpp"

#include <H5Cpp.h>
#include <cstdint>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

namespace hf::core::h5 {

// Creates `<path>.tmp`; commit() closes it and renames it over `path`. Destroyed without
// commit(), the temporary file is removed, so no half-written output is ever left behind.
class AtomicFile {
 public:
  explicit AtomicFile(std::filesystem::path path);
  ~AtomicFile();
  AtomicFile(const AtomicFile&) = delete;
  AtomicFile& operator=(const AtomicFile&) = delete;
  H5::H5File& file() { return *file_; }
  const std::filesystem::path& path() const { return path_; }
  void commit();
  // After a failed write: removes the temporary file and lets go of the HDF5 file without
  // closing it. HDF5 1.10 cannot close a file whose writing failed: H5Fclose fails half way,
  // and any later close (a destructor's, or the library's own at exit) crashes or loops.
  // The process then ends without the library's teardown (see end_without_hdf5_teardown).
  void abandon() noexcept;

 private:
  std::filesystem::path path_, tmp_;
  LiveTemporary live_;
  // Held by pointer so that a failed close is never retried: after H5Fclose fails the library has
  // half torn the file down, and a second close (the H5File destructor's) crashes in H5F__close.
  std::unique_ptr<H5::H5File> file_;
  bool committed_ = false;
};

// HDF5 prints its own diagnostic stack on every failed call unless told not to, and in a
// thread-safe build that setting belongs to each thread. quiet_this_thread() silences it on the
// calling thread (once; cheap to call again) and keeps the innermost cause of the last failure
// instead, so that failure_cause() can name it: "No space left on device" rather than "H5Dwrite failed".
void quiet_this_thread();
std::string failure_cause(const H5::Exception& e);

// Installed by core::init_tool(): when a file was abandoned, the process exits (status 1, the
// tools' failure status) once its output is flushed, before HDF5's own teardown runs.
void end_without_hdf5_teardown_after_abandon();

// Opens an existing file read-only; a missing or non-HDF5 file gives a one-line hf::core::Error.
H5::H5File open_read(const std::filesystem::path& path);

void write_attribute(H5::H5Object& obj, const std::string& name, const std::string& value);
void write_attribute(H5::H5Object& obj, const std::string& name, double value);
void write_attribute(H5::H5Object& obj, const std::string& name, std::int64_t value);
bool has_attribute(const H5::H5Object& obj, const std::string& name);
std::string read_string_attribute(const H5::H5Object& obj, const std::string& name, const std::string& where);
double read_double_attribute(const H5::H5Object& obj, const std::string& name, const std::string& where);
std::int64_t read_int_attribute(const H5::H5Object& obj, const std::string& name, const std::string& where);

// Provenance as attributes tool, version, git_revision, seed and config (JSON text).
void write_provenance(H5::H5Object& obj, const Provenance& p);
Provenance read_provenance(const H5::H5Object& obj, const std::string& where);

// 1-D or N-D dataset of a fixed type, deflate-compressed with the given chunk shape (empty chunk =
// contiguous).
template <typename T>
void write_dataset(H5::Group& group, const std::string& name, const std::vector<hsize_t>& dims,
                   const T* data, const std::vector<hsize_t>& chunk = {}, int deflate_level = 4);
template <typename T>
std::vector<T> read_dataset(const H5::Group& group, const std::string& name, std::vector<hsize_t>* dims,
                            const std::string& where);

// A group whose members list in the order they were created (h5py's keys(), `h5ls`, `h5dump`)
// rather than by name, so numbered members (trees/0, 1, 2, …, 10) list as numbers.
H5::Group create_ordered_group(H5::Group& parent, const std::string& name);

// A 1-D dataset of variable-length UTF-8 strings (h5py: `f[name].asstr()[()]`), contiguous.
void write_string_array(H5::Group& group, const std::string& name, const std::vector<std::string>& values);
// The strings of a 1-D string dataset (variable or fixed length), or of format version 1's uint8
// dataset holding them joined by '\n'; exactly `expected` of them. Throws Error naming `where` and
// the dataset for any other type, shape or count.
std::vector<std::string> read_string_array(const H5::Group& group, const std::string& name, std::size_t expected,
                                           const std::string& where);

}  // namespace hf::core::h5
