#pragma once
/// RGB8 images and their PNG encoding (in memory: the renderer writes no files).
#include <cstdint>
#include <stdexcept>
#include <vector>

namespace hexaglide::render {

/// An 8-bit sRGB colour.
struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
  friend bool operator==(const Rgb&, const Rgb&) = default;
};

/// An RGB8 picture: `pixels` holds width * height * 3 bytes, rows top to bottom, each row left to
/// right, 3 bytes (r, g, b) per pixel.
struct Image {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> pixels;

  Image() = default;
  /// A width x height picture filled with `fill`. Precondition: width, height >= 0.
  Image(int width, int height, Rgb fill = {255, 255, 255});

  /// The colour of pixel (x, y), x to the right, y down from the top-left pixel.
  /// Precondition: 0 <= x < width, 0 <= y < height.
  Rgb at(int x, int y) const {
    const std::uint8_t* p = &pixels[(static_cast<std::size_t>(y) * width + x) * 3];
    return {p[0], p[1], p[2]};
  }
  void set(int x, int y, Rgb c) {
    std::uint8_t* p = &pixels[(static_cast<std::size_t>(y) * width + x) * 3];
    p[0] = c.r;
    p[1] = c.g;
    p[2] = c.b;
  }
  friend bool operator==(const Image&, const Image&) = default;
};

/// libpng could not encode a picture (it ran out of memory): a picture that cannot be written,
/// like any output failure (the app's status 3). what() gives libpng's reason.
class PngError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The PNG file (8-bit RGB, no interlace, fast zlib level) of `image`, as bytes.
/// Throws std::invalid_argument for an empty or inconsistent image (a caller's bug), PngError
/// when libpng fails. Deterministic: the same image gives the same bytes. Thread-safe.
std::vector<unsigned char> encode_png(const Image& image);

}  // namespace hexaglide::render
