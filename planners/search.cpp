// The search (Algorithm 1): sequences of actions simulated from snapshots at action boundaries
// (or, for the literal strategy, from the start), cut on the frame a goal is broken, ordered by
// relevance and the estimate of what the open goals still need.
#include "planners/search.hpp"

#include <algorithm>
#include <chrono>
#include <map>
#include <memory>
#include <queue>
#include <stdexcept>
#include <unordered_set>

#include "planners/concealment.hpp"
#include "planners/search_budget.hpp"
#include "planners/search_estimate.hpp"
#include "planners/search_node.hpp"
#include "planners/search_runs.hpp"
#include "planners/search_samples.hpp"

namespace selfsim {
namespace {

using Clock = std::chrono::steady_clock;
using search_detail::BoundaryPtr;
using search_detail::Candidate;
using search_detail::End;
using search_detail::Entities;
using search_detail::Node;
using search_detail::NodePtr;
using search_detail::Outcome;
using search_detail::StepFrames;

constexpr double kSecondsPerStep = 30.0;     // what one action still needed is taken to cost
constexpr double kGuessActionSeconds = 1.0;  // an action not simulated yet is taken to last
constexpr double kSecondsPerAction = 10.0;   // what each action of a sequence adds besides its time
constexpr int kProgressEvery = 16;           // simulations between progress calls

class Searcher {
 public:
  Searcher(const Problem& problem, const SearchOptions& options, const ProgressCallback& progress)
      : problem_(problem),
        options_(options),
        progress_(progress),
        concealment_(concealment_of(problem.model(), problem.simulator().goals())),
        sim_(problem.simulator()),
        sampler_(sim_),
        started_(Clock::now()) {
    if (problem.goals().empty()) throw std::invalid_argument("search: the problem has no goals");
    types_ = options.actions.empty() ? problem.registry().names() : options.actions;
    for (const std::string& name : types_) {
      const ActionType& type = problem.registry().at(name);  // InputError for an unknown name
      instances_.emplace(name, type.factory());
    }
    if (offers_concealment(concealment_, options.concealing_headings, problem.model(),
                           sim_.world())) {
      sim_.services().provide(&concealment_);
    }
    initial_ = sim_.snapshot();
    result_.seed = problem.options().seed;
    result_.stats.strategy = strategy_name(options.strategy);
    for (const GoalProgress& goal : sim_.goals().goals()) {
      result_.fates.push_back(GoalFate{goal.text, 0, 0, -1});
      hides_something_ = hides_something_ || search_detail::forbids_being_seen(goal);
    }
    // The empty sequence is the closest until something beats it.
    best_goals_met_ = search_detail::goals_met_if_ended(sim_.goals(), sim_.frame());
  }

  SearchResult run() {
    auto root = std::make_shared<Node>();
    root->state = initial_;
    root->initial = true;
    root->h = estimate(*root, root->state.mind.believed());
    switch (options_.strategy) {
      case SearchStrategy::kDepthFirst:
      case SearchStrategy::kLiteral:
        depth_first(root, options_.max_depth);
        break;
      case SearchStrategy::kIterativeDeepening:
        for (int limit = 1; limit <= options_.max_depth && !result_.found && !stopped(); ++limit) {
          seen_.clear();  // each iteration is a search of its own
          depth_first(root, limit);
        }
        break;
      case SearchStrategy::kBestFirst:
        best_first(root);
        break;
    }
    if (result_.found) minimise();
    if (!result_.found) {
      result_.steps = best_steps_;
      result_.goals_met = best_goals_met_;
    }
    result_.stats.wall_ms =
        std::chrono::duration<double, std::milli>(Clock::now() - started_).count();
    return result_;
  }

 private:
  int estimate(const Node& node, const WorldState& world) const {
    return search_detail::open_goal_steps(problem_.model(), node.state.goals, node.state.mind,
                                          world, sim_.agent(), failed_concealments_);
  }
  int estimate(const Node& node) const { return estimate(node, node.state.mind.believed()); }

  // Stops for a counted budget first (deterministic); the wall clock and Ctrl-C only as safety.
  bool stopped() { return search_detail::budget_spent(options_, started_, result_.stats); }

