#pragma once
// Reading and writing MATLAB MAT files through matio (Level 5, including zlib-compressed
// variables; Level 4 and v7.3 files are refused). A file is read only after its whole structure has
// passed check_mat_file_structure() (mat_file_check.hpp). Arrays come back column-major, exactly as MATLAB stores them: element
// (i0, i1, ..., ik) of an array with dims (d0, d1, ..., dk) is at i0 + d0 (i1 + d1 (i2 + ...)).
// Every failure is an hf::core::Error naming the file and the variable.
#include <cstddef>
#include <filesystem>
#include <memory>
#include <string>
#include <vector>

struct matvar_t;  // matio's variable

namespace hf::datasets {

struct MatArray {
  std::string name;
  std::vector<std::size_t> dims;
  std::vector<double> data;  // column-major, converted to double from any numeric class
  std::size_t numel() const { return data.size(); }
  // Column-major offset of a full index (one entry per dimension).
  std::size_t offset(const std::vector<std::size_t>& index) const;
  std::string shape_string() const;  // "1x8252x36x3"
};

class MatFile {
 public:
  explicit MatFile(const std::filesystem::path& path);  // throws when missing or not a MAT file
  ~MatFile();
  MatFile(const MatFile&) = delete;
  MatFile& operator=(const MatFile&) = delete;

  std::vector<std::string> variable_names() const;
  bool has(const std::string& name) const;
  // A variable's dimensions from its header alone, before any of its data is read.
  std::vector<std::size_t> dims(const std::string& name) const;
  // A real numeric array (any class) as doubles.
  MatArray read_array(const std::string& name) const;
  // A cell array of char rows, as strings in column-major cell order.
  std::vector<std::string> read_strings(const std::string& name) const;
  const std::filesystem::path& path() const { return path_; }

 private:
  // The variable read whole (caller owns it); throws naming the file and variable.
  ::matvar_t* read_variable(const std::string& name, const std::string& where) const;
  std::filesystem::path path_;
  struct Handle;
  std::unique_ptr<Handle> handle_;
};

// What a MAT writer takes: a numeric double array or a cell of strings (a 1xN cell of char rows).
struct MatVariable {
  std::string name;
  std::vector<std::size_t> dims;      // numeric: the dims of `data`
  std::vector<double> data;           // column-major
  std::vector<std::string> strings;   // when non-empty the variable is a 1xN cell of char
};

// Level-5 MAT file with zlib-compressed variables, written to `<path>.tmp` and renamed.
void write_mat_file(const std::filesystem::path& path, const std::vector<MatVariable>& variables);

}  // namespace hf::datasets
