#pragma once

#include <stdexcept>
#include <string>

namespace gw::model {

/// An input file that could not be read: names the file and, where known, the line and column
/// (1-based; 0 when unknown). what() is "FILE:LINE:COLUMN: sentence" or "FILE: sentence".
class LoadError : public std::runtime_error {
public:
    LoadError(std::string file, int line, int column, std::string sentence);
    LoadError(std::string file, std::string sentence)
        : LoadError(std::move(file), 0, 0, std::move(sentence))
    {
    }

    const std::string &file() const { return m_file; }
    int line() const { return m_line; }
    int column() const { return m_column; }
    /// The plain sentence, without the location prefix.
    const std::string &sentence() const { return m_sentence; }

private:
    std::string m_file;
    int m_line;
    int m_column;
    std::string m_sentence;
};

/// A file that could not be written; the file on disk, if any, is unchanged.
class SaveError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

} // namespace gw::model