  std::vector<Candidate> candidates(const Node& node) {
    ++result_.stats.expanded;
    const ActionQuery query{sim_.scene_ptr(), sim_.agent(), &node.state.mind.believed(), sim_.dt(),
                            &sim_.services()};
    std::vector<Candidate> list;
    // Goals already decided (an `eventually` met) no longer make a candidate relevant.
    Entities entities = search_detail::goal_entities(problem_.model(), node.state.goals);
    search_detail::add_places_of_objects(problem_.model(), node.state.mind.believed(), sim_.agent(),
                                         entities);
    const std::uint64_t world_key = search_detail::world_key(node.state.mind.believed());
    for (const std::string& name : types_) {
      const Action& action = *instances_.at(name);
      const ActionType& type = problem_.registry().at(name);
      if (!action.applicable(query).applicable) continue;
      const std::string seed_key = search_detail::seed_port(type);
      for (const ActionParams& params : all_valid_parameters(action, query)) {
        Candidate candidate{&type, params, 0, 0, {}, 0};
        // Every motion is bound to the seed it is checked with, so the plan replays it.
        if (!seed_key.empty() && !params.has(seed_key))
          candidate.params.set(seed_key, std::to_string(result_.seed));
        // The same action from the same world failed at once before: it would again.
        candidate.failure_key = search_detail::failure_key(name, candidate.params, world_key);
        if (failed_at_once_.count(candidate.failure_key) > 0) {
          ++result_.stats.known_failures;
          continue;
        }
        if (options_.relevance != Relevance::kOff &&
            !search_detail::relevant(type, params, problem_.model(), entities, sim_.agent(),
                                     node.state.mind.believed())) {
          if (options_.relevance == Relevance::kPrune) continue;
          candidate.tier = 1;
        }
        WorldState expected = node.state.mind.believed();
        for (const Expectation& e : action.expectations(query, params)) {
          apply_expectation(e, expected);
        }
        candidate.estimate = estimate(node, expected);
        candidate.expected = std::move(expected);
        list.push_back(std::move(candidate));
      }
    }
    if (options_.relevance != Relevance::kOff) {
      std::stable_sort(list.begin(), list.end(), [](const Candidate& a, const Candidate& b) {
        return a.tier != b.tier ? a.tier < b.tier : a.estimate < b.estimate;
      });
    }
    return list;
  }

  // Runs the action just begun to its end or to a cut; `status` is its first tick's.
  Outcome finish_action(const Node& parent, const Candidate& candidate, std::int64_t start,
                        bt::Status status) {
    Outcome out;
    std::int64_t frames = 0;
    const auto violated = [&] {
      if (!sim_.goals().any_failed()) return false;
      out.end = End::kViolated;
      out.frame = sim_.frame();
      if (search_detail::learn_failed_concealments(problem_.model(), sim_.goals(), sim_.world(),
                                                   sim_.agent(), failed_concealments_)) {
        ++lessons_;
      }
      return true;
    };
    while (status == bt::Status::kRunning) {
      sim_.settle();
      ++frames;
      ++result_.stats.frames;
      if (violated()) return out;
      if (frames > options_.max_action_frames) {
        out.end = End::kTooLong;
        out.reason =
            "still running after " + std::to_string(options_.max_action_frames) + " frames";
        return out;
      }
      if (result_.stats.frames >= options_.max_frames) {
        out.end = End::kBudget;
        return out;
      }
      status = sim_.advance();
    }
    if (status != bt::Status::kSuccess) {
      out.end = End::kActionFailed;
      out.reason = sim_.failure_reason();
      // Remembered only when the work decided it: a motion the wall-time safety limit ended
      // might succeed on a quieter machine.
      out.at_once = frames == 0 && out.reason.find("safety_time_limit") == std::string::npos;
      out.frame = sim_.frame();
      return out;
    }
    auto next = std::make_shared<Node>();
    next->state = sim_.snapshot();
    next->parent = parent.weak_from_this().lock();  // none for the literal loop's stand-in
    next->sequence = result_.stats.simulations;
    next->steps = parent.steps;
    next->steps.push_back(PlanStep{candidate.type->name, candidate.params, start, sim_.frame()});
    sim_.settle();
    ++result_.stats.frames;
    out.steps = next->steps;
    if (violated()) return out;
    out.goals_met = search_detail::goals_met_if_ended(sim_.goals(), sim_.frame());
    out.met = out.goals_met == static_cast<int>(sim_.goals().goals().size());
    next->g = sim_.time();
    next->h = estimate(*next, next->state.mind.believed());
    out.frame = sim_.frame();
    out.node = std::move(next);
    return out;
  }

