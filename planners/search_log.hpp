// The sequences a search tried, kept for a plan's trace (docs/trace.md, "SEARCH").
#pragma once

#include <nlohmann/json.hpp>
#include <vector>

#include "planners/search.hpp"

namespace selfsim {

/// Keeps the first `limit` sequences a search tells it of (SearchOptions::listener) and counts
/// the rest, so that a long search cannot fill the memory.
class SearchLog : public SearchListener {
 public:
  /// How many sequences a trace records by default.
  static constexpr long long kDefaultLimit = 10000;
  explicit SearchLog(long long limit = kDefaultLimit) : limit_(limit) {}
  void sequence_tried(const TriedSequence& sequence) override;
  const std::vector<TriedSequence>& sequences() const { return sequences_; }
  long long omitted() const { return omitted_; }
  long long limit() const { return limit_; }
  /// The id of the sequence that met the goals, or -1.
  long long chosen() const { return chosen_; }

 private:
  long long limit_;
  long long omitted_ = 0;
  long long chosen_ = -1;
  std::vector<TriedSequence> sequences_;
};

/// The trace's `search`: the strategy, the limit, the sequences kept, how many were omitted, the
/// one chosen.
nlohmann::ordered_json search_json(const SearchLog& log, const std::string& strategy);

}  // namespace selfsim
