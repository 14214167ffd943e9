#include "scene/image.h"

#include <osg/Image>
#include <osgDB/ReadFile>
#include <osgDB/WriteFile>

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <stdexcept>

namespace gw::scene {

bool writePng(const Image &image, const std::string &file, std::string *error)
{
    if (image.isNull()) {
        if (error)
            *error = "the image is empty";
        return false;
    }
    osg::ref_ptr<osg::Image> out = new osg::Image;
    out->allocateImage(image.width, image.height, 1, GL_RGBA, GL_UNSIGNED_BYTE);
    // OSG images are bottom row first.
    const std::size_t row = 4 * static_cast<std::size_t>(image.width);
    for (int y = 0; y < image.height; ++y)
        std::memcpy(out->data(0, image.height - 1 - y), image.rgba.data() + y * row, row);
    if (!osgDB::writeImageFile(*out, file)) {
        if (error)
            *error = "cannot write the PNG file (is the folder writable?)";
        return false;
    }
    return true;
}

Image readPng(const std::string &file, std::string *error)
{
    osg::ref_ptr<osg::Image> in = osgDB::readRefImageFile(file);
    if (!in || in->s() <= 0) {
        if (error)
            *error = "cannot read the PNG file";
        return {};
    }
    const GLenum format = in->getPixelFormat();
    if ((format != GL_RGBA && format != GL_RGB) || in->getDataType() != GL_UNSIGNED_BYTE) {
        if (error)
            *error = "the PNG file is not 8-bit RGB or RGBA";
        return {};
    }
    const int channels = format == GL_RGBA ? 4 : 3;
    Image image;
    image.width = in->s();
    image.height = in->t();
    const std::size_t row = 4 * static_cast<std::size_t>(image.width);
    image.rgba.resize(row * image.height);
    for (int y = 0; y < image.height; ++y) {
        const unsigned char *src = in->data(0, image.height - 1 - y);
        std::uint8_t *dst = image.rgba.data() + y * row;
        for (int x = 0; x < image.width; ++x)
            for (int c = 0; c < 4; ++c)
                dst[4 * x + c] = c < channels ? src[channels * x + c] : 255;
    }
    return image;
}

ImageDifference compareImages(const Image &a, const Image &b, int threshold)
{
    if (a.width != b.width || a.height != b.height)
        throw std::invalid_argument("compareImages: expected " + std::to_string(a.width) + "x"
            + std::to_string(a.height) + ", got " + std::to_string(b.width) + "x" + std::to_string(b.height));
    ImageDifference d;
    if (a.isNull())
        return d;
    double sum = 0.0;
    std::size_t different = 0;
    const std::size_t pixels = static_cast<std::size_t>(a.width) * a.height;
    for (std::size_t i = 0; i < pixels; ++i) {
        int largest = 0;
        for (int c = 0; c < 3; ++c) {
            const int diff = std::abs(int(a.rgba[4 * i + c]) - int(b.rgba[4 * i + c]));
            sum += diff;
            largest = std::max(largest, diff);
        }
        if (largest > threshold)
            ++different;
    }
    d.meanAbsolute = sum / (3.0 * pixels);
    d.fractionDifferent = double(different) / pixels;
    return d;
}

} // namespace gw::scene
