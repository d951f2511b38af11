// libFuzzer target: the input is the texture of a fixed valid .gltf (stb_image PNG/JPEG/..., libwebp).
#include "fuzz/fuzzer_main.h"

SALAMANDER_FUZZ_TARGET(salamander::fuzz::Target::Image)
