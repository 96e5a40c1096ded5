#include "classify/tournament_summary.h"

#include <algorithm>
#include <cstdio>
#include <stdexcept>
#include <string>

namespace gbc {

namespace {

// Throws unless `part` indexes one of the choice's scored parts; `what` names it for the message.
void check_part(const HandleChoice& choice, int part, const char* who, const char* what) {
  const int parts = static_cast<int>(choice.scores.size());
  if (part < 0 || part >= parts) {
    throw std::invalid_argument(std::string(who) + ": " + what + " " + std::to_string(part) + " is not one of the " +
                                std::to_string(parts) + " scored parts");
  }
}

std::string format(const char* pattern, int a, int b, int c, double x) {
  char buffer[128];
  std::snprintf(buffer, sizeof buffer, pattern, a, b, c, x);
  return buffer;
}

}  // namespace

std::string describe_tournament(const HandleChoice& choice) {
  auto check = [&](int part, const char* what) { check_part(choice, part, "describe_tournament", what); };
  check(choice.handle, "handle");
  if (choice.matches.empty()) return "";
  std::string text = "tournament:";
  for (size_t i = 0; i < choice.matches.size(); ++i) {
    const TournamentMatch& m = choice.matches[i];
    check(m.a, "match part");
    check(m.b, "match part");
    check(m.winner, "match winner");
    text += format(i == 0 ? " %d v %d -> %d (by %.3f" : ", %d v %d -> %d (by %.3f", m.a, m.b, m.winner, m.margin);
    text += m.margin < kCloseMatchMargin ? ", close)" : ")";
  }
  const auto best = std::max_element(choice.scores.begin(), choice.scores.end());
  const int top = static_cast<int>(best - choice.scores.begin());
  if (choice.scores[static_cast<size_t>(choice.handle)] < *best) {
    char buffer[256];
    std::snprintf(buffer, sizeof buffer,
                  "\nnote: part %d has the highest score (%.3f, part %d %.3f): the pairwise preferences are not "
                  "transitive here, so the tournament's order (parts by decreasing area) decided",
                  top, *best, choice.handle, choice.scores[static_cast<size_t>(choice.handle)]);
    text += buffer;
  }
  return text;
}

std::optional<TournamentMatch> match_lost_by(const HandleChoice& choice, int part) {
  check_part(choice, part, "match_lost_by", "part");
  for (const TournamentMatch& m : choice.matches) {
    if ((m.a == part || m.b == part) && m.winner != part) return m;
  }
  return std::nullopt;
}

}  // namespace gbc
