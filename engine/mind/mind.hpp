// Minds that model minds: a believed world, how each belief is known, and models of others.
#pragma once

#include <cstdint>
#include <vector>

#include "engine/model/scene.hpp"
#include "engine/model/world.hpp"
#include "engine/sight/perception.hpp"
#include "engine/sight/sight.hpp"
#include "engine/sight/sight_world.hpp"

namespace selfsim {

/// How a mind knows what it believes of one object or agent.
enum class Knowledge : std::uint8_t {
  kUnknown,     ///< not believed present anywhere (never seen, or seen to be gone)
  kSeen,        ///< seen on this frame
  kExpected,    ///< not seen, moved by an expectation (held: follows its holder's hand;
                ///< a person's gaze: turned to a mover by the attention rule, attention.cpp)
  kMaintained,  ///< not seen, kept as last seen (belief maintenance)
};

/// The spelling of a knowledge value: `unknown`, `seen`, `expected`, `maintained`.
const char* knowledge_name(Knowledge knowledge);

/// What a mind records about one entity besides its believed state.
struct BeliefMeta {
  Knowledge how = Knowledge::kUnknown;
  std::int64_t last_seen_frame = -1;  ///< -1: never seen
};

/// What a new mind (and every model in it) starts out believing.
enum class InitialBeliefs {
  kEverything,  ///< the parent's believed world (a shared, known start)
  kOnlySelf,    ///< only its own body, where the parent believes it is; the rest is unknown
};

/// A mind: the world as its owner believes it, and a model of every other agent's mind, to a
/// fixed depth. A plain value: copying copies the whole tree, independently. Every level runs
/// the same code (`update`): perceive the source world from where it says the owner is, learn
/// from the percepts alone (what its eyes see and its own body: never by reading the source),
/// then re-imagine each modelled agent's percepts from this mind's believed world and recurse.
/// One update shares what agrees across the tree: a world that looks the same as another gets
/// the other's sight index and sightings (compared exactly; see SightWorlds).
class Mind {
 public:
  /// The all-seeing owner of the observer mode's root mind: it believes the truth.
  static constexpr int kAllSeeing = -1;

  Mind() = default;
  /// A mind of `owner` (an agent index, or kAllSeeing) believing `world` (for kOnlySelf,
  /// only `owner`'s own body in it), with `levels` levels of models below it (the scene's
  /// mind_depth for a root). Models are built for every other agent of the scene.
  Mind(const SceneModel& scene, int owner, const WorldState& world, int levels,
       InitialBeliefs initial = InitialBeliefs::kEverything);

  /// One frame, top down: perceive `source` (whose shapes `source_index` holds) from where it
  /// says the owner is, learn from the percepts, then update every model from this mind's
  /// beliefs. An all-seeing mind simply believes `source`. `sharing`: see Sharing.
  void update(const SceneModel& scene, const WorldState& source, const SightIndex& source_index,
              Sharing sharing = Sharing::kShared);

  /// The hypothetical robot's frame: the owner is cut off from sensors, its believed world is
  /// changed directly (actions, expectations), and only the models are updated from it.
  void update_models(const SceneModel& scene, Sharing sharing = Sharing::kShared);

  /// Cuts the owner off from its sensors (the hypothetical robot's start): it perceives nothing
  /// now (its percepts are emptied) and what it saw on its last update is kept as maintained, as
  /// in a fresh mind. Its models keep theirs: update_models re-imagines them every frame.
  void stop_perceiving();

  /// For the hypothetical robot: when on, update_models also imagines what the owner itself
  /// will see in its believed world (its percepts, for goals such as `robot sees cup`), without
  /// learning from them, since its beliefs are written directly. Off by default: it costs one
  /// more perception a frame, so the simulator turns it on only for goals that ask it.
  void imagine_own_sight(bool on) { imagines_own_sight_ = on; }
  bool imagines_own_sight() const { return imagines_own_sight_; }

  /// Theory of mind for the observer mode's attention rule (attention.cpp, docs/minds.md):
  /// when on, this mind and every model below it expect the people they model to turn their
  /// eyes to whoever they see moving an object in that person's room, unless they see the
  /// person look elsewhere. Off by default (the hypothetical robot's people follow no such rule).
  void expect_attention_rule(bool on);
  bool expects_attention_rule() const { return expects_attention_; }

  int owner() const { return owner_; }
  /// Levels of models below this mind (0: it models nobody).
  int levels() const { return levels_; }
  /// The world as this mind believes it (absent entries: not believed to exist anywhere).
  const WorldState& believed() const { return believed_; }
  /// For the simulator: write the believed world directly (then call update_models).
  WorldState& believed_for_writing() { return believed_; }
  const BeliefMeta& object_meta(int object) const { return object_meta_[object]; }
  const BeliefMeta& agent_meta(int agent) const { return agent_meta_[agent]; }
  /// What the owner perceived on the last update (empty for the all-seeing mind).
  const Percepts& percepts() const { return percepts_; }
  /// Models of the other agents, in agent order (empty when levels() == 0).
  const std::vector<Mind>& models() const { return models_; }
  /// This mind's model of `agent`, or null (itself, or below the depth).
  const Mind* model_of(int agent) const;
  Mind* model_of(int agent);

 private:
  /// What one update passes down the tree (never stored in a mind).
  struct Update;
  void update_from(Update& update, const WorldState& source, SightWorld& seen);
  void update_models_from(Update& update, SightWorld* source_seen);
  void learn(Update& update, const Eyes& eyes);
  void learn_agents(Update& update, const Eyes& eyes);
  void learn_objects(Update& update, const Eyes& eyes);
  void follow_hands(Update& update);
  /// The attention rule expected of the modelled people (attention.cpp).
  void expect_attention(Update& update);
  /// The objects this mind believes its owner holds, into `out` (reusing its storage).
  void believed_held(std::vector<int>& out) const;
  void sync_held_lists();

  int owner_ = kAllSeeing;
  int levels_ = 0;
  WorldState believed_;
  std::vector<BeliefMeta> object_meta_;
  std::vector<BeliefMeta> agent_meta_;
  Percepts percepts_;
  std::vector<Mind> models_;
  bool imagines_own_sight_ = false;
  bool expects_attention_ = false;
  /// Where an agent stood and looked on the last frame this mind perceived it (attention.cpp).
  struct Stance {
    double x = 0, y = 0, gaze = 0;
    bool known = false;
  };
  /// Per agent: a mover this mind saw it not watching during that mover's move (-1: none).
  std::vector<int> not_watching_;
  /// Per agent: whom this mind last saw it watch while that one walked or moved (-1: none).
  std::vector<int> drawn_by_;
  std::vector<Stance> stances_;  ///< per agent, as last perceived
  std::vector<char> active_;     ///< per agent, this frame: perceived walking, turning, holding
};

}  // namespace selfsim
