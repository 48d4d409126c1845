#pragma once
// Writing a sinew::model::Model as an .osim file (document version 40600),
// generically through the components' reflective properties:
//   - a value property is written when it was set (read or assigned) or differs
//     from its default, as <name>text</name>;
//   - objects and lists by their XmlForm (model/Property.h): Element, InlineObject,
//     NamedObject, Set (<XxxSet name=".."><objects>..</objects><groups/></XxxSet>);
//   - the XML kept verbatim by the reader (components and containers that are
//     pending, a Set's <groups>) goes back where it came from: a list's kept
//     items after its known items, a component's kept elements after its
//     properties.
// Reading the written file gives the same components and property values.
#include <filesystem>
#include <string>

#include "io/WriteMode.h"
#include "model/Model.h"

namespace sinew::io {

/// The whole document: <?xml ..?><OpenSimDocument Version="40600"><Model ..>.
std::string formatOsim(const model::Model& model);

/// Writes formatOsim(model) to `path`. With WriteMode::RefuseExisting (the
/// default) an existing file is left alone and std::runtime_error names it.
void writeOsim(const model::Model& model, const std::filesystem::path& path,
               WriteMode mode = WriteMode::RefuseExisting);

}  // namespace sinew::io
