#pragma once
// Text from input files (file names, strings, lines) made safe to print to a terminal.

#include <string>
#include <string_view>

namespace fabplan {

// `text` with every byte that could move the cursor, change colours or garble the terminal
// written as an escape: a line feed as \n, other control characters (below 0x20, 0x7f and the
// C1 controls U+0080 to U+009F) and bytes that are not valid UTF-8 as \xNN. Valid UTF-8 otherwise
// stays as it is ("Haus-ä.ldr" reads as itself), and so does a backslash. Printing its output
// again changes nothing.
[[nodiscard]] std::string printable(std::string_view text);

}  // namespace fabplan
