#include "io/xml_depth.h"

namespace gw::model::detail {

DepthProblem tooDeep(std::string_view text, int limit)
{
    int depth = 0, line = 1;
    std::size_t lineStart = 0;
    const auto skipTo = [&](std::size_t from, std::string_view end) {
        const std::size_t at = text.find(end, from);
        return at == std::string_view::npos ? text.size() : at + end.size();
    };
    for (std::size_t i = 0; i < text.size();) {
        const char c = text[i];
        if (c == '\n') {
            ++line;
            lineStart = ++i;
            continue;
        }
        if (c != '<') {
            ++i;
            continue;
        }
        std::size_t end;
        const std::string_view rest = text.substr(i);
        if (rest.starts_with("<!--"))
            end = skipTo(i + 4, "-->");
        else if (rest.starts_with("<![CDATA["))
            end = skipTo(i + 9, "]]>");
        else if (rest.starts_with("<?"))
            end = skipTo(i + 2, "?>");
        else if (rest.starts_with("<!"))
            end = skipTo(i + 2, ">");
        else {
            // A tag: to its '>', past quoted attribute values, which may hold '>'.
            char quote = 0;
            end = i + 1;
            for (; end < text.size(); ++end) {
                const char t = text[end];
                if (quote)
                    quote = t == quote ? 0 : quote;
                else if (t == '"' || t == '\'')
                    quote = t;
                else if (t == '>')
                    break;
            }
            const bool closing = rest.size() > 1 && rest[1] == '/';
            const bool empty = end < text.size() && end > i && text[end - 1] == '/';
            if (closing)
                --depth;
            else if (!empty && ++depth > limit)
                return { line, int(i - lineStart) + 1 };
            end = std::min(end + 1, text.size());
        }
        // Count the lines the skipped part held.
        for (std::size_t k = i; k < end; ++k)
            if (text[k] == '\n') {
                ++line;
                lineStart = k + 1;
            }
        i = end;
    }
    return {};
}

} // namespace gw::model::detail
