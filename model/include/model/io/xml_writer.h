#pragma once

#include <Eigen/Core>

#include <string>
#include <string_view>
#include <vector>

namespace gw::model {

/// Writes XML deterministically: attributes in the order given, two-space indentation, numbers in
/// their shortest form that reads back to the same double, UTF-8, "\n" line ends.
class XmlWriter {
public:
    XmlWriter();

    void startElement(std::string_view name);
    void attribute(std::string_view name, std::string_view value);
    void attribute(std::string_view name, double value);
    void attribute(std::string_view name, const Eigen::Vector3d &value);
    void text(std::string_view value);
    void endElement();

    /// The document so far; every element must be closed.
    std::string finish();

    /// The shortest decimal form of a double that parses back to the same value ("0.1", "-2",
    /// "1e-09").
    static std::string number(double value);
    static std::string escape(std::string_view text);

private:
    void closeStartTag();

    std::string m_out;
    std::vector<std::string> m_open;
    bool m_startTagOpen = false;
    bool m_hasText = false;
};

} // namespace gw::model
