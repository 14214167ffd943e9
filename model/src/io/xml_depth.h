#pragma once

#include <string_view>

namespace gw::model::detail {

/// Where (1-based line and column) the first element of `text` opens that is nested deeper than
/// `limit` elements; {0, 0} when none is. A scan of the text alone, without recursion, run before a
/// parser that recurses (urdfdom's TinyXML) or a tree of elements is built. Comments, CDATA,
/// processing instructions, declarations and quoted attribute values are skipped as XML has them.
struct DepthProblem {
    int line = 0, column = 0;
    explicit operator bool() const { return line > 0; }
};
DepthProblem tooDeep(std::string_view text, int limit);

} // namespace gw::model::detail
