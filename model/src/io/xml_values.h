#pragma once

#include <Eigen/Core>

#include <cstdlib>
#include <sstream>
#include <string>

namespace gw::model::xml {

// Attribute values of a document the schema has validated already: their form is known to be right.

inline double number(const std::string *text, double fallback)
{
    // strtod, not stod: a subnormal value is a valid finite number, not an error
    return text ? std::strtod(text->c_str(), nullptr) : fallback;
}

inline bool boolean(const std::string *text, bool fallback)
{
    return text ? (*text == "true" || *text == "1") : fallback;
}

inline Eigen::Vector3d vector3(const std::string *text)
{
    Eigen::Vector3d v = Eigen::Vector3d::Zero();
    if (text) {
        const char *p = text->c_str();
        for (int i = 0; i < 3; ++i) {
            char *end = nullptr;
            v[i] = std::strtod(p, &end);
            if (end == p)
                break;
            p = end;
        }
    }
    return v;
}

} // namespace gw::model::xml
