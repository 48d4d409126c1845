#include "model/analyses/AnalysisList.h"

#include <stdexcept>
#include <string>

#include "model/analyses/Analysis.h"

namespace sinew::model {

AnalysisList::AnalysisList() = default;
AnalysisList::~AnalysisList() = default;

AnalysisList::AnalysisList(const AnalysisList& other) {
  for (const auto& a : other.items_)
    items_.emplace_back(static_cast<Analysis*>(a->clone().release()));
  detachAll();
}

AnalysisList& AnalysisList::operator=(const AnalysisList& other) {
  if (this != &other) *this = AnalysisList(other);
  return *this;
}

AnalysisList::AnalysisList(AnalysisList&& other) noexcept : items_(std::move(other.items_)) {
  detachAll();
}

AnalysisList& AnalysisList::operator=(AnalysisList&& other) noexcept {
  items_ = std::move(other.items_);
  detachAll();
  return *this;
}

void AnalysisList::detachAll() {
  for (auto& a : items_) a->clearModel();
}

Analysis& AnalysisList::add(std::unique_ptr<Analysis> analysis, const Model& owner) {
  if (!analysis) throw std::invalid_argument("Model::addAnalysis: null analysis");
  analysis->setModel(owner);
  items_.push_back(std::move(analysis));
  return *items_.back();
}

Analysis& AnalysisList::at(int i) const {
  if (i < 0 || i >= size())
    throw std::out_of_range("Model: analysis index " + std::to_string(i) + " out of range; the model has " +
                            std::to_string(size()));
  return *items_[size_t(i)];
}

}  // namespace sinew::model
