#pragma once
// Values in .osim element text (osim-format.md section 1, value syntax).
//
//   numbers   std::from_chars, with a leading '+' allowed; Inf, -Inf, infinity,
//             -infinity (any case) are infinite; nan is rejected, because a NaN
//             parameter would only surface later as a NaN state;
//   lists     whitespace-separated, leading/trailing spaces ignored;
//   booleans  true/false (any case);
//   integers  decimal.
// The parsing rules and the try*/format* functions are in io/TextValues.h; the
// read* functions here throw OsimError naming the file, the line and the element,
// with the text.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "io/TextValues.h"
#include "io/osim/XmlTree.h"

namespace sinew::io {

/// Where a value came from, for messages.
/// Views: the strings they point to must outlive every call that uses them.
struct ValueSource {
  std::string_view file;
  std::string_view owner;  // the component, e.g. "Body 'r_humerus'"; may be empty
};

double readDouble(const XmlElement& e, const ValueSource& source);
bool readBool(const XmlElement& e, const ValueSource& source);
long long readInteger(const XmlElement& e, const ValueSource& source);
/// A list of numbers; `expectedCount` < 0 accepts any count.
std::vector<double> readDoubleList(const XmlElement& e, const ValueSource& source,
                                   int expectedCount = -1);

}  // namespace sinew::io
