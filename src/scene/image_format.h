// What an encoded image file is: told from its signature (its first bytes), and what a glTF says it is (a
// mimeType, or a uri's file extension). The decoder is always chosen by the signature, as browsers (and so
// the Khronos glTF Sample Viewer) do; the declared type is only compared with it (scene/gltf_images.cpp
// warns once where they differ).
//
// glTF 2.0 allows PNG and JPEG, and WebP through EXT_texture_webp; those three are decoded
// (scene/image_decoding.h). The other formats are recognised only to name them in the warning that refuses
// them (stb_image, which decoded textures before, also read GIF, BMP, PSD, PIC, PNM, TGA and HDR).
#pragma once

#include <cstdint>
#include <span>
#include <string_view>

namespace salamander::scene {

enum class ImageFormat : std::uint8_t {
  Unknown,  // no signature this file knows (TGA has none, so it is Unknown too)
  Png,
  Jpeg,
  Webp,
  Gif,
  Bmp,
  Tiff,
  Psd,
  RadianceHdr,
  Pnm,  // PBM, PGM, PPM, PAM
  SoftimagePic,
  Ktx,
  Ktx2,
  Dds,
  Qoi,
  Avif,
  Heif,
  JpegXl,
  OpenExr,
};

// Where the signature says nothing known, ImageFormat::Unknown.
ImageFormat detectImageFormat(std::span<const std::uint8_t> bytes);

// "PNG", "JPEG", "WebP", "GIF", ...; "unknown" for ImageFormat::Unknown.
std::string_view imageFormatName(ImageFormat format);

// PNG, JPEG and WebP: the formats the glTF loader decodes.
bool isGltfImageFormat(ImageFormat format);

// The format a mimeType names ("image/png", case-insensitive), Unknown for any other string.
ImageFormat imageFormatOfMimeType(std::string_view mimeType);

// The format a file extension names (".png", ".JPG", ".jpeg", ".webp", ...), Unknown for any other.
ImageFormat imageFormatOfExtension(std::string_view extension);

}  // namespace salamander::scene