  Outcome simulate_from_snapshot(const Node& parent, const Candidate& candidate) {
    sim_.restore(parent.state);
    sim_.set_tree(
        bt::Tree(candidate.type->name,
                 bt::action(problem_.registry(), candidate.type->name, candidate.params)));
    const std::int64_t start = parent.initial ? sim_.frame() + 1 : sim_.frame();
    const bt::Status status = parent.initial ? sim_.advance() : sim_.tick_in_frame();
    return finish_action(parent, candidate, start, status);
  }

  // The paper's loop (Algorithm 1): a simulation goes on into the next action while its
  // sequence continues; once it has ended (a goal broken, an action failed, the depth reached,
  // a repeated state) the next sequence is simulated again from the start. Going on is done by
  // restoring the state the simulation ended its last action in (`live_`), which costs no frame.
  Outcome simulate_from_start(const Node& parent, const Candidate& candidate) {
    if (live_.get() == &parent) return simulate_from_snapshot(parent, candidate);
    std::vector<PlanStep> steps = parent.steps;
    steps.push_back(PlanStep{candidate.type->name, candidate.params, 0, 0});
    sim_.restore(initial_);
    sim_.set_tree(sequence_tree(steps, problem_.registry(), "literal"));
    StepFrames frames;
    sim_.add_listener(&frames);
    bt::Status status = sim_.advance();
    // Every earlier action runs to its end again, then the last one as from a snapshot.
    Node start_node;
    start_node.steps = parent.steps;
    while (status == bt::Status::kRunning && frames.starts.size() < steps.size()) {
      sim_.settle();
      ++result_.stats.frames;
      if (sim_.goals().any_failed()) break;
      status = sim_.advance();
    }
    sim_.remove_listener(&frames);
    if (frames.starts.size() < steps.size()) {  // cannot happen: the prefix is determined
      return Outcome{End::kActionFailed, nullptr, {}, false, 0, 0, "the sequence did not replay"};
    }
    return finish_action(start_node, candidate, frames.starts.back(), status);
  }

  // The boundaries of the found plan, from the start to its end; empty when some are not kept
  // (the literal loop keeps none).
  std::vector<BoundaryPtr> found_chain() const {
    std::vector<BoundaryPtr> chain;
    for (NodePtr node = found_; node; node = node->parent) chain.push_back(node);
    std::reverse(chain.begin(), chain.end());
    if (chain.size() != result_.steps.size() + 1 || !chain.front()->initial ||
        options_.strategy == SearchStrategy::kLiteral) {
      chain.clear();
    }
    return chain;
  }

  // A found plan loses every action it does not need: each in turn is left out, and the plan
  // without it is kept when it still meets every goal (for every motion sample). The plan
  // without step i is simulated from the boundary before step i, which it shares with the plan
  // (from the start when the search did not keep the boundaries). Goals the start already
  // meets leave the empty plan.
  void minimise() {
    std::vector<PlanStep>& steps = result_.steps;
    std::vector<BoundaryPtr> chain = found_chain();
    for (std::size_t i = 0; i < steps.size();) {
      std::vector<PlanStep> shorter = steps;
      shorter.erase(shorter.begin() + static_cast<std::ptrdiff_t>(i));
      ++result_.stats.minimise_checks;
      std::vector<BoundaryPtr> trial(
          chain.begin(), chain.begin() + static_cast<std::ptrdiff_t>(chain.empty() ? 0 : i + 1));
      long long& frames = result_.stats.frames;
      const bool met = chain.empty() ? search_detail::meets_goals_from_start(
                                           sim_, initial_, problem_.registry(), shorter, frames)
                                     : search_detail::meets_goals_from(sim_, problem_.registry(),
                                                                       shorter, trial, i, frames);
      if (met && holds_for_motion_samples(shorter)) {
        steps = shorter;
        if (!chain.empty()) chain = std::move(trial);
      } else {
        ++i;
      }
    }
  }

