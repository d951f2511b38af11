// Downscales a JPEG by an integer factor (stb's resampler) and re-encodes it at quality 85. Used by
// pack_gpu_bench.sh to carry DamagedHelmet with 512-px textures (the stress scene measures geometry;
// the 2048-px originals would not fit the device's 64 MiB carry limit next to Sponza).
//   downscale_jpeg INPUT.jpg OUTPUT.jpg FACTOR
#define STB_IMAGE_IMPLEMENTATION
#define STB_IMAGE_RESIZE_IMPLEMENTATION
#define STB_IMAGE_WRITE_IMPLEMENTATION
#include <stb_image.h>
#include <stb_image_resize.h>
#include <stb_image_write.h>
#include <stdio.h>
#include <stdlib.h>

int main(int argc, char** argv) {
  if (argc != 4) {
    fprintf(stderr, "usage: downscale_jpeg INPUT.jpg OUTPUT.jpg FACTOR\n");
    return 2;
  }
  int width = 0, height = 0, channels = 0;
  unsigned char* input = stbi_load(argv[1], &width, &height, &channels, 3);
  const int factor = atoi(argv[3]);
  if (!input || factor < 1) {
    fprintf(stderr, "downscale_jpeg: cannot read %s\n", argv[1]);
    return 1;
  }
  const int outputWidth = width / factor > 0 ? width / factor : 1;
  const int outputHeight = height / factor > 0 ? height / factor : 1;
  unsigned char* output = malloc((size_t)outputWidth * outputHeight * 3);
  stbir_resize_uint8(input, width, height, 0, output, outputWidth, outputHeight, 0, 3);
  const int written = stbi_write_jpg(argv[2], outputWidth, outputHeight, 3, output, 85);
  free(output);
  stbi_image_free(input);
  return written ? 0 : 1;
}
