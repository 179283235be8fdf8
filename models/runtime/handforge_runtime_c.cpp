// The C API (handforge_runtime.h) over the C++ reader: exceptions become status codes and messages.
#include "handforge_runtime.h"

#include "handforge_runtime.hpp"

#include <cstring>
#include <new>

struct hfrt_model {
  hfrt::Model model;
};
struct hfrt_result {
  hfrt::Labelling labelling;
};

namespace {
hfrt_status report(hfrt_status status, const char* text, char* message, std::size_t message_size) {
  if (message != nullptr && message_size > 0) {
    const std::size_t n = std::min(std::strlen(text), message_size - 1);
    std::memcpy(message, text, n);
    message[n] = '\0';
  }
  return status;
}

// Runs `body`, turning what it throws into a status and a message.
template <typename Body>
hfrt_status guarded(char* message, std::size_t message_size, Body&& body) {
  try {
    body();
    return report(HFRT_OK, "", message, message_size);
  } catch (const hfrt::Error& e) {
    return report(static_cast<hfrt_status>(e.status()), e.what(), message, message_size);
  } catch (const std::bad_alloc&) {
    return report(HFRT_ERROR_OUT_OF_MEMORY, "out of memory", message, message_size);
  } catch (const std::exception& e) {
    return report(HFRT_ERROR_INTERNAL, e.what(), message, message_size);
  }
}

template <typename T>
hfrt_status label(const hfrt_model* model, const T* depth, int width, int height, const hfrt_intrinsics* camera,
                  const double* centre, hfrt_result** result, char* message, std::size_t message_size) {
  if (model == nullptr || camera == nullptr || result == nullptr)
    return report(HFRT_ERROR_ARGUMENT, "label: null model, camera or result", message, message_size);
  return guarded(message, message_size, [&] {
    const hfrt::Intrinsics c{camera->fx_px, camera->fy_px, camera->cx_px, camera->cy_px, camera->y_up != 0};
    *result = new hfrt_result{model->model.label(depth, width, height, c, centre)};
  });
}
}  // namespace

extern "C" {

const char* hfrt_status_name(hfrt_status status) {
  switch (status) {
    case HFRT_OK: return "ok";
    case HFRT_ERROR_IO: return "io";
    case HFRT_ERROR_FORMAT: return "format";
    case HFRT_ERROR_VERSION: return "version";
    case HFRT_ERROR_ARGUMENT: return "argument";
    case HFRT_ERROR_OUT_OF_MEMORY: return "out of memory";
    case HFRT_ERROR_INTERNAL: return "internal";
  }
  return "unknown";
}

hfrt_status hfrt_model_load_file(const char* path, hfrt_model** model, char* message, size_t message_size) {
  if (path == nullptr || model == nullptr) return report(HFRT_ERROR_ARGUMENT, "load: null path or model", message, message_size);
  return guarded(message, message_size, [&] { *model = new hfrt_model{hfrt::Model::from_file(path)}; });
}

hfrt_status hfrt_model_load_memory(const void* data, size_t size, hfrt_model** model, char* message, size_t message_size) {
  if (model == nullptr) return report(HFRT_ERROR_ARGUMENT, "load: null model", message, message_size);
  return guarded(message, message_size, [&] { *model = new hfrt_model{hfrt::Model::from_memory(data, size)}; });
}

void hfrt_model_free(hfrt_model* model) { delete model; }

int hfrt_model_class_count(const hfrt_model* model) { return model ? model->model.class_count() : 0; }

int hfrt_model_needs_hand_centre(const hfrt_model* model) { return model && model->model.settings().segment_radius_mm > 0 ? 1 : 0; }

int hfrt_model_training_camera(const hfrt_model* model, hfrt_intrinsics* camera) {
  if (model == nullptr || !model->model.training_camera().present) return 0;
  if (camera != nullptr) {
    const hfrt::Intrinsics& c = model->model.training_camera().intrinsics;
    *camera = {c.fx_px, c.fy_px, c.cx_px, c.cy_px, c.y_up ? 1 : 0};
  }
  return 1;
}

const char* hfrt_model_provenance_json(const hfrt_model* model) { return model ? model->model.provenance_json().c_str() : ""; }

hfrt_status hfrt_label_u16(const hfrt_model* model, const uint16_t* depth_mm, int width, int height, const hfrt_intrinsics* camera,
                           const double* hand_centre_mm, hfrt_result** result, char* message, size_t message_size) {
  return label(model, depth_mm, width, height, camera, hand_centre_mm, result, message, message_size);
}

hfrt_status hfrt_label_f32(const hfrt_model* model, const float* depth_mm, int width, int height, const hfrt_intrinsics* camera,
                           const double* hand_centre_mm, hfrt_result** result, char* message, size_t message_size) {
  return label(model, depth_mm, width, height, camera, hand_centre_mm, result, message, message_size);
}

void hfrt_result_free(hfrt_result* result) { delete result; }

const uint8_t* hfrt_result_labels(const hfrt_result* r) { return r ? r->labelling.labels.data() : nullptr; }
size_t hfrt_result_pixel_count(const hfrt_result* r) { return r ? r->labelling.pixel.size() : 0; }
const uint32_t* hfrt_result_pixels(const hfrt_result* r) { return r ? r->labelling.pixel.data() : nullptr; }
const float* hfrt_result_posteriors(const hfrt_result* r) { return r ? r->labelling.posterior.data() : nullptr; }

int hfrt_result_joint(const hfrt_result* r, int joint, double xyz_mm[3]) {
  if (r == nullptr || joint < 0 || joint >= hfrt::kJointCount) return 0;
  const hfrt::Joint& j = r->labelling.joints[static_cast<std::size_t>(joint)];
  if (!j.valid) return 0;
  if (xyz_mm != nullptr) std::copy(j.xyz_mm, j.xyz_mm + 3, xyz_mm);
  return 1;
}

}  // extern "C"
