// The words of Netgen's algebraic3d language, what each one is and whether
// we read it, and the "did you mean" suggestion for a mistyped one.
#pragma once

#include <string>
#include <vector>

namespace mg::csg {

struct Word {
  enum class Role {
    Statement,  // starts a statement: solid, tlo, identify, ...
    Operator,   // and, or, not
    Solid,      // a primitive or a transformation: sphere, translate, ...
    Other,      // a word inside a statement: constant
  };
  const char* name;
  Role role;
  bool supported;  // false: Netgen has it, we say "not supported yet"
  // Of an unsupported word that Netgen 6.2 reserves but gives no meaning
  // (its parser refuses it too): why we do not read it, for the message.
  const char* no_meaning = nullptr;
};

// The entry of w, or nullptr if w is no word of the language (a name).
const Word* find_word(const std::string& w);

// The names of all words of one role (supported or not), in a fixed order.
std::vector<std::string> words_of(Word::Role role);

// The candidate closest to w by edit distance, if it is close enough to be
// a typo: at most 1 edit for words of up to 4 letters, 2 up to 8, 3 beyond
// (and fewer edits than letters). Empty if none is, or if w is a candidate.
// Of equally close candidates, the first.
std::string closest_word(const std::string& w, const std::vector<std::string>& candidates);

// Optimal string alignment distance: insertions, deletions, substitutions
// and swaps of neighbouring letters cost 1 each.
int edit_distance(const std::string& a, const std::string& b);

}  // namespace mg::csg
