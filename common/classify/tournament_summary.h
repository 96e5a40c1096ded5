#pragma once

#include <optional>
#include <string>

#include "classify/handle_classifier.h"

namespace gbc {

/// A match whose margin (|match_preference|, about [0, 1]) is below this is called close: the network
/// barely prefers one part, and a slightly different segmentation or fit could turn it.
constexpr double kCloseMatchMargin = 0.05;

/// The tournament of a HandleChoice in one line for people, e.g.
/// "tournament: 0 v 1 -> 0 (by 0.014, close), 0 v 2 -> 0 (by 0.641), 0 v 3 -> 3 (by 0.949)"
/// (empty for a one-part object), followed, when the chosen part does not have the highest
/// per-part score, by a line saying which part does: the pairwise preferences are then not
/// transitive and the tournament's order (the segmenter's, by decreasing area) decided.
/// No trailing newline.
/// @throws std::invalid_argument if the choice's handle or a match names a part outside its scores.
std::string describe_tournament(const HandleChoice& choice);

/// The match in which `part` was knocked out of the tournament (it played and did not win), or
/// nullopt when it won the tournament or never lost (e.g. the only part).
/// @throws std::invalid_argument if part is not one of the choice's scored parts.
std::optional<TournamentMatch> match_lost_by(const HandleChoice& choice, int part);

}  // namespace gbc
