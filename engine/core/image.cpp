#include "core/image.h"

#include <stb_image.h>
#include <stb_image_write.h>

#include <string>

#include "core/error.h"
#include "core/file_io.h"

namespace periskin {

Image::Image(int w, int h, std::uint32_t fill_rgba) : width(w), height(h) {
  rgba.resize(static_cast<std::size_t>(w) * h * 4);
  const std::uint8_t c[4] = {static_cast<std::uint8_t>(fill_rgba >> 24),
                             static_cast<std::uint8_t>(fill_rgba >> 16),
                             static_cast<std::uint8_t>(fill_rgba >> 8),
                             static_cast<std::uint8_t>(fill_rgba)};
  for (std::size_t i = 0; i < rgba.size(); i += 4)
    for (int k = 0; k < 4; ++k) rgba[i + k] = c[k];
}

namespace {
void append_bytes(void* context, void* data, int size) {
  auto* out = static_cast<std::string*>(context);
  out->append(static_cast<const char*>(data), static_cast<std::size_t>(size));
}
}  // namespace

void write_png(const std::filesystem::path& path, const Image& image) {
  if (image.width <= 0 || image.height <= 0 ||
      image.rgba.size() != static_cast<std::size_t>(image.width) * image.height * 4)
    throw Error("invalid image size " + std::to_string(image.width) + "x" + std::to_string(image.height),
                {path.string()});
  std::string bytes;
  if (!stbi_write_png_to_func(append_bytes, &bytes, image.width, image.height, 4, image.rgba.data(),
                              image.width * 4))
    throw Error("PNG encoding failed", {path.string()});
  write_file_atomic(path, bytes);
}

Image read_png(const std::filesystem::path& path) {
  const std::string bytes = read_text_file(path);
  int w = 0, h = 0, n = 0;
  unsigned char* data = stbi_load_from_memory(reinterpret_cast<const unsigned char*>(bytes.data()),
                                              static_cast<int>(bytes.size()), &w, &h, &n, 4);
  if (!data) throw Error(std::string("not a readable PNG: ") + stbi_failure_reason(), {path.string()});
  Image img;
  img.width = w;
  img.height = h;
  img.rgba.assign(data, data + static_cast<std::size_t>(w) * h * 4);
  stbi_image_free(data);
  return img;
}

}  // namespace periskin
