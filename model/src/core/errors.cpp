#include "model/core/errors.h"

namespace gw::model {

static std::string formatLocation(const std::string &file, int line, int column, const std::string &sentence)
{
    std::string s = file;
    if (line > 0) {
        s += ':' + std::to_string(line);
        if (column > 0)
            s += ':' + std::to_string(column);
    }
    return s + ": " + sentence;
}

LoadError::LoadError(std::string file, int line, int column, std::string sentence)
    : std::runtime_error(formatLocation(file, line, column, sentence))
    , m_file(std::move(file))
    , m_line(line)
    , m_column(column)
    , m_sentence(std::move(sentence))
{
}

} // namespace gw::model
