#include "datasets/pack_conversion.hpp"

#include "datasets/core/parallel_failures.hpp"
#include "datasets/core/error.hpp"
#include "datasets/dataset_pack.hpp"

#include <chrono>
#include <fmt/format.h>
#include <optional>
#include <vector>

namespace hf::datasets {

PackConversionReport convert_to_pack(const FrameSource& source, const std::filesystem::path& out, core::Provenance provenance,
                                     const PackConversionOptions& options, core::Progress* progress) {
  const auto start = std::chrono::steady_clock::now();
  const std::size_t available = source.size();
  if (available == 0) throw core::Error(fmt::format("{}: the dataset has no frames to convert", source.name()));
  std::size_t total = options.limit > 0 ? std::min(options.limit, available) : available;
  const std::size_t distinct = total;
  if (options.cycle_to > 0) total = options.cycle_to;
  const std::size_t batch = std::max<std::size_t>(1, options.batch_frames);

  // The first frame decides whether the pack carries part labels; every frame must then have them.
  const Frame first = source.load(0);
  if (first.depth.empty())
    throw core::Error(fmt::format("{}: frame '{}' has no depth image (labels-only sources cannot be packed)", source.name(), first.id));
  PackHeader header;
  header.camera = source.camera();
  header.joint_layout = source.layout().name();
  header.with_parts = first.parts.has_value();
  header.provenance = std::move(provenance);
  DatasetPackWriter writer(out, header);

  PackConversionReport report;
  std::vector<std::optional<Frame>> frames(batch);
  for (std::size_t begin = 0; begin < total; begin += batch) {
    const std::size_t n = std::min(batch, total - begin);
    core::ParallelFailures failures;
#pragma omp parallel for schedule(dynamic)
    for (std::ptrdiff_t k = 0; k < static_cast<std::ptrdiff_t>(n); ++k) {
      const std::size_t i = begin + static_cast<std::size_t>(k);
      failures.run(static_cast<std::size_t>(k), [&] {
        Frame f = source.load(i % distinct);
        if (i >= distinct) f.id += fmt::format("#{}", i / distinct);
        frames[k] = std::move(f);
      });
    }
    failures.rethrow();
    std::vector<const Frame*> ready;
    for (std::size_t k = 0; k < n; ++k) {
      ready.push_back(&*frames[k]);
      report.frames_with_parts += frames[k]->parts.has_value() ? 1 : 0;
    }
    writer.append_batch(ready);  // compresses the batch in parallel, writes it in order
    for (std::size_t k = 0; k < n; ++k) frames[k].reset();
    report.frames_written += n;
    if (progress) progress->tick(n);
  }
  writer.commit();
  report.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return report;
}

}  // namespace hf::datasets
