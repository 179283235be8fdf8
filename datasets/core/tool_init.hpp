#pragma once
// What every executable does first, before it parses its arguments: HDF5 keeps its diagnostic
// stack to itself (our one-line error names the file and the cause instead), and SIGINT/SIGTERM
// remove the temporary files of outputs being written.
namespace hf::core {

void init_tool();

}  // namespace hf::core
