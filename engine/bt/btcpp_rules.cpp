// BehaviorTree.CPP 4.x's naming rules, as its XML parser applies them (read in its
// src/xml_parsing.cpp and src/basic_types.cpp, version 4.10.0).
#include "engine/bt/btcpp_rules.hpp"

#include <algorithm>
#include <cstring>

#include "dsl/names.hpp"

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
                                                  "Switch2",
                                                  "Switch3",
                                                  "Switch4",
                                                  "Switch5",
                                                  "Switch6",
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

std::string sleep_seconds(const std::string& msec, std::string* problem) {
  const std::string what = "<Sleep> msec must be whole milliseconds from 0 to 4294967295";
  if (!msec.empty() && msec[0] == '{') {
    *problem = what + ", got " + quoted(msec) +
               ": selfsim reads <Sleep> as its `wait` action, whose seconds may read the "
               "blackboard: write <wait seconds=\"" +
               msec + "\"/> with the key holding seconds";
    return "";
  }
  // Leading zeros do not count towards the ten digits an unsigned can have (`0001500` is 1500).
  const std::size_t first = std::min(msec.find_first_not_of('0'), msec.size() - 1);
  const bool digits =
      !msec.empty() && msec.size() - first <= 10 &&
      std::all_of(msec.begin(), msec.end(), [](char c) { return c >= '0' && c <= '9'; });
  const unsigned long long value = digits ? std::stoull(msec) : 0;
  if (!digits || value > 4294967295ULL) {
    const bool negative = !msec.empty() && msec[0] == '-';
    *problem = what + (negative ? " (it is never negative)" : "") + ", got " + quoted(msec);
    return "";
  }
  std::string seconds = std::to_string(value / 1000);
  if (const unsigned long long fraction = value % 1000; fraction != 0) {
    std::string digits_of = std::to_string(fraction + 1000).substr(1);  // three digits
    while (digits_of.back() == '0') digits_of.pop_back();
    seconds += "." + digits_of;
  }
  return seconds;
}

}  // namespace selfsim::bt
