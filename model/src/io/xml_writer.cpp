#include "model/io/xml_writer.h"

#include <charconv>
#include <cmath>
#include <stdexcept>

namespace gw::model {

XmlWriter::XmlWriter()
    : m_out("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n")
{
}

std::string XmlWriter::number(double value)
{
    if (!std::isfinite(value))
        throw std::invalid_argument("cannot write a number that is not finite");
    if (value == 0.0)
        return "0"; // also for -0.0, so that output does not depend on the sign of zero
    char buffer[32];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
    return { buffer, result.ptr };
}

std::string XmlWriter::escape(std::string_view text)
{
    std::string out;
    out.reserve(text.size());
    for (char c : text) {
        switch (c) {
        case '&':
            out += "&amp;";
            break;
        case '<':
            out += "&lt;";
            break;
        case '>':
            out += "&gt;";
            break;
        case '"':
            out += "&quot;";
            break;
        default:
            out += c;
        }
    }
    return out;
}

void XmlWriter::closeStartTag()
{
    if (m_startTagOpen) {
        m_out += '>';
        m_startTagOpen = false;
    }
}

void XmlWriter::startElement(std::string_view name)
{
    closeStartTag();
    if (!m_open.empty())
        m_out += '\n';
    m_out.append(2 * m_open.size(), ' ');
    m_out += '<';
    m_out += name;
    m_open.emplace_back(name);
    m_startTagOpen = true;
    m_hasText = false;
}

void XmlWriter::attribute(std::string_view name, std::string_view value)
{
    if (!m_startTagOpen)
        throw std::logic_error("XmlWriter: attribute outside a start tag");
    m_out += ' ';
    m_out += name;
    m_out += "=\"";
    m_out += escape(value);
    m_out += '"';
}

void XmlWriter::attribute(std::string_view name, double value)
{
    attribute(name, number(value));
}

void XmlWriter::attribute(std::string_view name, const Eigen::Vector3d &v)
{
    attribute(name, number(v.x()) + ' ' + number(v.y()) + ' ' + number(v.z()));
}

void XmlWriter::text(std::string_view value)
{
    closeStartTag();
    m_out += escape(value);
    m_hasText = true;
}

void XmlWriter::endElement()
{
    if (m_open.empty())
        throw std::logic_error("XmlWriter: endElement without an open element");
    if (m_startTagOpen) {
        m_out += "/>";
        m_startTagOpen = false;
    } else {
        if (!m_hasText) {
            m_out += '\n';
            m_out.append(2 * (m_open.size() - 1), ' ');
        }
        m_out += "</" + m_open.back() + '>';
    }
    m_open.pop_back();
    m_hasText = false;
}

std::string XmlWriter::finish()
{
    if (!m_open.empty())
        throw std::logic_error("XmlWriter: element '" + m_open.back() + "' is not closed");
    return m_out + '\n';
}

} // namespace gw::model
