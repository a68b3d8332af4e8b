// Services an action asks for by type through its context: mutable helpers (the motion planner)
// that live outside the values a simulator snapshot copies.
#pragma once

#include <type_traits>
#include <typeindex>
#include <typeinfo>
#include <utility>
#include <vector>

namespace selfsim {

/// Non-owning pointers to services, at most one per type. Whoever provides a service keeps it
/// alive while actions run; copying the set copies the pointers, never the services, so branches
/// of a search each hand in their own.
class ActionServices {
 public:
  /// Makes `service` the one of type T (nullptr withdraws it).
  template <class T>
  void provide(T* service) {
    static_assert(!std::is_const_v<T>, "services are mutable helpers: provide a T*");
    for (auto& entry : entries_) {
      if (entry.first == std::type_index(typeid(T))) {
        entry.second = service;
        return;
      }
    }
    entries_.emplace_back(std::type_index(typeid(T)), service);
  }

  /// The service of type T, or nullptr when none was provided.
  template <class T>
  T* find() const {
    for (const auto& entry : entries_) {
      if (entry.first == std::type_index(typeid(T))) return static_cast<T*>(entry.second);
    }
    return nullptr;
  }

 private:
  std::vector<std::pair<std::type_index, void*>> entries_;
};

}  // namespace selfsim
