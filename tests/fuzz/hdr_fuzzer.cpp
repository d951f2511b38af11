// libFuzzer target: the input is a Radiance .hdr file (header parsing, RLE scanlines).
#include "fuzz/fuzzer_main.h"

SALAMANDER_FUZZ_TARGET(salamander::fuzz::Target::Hdr)
