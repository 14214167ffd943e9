#include "io/urdf_numbers.h"

#include "model/core/errors.h"
#include "model/io/xml_document.h"

#include <charconv>
#include <cmath>
#include <string>
#include <vector>

namespace gw::model::detail {

namespace {

enum class Sign { Any, Positive, NotNegative };

struct Rule {
    std::string_view element, attribute;
    int count;
    Sign sign;
};

constexpr Rule kRules[] = {
    { "origin", "xyz", 3, Sign::Any },
    { "origin", "rpy", 3, Sign::Any },
    { "mass", "value", 1, Sign::NotNegative },
    { "inertia", "ixx", 1, Sign::Any },
    { "inertia", "ixy", 1, Sign::Any },
    { "inertia", "ixz", 1, Sign::Any },
    { "inertia", "iyy", 1, Sign::Any },
    { "inertia", "iyz", 1, Sign::Any },
    { "inertia", "izz", 1, Sign::Any },
    { "box", "size", 3, Sign::Positive },
    { "cylinder", "radius", 1, Sign::Positive },
    { "cylinder", "length", 1, Sign::Positive },
    { "capsule", "radius", 1, Sign::Positive },
    { "capsule", "length", 1, Sign::Positive },
    { "sphere", "radius", 1, Sign::Positive },
    { "mesh", "scale", 3, Sign::Any },
    { "axis", "xyz", 3, Sign::Any },
    { "limit", "lower", 1, Sign::Any },
    { "limit", "upper", 1, Sign::Any },
    { "limit", "effort", 1, Sign::NotNegative },
    { "limit", "velocity", 1, Sign::NotNegative },
    { "dynamics", "damping", 1, Sign::Any },
    { "dynamics", "friction", 1, Sign::Any },
    { "mimic", "multiplier", 1, Sign::Any },
    { "mimic", "offset", 1, Sign::Any },
};

/// The words of a value, split at blanks.
std::vector<std::string_view> words(std::string_view s)
{
    std::vector<std::string_view> out;
    std::size_t i = 0;
    while (i < s.size()) {
        while (i < s.size() && std::isspace(static_cast<unsigned char>(s[i])))
            ++i;
        std::size_t j = i;
        while (j < s.size() && !std::isspace(static_cast<unsigned char>(s[j])))
            ++j;
        if (j > i)
            out.push_back(s.substr(i, j - i));
        i = j;
    }
    return out;
}

void check(const XmlElement &e, const std::string &file)
{
    for (const Rule &r : kRules) {
        if (e.name != r.element)
            continue;
        const std::string *value = e.attribute(r.attribute);
        if (!value)
            continue;
        const auto fail = [&](const std::string &why) {
            throw LoadError(file, e.line, e.column,
                "<" + e.name + " " + std::string(r.attribute) + "=\"" + *value + "\">: " + why + ".");
        };
        const std::vector<std::string_view> w = words(*value);
        if (int(w.size()) != r.count)
            fail(r.count == 1 ? "a number was expected" : "three numbers were expected");
        for (std::string_view word : w) {
            double v = 0;
            if (!word.empty() && word.front() == '+')
                word.remove_prefix(1);
            const auto [end, ec] = std::from_chars(word.data(), word.data() + word.size(), v);
            std::string quoted(1, '\'');
            quoted.append(word);
            quoted += '\'';
            if (ec == std::errc::result_out_of_range)
                fail(quoted + " is out of range");
            if (ec != std::errc() || end != word.data() + word.size())
                fail(quoted + " is not a number");
            if (!std::isfinite(v))
                fail(quoted + " is not finite");
            if (r.sign == Sign::Positive && !(v > 0))
                fail("a size must be above 0");
            if (r.sign == Sign::NotNegative && v < 0)
                fail("it must not be below 0");
        }
    }
    for (const XmlElement &c : e.children)
        check(c, file);
}

} // namespace

void checkUrdfNumbers(std::string_view text, const std::filesystem::path &file)
{
    const XmlElement root = parseForeignXml(text, file.string());
    for (const XmlElement &c : root.children)
        if (c.name == "link" || c.name == "joint")
            check(c, file.string());
}

} // namespace gw::model::detail
