// libFuzzer target: the input is a .gltf or .glb file (JSON pre-pass, tinygltf, accessors, Draco, embedded images).
#include "fuzz/fuzzer_main.h"

SALAMANDER_FUZZ_TARGET(salamander::fuzz::Target::Gltf)
