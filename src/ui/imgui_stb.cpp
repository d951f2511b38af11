// Debian's libimgui.a is built against the system stb (imgui.pc: "Requires: stb") and leaves
// stb_rect_pack's and stb_truetype's functions undefined. The project links neither libstb nor
// pkg-config's imgui, and compiles the stb implementations it uses itself (hdr_image.cpp,
// image_file.cpp), so the two ImGui needs are compiled here from the same Debian headers
// (/usr/include/stb). Linking `stb` instead would make this file unnecessary.
#define STB_RECT_PACK_IMPLEMENTATION
#include <stb_rect_pack.h>
#define STB_TRUETYPE_IMPLEMENTATION
#include <stb_truetype.h>

namespace salamander::ui {
// Static-library linking pulls an archive member only for a symbol someone already needs; libimgui.a
// comes after this library on the link line, so Overlay calls this to pull this member (and with it
// the stb definitions) in before the linker reaches libimgui.a.
void linkImguiStbImplementation() {}
}  // namespace salamander::ui
