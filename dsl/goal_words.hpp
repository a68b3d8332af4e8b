// The goal language's own words and the tests the parser makes of tokens with them.
#pragma once

#include <algorithm>
#include <string>
#include <vector>

#include "dsl/lexer.hpp"

namespace selfsim::goal_words {

inline const std::vector<std::string> kModalities = {"finally", "eventually", "always", "never"};
inline const std::vector<std::string> kVerbs = {"knows", "believes", "sees", "not-sees"};
inline const std::vector<std::string> kRelations = {"in", "carries", "near"};
inline const std::vector<std::string> kKinds = {"human", "robot", "agent"};
inline const std::vector<std::string> kOperators = {"not", "and", "or"};
inline const std::vector<std::string> kSpecifierWords = {"me", "self", "every", "some"};

inline bool among(const std::string& word, const std::vector<std::string>& words) {
  return std::find(words.begin(), words.end(), word) != words.end();
}

inline bool reserved(const std::string& word) {
  return word == "goals" || among(word, kModalities) || among(word, kVerbs) ||
         among(word, kRelations) || among(word, kOperators) || among(word, kSpecifierWords);
}

inline bool is_word(const Token& token, const std::string& word) {
  return token.kind == TokenKind::kWord && token.text == word;
}

inline bool is_word_among(const Token& token, const std::vector<std::string>& words) {
  return token.kind == TokenKind::kWord && among(token.text, words);
}

// A word that may stand as a fact argument or the object of `sees`: a name, `me` or `self`.
inline bool is_term(const Token& token) {
  return token.kind == TokenKind::kWord &&
         (token.text == "me" || token.text == "self" || !reserved(token.text));
}

inline std::string quoted_list(const std::vector<std::string>& words) {
  std::string text;
  for (const std::string& word : words) text += (text.empty() ? "`" : ", `") + word + "`";
  return text;
}

inline const std::string& verbs_and_relations() {
  static const std::string text =
      "a verb (" + quoted_list(kVerbs) + ") or a relation (" + quoted_list(kRelations) + ")";
  return text;
}

}  // namespace selfsim::goal_words
