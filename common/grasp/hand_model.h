#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

namespace gbc {

/// One finger of a hand model: where it is mounted and the sphere approximating what its tip can
/// reach (the RLG approximation of thesis 5.3.2: "RLG approximates such volume with a sphere",
/// fig. 5.13).
struct FingerModel {
  std::string name;                                 ///< label (YAML `name`; default "finger<i>")
  Eigen::Vector3d base = Eigen::Vector3d::Zero();   ///< finger base point (first joint), palm frame, m (YAML `base`, required)
  Eigen::Vector3d center = Eigen::Vector3d::Zero(); ///< centre of the reach sphere, palm frame, m (YAML `center`; default: base)
  double reach = 0.0;                               ///< radius of the reach sphere, m (YAML `reach`, required, > 0)
};

/// A hand for contact planning (5.3.2).
///
/// Palm frame: origin at the palm centre; z the palm normal, pointing from the palm towards the
/// object (the approach direction); x the direction along which the fingers are spread, laid
/// along the handle's axis by place_hand (hand_grasp.h); y = z x x. Metres.
/// Finger order: the last finger is the nth finger, the one solved for force closure inside its
/// own sphere (prop. 21); the n-1 first are drawn at random inside theirs. Put the thumb last.
struct HandModel {
  std::string name = "hand";         ///< label (YAML `name`)
  std::vector<FingerModel> fingers;  ///< n >= 4 fingers, nth last (YAML `fingers`, required)
  double finger_width = 0.015;       ///< fingertip width, m: minimum distance between contacts (YAML `finger_width`)
  double palm_clearance = 0.01;      ///< closest the palm plane may come to a handle point, m (YAML `palm_clearance`)
};

/// Reads a hand model from YAML text. Keys: `name`, `finger_width`, `palm_clearance`, `fingers`
/// (a sequence of maps with `name`, `base` [x, y, z], `center` [x, y, z], `reach`); an absent
/// optional key keeps the default documented in HandModel / FingerModel.
/// @param yaml   the document.
/// @param source file name or "<string>", quoted in messages.
/// @throws std::invalid_argument naming the offending field and value (e.g.
///         "fingers[2].reach must be > 0, got -0.01") for malformed YAML, a missing required key,
///         an unknown key, a wrong type or size, a non-finite or out-of-range value, or fewer than
///         4 fingers.
HandModel parse_hand_model(const std::string& yaml, const std::string& source = "<string>");

/// Reads a hand model from a YAML file (deploy/hands/*.yaml).
/// @throws std::invalid_argument as parse_hand_model, or when the file cannot be read.
HandModel load_hand_model(const std::string& path);

/// Throws std::invalid_argument naming the field when the model breaks the rules above.
void check_hand_model(const HandModel& hand);

}  // namespace gbc
