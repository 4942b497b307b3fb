# Script mode helper of embed_text(): writes the file as a raw string literal.
file(READ "${IN}" content)
set(delim "FABPLAN_EMBED")
file(WRITE "${OUT}" "// Generated from ${IN}; do not edit.\n#include <string_view>\nnamespace fabplan::embedded {\nstd::string_view ${SYMBOL}() {\n  static constexpr char text[] = R\"${delim}(${content})${delim}\";\n  return {text, sizeof(text) - 1};\n}\n}  // namespace fabplan::embedded\n")
