#pragma once
// The model selection tests' lookup of one candidate's score by name.
#include <stdexcept>
#include <string>

#include "skydome/sky/model_selection.hpp"

namespace skydome::test {

inline const CandidateScore& ScoreOf(const ModelSelectionResult& r, const std::string& name) {
  for (const CandidateScore& s : r.scores)
    if (s.name == name) return s;
  throw std::runtime_error("no candidate " + name);
}

}  // namespace skydome::test
