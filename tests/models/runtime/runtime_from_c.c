/* hfrt_from_c MODEL.hfrt FRAME.u16 WIDTH HEIGHT: the C API from a C99 program (-pedantic): load,
 * label a raw little-endian uint16 frame, print the hand pixels and joints, free; and a bad load
 * returns its code and message. */
#include "handforge_runtime.h"

#include <stdio.h>
#include <stdlib.h>

int main(int argc, char** argv) {
  char message[256];
  hfrt_model* model = NULL;
  hfrt_result* result = NULL;
  const hfrt_intrinsics camera = {240.99, 240.96, 160, 120, 0};
  unsigned char junk[16] = {0};
  if (argc != 5) return 2;
  {
    const int width = atoi(argv[3]), height = atoi(argv[4]);
    const size_t n = (size_t)width * (size_t)height;
    uint16_t* depth = (uint16_t*)malloc(n * sizeof *depth);
    FILE* f = fopen(argv[2], "rb");
    size_t i;
    int joints = 0;
    double xyz[3];
    if (depth == NULL || f == NULL) return 1;
    for (i = 0; i < n; ++i) {
      const int lo = fgetc(f), hi = fgetc(f);
      if (lo == EOF || hi == EOF) return 1;
      depth[i] = (uint16_t)(lo | hi << 8);
    }
    fclose(f);
    if (hfrt_model_load_file(argv[1], &model, message, sizeof message) != HFRT_OK) {
      fprintf(stderr, "%s\n", message);
      return 1;
    }
    if (hfrt_label_u16(model, depth, width, height, &camera, NULL, &result, message, sizeof message) != HFRT_OK) {
      fprintf(stderr, "%s\n", message);
      return 1;
    }
    for (i = 0; i < 21; ++i) joints += hfrt_result_joint(result, (int)i, xyz);
    printf("from C: %lu hand pixels, %d joints, %d classes\n", (unsigned long)hfrt_result_pixel_count(result), joints,
           hfrt_model_class_count(model));
    hfrt_result_free(result);
    hfrt_model_free(model);
    free(depth);
  }
  if (hfrt_model_load_memory(junk, sizeof junk, &model, message, sizeof message) != HFRT_ERROR_FORMAT) return 1;
  printf("junk: %s: %s\n", hfrt_status_name(HFRT_ERROR_FORMAT), message);
  return 0;
}
