#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace gw::scene {

/// An 8-bit RGBA picture, top row first.
struct Image {
    int width = 0;
    int height = 0;
    std::vector<std::uint8_t> rgba;

    bool isNull() const { return width <= 0 || height <= 0; }
    const std::uint8_t *pixel(int x, int y) const
    {
        return rgba.data() + 4 * (static_cast<std::size_t>(y) * width + x);
    }
};

/// Writes a PNG through OpenSceneGraph's image plugins; returns false with `error` set on failure.
bool writePng(const Image &image, const std::string &file, std::string *error = nullptr);
/// Reads a PNG; a null image with `error` set on failure.
Image readPng(const std::string &file, std::string *error = nullptr);

/// How two pictures of the same size differ: the mean absolute difference per channel (0..255) and
/// the fraction of pixels whose largest channel difference exceeds `threshold`.
struct ImageDifference {
    double meanAbsolute = 0.0;
    double fractionDifferent = 0.0;
};
ImageDifference compareImages(const Image &a, const Image &b, int threshold = 24);

} // namespace gw::scene
