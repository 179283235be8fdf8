#include "datasets/core/tool_init.hpp"

#include "datasets/core/hdf5_file.hpp"
#include "datasets/core/live_temporaries.hpp"

namespace hf::core {

void init_tool() {
  h5::quiet_this_thread();
  h5::end_without_hdf5_teardown_after_abandon();
  remove_live_temporaries_on_signal();
}

}  // namespace hf::core
