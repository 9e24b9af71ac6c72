// Reads the PNG screenshots headless Chromium writes (8-bit RGB or RGBA, not interlaced; RFC 2083)
// with zlib, so that the browser tests can look at pixels without another library.
#pragma once

#include <array>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <zlib.h>

namespace mslsim::testing {

struct PngImage {
  int width = 0, height = 0;
  std::vector<std::array<std::uint8_t, 3>> rgb;  // row by row
  std::array<std::uint8_t, 3> at(int x, int y) const {
    return rgb[static_cast<std::size_t>(y) * width + x];
  }
};

inline PngImage read_png(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  const std::string bytes{std::istreambuf_iterator<char>(in), {}};
  auto u32 = [&](std::size_t at) {
    return (static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[at])) << 24) |
           (static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[at + 1])) << 16) |
           (static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[at + 2])) << 8) |
           static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[at + 3]));
  };
  if (bytes.size() < 33 || bytes.compare(1, 3, "PNG") != 0)
    throw std::runtime_error(path + ": not a PNG");
  PngImage img;
  int channels = 0;
  std::string packed;
  for (std::size_t at = 8; at + 8 <= bytes.size();) {
    const std::uint32_t length = u32(at);
    const std::string type = bytes.substr(at + 4, 4);
    const std::size_t data = at + 8;
    if (type == "IHDR") {
      img.width = static_cast<int>(u32(data));
      img.height = static_cast<int>(u32(data + 4));
      const int depth = bytes[data + 8], colour = bytes[data + 9], interlace = bytes[data + 12];
      if (depth != 8 || (colour != 2 && colour != 6) || interlace != 0)
        throw std::runtime_error(path + ": only 8-bit RGB or RGBA, not interlaced, is read here");
      channels = colour == 2 ? 3 : 4;
    } else if (type == "IDAT") {
      packed += bytes.substr(data, length);
    } else if (type == "IEND") {
      break;
    }
    at = data + length + 4;  // and the CRC
  }
  const std::size_t stride = static_cast<std::size_t>(img.width) * channels;
  std::vector<unsigned char> raw((stride + 1) * static_cast<std::size_t>(img.height));
  uLongf size = static_cast<uLongf>(raw.size());
  if (uncompress(raw.data(), &size, reinterpret_cast<const Bytef*>(packed.data()),
                 static_cast<uLong>(packed.size())) != Z_OK ||
      size != raw.size())
    throw std::runtime_error(path + ": image data does not inflate");
  // Undo the per-row filters (none, sub, up, average, Paeth).
  std::vector<unsigned char> prev(stride, 0), row(stride);
  img.rgb.reserve(static_cast<std::size_t>(img.width) * img.height);
  for (int y = 0; y < img.height; ++y) {
    const unsigned char* line = &raw[static_cast<std::size_t>(y) * (stride + 1)];
    const int filter = line[0];
    for (std::size_t i = 0; i < stride; ++i) {
      const int a = i >= static_cast<std::size_t>(channels) ? row[i - channels] : 0, b = prev[i],
                c = i >= static_cast<std::size_t>(channels) ? prev[i - channels] : 0;
      int p = line[i + 1];
      if (filter == 1)
        p += a;
      else if (filter == 2)
        p += b;
      else if (filter == 3)
        p += (a + b) / 2;
      else if (filter == 4) {
        const int e = a + b - c, pa = std::abs(e - a), pb = std::abs(e - b), pc = std::abs(e - c);
        p += (pa <= pb && pa <= pc) ? a : pb <= pc ? b : c;
      }
      row[i] = static_cast<unsigned char>(p & 0xff);
    }
    for (int x = 0; x < img.width; ++x)
      img.rgb.push_back({row[static_cast<std::size_t>(x) * channels],
                         row[static_cast<std::size_t>(x) * channels + 1],
                         row[static_cast<std::size_t>(x) * channels + 2]});
    prev = row;
  }
  return img;
}

}  // namespace mslsim::testing
