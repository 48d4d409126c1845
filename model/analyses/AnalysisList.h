#pragma once
// The analyses a Model owns (Model::addAnalysis). Copying the list clones every
// analysis; copies and moves detach the analyses from their model (the owning
// Model re-attaches them: addAnalysis, updAnalysis, model::Manager), so no
// analysis ever points at a moved-from or destroyed Model.
#include <memory>
#include <vector>

namespace sinew::model {

class Analysis;
class Model;

class AnalysisList {
 public:
  AnalysisList();
  AnalysisList(const AnalysisList& other);
  AnalysisList& operator=(const AnalysisList& other);
  AnalysisList(AnalysisList&& other) noexcept;
  AnalysisList& operator=(AnalysisList&& other) noexcept;
  ~AnalysisList();

  /// Takes ownership and attaches the analysis to `owner`.
  Analysis& add(std::unique_ptr<Analysis> analysis, const Model& owner);
  int size() const { return static_cast<int>(items_.size()); }
  /// Throws std::out_of_range. Results are updated through a const list: the
  /// analyses record, they are not part of the model's description.
  Analysis& at(int i) const;

 private:
  void detachAll();
  std::vector<std::unique_ptr<Analysis>> items_;
};

}  // namespace sinew::model
