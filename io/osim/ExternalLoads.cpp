#include "io/osim/ExternalLoads.h"

#include "io/Storage.h"
#include "io/osim/OsimReader.h"
#include "io/osim/XmlTree.h"

namespace sinew::io {
namespace {

const XmlElement& findExternalLoads(const XmlDocument& doc) {
  if (doc.root.tag == "ExternalLoads") return doc.root;
  if (const XmlElement* e = doc.root.child("ExternalLoads")) return *e;
  throw OsimError(doc.source, doc.root.line, "<" + doc.root.tag + ">",
                  "the file holds no <ExternalLoads>",
                  "give an ExternalLoads file (<ExternalLoads><objects><ExternalForce>..)");
}

std::unique_ptr<model::ExternalForce> readForce(const XmlElement& e, const std::string& file,
                                                const model::ComponentRegistry& registry,
                                                OsimWarnings& warnings) {
  if (e.tag != "ExternalForce")
    throw OsimError(file, e.line, "<" + e.tag + ">", "an ExternalLoads set holds ExternalForce only",
                    "remove it or move it to the model's ForceSet");
  auto force = std::make_unique<model::ExternalForce>();
  ModelReadResult diagnostics;
  fillComponent(e, *force, registry, file, diagnostics);
  for (OsimWarning& w : diagnostics.warnings) warnings.push_back(std::move(w));
  return force;
}

}  // namespace

ExternalLoads readExternalLoads(const std::filesystem::path& path,
                                const model::ComponentRegistry& registry) {
  const XmlDocument doc = readXmlFile(path);
  const XmlElement& loads = findExternalLoads(doc);
  ExternalLoads out;
  out.name = std::string(loads.name());
  const std::optional<std::string_view> dataFile = loads.childText("datafile");
  if (!dataFile || dataFile->empty())
    throw OsimError(doc.source, loads.line, "ExternalLoads '" + out.name + "'",
                    "no <datafile> is given", "name the .mot/.sto file that holds the loads");
  out.dataFile = path.parent_path() / std::string(*dataFile);
  if (const XmlElement* objects = loads.child("objects"))
    for (const XmlElement& e : objects->children)
      out.forces.push_back(readForce(e, doc.source, registry, out.warnings));
  const Storage data = Storage::read(out.dataFile);
  for (auto& force : out.forces) force->setDataFrom(data);
  return out;
}

}  // namespace sinew::io
