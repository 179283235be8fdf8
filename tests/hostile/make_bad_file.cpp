// make_bad_file: a corrupt copy of an HDF5 pack, model or predictions file, or a depth PNG of the
// wrong size, for the hostile cases (tests/hostile/cases/values.cases) without hdf5-tools:
//   make_bad_file IN OUT attr NAME VALUE            root attribute NAME (numeric) set to VALUE
//   make_bad_file IN OUT value DATASET INDEX VALUE  element INDEX (flat) of numeric DATASET set to VALUE
//   make_bad_file IN OUT text NAME VALUE            root attribute NAME set to the string VALUE
//   make_bad_file png OUT WIDTH HEIGHT              a 16-bit grey PNG, every pixel 400 (mm)
// VALUE is parsed by strtod ("nan", "inf", "1e300"); an integer attribute stays an integer.
#include <H5Cpp.h>
#include <opencv2/core.hpp>
#include <opencv2/imgcodecs.hpp>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

namespace {

int usage() {
  std::fprintf(stderr,
               "usage: make_bad_file IN OUT attr NAME VALUE | IN OUT value DATASET INDEX VALUE | IN OUT text NAME VALUE | "
               "png OUT WIDTH HEIGHT\n");
  return 2;
}

void set_attribute(H5::Group& root, const std::string& name, double value) {
  H5::Attribute a = root.openAttribute(name);
  const bool integer = a.getTypeClass() == H5T_INTEGER;
  a.close();
  root.removeAttr(name);
  const H5::DataSpace scalar(H5S_SCALAR);
  if (integer) {
    const std::int64_t v = static_cast<std::int64_t>(value);
    root.createAttribute(name, H5::PredType::NATIVE_INT64, scalar).write(H5::PredType::NATIVE_INT64, &v);
  } else {
    root.createAttribute(name, H5::PredType::NATIVE_DOUBLE, scalar).write(H5::PredType::NATIVE_DOUBLE, &value);
  }
}

void set_text(H5::Group& root, const std::string& name, const std::string& value) {
  if (root.attrExists(name)) root.removeAttr(name);
  H5::StrType type(H5::PredType::C_S1, value.empty() ? 1 : value.size());
  type.setCset(H5T_CSET_UTF8);
  root.createAttribute(name, type, H5::DataSpace(H5S_SCALAR)).write(type, value.empty() ? std::string(1, '\0') : value);
}

void set_value(H5::Group& root, const std::string& name, std::size_t index, double value) {
  H5::DataSet ds = root.openDataSet(name);
  const hssize_t n = ds.getSpace().getSimpleExtentNpoints();
  if (index >= static_cast<std::size_t>(n)) throw std::runtime_error(name + ": index beyond the dataset");
  std::vector<double> v(static_cast<std::size_t>(n));
  ds.read(v.data(), H5::PredType::NATIVE_DOUBLE);
  v[index] = value;
  ds.write(v.data(), H5::PredType::NATIVE_DOUBLE);
}

}  // namespace

int main(int argc, char** argv) {
  if (argc == 5 && std::string(argv[1]) == "png") {
    const cv::Mat depth(std::atoi(argv[4]), std::atoi(argv[3]), CV_16UC1, cv::Scalar(400));
    return cv::imwrite(argv[2], depth) ? 0 : 1;
  }
  if (argc < 6) return usage();
  const std::string in = argv[1], out = argv[2], what = argv[3];
  try {
    H5::Exception::dontPrint();
    std::filesystem::copy_file(in, out, std::filesystem::copy_options::overwrite_existing);
    H5::H5File file(out, H5F_ACC_RDWR);
    H5::Group root = file.openGroup("/");
    if (what == "attr" && argc == 6) set_attribute(root, argv[4], std::strtod(argv[5], nullptr));
    else if (what == "text" && argc == 6) set_text(root, argv[4], argv[5]);
    else if (what == "value" && argc == 7) set_value(root, argv[4], std::strtoull(argv[5], nullptr, 10), std::strtod(argv[6], nullptr));
    else return usage();
  } catch (const H5::Exception& e) {
    std::fprintf(stderr, "make_bad_file: %s\n", e.getDetailMsg().c_str());
    return 1;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "make_bad_file: %s\n", e.what());
    return 1;
  }
  return 0;
}
