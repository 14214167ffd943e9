#pragma once

#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace gw::model::detail {

/// One problem a parse found: 1-based line and column (0 when unknown) and a sentence.
struct XmlProblem {
    int line, column;
    std::string message;
};

/// Receives a validated document element by element (SAX2), so large files are read into the
/// caller's own structures without an element tree in between. A sink may throw LoadError to stop.
class XmlSink {
public:
    using Attributes = std::vector<std::pair<std::string, std::string>>;
    virtual ~XmlSink() = default;
    /// An element starts: its local name and attributes (defaults of the schema filled in); both
    /// may be moved from.
    virtual void startElement(std::string &name, Attributes &attributes, int line, int column) = 0;
    /// The element ends; `text` is its character content, trimmed.
    virtual void endElement(std::string &text) = 0;
};

/// Parses `content` with Xerces-C against the compiled-in schema (the grammar cached once per
/// process), feeding `sink` until the first problem. DOCTYPEs, external entities and network
/// access are refused. Returns the problems (all of them when `collectAll`, else the first).
/// With `schema` false, only well-formedness is checked (another program's XML: SRDF, Simox).
std::vector<XmlProblem> parseXmlInto(
    std::string_view content, const std::string &systemId, bool collectAll, XmlSink *sink, bool schema = true);

} // namespace gw::model::detail