  // Does the plan hold for the other motion samples (search_samples.hpp)? A goal that forbids
  // being seen broken in one is booked in its fate.
  bool holds_for_motion_samples(const std::vector<PlanStep>& steps) {
    return search_detail::held(
        search_detail::plan_samples_broken(problem_, steps, options_, result_.stats),
        result_.fates);
  }

  // The same for the action just simulated, its samples made from the same boundary: a
  // sequence is cut at the first action that shows what must stay hidden in some sample.
  bool action_holds_for_motion_samples(const Node& parent, const Candidate& candidate) {
    if (!hides_something_) return true;
    return search_detail::held(search_detail::action_samples_broken(
                                   sampler_, parent.state, parent.initial, problem_.registry(),
                                   *candidate.type, candidate.params, options_, result_.stats),
                               result_.fates);
  }

  // Simulates one candidate and books what became of the sequence.
  Outcome attempt(const Node& parent, const Candidate& candidate) {
    Outcome out = options_.strategy == SearchStrategy::kLiteral
                      ? simulate_from_start(parent, candidate)
                      : simulate_from_snapshot(parent, candidate);
    SearchStats& stats = result_.stats;
    ++stats.simulations;
    // An action that failed at once is not tried again from the same world (candidates()).
    if (out.end == End::kActionFailed && out.at_once) failed_at_once_.insert(candidate.failure_key);
    const int depth = static_cast<int>(parent.steps.size()) + 1;
    stats.max_depth_reached = std::max(stats.max_depth_reached, depth);
    if (out.end == End::kContinues && !action_holds_for_motion_samples(parent, candidate)) {
      out.end = End::kViolated;  // booked as the sample's break, not by book_fates
      out.met = false;
    }
    if (out.met && !holds_for_motion_samples(out.steps)) out.met = false;
    // A state reached before (by a sequence tried earlier) is not expanded again.
    if (!out.met && out.end == End::kContinues &&
        !seen_
             .insert(
                 search_detail::state_key(out.node->state.mind.believed(), out.node->state.goals))
             .second) {
      out.end = End::kRepeats;
      ++stats.repeated_states;
    }
    live_ = out.end == End::kContinues && !out.met ? out.node : nullptr;
    if (out.met) {
      result_.found = true;
      found_ = out.node;
      result_.steps = out.steps;
      result_.goals_met = out.goals_met;
    } else {
      ++stats.failed_sequences;
      book_fates(out);
      if (out.end == End::kContinues && out.goals_met > best_goals_met_) {
        best_goals_met_ = out.goals_met;
        best_steps_ = out.steps;
      }
    }
    if (options_.listener != nullptr) tell(parent, candidate, out);
    if (progress_ && stats.simulations % kProgressEvery == 1) {  // the first, then every 16th
      progress_(
          SearchProgress{stats, depth, best_goals_met_, static_cast<int>(result_.fates.size())});
    }
    return out;
  }

  // Tells the listener what became of the sequence just simulated (search.hpp, TriedSequence).
  void tell(const Node& parent, const Candidate& candidate, const Outcome& out) const {
    static const char* const kEnds[] = {"unmet",    "action_failed", "violated",
                                        "too_long", "cut",           "repeated"};
    TriedSequence tried{result_.stats.simulations - 1,
                        parent.sequence,
                        parent.steps,
                        out.met ? "met" : kEnds[static_cast<int>(out.end)],
                        "",
                        sim_.frame()};
    tried.steps.push_back(PlanStep{candidate.type->name, candidate.params, 0, 0});
    tried.goal = search_detail::telling_goal(sim_.goals(), sim_.frame(), tried.end);
    options_.listener->sequence_tried(tried);
  }

  void book_fates(const Outcome& out) {
    if (out.end == End::kViolated || out.end == End::kContinues) {
      search_detail::book_fates(sim_.goals(), sim_.frame(), out.end == End::kViolated,
                                result_.fates);
    }
  }

  bool depth_first(const NodePtr& node, int limit) {
    if (static_cast<int>(node->steps.size()) >= limit) return false;
    for (const Candidate& candidate : candidates(*node)) {
      if (stopped()) return false;
      const Outcome out = attempt(*node, candidate);
      if (result_.found) return true;
      if (out.end == End::kContinues && depth_first(out.node, limit)) return true;
    }
    return false;
  }

