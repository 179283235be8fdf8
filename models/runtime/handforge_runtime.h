/* handforge runtime, C API: load a model exported by hf-export (docs/runtime_format.md) and label
 * depth images with it, from C, or from C#, Python (ctypes) or Java through a C binding.
 *
 * Handles are opaque; every function that can fail returns an hfrt_status and, when `message` is
 * not null, writes a NUL-terminated one-line message of at most message_size bytes into it. Outputs
 * are set only on HFRT_OK. A result stays valid until hfrt_result_free, independently of its model.
 * Implemented in handforge_runtime_c.cpp over handforge_runtime.hpp (C++17, standard library only). */
#ifndef HANDFORGE_RUNTIME_H
#define HANDFORGE_RUNTIME_H

#include <stddef.h>
#include <stdint.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef enum hfrt_status {
  HFRT_OK = 0,
  HFRT_ERROR_IO = 1,            /* the file cannot be opened or read */
  HFRT_ERROR_FORMAT = 2,        /* not a runtime model, or its tables do not fit together */
  HFRT_ERROR_VERSION = 3,       /* a format version or model kind this reader does not know */
  HFRT_ERROR_ARGUMENT = 4,      /* a bad argument (null pointer, image size, intrinsics, hand centre) */
  HFRT_ERROR_OUT_OF_MEMORY = 5,
  HFRT_ERROR_INTERNAL = 6       /* any other C++ exception inside the reader (a bug: please report it) */
} hfrt_status;

typedef struct hfrt_model hfrt_model;
typedef struct hfrt_result hfrt_result;

/* The frame's pinhole camera: x = (u - cx) d / fx, y = (v - cy) d / fy (y_up != 0: (cy - v) d / fy). */
typedef struct hfrt_intrinsics {
  double fx_px, fy_px, cx_px, cy_px;
  int y_up;
} hfrt_intrinsics;

/* The status's name, e.g. "format"; a static string. */
const char* hfrt_status_name(hfrt_status status);

hfrt_status hfrt_model_load_file(const char* path, hfrt_model** model, char* message, size_t message_size);
hfrt_status hfrt_model_load_memory(const void* data, size_t size, hfrt_model** model, char* message, size_t message_size);
void hfrt_model_free(hfrt_model* model);

int hfrt_model_class_count(const hfrt_model* model);
/* The model's settings: 1 when it segments the hand by radius (label then needs hand_centre_mm). */
int hfrt_model_needs_hand_centre(const hfrt_model* model);
/* 1 and the training camera's focal lengths when the export recorded one; 0 otherwise. */
int hfrt_model_training_camera(const hfrt_model* model, hfrt_intrinsics* camera);
/* The provenance of the export and of the model, JSON text owned by the model. */
const char* hfrt_model_provenance_json(const hfrt_model* model);

/* Labels a row-major depth image in millimetres (0 = invalid; float: not finite or <= 0 = invalid).
 * hand_centre_mm: x, y, z of the hand's centre in the frame's camera, or null when the model does
 * not need it. */
hfrt_status hfrt_label_u16(const hfrt_model* model, const uint16_t* depth_mm, int width, int height,
                           const hfrt_intrinsics* camera, const double* hand_centre_mm, hfrt_result** result,
                           char* message, size_t message_size);
hfrt_status hfrt_label_f32(const hfrt_model* model, const float* depth_mm, int width, int height,
                           const hfrt_intrinsics* camera, const double* hand_centre_mm, hfrt_result** result,
                           char* message, size_t message_size);
void hfrt_result_free(hfrt_result* result);

/* [height][width] part labels: 0..class_count-1 at hand pixels, 17 (background) elsewhere. */
const uint8_t* hfrt_result_labels(const hfrt_result* result);
/* The hand pixels (y * width + x, ascending) and their Eq. (4) posteriors [pixel][class_count]. */
size_t hfrt_result_pixel_count(const hfrt_result* result);
const uint32_t* hfrt_result_pixels(const hfrt_result* result);
const float* hfrt_result_posteriors(const hfrt_result* result);
/* Canonical joint j (0..20: wrist, then MCP, PIP, DIP, tip of thumb .. little) in mm, in the
 * frame's camera: returns 1 and writes xyz_mm[3] when the joint is valid, 0 otherwise. */
int hfrt_result_joint(const hfrt_result* result, int joint, double xyz_mm[3]);

#ifdef __cplusplus
}
#endif

#endif
