// Test helper: PNG images in memory through stb_image_write (Debian libstb-dev), for the cost-map
// reader tests. Third-party code: this file is compiled without the project's warnings.
#define STB_IMAGE_WRITE_IMPLEMENTATION
#define STB_IMAGE_WRITE_STATIC
#include <stb/stb_image_write.h>

#include <string>
#include <vector>

std::string pngOf(int w, int h, int channels, const std::vector<unsigned char>& pixels) {
  std::string out;
  stbi_write_png_to_func(
      [](void* context, void* data, int size) {
        static_cast<std::string*>(context)->append(static_cast<char*>(data), std::size_t(size));
      },
      &out, w, h, channels, pixels.data(), w * channels);
  return out;
}

// zlib (RFC 1950) compression of `bytes`, for hand-built PNG chunks.
std::string zlibOf(const std::string& bytes) {
  int n = 0;
  unsigned char* z =
      stbi_zlib_compress(reinterpret_cast<unsigned char*>(const_cast<char*>(bytes.data())), int(bytes.size()), &n, 8);
  std::string out(reinterpret_cast<char*>(z), std::size_t(n));
  STBIW_FREE(z);
  return out;
}
