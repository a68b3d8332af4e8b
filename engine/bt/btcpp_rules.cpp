// BehaviorTree.CPP 4.x's naming rules, as its XML parser applies them (read in its
// src/xml_parsing.cpp and src/basic_types.cpp, version 4.10.0).
#include "engine/bt/btcpp_rules.hpp"

#include <algorithm>
#include <cstring>

namespace selfsim::bt {

const std::vector<std::string>& btcpp_builtin_nodes() {
  static const std::vector<std::string> kNodes = {"Fallback",
                                                  "AsyncFallback",
                                                  "Sequence",
                                                  "AsyncSequence",
                                                  "SequenceWithMemory",
                                                  "SequenceStar",
                                                  "Parallel",
                                                  "ParallelAll",
                                                  "ReactiveSequence",
                                                  "ReactiveFallback",
                                                  "IfThenElse",
                                                  "WhileDoElse",
                                                  "TryCatch",
                                                  "Inverter",
                                                  "RetryUntilSuccessful",
                                                  "KeepRunningUntilFailure",
                                                  "Repeat",
                                                  "Timeout",
                                                  "Delay",
                                                  "RunOnce",
                                                  "ForceSuccess",
                                                  "ForceFailure",
                                                  "AlwaysSuccess",
                                                  "AlwaysFailure",
                                                  "Script",
                                                  "ScriptCondition",
                                                  "SetBlackboard",
                                                  "Sleep",
                                                  "UnsetBlackboard",
                                                  "SubTree",
                                                  "Precondition",
                                                  "LoopInt",
                                                  "LoopBool",
                                                  "LoopDouble",
                                                  "LoopString",
                                                  "WasEntryUpdated",
                                                  "SkipUnlessUpdated",
                                                  "WaitValueUpdate"};
  return kNodes;
}

bool btcpp_reserved_attribute(const std::string& name) {
  static const char* const kReserved[] = {"name",       "ID",         "_autoremap", "_failureIf",
                                          "_successIf", "_skipIf",    "_while",     "_onHalted",
                                          "_onFailure", "_onSuccess", "_post"};
  return std::any_of(std::begin(kReserved), std::end(kReserved),
                     [&](const char* reserved) { return name == reserved; });
}

namespace {

// The first character BehaviorTree.CPP forbids in a model or port name, or 0. Bytes of UTF-8
// sequences (high bit set) are allowed.
char forbidden_character(const std::string& name) {
  static const char kForbidden[] = " \t\n\r<>&\"'/\\:*?|.";
  for (const char c : name) {
    const auto byte = static_cast<unsigned char>(c);
    if (byte >= 0x80) continue;
    if (byte < 0x20 || byte == 0x7F || std::strchr(kForbidden, c) != nullptr) return c;
  }
  return 0;
}

std::string describe(char c) {
  const auto byte = static_cast<unsigned char>(c);
  if (c == ' ') return "a space";
  if (byte < 0x20 || byte == 0x7F) return "the control character " + std::to_string(byte);
  return std::string("the character `") + c + "`";
}

}  // namespace

std::string btcpp_model_name_problem(const std::string& name) {
  if (name.empty()) return "it is empty";
  if (name == "Root" || name == "root") return "`Root` is reserved";
  if (const char c = forbidden_character(name)) return "it holds " + describe(c);
  return "";
}

std::string btcpp_port_name_problem(const std::string& name) {
  if (name.empty()) return "it is empty";
  const auto first = static_cast<unsigned char>(name[0]);
  if (!((first >= 'a' && first <= 'z') || (first >= 'A' && first <= 'Z'))) {
    return "it does not start with a letter";
  }
  if (const char c = forbidden_character(name)) return "it holds " + describe(c);
  if (btcpp_reserved_attribute(name)) return "it is a reserved attribute";
  return "";
}

}  // namespace selfsim::bt
