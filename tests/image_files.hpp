#pragma once
// Reading back the pictures gnuplot wrote, for the plot tests: PNG pixels (8-bit RGB or
// RGBA, not interlaced: what the pngcairo terminal writes), a GIF's size and frame count,
// and the first bytes of any file.

#include <zlib.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

namespace gaitcycle::testing {

inline std::vector<unsigned char> file_bytes(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

inline std::uint32_t big_endian(const unsigned char* p) {
  return (std::uint32_t(p[0]) << 24) | (std::uint32_t(p[1]) << 16) | (std::uint32_t(p[2]) << 8) | p[3];
}

struct PngImage {
  bool valid = false;
  std::string error;
  int width = 0, height = 0;
  std::vector<std::uint32_t> pixels;  ///< 0xRRGGBB per pixel, row by row

  int count(std::uint32_t rgb) const {
    int n = 0;
    for (std::uint32_t p : pixels) n += p == rgb;
    return n;
  }
};

// PNG's row filters (the specification's section 9), undone in place.
inline void unfilter(std::vector<unsigned char>& raw, int width, int height, int bpp,
                     std::vector<unsigned char>& out) {
  const std::size_t stride = std::size_t(width) * bpp;
  out.assign(stride * height, 0);
  for (int y = 0; y < height; ++y) {
    const unsigned char filter = raw[y * (stride + 1)];
    const unsigned char* in = &raw[y * (stride + 1) + 1];
    unsigned char* row = &out[y * stride];
    const unsigned char* up = y > 0 ? &out[(y - 1) * stride] : nullptr;
    for (std::size_t x = 0; x < stride; ++x) {
      const int a = x >= std::size_t(bpp) ? row[x - bpp] : 0, b = up ? up[x] : 0,
                c = (up && x >= std::size_t(bpp)) ? up[x - bpp] : 0;
      int predictor = 0;
      if (filter == 1) predictor = a;
      if (filter == 2) predictor = b;
      if (filter == 3) predictor = (a + b) / 2;
      if (filter == 4) {
        const int p = a + b - c, pa = std::abs(p - a), pb = std::abs(p - b), pc = std::abs(p - c);
        predictor = (pa <= pb && pa <= pc) ? a : (pb <= pc ? b : c);
      }
      row[x] = static_cast<unsigned char>(in[x] + predictor);
    }
  }
}

inline PngImage read_png(const std::string& path) {
  PngImage img;
  const std::vector<unsigned char> bytes = file_bytes(path);
  static const unsigned char signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
  if (bytes.size() < 33 || !std::equal(signature, signature + 8, bytes.begin())) {
    img.error = "no PNG signature";
    return img;
  }
  std::vector<unsigned char> idat;
  int bit_depth = 0, colour_type = 0, interlace = 0;
  for (std::size_t at = 8; at + 12 <= bytes.size();) {
    const std::uint32_t length = big_endian(&bytes[at]);
    const std::string type(bytes.begin() + at + 4, bytes.begin() + at + 8);
    const unsigned char* data = &bytes[at + 8];
    if (at + 12 + length > bytes.size()) break;
    if (type == "IHDR") {
      img.width = int(big_endian(data));
      img.height = int(big_endian(data + 4));
      bit_depth = data[8];
      colour_type = data[9];
      interlace = data[12];
    } else if (type == "IDAT") {
      idat.insert(idat.end(), data, data + length);
    }
    at += 12 + length;
  }
  const int bpp = colour_type == 2 ? 3 : colour_type == 6 ? 4 : 0;
  if (bit_depth != 8 || bpp == 0 || interlace != 0) {
    img.error = "not 8-bit RGB(A), non-interlaced";
    return img;
  }
  std::vector<unsigned char> raw(std::size_t(img.height) * (std::size_t(img.width) * bpp + 1));
  uLongf size = raw.size();
  if (uncompress(raw.data(), &size, idat.data(), idat.size()) != Z_OK || size != raw.size()) {
    img.error = "image data does not inflate to its size";
    return img;
  }
  std::vector<unsigned char> rgb;
  unfilter(raw, img.width, img.height, bpp, rgb);
  for (std::size_t i = 0; i + bpp <= rgb.size(); i += bpp)
    img.pixels.push_back((std::uint32_t(rgb[i]) << 16) | (std::uint32_t(rgb[i + 1]) << 8) | rgb[i + 2]);
  img.valid = true;
  return img;
}

struct GifInfo {
  bool valid = false;
  int width = 0, height = 0;
  int frames = 0;  ///< image descriptors
};

// Walks the GIF89a blocks (header, screen descriptor, colour tables, extensions, images).
inline GifInfo read_gif(const std::string& path) {
  GifInfo info;
  const std::vector<unsigned char> b = file_bytes(path);
  if (b.size() < 13 || std::string(b.begin(), b.begin() + 6) != "GIF89a") return info;
  info.width = b[6] | (b[7] << 8);
  info.height = b[8] | (b[9] << 8);
  std::size_t at = 13;
  if (b[10] & 0x80) at += 3u << ((b[10] & 7) + 1);
  const auto skip_sub_blocks = [&] {
    while (at < b.size() && b[at] != 0) at += b[at] + 1u;
    ++at;
  };
  while (at < b.size()) {
    if (b[at] == 0x3b) {  // trailer
      info.valid = true;
      return info;
    }
    if (b[at] == 0x21) {  // extension: label, then sub-blocks
      at += 2;
      skip_sub_blocks();
    } else if (b[at] == 0x2c) {  // image: descriptor, local colour table, LZW size, data
      if (at + 10 > b.size()) return info;
      const unsigned char flags = b[at + 9];
      at += 10;
      if (flags & 0x80) at += 3u << ((flags & 7) + 1);
      ++at;
      skip_sub_blocks();
      ++info.frames;
    } else {
      return info;
    }
  }
  return info;
}

inline bool starts_with(const std::string& path, const std::string& prefix) {
  const std::vector<unsigned char> b = file_bytes(path);
  return b.size() >= prefix.size() && std::equal(prefix.begin(), prefix.end(), b.begin());
}

}  // namespace gaitcycle::testing
