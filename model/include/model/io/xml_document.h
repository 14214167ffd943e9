#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace gw::model {

/// The namespace of every Graspwright XML document (worlds, hand descriptions, grasps, databases).
inline constexpr std::string_view kXmlNamespace = "http://graspwright.org/xml/1";
/// The format version written into grasp files and database files: 2 since a validation keeps a
/// verdict per direction of gravity, 3 since a grasp file may name its hand and object. Files of
/// earlier versions (version 1: the paper's single lift) read as before.
inline constexpr std::string_view kGraspFormatVersion = "3";

/// One element of a validated document, with where it stands in its file.
struct XmlElement {
    std::string name; ///< local name, without namespace
    std::vector<std::pair<std::string, std::string>> attributes;
    std::string text; ///< character content, trimmed
    int line = 0;
    int column = 0;
    std::vector<XmlElement> children;

    const std::string *attribute(std::string_view key) const;
    const XmlElement *child(std::string_view childName) const;
};

/// Parses XML text with Xerces-C and validates it against the Graspwright schema (compiled in,
/// parsed once per process). DOCTYPEs, external entities and network access are refused. Throws
/// LoadError "SYSTEMID:LINE:COLUMN: sentence" for the first problem found.
XmlElement parseXml(std::string_view content, const std::string &systemId);

/// Reads and validates a file the same way; errors name the file.
XmlElement readXmlFile(const std::filesystem::path &file);

/// Reads another program's XML file (an SRDF, a Simox file): well-formedness only, no schema, with
/// DOCTYPEs and entities refused as above. Throws LoadError naming the file, line and column.
XmlElement readForeignXmlFile(const std::filesystem::path &file);
/// The same for text in memory, its errors naming `systemId`.
XmlElement parseForeignXml(std::string_view content, const std::string &systemId);

/// Every problem in a document, not only the first, for `db check`-style reports.
std::vector<std::string> validateXml(std::string_view content, const std::string &systemId);

} // namespace gw::model
