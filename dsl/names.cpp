// Quoting and "did you mean" for every message, name look-ups, and goals' names checked.
#include "dsl/names.hpp"

#include <algorithm>
#include <cctype>

#include "dsl/lexer.hpp"

namespace selfsim {

namespace {

// Edits (insert, delete, substitute, swap two neighbours) turning `a` into `b`: `adn` is one
// swap from `and`.
std::size_t edit_distance(const std::string& a, const std::string& b) {
  const std::size_t width = b.size() + 1;
  std::vector<std::size_t> d((a.size() + 1) * width);
  const auto at = [&](std::size_t i, std::size_t j) -> std::size_t& { return d[i * width + j]; };
  for (std::size_t i = 0; i <= a.size(); ++i) at(i, 0) = i;
  for (std::size_t j = 0; j <= b.size(); ++j) at(0, j) = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
      at(i, j) = std::min({at(i - 1, j) + 1, at(i, j - 1) + 1, at(i - 1, j - 1) + cost});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) {
        at(i, j) = std::min(at(i, j), at(i - 2, j - 2) + 1);
      }
    }
  }
  return at(a.size(), b.size());
}

std::string lowercase(std::string text) {
  for (char& c : text) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return text;
}

}  // namespace

std::string closest_match(const std::string& word, const std::vector<std::string>& candidates) {
  // Nobody misspells a name of hundreds of bytes: no suggestion, and no edit distance over it.
  if (word.size() > kMaxQuotedBytes) return "";
  std::string best;
  std::size_t best_distance = std::max<std::size_t>(1, word.size() / 3) + 1;
  for (const std::string& candidate : candidates) {
    // The distance is at least the difference in length: skip what cannot be close (and keep
    // huge words from costing quadratic time).
    const std::size_t longer = std::max(word.size(), candidate.size());
    if (longer - std::min(word.size(), candidate.size()) >= best_distance) continue;
    // A word that differs only in case ("IN" for "in") is as close as a word can be.
    const std::size_t distance =
        lowercase(word) == lowercase(candidate) ? 0 : edit_distance(word, candidate);
    if (distance < best_distance) {
      best_distance = distance;
      best = candidate;
    }
  }
  return best;
}

std::string quoted(const std::string& name) {
  if (name.size() <= kMaxQuotedBytes) return "`" + name + "`";
  // Cut at a character's start, never inside a UTF-8 sequence.
  std::size_t cut = kMaxQuotedBytes - 20;
  while (cut > 0 && (static_cast<unsigned char>(name[cut]) & 0xC0) == 0x80) --cut;
  return "`" + name.substr(0, cut) + "...` (" + std::to_string(name.size()) + " bytes)";
}

std::string did_you_mean(const std::string& word, const std::vector<std::string>& candidates) {
  const std::string closest = closest_match(word, candidates);
  return closest.empty() ? std::string() : "; did you mean " + quoted(closest) + "?";
}

std::string did_you_mean_or_choices(const std::string& word,
                                    const std::vector<std::string>& candidates,
                                    const std::string& label) {
  std::string suggestion = did_you_mean(word, candidates);
  if (!suggestion.empty()) return suggestion;
  std::string list;
  for (const std::string& candidate : candidates) list += (list.empty() ? "" : ", ") + candidate;
  return " (" + label + ": " + list + ")";
}

std::string unknown_name(const std::string& kind, const std::string& name) {
  return "unknown " + kind + " " + quoted(name);
}

NameLookup look_up_name(const std::string& name, const std::vector<std::string>& names,
                        const std::string& kind, const std::string& missing) {
  const auto found = std::find(names.begin(), names.end(), name);
  if (found != names.end()) return {static_cast<int>(found - names.begin()), ""};
  return {-1, (missing.empty() ? unknown_name(kind, name) : missing) + did_you_mean(name, names)};
}

NameLookup look_up_goal_set(const GoalFile& file, const std::string& name) {
  return look_up_name(name, file.set_names(), "goal set",
                      "no goal set " + quoted(name) + " in the file");
}

std::string with_article(const std::string& noun) {
  return (noun[0] == 'a' || noun[0] == 'o' ? "an " : "a ") + noun;
}

