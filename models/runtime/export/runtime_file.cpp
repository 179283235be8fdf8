#include "models/runtime/export/runtime_file.hpp"

#include "models/runtime/export/little_endian_writer.hpp"

namespace hf::runtime {

namespace {
std::uint64_t align8(std::uint64_t n) { return (n + 7) / 8 * 8; }
}  // namespace

std::string assemble_runtime_file(std::uint32_t model_kind, const std::optional<RuntimeTrainingCamera>& camera,
                                  const std::string& provenance_json, const std::vector<RuntimeSection>& sections) {
  // Offsets first: header, table, provenance, then the sections in the order given.
  const std::uint64_t table_offset = hfrt::kHeaderBytes;
  const std::uint64_t provenance_offset = table_offset + sections.size() * hfrt::kSectionEntryBytes;
  std::vector<std::uint64_t> offset(sections.size());
  std::uint64_t end = align8(provenance_offset + provenance_json.size());
  for (std::size_t s = 0; s < sections.size(); ++s) offset[s] = end, end = align8(end + sections[s].bytes.size());
  const std::uint64_t file_size = sections.empty() ? provenance_offset + provenance_json.size()
                                                   : offset.back() + sections.back().bytes.size();

  LittleEndianWriter w;
  for (unsigned char m : hfrt::kMagic) w.u8(m);
  w.u32(hfrt::kFormatVersion);
  w.u32(model_kind);
  w.u32(static_cast<std::uint32_t>(hfrt::kHeaderBytes));
  w.u32(static_cast<std::uint32_t>(sections.size()));
  w.u64(file_size);
  w.u64(table_offset);
  w.u64(provenance_offset);
  w.u64(provenance_json.size());
  const RuntimeTrainingCamera c = camera.value_or(RuntimeTrainingCamera{});
  w.u32(camera ? 1 : 0);
  w.u32(c.y_up ? 1 : 0);
  w.f64(c.fx_px), w.f64(c.fy_px), w.f64(c.cx_px), w.f64(c.cy_px);
  w.u32(c.width_px), w.u32(c.height_px);
  for (std::size_t s = 0; s < sections.size(); ++s) {
    w.u32(static_cast<std::uint32_t>(sections[s].kind));
    w.u32(0);
    w.u64(offset[s]);
    w.u64(sections[s].bytes.size());
  }
  w.raw(provenance_json);
  for (const RuntimeSection& s : sections) {
    w.pad_to(8);
    w.raw(s.bytes);
  }
  return w.take();
}

}  // namespace hf::runtime
