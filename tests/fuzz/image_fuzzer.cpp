// libFuzzer target: the input is the texture of a fixed valid .gltf, decoded by scene/image_decoding.h (libspng
// for PNG, libjpeg-turbo for JPEG, libwebp for WebP, chosen by signature; the rest refused, within the size
// limits). The uri says texture.png, so a JPEG or WebP input also passes the declared-type warning.
#include "fuzz/fuzzer_main.h"

SALAMANDER_FUZZ_TARGET(salamander::fuzz::Target::Image)