  // What a sequence has cost: its simulated seconds and kSecondsPerAction for each action.
  static double cost(const Node& node) {
    return node.g + kSecondsPerAction * static_cast<double>(node.steps.size());
  }

  // Lazy best-first: a boundary is expanded into its candidates without simulating them; a
  // candidate is simulated when it comes first. Priority: simulated seconds plus the estimate
  // (kSecondsPerStep per action still needed); ties in the order they were made.
  //
  // What the search learns (failed concealments) only raises estimates; an entry queued before
  // the last lesson has its priority worked out again when it comes first, and goes back into
  // the queue if it rose.
  void best_first(const NodePtr& root) {
    struct Entry {
      double f;
      long long order;
      NodePtr node;
      std::shared_ptr<Candidate> candidate;  // null: expand `node`
      int tier = 0;                          // of the candidate, or of the one that made `node`
      long long lessons = 0;                 // lessons_ when f was worked out
    };
    const auto later = [](const Entry& a, const Entry& b) {
      return a.f != b.f ? a.f > b.f : a.order > b.order;
    };
    const auto priority = [this](const Entry& e) {
      if (!e.candidate)
        return cost(*e.node) + estimate(*e.node) * kSecondsPerStep + e.tier * 1000.0;
      return cost(*e.node) + kGuessActionSeconds + kSecondsPerAction +
             estimate(*e.node, e.candidate->expected) * kSecondsPerStep + e.tier * 1000.0;
    };
    std::priority_queue<Entry, std::vector<Entry>, decltype(later)> open(later);
    long long order = 0;
    open.push(Entry{cost(*root) + root->h * kSecondsPerStep, order++, root, nullptr, 0, lessons_});
    while (!open.empty() && !stopped()) {
      Entry entry = open.top();
      open.pop();
      if (entry.lessons != lessons_) {
        const double f = priority(entry);
        entry.lessons = lessons_;
        if (f > entry.f) {
          entry.f = f;
          open.push(std::move(entry));
          continue;
        }
      }
      if (!entry.candidate) {
        if (static_cast<int>(entry.node->steps.size()) >= options_.max_depth) continue;
        for (Candidate& candidate : candidates(*entry.node)) {
          const double f = cost(*entry.node) + kGuessActionSeconds + kSecondsPerAction +
                           candidate.estimate * kSecondsPerStep + candidate.tier * 1000.0;
          const int tier = candidate.tier;
          open.push(Entry{f, order++, entry.node, std::make_shared<Candidate>(std::move(candidate)),
                          tier, lessons_});
        }
        continue;
      }
      const Outcome out = attempt(*entry.node, *entry.candidate);
      if (result_.found) return;
      if (out.end == End::kContinues) {
        open.push(Entry{cost(*out.node) + out.node->h * kSecondsPerStep + entry.tier * 1000.0,
                        order++, out.node, nullptr, entry.tier, lessons_});
      }
    }
  }

  const Problem& problem_;
  SearchOptions options_;
  ProgressCallback progress_;
  Concealment concealment_;  // what must not be seen, by whom: for the actions' parameters
  Simulator sim_;
  Simulator sampler_;             // where the actions' motion samples run, leaving sim_ as it was
  bool hides_something_ = false;  // some goal forbids being seen
  Simulator::Snapshot initial_;
  std::vector<std::string> types_;
  std::map<std::string, std::unique_ptr<Action>> instances_;
  SearchResult result_;
  std::vector<PlanStep> best_steps_;
  std::unordered_set<std::uint64_t> seen_;                 // state keys of the boundaries reached
  search_detail::FailedConcealments failed_concealments_;  // learnt from broken goals
  std::unordered_set<std::uint64_t> failed_at_once_;       // failure keys of such actions
  NodePtr found_;                                          // the boundary at the found plan's end
  NodePtr live_;           // literal: the boundary the simulation ended on and goes on from
  long long lessons_ = 0;  // how many times failed_concealments_ grew
  int best_goals_met_ = 0;
  Clock::time_point started_;
};

}  // namespace

SearchResult search(const Problem& problem, const SearchOptions& options,
                    const ProgressCallback& progress) {
  return Searcher(problem, options, progress).run();
}

}  // namespace selfsim
