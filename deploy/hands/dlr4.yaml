# DLR-like four-finger hand (after the DLR Hand II of thesis 5.3.2 / table 5.11: four identical
# three-phalanx fingers, about 1.5x human size). Sizes are approximations for contact planning,
# not the manufacturer's data.
#
# Palm frame (common/grasp/hand_model.h): origin at the palm centre, z = palm normal towards the
# object (approach), x = along the handle axis (fingers spread along it), y = z x x. Metres.
# Each finger: `base` = first joint; `center`, `reach` = the RLG reach sphere of its tip
# (sphere centred in front of the base, radius ~ 0.55 x finger length 0.11 m).
# The LAST finger is the nth finger, solved for force closure inside its own sphere: the thumb.
#
# Overall: palm 0.12 m (x) x 0.09 m (y); fingertips reach z in [0, 0.11] m in front of the palm;
# handles up to ~0.06 m across fit between the finger row (y = +0.035) and the thumb (y = -0.035).
name: dlr4
finger_width: 0.02      # fingertip width, m: minimum distance between contacts
palm_clearance: 0.01    # closest the palm plane comes to the handle, m
fingers:
  - name: index
    base: [-0.04, 0.035, 0.0]
    center: [-0.04, 0.02, 0.05]
    reach: 0.06
  - name: middle
    base: [0.0, 0.035, 0.0]
    center: [0.0, 0.02, 0.05]
    reach: 0.06
  - name: ring
    base: [0.04, 0.035, 0.0]
    center: [0.04, 0.02, 0.05]
    reach: 0.06
  - name: thumb
    base: [0.0, -0.045, 0.0]
    center: [0.0, -0.02, 0.05]
    reach: 0.06
