#include "classify/tournament_summary.h"

#include <gtest/gtest.h>

#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace gbc {
namespace {

HandleChoice choice_of(int handle, std::vector<double> scores, std::vector<TournamentMatch> matches) {
  HandleChoice c;
  c.handle = handle;
  c.scores = std::move(scores);
  c.matches = std::move(matches);
  return c;
}

TEST(DescribeTournament, OnePartHasNoTournament) {
  EXPECT_EQ(describe_tournament(choice_of(0, {1.0}, {})), "");
}

TEST(DescribeTournament, ListsEveryMatchWithItsMargin) {
  const HandleChoice c = choice_of(2, {0.2, 0.45, 0.85}, {{0, 1, 0, 0.3}, {0, 2, 2, 0.9}});
  EXPECT_EQ(describe_tournament(c), "tournament: 0 v 1 -> 0 (by 0.300), 0 v 2 -> 2 (by 0.900)");
}

TEST(DescribeTournament, MarksCloseMatches) {
  const HandleChoice c = choice_of(1, {0.49, 0.51}, {{0, 1, 1, 0.02}});
  EXPECT_EQ(describe_tournament(c), "tournament: 0 v 1 -> 1 (by 0.020, close)");
  const HandleChoice clear = choice_of(1, {0.4, 0.6}, {{0, 1, 1, kCloseMatchMargin}});
  EXPECT_EQ(describe_tournament(clear).find("close"), std::string::npos);
}

// The workshop File under the committed model: the blade beats the handle by a hair, the ring
// beats the blade, yet the handle has the highest score - intransitive preferences.
TEST(DescribeTournament, SaysWhenTheWinnerIsNotTheBestScoredPart) {
  const HandleChoice c =
      choice_of(3, {0.451, 0.813, 0.401, 0.334}, {{0, 1, 0, 0.014}, {0, 2, 0, 0.641}, {0, 3, 3, 0.949}});
  EXPECT_EQ(describe_tournament(c),
            "tournament: 0 v 1 -> 0 (by 0.014, close), 0 v 2 -> 0 (by 0.641), 0 v 3 -> 3 (by 0.949)\n"
            "note: part 1 has the highest score (0.813, part 3 0.334): the pairwise preferences are not "
            "transitive here, so the tournament's order (parts by decreasing area) decided");
}

TEST(DescribeTournament, RefusesPartsOutsideTheScores) {
  try {
    describe_tournament(choice_of(4, {0.5, 0.5}, {{0, 1, 1, 0.5}}));
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("handle 4 is not one of the 2 scored parts"), std::string::npos) << e.what();
  }
  try {
    describe_tournament(choice_of(1, {0.5, 0.5}, {{0, 2, 1, 0.5}}));
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("match part 2"), std::string::npos) << e.what();
  }
}

TEST(MatchLostBy, NamesTheMatchThatKnockedAPartOut) {
  const HandleChoice c =
      choice_of(3, {0.451, 0.813, 0.401, 0.334}, {{0, 1, 0, 0.014}, {0, 2, 0, 0.641}, {0, 3, 3, 0.949}});
  const std::optional<TournamentMatch> handle = match_lost_by(c, 1);
  ASSERT_TRUE(handle.has_value());
  EXPECT_EQ(handle->a, 0);
  EXPECT_EQ(handle->winner, 0);
  EXPECT_DOUBLE_EQ(handle->margin, 0.014);
  const std::optional<TournamentMatch> blade = match_lost_by(c, 0);
  ASSERT_TRUE(blade.has_value());
  EXPECT_EQ(blade->b, 3);
  EXPECT_FALSE(match_lost_by(c, 3).has_value());  // the winner
  EXPECT_FALSE(match_lost_by(choice_of(0, {1.0}, {}), 0).has_value());
  try {
    match_lost_by(c, 4);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("part 4 is not one of the 4 scored parts"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace gbc
