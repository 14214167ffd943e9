# cmake -DINPUT=file -DOUTPUT=file.cpp -P EmbedText.cmake: writes the text of INPUT as the C++ string
# graspwright::model::detail::schemaText().
file(READ "${INPUT}" content HEX)
string(REGEX REPLACE "([0-9a-f][0-9a-f])" "0x\\1," content "${content}")
file(WRITE "${OUTPUT}" "// Generated from ${INPUT}; do not edit.\n#include <string_view>\n"
    "namespace gw::model::detail {\nstatic const char kSchema[] = {${content} 0};\n"
    "std::string_view schemaText() { return {kSchema, sizeof(kSchema) - 1}; }\n}\n")