namespace {

void collect(const Clause& clause, std::vector<NameUse>& uses) {
  const auto add = [&](const Term& term, NameRole role) {
    if (term.kind == Term::Kind::kName) uses.push_back({term.name, role, term.place});
  };
  switch (clause.kind()) {
    case Clause::Kind::kFact: {
      NameRole left = NameRole::kAny, right = NameRole::kAny;
      if (clause.relation() == Relation::kIn) left = NameRole::kThing, right = NameRole::kPlace;
      if (clause.relation() == Relation::kCarries) {
        left = NameRole::kAgent, right = NameRole::kObject;
      }
      add(clause.arg(0), left);
      add(clause.arg(1), right);
      break;
    }
    case Clause::Kind::kAttitude: {
      const Specifier agent = clause.agent();
      if (agent.kind == Specifier::Kind::kName) {
        uses.push_back({agent.name, NameRole::kAgent, agent.place});
      }
      if (const std::optional<Term> object = clause.object()) add(*object, NameRole::kThing);
      if (clause.inner()) collect(*clause.inner(), uses);
      break;
    }
    case Clause::Kind::kNot:
      collect(*clause.inner(), uses);
      break;
    case Clause::Kind::kAnd:
    case Clause::Kind::kOr:
      for (const Clause& operand : clause.operands()) collect(operand, uses);
      break;
  }
}

std::string role_name(NameRole role) {
  switch (role) {
    case NameRole::kAgent:
      return "agent";
    case NameRole::kObject:
      return "object";
    case NameRole::kThing:
      return "object or agent";
    case NameRole::kPlace:
      return "region or container";
    case NameRole::kAny:
      return "agent, object or region";
  }
  return "name";
}

class Resolver {
 public:
  Resolver(const NameTable& names, const std::string& source)
      : lines_(source.empty() ? std::vector<std::string>{} : split_lines(source)) {
    for (const NameTable::Agent& agent : names.agents) agents_.push_back(agent.name);
    objects_ = names.objects;
    objects_.insert(objects_.end(), names.object_kinds.begin(), names.object_kinds.end());
    regions_ = names.regions;
  }

  void check(const NameUse& use) const {
    const bool agent = among(use.name, agents_);
    const bool object = among(use.name, objects_);
    const bool region = among(use.name, regions_);
    bool fits = false;
    std::vector<std::string> candidates;
    switch (use.role) {
      case NameRole::kAgent:
        fits = agent;
        candidates = agents_;
        break;
      case NameRole::kObject:
        fits = object;
        candidates = objects_;
        break;
      case NameRole::kThing:
        fits = object || agent;
        candidates = join({&objects_, &agents_});
        break;
      case NameRole::kPlace:
        fits = region || object;
        candidates = join({&regions_, &objects_});
        break;
      case NameRole::kAny:
        fits = agent || object || region;
        candidates = join({&agents_, &objects_, &regions_});
        break;
    }
    if (fits) return;
    std::string message;
    if (agent || object || region) {
      const std::string what = agent ? "an agent" : object ? "an object" : "a region";
      message = quoted(use.name) + " is " + what + ", but " + with_article(role_name(use.role)) +
                " is needed here";
    } else {
      message = unknown_name(role_name(use.role), use.name) + did_you_mean(use.name, candidates);
    }
    std::string line;
    if (use.place.line >= 1 && use.place.line <= static_cast<int>(lines_.size())) {
      line = lines_[use.place.line - 1];
    }
    throw InputError({use.place, message, line});
  }

 private:
  static bool among(const std::string& name, const std::vector<std::string>& names) {
    return std::find(names.begin(), names.end(), name) != names.end();
  }

  static std::vector<std::string> join(
      std::initializer_list<const std::vector<std::string>*> lists) {
    std::vector<std::string> all;
    for (const auto* list : lists) all.insert(all.end(), list->begin(), list->end());
    return all;
  }

  std::vector<std::string> lines_;
  std::vector<std::string> agents_, objects_, regions_;
};

}  // namespace

std::vector<NameUse> collect_names(const Clause& clause) {
  std::vector<NameUse> uses;
  collect(clause, uses);
  return uses;
}

std::vector<NameUse> collect_names(const GoalFile& file) {
  std::vector<NameUse> uses;
  for (const GoalSet& set : file.sets) {
    for (const Goal& goal : set.goals) collect(*goal.clause, uses);
  }
  return uses;
}

void resolve_names(const GoalFile& file, const NameTable& names, const std::string& source) {
  const Resolver resolver(names, source.empty() ? file.source() : source);
  for (const NameUse& use : collect_names(file)) resolver.check(use);
}

void resolve_names(const Clause& clause, const NameTable& names, const std::string& source) {
  const Resolver resolver(names, source);
  for (const NameUse& use : collect_names(clause)) resolver.check(use);
}

}  // namespace selfsim
