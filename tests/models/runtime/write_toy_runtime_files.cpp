// hfrt_write_toy_files DIR: the files the ctest fixtures of the reader share: the toy model and its
// export (toy_rdf.h5, toy_rdf.hfrt), the first toy test frame as a 16-bit PNG and as raw
// little-endian uint16 (toy_frame.png, toy_frame.u16, 320 x 240, ICVL intrinsics), and the
// hand-built model's bytes (hand_built.hfrt: the fuzz target's seed, tests/fuzz/corpus/runtime_loader).
#include "datasets/dataset_pack.hpp"
#include "hand_built_forest.hpp"
#include "toy_runtime_model.hpp"

#include <fstream>
#include <iostream>
#include <opencv2/imgcodecs.hpp>

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: hfrt_write_toy_files DIR\n";
    return 2;
  }
  try {
    const std::filesystem::path dir = argv[1];
    const hf::runtime::testing::ToyRuntimeModel m = hf::runtime::testing::write_toy_runtime_model(dir);
    const hf::datasets::Frame f = hf::datasets::DatasetPack(m.pack).load(0);
    const std::vector<std::uint16_t> raw = f.depth.to_raw_mm(0);
    cv::Mat png(f.depth.height(), f.depth.width(), CV_16UC1, const_cast<std::uint16_t*>(raw.data()));
    if (!cv::imwrite((dir / "toy_frame.png").string(), png)) throw std::runtime_error("cannot write toy_frame.png");
    std::ofstream u16(dir / "toy_frame.u16", std::ios::binary);
    for (std::uint16_t d : raw) u16.put(static_cast<char>(d & 0xff)).put(static_cast<char>(d >> 8));
    std::ofstream(dir / "hand_built.hfrt", std::ios::binary) << hf::runtime::testing::hand_built_runtime_bytes();
  } catch (const std::exception& e) {
    std::cerr << e.what() << "\n";
    return 1;
  }
  return 0;
}
