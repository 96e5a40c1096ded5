# Five-finger anthropomorphic hand (after the Rutgers hand model of thesis 5.3.2 / table 5.12,
# adult human size). Sizes are approximations for contact planning.
#
# Palm frame (common/grasp/hand_model.h): origin at the palm centre, z = palm normal towards the
# object (approach), x = along the handle axis (fingers spread along it), y = z x x. Metres.
# Each finger: `base` = first joint (MCP); `center`, `reach` = the RLG reach sphere of its tip,
# centred in front of the base, radius ~ 0.55 x finger length (index/middle/ring 0.09 m,
# little 0.07 m, thumb 0.08 m).
# The LAST finger is the nth finger, solved for force closure inside its own sphere: the thumb.
#
# Overall: palm 0.085 m (x) x 0.07 m (y); fingertips reach z in [0, 0.09] m in front of the palm;
# handles up to ~0.045 m across.
name: human5
finger_width: 0.016     # fingertip width, m: minimum distance between contacts
palm_clearance: 0.008   # closest the palm plane comes to the handle, m
fingers:
  - name: index
    base: [-0.03, 0.03, 0.0]
    center: [-0.03, 0.015, 0.04]
    reach: 0.05
  - name: middle
    base: [-0.01, 0.03, 0.0]
    center: [-0.01, 0.015, 0.04]
    reach: 0.05
  - name: ring
    base: [0.01, 0.03, 0.0]
    center: [0.01, 0.015, 0.04]
    reach: 0.05
  - name: little
    base: [0.03, 0.03, 0.0]
    center: [0.03, 0.015, 0.035]
    reach: 0.04
  - name: thumb
    base: [0.0, -0.035, 0.0]
    center: [0.0, -0.015, 0.04]
    reach: 0.045
